"""Co-simulation overheads, each measured side by side with bare libsumo doing the same work.

    python scripts/bench_cosim.py [SCENARIO] [--cavs 8] [--steps 200]

SCENARIO is a bundle folder or a .sumocfg (default: the bundled intersection scenario).
(a) closed-loop stepping: CoSim.step + snapshot against a bare loop of the same moveToXY calls,
    simulationStep and position/angle/speed getters for every vehicle, best of 5 alternating runs
    (target: at most 1.3x);
(b) branching: one save + G=10 candidates x 40 steps, CoSim.branch against bare
    saveState/loadState/moveToXY/step/getter calls (target: at most 1.2x);
(c) episode throughput with 1 and 2 worker processes (target: 1.7x on 2 cores).
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
from pathlib import Path

import libsumo
import numpy as np

from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig
from scorp_sumo.sim.poses import heading_to_sumo_angle
from scorp_sumo.sim.workers import Job, WorkerPool, parallel_branch

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = ROOT / "networks" / "sumo" / "intersection" / "intersection.sumocfg"


def constant_velocity(state: np.ndarray, steps: int, dt: float = 0.1) -> np.ndarray:
    """(A, 4) states → (A, steps, 4) constant-velocity plan."""
    t = dt * np.arange(1, steps + 1)
    x = state[:, None, 0] + np.cos(state[:, None, 2]) * state[:, None, 3] * t
    y = state[:, None, 1] + np.sin(state[:, None, 2]) * state[:, None, 3] * t
    return np.stack([x, y, np.repeat(state[:, None, 2], steps, 1), np.repeat(state[:, None, 3], steps, 1)], -1)


def bare_step(cavs: tuple[str, ...], poses: np.ndarray, lengths: list[float], signals: dict[str, str]
              ) -> list[tuple]:
    """What a hand-written libsumo loop does per step: move the CAVs, set the logged signals, step, read
    every vehicle."""
    for tls, state in signals.items():
        libsumo.trafficlight.setRedYellowGreenState(tls, state)
    for a, vid in enumerate(cavs):
        x, y, h, _ = poses[a]
        libsumo.vehicle.moveToXY(vid, "", -1, x + 0.5 * lengths[a] * math.cos(h),
                                 y + 0.5 * lengths[a] * math.sin(h), float(heading_to_sumo_angle(h)), 7)
    libsumo.simulationStep()
    return [(*libsumo.vehicle.getPosition(v), libsumo.vehicle.getAngle(v), libsumo.vehicle.getSpeed(v))
            for v in libsumo.vehicle.getIDList()]


def logged_signals(sim: CoSim) -> dict[str, str]:
    """The traffic-light states a bundle's log sets now (none for plain SUMO scenarios)."""
    bundle = sim.source.bundle
    if bundle is None or sim.step_index >= bundle.num_steps:
        return {}
    return {t: str(bundle.signals.tls_states[sim.step_index, j]) for j, t in enumerate(bundle.signals.tls_ids)}


def bench_stepping(sim: CoSim, steps: int, rounds: int = 5) -> tuple[float, float]:
    """Best of ``rounds`` alternating runs of each loop (the machine is shared: the minimum is the cost)."""
    ours, bare = [], []
    for _ in range(rounds):
        sim.reset()
        plan = constant_velocity(sim.cav_states()[0], steps)
        t0 = time.perf_counter()
        for t in range(steps):
            sim.step(plan[:, t])
            sim.snapshot()
        ours.append((time.perf_counter() - t0) / steps)
        sim.reset()
        cavs = sim.cav_ids
        lengths = [libsumo.vehicle.getLength(v) for v in cavs]
        plan = constant_velocity(sim.cav_states()[0], steps)
        t0 = time.perf_counter()
        for t in range(steps):
            bare_step(cavs, plan[:, t], lengths, logged_signals(sim))
        bare.append((time.perf_counter() - t0) / steps)
    return min(ours), min(bare)


def bench_branch(sim: CoSim, g: int, horizon: int, reps: int) -> tuple[float, float]:
    sim.reset()
    candidates = np.repeat(constant_velocity(sim.cav_states()[0], horizon)[None], g, axis=0)
    t0 = time.perf_counter()
    for _ in range(reps):
        sim.branch(candidates)
    ours = (time.perf_counter() - t0) / reps
    cavs = sim.cav_ids
    lengths = [libsumo.vehicle.getLength(v) for v in cavs]
    state_file = str(Path(tempfile.mkdtemp()) / "bare.xml")
    t0 = time.perf_counter()
    for _ in range(reps):
        libsumo.simulation.saveState(state_file)
        for c in range(g):
            libsumo.simulation.loadState(state_file)
            for vid in cavs:
                libsumo.vehicle.setSpeedMode(vid, 0)
                libsumo.vehicle.setLaneChangeMode(vid, 0)
            for t in range(horizon):
                bare_step(cavs, candidates[c][:, t], lengths, logged_signals(sim))
        libsumo.simulation.loadState(state_file)
    bare = (time.perf_counter() - t0) / reps
    return ours, bare


def episode(sim: CoSim, job: Job) -> float:
    """One 8 s constant-velocity episode with 1 Hz replanning."""
    sim.reset(job.seed)
    for _ in range(sim.config.episode_steps // 10):
        sim.execute(constant_velocity(sim.cav_states()[0], 10))
    return sim.time


def bench_workers(scenario: str, config: SimConfig, episodes: int) -> dict[int, float]:
    rates = {}
    for n in (1, 2):
        with WorkerPool(n, config) as pool:
            list(pool.run(episode, [Job(scenario, s) for s in range(n)]))  # warm-up: start and parse
            t0 = time.perf_counter()
            results = list(pool.run(episode, [Job(scenario, s) for s in range(episodes)]))
            rates[n] = episodes / (time.perf_counter() - t0)
            assert all(r.ok for r in results), [r.error for r in results if not r.ok]
    return rates


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default=str(DEFAULT))
    parser.add_argument("--cavs", type=int, default=8)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--episodes", type=int, default=12)
    args = parser.parse_args()
    config = SimConfig(cav_selection="all", max_cavs=args.cavs, start_time=60.0)
    with CoSim(ScenarioSource.open(args.scenario), config) as sim:
        sim.reset()
        print(f"scenario {sim.source.name}: {len(sim.cav_ids)} CAVs, {len(libsumo.vehicle.getIDList())} vehicles")
        ours, bare = bench_stepping(sim, args.steps)
        print(f"(a) stepping   : CoSim {ours * 1e3:7.3f} ms/step, bare libsumo {bare * 1e3:7.3f} ms/step, "
              f"ratio {ours / bare:.2f}x (target <= 1.3x)")
        ours, bare = bench_branch(sim, 10, 40, 3)
        print(f"(b) branching  : CoSim {ours * 1e3:7.1f} ms, bare libsumo {bare * 1e3:7.1f} ms "
              f"(save + 10 x 40 steps), ratio {ours / bare:.2f}x (target <= 1.2x)")
        with WorkerPool(2, config) as pool:
            candidates = np.repeat(constant_velocity(sim.cav_states()[0], 40)[None], 10, axis=0)
            parallel_branch(pool, sim, candidates)  # warm-up: the workers start their simulations
            t0 = time.perf_counter()
            for _ in range(3):
                parallel_branch(pool, sim, candidates)
            spread = (time.perf_counter() - t0) / 3
        print(f"    spread over 2 workers: {spread * 1e3:7.1f} ms ({ours / spread:.2f}x faster than one process)")
    rates = bench_workers(args.scenario, config, args.episodes)
    print(f"(c) throughput : {rates[1]:.2f} episodes/s with 1 worker, {rates[2]:.2f} with 2, "
          f"speed-up {rates[2] / rates[1]:.2f}x (target >= 1.7x on 2 cores)")


if __name__ == "__main__":
    main()
