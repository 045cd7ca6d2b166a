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

import numpy as np
import torch

from scorp_sumo.dynamics import from_frame
from scorp_sumo.scene_arrays import AgentArrays


@dataclass
class SceneContext:
    """Batched planner input; every tensor is batch-first. Shapes in the comments."""

    frame: torch.Tensor  # (B, 3) float64 scene frame (x, y, heading) in SUMO coordinates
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

    def trimmed(self) -> SceneContext:
        """The same scenes without the padding slots after the last valid agent, polyline and light of the
        batch (at least one slot each): the planner's outputs for valid slots do not depend on padding."""
        def last(valid: torch.Tensor) -> int:  # (B, N) -> slots up to the last valid one
            used = valid.any(0).nonzero()
            return int(used[-1]) + 1 if used.numel() else 1

        a, m, t = last(self.agent_valid), last(self.map_valid.any(-1)), last(self.tl_valid)
        cut = {"agent": a, "target": a, "map": m, "tl": t}
        return SceneContext(**{f.name: self._cut(f.name, cut) for f in fields(self)})

    def _cut(self, name: str, cut: dict[str, int]) -> torch.Tensor | None:
        value = getattr(self, name)
        prefix = name.split("_", 1)[0]
        return value if value is None or prefix not in cut else value[:, : cut[prefix]]

    @staticmethod
    def cat(contexts: list[SceneContext]) -> SceneContext:
        """Concatenate along the batch (same A, M, W, T, H)."""
        out = {}
        for f in fields(SceneContext):
            values = [getattr(c, f.name) for c in contexts]
            out[f.name] = None if any(v is None for v in values) else torch.cat(values, dim=0)
        return SceneContext(**out)


@dataclass(frozen=True)
class SceneConfig:
    """Sizes of the scene context (the planner preset's N_a, N_m, M_w, N_t, T_p)."""

    num_agents: int = 32
    num_polylines: int = 256
    points_per_polyline: int = 30
    num_lights: int = 16
    horizon: int = 80

    def __post_init__(self) -> None:
        for name in ("num_agents", "num_polylines", "points_per_polyline", "num_lights", "horizon"):
            if getattr(self, name) < 1 or (name == "points_per_polyline" and self.points_per_polyline < 2):
                raise ValueError(f"SceneConfig.{name} must be positive (points_per_polyline >= 2)")


def _to_frame(xy: np.ndarray, heading: np.ndarray | None, frame: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """Points (..., 2) (and headings) from the parent frame into ``frame`` = (x, y, heading)."""
    c, s = np.cos(frame[2]), np.sin(frame[2])
    d = xy - frame[:2]
    local = np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)
    if heading is None:
        return local, None
    return local, np.arctan2(np.sin(heading - frame[2]), np.cos(heading - frame[2]))


def select_agents(agents: AgentArrays, limit: int) -> np.ndarray:
    """Indices of up to ``limit`` agents: the valid controlled ones first (in order), then the nearest others."""
    ok = agents.valid
    controlled = np.flatnonzero(ok & agents.controlled)[:limit]
    others = np.flatnonzero(ok & ~agents.controlled)
    if controlled.size and others.size:
        d = np.hypot(agents.x[others, None] - agents.x[controlled], agents.y[others, None] - agents.y[controlled])
        others = others[np.argsort(d.min(axis=1), kind="stable")]
    return np.concatenate([controlled, others])[:limit]


def build_context(agents: AgentArrays, roadmap, tl_states: np.ndarray, config: SceneConfig,
                  future: np.ndarray | None = None, future_valid: np.ndarray | None = None,
                  chosen: np.ndarray | None = None) -> tuple[SceneContext, np.ndarray]:
    """One scene (B = 1) from agents, a `RoadMap` and its per-link light states (K,).

    The same builder serves the live co-simulation and the offline datasets. ``future`` (N, H, 4):
    the expert's (x, y, heading, speed) after each of the next H steps, for imitation targets.
    ``chosen``: agent indices to use (default `select_agents`). Returns the context and the chosen
    agent indices (row a of the context is agent chosen[a]).
    """
    a_max, m_max, w, t_max = config.num_agents, config.num_polylines, config.points_per_polyline, config.num_lights
    if roadmap.points.shape[1] != w:
        raise ValueError(f"road map has {roadmap.points.shape[1]} points per polyline, the scene expects {w}")
    idx = select_agents(agents, a_max) if chosen is None else np.asarray(chosen, np.int64)
    if idx.size == 0 or not agents.controlled[idx[0]]:
        raise ValueError("a scene needs at least one valid controlled agent")
    frame = agents.pose[idx[0]]
    n = idx.size
    anchors = np.stack([agents.x[idx][agents.controlled[idx]], agents.y[idx][agents.controlled[idx]]], axis=1)

    pose = np.zeros((a_max, 3))
    xy, head = _to_frame(agents.pose[idx, :2], agents.heading[idx], frame)
    pose[:n, :2], pose[:n, 2] = xy, head
    speed, size = np.zeros(a_max), np.zeros((a_max, 2))
    speed[:n], size[:n] = agents.speed[idx], np.stack([agents.length[idx], agents.width[idx]], axis=1)
    kind, valid, controlled = np.zeros(a_max, np.int64), np.zeros(a_max, bool), np.zeros(a_max, bool)
    kind[:n], valid[:n], controlled[:n] = agents.kind[idx], True, agents.controlled[idx]

    # Polylines: the chunks nearest to any controlled agent, each in its own frame.
    dist = np.linalg.norm(roadmap.centre[:, None, :] - anchors[None], axis=-1).min(axis=1)
    near = np.argsort(dist, kind="stable")[:m_max]
    m = near.size
    pts = roadmap.points[near]  # (m, W, 2)
    first = pts[:, 0]
    d0 = pts[:, 1] - pts[:, 0]
    h0 = np.arctan2(d0[:, 1], d0[:, 0])
    c, s = np.cos(h0)[:, None], np.sin(h0)[:, None]
    rel = pts - first[:, None]
    local = np.stack([c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1]], axis=-1)
    map_points, map_pose = np.zeros((m_max, w, 2)), np.zeros((m_max, 3))
    map_type, map_valid = np.zeros(m_max, np.int64), np.zeros((m_max, w), bool)
    map_points[:m] = local
    map_pose[:m, :2], map_pose[:m, 2] = _to_frame(first, h0, frame)
    map_type[:m], map_valid[:m] = roadmap.type[near], roadmap.valid[near]

    # Traffic lights: the controlled links nearest to any controlled agent.
    tl_pose, tl_state, tl_valid = np.zeros((t_max, 3)), np.zeros(t_max, np.int64), np.zeros(t_max, bool)
    if len(roadmap.tl_pose):
        dl = np.linalg.norm(roadmap.tl_pose[:, None, :2] - anchors[None], axis=-1).min(axis=1)
        lights = np.argsort(dl, kind="stable")[:t_max]
        k = lights.size
        tl_pose[:k, :2], tl_pose[:k, 2] = _to_frame(roadmap.tl_pose[lights, :2], roadmap.tl_pose[lights, 2], frame)
        tl_state[:k], tl_valid[:k] = tl_states[lights], True

    targets = {}
    if future is not None:
        h = config.horizon
        fut = np.zeros((a_max, h, 4))
        fut_valid = np.zeros((a_max, h), bool)
        steps = min(h, future.shape[1])
        xy_f, head_f = _to_frame(future[idx, :steps, :2], future[idx, :steps, 2], frame)
        fut[:n, :steps, :2], fut[:n, :steps, 2], fut[:n, :steps, 3] = xy_f, head_f, future[idx, :steps, 3]
        fut_valid[:n, :steps] = future_valid[idx, :steps]
        targets = {"target_pose": torch.from_numpy(fut[None, ..., :3]).float(),
                   "target_speed": torch.from_numpy(fut[None, ..., 3]).float(),
                   "target_valid": torch.from_numpy(fut_valid[None])}

    def t(x: np.ndarray) -> torch.Tensor:
        x = torch.from_numpy(np.ascontiguousarray(x[None]))
        return x.float() if x.is_floating_point() else x

    context = SceneContext(
        frame=torch.from_numpy(frame[None].astype(np.float64)), agent_pose=t(pose), agent_speed=t(speed),
        agent_size=t(size), agent_type=t(kind),
        agent_valid=t(valid), agent_controlled=t(controlled), map_points=t(map_points), map_pose=t(map_pose),
        map_type=t(map_type), map_valid=t(map_valid), tl_pose=t(tl_pose), tl_state=t(tl_state),
        tl_valid=t(tl_valid), **targets)
    return context, idx


def cav_plans(states: torch.Tensor, frame: torch.Tensor, chosen: np.ndarray, current: np.ndarray,
                        steps: int) -> np.ndarray:
    """Planned states (G, A_ctx, T, 4) of a scene built by `build_context` → the CAVs' first ``steps`` states
    (G, A_cav, steps, 4) in SUMO coordinates, as `CoSim.execute` and `CoSim.branch` take them. Row a of the
    scene is snapshot agent chosen[a]; the CAVs are the first A_cav = len(current) snapshot agents, and a CAV
    the scene left out holds its current state ``current`` (A_cav, 4) (x, y, heading, speed)."""
    g = states.shape[0]
    out = np.repeat(current[None, :, None], steps, axis=2).repeat(g, axis=0)  # (G, A_cav, steps, 4)
    world = from_frame(states[:, :, :steps, :3].double(), frame.double())  # (G, A_ctx, steps, 3)
    for row, idx in enumerate(chosen.tolist()):
        if idx < len(current):
            out[:, idx, :, :3] = world[:, row].numpy()
            out[:, idx, :, 3] = states[:, row, :steps, 3].double().numpy()
    return out
