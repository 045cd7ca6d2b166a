"""The dense planning reward R_ENV of G candidate joint plans, from the states a co-simulation branch returns.

    R_ENV(g) = mean over controlled agents a of
               (1/H) sum_{h=1..H} [w_c R_coll + w_o R_offroad + w_e R_eff + w_k R_kin + w_h R_head]

a per-step reward (the mean over the horizon, not the sum), so its scale does not depend on H and the
variance gate's thresholds (std1/std2 = 0.03/0.06) are in units of one step's reward.

R_coll(h) = -1 where the agent's box overlaps any other valid agent (controlled or background: vehicles,
pedestrians, cyclists) at step h (``collision_persists``: at its first such step and every valid step after
it; ``at_fault``: only the contacts it is at fault for, `overlaps_at_fault`); R_offroad(h) = -1 where a
corner is off the road; R_eff(h) = max((s_h - s_{h-1}) / s_max, 0) with s the arc length along the agent's
route, 0 at a step with a collision or off the road (``safe_progress``: cutting across the kerb or through a
car earns no progress); R_kin(h) = -1 where the step h-1 → h is kinematically infeasible (weight 0 by
default: logged only); R_head(h) = -1 where R_coll(h) is 0 and the agent's box, stretched forward by
``headway_s`` seconds at its speed, overlaps another valid agent: it would reach it within that time (weight
0 by default, the paper's R_ENV: then not computed, and absent from ``terms``). See docs/metrics.md.

Trajectories have T = H + 1 states: index 0 is the current state (the same for every candidate),
1..H the states after each planned step.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from scorp_sumo.metrics.geometry import AgentRoads, OffroadMap, cross_overlap, overlaps_any, overlaps_at_fault
from scorp_sumo.metrics.motion import KinematicsConfig, Routes, constant_velocity, infeasible_steps, progress_steps

TERMS = ("collision", "offroad", "efficiency", "kinematics", "headway")


@dataclass(frozen=True)
class RewardConfig:
    """Weights and scales of R_ENV."""

    w_collision: float = field(default=8.0, metadata={"help": "weight of the collision penalty (per step, -1)"})
    w_offroad: float = field(default=1.0, metadata={"help": "weight of the off-road penalty (per step, -1)"})
    w_efficiency: float = field(default=4.0, metadata={"help": "weight of the route-progress reward (per step)"})
    w_kinematics: float = field(
        default=0.0, metadata={"help": "weight of the infeasible-step penalty (per step, -1; 0: logged only)"})
    w_headway: float = field(default=0.0, metadata={
        "help": "weight of the headway penalty (per step, -1 where the agent would reach another within "
                "--headway-s at its speed; 0: the paper's R_ENV, not computed)"})
    headway_s: float = field(default=1.0, metadata={"help": "time headway (s) of the headway penalty"})
    horizon: int = field(default=40, metadata={"help": "planned steps H evaluated (4 s at 0.1 s)"})
    s_max: float = field(
        default=1.5, metadata={"help": "metres per step that earn the full progress reward of 1 (15 m/s x 0.1 s)"})
    clip_progress: bool = field(
        default=False, metadata={"help": "cap the progress step reward at 1 (no reward for going beyond s_max)"})
    safe_progress: bool = field(default=True, metadata={
        "help": "progress earns nothing at a step where the agent collides or is off the road (as nuPlan's "
                "multiplier metrics); off: progress counts wherever it is made"})
    collision_persists: bool = field(default=False, metadata={
        "help": "a collision ends the agent's drive: R_coll = -1 from its first overlap to the end of the horizon "
                "(and, with safe_progress, no progress after it), as CR counts any contact; off: only the "
                "steps of overlap are penalised"})
    at_fault: bool = field(default=False, metadata={
        "help": "R_coll charges an agent only for the contacts it is at fault for (nuPlan's rule: not when "
                "stopped, nor when hit from behind), so a CAV rear-ended by another is not taught to speed up "
                "(the log's collision_rate counts those contacts only); off: every contact, as CR counts them"})

    def __post_init__(self) -> None:
        for name in ("w_collision", "w_offroad", "w_efficiency", "w_kinematics", "w_headway", "headway_s"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"RewardConfig.{name} must be >= 0, got {getattr(self, name)}")
        if not (isinstance(self.horizon, int) and self.horizon >= 1):
            raise ValueError(f"RewardConfig.horizon must be an int >= 1, got {self.horizon}")
        if not self.s_max > 0:
            raise ValueError(f"RewardConfig.s_max must be > 0, got {self.s_max}")

    def weight(self, term: str) -> float:
        return getattr(self, "w_" + term)


@dataclass(frozen=True)
class Reward:
    total: np.ndarray  # (G,) R_ENV per candidate (per-step mean over the horizon)
    terms: dict[str, np.ndarray]  # term → (G, A) unweighted per-agent sums over the horizon (penalties <= 0);
    # "headway" only where its weight is > 0
    agent_valid: np.ndarray  # (G, A) bool: agents in the average (valid at some step 1..H)
    per_agent: np.ndarray  # (G, A) each agent's own R_ENV (per-step mean of its weighted terms)


def within_headway(boxes: np.ndarray, speed: np.ndarray, valid: np.ndarray, others: np.ndarray,
                   others_valid: np.ndarray, seconds: float) -> np.ndarray:
    """(..., A, T) bool: the agent's box (..., A, T, 5), stretched forward along its heading by ``seconds`` ×
    its speed (..., A, T), overlaps another agent's box: one of ``boxes`` or of ``others`` (..., B, T, 5)."""
    reach = np.maximum(speed, 0.0) * seconds  # (..., A, T)
    heading = boxes[..., 2]
    ahead = boxes.copy()
    ahead[..., 0] += 0.5 * reach * np.cos(heading)
    ahead[..., 1] += 0.5 * reach * np.sin(heading)
    ahead[..., 3] += reach
    hit = cross_overlap(ahead, valid, boxes, valid)  # (..., A, A, T)
    a = boxes.shape[-3]
    hit[..., np.arange(a), np.arange(a), :] = False  # not its own box
    return hit.any(axis=-2) | cross_overlap(ahead, valid, others, others_valid).any(axis=-2)  # (..., A, T)


def planning_reward(ctrl_boxes: np.ndarray, ctrl_speed: np.ndarray, ctrl_valid: np.ndarray, bg_boxes: np.ndarray,
                    bg_valid: np.ndarray, routes: Routes, road: OffroadMap | AgentRoads | None,
                    config: RewardConfig | None = None, kin: KinematicsConfig | None = None) -> Reward:
    """R_ENV for G candidates from the branch states.

    ctrl_boxes (G, A, T, 5) [x, y, heading, length, width], ctrl_speed (G, A, T), ctrl_valid (G, A, T);
    bg_boxes (G, B, T, 5), bg_valid (G, B, T) (B may be 0); routes: one per controlled agent;
    road: None skips the off-road term. T must be config.horizon + 1. Default configs where None.
    """
    config, kin = config or RewardConfig(), kin or KinematicsConfig()
    t = ctrl_valid.shape[-1]
    if t != config.horizon + 1:
        raise ValueError(f"planning_reward: expected T = horizon + 1 = {config.horizon + 1} states, got {t}")
    ctrl_valid, bg_valid = np.asarray(ctrl_valid, bool), np.asarray(bg_valid, bool)
    step_valid = ctrl_valid[..., 1:]  # (G, A, H)
    if config.at_fault:
        coll = overlaps_at_fault(ctrl_boxes[..., 1:, :], ctrl_speed[..., 1:], step_valid, bg_boxes[..., 1:, :],
                                 bg_valid[..., 1:])  # (G, A, H)
    else:
        coll = overlaps_any(ctrl_boxes[..., 1:, :], step_valid, bg_boxes[..., 1:, :], bg_valid[..., 1:])
    if config.collision_persists:
        coll = np.logical_or.accumulate(coll, axis=-1) & step_valid
    off = (road.boxes_offroad(ctrl_boxes[..., 1:, :], step_valid) if road is not None
           else np.zeros_like(step_valid))
    s = routes.project(ctrl_boxes[..., :2])  # (G, A, T)
    eff = progress_steps(s, ctrl_valid, config.s_max, config.clip_progress)  # (G, A, H)
    if config.safe_progress:
        eff = np.where(coll | off, 0.0, eff)
    states = np.concatenate([ctrl_boxes[..., :3], ctrl_speed[..., None]], axis=-1)  # (G, A, T, 4)
    bad = infeasible_steps(states, ctrl_valid, kin)  # (G, A, H)
    terms = {"collision": -coll.sum(axis=-1, dtype=np.float64), "offroad": -off.sum(axis=-1, dtype=np.float64),
             "efficiency": eff.sum(axis=-1), "kinematics": -bad.sum(axis=-1, dtype=np.float64)}
    if config.w_headway > 0:  # it costs as much as the rest of R_ENV: only where it counts
        head = within_headway(ctrl_boxes[..., 1:, :], ctrl_speed[..., 1:], step_valid, bg_boxes[..., 1:, :],
                              bg_valid[..., 1:], config.headway_s) & ~coll  # (G, A, H)
        terms["headway"] = -head.sum(axis=-1, dtype=np.float64)
    per_agent = sum(config.weight(k) * v for k, v in terms.items()) / (t - 1)  # (G, A) per step
    agent_valid = step_valid.any(axis=-1)
    count = agent_valid.sum(axis=-1)
    total = np.where(count > 0, (per_agent * agent_valid).sum(axis=-1) / np.maximum(count, 1), 0.0)
    return Reward(total, terms, agent_valid, per_agent)


def fast_planning_reward(ctrl_states: np.ndarray, ctrl_size: np.ndarray, ctrl_valid: np.ndarray,
                         bg_state: np.ndarray, bg_size: np.ndarray, bg_valid: np.ndarray, routes: Routes,
                         road: OffroadMap | AgentRoads | None, config: RewardConfig | None = None,
                         kin: KinematicsConfig | None = None) -> Reward:
    """R_ENV straight from planned joint trajectories, without SUMO: background agents go on at constant velocity.

    ctrl_states (G, A, T, 4) [x, y, heading, speed], ctrl_size (A, 2) [length, width], ctrl_valid (G, A, T);
    bg_state (B, 4) current states, bg_size (B, 2), bg_valid (B,) (valid for the whole horizon).
    """
    kin = kin or KinematicsConfig()
    g, a, t, _ = ctrl_states.shape
    b = bg_state.shape[0]
    ctrl_boxes = np.concatenate([ctrl_states[..., :3], np.broadcast_to(ctrl_size[None, :, None], (g, a, t, 2))], -1)
    bg = constant_velocity(np.asarray(bg_state, np.float64), t - 1, kin.dt)  # (B, T, 4)
    bg_boxes = np.concatenate([bg[..., :3], np.broadcast_to(bg_size[:, None], (b, t, 2))], axis=-1)
    return planning_reward(ctrl_boxes, ctrl_states[..., 3], ctrl_valid, np.broadcast_to(bg_boxes, (g, b, t, 5)),
                           np.broadcast_to(np.asarray(bg_valid, bool)[None, :, None], (g, b, t)), routes, road,
                           config, kin)
