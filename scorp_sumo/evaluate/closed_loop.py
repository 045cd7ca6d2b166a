"""One closed-loop episode: a driver moves the CAVs, SUMO the rest, scored with the paper's metrics.

Drivers: ``planner`` (one plan per second, its first T_a steps executed), ``cv`` (constant velocity from
the current state) and ``log`` (the recorded poses: the reference of ADE, or SUMO's own continuation for a
.sumocfg). The CAVs are the scenario's roles (SDC and tracks_to_predict for a converted bundle).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from converters.geometry.drivable import drivable_area
from scorp_sumo.metrics import OffroadMap, episode_metrics
from scorp_sumo.planner import Planner
from scorp_sumo.scene import build_context, cav_plans
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig
from scorp_sumo.sim.env import stack_snapshots
from scorp_sumo.train.data import scene_config

DRIVERS = ("planner", "cv", "log")


def closed_loop_episode(planner: Planner, scenario: str | Path, seed: int, background: str = SimConfig.background,
                        driver: str = "planner", episode_seconds: float = 8.0) -> dict[str, float]:
    """The metrics (`scorp_sumo.metrics.episode_metrics`: CR, OR, AS, ADE, Kin, ...) of one episode of
    ``scenario`` (a bundle folder or .sumocfg) with the CAVs driven by ``driver``; ``seed`` seeds SUMO and
    the planner's sampling."""
    if driver not in DRIVERS:
        raise ValueError(f"closed_loop_episode: driver must be one of {DRIVERS}, got {driver!r}")
    cfg = planner.config
    config = SimConfig(cav_selection="roles", max_cavs=cfg.num_agents, episode_seconds=episode_seconds,
                       polyline_points=cfg.num_points, background=background)
    scene = scene_config(cfg)
    with CoSim(ScenarioSource.open(scenario), config) as sim:
        snap = sim.reset(seed)
        roadmap = sim.roadmap
        road = OffroadMap.build(drivable_area(sim.net))
        a = len(sim.cav_ids)
        ref, ref_valid = sim.reference
        snaps = [snap]
        generator = torch.Generator().manual_seed(seed)
        t = np.arange(1, cfg.exec_steps + 1) * cfg.dt  # (T_a,)
        while len(snaps) <= config.episode_steps:
            current = snap.agents.state[:a]  # (A, 4)
            plan = np.repeat(current[:, None], cfg.exec_steps, 1)  # (A, T_a, 4)
            k = len(snaps) - 1
            if driver == "cv":
                step = current[:, None, 3, None] * t[None, :, None]  # (A, T_a, 1)
                plan[..., :2] += step * np.stack([np.cos(current[:, 2]), np.sin(current[:, 2])], -1)[:, None]
            elif driver == "log":
                span = min(cfg.exec_steps, ref.shape[1] - k)
                ok = ref_valid[:, k:k + span, None]
                plan[:, :span, :3] = np.where(ok, ref[:, k:k + span], plan[:, :span, :3])
                path = np.concatenate([current[:, None, :2], plan[:, :span, :2]], 1)  # (A, span + 1, 2)
                plan[:, :span, 3] = np.linalg.norm(np.diff(path, axis=1), axis=-1) / cfg.dt  # the logged speed
            else:
                ctx, chosen = build_context(snap.agents, roadmap, roadmap.tl_states(snap.tls_states), scene)
                out = planner.plan(ctx, generator=generator)
                plan = cav_plans(out.states[0], ctx.frame[0], chosen, current, cfg.exec_steps)[0]  # (A, T_a, 4)
            steps = min(cfg.exec_steps, config.episode_steps + 1 - len(snaps))
            snaps += sim.execute(plan[:, :steps])
            snap = snaps[-1]
    s = len(snaps)
    ctrl, speed, valid, bg, bg_valid, _ = stack_snapshots(snaps)
    ref_xy = np.concatenate([ctrl[:, :1, :2], ref[:, : s - 1, :2]], 1)
    ref_ok = np.concatenate([valid[:, :1], ref_valid[:, : s - 1]], 1)
    return episode_metrics(ctrl, speed, valid, bg, bg_valid, road, ref_xy, ref_ok).values
