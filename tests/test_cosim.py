"""The co-simulation: poses, exact CAV placement, reactions, branching, workers, the environment."""

from __future__ import annotations

import itertools
import math
import os
import signal
import sys
from pathlib import Path

import libsumo
import numpy as np
import pytest
import sumolib

from converters.convert import Configs, convert_all
from scorp_sumo.metrics.geometry import box_overlap
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig
from scorp_sumo.sim.env import ScorpEnv
from scorp_sumo.sim.poses import from_sumo, heading_to_sumo_angle, sumo_angle_to_heading, to_sumo
from scorp_sumo.sim.workers import Job, WorkerPool

from conftest import BUNDLED_WOMD, ROOT

INTERSECTION = ROOT / "networks" / "sumo" / "intersection" / "intersection.sumocfg"
MERGE = ROOT / "networks" / "sumo" / "merge" / "merge.sumocfg"


@pytest.fixture(scope="module")
def bundles(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("cosim-bundles")
    outcomes = list(convert_all([BUNDLED_WOMD / "four_way.tfrecord", BUNDLED_WOMD / "t_junction.tfrecord"], out,
                                Configs()))
    assert all(o.status == "converted" for o in outcomes), [o.message for o in outcomes]
    return {Path(o.source).stem: out / o.folder for o in outcomes}


def test_pose_conversion_round_trip() -> None:
    rng = np.random.default_rng(0)
    x, y = rng.uniform(-1e4, 1e4, 100), rng.uniform(-1e4, 1e4, 100)
    heading, length = rng.uniform(-math.pi, math.pi, 100), rng.uniform(3, 12, 100)
    fx, fy, angle = to_sumo(x, y, heading, length)
    np.testing.assert_allclose(np.hypot(fx - x, fy - y), length / 2)
    back = from_sumo(fx, fy, angle, length)
    np.testing.assert_allclose(back[0], x, atol=1e-9)
    np.testing.assert_allclose(back[1], y, atol=1e-9)
    np.testing.assert_allclose(np.cos(back[2] - heading), 1.0)
    # Navigational degrees: east is 90, north is 0, west 270.
    np.testing.assert_allclose(heading_to_sumo_angle(np.array([0.0, math.pi / 2, math.pi])), [90.0, 0.0, 270.0])
    assert sumo_angle_to_heading(180.0) == pytest.approx(-math.pi / 2)


def _route_path(net: sumolib.net.Net, route: tuple[str, ...], lane: int) -> np.ndarray:
    """Centre line (P, 2) along a route's lanes, junction-internal lanes included."""
    points: list[tuple[float, float]] = []
    for a, b in itertools.pairwise(route):
        cons = [c for c in net.getEdge(a).getConnections(net.getEdge(b)) if c.getFromLane().getIndex() == lane] or \
            net.getEdge(a).getConnections(net.getEdge(b))
        if not cons:
            break
        for lane_id in (cons[0].getFromLane().getID(), cons[0].getViaLaneID()):
            if lane_id:
                points += [p[:2] for p in net.getLane(lane_id).getShape()]
        lane = cons[0].getToLane().getIndex()
    pts = np.array(points)
    keep = np.r_[True, np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-6]
    return pts[keep]


def _along(path: np.ndarray, s: np.ndarray, length: float) -> np.ndarray:
    """Planned states (T, 4) whose front bumper runs along ``path`` at arc lengths ``s``."""
    cum = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))]
    fx, fy = np.interp(s, cum, path[:, 0]), np.interp(s, cum, path[:, 1])
    seg = np.clip(np.searchsorted(cum, s), 1, len(path) - 1)
    d = path[seg] - path[seg - 1]
    h = np.arctan2(d[:, 1], d[:, 0])
    speed = np.gradient(s) / 0.1
    return np.stack([fx - length / 2 * np.cos(h), fy - length / 2 * np.sin(h), h, speed], axis=1)


def test_cav_placed_exactly_through_a_junction_without_route_rewrite(bundles: dict[str, Path]) -> None:
    with CoSim(ScenarioSource.from_bundle(bundles["t_junction"]), SimConfig(cav_selection="all")) as sim:
        sim.reset()
        net = sumolib.net.readNet(str(sim.source.net), withInternal=True)
        through = None
        for a, vid in enumerate(sim.cav_ids):
            route = libsumo.vehicle.getRoute(vid)
            if len(route) >= 2 and net.getEdge(route[0]).getToNode().getType() != "dead_end":
                through = (a, vid, route)
                break
        assert through is not None
        a, vid, route = through
        path = _route_path(net, route, libsumo.vehicle.getLaneIndex(vid))
        length = libsumo.vehicle.getLength(vid)
        s0 = libsumo.vehicle.getLanePosition(vid)
        steps = 60
        plan = _along(path, np.minimum(s0 + 8.0 * 0.1 * np.arange(1, steps + 1), s0 + 0.9 * (
            np.linalg.norm(np.diff(path, axis=0), axis=1).sum() - s0)), length)
        states, _ = sim.cav_states()
        cav_plan = np.repeat(states[:, None], steps, axis=1)  # the others stand still
        cav_plan[a] = plan
        junction_steps = 0
        for t in range(steps):
            sim.step(cav_plan[:, t])
            fx, fy = libsumo.vehicle.getPosition(vid)
            want = to_sumo(plan[t, 0], plan[t, 1], plan[t, 2], length)
            assert math.hypot(fx - want[0], fy - want[1]) < 0.01
            junction_steps += libsumo.vehicle.getRoadID(vid).startswith(":")
            assert libsumo.vehicle.getRoute(vid) == route
        assert junction_steps > 0, "the plan should cross the junction"


def _vehicle_with_follower(sumocfg: Path) -> tuple[str, float]:
    """A vehicle on an approach, early enough to stop before the junction, with a follower close behind."""
    libsumo.start(["sumo", "-c", str(sumocfg), "--no-warnings", "true"])
    try:
        while libsumo.simulation.getTime() < 200.0:
            libsumo.simulationStep()
            for vid in libsumo.vehicle.getIDList():
                follower = libsumo.vehicle.getFollower(vid, 40.0)
                if follower[0] and libsumo.vehicle.getSpeed(vid) > 5.0 and libsumo.vehicle.getRoadID(vid).endswith(
                        "_C") and libsumo.vehicle.getLanePosition(vid) < 100.0:
                    return vid, libsumo.simulation.getTime()
    finally:
        libsumo.close()
    raise AssertionError("no vehicle with a follower")


def test_follower_brakes_behind_a_stopping_cav() -> None:
    vid, at = _vehicle_with_follower(INTERSECTION)
    with CoSim(ScenarioSource.from_sumocfg(INTERSECTION), SimConfig(start_time=at, cavs=vid)) as sim:
        sim.reset()
        assert sim.cav_ids == (vid,)
        state, _ = sim.cav_states()
        x, y, h, v = state[0]
        plan, s = [], 0.0
        for _ in range(100):
            v = max(v - 5.0 * 0.1, 0.0)
            s += v * 0.1
            plan.append((x + s * math.cos(h), y + s * math.sin(h), h, v))
        follower = libsumo.vehicle.getFollower(vid, 60.0)[0]
        libsumo.vehicle.setLaneChangeMode(follower, 0)  # it must not simply overtake
        start_speed = libsumo.vehicle.getSpeed(follower)
        snaps = sim.execute(np.array(plan)[None])
        assert libsumo.vehicle.getSpeed(follower) < 0.1 < start_speed
        cav_box = snaps[-1].boxes()[0]
        rows = [i for i, name in enumerate(snaps[-1].ids) if name == follower]
        assert rows and not box_overlap(cav_box, snaps[-1].boxes()[rows[0]])
        gap = libsumo.vehicle.getLeader(follower, 100.0)
        assert gap and gap[0] == vid and gap[1] >= 0.0


def test_background_vehicle_yields_to_a_cav_in_the_junction() -> None:
    with CoSim(ScenarioSource.from_sumocfg(INTERSECTION), SimConfig(cav_selection="all", max_cavs=1)) as sim:
        sim.reset()
        net = sumolib.net.readNet(str(sim.source.net), withInternal=True)
        vid = sim.cav_ids[0]
        # Park the CAV in the middle of the junction, across every approach.
        centre = np.array(net.getNode("C").getCoord())
        hold = np.array([[centre[0], centre[1], 0.25 * math.pi, 0.0]] * 120)
        snaps = sim.execute(hold[None])
        cav = [s.boxes()[0] for s in snaps]
        # Nobody drives into it, and some background vehicle waits at a green light for it.
        for snap, box in zip(snaps, cav, strict=True):
            assert not any(box_overlap(box, other) for other in snap.boxes()[1:][snap.source[1:] == 1])
        waiting = [v for v in libsumo.vehicle.getIDList() if v != vid and libsumo.vehicle.getSpeed(v) < 0.1
                   and libsumo.vehicle.getLanePosition(v) > libsumo.lane.getLength(libsumo.vehicle.getLaneID(v)) - 15
                   and not libsumo.vehicle.getRoadID(v).startswith(":")
                   and "G" in "".join(libsumo.trafficlight.getRedYellowGreenState("C"))]
        assert waiting, "vehicles at the junction should wait for the CAV"


def test_logged_signals_drive_the_traffic_light(bundles: dict[str, Path]) -> None:
    with CoSim(ScenarioSource.from_bundle(bundles["four_way"]), SimConfig()) as sim:
        sim.reset()
        bundle = sim.source.bundle
        seen = []
        for _ in range(30):
            sim.step()
            k = sim.step_index
            seen.append(k)
            for j, tls in enumerate(bundle.signals.tls_ids):
                assert libsumo.trafficlight.getRedYellowGreenState(tls) == bundle.signals.tls_states[k, j]
        assert seen[0] == bundle.current_time_index + 1


def _episode(sim: CoSim, job: Job) -> dict:
    sim.reset(job.seed)
    if job.option("die"):
        os.kill(os.getpid(), signal.SIGKILL)
    if job.option("clash"):  # a SUMO error, raised as the co-simulation raises every one: a SimulationError
        with sim._sumo("adding a vehicle that exists"):
            libsumo.vehicle.add(sim.cav_ids[0], libsumo.vehicle.getRouteID(sim.cav_ids[0]))
    states, _ = sim.cav_states()
    snaps = sim.execute(np.repeat(states[:, None], 10, axis=1))
    return {"pid": os.getpid(), "time": snaps[-1].time, "cavs": len(sim.cav_ids)}


def test_worker_pool_replaces_dead_workers_and_survives_sumo_errors(bundles: dict[str, Path]) -> None:
    scenario = str(bundles["t_junction"])
    jobs = [Job(scenario, 0), Job(scenario, 1, (("die", True),)), Job(scenario, 2, (("clash", True),)),
            Job(scenario, 3), Job(scenario, 4)]
    with WorkerPool(2) as pool:
        first_pids = set(pool.pids)
        results = {r.job.seed: r for r in pool.run(_episode, jobs)}
        assert sorted(results) == [0, 1, 2, 3, 4]
        assert not results[1].ok and "died" in results[1].error and pool.replaced == 1
        assert not results[2].ok and results[2].error.startswith("SimulationError") and "\n" not in results[2].error
        assert all(results[s].ok for s in (0, 3, 4))
        assert set(pool.pids) != first_pids
        # The worker that saw the SUMO error goes on: everything still runs on the pool.
        again = list(pool.run(_episode, [Job(scenario, 5), Job(scenario, 6)]))
        assert all(r.ok for r in again)


def test_ray_actor_pool_runs_episodes(bundles: dict[str, Path]) -> None:
    pytest.importorskip("ray")
    from scorp_sumo.sim.workers import RayWorkerPool

    scenario = str(bundles["t_junction"])
    # The actors import this test module for `_episode`.
    with RayWorkerPool(2, runtime_env={"env_vars": {"PYTHONPATH": os.pathsep.join(sys.path)}}) as pool:
        results = list(pool.run(_episode, [Job(scenario, s) for s in range(4)]))
        pids = pool.pids
    assert len(results) == 4 and all(r.ok for r in results)
    assert len({r.value["pid"] for r in results}) == 2 and len(set(pids)) == 2


def test_env_speaks_the_gymnasium_five_tuple(bundles: dict[str, Path]) -> None:
    env = ScorpEnv(bundles["four_way"])
    try:
        obs, info = env.reset(seed=3)
        n = len(info["cav_ids"])
        assert obs.agent_controlled[0, :n].all() and obs.agent_valid[0, :n].all()
        done, steps = False, 0
        while not done:
            out = env.step(np.zeros((n, 10, 2)))
            assert len(out) == 5
            obs, reward, terminated, truncated, info = out
            assert isinstance(reward, float) and math.isfinite(reward)
            assert set(info["reward_terms"]) >= {"collision", "offroad", "efficiency"}
            assert info["reward_terms"]["efficiency"].shape == (n,) and (info["reward_terms"]["efficiency"] >= 0).all()
            done = terminated or truncated
            steps += 1
        assert steps == 8 and truncated
    finally:
        env.close()
