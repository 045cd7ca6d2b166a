"""How closely the co-simulation's background follows the log when nobody disturbs it.

The CAVs replay their own logs exactly (an undisturbed run), and the log is read straight from the
bundle's tracks, independently of what the converter reported. Every moving vehicle counts (one that
moves more than 1 m in its log, routed or not, wherever it drives) at every logged step of the
episode: a step SUMO does not drive it (not routed, not inserted yet, gone) counts against the driven
share, and displacement is measured over the steps SUMO drives.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from scorp_sumo.bundle import load_bundle
from scorp_sumo.sim.cosim import SOURCES, CoSim, ScenarioSource, SimConfig

MOVING_M = 1.0


def log_tracking(bundle_path: str | Path, config: SimConfig = SimConfig()) -> dict:
    """Run one undisturbed episode of a converted bundle; the figures of its background against the log:
    moving vehicles and their logged steps, the share SUMO drives, displacement of box centres (median,
    mean, p90, max, metres; over the steps the vehicle is in the simulation, driven by SUMO or, with
    background replay, replayed), routed vehicles never inserted."""
    bundle = load_bundle(bundle_path)
    t = bundle.tracks
    config = dataclasses.replace(config, area_radius_m=1e7)
    sumo_of = {str(s): i for i, s in enumerate(t.sumo_id) if s}
    speed = np.hypot(t.vx, t.vy)
    with CoSim(ScenarioSource.from_bundle(bundle), config) as sim:
        sim.reset()
        cavs = [sumo_of[v] for v in sim.cav_ids]
        k0 = sim.step_index
        ks = np.arange(k0 + 1, min(k0 + 1 + config.episode_steps, bundle.num_steps))
        plan = np.stack([np.stack([t.x[i, ks], t.y[i, ks], t.heading[i, ks], speed[i, ks]], axis=-1) for i in cavs])
        snaps = sim.execute(plan)
    moving = [i for i in range(len(t.ids)) if t.object_type[i] == 1 and i not in cavs and _moves(t, i)]
    logged, driven, gaps, seen = 0, 0, [], set()
    for k, snap in zip(ks.tolist(), snaps, strict=True):
        row = {vid: j for j, vid in enumerate(snap.ids) if snap.source[j] != 0}
        seen.update(row)
        for i in moving:
            if not t.valid[i, k]:
                continue
            logged += 1
            j = row.get(str(t.sumo_id[i])) if t.sumo_id[i] else None
            if j is not None:
                driven += snap.source[j] == SOURCES.index("sumo")
                gaps.append(float(np.hypot(snap.agents.x[j] - t.x[i, k], snap.agents.y[j] - t.y[i, k])))
    routed = [v for v, i in sumo_of.items() if i not in cavs]
    gap = np.array(gaps)
    return {
        "background": config.background, "moving_vehicles": len(moving), "moving_vehicle_steps": logged,
        "sumo_driven_pct": 100.0 * driven / logged if logged else float("nan"),
        "displacement_m": {"median": float(np.median(gap)), "mean": float(gap.mean()),
                           "p90": float(np.percentile(gap, 90)), "max": float(gap.max())} if gaps else None,
        "routed": len(routed), "never_inserted": sorted(v for v in routed if v not in seen),
    }


def _moves(t, i: int) -> bool:
    steps = np.flatnonzero(t.valid[i])
    return bool(steps.size and np.hypot(t.x[i, steps] - t.x[i, steps[0]],
                                         t.y[i, steps] - t.y[i, steps[0]]).max() > MOVING_M)
