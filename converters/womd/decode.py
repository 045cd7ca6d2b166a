"""Scenario protos (bytes) → typed `Scenario`, and typed `Scenario` → proto bytes.

`decode_scenario` raises `RecordError` for records that cannot be a usable Scenario and lists
non-fatal oddities (single-point lanes, dangling lane references, validity gaps) in
`Scenario.issues`, each naming the file and record.

The bulk of a scenario (track states, map points, lane neighbours and boundaries, signal reports) is read
from the record's own bytes: in C by `converters.womd.native_readers` where its module is built, else (or where
one of those returns None) with numpy by the bulk readers of `converters.womd.wire_readers` (why, and their
contract, are in its docstring); where one of these returns None, that part is read here field by field. Each
way gives the same result.
"""

from __future__ import annotations

import gc
import os
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from itertools import accumulate, chain
from operator import attrgetter, methodcaller
from pathlib import Path

import numpy as np
from google.protobuf.message import DecodeError, Message

from converters.errors import RecordError
from converters.womd.native_readers import lane_state_table as native_lane_state_table
from converters.womd.native_readers import map_features as native_map_features
from converters.womd.native_readers import state_table as native_state_table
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
from converters.womd.wire_readers import (
    KINDS,
    POLYGON_KINDS,
    STATE_DTYPES,
    STATE_FIELDS,
    VIEWS,
    MapPayloads,
    build,
    key,
    lane_state_table,
    lane_tails,
    polylines,
    read_varint,
    state_table,
)

_STATE_VALUES = attrgetter(*STATE_FIELDS)  # one C call a state instead of ten getattr
_XYZ = attrgetter("x", "y", "z")
_LANE_SCALARS = attrgetter("type", "speed_limit_mph", "interpolating")
_FEATURE_KIND = methodcaller("WhichOneof", "feature_data")
_ID = attrgetter("id")
_ENTRY_LANES, _EXIT_LANES = attrgetter("entry_lanes"), attrgetter("exit_lanes")
_LEFT_NEIGHBORS, _RIGHT_NEIGHBORS = attrgetter("left_neighbors"), attrgetter("right_neighbors")
_FEATURE_ID = attrgetter("feature_id")


def _looks_like_tf_example(data: bytes) -> bool:
    """tf.Example is Features(1){ map<string, Feature>(1) }: three nested field-1 messages, then a key."""
    try:
        pos = 0
        for _ in range(2):
            if data[pos] != 0x0A:
                return False
            _, pos = read_varint(data, pos + 1)
        if data[pos] != 0x0A:
            return False
        key_len, pos = read_varint(data, pos + 1)
        key = data[pos:pos + key_len]
        return 0 < key_len == len(key) and key.isascii() and key.decode().isprintable()
    except (IndexError, UnicodeDecodeError):
        return False


def _transpose(rows: Sequence[Sequence], width: int) -> list[list]:
    """The ``width`` columns of ``rows``, also when there are none."""
    return [list(column) for column in zip(*rows, strict=True)] or [[] for _ in range(width)]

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


def _state_columns(proto: pb.Scenario, num_steps: int) -> list[np.ndarray]:
    """An (N, S) array of every track state's field per `STATE_FIELDS` field, in its wire type (bool for valid)."""
    table = np.zeros((len(proto.tracks), num_steps, len(STATE_FIELDS)), np.float64)
    for i, track in enumerate(proto.tracks):
        if num_steps:
            table[i] = list(map(_STATE_VALUES, track.states))
    return [table[..., k].astype(dtype) for k, dtype in enumerate(STATE_DTYPES)]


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


# --- typed conversion ---------------------------------------------------------------------------------------

# Map feature kind → (field holding its points, key byte of that field).
_SHAPES = {
    "lane": ("polyline", key(pb.LaneCenter, "polyline", 2)),
    "road_line": ("polyline", key(pb.RoadLine, "polyline", 2)),
    "road_edge": ("polyline", key(pb.RoadEdge, "polyline", 2)),
    "crosswalk": ("polygon", key(pb.Crosswalk, "polygon", 2)),
    "speed_bump": ("polygon", key(pb.SpeedBump, "polygon", 2)),
    "driveway": ("polygon", key(pb.Driveway, "polygon", 2)),
}


def _tracks(proto: pb.Scenario, data: bytes, num_steps: int) -> Tracks:
    for track in proto.tracks:
        if len(track.states) != num_steps:
            raise ValueError(f"track {track.id} has {len(track.states)} states, scenario has {num_steps} timestamps")
    columns = None
    if proto.tracks and num_steps:
        columns = native_state_table(data, len(proto.tracks), num_steps)
        if columns is None:
            columns = state_table(data, len(proto.tracks), num_steps)
    if columns is None:
        columns = _state_columns(proto, num_steps)
    return Tracks(np.array([t.id for t in proto.tracks], np.int64), np.array([t.object_type for t in proto.tracks],
                                                                              np.int8), *columns)


def _signals(proto: pb.Scenario, data: bytes, blobs: Sequence[bytes], num_steps: int) -> SignalTable:
    """Signal reports by step and lane: lanes in order of first report, the last report of a lane in a step."""
    reports = native_lane_state_table(data)
    if reports is None:
        reports = lane_state_table(blobs)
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


_OBJECT_NAMES = {member.value: member.name.lower() for member in ObjectType}


def _validity_gaps(tracks: Tracks) -> list[str]:
    valid = tracks.valid
    if not valid.size:
        return []
    steps = np.arange(valid.shape[1])
    first = valid.argmax(axis=1)
    last = valid.shape[1] - 1 - valid[:, ::-1].argmax(axis=1)
    holes = ~valid & (steps >= first[:, None]) & (steps <= last[:, None])  # invalid between first and last valid
    rows = np.flatnonzero(valid.any(axis=1) & holes.any(axis=1))
    holes = holes[rows]
    ends = valid.shape[1] - 1 - holes[:, ::-1].argmax(axis=1)
    found = zip(tracks.ids[rows].tolist(), tracks.object_type[rows].tolist(), holes.sum(axis=1).tolist(),
                holes.argmax(axis=1).tolist(), ends.tolist(), strict=True)
    return [f"track {track_id} ({_OBJECT_NAMES.get(code, 'object')}) has validity gaps: {count} invalid steps "
            f"between its first and last valid step ({a}..{b})" for track_id, code, count, a, b in found]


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
    view = VIEWS["Scenario"].FromString(data)
    num_steps = len(proto.timestamps_seconds)
    tracks = _tracks(proto, data, num_steps)
    n = tracks.num_tracks
    if proto.HasField("sdc_track_index") and not 0 <= proto.sdc_track_index < n:
        raise ValueError(f"sdc_track_index {proto.sdc_track_index} out of range for {n} tracks")
    for rp in proto.tracks_to_predict:
        if not 0 <= rp.track_index < n:
            raise ValueError(f"tracks_to_predict index {rp.track_index} out of range for {n} tracks")
    if not 0 <= proto.current_time_index < max(num_steps, 1):
        raise ValueError(f"current_time_index {proto.current_time_index} out of range for {num_steps} steps")

    lanes, road_lines, road_edges, stop_signs, polygons, order = _map_features(proto, data, view.map_features)
    issues = [f"{where}: {msg}" for msg in _map_issues(lanes, stop_signs) + _validity_gaps(tracks)]
    signals = _signals(proto, data, view.dynamic_map_states.lane_states, num_steps)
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


def _feature_payloads(count: int, data: Message) -> dict[str, list[bytes]] | None:
    """The payloads of the oneof fields of the ``count`` map features that have one, by kind in record order.

    Read from the FeatureData view; None unless each feature holds just that one entry of the oneof (the
    parser merges a repeated entry into the first and lets a later one of another kind replace it).
    """
    payloads = {kind: list(getattr(data, kind)) for kind in KINDS}
    return payloads if sum(map(len, payloads.values())) == count else None


def _map_features(proto: pb.Scenario, data: bytes, feature_data: Message) -> tuple[
        dict[int, Lane], dict[int, RoadLine], dict[int, RoadEdge], dict[int, StopSign],
        dict[str, dict[int, PolygonFeature]], list[tuple[str, int]]]:
    """Lanes, road lines, road edges, stop signs, polygons by kind, and the (kind, id) order of the record."""
    features = proto.map_features
    read = native_map_features(data)
    if read is None:
        read = _map_payloads(features, feature_data)
    order = list(zip(read.kinds, read.ids, strict=True))
    ids_of: dict[str, list[int]] = {kind: [] for kind in KINDS}
    for kind, fid in order:
        if kind:
            ids_of[kind].append(fid)
    shapes = read.shapes
    lane_ids = ids_of["lane"]
    lanes = dict(zip(lane_ids, build(Lane, lane_ids, shapes["lane"], *read.lane_scalars, read.entry_lanes,
                                     read.exit_lanes, *_transpose(read.links, 4)), strict=True))
    road_lines = dict(zip(ids_of["road_line"], build(RoadLine, ids_of["road_line"], read.types["road_line"],
                                                      shapes["road_line"]), strict=True))
    road_edges = dict(zip(ids_of["road_edge"], build(RoadEdge, ids_of["road_edge"], read.types["road_edge"],
                                                      shapes["road_edge"]), strict=True))
    polygons = {kind: dict(zip(ids_of[kind], build(PolygonFeature, ids_of[kind], shapes[kind]), strict=True))
                for kind in POLYGON_KINDS}
    signs = [features[i].stop_sign for i, kind in enumerate(read.kinds) if kind == "stop_sign"]
    stop_signs = {fid: StopSign(fid, tuple(msg.lane), np.array(_XYZ(msg.position)))
                  for fid, msg in zip(ids_of["stop_sign"], signs, strict=True)}
    return lanes, road_lines, road_edges, stop_signs, polygons, order


def _map_payloads(features, feature_data: Message) -> MapPayloads:
    """`native_readers.map_features`, read from the parsed features and the bulk readers of `wire_readers`."""
    kinds = list(map(_FEATURE_KIND, features))
    messages: dict[str, list] = {kind: [] for kind in KINDS}
    for feature, kind in zip(features, kinds, strict=True):
        if kind:
            messages[kind].append(getattr(feature, kind))
    payloads = _feature_payloads(sum(map(len, messages.values())), feature_data)
    if payloads is None:
        payloads = {kind: [msg.SerializeToString() for msg in msgs] for kind, msgs in messages.items()}
    # Points are read in bulk, then handed out by kind.
    points = [getattr(msg, _SHAPES[kind][0]) for kind in _SHAPES for msg in messages[kind]]
    lines = polylines([blob for kind in _SHAPES for blob in payloads[kind]],
                       [_SHAPES[kind][1] for kind in _SHAPES for _ in messages[kind]], list(map(len, points)))
    if lines is None:
        lines = list(map(_points, points))
    ends = list(accumulate(len(messages[kind]) for kind in _SHAPES))
    shapes = {kind: lines[a:b] for kind, a, b in zip(_SHAPES, [0, *ends], ends, strict=False)}
    lane_msgs = messages["lane"]
    tails = lane_tails(payloads["lane"])
    entries, exits, links = tails if tails is not None else (
        [tuple(msg.entry_lanes) for msg in lane_msgs], [tuple(msg.exit_lanes) for msg in lane_msgs], None)
    if links is None:
        links = list(map(_lane_links, lane_msgs))
    return MapPayloads([kind or "" for kind in kinds], list(map(_ID, features)), shapes,
                       _transpose(list(map(_LANE_SCALARS, lane_msgs)), 3),
                       {kind: [m.type for m in messages[kind]] for kind in ("road_line", "road_edge")},
                       entries, exits, links)


def _map_issues(lanes: dict[int, Lane], stop_signs: dict[int, StopSign]) -> list[str]:
    # References are looked at lane by lane only where some are missing (rarely: a set difference tells).
    values = lanes.values()
    referenced = set(chain.from_iterable(chain(map(_ENTRY_LANES, values), map(_EXIT_LANES, values))))
    neighbors = chain.from_iterable(chain(map(_LEFT_NEIGHBORS, values), map(_RIGHT_NEIGHBORS, values)))
    dangling = not referenced.union(map(_FEATURE_ID, neighbors)) <= lanes.keys()
    issues = []
    for lane in values:
        if len(lane.polyline) < 2:
            issues.append(f"lane {lane.id} has {len(lane.polyline)} point(s): no centreline")
        if dangling:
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
