"""One outer step of the two-layer MDP (the paper's Algorithm 2), in the SUMO closed loop.

The behaviour policy θ_old samples G candidate chains for the current scene (with their step
log-likelihoods); each candidate's R_ENV over the reward horizon comes from the co-simulation, every
candidate in its own exact copy of SUMO with the background reacting to it (`CoSim.branch`); the best
candidate's first T_a steps are executed. The group (scene, chains, behaviour log-likelihoods, CAV
rows, rewards) is what the update consumes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from scorp_sumo.planner import Planner
from scorp_sumo.scene import SceneContext, cav_plans
from scorp_sumo.sim.env import ScorpEnv, branch_reward


@dataclass
class Group:
    """The G candidates of one outer step."""

    context: SceneContext  # (1, ...) the scene they were planned in
    chain: torch.Tensor  # (1, G, K+1, A, T_p, 2) normalised u^K..u^0
    log_probs: torch.Tensor  # (1, G, K, A) under θ_old, std clamped at the likelihood σ_min
    agents: torch.Tensor  # (1, A) bool: the CAV rows (controlled and valid): the actions of the policy
    plans: np.ndarray  # (G, A_cav, H, 4) the candidates' CAV states in SUMO coordinates over the reward horizon
    rewards: np.ndarray  # (G,) R_ENV over the reward horizon
    best: int  # the candidate executed (its first T_a steps)


def rollout_step(env: ScorpEnv, planner: Planner, generator: torch.Generator, candidates: int = 10,
                 horizon_steps: int = 40, sample_sigma_min: float = 0.2) -> tuple[Group, tuple]:
    """Sample, score in SUMO, execute the best: returns the group and ``env.follow``'s 5-tuple of the executed
    T_a steps. ``env`` must have been reset."""
    snap = env.snapshot
    if snap is None:
        raise RuntimeError("rollout_step: reset the environment first")
    cfg = planner.config
    ctx, chosen = env.scene(snap)
    out = planner.plan(ctx, candidates, generator, return_chain=True, sample_sigma_min=sample_sigma_min)
    n = snap.num_cavs
    current = np.stack([snap.agents.x[:n], snap.agents.y[:n], snap.agents.heading[:n], snap.agents.speed[:n]], -1)
    plans = cav_plans(out.states[0], ctx.frame[0], chosen, current, min(horizon_steps, cfg.plan_steps))
    rewards = branch_reward(env.sim.branch(plans), env.routes, env.road, env.config.reward).total  # (G,)
    best = int(np.argmax(rewards))
    result = env.follow(plans[best, :, : cfg.exec_steps])
    agents = ctx.agent_valid & ctx.agent_controlled  # (1, A)
    return Group(ctx, out.chain, out.log_probs, agents, plans, rewards, best), result


__all__ = ["Group", "rollout_step"]
