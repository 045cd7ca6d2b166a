"""Uncompressed TFRecord framing: streaming reads with both CRCs verified, seeking, writing.

Each record is ``uint64 length | uint32 masked_crc32c(length) | data | uint32 masked_crc32c(data)``,
all little endian. Reading holds one record in memory at a time.
"""

from __future__ import annotations

import os
import struct
from collections.abc import Iterable, Iterator
from pathlib import Path

import crc32c as _crc32c

from converters.errors import RecordError

_HEADER = struct.Struct("<QI")
_FOOTER = struct.Struct("<I")
_MASK_DELTA = 0xA282EAD8


def masked_crc32c(data: bytes) -> int:
    """TFRecord's masked CRC-32C (Castagnoli) of ``data``."""
    crc = _crc32c.crc32c(data)
    return ((((crc >> 15) | (crc << 17)) & 0xFFFFFFFF) + _MASK_DELTA) & 0xFFFFFFFF


class TFRecordFile:
    """A TFRecord file read lazily: iterate for records, ``offsets()`` to index, ``read(n)`` to seek."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        self._offsets: list[int] | None = None

    def __iter__(self) -> Iterator[bytes]:
        """Every record's data; the first bad record raises its RecordError."""
        for _, item in self.scan():
            if isinstance(item, RecordError):
                raise item
            yield item

    def scan(self) -> Iterator[tuple[int, bytes | RecordError]]:
        """(index, data or error) for every record, going on past records with a bad data CRC.

        Broken framing (bad length CRC, truncation, empty file) is yielded once, then the scan stops:
        no later record can be located.
        """
        with open(self.path, "rb") as f:
            size = os.fstat(f.fileno()).st_size
            if size == 0:
                yield 0, RecordError(str(self.path), None, "empty file: no TFRecord records", recoverable=False)
                return
            index = 0
            while f.tell() < size:
                try:
                    yield index, self._read_at(f, index, size)
                except RecordError as err:
                    yield index, err
                    if not err.recoverable:
                        return
                index += 1

    def offsets(self) -> list[int]:
        """Byte offset of every record, found by walking the headers (length CRCs verified)."""
        if self._offsets is None:
            offsets = []
            with open(self.path, "rb") as f:
                size = os.fstat(f.fileno()).st_size
                if size == 0:
                    raise RecordError(str(self.path), None, "empty file: no TFRecord records", recoverable=False)
                pos = 0
                while pos < size:
                    f.seek(pos)
                    length = self._read_header(f, len(offsets), size)
                    offsets.append(pos)
                    pos += _HEADER.size + length + _FOOTER.size
            self._offsets = offsets
        return self._offsets

    def __len__(self) -> int:
        return len(self.offsets())

    def read(self, index: int) -> bytes:
        """The data of record ``index`` (0-based); only the headers before it are read."""
        offsets = self.offsets()
        if not 0 <= index < len(offsets):
            raise IndexError(f"{self.path}: record {index} out of range (file has {len(offsets)} records)")
        with open(self.path, "rb") as f:
            size = os.fstat(f.fileno()).st_size
            f.seek(offsets[index])
            return self._read_at(f, index, size)

    def _read_header(self, f, index: int, size: int) -> int:
        start = f.tell()
        header = f.read(_HEADER.size)
        if len(header) < _HEADER.size:
            raise RecordError(
                str(self.path), index,
                f"truncated header at byte {start}: {len(header)} of {_HEADER.size} bytes",
                recoverable=False,
            )
        length, length_crc = _HEADER.unpack(header)
        if masked_crc32c(header[:8]) != length_crc:
            raise RecordError(
                str(self.path), index,
                f"length CRC mismatch at byte {start} (not a TFRecord file, or corrupted)",
                recoverable=False,
            )
        end = start + _HEADER.size + length + _FOOTER.size
        if end > size:
            raise RecordError(
                str(self.path), index,
                f"truncated: header announces {length} bytes, file ends {end - size} bytes short",
                recoverable=False,
            )
        return length

    def _read_at(self, f, index: int, size: int) -> bytes:
        length = self._read_header(f, index, size)
        data = f.read(length)
        (data_crc,) = _FOOTER.unpack(f.read(_FOOTER.size))
        if masked_crc32c(data) != data_crc:
            raise RecordError(str(self.path), index, f"data CRC mismatch ({length} bytes): record is corrupted")
        return data


def write_tfrecord(path: str | os.PathLike[str], records: Iterable[bytes]) -> None:
    """Write records to ``path`` atomically (temporary name, then rename)."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        with open(tmp, "wb") as f:
            for data in records:
                length = struct.pack("<Q", len(data))
                f.write(length + struct.pack("<I", masked_crc32c(length)))
                f.write(data + _FOOTER.pack(masked_crc32c(data)))
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
