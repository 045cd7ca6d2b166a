"""Scenario protos (bytes) → typed `Scenario`, and typed `Scenario` → proto bytes.

`decode_scenario` raises `RecordError` for records that cannot be a usable Scenario and lists
non-fatal oddities (single-point lanes, dangling lane references, validity gaps) in
`Scenario.issues`, each naming the file and record.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import numpy as np
from google.protobuf.message import DecodeError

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


def _points(points) -> np.ndarray:
    """Repeated MapPoint → (P, 3) float64."""
    if not points:
        return np.zeros((0, 3), np.float64)
    return np.array([(p.x, p.y, p.z) for p in points], np.float64)


def _boundaries(segments) -> tuple[BoundarySegment, ...]:
    return tuple(BoundarySegment(b.lane_start_index, b.lane_end_index, b.boundary_feature_id, b.boundary_type)
                 for b in segments)


def _neighbors(neighbors) -> tuple[LaneNeighbor, ...]:
    return tuple(
        LaneNeighbor(n.feature_id, n.self_start_index, n.self_end_index, n.neighbor_start_index,
                     n.neighbor_end_index, _boundaries(n.boundaries))
        for n in neighbors
    )


def _tracks(proto: pb.Scenario, num_steps: int, where: str) -> Tracks:
    n = len(proto.tracks)
    table = np.zeros((n, num_steps, len(_STATE_FIELDS)), np.float64)
    for i, track in enumerate(proto.tracks):
        if len(track.states) != num_steps:
            raise ValueError(f"track {track.id} has {len(track.states)} states, scenario has {num_steps} timestamps")
        if num_steps:
            table[i] = [[getattr(s, f) for f in _STATE_FIELDS] for s in track.states]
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
    lane_index: dict[int, int] = {}
    stop_points: list[tuple[float, float, float]] = []
    for dms in proto.dynamic_map_states:
        for ls in dms.lane_states:
            if ls.lane not in lane_index:
                lane_index[ls.lane] = len(lane_index)
                p = ls.stop_point
                stop_points.append((p.x, p.y, p.z))
    steps = max(num_steps, len(proto.dynamic_map_states))
    states = np.zeros((steps, len(lane_index)), np.int8)
    observed = np.zeros((steps, len(lane_index)), bool)
    for s, dms in enumerate(proto.dynamic_map_states):
        for ls in dms.lane_states:
            j = lane_index[ls.lane]
            states[s, j] = ls.state
            observed[s, j] = True
    return SignalTable(
        lane_ids=np.array(list(lane_index), np.int64),
        states=states,
        observed=observed,
        stop_points=np.array(stop_points, np.float64).reshape(-1, 3),
    )


def _validity_gaps(tracks: Tracks) -> list[str]:
    issues = []
    for i in range(tracks.num_tracks):
        valid = tracks.valid[i]
        idx = np.flatnonzero(valid)
        if idx.size < 2:
            continue
        holes = np.flatnonzero(~valid[idx[0]:idx[-1] + 1]) + idx[0]
        if holes.size:
            code = int(tracks.object_type[i])
            kind = ObjectType(code).name.lower() if code in ObjectType._value2member_map_ else "object"
            issues.append(f"track {tracks.ids[i]} ({kind}) has validity gaps: {holes.size} invalid steps "
                          f"between its first and last valid step ({int(holes[0])}..{int(holes[-1])})")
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
    tracks = _tracks(proto, num_steps, where)
    n = tracks.num_tracks
    if proto.HasField("sdc_track_index") and not 0 <= proto.sdc_track_index < n:
        raise ValueError(f"sdc_track_index {proto.sdc_track_index} out of range for {n} tracks")
    for rp in proto.tracks_to_predict:
        if not 0 <= rp.track_index < n:
            raise ValueError(f"tracks_to_predict index {rp.track_index} out of range for {n} tracks")
    if not 0 <= proto.current_time_index < max(num_steps, 1):
        raise ValueError(f"current_time_index {proto.current_time_index} out of range for {num_steps} steps")

    lanes: dict[int, Lane] = {}
    road_lines: dict[int, RoadLine] = {}
    road_edges: dict[int, RoadEdge] = {}
    stop_signs: dict[int, StopSign] = {}
    polygons: dict[str, dict[int, PolygonFeature]] = {k: {} for k in _POLYGON_KINDS}
    order: list[tuple[str, int]] = []
    for feature in proto.map_features:
        kind = feature.WhichOneof("feature_data")
        fid = feature.id
        order.append((kind or "", fid))
        if kind == "lane":
            lc = feature.lane
            lanes[fid] = Lane(
                id=fid, polyline=_points(lc.polyline), type=lc.type, speed_limit_mph=lc.speed_limit_mph,
                interpolating=lc.interpolating, entry_lanes=tuple(lc.entry_lanes), exit_lanes=tuple(lc.exit_lanes),
                left_neighbors=_neighbors(lc.left_neighbors), right_neighbors=_neighbors(lc.right_neighbors),
                left_boundaries=_boundaries(lc.left_boundaries), right_boundaries=_boundaries(lc.right_boundaries),
            )
        elif kind == "road_line":
            road_lines[fid] = RoadLine(fid, feature.road_line.type, _points(feature.road_line.polyline))
        elif kind == "road_edge":
            road_edges[fid] = RoadEdge(fid, feature.road_edge.type, _points(feature.road_edge.polyline))
        elif kind == "stop_sign":
            p = feature.stop_sign.position
            stop_signs[fid] = StopSign(fid, tuple(feature.stop_sign.lane), np.array([p.x, p.y, p.z]))
        elif kind in polygons:
            polygons[kind][fid] = PolygonFeature(fid, _points(getattr(feature, kind).polygon))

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
