"""PettingZoo `ParallelEnv`: one agent per CAV, each with its own observation, action and reward.

Agents are the CAV slots ``cav_0`` … ``cav_{C-1}``; those of the scenario's CAVs are live after a reset.
Agent ``cav_i`` sees the scene in its own frame (itself first), acts with its own (T, 2) control chunk, and
is rewarded with its own terms of R_ENV (collision, off-road, progress, kinematics, weighted, per step).
A CAV that leaves the simulation (its route's end, off the network) is terminated and leaves ``agents``;
time running out truncates them all; a SUMO error terminates them all with ``infos[a]["SimulationError"]``.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from scorp_sumo.metrics.reward import TERMS
from scorp_sumo.rl.gym_env import GymConfig, ScorpGymEnv, cav_rows
from scorp_sumo.rl.spaces import to_observation
from scorp_sumo.sim.cosim import Snapshot


class ScorpParallelEnv(ParallelEnv):
    metadata: ClassVar[dict] = {"name": "scorp_parallel_v0", "render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, scenario: str | Path, config: GymConfig = GymConfig(), render_mode: str | None = None) -> None:
        self.single = ScorpGymEnv(scenario, config, render_mode)  # the same episode machinery, one env per process
        self.config, self.render_mode = config, render_mode
        self.possible_agents = [f"cav_{i}" for i in range(config.cav_slots)]
        self.agents: list[str] = []

    @functools.cache  # noqa: B019 - PettingZoo expects the same space object on every call; one env, few agents
    def observation_space(self, agent: str) -> spaces.Dict:
        return self.single.observation_space

    @functools.cache  # noqa: B019
    def action_space(self, agent: str) -> spaces.Box:
        joint = self.single.action_space  # (C, T, 2): an agent acts with its own slot's (T, 2)
        return spaces.Box(joint.low[0], joint.high[0], dtype=np.float32)

    def _observations(self, snap: Snapshot) -> dict[str, dict[str, np.ndarray]]:
        out = {}
        for agent in self.agents:
            slot = int(agent.split("_")[1])
            if not snap.agents.valid[slot]:
                out[agent] = self.single._observe(snap)  # its last step: the shared scene stands in for its own
                continue
            ctx, chosen = self.single.env.scene(snap, first=slot)
            out[agent] = to_observation(ctx, cav_rows(chosen, snap.num_cavs, self.config.cav_slots))
        return out

    def reset(self, seed: int | None = None, options: dict | None = None) -> tuple[dict, dict]:
        _, info = self.single.reset(seed=seed, options=options)
        snap = self.single.env.snapshot
        self.agents = [f"cav_{i}" for i in range(len(info["cav_ids"])) if snap.agents.valid[i]]
        infos = {a: {"sumo_id": info["cav_ids"][int(a.split("_")[1])]} for a in self.agents}
        return self._observations(snap), infos

    def step(self, actions: dict[str, np.ndarray]) -> tuple[dict, dict, dict, dict, dict]:
        joint = np.zeros(self.single.action_space.shape, np.float32)  # absent agents hold speed and heading
        for agent, action in actions.items():
            joint[int(agent.split("_")[1])] = action
        _, _, terminated, truncated, info = self.single.step(joint)
        snap = self.single.env.snapshot
        error = info.get("SimulationError")
        weights = self.single.config.env.reward
        terms = info["reward_terms"]
        steps = max(1, self.single.last_chunk_steps)
        rewards, terms_of, ended = {}, {}, {}
        for agent in self.agents:
            slot = int(agent.split("_")[1])
            own = {k: float(terms[k][slot]) for k in TERMS if k in terms and slot < len(terms[k])}
            rewards[agent] = sum(weights.weight(k) * v for k, v in own.items()) / steps
            terms_of[agent] = own
            ended[agent] = bool(error) or terminated or not snap.agents.valid[slot]
        observations = self._observations(snap)
        infos = {a: {"reward_terms": terms_of[a], **({"SimulationError": error} if error else {})} for a in self.agents}
        terminations = dict(ended)
        truncations = {a: bool(truncated) and not ended[a] for a in self.agents}
        self.agents = [a for a in self.agents if not (terminations[a] or truncations[a])]
        return observations, rewards, terminations, truncations, infos

    def render(self) -> np.ndarray | None:
        return self.single.render()

    def close(self) -> None:
        self.single.close()

    def state(self) -> dict[str, Any]:
        """The shared scene (the first CAV's frame)."""
        return self.single._obs
