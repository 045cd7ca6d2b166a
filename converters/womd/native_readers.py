"""Bulk readers of a Scenario record in C: track states, map features, lane links, signal reports.

`converters.womd._wire` (built from _wire.c where a C compiler is at hand) walks the protobuf wire format of the
record's own bytes: `spans` finds the payloads of chosen length-delimited fields, `counts` how many entries of a
field each message holds, `fields` reads chosen scalar fields of many messages (or of the entries of a field in
them) into arrays, `varints` reads repeated int64 fields, packed or not. Field numbers and
value kinds come from the generated descriptors. Each reader returns what its `converters.womd.wire_readers`
counterpart (or the field-by-field reader) returns, or None where the C walk meets a layout it does not read as
the parser would (then the caller reads that part the other ways), and also where the module is not built (or
is a stale build): then `AVAILABLE` is False.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from google.protobuf.descriptor import Descriptor, FieldDescriptor

from converters.womd.proto import scenario_pb2 as pb
from converters.womd.types import BoundarySegment, LaneNeighbor
from converters.womd.wire_readers import (
    KINDS,
    POLYGON_KINDS,
    STATE_FIELDS,
    MapPayloads,
    build_tuples,
    split,
    split_array,
)

try:
    from converters.womd import _wire
except ImportError:  # not built: no C compiler where it was installed
    _wire = None

# A build of another version of _wire.c (an editable install not rebuilt since) is not used.
AVAILABLE = getattr(_wire, "API", None) == 1

_KIND_OF_TYPE = {FieldDescriptor.TYPE_DOUBLE: "d", FieldDescriptor.TYPE_FLOAT: "f", FieldDescriptor.TYPE_BOOL: "?",
                 FieldDescriptor.TYPE_INT64: "q", FieldDescriptor.TYPE_INT32: "i", FieldDescriptor.TYPE_ENUM: "e"}
_DTYPE_OF_KIND = {"d": np.float64, "f": np.float32, "?": bool, "q": np.int64, "i": np.int32, "e": np.int32}


def _number(message: type, field: str) -> int:
    return message.DESCRIPTOR.fields_by_name[field].number


def _spec(message: Descriptor, names: Sequence[str]) -> tuple[tuple[int, str, int], ...]:
    """(field number, value kind, largest enum value) of the named scalar fields. A closed enum's values must be
    0..max, so that one range check tells a known value."""
    out = []
    for name in names:
        field = message.fields_by_name[name]
        largest = 0
        if field.type == FieldDescriptor.TYPE_ENUM:
            values = sorted(v.number for v in field.enum_type.values)
            if values != list(range(len(values))):
                raise ValueError(f"{message.name}.{name}: enum values are not 0..n")
            largest = values[-1]
        out.append((field.number, _KIND_OF_TYPE[field.type], largest))
    return tuple(out)


def _i64(data: bytes) -> np.ndarray:
    return np.frombuffer(data, np.int64)


def _spans(data: bytes, starts: np.ndarray, ends: np.ndarray, *numbers: int) -> tuple[np.ndarray, ...] | None:
    """(starts, ends, parents, which) of the payloads of fields ``numbers`` in messages data[starts:ends]."""
    found = _wire.spans(data, starts, ends, numbers)
    return None if found is None else tuple(map(_i64, found))


def _columns(data: bytes, starts: np.ndarray, ends: np.ndarray, spec: Sequence[tuple[int, str, int]],
             num_rows: int | None = None, nested: int = 0) -> tuple[list[np.ndarray], np.ndarray | None] | None:
    """One (R,) array per field of ``spec`` (absent: 0), message i in row i; with ``nested``, the messages are
    the entries of that field in data[starts:ends], in turn, and their counts per message come back too."""
    num_rows = len(starts) if num_rows is None else num_rows
    outs = tuple(np.zeros(num_rows, _DTYPE_OF_KIND[kind]) for _, kind, _ in spec)
    plan = tuple((number, kind, largest, k, 0, 1) for k, (number, kind, largest) in enumerate(spec))
    read = _wire.fields(data, starts, ends, None, plan, outs, nested)
    return None if read is None else (list(outs), _i64(read) if nested else None)


def _points(data: bytes, starts: np.ndarray, ends: np.ndarray, field: int) -> tuple[np.ndarray, np.ndarray] | None:
    """(P, 3) float64 x, y, z of the MapPoints of the repeated field ``field`` of the messages data[starts:ends],
    and how many each holds."""
    counts = _wire.counts(data, starts, ends, field)
    if counts is None:
        return None
    counts = _i64(counts)
    out = np.zeros((int(counts.sum()), 3), np.float64)
    return None if _wire.fields(data, starts, ends, None, _POINT_PLAN, (out,), field) is None else (out, counts)


_WHOLE = np.zeros(1, np.int64)
# A MapPoint's x, y, z into columns 0, 1, 2 of one (R, 3) float64 output.
_POINT_PLAN = tuple((number, "d", 0, 0, k, 3) for k, (number, _, _) in enumerate(_spec(pb.MapPoint.DESCRIPTOR, "xyz")))


def _top(data: bytes, field: str) -> tuple[np.ndarray, np.ndarray] | None:
    """Payload (starts, ends) of every entry of the Scenario field ``field``."""
    found = _spans(data, _WHOLE, np.array([len(data)], np.int64), _number(pb.Scenario, field))
    return None if found is None else found[:2]


# --- track states ---------------------------------------------------------------------------------------

_STATE = _spec(pb.ObjectState.DESCRIPTOR, STATE_FIELDS)


def state_table(data: bytes, num_tracks: int, num_steps: int) -> list[np.ndarray] | None:
    """`wire_readers.state_table`: an (N, S) array per `STATE_FIELDS` field."""
    tracks = _top(data, "tracks") if AVAILABLE else None
    if tracks is None or len(tracks[0]) != num_tracks:
        return None
    read = _columns(data, *tracks, _STATE, num_tracks * num_steps, _number(pb.Track, "states"))
    if read is None or (read[1] != num_steps).any():
        return None
    return [column.reshape(num_tracks, num_steps) for column in read[0]]


# --- signal reports -------------------------------------------------------------------------------------

_LANE_STATE = _spec(pb.TrafficSignalLaneState.DESCRIPTOR, ("lane", "state"))


def lane_state_table(data: bytes) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """`wire_readers.lane_state_table`: (lane, state, stop point) of every signal report, steps in order."""
    steps = _top(data, "dynamic_map_states") if AVAILABLE else None
    reports = None if steps is None else _spans(data, *steps, _number(pb.DynamicMapState, "lane_states"))
    if reports is None:
        return None
    columns = _columns(data, reports[0], reports[1], _LANE_STATE)
    stops = _spans(data, reports[0], reports[1], _number(pb.TrafficSignalLaneState, "stop_point"))
    if columns is None or stops is None:
        return None
    # A report's stop point entries merge, as the parser merges them: each is read into its report's row.
    points = np.zeros((len(reports[0]), 3), np.float64)
    if _wire.fields(data, stops[0], stops[1], stops[2], _POINT_PLAN, (points,)) is None:
        return None
    return columns[0][0], columns[0][1].astype(np.int8), points


# --- map features ---------------------------------------------------------------------------------------

_KIND_FIELDS = tuple(_number(pb.MapFeature, kind) for kind in KINDS)
_FEATURE_ID = _spec(pb.MapFeature.DESCRIPTOR, ("id",))
_SHAPE_FIELDS = {"lane": "polyline", "road_line": "polyline", "road_edge": "polyline",
                 **dict.fromkeys(POLYGON_KINDS, "polygon")}
_SHAPE_MESSAGES = {"lane": pb.LaneCenter, "road_line": pb.RoadLine, "road_edge": pb.RoadEdge,
                   "crosswalk": pb.Crosswalk, "speed_bump": pb.SpeedBump, "driveway": pb.Driveway}
_LANE = _spec(pb.LaneCenter.DESCRIPTOR, ("type", "speed_limit_mph", "interpolating"))
_TYPE = {kind: _spec(_SHAPE_MESSAGES[kind].DESCRIPTOR, ("type",)) for kind in ("road_line", "road_edge")}
_LINK_FIELDS = tuple(_number(pb.LaneCenter, name)
                     for name in ("left_neighbors", "right_neighbors", "left_boundaries", "right_boundaries"))
_NEIGHBOR = _spec(pb.LaneNeighbor.DESCRIPTOR, ("feature_id", "self_start_index", "self_end_index",
                                               "neighbor_start_index", "neighbor_end_index"))
_SEGMENT = _spec(pb.BoundarySegment.DESCRIPTOR, ("lane_start_index", "lane_end_index", "boundary_feature_id",
                                                 "boundary_type"))


def map_features(data: bytes) -> MapPayloads | None:
    """The map features of the record; None unless each holds at most one entry of its oneof (the parser merges
    a repeated entry into the first and lets a later one of another kind replace it)."""
    features = _top(data, "map_features") if AVAILABLE else None
    found = None if features is None else _spans(data, *features, *_KIND_FIELDS)
    ids = None if found is None else _columns(data, *features, _FEATURE_ID)
    if ids is None or (np.diff(found[2]) == 0).any():
        return None
    starts, ends, parents, which = found
    kinds = [""] * len(features[0])
    for feature, k in zip(parents.tolist(), which.tolist(), strict=True):
        kinds[feature] = KINDS[k]
    by_kind = {kind: (starts[which == k], ends[which == k]) for k, kind in enumerate(KINDS)}
    shapes = {}
    for kind, field in _SHAPE_FIELDS.items():
        read = _points(data, *by_kind[kind], _number(_SHAPE_MESSAGES[kind], field))
        if read is None:
            return None
        shapes[kind] = split_array(*read)
    lanes = by_kind["lane"]
    lane_scalars = _columns(data, *lanes, _LANE)
    types = {kind: _columns(data, *by_kind[kind], spec) for kind, spec in _TYPE.items()}
    refs = [_wire.varints(data, *lanes, _number(pb.LaneCenter, name)) for name in ("entry_lanes", "exit_lanes")]
    links = _lane_links(data, *lanes)
    if lane_scalars is None or None in types.values() or None in refs or links is None:
        return None
    entries, exits = (split(_i64(values).tolist(), np.bincount(_i64(owners), minlength=len(lanes[0])).tolist())
                      for values, owners in refs)
    return MapPayloads(kinds, ids[0][0].tolist(), shapes, [column.tolist() for column in lane_scalars[0]],
                       {kind: column[0][0].tolist() for kind, column in types.items()}, entries, exits, links)


def _lane_links(data: bytes, starts: np.ndarray, ends: np.ndarray) -> list[tuple] | None:
    """(left_neighbors, right_neighbors, left_boundaries, right_boundaries) of each lane data[starts:ends]."""
    lanes = len(starts)
    found = _spans(data, starts, ends, *_LINK_FIELDS)
    if found is None:
        return None
    # Grouped by (field, lane), record order kept within: neighbours (fields 0, 1) before boundaries (2, 3).
    group = found[3] * lanes + found[2]
    order = np.argsort(group, kind="stable")
    link_starts, link_ends = found[0][order], found[1][order]
    neighbors = int((found[3] < 2).sum())
    nested = _spans(data, link_starts[:neighbors], link_ends[:neighbors], _number(pb.LaneNeighbor, "boundaries"))
    if nested is None:
        return None
    heads = _columns(data, link_starts[:neighbors], link_ends[:neighbors], _NEIGHBOR)
    segments = _columns(data, np.concatenate([nested[0], link_starts[neighbors:]]),
                        np.concatenate([nested[1], link_ends[neighbors:]]), _SEGMENT)
    if heads is None or segments is None:
        return None
    segments = build_tuples(BoundarySegment, *(column.tolist() for column in segments[0]))
    inner = len(nested[0])
    boundaries = split(segments[:inner], np.bincount(nested[2], minlength=neighbors).tolist())
    parts = split(build_tuples(LaneNeighbor, *(column.tolist() for column in heads[0]), boundaries) + segments[inner:],
                  np.bincount(group, minlength=4 * lanes).tolist())
    return list(zip(parts[:lanes], parts[lanes:2 * lanes], parts[2 * lanes:3 * lanes], parts[3 * lanes:],
                    strict=True))
