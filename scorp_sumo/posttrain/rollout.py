"""One outer step of the two-layer MDP (the paper's Algorithm 2), in the SUMO closed loop.

The behaviour policy θ_old samples G candidate chains for the current scene (with their step
log-likelihoods); each candidate's R_ENV over the reward horizon comes from the co-simulation, every
candidate in its own exact copy of SUMO with the background reacting to it (`CoSim.branch`); the best
candidate's first T_a steps are executed. The group (scene, chains, behaviour log-likelihoods, CAV
rows, rewards) is what the update consumes.

Reward modes: ``"sumo"`` scores every candidate in a SUMO branch; ``"fast"`` scores the planned
trajectories against a constant-velocity background (`fast_planning_reward`, no SUMO), several times
cheaper and blind to how the background reacts. Either way the step can also compute the other mode's
best candidate (``check``; free in SUMO mode, a branch in fast mode), and `Group.agree` records whether
both picked the same one.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

import numpy as np
import torch

from scorp_sumo.metrics import Reward, fast_planning_reward
from scorp_sumo.planner import Planner
from scorp_sumo.scene import SceneContext, cav_plans
from scorp_sumo.sim.cosim import Snapshot
from scorp_sumo.sim.env import ScorpEnv, branch_reward

REWARD_MODES = ("sumo", "fast")
EXECUTE_MODES = ("best", "sample")


@dataclass
class Group:
    """The G candidates of one outer step."""

    context: SceneContext  # (1, ...) the scene they were planned in
    chain: torch.Tensor  # (1, G, K+1, A, T_p, 2) normalised u^K..u^0
    log_probs: torch.Tensor  # (1, G, K, A) under θ_old, std clamped at the likelihood σ_min
    agents: torch.Tensor  # (1, A) bool: the CAV rows (controlled and valid): the actions of the policy
    plans: np.ndarray  # (G, A_cav, H, 4) the candidates' CAV states in SUMO coordinates over the reward horizon
    rewards: np.ndarray  # (G,) R_ENV over the reward horizon
    best: int  # the best candidate by R_ENV
    executed: int  # the candidate whose first T_a steps were executed
    agree: bool | None = None  # whether the other reward mode picked the same best candidate (None: not checked)
    seconds: dict[str, float] = dataclasses.field(default_factory=dict)  # sample, branch, reward, execute
    terms: dict[str, np.ndarray] = dataclasses.field(default_factory=dict)  # term -> (G,) per agent-step, unweighted
    agent_rewards: np.ndarray | None = None  # (G, A) each CAV row's own R_ENV (0 in other rows)
    agent_collided: np.ndarray | None = None  # (G, A) bool: the CAV row overlaps something within the horizon


def step_rates(reward: Reward, horizon: int) -> dict[str, np.ndarray]:
    """Each R_ENV term per agent-step (G,), unweighted: the mean over valid agents of its sum over the
    ``horizon`` steps / horizon (collision -0.1: the CAVs overlap something at 10 % of their steps)."""
    count = np.maximum(reward.agent_valid.sum(-1), 1)  # (G,)
    return {k: (v * reward.agent_valid).sum(-1) / count / horizon for k, v in reward.terms.items()}


def scene_rows(per_cav: np.ndarray, chosen: np.ndarray, num_cavs: int, rows: int) -> np.ndarray:
    """A per-CAV figure (G, A_cav), e.g. `Reward.per_agent`, in each CAV's scene row: (G, ``rows``) (row a is
    snapshot agent chosen[a]; CAVs are the first ``num_cavs``); 0 (False) in the other rows."""
    out = np.zeros((per_cav.shape[0], rows), per_cav.dtype)
    cav_rows = np.flatnonzero(chosen[:rows] < num_cavs)
    out[:, cav_rows] = per_cav[:, chosen[cav_rows]]
    return out


def fast_rewards(env: ScorpEnv, snap: Snapshot, plans: np.ndarray) -> Reward:
    """R_ENV of CAV plans (G, A_cav, H, 4) in SUMO coordinates from the planned states alone: every other
    agent of ``snap`` goes on at constant velocity."""
    n, a = snap.num_cavs, snap.agents
    g, _, h, _ = plans.shape
    current = a.state  # (N, 4)
    states = np.concatenate([np.broadcast_to(current[None, :n, None], (g, n, 1, 4)), plans], axis=2)  # (G, n, H+1, 4)
    size = snap.boxes()[:, 3:5]  # (N, 2)
    valid = np.broadcast_to(a.valid[None, :n, None], (g, n, h + 1))
    config = dataclasses.replace(env.config.reward, horizon=h)
    return fast_planning_reward(states, size[:n], valid, current[n:], size[n:], a.valid[n:], env.routes, env.road,
                                config)


def rollout_step(env: ScorpEnv, planner: Planner, generator: torch.Generator, candidates: int = 10,
                 horizon_steps: int = 40, sample_sigma_min: float = 0.2, reward: str = "sumo",
                 check: bool = True, execute: str = "best") -> tuple[Group, tuple]:
    """Sample, score (``reward``: "sumo" branches or "fast"), execute one candidate: returns the group and
    ``env.follow``'s 5-tuple of the executed T_a steps. ``check``: also find the other mode's best candidate.
    ``execute``: "best" (the paper's: the best of G by R_ENV) or "sample" (candidate 0, one draw of the policy
    as closed-loop evaluation drives it, so the rollouts visit the states the planner reaches by itself, not
    those of its best of G). ``env`` must have been reset."""
    if reward not in REWARD_MODES:
        raise ValueError(f"rollout_step: reward must be one of {REWARD_MODES}, got {reward!r}")
    if execute not in EXECUTE_MODES:
        raise ValueError(f"rollout_step: execute must be one of {EXECUTE_MODES}, got {execute!r}")
    snap = env.snapshot
    if snap is None:
        raise RuntimeError("rollout_step: reset the environment first")
    cfg = planner.config
    seconds = dict.fromkeys(("sample", "branch", "reward", "execute"), 0.0)
    tick = time.perf_counter()

    def lap(name: str) -> None:
        nonlocal tick
        now = time.perf_counter()
        seconds[name] += now - tick
        tick = now

    ctx, chosen = env.scene(snap)
    out = planner.plan(ctx, candidates, generator, return_chain=True, sample_sigma_min=sample_sigma_min)
    n = snap.num_cavs
    current = snap.agents.state[:n]  # (A_cav, 4)
    plans = cav_plans(out.states[0], ctx.frame[0], chosen, current, min(horizon_steps, cfg.plan_steps))
    lap("sample")

    def sumo_rewards() -> Reward:
        branched = env.sim.branch(plans)
        lap("branch")
        return branch_reward(branched, env.routes, env.road, env.config.reward)

    fast = fast_rewards(env, snap, plans)  # cheap: computed in either mode
    lap("reward")
    if reward == "sumo":
        scored, other = sumo_rewards(), fast
    else:
        scored, other = fast, sumo_rewards() if check else None
    lap("reward")
    rewards = scored.total  # (G,)
    best = int(np.argmax(rewards))
    agree = bool(int(np.argmax(other.total)) == best) if other is not None else None
    executed = best if execute == "best" else 0  # the candidates are independent draws: 0 is any one
    result = env.follow(plans[executed, :, : cfg.exec_steps])
    lap("execute")
    agents = ctx.agent_valid & ctx.agent_controlled  # (1, A)
    own = scene_rows(scored.per_agent, chosen, n, agents.shape[1])  # (G, A)
    collided = scene_rows(scored.terms["collision"] < 0, chosen, n, agents.shape[1])  # (G, A)
    return Group(ctx, out.chain, out.log_probs, agents, plans, rewards, best, executed, agree, seconds,
                 step_rates(scored, plans.shape[2]), own, collided), result


__all__ = ["EXECUTE_MODES", "REWARD_MODES", "Group", "fast_rewards", "rollout_step", "scene_rows", "step_rates"]
