"""The scene context the planner sees: one fixed-shape, batched structure for training and closed loop.

Everything is expressed in a *scene frame*: the pose (x, y, heading) of the first controlled agent
at the current step, given in SUMO coordinates by ``frame``. Poses inside the scene are in that
frame; polyline points are in each polyline's own local frame (origin at its first point, x along
its first segment) and ``map_pose`` places that frame in the scene frame, so that query-centric
attention can work with relative poses only. Padding is marked by the validity masks.

Sizes: B scenes, A agents (N_a), M polylines (N_m) of W points (M_w), T traffic lights (N_t),
H future steps (T_p, training targets only).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import torch

# Agent types (agent_type) and traffic-light states (tl_state) as the planner embeds them.
AGENT_TYPES = ("vehicle", "pedestrian", "cyclist", "other")
TL_STATES = ("unknown", "red", "yellow", "green")
# Polyline types (map_type): lanes by what uses them, then lines, edges and areas.
MAP_TYPES = (
    "lane_vehicle", "lane_internal", "lane_bike",
    "line_broken_white", "line_solid_white", "line_double_white", "line_broken_yellow", "line_solid_yellow",
    "line_double_yellow", "line_unknown", "road_edge", "crosswalk", "speed_bump", "driveway",
)


@dataclass
class SceneContext:
    """Batched planner input; every tensor is batch-first. Shapes in the comments."""

    frame: torch.Tensor  # (B, 3) scene frame (x, y, heading) in SUMO coordinates
    agent_pose: torch.Tensor  # (B, A, 3) x, y, heading in the scene frame (box centre, heading CCW from +x)
    agent_speed: torch.Tensor  # (B, A) m/s, signed along the heading
    agent_size: torch.Tensor  # (B, A, 2) length, width (m)
    agent_type: torch.Tensor  # (B, A) long, index into AGENT_TYPES
    agent_valid: torch.Tensor  # (B, A) bool
    agent_controlled: torch.Tensor  # (B, A) bool: the CAVs the planner plans for
    map_points: torch.Tensor  # (B, M, W, 2) points in each polyline's local frame
    map_pose: torch.Tensor  # (B, M, 3) polyline frame (first point, first-segment heading) in the scene frame
    map_type: torch.Tensor  # (B, M) long, index into MAP_TYPES
    map_valid: torch.Tensor  # (B, M, W) bool
    tl_pose: torch.Tensor  # (B, T, 3) stop point and controlled lane heading in the scene frame
    tl_state: torch.Tensor  # (B, T) long, index into TL_STATES
    tl_valid: torch.Tensor  # (B, T) bool
    # Expert future for imitation (None in closed loop): states after each of the H steps.
    target_pose: torch.Tensor | None = None  # (B, A, H, 3)
    target_speed: torch.Tensor | None = None  # (B, A, H)
    target_valid: torch.Tensor | None = None  # (B, A, H) bool

    def __post_init__(self) -> None:
        b, a = self.agent_valid.shape
        m, w = self.map_valid.shape[1:]
        t = self.tl_valid.shape[1]
        expected = {
            "frame": (b, 3), "agent_pose": (b, a, 3), "agent_speed": (b, a), "agent_size": (b, a, 2),
            "agent_type": (b, a), "agent_controlled": (b, a), "map_points": (b, m, w, 2), "map_pose": (b, m, 3),
            "map_type": (b, m), "tl_pose": (b, t, 3), "tl_state": (b, t),
        }
        if self.target_pose is not None:
            h = self.target_pose.shape[2]
            expected.update(target_pose=(b, a, h, 3), target_speed=(b, a, h), target_valid=(b, a, h))
        for name, shape in expected.items():
            value = getattr(self, name)
            if value is None or tuple(value.shape) != shape:
                got = None if value is None else tuple(value.shape)
                raise ValueError(f"SceneContext.{name}: expected shape {shape}, got {got}")

    @property
    def state(self) -> torch.Tensor:
        """(B, A, 4) dynamics state x, y, heading, speed at the current step."""
        return torch.cat([self.agent_pose, self.agent_speed.unsqueeze(-1)], dim=-1)

    def to(self, device: torch.device | str) -> SceneContext:
        return SceneContext(**{f.name: None if getattr(self, f.name) is None else getattr(self, f.name).to(device)
                               for f in fields(self)})

    def index(self, rows: torch.Tensor | slice) -> SceneContext:
        """The scenes ``rows`` of the batch."""
        return SceneContext(**{f.name: None if getattr(self, f.name) is None else getattr(self, f.name)[rows]
                               for f in fields(self)})

    @staticmethod
    def cat(contexts: list[SceneContext]) -> SceneContext:
        """Concatenate along the batch (same A, M, W, T, H)."""
        out = {}
        for f in fields(SceneContext):
            values = [getattr(c, f.name) for c in contexts]
            out[f.name] = None if any(v is None for v in values) else torch.cat(values, dim=0)
        return SceneContext(**out)
