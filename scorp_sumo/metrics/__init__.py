"""Rewards and closed-loop metrics computed from SUMO state arrays (definitions: docs/metrics.md)."""

from scorp_sumo.metrics.episode import (
    METRICS,
    UNITS,
    EpisodeMetrics,
    aggregate,
    episode_metrics,
    format_aggregate,
    pooled,
)
from scorp_sumo.metrics.geometry import (
    AgentRoads,
    OffroadMap,
    box_overlap,
    cross_overlap,
    overlaps_any,
    pairwise_overlap,
)
from scorp_sumo.metrics.motion import (
    KinematicsConfig,
    Routes,
    constant_velocity,
    infeasible_steps,
    kinematics,
    progress_steps,
    wrap_angle,
)
from scorp_sumo.metrics.reward import TERMS, Reward, RewardConfig, fast_planning_reward, planning_reward

__all__ = [
    "METRICS", "TERMS", "UNITS", "AgentRoads", "EpisodeMetrics", "KinematicsConfig", "OffroadMap", "Reward",
    "RewardConfig", "Routes", "aggregate", "box_overlap", "constant_velocity", "cross_overlap", "episode_metrics",
    "fast_planning_reward", "format_aggregate", "infeasible_steps", "kinematics", "overlaps_any", "pairwise_overlap",
    "planning_reward", "pooled", "progress_steps", "wrap_angle",
]
