"""One closed-loop episode: a driver moves the CAVs, SUMO the rest, scored with the paper's metrics.

Drivers: ``planner`` (one plan per second, its first T_a steps executed), ``cv`` (constant velocity from
the current state), ``log`` (the recorded poses: the reference of ADE; bundles only) and ``sumo`` (SUMO's
own driver model takes the CAVs over). The CAVs are chosen by the simulation's `SimConfig` (roles: the SDC
and tracks_to_predict of a converted bundle); the ADE reference is the log, or for a plain .sumocfg SUMO's
own continuation of the start.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from scorp_sumo.metrics import EpisodeMetrics, episode_metrics
from scorp_sumo.planner import Planner
from scorp_sumo.roadmap import RoadMap
from scorp_sumo.scene import build_context, cav_plans
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig, Snapshot
from scorp_sumo.sim.env import network_cached, road_map, stack_snapshots
from scorp_sumo.train.data import scene_config

DRIVERS = ("planner", "cv", "log", "sumo")


def constant_velocity_plan(current: np.ndarray, steps: int, dt: float) -> np.ndarray:
    """(A, 4) x, y, heading, speed → (A, steps, 4): straight on at the current speed."""
    t = np.arange(1, steps + 1) * dt  # (T,)
    plan = np.repeat(current[:, None], steps, 1)  # (A, T, 4)
    direction = np.stack([np.cos(current[:, 2]), np.sin(current[:, 2])], -1)  # (A, 2)
    plan[..., :2] += current[:, None, 3, None] * t[None, :, None] * direction[:, None]
    return plan


def log_plan(current: np.ndarray, ref: np.ndarray, ref_valid: np.ndarray, k: int, steps: int, dt: float) -> np.ndarray:
    """The logged poses ref (A, T, 3) from episode step k on (current pose where the log has none), with the
    logged speed, → (A, steps, 4)."""
    plan = np.repeat(current[:, None], steps, 1)  # (A, steps, 4)
    span = min(steps, ref.shape[1] - k)
    ok = ref_valid[:, k:k + span, None]
    plan[:, :span, :3] = np.where(ok, ref[:, k:k + span], plan[:, :span, :3])
    path = np.concatenate([current[:, None, :2], plan[:, :span, :2]], 1)  # (A, span + 1, 2)
    plan[:, :span, 3] = np.linalg.norm(np.diff(path, axis=1), axis=-1) / dt
    return plan


@dataclass
class EpisodeTrace:
    """What `drive_episode` saw, for pictures: every snapshot (index 0 the start) and each decision's plan,
    keyed by the snapshot index it was made at: (A, T, 4) x, y, heading, speed, the planner's whole horizon
    T_p (of which T_a steps were executed), the cv / log chunk; none for the sumo driver."""

    snapshots: list = field(default_factory=list)
    plans: dict[int, np.ndarray] = field(default_factory=dict)


def drive_episode(sim: CoSim, driver: str, planner: Planner | None, seed: int,
                  replan_every: int | None = None, trace: EpisodeTrace | None = None) -> EpisodeMetrics:
    """One episode of ``sim`` (reset here with ``seed``, which also seeds the planner's sampling) with the
    CAVs driven by ``driver``, which decides anew every ``replan_every`` steps (default: the planner's T_a,
    10 without a planner; at most T_a for the planner driver, which executes that much of each plan; the log
    driver follows the log every step, and a CAV whose log ends leaves the simulation there).
    ``trace``, where given, receives the snapshots and plans."""
    if driver not in DRIVERS:
        raise ValueError(f"driver must be one of {DRIVERS}, got {driver!r}")
    if driver == "planner" and planner is None:
        raise ValueError("the planner driver needs a planner")
    if driver == "planner" and (replan_every or 0) > planner.config.exec_steps:
        raise ValueError(f"replanning every {replan_every} steps: the planner executes {planner.config.exec_steps}")
    if driver == "log" and sim.source.bundle is None:
        raise ValueError(f"{sim.source.name}: a plain .sumocfg has no log to replay")
    config, dt = sim.config, sim.config.step_length
    snap = sim.reset(seed)
    a = len(sim.cav_ids)
    ref, ref_valid = sim.reference
    every = replan_every or (planner.config.exec_steps if planner is not None else 10)
    if driver == "log":  # the recording decides nothing: followed step by step, each CAV until its log ends
        every = 1
    if planner is not None and driver == "planner":
        cfg = planner.config
        scene = scene_config(cfg)
        roadmap = sim.roadmap if config.polyline_points == cfg.num_points else network_cached(
            sim, f"roadmap{cfg.num_points}", lambda: RoadMap.from_net(sim.net, width=cfg.num_points))
        generator = torch.Generator().manual_seed(seed)
    if driver == "sumo":
        sim.hand_back_cavs()
    snaps = [snap]
    while len(snaps) <= config.episode_steps:
        steps = min(every, config.episode_steps + 1 - len(snaps))
        current = snap.agents.state[:a]  # (A, 4)
        if driver == "sumo":
            plan = None
        elif driver == "cv":
            plan = constant_velocity_plan(current, steps, dt)
        elif driver == "log":
            k = len(snaps) - 1
            # A CAV whose log has no pose left in the episode has left the recording: held at its last pose it
            # would be a parked car the log never had (WOMD ends a track where it loses the object, and may
            # carry on with the same car under a new id, which then appears on top of it).
            for vid in np.asarray(sim.cav_ids)[~ref_valid[:, k:].any(axis=1)].tolist():
                sim.remove_cav(vid, f"its log ends at t={snap.time:.1f} s")
            plan = log_plan(current, ref, ref_valid, k, steps, dt)
        else:
            ctx, chosen = build_context(snap.agents, roadmap, roadmap.tl_states(snap.tls_states), scene)
            out = planner.plan(ctx, generator=generator)
            horizon = cav_plans(out.states[0], ctx.frame[0], chosen, current, out.states.shape[-2])[0]  # (A, T_p, 4)
            plan = horizon[:, :steps]  # (A, T, 4)
        if trace is not None and plan is not None:
            trace.plans[len(snaps) - 1] = horizon if driver == "planner" else plan
        snaps += sim.execute(plan, steps)
        snap = snaps[-1]
    if trace is not None:
        trace.snapshots = snaps
    return score_episode(sim, snaps)


def score_episode(sim: CoSim, snaps: list[Snapshot]) -> EpisodeMetrics:
    """The metrics of an episode of ``sim`` from its snapshots (index 0 the start, one per step after it),
    however the CAVs were driven: off-road against each CAV's road (`scorp_sumo.sim.env.road_map`, as the reward
    has it), ADE against the reference."""
    road = road_map(sim)
    ref, ref_valid = sim.reference
    s = len(snaps)
    ctrl, speed, valid, bg, bg_valid, _ = stack_snapshots(snaps)
    ref_xy = np.concatenate([ctrl[:, :1, :2], ref[:, : s - 1, :2]], 1)
    ref_ok = np.concatenate([valid[:, :1], ref_valid[:, : s - 1]], 1)
    return episode_metrics(ctrl, speed, valid, bg, bg_valid, road, ref_xy, ref_ok)


def closed_loop_config(planner: Planner, episode_seconds: float = 8.0,
                       background: str = SimConfig.background) -> SimConfig:
    """The co-simulation of a closed-loop episode for ``planner``: the CAVs by role, at most its N_a."""
    cfg = planner.config
    return SimConfig(cav_selection="roles", max_cavs=cfg.num_agents, episode_seconds=episode_seconds,
                     polyline_points=cfg.num_points, background=background)


def closed_loop_episode(planner: Planner, scenario: str | Path, seed: int, background: str = SimConfig.background,
                        driver: str = "planner", episode_seconds: float = 8.0) -> dict[str, float]:
    """The metrics (`scorp_sumo.metrics.episode_metrics`: CR, OR, AS, ADE, Kin) of one episode of ``scenario``
    (a bundle folder or .sumocfg) with the CAVs (roles, at most the planner's N_a) driven by ``driver``."""
    if driver not in DRIVERS:
        raise ValueError(f"closed_loop_episode: driver must be one of {DRIVERS}, got {driver!r}")
    config = closed_loop_config(planner, episode_seconds, background)
    with CoSim(ScenarioSource.open(scenario), config) as sim:
        return drive_episode(sim, driver, planner, seed).values
