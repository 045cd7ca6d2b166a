"""Exact branching and a closed loop that never corrupts itself, on SUMO scenarios built with SUMO's own
tools (random flows, route distributions, sigma > 0, actuated lights, persons) and on converted WOMD bundles."""

from __future__ import annotations

import math
from pathlib import Path

import libsumo
import numpy as np
import pytest

from converters.convert import Configs, convert_all
from scorp_sumo.metrics import RewardConfig, Routes
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig
from scorp_sumo.sim.env import branch_reward, road_map

from conftest import BUNDLED_WOMD, ROOT

RANDOM = {name: ROOT / "networks" / "sumo" / name / f"{name}.sumocfg"
          for name in ("grid_actuated", "spider_routes", "random_mixed")}
EVERYONE = 1e5  # area radius that keeps every agent in the snapshot
H = 40


@pytest.fixture(scope="module")
def converted(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("branch-bundles")
    outcomes = list(convert_all([BUNDLED_WOMD / "four_way.tfrecord"], out, Configs()))
    assert all(o.status == "converted" for o in outcomes), [o.message for o in outcomes]
    return {"four_way": out / outcomes[0].folder}


SCENARIOS = [*RANDOM, "womd:four_way", "womd:real"]


@pytest.fixture
def scenario(request: pytest.FixtureRequest) -> Path:
    name = request.param
    if name == "womd:real":
        return request.getfixturevalue("real_bundle")
    if name.startswith("womd:"):
        return request.getfixturevalue("converted")[name.removeprefix("womd:")]
    return RANDOM[name]


def constant_velocity(states: np.ndarray, steps: int) -> np.ndarray:
    """(A, 4) → (A, steps, 4)."""
    t = 0.1 * np.arange(1, steps + 1)
    x = states[:, None, 0] + np.cos(states[:, None, 2]) * states[:, None, 3] * t
    y = states[:, None, 1] + np.sin(states[:, None, 2]) * states[:, None, 3] * t
    return np.stack([x, y, np.repeat(states[:, None, 2], steps, 1), np.repeat(states[:, None, 3], steps, 1)], -1)


def braking(states: np.ndarray, steps: int, decel: float = 3.0) -> np.ndarray:
    """Straight on, braking at ``decel`` m/s² to a stop."""
    v = np.maximum(states[:, None, 3] - decel * 0.1 * np.arange(1, steps + 1), 0.0)  # (A, T)
    s = np.cumsum(v * 0.1, axis=1)
    x = states[:, None, 0] + np.cos(states[:, None, 2]) * s
    y = states[:, None, 1] + np.sin(states[:, None, 2]) * s
    return np.stack([x, y, np.repeat(states[:, None, 2], steps, 1), v], -1)


def swerve(states: np.ndarray, steps: int, side: float, offset: float = 15.0) -> np.ndarray:
    """Constant velocity (at least 5 m/s) with a lateral move of ``offset`` m to the ``side`` (+1 left) over 2 s."""
    speed = np.maximum(states[:, 3], 5.0)
    t = 0.1 * np.arange(1, steps + 1)
    lateral = side * offset * np.clip(t / 2.0, 0, 1) ** 2 * (3 - 2 * np.clip(t / 2.0, 0, 1))  # smooth step
    c, s = np.cos(states[:, None, 2]), np.sin(states[:, None, 2])
    along = speed[:, None] * t
    x = states[:, None, 0] + c * along - s * lateral
    y = states[:, None, 1] + s * along + c * lateral
    heading = np.arctan2(np.gradient(y, axis=1), np.gradient(x, axis=1))
    return np.stack([x, y, heading, np.repeat(speed[:, None], steps, 1)], -1)


def everyone(snaps) -> list[tuple]:
    return [(s.ids, s.boxes(), s.agents.speed, s.agents.valid) for s in snaps]


def assert_same_run(a: list[tuple], b: list[tuple]) -> None:
    assert len(a) == len(b)
    for k, ((ids_a, boxes_a, v_a, ok_a), (ids_b, boxes_b, v_b, ok_b)) in enumerate(zip(a, b, strict=True)):
        assert ids_a == ids_b, f"step {k}: other vehicles"
        np.testing.assert_array_equal(boxes_a, boxes_b, err_msg=f"step {k}")
        np.testing.assert_array_equal(v_a, v_b, err_msg=f"step {k}")
        np.testing.assert_array_equal(ok_a, ok_b, err_msg=f"step {k}")


def assert_same_branch(r1, r2) -> None:
    for name in ("cav", "cav_valid", "others", "others_valid", "others_kind", "others_source"):
        np.testing.assert_array_equal(getattr(r1, name), getattr(r2, name), err_msg=name)
    assert r1.others_ids == r2.others_ids and r1.lost == r2.lost and r1.sumo_collisions == r2.sumo_collisions


def _config(**kw) -> SimConfig:
    return SimConfig(**{"start_time": 30.0, "num_cavs": 3, "area_radius_m": EVERYONE, **kw})


@pytest.mark.parametrize("scenario", SCENARIOS, indirect=True)
def test_branch_is_bit_identical_and_leaves_the_simulation_untouched(scenario: Path) -> None:
    config = _config()
    with CoSim(ScenarioSource.open(scenario), config) as sim:
        sim.reset(seed=5)
        sim.execute(constant_velocity(sim.cav_states()[0], 3))
        states, _ = sim.cav_states()
        before = everyone([sim.snapshot()])
        candidates = np.stack([constant_velocity(states, H), braking(states, H), constant_velocity(states, H)])
        first, second = sim.branch(candidates), sim.branch(candidates)
        assert_same_branch(first, second)
        # Twin candidates (0 and 2) inside one call.
        for name in ("cav", "others", "others_valid"):
            np.testing.assert_array_equal(getattr(first, name)[0], getattr(first, name)[2])
        assert not np.array_equal(first.cav[0], first.cav[1])
        assert_same_run(everyone([sim.snapshot()]), before)
        # The simulation goes on as if no branch had run, and as the branch of the same plan did.
        executed = everyone(sim.execute(braking(states, H)[:, :20]))
    with CoSim(ScenarioSource.open(scenario), config) as fresh:
        fresh.reset(seed=5)
        fresh.execute(constant_velocity(fresh.cav_states()[0], 3))
        assert_same_run(everyone([fresh.snapshot()]), before)
        assert_same_run(everyone(fresh.execute(braking(states, H)[:, :20])), executed)
    a = len(states)
    for h, (ids, boxes, speed, _) in enumerate(executed, start=1):
        np.testing.assert_array_equal(first.cav[1, :, h, :3], boxes[:a, :3])
        np.testing.assert_array_equal(first.cav[1, :, h, 3], speed[:a])
        rows = [first.others_ids.index(v) for v in ids[a:]]
        np.testing.assert_array_equal(first.others[1, rows, h], boxes[a:])
        assert first.others_valid[1, rows, h].all() and first.others_valid[1, :, h].sum() == len(rows)


@pytest.mark.parametrize("scenario", SCENARIOS, indirect=True)
def test_swerve_off_the_road_is_followed_exactly_and_costs_off_road(scenario: Path) -> None:
    with CoSim(ScenarioSource.open(scenario), _config()) as sim:
        sim.reset(seed=2)
        states, valid = sim.cav_states()
        road = road_map(sim)
        routes = Routes.from_polylines([sim.route_polyline(v) for v in sim.cav_ids])
        size = np.array([[sim._sizes[v][0], sim._sizes[v][1]] for v in sim.cav_ids])

        def offroad_steps(plan: np.ndarray) -> np.ndarray:  # (A, H) planned boxes off the road
            boxes = np.concatenate([plan[..., :3], np.broadcast_to(size[:, None], (*plan.shape[:2], 2))], -1)
            return road.boxes_offroad(boxes)

        keep = braking(states, H)
        swerves = [swerve(states, H, side) for side in (-1.0, 1.0)]
        plan = max(swerves, key=lambda p: offroad_steps(p)[0].sum())
        plan[1:] = keep[1:]  # only the first CAV swerves
        assert offroad_steps(plan)[0].sum() > 0, "the swerve should leave the road"
        result = sim.branch(np.stack([keep, plan]))
        assert not result.lost[1], result.lost
        np.testing.assert_allclose(result.cav[1, 0, 1:, :2], plan[0, :, :2], atol=1e-6)
        np.testing.assert_allclose(np.cos(result.cav[1, 0, 1:, 2] - plan[0, :, 2]), 1.0, atol=1e-9)
        assert result.cav_valid[1, 0].all()
        reward = branch_reward(result, routes, road, RewardConfig())
        assert reward.terms["offroad"][1, 0] == -offroad_steps(plan)[0].sum()
        assert reward.terms["offroad"][0, 0] == -offroad_steps(keep)[0].sum()
        after, after_valid = sim.cav_states()
        np.testing.assert_array_equal(after, states)
        np.testing.assert_array_equal(after_valid, valid)


@pytest.mark.parametrize("scenario", ["grid_actuated", "womd:four_way"], indirect=True)
def test_cav_far_off_the_network_is_lost_with_its_reason(scenario: Path) -> None:
    with CoSim(ScenarioSource.open(scenario), _config()) as sim:
        sim.reset(seed=1)
        states, _ = sim.cav_states()
        _, (x1, y1) = sim.net.getBBoxXY()
        lost_id, near_id = sim.cav_ids[0], sim.cav_ids[1]
        plan = braking(states, 10)
        # CAV 0 ends 200 m off the network; CAV 1 ends 40 m beside its lane, within the 100 m match threshold.
        left = states[1, :2] + 40.0 * np.array([-math.sin(states[1, 2]), math.cos(states[1, 2])])
        for a, goal in ((0, (x1 + 200.0, y1 + 200.0)), (1, left)):
            w = np.linspace(0, 1, 11)[1:, None]
            plan[a, :, :2] = (1 - w) * states[a, :2] + w * np.array(goal)
        near = [sim.net.getNeighboringLanes(*plan[a, -1, :2], 100.0) for a in (0, 1)]
        assert not near[0] and near[1], "the test points should lie beyond / within the threshold"
        snaps = sim.execute(plan)
        assert lost_id in sim.lost_cavs and near_id not in sim.lost_cavs
        reason = sim.lost_cavs[lost_id]
        assert "left the network" in reason and "match threshold 100 m" in reason, reason
        assert not snaps[-1].agents.valid[0] and snaps[-1].agents.valid[1]
        assert lost_id not in libsumo.vehicle.getIDList()
        np.testing.assert_allclose(snaps[-1].boxes()[1, :2], plan[1, -1, :2], atol=1e-6)  # placed exactly, off road
        # It stays lost: branching and stepping go on without it, and nothing escapes.
        states, valid = sim.cav_states()
        assert not valid[0]
        result = sim.branch(constant_velocity(states, 5)[None])
        assert not result.cav_valid[0, 0].any() and result.cav_valid[0, 1].all()
        assert result.lost == ({},)  # lost before the branch, not during it
        away = constant_velocity(states, 10)
        away[1, :, :2] = np.linspace(states[1, :2], (x1 + 300.0, y1 + 300.0), 11)[1:]
        result = sim.branch(np.stack([away, constant_velocity(states, 10)]))
        assert set(result.lost[0]) == {near_id} and "left the network" in result.lost[0][near_id]
        assert result.lost[1] == {} and near_id not in sim.lost_cavs  # only in that candidate's copy
        sim.execute(constant_velocity(states, 5))
        assert not sim.snapshot().agents.valid[0]


def test_branch_rows_follow_one_agent_each_with_ids() -> None:
    with CoSim(ScenarioSource.open(RANDOM["random_mixed"]), _config(start_time=60.0)) as sim:
        sim.reset(seed=3)
        states, _ = sim.cav_states()
        result = sim.branch(np.stack([constant_velocity(states, H), braking(states, H)]))
    assert len(set(result.others_ids)) == len(result.others_ids) == result.others.shape[1]
    assert result.others.shape[:3] == (2, len(result.others_ids), H + 1)
    persons = np.array([v.startswith("person:") for v in result.others_ids])
    assert persons.any() and (result.others_kind[persons] == 1).all() and (result.others_source == 1).all()
    # Each vehicle row is one vehicle: it moves at most 5 m (50 m/s) a step. (SUMO's pedestrians may jump
    # between unconnected walking areas, so persons are left out.)
    both = (result.others_valid[..., 1:] & result.others_valid[..., :-1])[:, ~persons]
    step = np.hypot(*np.moveaxis(np.diff(result.others[:, ~persons, :, :2], axis=2), -1, 0))  # (G, B, H)
    assert both.sum() > 100 and step[both].max() < 5.0
