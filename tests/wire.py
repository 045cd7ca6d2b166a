"""An independent, schema-free protobuf wire-format reader used as a test oracle.

It knows only the wire format (varints, fixed64, length-delimited, fixed32), not the WOMD schema,
so counts taken with it check the schema-driven decoder from the outside.
"""

from __future__ import annotations

import struct
from collections import defaultdict


def varint(data: bytes, pos: int) -> tuple[int, int]:
    value = shift = 0
    while True:
        byte = data[pos]
        pos += 1
        value |= (byte & 0x7F) << shift
        if byte < 0x80:
            return value, pos
        shift += 7


def fields(data: bytes) -> dict[int, list[tuple[int, object]]]:
    """field number → [(wire type, raw value)]; length-delimited values stay bytes."""
    out: dict[int, list[tuple[int, object]]] = defaultdict(list)
    pos = 0
    while pos < len(data):
        key, pos = varint(data, pos)
        number, wire = key >> 3, key & 7
        if wire == 0:
            value, pos = varint(data, pos)
        elif wire == 1:
            value, pos = data[pos:pos + 8], pos + 8
        elif wire == 2:
            length, pos = varint(data, pos)
            value, pos = data[pos:pos + length], pos + length
        elif wire == 5:
            value, pos = data[pos:pos + 4], pos + 4
        else:
            raise ValueError(f"unsupported wire type {wire}")
        out[number].append((wire, value))
    return out


def messages(data: bytes, number: int) -> list[dict[int, list[tuple[int, object]]]]:
    """The embedded messages stored under ``number``."""
    return [fields(v) for w, v in fields(data).get(number, []) if w == 2]


def doubles(entries: list[tuple[int, object]]) -> list[float]:
    """Repeated double in packed or unpacked form."""
    out: list[float] = []
    for wire, value in entries:
        raw = value if wire in (1, 2) else b""
        out += [struct.unpack_from("<d", raw, i)[0] for i in range(0, len(raw), 8)]
    return out


def varints(entries: list[tuple[int, object]]) -> list[int]:
    """Repeated varint in packed or unpacked form."""
    out: list[int] = []
    for wire, value in entries:
        if wire == 0:
            out.append(value)  # type: ignore[arg-type]
        else:
            pos = 0
            while pos < len(value):  # type: ignore[arg-type]
                v, pos = varint(value, pos)  # type: ignore[arg-type]
                out.append(v)
    return out


def key(number: int, wire: int) -> bytes:
    return encode_varint((number << 3) | wire)


def encode_varint(value: int) -> bytes:
    out = bytearray()
    while True:
        byte = value & 0x7F
        value >>= 7
        out.append(byte | (0x80 if value else 0))
        if not value:
            return bytes(out)


def length_delimited(number: int, payload: bytes) -> bytes:
    return key(number, 2) + encode_varint(len(payload)) + payload
