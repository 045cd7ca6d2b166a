"""A Gymnasium-style environment over the co-simulation: always the same 5-tuple.

    env = ScorpEnv("runs/bundles/637f20cafde22ff8")
    obs, info = env.reset(seed=0)              # obs: SceneContext (B = 1)
    obs, reward, terminated, truncated, info = env.step(controls)   # controls (A_cav, T, 2)

Actions are CAV control chunks (acceleration m/s², yaw rate rad/s) for the CAVs in
``info["cav_ids"]`` order, executed through the planner's dynamics; T is usually T_a = 10 (one
replanning period). The reward is, until the planner-reward issue lands, the progress term alone:
the CAVs' mean forward displacement over the chunk divided by ``max_step_m`` × T.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from scorp_sumo.scene import SceneConfig, SceneContext, build_context
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig, Snapshot


@dataclass(frozen=True)
class EnvConfig:
    sim: SimConfig = SimConfig()
    scene: SceneConfig = SceneConfig()
    max_step_m: float = 2.0  # progress normaliser: metres per 0.1 s step that earn the full reward

    def __post_init__(self) -> None:
        if self.sim.polyline_points != self.scene.points_per_polyline:
            raise ValueError(f"EnvConfig: sim.polyline_points ({self.sim.polyline_points}) must equal "
                             f"scene.points_per_polyline ({self.scene.points_per_polyline})")
        if self.max_step_m <= 0:
            raise ValueError("EnvConfig.max_step_m must be > 0")


class ScorpEnv:
    """One scenario, one process (libsumo): reset → step → ... until truncated (time) or terminated."""

    def __init__(self, scenario: str | Path | ScenarioSource, config: EnvConfig = EnvConfig()) -> None:
        source = scenario if isinstance(scenario, ScenarioSource) else ScenarioSource.open(scenario)
        self.config = config
        self.sim = CoSim(source, config.sim)
        self._start = 0.0
        self._last: Snapshot | None = None

    def observe(self, snapshot: Snapshot) -> SceneContext:
        lights = self.sim.roadmap.tl_states(snapshot.tls_states)
        context, _ = build_context(snapshot.agents, self.sim.roadmap, lights, self.config.scene,
                                   chosen=_chosen(snapshot, self.config.scene.num_agents))
        return context

    def reset(self, seed: int | None = None, options: dict | None = None) -> tuple[SceneContext, dict]:
        del options  # no reset options yet; accepted for the Gymnasium signature
        snap = self.sim.reset(seed)
        self._start, self._last = snap.time, snap
        return self.observe(snap), self._info(snap, [])

    def step(self, action: np.ndarray) -> tuple[SceneContext, float, bool, bool, dict]:
        controls = np.asarray(action, np.float64)
        if controls.ndim != 3 or controls.shape[0] != len(self.sim.cav_ids) or controls.shape[2] != 2:
            raise ValueError(f"action must be (num CAVs={len(self.sim.cav_ids)}, T, 2) controls, got {controls.shape}")
        before = self._last
        snaps = self.sim.execute(self.sim.plan_from_controls(controls))
        after = snaps[-1]
        self._last = after
        reward = _progress(before, after, self.config.max_step_m * controls.shape[1])
        terminated = not after.agents.valid[: after.num_cavs].any()  # every CAV has left the map
        truncated = after.time - self._start >= self.config.sim.episode_seconds - 1e-6
        return self.observe(after), reward, terminated, truncated, self._info(after, snaps)

    def _info(self, snap: Snapshot, snaps: list[Snapshot]) -> dict:
        return {"time": snap.time, "cav_ids": self.sim.cav_ids, "snapshot": snap, "snapshots": snaps}

    def close(self) -> None:
        self.sim.close()


def _chosen(snapshot: Snapshot, limit: int) -> np.ndarray:
    """Rows for the scene: the valid CAVs first, then the nearest others (`select_agents` order)."""
    from scorp_sumo.scene import select_agents

    return select_agents(snapshot.agents, limit)


def _progress(before: Snapshot, after: Snapshot, scale: float) -> float:
    n = before.num_cavs
    a, b = before.agents, after.agents
    ok = a.valid[:n] & b.valid[:n]
    if not ok.any():
        return 0.0
    forward = (b.x[:n] - a.x[:n]) * np.cos(a.heading[:n]) + (b.y[:n] - a.y[:n]) * np.sin(a.heading[:n])
    return float(np.clip(forward[ok] / scale, 0.0, None).mean())
