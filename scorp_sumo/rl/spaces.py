"""Fixed-shape Gymnasium spaces of the co-simulation: the planner's scene context as a Dict of Box arrays,
and CAV control chunks within the physical limits of the dynamics.

Observation keys (A = SceneConfig.num_agents, M = num_polylines, W = points_per_polyline, L = num_lights,
C = CAV slots): the `SceneContext` fields without the batch dimension (agent_*: (A, ...), map_*: (M, ...),
tl_*: (L, ...), frame (3,) in SUMO coordinates; booleans as int8 0/1, categories as int64), and
cav_row (C,) the context row of each CAV slot (-1: no CAV in that slot, or one the scene left out).
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from scorp_sumo.dynamics import ACCEL_LIMITS, MAX_YAW_RATE
from scorp_sumo.scene import SceneConfig, SceneContext
from scorp_sumo.scene_arrays import AGENT_TYPES, MAP_TYPES, TL_STATES

_FLOATS = ("agent_pose", "agent_speed", "agent_size", "map_points", "map_pose", "tl_pose")
_FLAGS = ("agent_valid", "agent_controlled", "map_valid", "tl_valid")
_CATEGORIES = {"agent_type": len(AGENT_TYPES), "map_type": len(MAP_TYPES), "tl_state": len(TL_STATES)}


def observation_space(scene: SceneConfig, cav_slots: int) -> spaces.Dict:
    a, m, w, t = scene.num_agents, scene.num_polylines, scene.points_per_polyline, scene.num_lights
    shapes = {"agent_pose": (a, 3), "agent_speed": (a,), "agent_size": (a, 2), "agent_type": (a,),
              "agent_valid": (a,), "agent_controlled": (a,), "map_points": (m, w, 2), "map_pose": (m, 3),
              "map_type": (m,), "map_valid": (m, w), "tl_pose": (t, 3), "tl_state": (t,), "tl_valid": (t,)}
    out: dict[str, spaces.Space] = {}
    for name, shape in shapes.items():
        if name in _FLOATS:
            out[name] = spaces.Box(-np.inf, np.inf, shape, np.float32)
        elif name in _FLAGS:
            out[name] = spaces.Box(0, 1, shape, np.int8)
        else:
            out[name] = spaces.Box(0, _CATEGORIES[name] - 1, shape, np.int64)
    out["frame"] = spaces.Box(-np.inf, np.inf, (3,), np.float64)
    out["cav_row"] = spaces.Box(-1, a - 1, (cav_slots,), np.int64)
    return spaces.Dict(out)


def action_space(cav_slots: int, chunk_steps: int) -> spaces.Box:
    """(C, T, 2) acceleration (m/s²) and yaw rate (rad/s) per CAV slot and step, within the dynamics' limits."""
    low = np.broadcast_to(np.array([ACCEL_LIMITS[0], -MAX_YAW_RATE], np.float32), (cav_slots, chunk_steps, 2))
    high = np.broadcast_to(np.array([ACCEL_LIMITS[1], MAX_YAW_RATE], np.float32), (cav_slots, chunk_steps, 2))
    return spaces.Box(low.copy(), high.copy(), dtype=np.float32)


def to_observation(ctx: SceneContext, cav_row: np.ndarray) -> dict[str, np.ndarray]:
    """A B = 1 scene context and the CAV slots' context rows → an element of `observation_space`."""
    out: dict[str, np.ndarray] = {}
    for name in (*_FLOATS, *_FLAGS, *_CATEGORIES):
        value = getattr(ctx, name)[0].numpy()
        if name in _FLOATS:
            out[name] = np.nan_to_num(value.astype(np.float32), nan=0.0, posinf=0.0, neginf=0.0)
        elif name in _FLAGS:
            out[name] = value.astype(np.int8)
        else:
            out[name] = value.astype(np.int64)
    out["frame"] = ctx.frame[0].numpy().astype(np.float64)
    out["cav_row"] = np.asarray(cav_row, np.int64)
    return out
