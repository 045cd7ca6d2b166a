"""Scenario protos (bytes) → typed `Scenario`, and typed `Scenario` → proto bytes.

`decode_scenario` raises `RecordError` for records that cannot be a usable Scenario and lists
non-fatal oddities (single-point lanes, dangling lane references, validity gaps) in
`Scenario.issues`, each naming the file and record.

Reading a parsed proto attribute by attribute (about 0.1 µs each) made typed conversion some 25x the
parse of a real scenario, so its bulk (track states, map points, lane neighbours and boundaries, signal
reports) is read with numpy from the record's own bytes instead. View messages (`_VIEWS`) hand over those
sub-messages' wire bytes, located by the C parser; they may be laid out in any valid way, so each bulk
reader checks every byte it relies on: where a check fails it returns None and the caller reads that part
field by field, with the same result.
"""

from __future__ import annotations

import gc
import os
import re
from collections import deque
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import fields
from itertools import accumulate, repeat
from operator import attrgetter, methodcaller
from pathlib import Path
from typing import TypeVar

import numpy as np
from google.protobuf import descriptor_pb2, descriptor_pool, message_factory
from google.protobuf.descriptor import FieldDescriptor
from google.protobuf.message import DecodeError, Message
from numpy.lib.stride_tricks import sliding_window_view

from converters.errors import RecordError
from converters.womd.proto import scenario_pb2 as pb
from converters.womd.tfrecord import TFRecordFile
from converters.womd.types import (
    BoundarySegment,
    Lane,
    LaneNeighbor,
    ObjectType,
    PolygonFeature,
    RequiredPrediction,
    RoadEdge,
    RoadLine,
    Scenario,
    SignalTable,
    StopSign,
    Tracks,
)

_STATE_FIELDS = ("center_x", "center_y", "center_z", "length", "width", "height", "heading",
                 "velocity_x", "velocity_y", "valid")
_POLYGON_KINDS = ("crosswalk", "speed_bump", "driveway")
_STATE_VALUES = attrgetter(*_STATE_FIELDS)  # one C call a state instead of ten getattr
_XYZ = attrgetter("x", "y", "z")
_LANE_VALUES = attrgetter("type", "speed_limit_mph", "interpolating", "entry_lanes", "exit_lanes")
_FEATURE_KIND = methodcaller("WhichOneof", "feature_data")
_ID = attrgetter("id")

T = TypeVar("T")


def _read_varint(data: bytes, pos: int) -> tuple[int, int]:
    value = shift = 0
    while pos < len(data):
        byte = data[pos]
        pos += 1
        value |= (byte & 0x7F) << shift
        if not byte & 0x80:
            return value, pos
        shift += 7
    raise IndexError("varint runs past the end")


def _looks_like_tf_example(data: bytes) -> bool:
    """tf.Example is Features(1){ map<string, Feature>(1) }: three nested field-1 messages, then a key."""
    try:
        pos = 0
        for _ in range(2):
            if data[pos] != 0x0A:
                return False
            _, pos = _read_varint(data, pos + 1)
        if data[pos] != 0x0A:
            return False
        key_len, pos = _read_varint(data, pos + 1)
        key = data[pos:pos + key_len]
        return 0 < key_len == len(key) and key.isascii() and key.decode().isprintable()
    except (IndexError, UnicodeDecodeError):
        return False


def _build(cls: type[T], *columns: Sequence) -> list[T]:
    """Instances of the frozen, slotted dataclass ``cls``, its fields (in order) taken from ``columns``.

    The generated __init__ runs a Python frame and an object.__setattr__ per field; setting the slots
    through their descriptors from map() is about 2x faster for the thousands of map objects of a
    scenario, with the same result (the types have no __post_init__).
    """
    objects = list(map(object.__new__, repeat(cls, len(columns[0]))))
    for field, values in zip(fields(cls), columns, strict=True):
        deque(map(getattr(cls, field.name).__set__, objects, values), maxlen=0)
    return objects


def _transpose(rows: Sequence[Sequence], width: int) -> list[list]:
    """The ``width`` columns of ``rows``, also when there are none."""
    return [list(column) for column in zip(*rows, strict=True)] or [[] for _ in range(width)]


def _split(items: Sequence[T], counts: Sequence[int]) -> list[tuple[T, ...]]:
    """``items`` cut into consecutive tuples of ``counts`` items each."""
    ends = list(accumulate(counts))
    return [tuple(items[a:b]) for a, b in zip([0, *ends], ends, strict=False)]


# --- field-by-field readers (the reference, and the fallback of the bulk readers) ------------------------

def _points(points) -> np.ndarray:
    """Repeated MapPoint → (P, 3) float64."""
    if not points:
        return np.zeros((0, 3), np.float64)
    return np.array(list(map(_XYZ, points)), np.float64)


def _boundaries(segments) -> tuple[BoundarySegment, ...]:
    return tuple(BoundarySegment(b.lane_start_index, b.lane_end_index, b.boundary_feature_id, b.boundary_type)
                 for b in segments)


def _neighbors(neighbors) -> tuple[LaneNeighbor, ...]:
    return tuple(
        LaneNeighbor(n.feature_id, n.self_start_index, n.self_end_index, n.neighbor_start_index,
                     n.neighbor_end_index, _boundaries(n.boundaries))
        for n in neighbors
    )


def _state_rows(proto: pb.Scenario, num_steps: int) -> np.ndarray:
    """(N, S, 10) float64 table of every track state, in `_STATE_FIELDS` order."""
    table = np.zeros((len(proto.tracks), num_steps, len(_STATE_FIELDS)), np.float64)
    for i, track in enumerate(proto.tracks):
        if num_steps:
            table[i] = list(map(_STATE_VALUES, track.states))
    return table


def _lane_links(lane: pb.LaneCenter) -> tuple[tuple, tuple, tuple, tuple]:
    """(left_neighbors, right_neighbors, left_boundaries, right_boundaries) of a lane."""
    return (_neighbors(lane.left_neighbors), _neighbors(lane.right_neighbors),
            _boundaries(lane.left_boundaries), _boundaries(lane.right_boundaries))


def _lane_state_rows(proto: pb.Scenario) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(lane, state, stop point) of every signal report, steps in order."""
    reports = [(ls.lane, ls.state, *_XYZ(ls.stop_point)) for dms in proto.dynamic_map_states for ls in dms.lane_states]
    lanes = np.array([r[0] for r in reports], np.int64)
    states = np.array([r[1] for r in reports], np.int8)
    return lanes, states, np.array([r[2:] for r in reports], np.float64).reshape(-1, 3)


# --- bulk readers over wire bytes ---------------------------------------------------------------------------

def _views(specs: dict[str, tuple[type[Message], dict[str, str | None]]]) -> dict[str, type[Message]]:
    """Message classes that read chosen fields of WOMD messages as their wire bytes, located by the C parser.

    ``specs``: view name → (the message it reads, {field: None or a view name}). None reads the field as
    repeated bytes: each entry's payload, in record order. A view name reads it as that view, one singular
    message: protobuf merges every entry into it, which parses their payloads concatenated, so the repeated
    bytes of that view collect the payloads of all entries, in record order.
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
            else:
                view.field.add(name=field, number=number, type=kind.TYPE_MESSAGE, label=kind.LABEL_OPTIONAL,
                               type_name=f".scorp_bytes_view.{of}")
    pool = descriptor_pool.DescriptorPool()
    pool.Add(file)
    return {name: message_factory.GetMessageClass(pool.FindMessageTypeByName(f"scorp_bytes_view.{name}"))
            for name in specs}


_KINDS = ("lane", "road_line", "road_edge", "stop_sign", *_POLYGON_KINDS)
_LINK_FIELDS = ("left_neighbors", "right_neighbors", "left_boundaries", "right_boundaries")
_LINKS = attrgetter(*_LINK_FIELDS)
_VIEWS = _views({
    "Scenario": (pb.Scenario, {"tracks": None, "dynamic_map_states": "LaneStates", "map_features": "FeatureData"}),
    "LaneStates": (pb.DynamicMapState, {"lane_states": None}),
    "FeatureData": (pb.MapFeature, dict.fromkeys(_KINDS)),
    "LaneLinks": (pb.LaneCenter, dict.fromkeys(_LINK_FIELDS)),
})

# numpy dtype of the payload of each supported scalar type; a bool is a varint, one byte when canonical.
_WIRE = {FieldDescriptor.TYPE_DOUBLE: (1, "<f8"), FieldDescriptor.TYPE_FLOAT: (5, "<f4"),
         FieldDescriptor.TYPE_BOOL: (0, "u1")}
_PAYLOAD_SIZE = {"<f8": 8, "<f4": 4, "u1": 1}


def _key(message: type[Message], field: str, wire_type: int) -> int:
    """The key byte of a field (one byte for field numbers below 16, which all used here are)."""
    return message.DESCRIPTOR.fields_by_name[field].number << 3 | wire_type


def _columns(message: type[Message], names: Sequence[str]) -> dict[int, tuple[int, str]]:
    """Key byte → (column, payload dtype) of the named fixed-size scalar fields of a message."""
    fields = message.DESCRIPTOR.fields_by_name
    out = {}
    for column, name in enumerate(names):
        wire_type, dtype = _WIRE[fields[name].type]
        out[_key(message, name, wire_type)] = (column, dtype)
    return out


_STATE_COLUMNS = _columns(pb.ObjectState, _STATE_FIELDS)
_STATES_KEY = _key(pb.Track, "states", 2)
_POINT_SIZE = 3 * 9  # x, y and z, each a key byte and a double
# A polyline entry holding such a point: its key byte, its length byte, then the point.
_POINT_ENTRY = np.dtype([("key", "u1"), ("size", "u1"), ("x_key", "u1"), ("x", "<f8"), ("y_key", "u1"), ("y", "<f8"),
                         ("z_key", "u1"), ("z", "<f8")])
_POINT_KEYS = {axis: _key(pb.MapPoint, axis, 1) for axis in "xyz"}


def _key_class(wire_type: int) -> bytes:
    """Regex character class of the one-byte keys (fields 1-15) of a wire type."""
    return b"[%s]" % b"".join(b"\\x%02x" % (number << 3 | wire_type) for number in range(1, 16))


# A run of varint, 64-bit and 32-bit fields with one-byte keys: skipped in C, where most walks end.
_SCALAR_RUN = re.compile(b"(?:%s[\\x80-\\xff]{0,9}[\\x00-\\x7f]|%s[\\x00-\\xff]{8}|%s[\\x00-\\xff]{4})*"
                         % (_key_class(0), _key_class(1), _key_class(5)))


def _field_offset(data: bytes, key: int, start: int, end: int) -> int | None:
    """Offset of the first field with the one-byte length-delimited ``key`` in the message data[start:end]."""
    pos = _SCALAR_RUN.match(data, start, end).end()
    while pos < end:
        tag = data[pos]
        if tag == key:
            return pos
        tag, pos = _read_varint(data, pos) if tag & 0x80 else (tag, pos + 1)
        wire_type = tag & 7
        if wire_type == 0:
            _, pos = _read_varint(data, pos)
        elif wire_type == 2:
            size, pos = _read_varint(data, pos)
            pos += size
        elif wire_type in (1, 5):
            pos += 8 if wire_type == 1 else 4
        else:
            return None
    return None


def _records(buf: np.ndarray, dtype: np.dtype, offsets: np.ndarray) -> np.ndarray:
    """The ``dtype`` records that start at the byte ``offsets`` of ``buf`` (copied out: any alignment)."""
    if not len(offsets):
        return np.zeros(0, dtype)
    return sliding_window_view(buf, dtype.itemsize)[offsets].view(dtype)[:, 0]


def _layout(data: bytes, start: int, end: int, columns: dict[int, tuple[int, str]]) -> list[tuple[int, int, str]]:
    """[(key offset, column, dtype)] of one flat message, walked field by field; [] on any other field or a repeat."""
    fields: list[tuple[int, int, str]] = []
    pos = start
    while pos < end:
        column, dtype = columns.get(data[pos], (-1, ""))
        if column < 0 or any(c == column for _, c, _ in fields):
            return []
        fields.append((pos - start, column, dtype))
        pos += 1 + _PAYLOAD_SIZE[dtype]
    return fields if pos == end else []


def _flat_table(data: bytes, starts: np.ndarray, sizes: np.ndarray,
                columns: dict[int, tuple[int, str]]) -> np.ndarray | None:
    """(R, C) float64 fields of R serialized flat messages (absent fields are 0); None if one is not flat.

    Messages are read a layout at a time: the first one left is walked in Python, then every message of
    its size with the same key bytes at the same offsets (and one-byte bools) is read with that layout as
    a numpy structured array.
    """
    buf = np.frombuffer(data, np.uint8)
    table = np.zeros((len(starts), len(columns)), np.float64)
    todo = np.flatnonzero(sizes)  # empty messages keep their zeros
    while todo.size:
        start, size = int(starts[todo[0]]), int(sizes[todo[0]])
        layout = _layout(data, start, start + size, columns)
        if not layout:
            return None
        record = np.dtype({
            "names": [f"{part}{c}" for _, c, _ in layout for part in "kv"],
            "formats": [f for _, _, dtype in layout for f in ("u1", dtype)],
            "offsets": [o for offset, _, _ in layout for o in (offset, offset + 1)],
            "itemsize": size,
        })
        picked = sizes[todo] == size
        fields = _records(buf, record, starts[todo[picked]])
        same = np.ones(len(fields), bool)
        for offset, column, dtype in layout:
            same &= fields[f"k{column}"] == data[start + offset]
            if dtype == "u1":
                same &= fields[f"v{column}"] < 0x80
        picked[picked] = same
        if not same.all():
            fields = fields[same]
        for _, column, _ in layout:
            table[todo[picked], column] = fields[f"v{column}"]
        todo = todo[~picked]
    return table


def _state_table(blobs: Sequence[bytes], num_steps: int) -> np.ndarray | None:
    """`_state_rows` read from the serialized tracks; None if they are not laid out as checked here."""
    data = b"".join(blobs)
    ends = list(accumulate(map(len, blobs)))
    firsts = []
    for start, end in zip([0, *ends], ends, strict=False):
        first = _field_offset(data, _STATES_KEY, start, end)
        if first is None:
            return None
        firsts.append(first)
    buf = np.frombuffer(data, np.uint8)
    # A track's states are consecutive (key, one-byte length, payload) entries: step all tracks at once.
    keys = np.empty((num_steps, len(blobs)), np.int64)
    pos = np.array(firsts, np.int64)
    try:
        for step in range(num_steps):
            keys[step] = pos
            pos += buf[pos + 1]
            pos += 2
    except IndexError:
        return None
    if (pos > ends).any() or (buf[keys] != _STATES_KEY).any() or (buf[keys + 1] >= 0x80).any():
        return None
    keys = keys.T.ravel()
    table = _flat_table(data, keys + 2, buf[keys + 1].astype(np.int64), _STATE_COLUMNS)
    return None if table is None else table.reshape(len(blobs), num_steps, len(_STATE_FIELDS))


def _point_entries(entries: np.ndarray, keys: np.ndarray | int) -> np.ndarray:
    """Which `_POINT_ENTRY` records are entries with ``keys`` that hold a 27-byte (x, y, z) point."""
    ok = (entries["key"] == keys) & (entries["size"] == _POINT_SIZE)
    for axis, key in _POINT_KEYS.items():
        ok &= entries[f"{axis}_key"] == key
    return ok


def _polylines(blobs: Sequence[bytes], keys: Sequence[int], counts: Sequence[int]) -> list[np.ndarray] | None:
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
    entries = np.frombuffer(b"".join(blocks), _POINT_ENTRY)
    per_message = np.array(counts, np.int64)
    if not _point_entries(entries, np.repeat(np.array(keys, np.uint8), per_message)).all():
        return None
    points = np.stack([entries["x"], entries["y"], entries["z"]], axis=1)
    bounds = np.cumsum(per_message).tolist()
    return [points[a:b] for a, b in zip([0, *bounds], bounds, strict=False)]


# LaneNeighbor and BoundarySegment are made of varints only (keys, values, lengths). Fully set, they are
# token rows with the keys at the even places: a segment is 8 tokens, a neighbour a 10-token head
# (fields 1-5) then one 10-token row (key, length, segment) per boundary.
_SEGMENT_KEYS = [_key(pb.BoundarySegment, f, 0)
                 for f in ("lane_start_index", "lane_end_index", "boundary_feature_id", "boundary_type")]
_NEIGHBOR_KEYS = [_key(pb.LaneNeighbor, f, 0) for f in
                  ("feature_id", "self_start_index", "self_end_index", "neighbor_start_index", "neighbor_end_index")]
_NESTED_SEGMENT_KEYS = [_key(pb.LaneNeighbor, "boundaries", 2), *_SEGMENT_KEYS]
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
    return _build(BoundarySegment, *values.T.tolist())


def _segment_messages(messages: Sequence[bytes]) -> list[BoundarySegment] | None:
    """A BoundarySegment per serialized segment; None unless each is fully set."""
    tokens = _varints(messages)
    if tokens is None or len(tokens[0]) != 8 * len(messages) or (tokens[1] != 8 * np.arange(len(messages))).any():
        return None
    return _segments(tokens[0].reshape(-1, 8))


def _neighbor_messages(messages: Sequence[bytes]) -> list[LaneNeighbor] | None:
    """A LaneNeighbor per serialized neighbour; None unless each, and each of its boundaries, is fully set."""
    tokens = _varints(messages)
    if tokens is None or len(tokens[0]) % 10 or (tokens[1] % 10).any():
        return None
    rows, heads = tokens[0].reshape(-1, 10), tokens[1] // 10
    nested = np.ones(len(rows), bool)
    nested[heads] = False
    head_values = rows[heads, 1::2].view(np.int64)
    # A nested segment's length token must cover exactly its 8 tokens: nothing else hides inside it.
    sizes = np.searchsorted(_VARINT_LIMITS, rows[nested, 2:], side="right").sum(axis=1) + 8
    if (not (rows[heads, ::2] == _NEIGHBOR_KEYS).all() or not (rows[nested, ::2] == _NESTED_SEGMENT_KEYS).all()
            or (rows[nested, 1] != sizes).any() or not _int32(head_values[:, 1:])):
        return None
    segments = _segments(np.ascontiguousarray(rows[nested, 2:]))
    if segments is None:
        return None
    segment_counts = (np.diff(np.append(heads, len(rows))) - 1).tolist()
    return _build(LaneNeighbor, *head_values.T.tolist(), _split(segments, segment_counts))


def _lane_link_table(lanes: Sequence[pb.LaneCenter], blobs: Sequence[bytes]) -> list[tuple] | None:
    """`_lane_links` of the lanes, read from the varints of their serialized neighbours and boundaries."""
    if not lanes:
        return []
    # Concatenated messages parse as one, their repeated fields appended: all lanes' links in one call.
    links = _LINKS(_VIEWS["LaneLinks"].FromString(b"".join(blobs)))
    counts = [list(map(len, _LINKS(lane))) for lane in lanes]
    totals = [sum(column) for column in zip(*counts, strict=True)]
    if list(map(len, links)) != totals:
        return None
    neighbors = _neighbor_messages([*links[0], *links[1]])
    segments = _segment_messages([*links[2], *links[3]])
    if neighbors is None or segments is None:
        return None
    left_n, right_n, left_b, right_b = zip(*counts, strict=True)
    return list(zip(_split(neighbors, left_n), _split(neighbors[totals[0]:], right_n),
                    _split(segments, left_b), _split(segments[totals[2]:], right_b), strict=True))


# A fully set lane state is its lane's key and varint, then this tail: the state's key and one byte,
# then the stop point's entry.
_LANE_KEY = _key(pb.TrafficSignalLaneState, "lane", 0)
_LANE_STATE_TAIL = np.dtype([("state_key", "u1"), ("state", "u1"), *_POINT_ENTRY.descr])
_STATE_KEY = _key(pb.TrafficSignalLaneState, "state", 0)
_STOP_POINT_KEY = _key(pb.TrafficSignalLaneState, "stop_point", 2)
_SIGNAL_STATES = list(pb.TrafficSignalLaneState.State.values())  # a closed enum, as boundary_type
_VARINT_SHIFTS = np.arange(0, 70, 7, dtype=np.uint64)


def _lane_state_table(blobs: Sequence[bytes]) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """`_lane_state_rows` read from the serialized lane states; None unless each is fully set, in field order."""
    sizes = np.fromiter(map(len, blobs), np.int64, len(blobs))
    ends = np.cumsum(sizes)
    starts = ends - sizes
    lane_bytes = sizes - 1 - _LANE_STATE_TAIL.itemsize
    if ((lane_bytes < 1) | (lane_bytes > 10)).any():
        return None
    buf = np.frombuffer(b"".join(blobs), np.uint8)
    tail = _records(buf, _LANE_STATE_TAIL, ends - _LANE_STATE_TAIL.itemsize)
    digits = buf[np.minimum(starts[:, None] + 1 + np.arange(10), len(buf) - 1)]  # the lane varint, and more
    in_lane = np.arange(10) < lane_bytes[:, None]
    continued = np.arange(10) < lane_bytes[:, None] - 1
    if not ((buf[starts] == _LANE_KEY).all() and (tail["state_key"] == _STATE_KEY).all()
            and np.isin(tail["state"], _SIGNAL_STATES).all() and _point_entries(tail, _STOP_POINT_KEY).all()
            and ((digits >= 0x80) == continued)[in_lane].all()):
        return None
    lanes = ((digits & 0x7F).astype(np.uint64) << _VARINT_SHIFTS) * in_lane
    points = np.stack([tail["x"], tail["y"], tail["z"]], axis=1)
    return lanes.sum(axis=1, dtype=np.uint64).view(np.int64), tail["state"].astype(np.int8), points


# --- typed conversion ---------------------------------------------------------------------------------------

# Map feature kind → (field holding its points, key byte of that field).
_SHAPES = {
    "lane": ("polyline", _key(pb.LaneCenter, "polyline", 2)),
    "road_line": ("polyline", _key(pb.RoadLine, "polyline", 2)),
    "road_edge": ("polyline", _key(pb.RoadEdge, "polyline", 2)),
    "crosswalk": ("polygon", _key(pb.Crosswalk, "polygon", 2)),
    "speed_bump": ("polygon", _key(pb.SpeedBump, "polygon", 2)),
    "driveway": ("polygon", _key(pb.Driveway, "polygon", 2)),
}


def _tracks(proto: pb.Scenario, blobs: Sequence[bytes], num_steps: int) -> Tracks:
    for track in proto.tracks:
        if len(track.states) != num_steps:
            raise ValueError(f"track {track.id} has {len(track.states)} states, scenario has {num_steps} timestamps")
    table = _state_table(blobs, num_steps) if proto.tracks and num_steps else None
    if table is None:
        table = _state_rows(proto, num_steps)
    f32 = np.float32
    return Tracks(
        ids=np.array([t.id for t in proto.tracks], np.int64),
        object_type=np.array([t.object_type for t in proto.tracks], np.int8),
        x=table[..., 0].copy(), y=table[..., 1].copy(), z=table[..., 2].copy(),
        length=table[..., 3].astype(f32), width=table[..., 4].astype(f32), height=table[..., 5].astype(f32),
        heading=table[..., 6].astype(f32), vx=table[..., 7].astype(f32), vy=table[..., 8].astype(f32),
        valid=table[..., 9] > 0.5,
    )


def _signals(proto: pb.Scenario, blobs: Sequence[bytes], num_steps: int) -> SignalTable:
    """Signal reports by step and lane: lanes in order of first report, the last report of a lane in a step."""
    reports = _lane_state_table(blobs)
    lanes, states, points = _lane_state_rows(proto) if reports is None else reports
    counts = [len(dms.lane_states) for dms in proto.dynamic_map_states]
    lane_ids, first, inverse = np.unique(lanes, return_index=True, return_inverse=True)
    by_first = np.argsort(first)
    column = np.empty_like(by_first)
    column[by_first] = np.arange(len(by_first))
    cells = np.repeat(np.arange(len(counts)), counts) * len(lane_ids) + column[inverse]
    last = len(cells) - 1 - np.unique(cells[::-1], return_index=True)[1]
    table = np.zeros((max(num_steps, len(counts)), len(lane_ids)), np.int8)
    observed = np.zeros(table.shape, bool)
    table.flat[cells[last]] = states[last]
    observed.flat[cells[last]] = True
    return SignalTable(lane_ids=lane_ids[by_first], states=table, observed=observed,
                       stop_points=points[first[by_first]])


def _validity_gaps(tracks: Tracks) -> list[str]:
    valid = tracks.valid
    if not valid.size:
        return []
    steps = np.arange(valid.shape[1])
    first = valid.argmax(axis=1)
    last = valid.shape[1] - 1 - valid[:, ::-1].argmax(axis=1)
    holes = ~valid & (steps >= first[:, None]) & (steps <= last[:, None])  # invalid between first and last valid
    issues = []
    for i in np.flatnonzero(valid.any(axis=1) & holes.any(axis=1)).tolist():
        row = np.flatnonzero(holes[i])
        code = int(tracks.object_type[i])
        kind = ObjectType(code).name.lower() if code in ObjectType._value2member_map_ else "object"
        issues.append(f"track {tracks.ids[i]} ({kind}) has validity gaps: {row.size} invalid steps "
                      f"between its first and last valid step ({int(row[0])}..{int(row[-1])})")
    return issues


def decode_scenario(data: bytes, source: str = "<bytes>", index: int = 0) -> Scenario:
    """Decode one serialized Scenario; raises RecordError naming ``source`` and ``index``."""
    if _looks_like_tf_example(data):
        raise RecordError(source, index, "record is a tf.Example (WOMD's flat 'tf_example' flavour), "
                                         "not a Scenario proto: use the 'scenario' flavour of the dataset")
    try:
        proto = pb.Scenario.FromString(data)
    except DecodeError as err:
        raise RecordError(source, index, f"not a Scenario proto ({err})") from None
    if not proto.timestamps_seconds and not proto.tracks and not proto.map_features:
        raise RecordError(source, index, "not a Scenario proto: no timestamps, tracks or map features")
    try:
        return _from_proto(proto, data, source, index)
    except ValueError as err:
        raise RecordError(source, index, f"scenario {proto.scenario_id!r}: {err}") from None


@contextmanager
def _gc_paused() -> Iterator[None]:
    """The cyclic collector off meanwhile: a decode makes thousands of acyclic objects, and the collections
    they would set off (some 10% of the decode) find nothing to free."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


@_gc_paused()
def _from_proto(proto: pb.Scenario, data: bytes, source: str, index: int) -> Scenario:
    """The typed Scenario of ``proto``, parsed from ``data``, whose bytes the bulk readers read."""
    where = f"{source}: record {index}"
    view = _VIEWS["Scenario"].FromString(data)
    num_steps = len(proto.timestamps_seconds)
    tracks = _tracks(proto, view.tracks, num_steps)
    n = tracks.num_tracks
    if proto.HasField("sdc_track_index") and not 0 <= proto.sdc_track_index < n:
        raise ValueError(f"sdc_track_index {proto.sdc_track_index} out of range for {n} tracks")
    for rp in proto.tracks_to_predict:
        if not 0 <= rp.track_index < n:
            raise ValueError(f"tracks_to_predict index {rp.track_index} out of range for {n} tracks")
    if not 0 <= proto.current_time_index < max(num_steps, 1):
        raise ValueError(f"current_time_index {proto.current_time_index} out of range for {num_steps} steps")

    lanes, road_lines, road_edges, stop_signs, polygons, order = _map_features(proto, view.map_features)
    issues = [f"{where}: {msg}" for msg in _map_issues(lanes, stop_signs) + _validity_gaps(tracks)]
    signals = _signals(proto, view.dynamic_map_states.lane_states, num_steps)
    issues += [f"{where}: traffic signal on missing lane {lid}" for lid in signals.lane_ids if lid not in lanes]
    return Scenario(
        scenario_id=proto.scenario_id,
        timestamps_seconds=np.array(proto.timestamps_seconds, np.float64),
        current_time_index=proto.current_time_index,
        sdc_track_index=proto.sdc_track_index if proto.HasField("sdc_track_index") else -1,
        tracks=tracks,
        lanes=lanes, road_lines=road_lines, road_edges=road_edges, stop_signs=stop_signs,
        crosswalks=polygons["crosswalk"], speed_bumps=polygons["speed_bump"], driveways=polygons["driveway"],
        signals=signals,
        objects_of_interest=tuple(proto.objects_of_interest),
        tracks_to_predict=tuple(RequiredPrediction(r.track_index, r.difficulty) for r in proto.tracks_to_predict),
        feature_order=tuple(order),
        issues=tuple(issues),
    )


def _feature_payloads(kinds: Sequence[str], data: Message) -> list[bytes] | None:
    """The payload of each map feature's oneof field (``kinds``: of the features that have one, in order).

    Read from the FeatureData view; None unless each feature holds just that one entry of the oneof (the
    parser merges a repeated entry into the first and lets a later one of another kind replace it).
    """
    payloads = {kind: getattr(data, kind) for kind in _KINDS}
    if sum(map(len, payloads.values())) != len(kinds):
        return None
    entries = {kind: iter(entries) for kind, entries in payloads.items()}
    return [next(entries[kind]) for kind in kinds]


def _map_features(proto: pb.Scenario, feature_data: Message) -> tuple[
        dict[int, Lane], dict[int, RoadLine], dict[int, RoadEdge], dict[int, StopSign],
        dict[str, dict[int, PolygonFeature]], list[tuple[str, int]]]:
    """Lanes, road lines, road edges, stop signs, polygons by kind, and the (kind, id) order of the record."""
    features = proto.map_features
    kinds, ids = list(map(_FEATURE_KIND, features)), list(map(_ID, features))
    order = [(kind or "", fid) for kind, fid in zip(kinds, ids, strict=True)]
    parts = [(kind, fid, getattr(feature, kind)) for feature, kind, fid in zip(features, kinds, ids, strict=True)
             if kind]
    payloads = _feature_payloads([kind for kind, _, _ in parts], feature_data)
    if payloads is None:
        payloads = [msg.SerializeToString() for _, _, msg in parts]
    # Points are read in bulk, then handed out by kind in feature order.
    shaped = [(kind, fid, msg, blob) for (kind, fid, msg), blob in zip(parts, payloads, strict=True)
              if kind in _SHAPES]
    points = [getattr(msg, _SHAPES[kind][0]) for kind, _, msg, _ in shaped]
    polylines = _polylines([blob for *_, blob in shaped], [_SHAPES[kind][1] for kind, *_ in shaped],
                           list(map(len, points)))
    if polylines is None:
        polylines = list(map(_points, points))
    by_kind: dict[str, tuple[list, list, list, list]] = {kind: ([], [], [], []) for kind in _SHAPES}
    for (kind, fid, msg, blob), polyline in zip(shaped, polylines, strict=True):
        for column, value in zip(by_kind[kind], (fid, msg, blob, polyline), strict=True):
            column.append(value)

    lane_ids, lane_msgs, lane_blobs, lane_lines = by_kind["lane"]
    links = _lane_link_table(lane_msgs, lane_blobs)
    if links is None:
        links = list(map(_lane_links, lane_msgs))
    types, speeds, interpolating, entries, exits = _transpose(list(map(_LANE_VALUES, lane_msgs)), 5)
    lanes = dict(zip(lane_ids, _build(Lane, lane_ids, lane_lines, types, speeds, interpolating,
                                      list(map(tuple, entries)), list(map(tuple, exits)), *_transpose(links, 4)),
                     strict=True))
    line_ids, line_msgs, _, line_points = by_kind["road_line"]
    road_lines = dict(zip(line_ids, _build(RoadLine, line_ids, [m.type for m in line_msgs], line_points),
                          strict=True))
    edge_ids, edge_msgs, _, edge_points = by_kind["road_edge"]
    road_edges = dict(zip(edge_ids, _build(RoadEdge, edge_ids, [m.type for m in edge_msgs], edge_points),
                          strict=True))
    polygons = {kind: dict(zip(by_kind[kind][0], _build(PolygonFeature, by_kind[kind][0], by_kind[kind][3]),
                               strict=True)) for kind in _POLYGON_KINDS}
    stop_signs = {fid: StopSign(fid, tuple(msg.lane), np.array(_XYZ(msg.position)))
                  for kind, fid, msg in parts if kind == "stop_sign"}
    return lanes, road_lines, road_edges, stop_signs, polygons, order


def _map_issues(lanes: dict[int, Lane], stop_signs: dict[int, StopSign]) -> list[str]:
    issues = []
    for lane in lanes.values():
        if len(lane.polyline) < 2:
            issues.append(f"lane {lane.id} has {len(lane.polyline)} point(s): no centreline")
        refs = [("entry_lanes", r) for r in lane.entry_lanes] + [("exit_lanes", r) for r in lane.exit_lanes]
        refs += [("left_neighbors", n.feature_id) for n in lane.left_neighbors]
        refs += [("right_neighbors", n.feature_id) for n in lane.right_neighbors]
        issues += [f"lane {lane.id} {name} references missing lane {ref}" for name, ref in refs if ref not in lanes]
    for sign in stop_signs.values():
        issues += [f"stop sign {sign.id} references missing lane {ref}" for ref in sign.lanes if ref not in lanes]
    return issues


def iter_scenarios(path: str | os.PathLike[str], skip_invalid: bool = False) -> Iterator[Scenario]:
    """Decode the scenarios of a TFRecord file one by one, lazily.

    Without ``skip_invalid`` the first bad record raises its RecordError. With it, bad records are
    skipped (collect them with `scan_scenarios` to report them).
    """
    for _, item in scan_scenarios(path):
        if isinstance(item, RecordError):
            if skip_invalid and item.recoverable:
                continue
            raise item
        yield item


def scan_scenarios(path: str | os.PathLike[str]) -> Iterator[tuple[int, Scenario | RecordError]]:
    """(record index, Scenario or RecordError) for every record; stops after broken framing."""
    source = str(path)
    for index, item in TFRecordFile(path).scan():
        if isinstance(item, RecordError):
            yield index, item
            continue
        try:
            yield index, decode_scenario(item, source, index)
        except RecordError as err:
            yield index, err


def read_scenario(path: str | os.PathLike[str], index: int = 0) -> Scenario:
    """Decode record ``index`` of a file, seeking past the earlier records without decoding them."""
    return decode_scenario(TFRecordFile(path).read(index), str(path), index)


def _set_points(repeated, points: np.ndarray) -> None:
    for x, y, z in np.asarray(points, np.float64).reshape(-1, 3):
        repeated.add(x=x, y=y, z=z)


def _set_boundaries(repeated, segments: tuple[BoundarySegment, ...]) -> None:
    for b in segments:
        repeated.add(lane_start_index=b.lane_start_index, lane_end_index=b.lane_end_index,
                     boundary_feature_id=b.boundary_feature_id, boundary_type=b.boundary_type)


def _set_neighbors(repeated, neighbors: tuple[LaneNeighbor, ...]) -> None:
    for n in neighbors:
        msg = repeated.add(feature_id=n.feature_id, self_start_index=n.self_start_index,
                           self_end_index=n.self_end_index, neighbor_start_index=n.neighbor_start_index,
                           neighbor_end_index=n.neighbor_end_index)
        _set_boundaries(msg.boundaries, n.boundaries)


def encode_scenario(scenario: Scenario) -> bytes:
    """Serialize a typed Scenario; decode(encode(s)) == s, and encode(decode(b)) == b for our own files."""
    proto = pb.Scenario(scenario_id=scenario.scenario_id, current_time_index=scenario.current_time_index)
    proto.timestamps_seconds.extend(scenario.timestamps_seconds.tolist())
    if scenario.sdc_track_index >= 0:
        proto.sdc_track_index = scenario.sdc_track_index
    t = scenario.tracks
    columns = np.stack([t.x, t.y, t.z, t.length, t.width, t.height, t.heading, t.vx, t.vy], axis=-1).tolist()
    for i in range(t.num_tracks):
        track = proto.tracks.add(id=int(t.ids[i]), object_type=int(t.object_type[i]))
        for (x, y, z, ln, w, h, hd, vx, vy), valid in zip(columns[i], t.valid[i].tolist(), strict=True):
            track.states.add(center_x=x, center_y=y, center_z=z, length=ln, width=w, height=h, heading=hd,
                             velocity_x=vx, velocity_y=vy, valid=valid)
    sig = scenario.signals
    for s in range(sig.states.shape[0]):
        dms = proto.dynamic_map_states.add()
        for j in np.flatnonzero(sig.observed[s]):
            x, y, z = sig.stop_points[j]
            dms.lane_states.add(lane=int(sig.lane_ids[j]), state=int(sig.states[s, j]),
                                stop_point=pb.MapPoint(x=x, y=y, z=z))
    features = {
        "lane": scenario.lanes, "road_line": scenario.road_lines, "road_edge": scenario.road_edges,
        "stop_sign": scenario.stop_signs, "crosswalk": scenario.crosswalks,
        "speed_bump": scenario.speed_bumps, "driveway": scenario.driveways,
    }
    order = scenario.feature_order or tuple((k, fid) for k, table in features.items() for fid in table)
    for kind, fid in order:
        feature = proto.map_features.add(id=fid)
        item = features[kind][fid]
        if kind == "lane":
            lc = feature.lane
            lc.speed_limit_mph = item.speed_limit_mph
            lc.type = item.type
            lc.interpolating = item.interpolating
            _set_points(lc.polyline, item.polyline)
            lc.entry_lanes.extend(item.entry_lanes)
            lc.exit_lanes.extend(item.exit_lanes)
            _set_neighbors(lc.left_neighbors, item.left_neighbors)
            _set_neighbors(lc.right_neighbors, item.right_neighbors)
            _set_boundaries(lc.left_boundaries, item.left_boundaries)
            _set_boundaries(lc.right_boundaries, item.right_boundaries)
        elif kind in ("road_line", "road_edge"):
            msg = getattr(feature, kind)
            msg.type = item.type
            _set_points(msg.polyline, item.polyline)
        elif kind == "stop_sign":
            feature.stop_sign.lane.extend(item.lanes)
            x, y, z = item.position
            feature.stop_sign.position.CopyFrom(pb.MapPoint(x=x, y=y, z=z))
        else:
            _set_points(getattr(feature, kind).polygon, item.polygon)
    proto.objects_of_interest.extend(scenario.objects_of_interest)
    for rp in scenario.tracks_to_predict:
        proto.tracks_to_predict.add(track_index=rp.track_index, difficulty=rp.difficulty)
    return proto.SerializeToString(deterministic=True)


def scenario_files(paths: list[str | os.PathLike[str]]) -> list[Path]:
    """Expand folders into the TFRecord files they hold (sorted), keep files as given."""
    out: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            out += sorted(q for q in p.iterdir() if q.is_file() and ".tfrecord" in q.name)
        else:
            out.append(p)
    return out
