"""`gymnasium.Env` over the co-simulation, for RL libraries that bring their own learner.

    import gymnasium, scorp_sumo.rl
    env = gymnasium.make("scorp/Scenario-v0", scenario="runs/bundles/synthetic-four_way-0")
    obs, info = env.reset(seed=0)            # obs: a dict of fixed-shape arrays (scorp_sumo.rl.spaces)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

One step executes a control chunk (C CAV slots × T steps × (acceleration, yaw rate)) through the planner's
dynamics, SUMO driving the rest; slots beyond the scenario's CAVs are ignored. The reward is the paper's
R_ENV over the chunk (per step, averaged over the CAVs); ``info["reward_terms"]`` has each CAV's terms.
A SUMO error mid-episode ends the episode (terminated) with ``info["SimulationError"]``, its one-line
reason; the next reset starts SUMO afresh. libsumo runs one simulation per process: one env per process
(vector envs: `scorp_sumo.rl.vector`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar

import gymnasium
import numpy as np

from scorp_sumo.rl.spaces import action_space, observation_space, to_observation
from scorp_sumo.sim.cosim import SimConfig, SimulationError, Snapshot
from scorp_sumo.sim.env import EnvConfig, ScorpEnv


@dataclass(frozen=True)
class GymConfig:
    """The co-simulation, scene and reward (`EnvConfig`), and the fixed shapes RL libraries need."""

    env: EnvConfig = field(default_factory=lambda: EnvConfig(sim=SimConfig(max_cavs=4)))
    cav_slots: int = 4  # C: CAV rows of the action (and of info arrays); at least env.sim.max_cavs
    chunk_steps: int = 10  # T: steps executed per env step (T_a = 10: replanning at 1 Hz)

    def __post_init__(self) -> None:
        if self.cav_slots < 1 or self.chunk_steps < 1:
            raise ValueError("GymConfig: cav_slots and chunk_steps must be >= 1")
        if self.env.sim.max_cavs > self.cav_slots:
            raise ValueError(f"GymConfig: env.sim.max_cavs ({self.env.sim.max_cavs}) must not exceed cav_slots "
                             f"({self.cav_slots}): every CAV needs an action slot")


def cav_rows(chosen: np.ndarray, num_cavs: int, slots: int) -> np.ndarray:
    """(C,) context row of each CAV slot, -1 where the slot is empty or the CAV is not in the scene."""
    rows = np.full(slots, -1, np.int64)
    for row, index in enumerate(chosen.tolist()):
        if index < min(num_cavs, slots):
            rows[index] = row
    return rows


class ScorpGymEnv(gymnasium.Env):
    metadata: ClassVar[dict] = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, scenario: str | Path, config: GymConfig = GymConfig(), render_mode: str | None = None,
                 panel_px: int = 480) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.config, self.render_mode, self.panel_px = config, render_mode, panel_px
        self.scenario = str(scenario)
        self.env = ScorpEnv(scenario, config.env)
        self.observation_space = observation_space(config.env.scene, config.cav_slots)
        self.action_space = action_space(config.cav_slots, config.chunk_steps)
        self._snapshots: list[Snapshot] = []
        self._plans: dict[int, np.ndarray] = {}
        self._obs: dict[str, np.ndarray] | None = None
        self._over = True
        self._layer = None
        self.last_chunk_steps = 0

    def _observe(self, snap: Snapshot) -> dict[str, np.ndarray]:
        if not snap.agents.valid[: snap.num_cavs].any():  # every CAV has left: an empty scene ends the episode
            empty = {k: np.zeros(s.shape, s.dtype) for k, s in self.observation_space.spaces.items()}
            empty["cav_row"][:] = -1
            return empty
        ctx, chosen = self.env.scene(snap)
        return to_observation(ctx, cav_rows(chosen, snap.num_cavs, self.config.cav_slots))

    def _info(self, snap: Snapshot, terms: dict[str, np.ndarray]) -> dict[str, Any]:
        return {"time": snap.time, "cav_ids": self.env.sim.cav_ids, "lost": self.env.sim.lost_cavs,
                "reward_terms": {k: np.asarray(v, np.float64) for k, v in terms.items()}}

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[dict, dict]:
        super().reset(seed=seed)
        sumo_seed = seed if seed is not None else int(self.np_random.integers(2**31 - 1))
        _, info = self.env.reset(sumo_seed, options)
        snap = self.env.snapshot
        self._snapshots, self._plans, self._over = [snap], {}, False
        self._obs = self._observe(snap)
        return self._obs, self._info(snap, info["reward_terms"])

    def step(self, action: np.ndarray) -> tuple[dict, float, bool, bool, dict]:
        if self._over:
            raise RuntimeError("ScorpGymEnv.step: the episode is over; call reset()")
        n = len(self.env.sim.cav_ids)
        controls = np.clip(np.asarray(action, np.float64), self.action_space.low, self.action_space.high)[:n]
        try:
            states = self.env.sim.plan_from_controls(controls)  # (A_cav, T, 4)
            self._plans[len(self._snapshots) - 1] = states
            _, reward, terminated, truncated, info = self.env.follow(states)
        except SimulationError as err:
            self._over, self.last_chunk_steps = True, 0
            info = self._info(self._snapshots[-1], {})
            info["SimulationError"] = str(err)
            return self._obs, 0.0, True, False, info
        snap = self.env.snapshot
        self._snapshots += info["snapshots"]
        self.last_chunk_steps = len(info["snapshots"])  # the reward's horizon: per-step terms divide by it
        self._over = terminated or truncated
        self._obs = self._observe(snap)
        return self._obs, reward, terminated, truncated, self._info(snap, info["reward_terms"])

    def render(self) -> np.ndarray | None:
        """rgb_array: the current step drawn by `scorp_sumo.render` (history, the last chunk, signals)."""
        if self.render_mode is None or not self._snapshots:
            return None
        from scorp_sumo.evaluate.closed_loop import EpisodeTrace
        from scorp_sumo.render.frames import Panel, Renderer
        from scorp_sumo.render.map_layer import MapLayer

        if self._layer is None:
            self._layer = MapLayer.build(self.env.sim.net, self.env.sim.source.bundle)
        trace = EpisodeTrace(self._snapshots, self._plans)
        renderer = Renderer(self._layer, [Panel(self.env.sim.source.name, trace, None)],
                            self.config.env.sim.step_length, self.panel_px)
        try:
            return renderer.frame(len(self._snapshots) - 1)
        finally:
            renderer.close()

    def close(self) -> None:
        self.env.close()
