"""Bulk readers of Scenario wire bytes: track states, map points, lane neighbours and boundaries, signal reports.

Reading a parsed proto attribute by attribute (about 0.1 µs each) made typed conversion some 25x the
parse of a real scenario, so `converters.womd.decode` reads its bulk with numpy from the record's own bytes,
with these readers, instead. View messages (`VIEWS`) hand over those sub-messages' wire bytes, located by the
C parser (all lanes' entry and exit lanes and links in one parse, parted by end marks); they may be laid out in
any valid way, so each bulk reader checks every byte it relies on: where a check fails it returns None and the
caller reads that part field by field, with the same result.
"""

from __future__ import annotations

import re
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, fields
from itertools import accumulate, compress, repeat
from operator import attrgetter
from typing import TypeVar

import numpy as np
from google.protobuf import descriptor_pb2, descriptor_pool, message_factory
from google.protobuf.descriptor import FieldDescriptor
from google.protobuf.message import Message
from numpy.lib.stride_tricks import as_strided, sliding_window_view

from converters.womd.proto import scenario_pb2 as pb
from converters.womd.types import BoundarySegment, LaneNeighbor

STATE_FIELDS = ("center_x", "center_y", "center_z", "length", "width", "height", "heading",
                 "velocity_x", "velocity_y", "valid")
POLYGON_KINDS = ("crosswalk", "speed_bump", "driveway")

T = TypeVar("T")


def read_varint(data: bytes, pos: int) -> tuple[int, int]:
    value = shift = 0
    while pos < len(data):
        byte = data[pos]
        pos += 1
        value |= (byte & 0x7F) << shift
        if not byte & 0x80:
            return value, pos
        shift += 7
    raise IndexError("varint runs past the end")


def build(cls: type[T], *columns: Sequence) -> list[T]:
    """Instances of the frozen, slotted dataclass ``cls``, its fields (in order) taken from ``columns``.

    The generated __init__ runs a Python frame and an object.__setattr__ per field; setting the slots
    through their descriptors from map() is about 2x faster for the thousands of map objects of a
    scenario, with the same result (the types have no __post_init__).
    """
    objects = list(map(object.__new__, repeat(cls, len(columns[0]))))
    for field, values in zip(fields(cls), columns, strict=True):
        deque(map(getattr(cls, field.name).__set__, objects, values), maxlen=0)
    return objects


def build_tuples(cls: type[T], *columns: Sequence) -> list[T]:
    """Instances of the named tuple ``cls``, its fields (in order) taken from ``columns``; built in C."""
    return list(map(tuple.__new__, repeat(cls), zip(*columns, strict=True)))


def split(items: Sequence[T], counts: Sequence[int]) -> list[tuple[T, ...]]:
    """``items`` cut into consecutive tuples of ``counts`` items each."""
    ends = list(accumulate(counts))
    return list(map(tuple(items).__getitem__, map(slice, [0, *ends], ends)))  # slices of a tuple are tuples


def split_array(rows: np.ndarray, counts: Sequence[int]) -> list[np.ndarray]:
    """``rows`` cut into consecutive views of ``counts`` rows each."""
    bounds = np.cumsum(counts).tolist()
    return [rows[a:b] for a, b in zip([0, *bounds], bounds, strict=False)]


def _views(specs: dict[str, tuple[type[Message], dict[str, str | None]]]) -> dict[str, type[Message]]:
    """Message classes that read chosen fields of WOMD messages as their wire bytes, located by the C parser.

    ``specs``: view name → (the message it reads, {field: None, "own" or a view name}). None reads the field as
    repeated bytes: each entry's payload, in record order; "own" reads a repeated scalar field as it is. A view
    name reads it as that view, one singular message: protobuf merges every entry into it, which parses their
    payloads concatenated, so the repeated bytes of that view collect the payloads of all entries, in record order.
    """
    file = descriptor_pb2.FileDescriptorProto(name="scorp_bytes_view.proto", package="scorp_bytes_view",
                                              syntax="proto2")
    kind = descriptor_pb2.FieldDescriptorProto
    for name, (message, view_fields) in specs.items():
        view = file.message_type.add(name=name)
        for field, of in view_fields.items():
            number = message.DESCRIPTOR.fields_by_name[field].number
            if of is None:
                view.field.add(name=field, number=number, type=kind.TYPE_BYTES, label=kind.LABEL_REPEATED)
            elif of == "own":
                view.field.add(name=field, number=number, type=message.DESCRIPTOR.fields_by_name[field].type,
                               label=kind.LABEL_REPEATED)
            else:
                view.field.add(name=field, number=number, type=kind.TYPE_MESSAGE, label=kind.LABEL_OPTIONAL,
                               type_name=f".scorp_bytes_view.{of}")
    pool = descriptor_pool.DescriptorPool()
    pool.Add(file)
    return {name: message_factory.GetMessageClass(pool.FindMessageTypeByName(f"scorp_bytes_view.{name}"))
            for name in specs}


KINDS = ("lane", "road_line", "road_edge", "stop_sign", *POLYGON_KINDS)
_LINK_FIELDS = ("left_neighbors", "right_neighbors", "left_boundaries", "right_boundaries")
_LANE_TAIL = attrgetter("entry_lanes", "exit_lanes", *_LINK_FIELDS)
VIEWS = _views({
    "Scenario": (pb.Scenario, {"dynamic_map_states": "LaneStates", "map_features": "FeatureData"}),
    "LaneStates": (pb.DynamicMapState, {"lane_states": None}),
    "FeatureData": (pb.MapFeature, dict.fromkeys(KINDS)),
    "LaneTail": (pb.LaneCenter, {"entry_lanes": "own", "exit_lanes": "own", **dict.fromkeys(_LINK_FIELDS)}),
})

# numpy dtype of the payload of each supported scalar type; a bool is a varint, one byte when canonical.
_WIRE = {FieldDescriptor.TYPE_DOUBLE: (1, "<f8"), FieldDescriptor.TYPE_FLOAT: (5, "<f4"),
         FieldDescriptor.TYPE_BOOL: (0, "u1")}
_PAYLOAD_SIZE = {"<f8": 8, "<f4": 4, "u1": 1}


@dataclass(frozen=True)
class MapPayloads:
    """What the typed conversion takes from the map features: kind ("" where unset) and id of each, in record
    order; the rest in record order within each kind."""

    kinds: list[str]
    ids: list[int]
    shapes: dict[str, list[np.ndarray]]  # kind → (P, 3) float64 points of each feature
    lane_scalars: list[list]  # [types, speed limits, interpolating]
    types: dict[str, list[int]]  # road_line / road_edge → type of each
    entry_lanes: list[tuple[int, ...]]
    exit_lanes: list[tuple[int, ...]]
    links: list[tuple[tuple, tuple, tuple, tuple]]  # `decode._lane_links` of each lane


def key(message: type[Message], field: str, wire_type: int) -> int:
    """The key byte of a field (one byte for field numbers below 16, which all used here are)."""
    return message.DESCRIPTOR.fields_by_name[field].number << 3 | wire_type


def _columns(message: type[Message], names: Sequence[str]) -> dict[int, tuple[int, str]]:
    """Key byte → (column, payload dtype) of the named fixed-size scalar fields of a message."""
    fields = message.DESCRIPTOR.fields_by_name
    out = {}
    for column, name in enumerate(names):
        wire_type, dtype = _WIRE[fields[name].type]
        out[key(message, name, wire_type)] = (column, dtype)
    return out


_STATE_COLUMNS = _columns(pb.ObjectState, STATE_FIELDS)


def _column_dtype(dtype: str) -> type | str:
    """What a field read as ``dtype`` is kept as: its wire type, a bool as bool."""
    return bool if dtype == "u1" else dtype


STATE_DTYPES = tuple(_column_dtype(dtype) for _, dtype in sorted(_STATE_COLUMNS.values()))
_STATES_KEY = key(pb.Track, "states", 2)
_TRACKS_KEY = key(pb.Scenario, "tracks", 2)
_POINT_SIZE = 3 * 9  # x, y and z, each a key byte and a double
# A polyline entry holding such a point: its key byte, its length byte, then the point.
_POINT_ENTRY = np.dtype([("key", "u1"), ("size", "u1"), ("x_key", "u1"), ("x", "<f8"), ("y_key", "u1"), ("y", "<f8"),
                         ("z_key", "u1"), ("z", "<f8")])
_POINT_KEYS = {axis: key(pb.MapPoint, axis, 1) for axis in "xyz"}


def _key_class(wire_type: int) -> bytes:
    """Regex character class of the one-byte keys (fields 1-15) of a wire type."""
    return b"[%s]" % b"".join(b"\\x%02x" % (number << 3 | wire_type) for number in range(1, 16))


# A run of varint, 64-bit and 32-bit fields with one-byte keys: skipped in C, where most walks end.
_SCALAR_RUN = re.compile(b"(?:%s[\\x80-\\xff]{0,9}[\\x00-\\x7f]|%s[\\x00-\\xff]{8}|%s[\\x00-\\xff]{4})*"
                         % (_key_class(0), _key_class(1), _key_class(5)))


def _skip_field(data: bytes, pos: int) -> int:
    """Where the field at ``pos`` ends; -1 for a group (not skipped here)."""
    tag, pos = read_varint(data, pos) if data[pos] & 0x80 else (data[pos], pos + 1)
    wire_type = tag & 7
    if wire_type == 0:
        return read_varint(data, pos)[1]
    if wire_type == 2:
        size, pos = read_varint(data, pos)
        return pos + size
    return pos + 8 if wire_type == 1 else pos + 4 if wire_type == 5 else -1


def _field_offset(data: bytes, key: int, start: int, end: int) -> int | None:
    """Offset of the first field with the one-byte length-delimited ``key`` in the message data[start:end]."""
    pos = _SCALAR_RUN.match(data, start, end).end()
    while 0 <= pos < end:
        if data[pos] == key:
            return pos
        pos = _skip_field(data, pos)
    return None


def _entry_spans(data: bytes, key: int, count: int) -> list[tuple[int, int]] | None:
    """Payload (start, end) of the first ``count`` fields with the one-byte length-delimited ``key`` in the message
    ``data``, walked field by field up to the last of them (mostly a few steps: runs of scalars are skipped in C);
    None where there are fewer."""
    spans = []
    pos = 0
    try:
        while len(spans) < count:
            pos = _SCALAR_RUN.match(data, pos).end()
            if data[pos] == key:
                size, start = read_varint(data, pos + 1)
                spans.append((start, start + size))
            pos = _skip_field(data, pos)
            if pos < 0:
                return None
    except IndexError:  # the end of the message, before ``count`` of them
        return None
    return spans


def _records(buf: np.ndarray, dtype: np.dtype, offsets: np.ndarray) -> np.ndarray:
    """The ``dtype`` records that start at the byte ``offsets`` of ``buf`` (copied out: any alignment)."""
    if not len(offsets):
        return np.zeros(0, dtype)
    return sliding_window_view(buf, dtype.itemsize)[offsets].view(dtype)[:, 0]


def _layout(data: bytes, columns: dict[int, tuple[int, str]]) -> list[tuple[int, int, str]]:
    """[(key offset, column, dtype)] of one flat message, walked field by field; [] on any other field or a repeat."""
    fields: list[tuple[int, int, str]] = []
    pos = 0
    while pos < len(data):
        column, dtype = columns.get(data[pos], (-1, ""))
        if column < 0 or any(c == column for _, c, _ in fields):
            return []
        fields.append((pos, column, dtype))
        pos += 1 + _PAYLOAD_SIZE[dtype]
    return fields if pos == len(data) else []


def _flat_columns(buf: np.ndarray, starts: np.ndarray, sizes: np.ndarray,
                  columns: dict[int, tuple[int, str]]) -> list[np.ndarray] | None:
    """The C fields of R serialized flat messages, a (R,) array each in its wire type (a bool as bool; absent
    fields are 0); None if one is not flat.

    Messages are read a layout at a time: the first one left is walked in Python, then every message of
    its size with the same key bytes at the same offsets (and one-byte bools) is read with that layout as
    a numpy structured array, each field written straight into its column (memory traffic, not Python,
    bounds this: no float64 table between).
    """
    out = [np.zeros(len(starts), _column_dtype(dtype)) for _, dtype in sorted(columns.values())]
    todo = np.flatnonzero(sizes)  # empty messages keep their zeros
    while todo.size:
        start, size = int(starts[todo[0]]), int(sizes[todo[0]])
        layout = _layout(buf[start:start + size].tobytes(), columns)
        if not layout:
            return None
        record = np.dtype({
            "names": [f"{part}{c}" for _, c, _ in layout for part in "kv"],
            "formats": [f for _, _, dtype in layout for f in ("u1", dtype)],
            "offsets": [o for offset, _, _ in layout for o in (offset, offset + 1)],
            "itemsize": size,
        })
        picked = sizes[todo] == size
        raw = sliding_window_view(buf, size)[starts[todo[picked]]]
        # The same key bytes at the same offsets, and one-byte bools, checked for all of them at once.
        keys = [offset for offset, _, _ in layout]
        same = (raw[:, keys] == buf[start + np.array(keys)]).all(axis=1)
        bools = [offset + 1 for offset, _, dtype in layout if dtype == "u1"]
        if bools:
            same &= (raw[:, bools] < 0x80).all(axis=1)
        fields = raw.view(record)[:, 0]
        picked[picked] = same
        if not same.all():
            fields = fields[same]
        rows = todo[picked]
        target = slice(None) if len(rows) == len(starts) else rows  # in place where they are all of them
        for _, column, _ in layout:
            out[column][target] = fields[f"v{column}"]
        todo = todo[~picked]
    return out


def state_table(data: bytes, num_tracks: int, num_steps: int) -> list[np.ndarray] | None:
    """`decode._state_columns` read from the serialized tracks of the Scenario ``data``: an (N, S) array per
    `STATE_FIELDS` field; None if they are not laid out as checked here."""
    spans = _entry_spans(data, _TRACKS_KEY, num_tracks)
    if spans is None:
        return None
    firsts = [_field_offset(data, _STATES_KEY, start, end) for start, end in spans]
    if None in firsts:
        return None
    buf = np.frombuffer(data, np.uint8)
    # A track's states are consecutive (key, one-byte length, payload) entries: step all tracks at once, from
    # length byte to length byte.
    length_at = np.empty((num_steps, num_tracks), np.int64)
    pos = np.array(firsts, np.int64) + 1
    try:
        for step in range(num_steps):
            length_at[step] = pos
            pos += buf[pos]
            pos += 2
    except IndexError:
        return None
    if ((pos - 1 > [end for _, end in spans]).any() or (buf[length_at - 1] != _STATES_KEY).any()
            or (buf[length_at] >= 0x80).any()):
        return None
    length_at = length_at.T.ravel()
    columns = _flat_columns(buf, length_at + 1, buf[length_at].astype(np.int64), _STATE_COLUMNS)
    return None if columns is None else [column.reshape(num_tracks, num_steps) for column in columns]


def _point_entries(entries: np.ndarray, keys: np.ndarray | int) -> np.ndarray:
    """Which `_POINT_ENTRY` records are entries with ``keys`` that hold a 27-byte (x, y, z) point."""
    ok = (entries["key"] == keys) & (entries["size"] == _POINT_SIZE)
    for axis, key in _POINT_KEYS.items():
        ok &= entries[f"{axis}_key"] == key
    return ok


def polylines(blobs: Sequence[bytes], keys: Sequence[int], counts: Sequence[int]) -> list[np.ndarray] | None:
    """(P, 3) float64 points of the repeated MapPoint field (``keys``, ``counts`` points) of serialized messages.

    A message's points are consecutive entries, so where each is the 27-byte (x, y, z) form, its block
    of entries is an array of `_POINT_ENTRY` records; every key and length byte is checked. None if any
    message's points are otherwise.
    """
    blocks = []
    for blob, key, count in zip(blobs, keys, counts, strict=True):
        first = _field_offset(blob, key, 0, len(blob)) if count else 0
        if first is None or first + count * _POINT_ENTRY.itemsize > len(blob):
            return None
        blocks.append(blob[first:first + count * _POINT_ENTRY.itemsize])
    data = b"".join(blocks)
    entries = np.frombuffer(data, _POINT_ENTRY)
    per_message = np.array(counts, np.int64)
    if not _point_entries(entries, np.repeat(np.array(keys, np.uint8), per_message)).all():
        return None
    # x, y and z of every entry, evenly spaced, copied out in one go.
    x = entries["x"]
    points = as_strided(x, (len(x), 3), (x.strides[0], _POINT_ENTRY.fields["y"][1] - _POINT_ENTRY.fields["x"][1]),
                        writeable=False).copy()
    return split_array(points, per_message)


# LaneNeighbor and BoundarySegment are made of varints only (keys, values, lengths). Fully set, they are
# token rows with the keys at the even places: a segment is 8 tokens, a neighbour a 10-token head
# (fields 1-5) then one 10-token row (key, length, segment) per boundary.
_SEGMENT_KEYS = [key(pb.BoundarySegment, f, 0)
                 for f in ("lane_start_index", "lane_end_index", "boundary_feature_id", "boundary_type")]
_NEIGHBOR_KEYS = [key(pb.LaneNeighbor, f, 0) for f in
                  ("feature_id", "self_start_index", "self_end_index", "neighbor_start_index", "neighbor_end_index")]
_NESTED_SEGMENT_KEYS = [key(pb.LaneNeighbor, "boundaries", 2), *_SEGMENT_KEYS]
# boundary_type is a closed enum: the parser keeps an unknown value as an unknown field, so a value read
# here must be a known one.
_ROAD_LINE_TYPES = list(pb.RoadLine.RoadLineType.values())
_VARINT_LIMITS = np.array([1 << 7 * k for k in range(1, 10)], np.uint64)


def _varints(messages: Sequence[bytes]) -> tuple[np.ndarray, np.ndarray] | None:
    """The varints the concatenated ``messages`` consist of (uint64), and the index of each message's first.

    None unless every message is a nonempty whole number of minimally encoded varints of at most 10 bytes
    (so that a token's size follows from its value).
    """
    sizes = np.fromiter(map(len, messages), np.int64, len(messages))
    if not sizes.all():
        return None
    if not len(messages):
        return np.zeros(0, np.uint64), np.zeros(0, np.int64)
    buf = np.frombuffer(b"".join(messages), np.uint8)
    ends = np.flatnonzero(buf < 0x80) + 1
    starts = np.concatenate([[0], ends[:-1]])
    message_starts = np.cumsum(sizes) - sizes
    first = np.searchsorted(starts, message_starts)
    lengths = ends - starts
    if (not len(ends) or ends[-1] != len(buf) or lengths.max() > 10 or (buf[ends[lengths > 1] - 1] == 0).any()
            or (first >= len(starts)).any() or (starts[first] != message_starts).any()):
        return None
    shift = (np.arange(len(buf)) - np.repeat(starts, lengths)).astype(np.uint64) * np.uint64(7)
    return np.add.reduceat((buf & 0x7F).astype(np.uint64) << shift, starts), first


def _int32(values: np.ndarray) -> bool:
    """Whether int64 ``values`` all fit an int32 field (the parser would cut a wider varint to 32 bits)."""
    return bool(((values >= -(1 << 31)) & (values < 1 << 31)).all())


def _segments(rows: np.ndarray) -> list[BoundarySegment] | None:
    """BoundarySegments from (K, 8) token rows; None unless each is a fully set segment."""
    values = rows[:, 1::2].view(np.int64)
    if (not (rows[:, ::2] == _SEGMENT_KEYS).all() or not np.isin(rows[:, 7], _ROAD_LINE_TYPES).all()
            or not _int32(values[:, :2])):
        return None
    return build_tuples(BoundarySegment, *values.T.tolist())


def _link_messages(messages: Sequence[bytes], num_neighbors: int) -> list[LaneNeighbor | BoundarySegment] | None:
    """A LaneNeighbor for each of the first ``num_neighbors`` serialized messages, then a BoundarySegment for
    each of the rest, their varints read in one go; None unless each, and each boundary of a neighbour, is
    fully set."""
    tokens = _varints(messages)
    if tokens is None:
        return None
    values, firsts = tokens
    boundaries = len(messages) - num_neighbors
    heads_end = int(firsts[num_neighbors]) if boundaries else len(values)
    heads, own = firsts[:num_neighbors], values[heads_end:]
    if (heads_end % 10 or (heads % 10).any() or len(own) != 8 * boundaries
            or (firsts[num_neighbors:] - heads_end != 8 * np.arange(boundaries)).any()):
        return None
    rows, heads = values[:heads_end].reshape(-1, 10), heads // 10
    nested = np.ones(len(rows), bool)
    nested[heads] = False
    head_values = rows[heads, 1::2].view(np.int64)
    # A nested segment's length token must cover exactly its 8 tokens: nothing else hides inside it.
    sizes = np.searchsorted(_VARINT_LIMITS, rows[nested, 2:], side="right").sum(axis=1) + 8
    if (not (rows[heads, ::2] == _NEIGHBOR_KEYS).all() or not (rows[nested, ::2] == _NESTED_SEGMENT_KEYS).all()
            or (rows[nested, 1] != sizes).any() or not _int32(head_values[:, 1:])):
        return None
    segments = _segments(np.concatenate([rows[nested, 2:], own.reshape(-1, 8)]))
    if segments is None:
        return None
    inner = len(rows) - len(heads)
    segment_counts = (np.diff(np.append(heads, len(rows))) - 1).tolist()
    neighbors = build_tuples(LaneNeighbor, *head_values.T.tolist(), split(segments[:inner], segment_counts))
    return neighbors + segments[inner:]


# Lanes are read in one parse of their payloads concatenated (a message's repeated fields are appended), each
# followed by `_LANE_END`: an unpacked entry and exit lane _LANE_END_ID, which a lane's own must differ from, and
# an empty entry of each link field, which a fully set neighbour or boundary never is.
_LANE_END_ID = -0x5C0AD0E57A110000


def _lane_end() -> bytes:
    """`_LANE_END`: the two varint entries (_LANE_END_ID as an int64 is written), then the empty links."""
    varint, value = bytearray(), _LANE_END_ID % (1 << 64)
    while value >> 7:
        varint.append(value & 0x7F | 0x80)
        value >>= 7
    varint.append(value)
    return (b"".join(bytes([key(pb.LaneCenter, name, 0)]) + varint for name in ("entry_lanes", "exit_lanes"))
            + b"".join(bytes([key(pb.LaneCenter, name, 2), 0]) for name in _LINK_FIELDS))


_LANE_END = _lane_end()


def lane_tails(blobs: Sequence[bytes]) -> tuple[list[tuple], list[tuple], list[tuple] | None] | None:
    """(entry_lanes, exit_lanes, `decode._lane_links`) of each serialized lane, the links None unless all of them
    are fully set; None where the end marks do not part the lanes (one is among a lane's own)."""
    lanes = len(blobs)
    view = VIEWS["LaneTail"].FromString(_LANE_END.join([*blobs, b""]))
    entry_lanes, exit_lanes, *links = _LANE_TAIL(view)
    refs = []
    for values in (entry_lanes, exit_lanes):
        values = tuple(values)
        marks = np.flatnonzero(np.fromiter(values, np.int64, len(values)) == _LANE_END_ID).tolist()
        if len(marks) != lanes:
            return None
        refs.append(list(map(values.__getitem__, map(slice, [0, *(m + 1 for m in marks)], marks))))
    # The four link fields one after another, each lane's entries of a field closed by an empty one.
    entries = [*links[0], *links[1], *links[2], *links[3]]
    sizes = np.fromiter(map(len, entries), np.int64, len(entries))
    marks = np.flatnonzero(sizes == 0)
    if len(marks) != 4 * lanes or (marks[lanes - 1::lanes] != np.cumsum(list(map(len, links))) - 1).any():
        return None
    counts = np.diff(marks, prepend=-1) - 1  # (4 L,) entries of each field of each lane
    kept = list(compress(entries, sizes))
    read = _link_messages(kept, int(counts[:2 * lanes].sum()))
    if read is None:
        return (*refs, None)
    parts = split(read, counts.tolist())
    return (*refs, list(zip(parts[:lanes], parts[lanes:2 * lanes], parts[2 * lanes:3 * lanes], parts[3 * lanes:],
                            strict=True)))


# A fully set lane state is its lane's key and varint, then this tail: the state's key and one byte,
# then the stop point's entry.
_LANE_KEY = key(pb.TrafficSignalLaneState, "lane", 0)
_LANE_STATE_TAIL = np.dtype([("state_key", "u1"), ("state", "u1"), *_POINT_ENTRY.descr])
_STATE_KEY = key(pb.TrafficSignalLaneState, "state", 0)
_STOP_POINT_KEY = key(pb.TrafficSignalLaneState, "stop_point", 2)
# State is a closed enum, as boundary_type: whether each byte value is one of it.
_SIGNAL_STATES = np.isin(np.arange(256), pb.TrafficSignalLaneState.State.values())
_VARINT_SHIFTS = np.arange(0, 70, 7, dtype=np.uint64)


def lane_state_table(blobs: Sequence[bytes]) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """`decode._lane_state_rows` read from the serialized lane states; None unless each is fully set, in field order."""
    sizes = np.fromiter(map(len, blobs), np.int64, len(blobs))
    ends = np.cumsum(sizes)
    starts = ends - sizes
    lane_bytes = sizes - 1 - _LANE_STATE_TAIL.itemsize
    if ((lane_bytes < 1) | (lane_bytes > 10)).any():
        return None
    buf = np.frombuffer(b"".join(blobs), np.uint8)
    tail = _records(buf, _LANE_STATE_TAIL, ends - _LANE_STATE_TAIL.itemsize)
    width = np.arange(lane_bytes.max(initial=1))  # as many bytes as the longest lane varint
    digits = buf[np.minimum(starts[:, None] + 1 + width, len(buf) - 1)]  # the lane varint, and more
    in_lane = width < lane_bytes[:, None]
    continued = width < lane_bytes[:, None] - 1
    if not ((buf[starts] == _LANE_KEY).all() and (tail["state_key"] == _STATE_KEY).all()
            and _SIGNAL_STATES[tail["state"]].all() and _point_entries(tail, _STOP_POINT_KEY).all()
            and ((digits >= 0x80) == continued)[in_lane].all()):
        return None
    lanes = ((digits & 0x7F).astype(np.uint64) << _VARINT_SHIFTS[:len(width)]) * in_lane
    points = np.stack([tail["x"], tail["y"], tail["z"]], axis=1)
    return lanes.sum(axis=1, dtype=np.uint64).view(np.int64), tail["state"].astype(np.int8), points

