"""Rewards and closed-loop metrics: SAT and off-road against shapely, a real SUMO run, scripted episodes."""

from __future__ import annotations

import math
import os
import subprocess

import numpy as np
import pytest
import shapely
import torch

from converters.geometry.boxes import box_corners
from converters.geometry.road_edges import RoadEdgeIndex
from scorp_sumo.metrics import (
    AgentRoads,
    KinematicsConfig,
    OffroadMap,
    RewardConfig,
    Routes,
    aggregate,
    box_overlap,
    constant_velocity,
    cross_overlap,
    episode_metrics,
    fast_planning_reward,
    format_aggregate,
    infeasible_steps,
    overlaps_any,
    pairwise_overlap,
    planning_reward,
)

TOL = 1e-6  # SAT and shapely may disagree only on pairs that touch: distance and intersection area below this


def random_boxes(rng: np.random.Generator, shape: tuple[int, ...], spread: float = 3.0) -> np.ndarray:
    """(..., 5) boxes near the origin, so that about half the pairs overlap."""
    return np.concatenate([rng.normal(0, spread, (*shape, 2)), rng.uniform(-math.pi, math.pi, (*shape, 1)),
                           rng.uniform(0.5, 6.0, (*shape, 1)), rng.uniform(0.4, 2.5, (*shape, 1))], axis=-1)


def polygons(boxes: np.ndarray) -> np.ndarray:
    return shapely.polygons(box_corners(*np.moveaxis(boxes, -1, 0)))


def test_sat_equals_shapely_on_random_pairs():
    rng = np.random.default_rng(0)
    a, b = random_boxes(rng, (5000,), 1.5), random_boxes(rng, (5000,), 1.5)
    b[:500, 2] = a[:500, 2]  # parallel boxes: edges that coincide are the SAT's degenerate case
    b[500:1000, 2] = a[500:1000, 2] + math.pi / 2
    ours = box_overlap(a, b)
    pa, pb = polygons(a), polygons(b)
    theirs = shapely.intersects(pa, pb)
    assert 0.3 < ours.mean() < 0.7
    differ = ours != theirs
    touching = (shapely.distance(pa, pb) < TOL) & (shapely.area(shapely.intersection(pa, pb)) < TOL)
    assert not (differ & ~touching).any()
    # Boxes placed to touch exactly (side by side, gap 0) and just apart.
    side = np.array([0.0, 0.0, 0.3, 4.0, 2.0])
    for gap, expect in ((0.0, True), (1e-3, False), (-1e-3, True)):
        other = side + np.array([-math.sin(0.3) * (2.0 + gap), math.cos(0.3) * (2.0 + gap), 0, 0, 0])
        assert bool(box_overlap(side, other)) is expect


def test_torch_overlap_equals_numpy_and_pairs_are_dense_sat():
    rng = np.random.default_rng(1)
    boxes, others = random_boxes(rng, (3, 9, 7), 6.0), random_boxes(rng, (3, 5, 7), 6.0)
    valid, others_valid = rng.random((3, 9, 7)) > 0.2, rng.random((3, 5, 7)) > 0.2
    pair = pairwise_overlap(boxes, valid)
    dense = box_overlap(boxes[:, :, None], boxes[:, None]) & valid[:, :, None] & valid[:, None]
    assert (pair == (dense & ~np.eye(9, dtype=bool)[:, :, None])).all() and pair.any()
    cross = cross_overlap(boxes, valid, others, others_valid)
    dense = box_overlap(boxes[:, :, None], others[:, None]) & valid[:, :, None] & others_valid[:, None]
    assert (cross == dense).all()
    t = [torch.as_tensor(x) for x in (boxes, valid, others, others_valid)]
    assert (pairwise_overlap(t[0], t[1]).numpy() == pair).all()
    assert (cross_overlap(*t).numpy() == cross).all()
    assert (overlaps_any(*t).numpy() == (pair.any(axis=-2) | cross.any(axis=-2))).all()


def ring(n: int, r: float, cx: float = 0.0, cy: float = 0.0) -> np.ndarray:
    a = np.linspace(0, 2 * math.pi, n, endpoint=False)
    return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])


@pytest.fixture(scope="module")
def road_area() -> shapely.Geometry:
    """A ring road with a hole, a straight road crossing it, and a separate square: boundary cases of all kinds."""
    ring_road = shapely.Polygon(ring(64, 40.0), [ring(48, 33.0)])
    cross = shapely.LineString([(-60, 3), (60, 3)]).buffer(3.5, cap_style="flat")
    return shapely.union_all([ring_road, cross, shapely.box(70, -10, 80, 0)])


def test_offroad_equals_shapely_covers(road_area):
    rng = np.random.default_rng(2)
    road = OffroadMap.build(road_area, cell=0.5)
    pts = rng.uniform(-70, 90, (20000, 2))
    verts = shapely.get_coordinates(road_area.boundary)
    edge = shapely.line_interpolate_point(road_area.boundary, rng.uniform(0, 1, 2000), normalized=True)
    pts = np.concatenate([pts, verts, shapely.get_coordinates(edge)])  # boundary points: covered, not contained
    expected = shapely.covers(road_area, shapely.points(pts))
    assert (road.points_offroad(pts) == ~expected).all()
    assert expected.mean() > 0.1 and (~expected).mean() > 0.1
    # Margins use the eroded / dilated polygon.
    for margin in (0.5, -0.5):
        m = OffroadMap.build(road_area, margin=margin, cell=0.5)
        expected = shapely.covers(road_area.buffer(-margin), shapely.points(pts[:20000]))
        assert (m.points_offroad(pts[:20000]) == ~expected).all()


def test_offroad_boxes_and_road_edges():
    lane = shapely.box(0, 0, 100, 3.5)
    road = OffroadMap.build(lane)
    boxes = np.array([[50, 1.75, 0, 4, 2], [50, 3.0, 0, 4, 2], [50, 1.75, math.pi / 2, 4, 2], [200, 0, 0, 4, 2]])
    assert road.boxes_offroad(boxes).tolist() == [False, True, True, True]
    assert road.boxes_offroad(boxes, np.array([True, False, True, False])).tolist() == [False, False, True, False]
    # A road edge 2 m above the lane (road on its left: drawn right to left) widens the road to the shoulder.
    edges = RoadEdgeIndex.from_polylines([np.array([[100.0, 5.5], [0.0, 5.5]])])
    wide = OffroadMap.build(lane, road_edges=edges)
    assert wide.boxes_offroad(boxes[:2]).tolist() == [False, False]
    assert wide.points_offroad(np.array([[50, 5.4], [50, 5.6]])).tolist() == [False, True]


def test_each_agent_is_scored_against_the_road_of_its_own_class():
    """A car lane beside a bike lane: a bicycle on the bike lane is on its road and off the car's, and the other
    way round, with the candidate dim of the reward (G, A, T, 5) or the steps of an episode (A, S, 5)."""
    car, bike = OffroadMap.build(shapely.box(0, 0, 100, 3.5)), OffroadMap.build(shapely.box(0, 3.5, 100, 5.0))
    on_car, on_bike = [50, 1.75, 0, 4.5, 1.8], [50, 4.25, 0, 1.6, 0.65]
    roads = AgentRoads((car, bike), np.array([0, 1, 0]))  # agents: car, bicycle, car
    boxes = np.array([[on_car, on_bike, on_bike], [on_car, on_car, on_car]])  # (G=2, A=3, 5)
    boxes = np.repeat(boxes[:, :, None], 4, axis=2)  # (G, A, T=4, 5)
    off = roads.boxes_offroad(boxes)  # (G, A, T)
    assert off[..., 0].tolist() == [[False, False, True], [False, True, False]]
    assert (off == off[..., :1]).all()
    valid = np.ones((2, 3, 4), bool)
    valid[0, 2, 1:] = False
    assert roads.boxes_offroad(boxes, valid)[0, 2].tolist() == [True, False, False, False]
    episode = roads.boxes_offroad(boxes[0], valid[0])  # (A, S)
    np.testing.assert_array_equal(episode, roads.boxes_offroad(boxes, valid)[0])
    for a, road in enumerate((car, bike, car)):  # the same answer as each agent's own map
        np.testing.assert_array_equal(off[:, a], road.boxes_offroad(boxes[:, a]))
    one = AgentRoads((car,), np.zeros(3, np.int64))
    np.testing.assert_array_equal(one.boxes_offroad(boxes), car.boxes_offroad(boxes))
    with pytest.raises(ValueError, match="A=3"):
        roads.boxes_offroad(boxes[:, :2])
    with pytest.raises(ValueError, match="indices into the 2 maps"):
        AgentRoads((car, bike), np.array([0, 2]))


def test_projection_equals_brute_force_and_torch():
    rng = np.random.default_rng(3)
    lines = [np.cumsum(rng.normal(0, 2, (int(rng.integers(3, 50)), 2)), axis=0) for _ in range(6)]
    routes = Routes.from_polylines(lines, simplify=0)
    xy = rng.normal(0, 8, (4, 6, 11, 2))
    s = routes.project(xy)
    for a, line in enumerate(lines):
        d = np.diff(line, axis=0)
        seg = np.hypot(d[:, 0], d[:, 1])
        cum = np.r_[0.0, np.cumsum(seg)]
        p = xy[:, a, :, None, :]  # (4, 11, 1, 2)
        t = np.clip(((p - line[:-1]) * d).sum(-1) / seg**2, 0, 1)
        dist = np.hypot(*np.moveaxis(p - line[:-1] - t[..., None] * d, -1, 0))
        k = dist.argmin(-1)
        expected = np.take_along_axis(cum[:-1] + t * seg, k[..., None], -1)[..., 0]
        np.testing.assert_allclose(s[:, a], expected, atol=1e-9)
    np.testing.assert_allclose(routes.project(torch.as_tensor(xy)).numpy(), s, atol=1e-9)


def full_search(routes: Routes, xy: np.ndarray) -> np.ndarray:
    """Projection on every segment of the route, same arithmetic as Routes.project: what its pruning must keep."""
    p = xy[..., None, :]  # (..., A, T, 1, 2)
    a, u, length = routes.start[:, None], routes.direction[:, None], routes.length[:, None]  # (A, 1, K, ...)
    rel_x, rel_y = p[..., 0] - a[..., 0], p[..., 1] - a[..., 1]
    t = np.minimum(np.maximum(rel_x * u[..., 0] + rel_y * u[..., 1], 0.0 * rel_x), length)
    ex, ey = rel_x - t * u[..., 0], rel_y - t * u[..., 1]
    d2 = np.where(routes.valid[:, None], ex * ex + ey * ey, math.inf)
    k = d2.argmin(axis=-1)[..., None]
    return np.take_along_axis(routes.s_start[:, None] + t, k, axis=-1)[..., 0]


def test_pruned_projection_equals_full_search_on_loops_and_far_points():
    rng = np.random.default_rng(7)
    arc = np.linspace(0, 2 * math.pi, 90)
    turn = np.linspace(0, math.pi, 12)[1:-1]
    hairpin = np.concatenate([np.column_stack([np.linspace(0, 60, 40), np.zeros(40)]),  # east, then back west
                              np.column_stack([60 + 0.4 * np.sin(turn), 0.4 - 0.4 * np.cos(turn)]),  # 0.8 m apart
                              np.column_stack([np.linspace(60, 0, 40), np.full(40, 0.8)])])
    lines = [
        hairpin,
        np.column_stack([20 * np.cos(1.5 * arc), 20 * np.sin(1.5 * arc)]),  # a ring and a half: passes itself
        np.column_stack([(5 + 3 * arc) * np.cos(3 * arc), (5 + 3 * arc) * np.sin(3 * arc)]),  # spiral, 9 m apart
        np.column_stack([30 * np.sin(2 * arc), 15 * np.sin(arc)]),  # figure eight: crosses itself
        np.array([[0.0, 0.0], [1e-3, 0.0], [50.0, 0.0]]),  # a very short segment first
        np.array([[10.0, 10.0], [11.0, 10.0]]),  # a single segment
    ] + [np.cumsum(rng.normal(0, 3, (int(rng.integers(3, 80)), 2)), axis=0) for _ in range(6)]
    origin = np.array([-7800.0, -6700.0])  # SUMO coordinates of converted WOMD scenarios are this large
    routes = Routes.from_polylines([line + origin for line in lines], simplify=0)
    g, steps = 6, 25
    ends = routes.start[np.arange(len(lines)), np.maximum(routes.valid.sum(axis=1) - 1, 0)]
    for spread in (0.0, 0.3, 3.0, 40.0):  # candidates: identical, close, apart, scattered over the whole route
        centre = origin + rng.uniform(-25, 25, (1, len(lines), steps, 2))
        centre[0, :, ::5] = ends[:, None] + rng.normal(0, 2, (len(lines), 1, 2))  # near the ends and beyond
        xy = centre + rng.normal(0, spread, (g, len(lines), steps, 2))
        xy[:, :, 3] = origin + rng.uniform(-3000, 3000, (g, len(lines), 2))  # far from every route
        xy[:, 0, 7] = origin + [30.0, 0.4] + rng.normal(0, 0.05, (g, 2))  # between the two branches of the hairpin
        s = routes.project(xy)
        np.testing.assert_array_equal(s, full_search(routes, xy))
        np.testing.assert_array_equal(routes.project(torch.as_tensor(xy)).numpy(), s)
        np.testing.assert_array_equal(routes.project(xy[2]), s[2])  # no leading dims
        assert (s >= 0).all() and (s <= routes.total[:, None] + 1e-9).all()
    # The two branches of the hairpin: points just off each go to their own branch, not to the other one.
    branches = np.zeros((2, len(lines), 1, 2))
    branches[0], branches[1] = origin + [30.0, 0.1], origin + [30.0, 0.7]
    s_hp = routes.project(branches)[:, 0, 0]
    np.testing.assert_allclose(s_hp, [30.0, routes.total[0] - 30.0], atol=1e-6)
    # A non-finite point gives NaN there and leaves the others of its agent and step exact.
    xy[1, 4, 9] = np.nan
    s = routes.project(xy)
    assert np.isnan(s[1, 4, 9]) and np.isnan(s).sum() == 1
    finite = np.ones(s.shape, bool)
    finite[1, 4, 9] = False
    np.testing.assert_array_equal(s[finite], full_search(routes, xy)[finite])
    np.testing.assert_array_equal(routes.project(torch.as_tensor(xy)).numpy(), s)


def test_overlap_broadcasts_leading_dims():
    rng = np.random.default_rng(8)
    boxes, others = random_boxes(rng, (4, 6, 5), 5.0), random_boxes(rng, (3, 5), 5.0)  # others shared by candidates
    valid, others_valid = rng.random((4, 6, 5)) > 0.1, rng.random((3, 5)) > 0.1
    dense = box_overlap(boxes[:, :, None], others[None, None]) & valid[:, :, None] & others_valid[None, None]
    assert (cross_overlap(boxes, valid, others, others_valid) == dense).all() and dense.any()
    pair = pairwise_overlap(boxes, valid)
    assert (overlaps_any(boxes, valid, others, others_valid) == (pair.any(axis=-2) | dense.any(axis=-2))).all()
    assert overlaps_any(boxes[:, :0], valid[:, :0], others, others_valid).shape == (4, 0, 5)


def test_kinematics_flags_hard_brake_and_sharp_turn_but_not_slow_turning():
    kin = KinematicsConfig()
    t = np.arange(11) * 0.1
    speed = np.where(t < 0.5, 10.0, 10.0 - 8.0 * (t - 0.5) / 0.1 * 0.1)  # from 0.5 s: -8 m/s² brake
    states = np.stack([np.cumsum(speed) * 0.1, 0 * t, 0 * t, speed], axis=-1)
    bad = infeasible_steps(states, np.ones(11, bool), kin)
    assert bad.tolist() == [False] * 5 + [True] * 5
    slow_turn = np.stack([0 * t, 0 * t, t * 0.5, np.full(11, 0.5)], axis=-1)  # 10 1/m at 0.5 m/s: not checked
    assert not infeasible_steps(slow_turn, np.ones(11, bool), kin).any()
    fast_turn = slow_turn.copy()
    fast_turn[:, 3] = 5.0  # 0.5 rad/s at 5 m/s: curvature 0.1 → fine; 2 rad/s → 0.4 → infeasible
    assert not infeasible_steps(fast_turn, np.ones(11, bool), kin).any()
    fast_turn[:, 2] = t * 2.0
    assert infeasible_steps(torch.as_tensor(fast_turn), torch.ones(11, dtype=torch.bool), kin).all()


def test_kinematics_limit_itself_is_feasible():
    kin = KinematicsConfig()
    for v0 in (8.0, 13.3, 29.7):
        steps = int(v0 / 0.6)
        speed = v0 - 0.6 * np.arange(steps + 1)  # braking at exactly 6 m/s², as a plan rolls it out
        states = np.stack([np.cumsum(speed) * 0.1, 0 * speed, 0 * speed, speed], axis=-1)
        assert (np.abs(np.diff(speed) / 0.1) > 6.0).any(), "rounding puts some steps a hair above the limit"
        assert not infeasible_steps(states, np.ones(steps + 1, bool), kin).any()
        as_float32 = torch.as_tensor(states, dtype=torch.float32)
        assert not infeasible_steps(as_float32, torch.ones(steps + 1, dtype=torch.bool), kin).any()
        harder = states.copy()
        harder[:, 3] = v0 - 0.601 * np.arange(steps + 1)  # 6.01 m/s²
        assert infeasible_steps(harder, np.ones(steps + 1, bool), kin).all()
    t = np.arange(11) * 0.1
    at_limit_turn = np.stack([0 * t, 0 * t, t * 0.3 * 10.0, np.full(11, 10.0)], axis=-1)  # κ = 0.3 1/m at 10 m/s
    assert not infeasible_steps(at_limit_turn, np.ones(11, bool), kin).any()


def constant_tracks(x0, y0, heading, speed, steps, size=(4.0, 2.0)) -> tuple[np.ndarray, np.ndarray]:
    """(A, S, 5) boxes and (A, S) speeds moving straight at constant speed."""
    st = constant_velocity(np.column_stack([x0, y0, heading, speed]).astype(float), steps - 1, 0.1)  # (A, S, 4)
    boxes = np.concatenate([st[..., :3], np.broadcast_to(np.array(size, float), (*st.shape[:2], 2))], -1)
    return boxes, st[..., 3]


def test_scripted_episode_gives_the_constructed_metrics():
    road = OffroadMap.build(shapely.box(-10, -20, 200, 20))
    s = 50
    boxes, speed = constant_tracks([0, 0, 0, 100], [-15, 0, 10, 0], [0, 0, 0, 0], [10, 10, 10, 5], s)
    boxes[0, :, 1] -= np.maximum(np.arange(s) - 19, 0) * 0.5  # agent 0 drifts: on the edge y=-20 at 27, out at 28
    boxes[2, 25:, 1] = 2.0  # agent 2 jumps beside agent 1 at step 25 (overlap 0 → 2 m between centres, width 2)
    boxes[2, 25:, 0] = boxes[1, 25:, 0]
    speed[3, 30] = 4.0  # agent 3 brakes at -10 m/s² for one step and speeds up again: two infeasible steps
    valid = np.ones((4, s), bool)
    ref = boxes[..., :2] + np.array([0.0, 3.0])  # reference 3 m to the side all along → ADE = 3
    m = episode_metrics(boxes, speed, valid, np.zeros((0, s, 5)), np.zeros((0, s), bool), road, ref, valid)
    assert m.values["CR"] == 50.0 and m.values["OR"] == 25.0
    assert m.first_collision.tolist() == [-1, 25, 25, -1]
    assert m.first_offroad.tolist() == [28, -1, -1, -1]
    assert m.values["AS"] == pytest.approx((35 * s - 1) / (4 * s)) and m.values["ADE"] == pytest.approx(3.0)
    assert m.values["Kin"] == pytest.approx(100 * 2 / (4 * (s - 1)))
    assert m.counted.all()


def test_episode_edge_cases():
    road = OffroadMap.build(shapely.box(-10, -5, 200, 5))
    s = 20
    boxes, speed = constant_tracks([0, 3, 50, 100], [0, 0, 0, 0], [0, 0, 0, 0], [5, 5, 5, 5], s)
    boxes[3, :5, 1] = 4.5  # agent 3 starts half off the road, comes back at step 5: not an off-road event
    boxes[3, 12, 1] = 4.5  # ... but leaving again at step 12 is
    valid = np.ones((4, s), bool)
    valid[2, 10:] = False  # agent 2 leaves the map at step 10
    valid[1, 5:8] = False
    bg, _ = constant_tracks([50.5], [0.0], [0.0], [5.0], s)  # overlapping agent 2 from step 0: forgiven...
    bg[0, 6:, 0] += 10.0  # ... separated from step 6 ...
    bg[0, 8:9, 0] = boxes[2, 8:9, 0]  # ... back in contact at step 8: a collision
    m = episode_metrics(boxes, speed, valid, bg, np.ones((1, s), bool), road, boxes[..., :2], valid)
    # Agents 0 and 1 overlap from step 0 (4 m long, 3 m apart) and never separate while both valid: forgiven.
    assert m.first_collision.tolist() == [-1, -1, 8, -1]
    assert m.first_offroad.tolist() == [-1, -1, -1, 12]
    assert m.values["CR"] == 25.0 and m.values["OR"] == 25.0 and m.values["ADE"] == 0.0
    none = episode_metrics(boxes, speed, np.zeros((4, s), bool), bg, np.ones((1, s), bool), road, boxes[..., :2],
                           valid)
    assert all(math.isnan(v) for v in none.values.values()) and not none.counted.any()


def test_aggregate_and_format():
    agg = aggregate([{"CR": 10.0, "AS": 5.0}, {"CR": 20.0, "AS": math.nan}, {"CR": 30.0, "AS": 7.0}])
    assert agg["CR"] == (20.0, 10.0) and agg["AS"] == (6.0, pytest.approx(math.sqrt(2)))
    assert format_aggregate(agg) == "CR 20.00 ± 10.00 % | AS 6.00 ± 1.41 m/s"


def reward_inputs(g: int = 3, a: int = 2, h: int = 40):
    """Two agents driving east on a straight road at 10 m/s, one background car ahead in lane 0."""
    t = np.arange(h + 1) * 0.1
    states = np.zeros((g, a, h + 1, 4))
    states[:, 0, :, 0], states[:, 1, :, 0] = 10 * t, 10 * t
    states[:, 1, :, 1] = 4.0
    states[..., 3] = 10.0
    size = np.array([[4.0, 2.0], [4.0, 2.0]])
    routes = Routes.from_polylines([np.array([[-10.0, 0.0], [500.0, 0.0]]), np.array([[-10.0, 4.0], [500.0, 4.0]])])
    road = OffroadMap.build(shapely.box(-20, -2, 600, 6))
    bg_state, bg_size = np.array([[15.0, 0.0, 0.0, 5.0]]), np.array([[4.0, 2.0]])  # caught up after 2.2 s
    return states, size, np.ones((g, a, h + 1), bool), bg_state, bg_size, np.ones(1, bool), routes, road


def test_reward_orders_candidates_and_respects_weights():
    states, size, valid, bg, bg_size, bg_valid, routes, road = reward_inputs()
    states[1, 0, :, 0] = np.minimum(states[1, 0, :, 0], 20.0)  # candidate 1: agent 0 stops before the car ahead
    states[1, 0, 20:, 3] = 0.0
    states[2, 1, :, 1] = 4.0 + np.arange(41) * 0.05  # candidate 2: agent 1 drifts off the road (y > 6)
    cfg = RewardConfig(s_max=1.0, safe_progress=False)
    r = fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road, cfg)
    assert r.terms["collision"][0, 0] < 0 and r.terms["collision"][1, 0] == 0  # candidate 0 hits the car ahead
    assert r.total[1] > r.total[0]
    assert r.terms["offroad"][2, 1] < 0 and r.terms["offroad"][0].sum() == 0
    np.testing.assert_allclose(r.terms["efficiency"][0], [40.0, 40.0])  # 1 m per step / s_max 1 m, 40 steps
    np.testing.assert_allclose(r.terms["efficiency"][1, 0], 20.0)  # 20 m of progress
    expected = (8 * r.terms["collision"] + r.terms["offroad"] + 4 * r.terms["efficiency"]) / 40  # (G, A)
    np.testing.assert_allclose(r.per_agent, expected)  # each agent's own R_ENV
    np.testing.assert_allclose(r.total, expected.mean(axis=-1))
    half = fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road,
                                RewardConfig(s_max=2.0, safe_progress=False))
    np.testing.assert_allclose(half.terms["efficiency"], r.terms["efficiency"] / 2)  # proportional to distance
    w = RewardConfig(s_max=1.0, w_collision=0.0, w_efficiency=1.0, w_offroad=3.0, safe_progress=False)
    rw = fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road, w)
    np.testing.assert_allclose(rw.total, (3 * r.terms["offroad"] + r.terms["efficiency"]).mean(axis=-1) / 40)


def test_safe_progress_earns_nothing_while_colliding_or_off_the_road():
    states, size, valid, bg, bg_size, bg_valid, routes, road = reward_inputs()
    states[2, 1, :, 1] = 4.0 + np.arange(41) * 0.05  # candidate 2: agent 1 drifts off the road (y > 6)
    free = fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road,
                                RewardConfig(s_max=1.0, safe_progress=False))
    safe = fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road, RewardConfig(s_max=1.0))
    hit, off = free.terms["collision"][0, 0], free.terms["offroad"][2, 1]  # -steps colliding / off the road
    assert hit < 0 and off < 0
    # Agent 0 hits the car ahead (every candidate): those steps' progress (1 m each, s_max 1) is gone.
    np.testing.assert_allclose(safe.terms["efficiency"][:, 0], free.terms["efficiency"][:, 0] + hit)
    np.testing.assert_allclose(safe.terms["efficiency"][2, 1], free.terms["efficiency"][2, 1] + off)
    np.testing.assert_allclose(safe.terms["efficiency"][:2, 1], free.terms["efficiency"][:2, 1])  # on the road
    assert (safe.total < free.total).all()


def test_collision_persists_from_first_contact_to_the_end_of_the_horizon():
    states, size, valid, bg, bg_size, bg_valid, routes, road = reward_inputs()
    bg[0, 0] = 15.05  # agent 0 (10 m/s) closes 0.5 m per step: overlap at steps 23..38, then it is through the car
    states[1, 0, :, 0] = np.minimum(states[1, 0, :, 0], 8.0)  # candidate 1: agent 0 stops 3 m short of it
    states[1, 0, 9:, 3] = 0.0
    steps = fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road, RewardConfig(s_max=1.0))
    ends = fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road,
                                RewardConfig(s_max=1.0, collision_persists=True))
    np.testing.assert_allclose(steps.terms["collision"][[0, 2], 0], -16.0)  # the 16 steps of overlap
    np.testing.assert_allclose(ends.terms["collision"][[0, 2], 0], -18.0)  # steps 23..40
    np.testing.assert_allclose(ends.terms["efficiency"][[0, 2], 0], 22.0)  # 1 m per step until the contact
    np.testing.assert_allclose(steps.terms["efficiency"][[0, 2], 0], 24.0)  # ... and again once through
    np.testing.assert_allclose(ends.per_agent[0, 0], (8 * -18.0 + 4 * 22.0) / 40)
    for r in (steps, ends):  # the candidate that stops short collides with nothing; agent 1 never does
        assert r.terms["collision"][1, 0] == 0 and (r.terms["collision"][:, 1] == 0).all()
    np.testing.assert_allclose(ends.terms["efficiency"][1], steps.terms["efficiency"][1])


def test_at_fault_spares_the_agent_hit_from_behind_or_standing_and_charges_the_rest():
    from scorp_sumo.metrics.geometry import overlaps_at_fault

    # (A=4, T=2, 5): 0 runs into the back of 1; 2 meets a background car head-on; 3 stands, a car backs into it.
    boxes = np.zeros((4, 2, 5))
    boxes[..., 3:] = 4.5, 2.0
    boxes[0, :, 0], boxes[1, :, 0] = 0.0, 4.0
    boxes[2, :, :2] = 100.0, 0.0
    boxes[3, :, :2] = 200.0, 0.0
    boxes[0, 1, 1] = 30.0  # step 1: 0 has swerved away, nothing overlaps it
    others = np.zeros((2, 2, 5))
    others[..., 3:] = 4.5, 2.0
    others[0, :, :3] = 104.0, 0.0, math.pi  # facing 2
    others[1, :, :2] = 196.0, 0.5  # behind 3's centre, which heads east
    speed = np.full((4, 2), 5.0)
    speed[3] = 0.0
    valid, others_valid = np.ones((4, 2), bool), np.ones((2, 2), bool)
    fault = overlaps_at_fault(boxes, speed, valid, others, others_valid)  # (A, T)
    contact = overlaps_any(boxes, valid, others, others_valid)
    assert contact[:, 0].all() and contact[:, 1].tolist() == [False, False, True, True]
    assert fault[:, 0].tolist() == [True, False, True, False]  # the follower and both head-on, not the hit ones
    assert fault[:, 1].tolist() == [False, False, True, False]
    boxes[1, :, 2] = math.pi  # 1 turned round: now 0 and 1 meet head-on, each at fault
    assert overlaps_at_fault(boxes, speed, valid, others, others_valid)[:2, 0].tolist() == [True, True]
    speed[3] = 1.0  # 3 moving, still hit from behind: not its fault
    assert not overlaps_at_fault(boxes, speed, valid, others, others_valid)[3].any()
    others_valid[1] = False
    assert not overlaps_any(boxes, valid, others, others_valid)[3].any()
    t = overlaps_at_fault(*(torch.as_tensor(x) for x in (boxes[None], speed, valid, others, others_valid)))
    assert t.shape == (1, 4, 2) and t.dtype == torch.bool  # tensors and leading dims, as overlaps_any
    # No background at all (a scene SUMO has emptied), or no agents: the same shapes as overlaps_any.
    alone = overlaps_at_fault(np.repeat(boxes[None], 3, 0), speed, valid, others[:0], others_valid[:0])  # (3, A, T)
    assert alone.shape == (3, 4, 2) and alone[:, :, 0].tolist() == [[True, True, False, False]] * 3  # 0, 1 head-on
    assert overlaps_at_fault(boxes[:0], speed[:0], valid[:0], others, others_valid).shape == (0, 2)


def test_at_fault_reward_charges_the_follower_not_the_leader():
    states, size, valid, bg, bg_size, bg_valid, routes, road = reward_inputs()
    states[:, 1, :, 1] = states[:, 0, :, 1]  # agent 1 drives in agent 0's lane ...
    states[:, 1, :, 0] = states[:, 0, :, 0] + 3.0  # ... 3 m ahead of it: overlapping all the way
    bg_valid[:] = False
    every = fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road, RewardConfig(s_max=1.0))
    fault = fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road,
                                 RewardConfig(s_max=1.0, at_fault=True))
    np.testing.assert_allclose(every.terms["collision"], -40.0)  # both agents, every step of the horizon
    np.testing.assert_allclose(fault.terms["collision"][:, 0], -40.0)  # the follower
    np.testing.assert_allclose(fault.terms["collision"][:, 1], 0.0)  # the leader is hit from behind
    assert (fault.per_agent[:, 1] > every.per_agent[:, 1]).all()  # ... and keeps its progress too


def test_headway_flags_who_would_reach_another_within_the_time_and_no_one_else():
    from scorp_sumo.metrics.reward import within_headway

    me = np.array([[[0.0, 0.0, 0.0, 4.5, 2.0]]])  # (A=1, T=1, 5) heading east; its front at x = 2.25
    ahead, behind = [12.0, 0.0, 0.0, 4.5, 2.0], [-12.0, 0.0, 0.0, 4.5, 2.0]  # gaps of 7.5 m
    others = np.array([[ahead], [behind]])  # (B=2, T=1, 5)
    ok, both = np.ones((1, 1), bool), np.ones((2, 1), bool)

    def flag(speed: float, seconds: float, valid: np.ndarray = both) -> bool:
        return bool(within_headway(me, np.array([[speed]]), ok, others, valid, seconds)[0, 0])

    assert flag(10.0, 1.0)  # reaches 10 m ahead within 1 s
    assert not flag(10.0, 0.5) and not flag(0.0, 1.0)  # 5 m; standing
    assert not flag(10.0, 1.0, np.array([[False], [True]]))  # only the one behind is there
    rotated = me.copy()
    rotated[..., 2] = math.pi  # heading west: the one behind is now ahead
    assert within_headway(rotated, np.array([[10.0]]), ok, others, np.array([[False], [True]]), 1.0)[0, 0]
    pair = np.concatenate([me, np.array([[ahead]])])  # (A=2, T=1, 5): a controlled agent ahead, none else
    flags = within_headway(pair, np.array([[10.0], [10.0]]), np.ones((2, 1), bool), others[:0], both[:0], 1.0)
    assert flags[:, 0].tolist() == [True, False]  # not its own box; the leader has no one ahead


def test_headway_penalty_counts_the_steps_before_contact():
    states, size, valid, bg, bg_size, bg_valid, routes, road = reward_inputs()
    bg[0, 0] = 15.05  # agent 0 (10 m/s) closes 0.5 m per step on the car ahead: contact at steps 23..38
    states[1, 0, :, 0] = np.minimum(states[1, 0, :, 0], 8.0)  # candidate 1: agent 0 stops 3 m short of it
    states[1, 0, 9:, 3] = 0.0
    cfg = RewardConfig(s_max=1.0, w_headway=2.0, headway_s=0.77)  # reach 7.7 m at 10 m/s
    r = fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road, cfg)
    # The gap is 11.05 - 0.5 h m at step h: under 7.7 m from h = 7; the contact steps are collisions only.
    np.testing.assert_allclose(r.terms["headway"][[0, 2], 0], -16.0)  # steps 7..22
    np.testing.assert_allclose(r.terms["headway"][1, 0], -2.0)  # steps 7 and 8, then it stands
    assert (r.terms["headway"][:, 1] == 0).all()  # agent 1 has its lane to itself
    expected = (8 * r.terms["collision"] + r.terms["offroad"] + 4 * r.terms["efficiency"]
                + 2 * r.terms["headway"]) / 40
    np.testing.assert_allclose(r.per_agent, expected)
    paper = fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road,
                                 RewardConfig(s_max=1.0, headway_s=0.77))
    assert "headway" not in paper.terms  # weight 0, the paper's R_ENV: not computed
    np.testing.assert_allclose(paper.per_agent, expected - 2 * r.terms["headway"] / 40)


def test_fast_mode_equals_branch_states_when_background_is_constant_velocity():
    states, size, valid, bg, bg_size, bg_valid, routes, road = reward_inputs(g=4)
    states[2, 0, :, 0] *= 1.3
    fast = fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road)
    bg_states = constant_velocity(bg, 40, 0.1)  # what a branch with a constant-velocity car returns
    bg_boxes = np.concatenate([bg_states[..., :3], np.broadcast_to(bg_size[:, None], (1, 41, 2))], -1)
    ctrl_boxes = np.concatenate([states[..., :3], np.broadcast_to(size[None, :, None], (4, 2, 41, 2))], -1)
    branch = planning_reward(ctrl_boxes, states[..., 3], valid, np.repeat(bg_boxes[None], 4, 0),
                             np.ones((4, 1, 41), bool), routes, road)
    np.testing.assert_array_equal(fast.total, branch.total)
    for k in fast.terms:
        np.testing.assert_array_equal(fast.terms[k], branch.terms[k])


def test_configs_refuse_bad_values():
    with pytest.raises(ValueError, match="w_collision"):
        RewardConfig(w_collision=-1)
    with pytest.raises(ValueError, match="s_max"):
        RewardConfig(s_max=0)
    with pytest.raises(ValueError, match="headway_s"):
        RewardConfig(headway_s=-1)
    with pytest.raises(ValueError, match="horizon"):
        RewardConfig(horizon=0)
    with pytest.raises(ValueError, match="max_accel"):
        KinematicsConfig(max_accel=0)
    states, size, valid, bg, bg_size, bg_valid, routes, road = reward_inputs(h=10)
    with pytest.raises(ValueError, match="horizon"):
        fast_planning_reward(states, size, valid, bg, bg_size, bg_valid, routes, road)


NODES = '<nodes><node id="a" x="0" y="0"/><node id="b" x="300" y="0"/></nodes>'
EDGES = '<edges><edge id="e" from="a" to="b" numLanes="2" speed="30" width="3.6"/></edges>'
ROUTES = """<routes>
  <vType id="truck" length="5" width="2.5" minGap="1" sigma="0"/>
  <route id="r" edges="e"/>
  <vehicle id="lead" type="truck" route="r" depart="0" departLane="0" departPos="60"/>
  <vehicle id="follow" type="truck" route="r" depart="0" departLane="0" departPos="40"/>
  <vehicle id="left" type="truck" route="r" depart="0" departLane="0" departPos="150"/>
  <vehicle id="right" type="truck" route="r" depart="0" departLane="1" departPos="150"/>
</routes>"""


def test_real_sumo_rear_end_and_side_swipe(tmp_path):
    import libsumo
    import sumo

    (tmp_path / "n.nod.xml").write_text(NODES)
    (tmp_path / "n.edg.xml").write_text(EDGES)
    (tmp_path / "r.rou.xml").write_text(ROUTES)
    net = tmp_path / "n.net.xml"
    subprocess.run([os.path.join(sumo.SUMO_HOME, "bin", "netconvert"), "-n", str(tmp_path / "n.nod.xml"),
                    "-e", str(tmp_path / "n.edg.xml"), "-o", str(net), "--no-warnings"],
                   check=True, capture_output=True)
    libsumo.start(["sumo", "-n", str(net), "-r", str(tmp_path / "r.rou.xml"), "--step-length", "0.1",
                   "--collision.action", "warn", "--collision.mingap-factor", "0", "--no-warnings", "--no-step-log"])
    try:
        libsumo.simulationStep()
        ids = ("lead", "follow", "left", "right")
        y0, y1 = (libsumo.lane.getShape(f"e_{i}")[0][1] for i in (0, 1))
        for v in ids:
            libsumo.vehicle.setSpeedMode(v, 0)
            libsumo.vehicle.setLaneChangeMode(v, 0)
        boxes, reported = [], []
        for k in range(20):
            hit = k >= 10  # both events start at step 10
            # Front-bumper positions: the follower's front 0.5 m into the lead's rear; the side pair 0.3 m
            # into each other sideways, each still nearer its own lane centre.
            side = 0.7 if hit else 0.5
            fronts = {"lead": (65.0 + k, y0, 0), "follow": (65.0 + k - 5.0 + (0.5 if hit else -2.0), y0, 0),
                      "left": (155.0 + k, y0 + side, 0), "right": (155.0 + k, y1 - side, 1)}
            for v, (x, y, lane) in fronts.items():
                libsumo.vehicle.moveToXY(v, "e", lane, x, y, 90.0, keepRoute=2)
                libsumo.vehicle.setSpeed(v, 10.0)
            libsumo.simulationStep()
            reported.append({frozenset((c.collider, c.victim)) for c in libsumo.simulation.getCollisions()})
            row = []
            for v in ids:
                (fx, fy), h = libsumo.vehicle.getPosition(v), math.radians(90.0 - libsumo.vehicle.getAngle(v))
                length, width = libsumo.vehicle.getLength(v), libsumo.vehicle.getWidth(v)
                row.append([fx - length / 2 * math.cos(h), fy - length / 2 * math.sin(h), h, length, width])
            boxes.append(row)
    finally:
        libsumo.close()
    boxes = np.array(boxes).transpose(1, 0, 2)  # (4, 20, 5)
    ours = pairwise_overlap(boxes, np.ones((4, 20), bool))
    rear, side = ours[0, 1], ours[2, 3]
    assert rear.tolist() == [False] * 10 + [True] * 10
    assert side.tolist() == [False] * 10 + [True] * 10
    assert not ours[0, 2:].any() and not ours[1, 2:].any()
    sumo_rear = [frozenset(("lead", "follow")) in r for r in reported]
    sumo_side = [frozenset(("left", "right")) in r for r in reported]
    assert any(sumo_rear[10:]) and not any(sumo_rear[:10])  # SUMO sees the rear-end ...
    assert not any(sumo_side)  # ... and misses the side-swipe that our check counts


def test_first_contacts_tell_the_partner_the_geometry_and_the_fault():
    from scorp_sumo.metrics.contacts import contact_table, first_contacts

    # S = 3 steps. CAV 0 (east, 8 m/s) runs into the back of CAV 1 at step 1; CAV 2 meets a background car
    # head-on at step 2; CAV 3 never touches anything.
    ctrl = np.zeros((4, 3, 5))
    ctrl[..., 3:] = 4.5, 2.0
    ctrl[0, :, 0] = [-10.0, 0.0, 0.0]
    ctrl[1, :, 0] = 4.0
    ctrl[2, :, :2] = 100.0, 0.0
    ctrl[3, :, :2] = 300.0, 0.0
    bg = np.zeros((2, 3, 5))
    bg[..., 3:] = 4.5, 2.0
    bg[0, :, :3] = [[120.0, 0.0, math.pi], [110.0, 0.0, math.pi], [104.0, 0.0, math.pi]]
    bg[1, :, :2] = 500.0, 0.0
    speed = np.full((4, 3), 8.0)
    speed[1] = 0.0
    valid, bg_valid = np.ones((4, 3), bool), np.ones((2, 3), bool)
    m = episode_metrics(ctrl, speed, valid, bg, bg_valid, None, ctrl[..., :2], valid)
    contacts = first_contacts(ctrl, speed, valid, bg, bg_valid, m.first_collision)
    by_agent = {c.agent: c for c in contacts}
    assert sorted(by_agent) == [0, 1, 2]  # CAV 3 is clear
    follower, leader, head_on = by_agent[0], by_agent[1], by_agent[2]
    assert (follower.step, follower.with_controlled, follower.partner) == (1, True, 1)
    assert (follower.where, follower.heading, follower.at_fault) == ("front", "same", True)
    assert (leader.where, leader.heading, leader.at_fault, leader.speed) == ("rear", "same", False, 0.0)
    assert (head_on.step, head_on.with_controlled, head_on.partner) == (2, False, 0)
    assert (head_on.where, head_on.heading, head_on.at_fault) == ("front", "opposite", True)
    assert head_on.kind == "background front opposite"
    table = contact_table(contacts, 4)
    assert table.startswith("3 first contacts of 4 controlled agents (CR 75.00 %), 2 at fault, 2 with another CAV")
    assert "CAV rear same" in table and len(table.splitlines()) == 2 + 3
