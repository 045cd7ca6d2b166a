"""Synthetic WOMD scenarios: records round-trip, maps are consistent, tracks are physically sane."""

from __future__ import annotations

import dataclasses
import itertools
from pathlib import Path

import numpy as np
import pytest
import shapely

from converters.womd import decode_scenario, encode_scenario, read_scenario
from converters.womd.synthetic import (
    BUNDLED_FILES,
    NUM_STEPS,
    SYNTHETIC_LAYOUTS,
    FourWayParams,
    HighwayMergeParams,
    TJunctionParams,
    build_synthetic,
    write_bundled,
    write_synthetic,
)
from converters.womd.tfrecord import TFRecordFile
from converters.womd.types import LaneType, ObjectType, Scenario, SignalState

BUNDLED_WOMD = Path(__file__).resolve().parents[1] / "networks" / "womd"

RED = (SignalState.STOP, SignalState.ARROW_STOP)
GO = (SignalState.GO, SignalState.ARROW_GO)
# Other parameters than the bundled ones: the checks must hold for them too.
VARIANTS = [
    ("four_way", {"seed": 1}),
    ("four_way", {"seed": 2, "through_lanes": 1, "lane_width": 3.2, "approach_length": 80.0, "kerb_radius": 6.0}),
    ("four_way", {"seed": 3, "through_lanes": 3, "approach_length": 150.0, "yaw_deg": 37.0}),
    ("highway_merge", {"seed": 4, "lanes": 2}),
    ("highway_merge", {"seed": 5, "length": 600.0, "yaw_deg": 110.0}),
    ("t_junction", {"seed": 6, "yaw_deg": -75.0, "shoulder_width": 2.0, "kerb_radius": 12.0}),
    ("t_junction", {"seed": 7, "num_vehicles": 4}),
]


@pytest.fixture(scope="module")
def built() -> dict[str, Scenario]:
    return {name: build_synthetic(name) for name in SYNTHETIC_LAYOUTS}


CASES = {**{name: (name, {}) for name in SYNTHETIC_LAYOUTS}, **{f"{n}{p}": (n, p) for n, p in VARIANTS}}


def decoded(key: str, built: dict[str, Scenario]) -> Scenario:
    """A case as read back from its record."""
    name, params = CASES[key]
    return decode_scenario(encode_scenario(built[name] if key == name else build_synthetic(name, **params)))


@pytest.fixture(scope="module", params=list(CASES))
def scenario(request, built) -> Scenario:
    """Every layout with default parameters, then the variants."""
    return decoded(request.param, built)


@pytest.fixture(scope="module", params=[key for key, (name, _) in CASES.items() if name == "four_way"])
def signalised(request, built) -> Scenario:
    return decoded(request.param, built)


def assert_same(a, b, where: str = "scenario") -> None:
    """Field-by-field equality of (nested) dataclasses, dicts, tuples and arrays, dtypes included."""
    if dataclasses.is_dataclass(a):
        assert type(a) is type(b), where
        for f in dataclasses.fields(a):
            if f.compare:
                assert_same(getattr(a, f.name), getattr(b, f.name), f"{where}.{f.name}")
    elif isinstance(a, np.ndarray):
        assert isinstance(b, np.ndarray) and a.dtype == b.dtype and a.shape == b.shape, where
        assert np.array_equal(a, b), where
    elif isinstance(a, dict):
        assert list(a) == list(b), where
        for k in a:
            assert_same(a[k], b[k], f"{where}[{k}]")
    elif isinstance(a, tuple):
        assert len(a) == len(b), where
        for k, (x, y) in enumerate(zip(a, b, strict=True)):
            assert_same(x, y, f"{where}[{k}]")
    else:
        assert a == b and type(a) is type(b), f"{where}: {a!r} != {b!r}"


# ------------------------------------------------------------------------------------------------
# Records


@pytest.mark.parametrize("name", SYNTHETIC_LAYOUTS)
def test_typed_round_trip(built, name):
    s = built[name]
    assert_same(decode_scenario(encode_scenario(s)), s)
    assert s.scenario_id == f"synthetic-{name}-0"


@pytest.mark.parametrize("name", BUNDLED_FILES)
def test_bundled_file_matches_builder_byte_for_byte(built, name):
    path = BUNDLED_WOMD / f"{name}.tfrecord"
    decoded = read_scenario(path)
    assert decoded.issues == ()
    assert TFRecordFile(path).read(0) == encode_scenario(decoded) == encode_scenario(built[name])
    assert_same(decoded, built[name])


def test_bundled_files_regenerate_identically(tmp_path):
    paths = write_bundled(tmp_path)
    assert sorted(p.rsplit("/", 1)[-1] for p in paths) == sorted(f"{n}.tfrecord" for n in (*BUNDLED_FILES, "mixed"))
    for path in paths:
        name = path.rsplit("/", 1)[-1]
        assert (BUNDLED_WOMD / name).read_bytes() == Path(path).read_bytes(), name


def test_mixed_file_holds_all_layouts():
    path = BUNDLED_WOMD / "mixed.tfrecord"
    assert len(TFRecordFile(path)) == len(BUNDLED_FILES)
    for index, name in enumerate(BUNDLED_FILES):
        assert TFRecordFile(path).read(index) == TFRecordFile(BUNDLED_WOMD / f"{name}.tfrecord").read(0)
        assert read_scenario(path, index).scenario_id == f"synthetic-{name}-0"


def test_write_synthetic_is_deterministic(tmp_path):
    a, b = tmp_path / "a.tfrecord", tmp_path / "b.tfrecord"
    written = write_synthetic("t_junction", a, seed=3, num_vehicles=5)
    write_synthetic("t_junction", b, seed=3, num_vehicles=5)
    assert a.read_bytes() == b.read_bytes()
    assert_same(read_scenario(a), written)
    assert written.scenario_id == "synthetic-t_junction-3"
    assert written.tracks.num_tracks == 5 + 2  # vehicles, the cyclist and the parked car
    other = build_synthetic("t_junction", seed=4, num_vehicles=5)
    assert not np.array_equal(other.tracks.x, written.tracks.x)


@pytest.mark.parametrize("layout, params", [
    ("four_way", {"through_lanes": 0}), ("four_way", {"approach_length": 30.0}), ("four_way", {"num_vehicles": 99}),
    ("four_way", {"speed_limit_mph": 70.0}), ("highway_merge", {"lanes": 4}), ("highway_merge", {"length": 200.0}),
    ("t_junction", {"lane_width": 1.0}), ("t_junction", {"minor_speed_limit_mph": 40.0}), ("t_junction", {"seed": -1}),
])
def test_invalid_params_are_rejected(layout, params):
    with pytest.raises(ValueError):
        build_synthetic(layout, **params)


def test_params_are_frozen_and_unknown_layouts_rejected():
    with pytest.raises(dataclasses.FrozenInstanceError):
        FourWayParams().seed = 3  # type: ignore[misc]
    assert HighwayMergeParams().lanes in (2, 3) and TJunctionParams().num_vehicles >= 4
    with pytest.raises(KeyError, match="roundabout"):
        build_synthetic("roundabout")


# ------------------------------------------------------------------------------------------------
# Maps


def polylines(s: Scenario):
    for table in (s.lanes, s.road_lines, s.road_edges):
        for f in table.values():
            yield f.id, f.polyline


def test_map_geometry_is_womd_like(scenario):
    assert not scenario.issues
    for fid, pts in polylines(scenario):
        step = np.linalg.norm(np.diff(pts[:, :2], axis=0), axis=1)
        assert len(pts) >= 2 and step.min() > 0.3 and step.max() < 0.6, fid
        assert np.all(pts[:, 2] == 0.0), fid
        assert np.all((pts[:, 0] > 900) & (pts[:, 0] < 2300) & (pts[:, 1] > -700) & (pts[:, 1] < 700)), fid
    ids = [fid for _, fid in scenario.feature_order]
    assert len(ids) == len(set(ids))
    assert not any(lane.interpolating for lane in scenario.lanes.values())
    expected = LaneType.FREEWAY if scenario.scenario_id.startswith("synthetic-highway") else LaneType.SURFACE_STREET
    assert {lane.type for lane in scenario.lanes.values()} == {expected}
    assert all(10 <= lane.speed_limit_mph <= 80 for lane in scenario.lanes.values())


def test_lane_links_meet_exactly_and_mirror(scenario):
    lanes = scenario.lanes
    links = 0
    for lane in lanes.values():
        for nxt in lane.exit_lanes:
            assert np.array_equal(lane.polyline[-1], lanes[nxt].polyline[0]), (lane.id, nxt)
            assert lane.id in lanes[nxt].entry_lanes
            links += 1
        for prev in lane.entry_lanes:
            assert lane.id in lanes[prev].exit_lanes
        # Linked lanes continue smoothly: no kink at the joint.
        for nxt in lane.exit_lanes:
            h = [np.arctan2(*(p[1, 1::-1] - p[0, 1::-1])) for p in (lane.polyline[-2:], lanes[nxt].polyline[:2])]
            assert abs(np.angle(np.exp(1j * (h[1] - h[0])))) < 0.1, (lane.id, nxt)
    assert links >= len(lanes) // 2


def test_neighbours_are_mutual_and_adjacent(scenario):
    lanes = scenario.lanes
    for lane in lanes.values():
        for side, other_side in (("left", "right"), ("right", "left")):
            for nb in getattr(lane, f"{side}_neighbors"):
                other = lanes[nb.feature_id]
                back = [m for m in getattr(other, f"{other_side}_neighbors") if m.feature_id == lane.id]
                assert len(back) == 1, (lane.id, nb.feature_id)
                m = back[0]
                assert (m.self_start_index, m.self_end_index) == (nb.neighbor_start_index, nb.neighbor_end_index)
                assert (m.neighbor_start_index, m.neighbor_end_index) == (nb.self_start_index, nb.self_end_index)
                assert 0 <= nb.self_start_index <= nb.self_end_index < len(lane.polyline)
                assert 0 <= nb.neighbor_start_index <= nb.neighbor_end_index < len(other.polyline)
                a, b = lane.polyline[nb.self_start_index, :2], other.polyline[nb.neighbor_start_index, :2]
                assert 2.8 <= np.linalg.norm(a - b) <= 4.6, (lane.id, nb.feature_id)
                # The neighbour really is on that side.
                d = lane.polyline[min(nb.self_start_index + 1, len(lane.polyline) - 1), :2] - a
                if nb.self_start_index == len(lane.polyline) - 1:
                    d = a - lane.polyline[nb.self_start_index - 1, :2]
                cross = d[0] * (b - a)[1] - d[1] * (b - a)[0]
                assert (cross > 0) == (side == "left"), (lane.id, side, nb.feature_id)


def test_references_exist_and_boundaries_lie_beside_their_lane(scenario):
    s = scenario
    lines = {**s.road_lines, **s.road_edges}
    for lane in s.lanes.values():
        segments = [*lane.left_boundaries, *lane.right_boundaries]
        segments += [b for nb in (*lane.left_neighbors, *lane.right_neighbors) for b in nb.boundaries]
        for seg in segments:
            assert 0 <= seg.lane_start_index <= seg.lane_end_index < len(lane.polyline)
            if seg.boundary_feature_id == 0:  # virtual boundary (a taper), like WOMD
                continue
            feature = lines[seg.boundary_feature_id]
            is_line = seg.boundary_feature_id in s.road_lines
            assert seg.boundary_type == (feature.type if is_line else 0), (lane.id, seg)
            for k in (seg.lane_start_index, seg.lane_end_index):
                d = np.linalg.norm(feature.polyline[:, :2] - lane.polyline[k, :2], axis=1).min()
                assert 1.2 < d < (2.4 if is_line else 3.2), (lane.id, seg.boundary_feature_id, k, d)  # edges: shoulder
        assert (lane.left_boundaries and lane.right_boundaries) or (lane.entry_lanes and lane.exit_lanes), lane.id
    for sign in s.stop_signs.values():
        assert sign.lanes and all(lid in s.lanes for lid in sign.lanes)
        for lid in sign.lanes:
            assert np.linalg.norm(s.lanes[lid].polyline[0, :2] - sign.position[:2]) < 10.0
    assert all(lid in s.lanes for lid in s.signals.lane_ids)
    ids = set(s.tracks.ids.tolist())
    assert len(ids) == s.tracks.num_tracks and set(s.objects_of_interest) <= ids


def test_road_edges_keep_the_road_on_their_left(scenario):
    lane_points = np.concatenate([lane.polyline[:, :2] for lane in scenario.lanes.values()])
    edge_types = {e.type for e in scenario.road_edges.values()}
    assert edge_types == {1}
    for edge in scenario.road_edges.values():
        pts = edge.polyline[:, :2]
        votes = []
        for k in range(0, len(pts) - 1, 10):
            mid, d = (pts[k] + pts[k + 1]) / 2, pts[k + 1] - pts[k]
            rel = lane_points - mid
            near = rel[np.argmin(np.linalg.norm(rel, axis=1))]
            if np.linalg.norm(near) < 6.0:
                votes.append(d[0] * near[1] - d[1] * near[0] > 0)
        assert votes and all(votes), edge.id
    # Lanes keep clear of the kerbs: a vehicle on the centreline stays on the paved area.
    for edge in scenario.road_edges.values():
        line = shapely.LineString(edge.polyline[:, :2])
        for lane in scenario.lanes.values():
            assert line.distance(shapely.LineString(lane.polyline[:, :2])) > 1.3, (edge.id, lane.id)


def turn_of(lane) -> float:
    p = lane.polyline[:, :2]
    h0, h1 = (np.arctan2(*(b - a)[::-1]) for a, b in ((p[0], p[1]), (p[-2], p[-1])))
    return float(np.angle(np.exp(1j * (h1 - h0))))


def turn_radius(lane) -> float:
    """Median radius of the curved part of a lane."""
    p = lane.polyline[:, :2]
    h = np.unwrap(np.arctan2(*np.diff(p, axis=0).T[::-1]))
    curvature = np.abs(np.diff(h)) / np.linalg.norm(np.diff(p, axis=0), axis=1)[1:]
    return float(np.median(1 / curvature[curvature > 1e-3]))


def test_four_way_layout(built):
    s = built["four_way"]
    n = FourWayParams().through_lanes
    sig = s.signals
    junction = [s.lanes[lid] for lid in sig.lane_ids]
    turns = np.degrees([turn_of(lane) for lane in junction])
    assert np.sum(np.abs(turns - 90) < 5) == 4 and np.sum(np.abs(turns + 90) < 5) == 4
    assert np.sum(np.abs(turns) < 5) == 4 * n and len(junction) == 4 * (n + 2)
    for lane, turn in zip(junction, turns, strict=True):
        assert len(lane.entry_lanes) == 1 and len(lane.exit_lanes) == 1
        approach = s.lanes[lane.entry_lanes[0]]
        assert 80 <= np.linalg.norm(approach.polyline[-1, :2] - approach.polyline[0, :2]) <= 150
        if abs(turn) > 45:
            assert 10 <= turn_radius(lane) <= 21, lane.id
        if turn > 45:  # left turns come from a dedicated bay
            assert approach.exit_lanes == (lane.id,)
    assert len(s.crosswalks) == 4 and all(len(c.polygon) == 4 for c in s.crosswalks.values())
    walker = np.flatnonzero(s.tracks.object_type == ObjectType.PEDESTRIAN)
    assert walker.size == 1
    xy = np.stack([s.tracks.x[walker[0]], s.tracks.y[walker[0]]], axis=1)
    crossing = [shapely.Polygon(c.polygon[:, :2]) for c in s.crosswalks.values()]
    assert any(poly.contains(shapely.points(xy)).sum() > 30 for poly in crossing)


def test_four_way_signals(built):
    sig = built["four_way"].signals
    lanes = built["four_way"].lanes
    assert sig.states.shape == (NUM_STEPS, sig.num_lanes) and sig.observed.all()
    for j, lid in enumerate(sig.lane_ids):
        assert np.array_equal(sig.stop_points[j], lanes[lid].polyline[0])
        assert lanes[lid].entry_lanes and lanes[lid].exit_lanes
    states = sig.states
    assert any(np.isin(col, RED).any() and np.isin(col, GO).any() for col in states.T)
    assert (states == SignalState.STOP).any() and (states == SignalState.GO).any()
    assert (states == SignalState.CAUTION).any() and (states == SignalState.ARROW_GO).any()
    # Only one phase has green at a time: lanes of one axis (east-west or north-south), lefts or the rest.
    axis = [round(np.degrees(np.arctan2(*(lanes[lid].polyline[1, 1::-1] - lanes[lid].polyline[0, 1::-1]))) / 90) % 2
            for lid in sig.lane_ids]
    left = [turn_of(lanes[lid]) > np.pi / 4 for lid in sig.lane_ids]
    for row in states:
        green = np.flatnonzero(np.isin(row, GO))
        assert len({(axis[k], left[k]) for k in green}) <= 1, row


def test_highway_layout(built):
    s = built["highway_merge"]
    lanes = s.lanes
    heads = [lane for lane in lanes.values() if not lane.entry_lanes]
    merge = [lane for lane in lanes.values() if len(lane.entry_lanes) == 2]
    assert len(heads) == HighwayMergeParams().lanes + 1 and len(merge) == 1
    (ramp,) = (lanes[e] for e in merge[0].entry_lanes if not lanes[e].right_neighbors)
    (nb,) = ramp.left_neighbors
    assert nb.self_start_index > 0 and nb.self_end_index == len(ramp.polyline) - 1  # partial: from the gore on
    mainline = lanes[nb.feature_id]
    assert nb.neighbor_start_index > 0 and nb.neighbor_end_index == len(mainline.polyline) - 1
    # The ramp joins the highway at a shallow angle.
    assert abs(np.degrees(turn_of(ramp))) < 15


def nearest_lane(s: Scenario, xy: np.ndarray, heading: float) -> int:
    best, best_d = -1, np.inf
    for lane in s.lanes.values():
        p = lane.polyline[:, :2]
        k = int(np.argmin(np.linalg.norm(p - xy, axis=1)))
        seg = p[min(k + 1, len(p) - 1)] - p[max(k - 1, 0)]
        if np.cos(np.arctan2(seg[1], seg[0]) - heading) < 0.8:
            continue
        d = np.linalg.norm(p[k] - xy)
        if d < best_d:
            best, best_d = lane.id, d
    return best


def test_highway_has_a_lane_change(built):
    s = built["highway_merge"]
    t = s.tracks
    changes = 0
    for i in range(t.num_tracks):
        seq = [nearest_lane(s, np.array([t.x[i, k], t.y[i, k]]), t.heading[i, k]) for k in np.flatnonzero(t.valid[i])]
        for a, b in itertools.pairwise(seq):
            if a != b:
                lane = s.lanes[a]
                assert b in lane.exit_lanes or b in [n.feature_id for n in lane.left_neighbors + lane.right_neighbors]
                changes += b in [n.feature_id for n in lane.left_neighbors + lane.right_neighbors]
    assert changes >= 1


def test_t_junction_layout(built):
    s = built["t_junction"]
    assert len(s.signals.lane_ids) == 0 and len(s.stop_signs) == 1
    (sign,) = s.stop_signs.values()
    assert len(sign.lanes) == 2 and all(len(s.lanes[lid].entry_lanes) == 1 for lid in sign.lanes)
    types = s.tracks.object_type
    assert (types == ObjectType.CYCLIST).sum() == 1
    speed = np.hypot(s.tracks.vx, s.tracks.vy)
    parked = [i for i in range(s.tracks.num_tracks) if s.tracks.valid[i].all() and speed[i].max() == 0]
    assert len(parked) == 1
    # Vehicles entering a stop-controlled lane have come to a stop just before it.
    starts = [s.lanes[lid].polyline[0, :2] for lid in sign.lanes]
    stopped = 0
    for i in np.flatnonzero(types == ObjectType.VEHICLE):
        xy = np.stack([s.tracks.x[i], s.tracks.y[i]], axis=1)
        for p in starts:
            d = np.linalg.norm(xy - p, axis=1)
            entered = np.flatnonzero((d < 1.0) & s.tracks.valid[i])
            if entered.size:
                before = (d < 6.0) & s.tracks.valid[i] & (np.arange(NUM_STEPS) <= entered[0])
                assert speed[i][before].min() < 0.3, i
                stopped += 1
    assert stopped >= 1


# ------------------------------------------------------------------------------------------------
# Tracks


def test_track_basics(scenario):
    s = scenario
    t = s.tracks
    assert s.num_steps == NUM_STEPS and s.current_time_index == 10
    assert np.allclose(s.timestamps_seconds, np.arange(NUM_STEPS) * 0.1) and s.timestamps_seconds[-1] == 9.0
    assert 0 <= s.sdc_track_index < t.num_tracks and t.object_type[s.sdc_track_index] == ObjectType.VEHICLE
    for rp in s.tracks_to_predict:
        assert t.valid[rp.track_index, s.current_time_index] and rp.difficulty in (1, 2)
    assert t.valid[s.sdc_track_index].all() and len(s.tracks_to_predict) >= 2
    vehicles = t.object_type == ObjectType.VEHICLE
    assert np.all((t.length[vehicles][t.valid[vehicles]] > 4.0) & (t.length[vehicles][t.valid[vehicles]] < 5.5))
    assert np.all(t.width[vehicles][t.valid[vehicles]] > 1.7) and np.all(t.height[t.valid] > 1.0)
    assert np.all(t.x[~t.valid] == 0) and np.all(t.length[~t.valid] == 0)
    # Some tracks enter or leave the map during the log; validity has no gaps.
    partial = 0
    for i in range(t.num_tracks):
        idx = np.flatnonzero(t.valid[i])
        assert idx.size >= 10 and np.all(np.diff(idx) == 1), i
        partial += idx.size < NUM_STEPS
    assert partial >= 1


def test_motion_is_physical(scenario):
    t = scenario.tracks
    for i in range(t.num_tracks):
        v = t.valid[i]
        xy = np.stack([t.x[i], t.y[i]], axis=1)[v]
        speed = np.hypot(t.vx[i], t.vy[i])[v]
        heading = t.heading[i][v].astype(np.float64)
        assert np.isfinite(xy).all() and np.isfinite(speed).all()
        assert speed.max() < 40.0
        step = np.linalg.norm(np.diff(xy, axis=0), axis=1)
        assert step.max() < 40.0 * 0.1, i  # no teleports
        accel = np.linalg.norm(np.diff(xy, 2, axis=0), axis=1) / 0.01
        assert accel.max() < 8.0, (i, accel.max())
        # Reported velocity matches the motion (central differences), heading is the direction of travel.
        fd = (xy[2:] - xy[:-2]) / 0.2
        vel = np.stack([t.vx[i], t.vy[i]], axis=1)[v][1:-1]
        assert np.abs(fd - vel).max() < 0.5, i
        moving = np.linalg.norm(fd, axis=1) > 1.0
        motion = np.arctan2(fd[:, 1], fd[:, 0])
        assert np.all(np.abs(np.angle(np.exp(1j * (motion - heading[1:-1]))))[moving] < 0.05), i
        going = speed > 0.1
        assert np.all(np.abs(np.angle(np.exp(1j * (np.arctan2(t.vy[i][v], t.vx[i][v]) - heading))))[going] < 1e-3)


def boxes(t, step: int) -> dict[int, shapely.Polygon]:
    out = {}
    for i in np.flatnonzero(t.valid[:, step]):
        c, h = np.array([t.x[i, step], t.y[i, step]]), float(t.heading[i, step])
        ahead = np.array([np.cos(h), np.sin(h)]) * t.length[i, step] / 2
        side = np.array([-np.sin(h), np.cos(h)]) * t.width[i, step] / 2
        out[int(i)] = shapely.Polygon([c + ahead + side, c - ahead + side, c - ahead - side, c + ahead - side])
    return out


def test_no_two_objects_overlap(scenario):
    t = scenario.tracks
    for step in range(NUM_STEPS):
        polys = boxes(t, step)
        items = list(polys.items())
        for a in range(len(items)):
            for b in range(a + 1, len(items)):
                (i, pa), (j, pb) = items[a], items[b]
                assert pa.intersection(pb).area < 1e-9, (step, int(t.ids[i]), int(t.ids[j]))


def test_red_lights_are_obeyed_and_green_is_used(signalised):
    s, t = signalised, signalised.tracks
    sig = s.signals
    waited = started = 0
    for j, lid in enumerate(sig.lane_ids):
        p = s.lanes[lid].polyline[:, :2]
        origin, d = p[0], (p[1] - p[0]) / np.linalg.norm(p[1] - p[0])
        same_stop = np.all(sig.stop_points[:, :2] == sig.stop_points[j, :2], axis=1)
        red = np.isin(sig.states[:, same_stop], RED).all(axis=1)
        for i in np.flatnonzero(t.object_type == ObjectType.VEHICLE):
            h = t.heading[i].astype(np.float64)
            centre = np.stack([t.x[i], t.y[i]], axis=1) - origin
            front = centre + (t.length[i] / 2)[:, None] * np.stack([np.cos(h), np.sin(h)], axis=1)
            along = front @ d
            lateral = np.abs(centre @ np.array([-d[1], d[0]]))
            in_lane = t.valid[i] & (lateral < 1.2) & (np.cos(h - np.arctan2(d[1], d[0])) > 0.9)
            for k in range(1, NUM_STEPS):
                if in_lane[k - 1] and in_lane[k] and along[k - 1] < 0 <= along[k]:
                    assert not red[k - 1], f"vehicle {t.ids[i]} runs the red light of lane {lid} at step {k}"
                    started += bool(np.hypot(t.vx[i, :k], t.vy[i, :k]).min() < 0.5)
            speed = np.hypot(t.vx[i], t.vy[i])
            waited += bool(np.any(in_lane & red & (along > -3.0) & (along < 0) & (speed < 0.5)))
    assert waited >= 2 and started >= 1  # someone waits at red, someone leaves the line on green
