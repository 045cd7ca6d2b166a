"""Co-simulation overheads, each measured side by side with bare libsumo doing the same work.

    python scripts/bench_cosim.py [SCENARIO] [--cavs 8] [--steps 200] [--background sumo]

SCENARIO is a bundle folder or a .sumocfg (default: the bundled grid_actuated scenario, with random
flows, sigma > 0, actuated lights and persons).
(a) closed-loop stepping: CoSim.execute of 10-step chunks (a snapshot after every step) against a bare
    loop of the same moveToXY calls, simulationStep and position/angle/speed getters for every vehicle
    and person, best of 5 alternating runs (target: at most 1.3x);
(b) branching G=10 candidates x 40 steps, best of 5 alternating runs. With one core (the process pinned
    to one CPU): CoSim.branch (exact: a forked copy per candidate) against bare libsumo doing the same
    steps from a saveState/loadState restore (what plain libsumo offers; not exact on such scenarios:
    the figure printed is how far two loads of the same candidate drift apart) (target: at most 1.2x),
    and against the same steps with no restore at all (a floor no branching can reach). Then the
    candidates spread over 2 cores against one (target: at least 1.7x faster);
(c) episode throughput with 1 and 2 worker processes (target: 1.7x on 2 cores);
(d) for a converted bundle, the closed loop in each background mode: what following the log costs SUMO.
(a)-(c) run the bundle's background as SUMO's drivers (--background sumo), as the bare loops do; the
other modes add work of their own, which (d) measures.
The co-simulation does not load torch; --torch loads it first, as a process that also runs the planner
has it (forking such a process costs about twice as much).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import math
import os
import tempfile
import time
from pathlib import Path

import libsumo
import numpy as np

from scorp_sumo.sim.background import BACKGROUNDS
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig
from scorp_sumo.sim.poses import heading_to_sumo_angle, to_sumo
from scorp_sumo.sim.workers import Job, WorkerPool

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = ROOT / "networks" / "sumo" / "grid_actuated" / "grid_actuated.sumocfg"


def constant_velocity(state: np.ndarray, steps: int, dt: float = 0.1) -> np.ndarray:
    """(A, 4) states → (A, steps, 4) constant-velocity plan."""
    t = dt * np.arange(1, steps + 1)
    x = state[:, None, 0] + np.cos(state[:, None, 2]) * state[:, None, 3] * t
    y = state[:, None, 1] + np.sin(state[:, None, 2]) * state[:, None, 3] * t
    return np.stack([x, y, np.repeat(state[:, None, 2], steps, 1), np.repeat(state[:, None, 3], steps, 1)], -1)


def bare_step(cavs: tuple[str, ...], poses: np.ndarray, lengths: list[float], replayed: list[tuple]) -> list[tuple]:
    """What a hand-written libsumo loop does per step: move the log's replayed agents and the CAVs, step, read
    every vehicle and every person on foot."""
    present = set(libsumo.vehicle.getIDList()) if replayed else set()
    for vid, x, y, angle in replayed:
        if vid in present:
            libsumo.vehicle.moveToXY(vid, "", -1, x, y, angle, 2, 2.0)
    for a, vid in enumerate(cavs):
        x, y, h, _ = poses[a]
        libsumo.vehicle.moveToXY(vid, "", -1, x + 0.5 * lengths[a] * math.cos(h),
                                 y + 0.5 * lengths[a] * math.sin(h), float(heading_to_sumo_angle(h)), 7)
    libsumo.simulationStep()
    person = libsumo.person
    return [*((*libsumo.vehicle.getPosition(v), libsumo.vehicle.getAngle(v), libsumo.vehicle.getSpeed(v))
              for v in libsumo.vehicle.getIDList()),
            *((*person.getPosition(p), person.getAngle(p), person.getSpeed(p))
              for p in person.getIDList() if not person.getVehicle(p))]


def logged(sim: CoSim) -> list[tuple]:
    """The front pose (x, y, SUMO angle) the log gives each replayed agent (pedestrians, cyclists, parked and
    unroutable vehicles) now; none for plain SUMO scenarios. (A bundle's signals are its sumocfg's program.)"""
    bundle, k = sim.source.bundle, sim.step_index
    if bundle is None or k + 1 >= bundle.num_steps:
        return []
    t = bundle.tracks
    index = np.concatenate([t.where("replay"), t.where("parked")])
    index = index[t.valid[index, k + 1]]
    fx, fy, angle = to_sumo(t.x[index, k + 1], t.y[index, k + 1], t.heading[index, k + 1], t.length[index, k + 1])
    return [(f"log{int(t.ids[i])}", *p) for i, *p in zip(index, fx.tolist(), fy.tolist(), angle.tolist(), strict=True)]


def bench_stepping(sim: CoSim, steps: int, rounds: int = 5) -> tuple[float, float]:
    """Best of ``rounds`` alternating runs of each loop (the machine is shared: the minimum is the cost)."""
    ours, bare = [], []
    for _ in range(rounds):
        ours.append(closed_loop(sim, steps))
        sim.reset()
        cavs = sim.cav_ids
        lengths = [libsumo.vehicle.getLength(v) for v in cavs]
        plan = constant_velocity(sim.cav_states()[0], steps)
        with quiet():
            t0 = time.perf_counter()
            for t in range(steps):
                bare_step(cavs, plan[:, t], lengths, logged(sim))
            bare.append((time.perf_counter() - t0) / steps)
    return min(ours), min(bare)


@contextlib.contextmanager
def quiet():
    """SUMO's warnings (written to descriptors 1 and 2) to /dev/null, as CoSim sends them to its log."""
    saved, null = (os.dup(1), os.dup(2)), os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 1)
    os.dup2(null, 2)
    try:
        yield
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, null):
            os.close(fd)


@contextlib.contextmanager
def one_core():
    """This process (and every child it forks) on one CPU."""
    cpus = os.sched_getaffinity(0)
    os.sched_setaffinity(0, {min(cpus)})
    try:
        yield
    finally:
        os.sched_setaffinity(0, cpus)


def bare_branches(sim: CoSim, candidates: np.ndarray, state_file: str) -> list[np.ndarray]:
    """Plain libsumo branching: save, then per candidate load and step; positions of every vehicle per step."""
    cavs, (_, _, horizon, _) = sim.cav_ids, candidates.shape
    lengths = [libsumo.vehicle.getLength(v) for v in cavs]
    libsumo.simulation.saveState(state_file)
    out = []
    for plan in candidates:
        libsumo.simulation.loadState(state_file)
        for vid in cavs:
            libsumo.vehicle.setSpeedMode(vid, 0)
            libsumo.vehicle.setLaneChangeMode(vid, 0)
        rows = [bare_step(cavs, plan[:, t], lengths, logged(sim)) for t in range(horizon)]
        out.append(rows)
    libsumo.simulation.loadState(state_file)
    return out


def drift(a: list, b: list) -> float:
    """Largest distance (m) between the same vehicle's positions in two bare rollouts (inf: other vehicles)."""
    worst = 0.0
    for step_a, step_b in zip(a, b, strict=True):
        if len(step_a) != len(step_b):
            return math.inf
        worst = max([worst, *(math.dist(p[:2], q[:2]) for p, q in zip(step_a, step_b, strict=True))])
    return worst


def bench_branch(sim: CoSim, g: int, horizon: int, rounds: int = 5) -> dict[str, float]:
    """Best of ``rounds``; each round starts from a fresh reset (the bare loads leave SUMO in a loaded state)."""
    state_file = str(Path(tempfile.mkdtemp()) / "bare.xml")
    ours, bare, spread = [], [], []
    for _ in range(rounds):
        sim.reset()
        candidates = np.repeat(constant_velocity(sim.cav_states()[0], horizon)[None], g, axis=0)
        with one_core():
            t0 = time.perf_counter()
            sim.branch(candidates, workers=1)
            ours.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        sim.branch(candidates, workers=2)
        spread.append(time.perf_counter() - t0)
        with one_core(), quiet():
            t0 = time.perf_counter()
            runs = bare_branches(sim, candidates, state_file)
            bare.append(time.perf_counter() - t0)
    sim.reset()
    with one_core(), quiet():  # the floor: the same steps straight on, no restore
        cavs, lengths = sim.cav_ids, [libsumo.vehicle.getLength(v) for v in sim.cav_ids]
        t0 = time.perf_counter()
        for plan in candidates:
            for t in range(horizon):
                bare_step(cavs, plan[:, t], lengths, logged(sim))
        floor = time.perf_counter() - t0
    sim.reset()
    return {"ours": min(ours), "bare": min(bare), "spread": min(spread), "floor": floor,
            "drift": drift(runs[0], runs[1])}


def episode(sim: CoSim, job: Job) -> float:
    """One 8 s constant-velocity episode with 1 Hz replanning."""
    sim.reset(job.seed)
    for _ in range(sim.config.episode_steps // 10):
        sim.execute(constant_velocity(sim.cav_states()[0], 10))
    return sim.time


def closed_loop(sim: CoSim, steps: int) -> float:
    """Seconds per step of one closed loop from a fresh reset (it executes T_a = 10 steps per plan)."""
    sim.reset()
    plan = constant_velocity(sim.cav_states()[0], steps)
    t0 = time.perf_counter()
    for t in range(0, steps, 10):
        sim.execute(plan[:, t:t + 10])
    return (time.perf_counter() - t0) / steps


def bench_backgrounds(scenario: str, config: SimConfig, steps: int, rounds: int = 3) -> dict[str, float]:
    """Closed-loop cost per step of each background mode of a bundle, best of ``rounds`` alternating runs."""
    sims = {mode: CoSim(ScenarioSource.open(scenario), dataclasses.replace(config, background=mode))
            for mode in BACKGROUNDS}
    try:
        times: dict[str, list[float]] = {mode: [] for mode in BACKGROUNDS}
        for _ in range(rounds):
            for mode, sim in sims.items():
                times[mode].append(closed_loop(sim, steps))
        return {mode: min(t) for mode, t in times.items()}
    finally:
        for sim in sims.values():
            sim.close()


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
    parser.add_argument("--torch", action="store_true", help="load torch first, as a planner's process has it")
    parser.add_argument("--background", choices=BACKGROUNDS, default="sumo",
                        help="background mode of a bundle in (a)-(c); the bare loops drive it as SUMO does")
    args = parser.parse_args()
    if args.torch:
        import torch  # noqa: F401  (only its weight in this process matters here)
    config = SimConfig(cav_selection="nearest", num_cavs=args.cavs, start_time=60.0, background=args.background)
    with CoSim(ScenarioSource.open(args.scenario), config) as sim:
        sim.reset()
        print(f"scenario {sim.source.name}: {len(sim.cav_ids)} CAVs, {len(libsumo.vehicle.getIDList())} vehicles, "
              f"{len(libsumo.person.getIDList())} persons; torch {'loaded' if args.torch else 'not loaded'}")
        ours, bare = bench_stepping(sim, args.steps)
        print(f"(a) stepping   : CoSim {ours * 1e3:7.3f} ms/step, bare libsumo {bare * 1e3:7.3f} ms/step, "
              f"ratio {ours / bare:.2f}x (target <= 1.3x)")
        b = bench_branch(sim, 10, 40)
        print(f"(b) branching 10 x 40 steps, one core: CoSim {b['ours'] * 1e3:7.1f} ms (exact), bare libsumo "
              f"save/load {b['bare'] * 1e3:7.1f} ms (two loads of one candidate drift {b['drift']:.2f} m apart), "
              f"ratio {b['ours'] / b['bare']:.2f}x (target <= 1.2x); no restore at all {b['floor'] * 1e3:7.1f} ms, "
              f"ratio {b['ours'] / b['floor']:.2f}x")
        print(f"    spread over 2 cores: {b['spread'] * 1e3:7.1f} ms, {b['ours'] / b['spread']:.2f}x faster than one "
              f"(target >= 1.7x)")
    rates = bench_workers(args.scenario, config, args.episodes)
    print(f"(c) throughput : {rates[1]:.2f} episodes/s with 1 worker, {rates[2]:.2f} with 2, "
          f"speed-up {rates[2] / rates[1]:.2f}x (target >= 1.7x on 2 cores)")
    if ScenarioSource.open(args.scenario).bundle is not None:
        cost = bench_backgrounds(args.scenario, config, 70)
        print("(d) background modes, closed loop: " + ", ".join(f"{m} {c * 1e3:.3f} ms/step" for m, c in cost.items())
              + f"; log costs {cost['log'] / cost['sumo']:.2f}x sumo (SUMO's work: junction foes it ignores, "
              "vehicles that move as logged)")


if __name__ == "__main__":
    main()
