"""Scenario protos (bytes) → typed `Scenario`, and typed `Scenario` → proto bytes.

`decode_scenario` raises `RecordError` for records that cannot be a usable Scenario and lists
non-fatal oddities (single-point lanes, dangling lane references, validity gaps) in
`Scenario.issues`, each naming the file and record.

Reading a parsed proto attribute by attribute (about 0.1 µs each) made typed conversion some 25x the
parse of a real scenario, so its bulk (track states, map points, lane neighbours and boundaries) is read
with numpy from the wire bytes of re-serialized sub-messages instead. Re-serialization is canonical
(known fields once, in field-number order, unknown fields last), and each bulk reader checks every key
byte it relies on: where a check fails it returns None and the caller reads that part field by field,
with the same result.
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Sequence
from itertools import islice
from operator import attrgetter
from pathlib import Path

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


# --- bulk readers over wire bytes ---------------------------------------------------------------------------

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


def _field_offset(data: bytes, key: int) -> int | None:
    """Offset of the first field with the one-byte ``key`` in a serialized message, walking the ones before."""
    pos = 0
    while pos < len(data):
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
        fields = sliding_window_view(buf, size)[starts[todo[picked]]].view(record)[:, 0]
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


def _state_table(proto: pb.Scenario, num_steps: int) -> np.ndarray | None:
    """`_state_rows` read from the tracks' wire bytes; None if they are not laid out as checked here."""
    blobs = [track.SerializeToString() for track in proto.tracks]
    firsts, ends, end = [], [], 0
    for blob in blobs:
        first = _field_offset(blob, _STATES_KEY)
        if first is None:
            return None
        firsts.append(end + first)
        end += len(blob)
        ends.append(end)
    data = b"".join(blobs)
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


def _polylines(blobs: Sequence[bytes], keys: Sequence[int], counts: Sequence[int]) -> list[np.ndarray] | None:
    """(P, 3) float64 points of the repeated MapPoint field (``keys``, ``counts`` points) of serialized messages.

    A message's points are consecutive entries, so where each is the 27-byte (x, y, z) form, its block
    of entries is an array of `_POINT_ENTRY` records; every key and length byte is checked. None if any
    message's points are otherwise.
    """
    blocks = []
    for blob, key, count in zip(blobs, keys, counts, strict=True):
        first = _field_offset(blob, key) if count else 0
        if first is None or first + count * _POINT_ENTRY.itemsize > len(blob):
            return None
        blocks.append(blob[first:first + count * _POINT_ENTRY.itemsize])
    entries = np.frombuffer(b"".join(blocks), _POINT_ENTRY)
    per_message = np.array(counts, np.int64)
    ok = (entries["key"] == np.repeat(np.array(keys, np.uint8), per_message)) & (entries["size"] == _POINT_SIZE)
    for axis, key in _POINT_KEYS.items():
        ok &= entries[f"{axis}_key"] == key
    if not ok.all():
        return None
    points = np.stack([entries["x"], entries["y"], entries["z"]], axis=1)
    bounds = np.cumsum(per_message).tolist()
    return [points[a:b] for a, b in zip([0, *bounds], bounds, strict=False)]


def _bytes_view(message: type[Message], fields: Sequence[str]) -> type[Message]:
    """A message class with only the named repeated message fields of ``message``, each as repeated bytes.

    Parsing a serialized ``message`` with it hands over those sub-messages' wire bytes, located by the C parser.
    """
    name = message.DESCRIPTOR.name
    file = descriptor_pb2.FileDescriptorProto(name=f"scorp_bytes_view/{name}.proto", package="scorp_bytes_view",
                                              syntax="proto2")
    view = file.message_type.add(name=name)
    for field in fields:
        view.field.add(name=field, number=message.DESCRIPTOR.fields_by_name[field].number,
                       type=descriptor_pb2.FieldDescriptorProto.TYPE_BYTES,
                       label=descriptor_pb2.FieldDescriptorProto.LABEL_REPEATED)
    pool = descriptor_pool.DescriptorPool()
    pool.Add(file)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(f"scorp_bytes_view.{name}"))


_LaneLinkBytes = _bytes_view(pb.LaneCenter, ("left_neighbors", "right_neighbors", "left_boundaries",
                                             "right_boundaries"))
# LaneNeighbor and BoundarySegment are made of varints only (keys, values, lengths). Fully set, they are
# token rows with the keys at the even places: a segment is 8 tokens, a neighbour a 10-token head
# (fields 1-5) then one 10-token row (key, length, segment) per boundary.
_SEGMENT_KEYS = [_key(pb.BoundarySegment, f, 0)
                 for f in ("lane_start_index", "lane_end_index", "boundary_feature_id", "boundary_type")]
_NEIGHBOR_KEYS = [_key(pb.LaneNeighbor, f, 0) for f in
                  ("feature_id", "self_start_index", "self_end_index", "neighbor_start_index", "neighbor_end_index")]
_NESTED_SEGMENT_KEYS = [_key(pb.LaneNeighbor, "boundaries", 2), *_SEGMENT_KEYS]
# boundary_type is a closed enum: the parser keeps an unknown value as an unknown field with the same
# key, which re-serializes where the field would be, so a value read here must be a known one.
_ROAD_LINE_TYPES = list(pb.RoadLine.RoadLineType.values())
_VARINT_LIMITS = np.array([1 << 7 * k for k in range(1, 10)], np.uint64)


def _varints(messages: Sequence[bytes]) -> tuple[np.ndarray, np.ndarray] | None:
    """The varints the concatenated ``messages`` consist of (uint64), and the index of each message's first.

    None unless every message is a nonempty whole number of varints of at most 10 bytes each.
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
    if (not len(ends) or ends[-1] != len(buf) or (ends - starts).max() > 10 or (first >= len(starts)).any()
            or (starts[first] != message_starts).any()):
        return None
    shift = (np.arange(len(buf)) - np.repeat(starts, ends - starts)).astype(np.uint64) * np.uint64(7)
    return np.add.reduceat((buf & 0x7F).astype(np.uint64) << shift, starts), first


def _segments(rows: np.ndarray) -> list[BoundarySegment] | None:
    """BoundarySegments from (K, 8) token rows; None unless each is a fully set segment."""
    if not (rows[:, ::2] == _SEGMENT_KEYS).all() or not np.isin(rows[:, 7], _ROAD_LINE_TYPES).all():
        return None
    return list(map(BoundarySegment, *rows[:, 1::2].view(np.int64).T.tolist()))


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
    # A nested segment's length token must cover exactly its 8 tokens: nothing else hides inside it.
    sizes = np.searchsorted(_VARINT_LIMITS, rows[nested, 2:], side="right").sum(axis=1) + 8
    if (not (rows[heads, ::2] == _NEIGHBOR_KEYS).all() or not (rows[nested, ::2] == _NESTED_SEGMENT_KEYS).all()
            or (rows[nested, 1] != sizes).any()):
        return None
    segments = _segments(np.ascontiguousarray(rows[nested, 2:]))
    if segments is None:
        return None
    first_segment = (heads - np.arange(len(heads))).tolist()  # nested rows before each head
    segment_counts = (np.diff(np.append(heads, len(rows))) - 1).tolist()
    return [LaneNeighbor(*values, tuple(segments[first:first + count]))
            for values, first, count in zip(rows[heads, 1::2].view(np.int64).tolist(), first_segment, segment_counts,
                                            strict=True)]


def _lane_link_table(lanes: Sequence[pb.LaneCenter], blobs: Sequence[bytes]) -> list[tuple] | None:
    """`_lane_links` of the lanes, read from the varints of their serialized neighbours and boundaries."""
    if not lanes:
        return []
    # Concatenated messages parse as one, their repeated fields appended: all lanes' links in one call.
    links = _LaneLinkBytes.FromString(b"".join(blobs))
    counts = [(len(lane.left_neighbors), len(lane.right_neighbors), len(lane.left_boundaries),
               len(lane.right_boundaries)) for lane in lanes]
    fields = (links.left_neighbors, links.right_neighbors, links.left_boundaries, links.right_boundaries)
    if [len(f) for f in fields] != [sum(column) for column in zip(*counts, strict=True)]:
        return None
    neighbors = _neighbor_messages([*fields[0], *fields[1]])
    segments = _segment_messages([*fields[2], *fields[3]])
    if neighbors is None or segments is None:
        return None
    left_n, right_n = iter(neighbors), iter(neighbors[len(fields[0]):])
    left_b, right_b = iter(segments), iter(segments[len(fields[2]):])
    return [(tuple(islice(left_n, a)), tuple(islice(right_n, b)), tuple(islice(left_b, c)), tuple(islice(right_b, d)))
            for a, b, c, d in counts]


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


def _tracks(proto: pb.Scenario, num_steps: int) -> Tracks:
    for track in proto.tracks:
        if len(track.states) != num_steps:
            raise ValueError(f"track {track.id} has {len(track.states)} states, scenario has {num_steps} timestamps")
    table = _state_table(proto, num_steps) if proto.tracks and num_steps else None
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


def _signals(proto: pb.Scenario, num_steps: int) -> SignalTable:
    lane_index: dict[int, int] = {}  # lane → column, in order of first report
    stop_points: list[tuple[float, float, float]] = []  # of each lane's first report
    reported: dict[tuple[int, int], int] = {}  # (step, column) → state; a lane reported twice: the last
    for step, dms in enumerate(proto.dynamic_map_states):
        for ls in dms.lane_states:
            column = lane_index.setdefault(ls.lane, len(lane_index))
            if column == len(stop_points):
                p = ls.stop_point
                stop_points.append((p.x, p.y, p.z))
            reported[step, column] = ls.state
    steps = max(num_steps, len(proto.dynamic_map_states))
    states = np.zeros((steps, len(lane_index)), np.int8)
    observed = np.zeros((steps, len(lane_index)), bool)
    if reported:
        cells = tuple(np.array(list(reported)).T)
        states[cells] = list(reported.values())
        observed[cells] = True
    return SignalTable(
        lane_ids=np.array(list(lane_index), np.int64),
        states=states,
        observed=observed,
        stop_points=np.array(stop_points, np.float64).reshape(-1, 3),
    )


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
        return _from_proto(proto, source, index)
    except ValueError as err:
        raise RecordError(source, index, f"scenario {proto.scenario_id!r}: {err}") from None


def _from_proto(proto: pb.Scenario, source: str, index: int) -> Scenario:
    where = f"{source}: record {index}"
    num_steps = len(proto.timestamps_seconds)
    tracks = _tracks(proto, num_steps)
    n = tracks.num_tracks
    if proto.HasField("sdc_track_index") and not 0 <= proto.sdc_track_index < n:
        raise ValueError(f"sdc_track_index {proto.sdc_track_index} out of range for {n} tracks")
    for rp in proto.tracks_to_predict:
        if not 0 <= rp.track_index < n:
            raise ValueError(f"tracks_to_predict index {rp.track_index} out of range for {n} tracks")
    if not 0 <= proto.current_time_index < max(num_steps, 1):
        raise ValueError(f"current_time_index {proto.current_time_index} out of range for {num_steps} steps")

    lanes, road_lines, road_edges, stop_signs, polygons, order = _map_features(proto)
    issues = [f"{where}: {msg}" for msg in _map_issues(lanes, stop_signs) + _validity_gaps(tracks)]
    signals = _signals(proto, num_steps)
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


def _map_features(proto: pb.Scenario) -> tuple[dict[int, Lane], dict[int, RoadLine], dict[int, RoadEdge],
                                               dict[int, StopSign], dict[str, dict[int, PolygonFeature]],
                                               list[tuple[str, int]]]:
    """Lanes, road lines, road edges, stop signs, polygons by kind, and the (kind, id) order of the record."""
    order: list[tuple[str, int]] = []
    parts: list[tuple[str, int, Message]] = []
    for feature in proto.map_features:
        kind = feature.WhichOneof("feature_data")
        order.append((kind or "", feature.id))
        if kind:
            parts.append((kind, feature.id, getattr(feature, kind)))
    # Points and lane links are read in bulk, then handed out in feature order.
    shaped = [(kind, msg, getattr(msg, _SHAPES[kind][0])) for kind, _, msg in parts if kind in _SHAPES]
    blobs = [msg.SerializeToString() for _, msg, _ in shaped]
    polylines = _polylines(blobs, [_SHAPES[kind][1] for kind, _, _ in shaped], [len(p) for _, _, p in shaped])
    if polylines is None:
        polylines = [_points(points) for _, _, points in shaped]
    lane_msgs = [msg for kind, msg, _ in shaped if kind == "lane"]
    links = _lane_link_table(lane_msgs, [blob for (kind, _, _), blob in zip(shaped, blobs, strict=True)
                                         if kind == "lane"])
    if links is None:
        links = [_lane_links(lc) for lc in lane_msgs]
    next_polyline, next_links = iter(polylines), iter(links)

    lanes: dict[int, Lane] = {}
    road_lines: dict[int, RoadLine] = {}
    road_edges: dict[int, RoadEdge] = {}
    stop_signs: dict[int, StopSign] = {}
    polygons: dict[str, dict[int, PolygonFeature]] = {k: {} for k in _POLYGON_KINDS}
    for kind, fid, msg in parts:
        if kind == "lane":
            left_n, right_n, left_b, right_b = next(next_links)
            lanes[fid] = Lane(
                id=fid, polyline=next(next_polyline), type=msg.type, speed_limit_mph=msg.speed_limit_mph,
                interpolating=msg.interpolating, entry_lanes=tuple(msg.entry_lanes), exit_lanes=tuple(msg.exit_lanes),
                left_neighbors=left_n, right_neighbors=right_n, left_boundaries=left_b, right_boundaries=right_b,
            )
        elif kind == "road_line":
            road_lines[fid] = RoadLine(fid, msg.type, next(next_polyline))
        elif kind == "road_edge":
            road_edges[fid] = RoadEdge(fid, msg.type, next(next_polyline))
        elif kind == "stop_sign":
            p = msg.position
            stop_signs[fid] = StopSign(fid, tuple(msg.lane), np.array([p.x, p.y, p.z]))
        else:
            polygons[kind][fid] = PolygonFeature(fid, next(next_polyline))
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
