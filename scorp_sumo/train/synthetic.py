"""Synthetic scenes with a known expert: vehicles that follow curved multi-lane roads.

Stands in for the real datasets (scenario bundles, the co-simulation's context builder) so that the
pre-training loop can be run and shown to learn. Each batch index maps to a fixed random seed, so
the dataset is map-style and reproducible (which exact resume relies on).
"""

from __future__ import annotations

import math

import numpy as np
import torch

from scorp_sumo.planner.presets import PlannerConfig
from scorp_sumo.scene import SceneContext
from scorp_sumo.scene_arrays import MAP_TYPES, TL_STATES

LANE_WIDTH = 3.5
ROAD_LENGTH = 320.0  # enough for 15 m/s over 8 s from 110 m in
SPACING = 0.5  # dense centreline resolution (m)
POINT_SPACING = 1.0  # polyline point spacing (m)
LAT_ACC = 2.0  # m/s² the synthetic drivers accept in bends
PREVIEW = 15.0  # m of road a driver looks ahead for bends


def _wrap(a: np.ndarray) -> np.ndarray:
    return (a + math.pi) % (2 * math.pi) - math.pi


def _road(rng: np.random.Generator, origin: np.ndarray, heading: float) -> np.ndarray:
    """Dense centreline (P, 3) x, y, heading: straight, then a constant-curvature bend (or none)."""
    s = np.arange(0.0, ROAD_LENGTH, SPACING)
    kappa = 0.0 if rng.random() < 0.3 else rng.uniform(1 / 120, 1 / 25) * rng.choice([-1, 1])
    bend_start = rng.uniform(40.0, 120.0)
    curvature = np.where(s > bend_start, kappa, 0.0)
    # Bends end after at most 90 degrees, so roads do not spiral.
    turned = np.minimum(np.cumsum(np.abs(curvature)) * SPACING, math.pi / 2)
    psi = heading + np.sign(kappa) * turned
    x = origin[0] + np.concatenate([[0.0], np.cumsum(np.cos(psi[:-1])) * SPACING])
    y = origin[1] + np.concatenate([[0.0], np.cumsum(np.sin(psi[:-1])) * SPACING])
    return np.stack([x, y, psi], axis=-1)


def _offset(line: np.ndarray, d: float) -> np.ndarray:
    """A parallel line at lateral offset d (left positive), re-parametrised by its own arclength."""
    psi = line[:, 2]
    pts = line[:, :2] + d * np.stack([-np.sin(psi), np.cos(psi)], axis=-1)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=-1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    grid = np.arange(0.0, s[-1], SPACING)
    x, y = np.interp(grid, s, pts[:, 0]), np.interp(grid, s, pts[:, 1])
    head = np.unwrap(np.arctan2(np.gradient(y), np.gradient(x)))
    return np.stack([x, y, head], axis=-1)


def _at(line: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Poses (len(s), 3) at arclengths s along a line sampled every SPACING metres."""
    grid = np.arange(len(line)) * SPACING
    return np.stack([np.interp(s, grid, line[:, 0]), np.interp(s, grid, line[:, 1]),
                     np.interp(s, grid, line[:, 2])], axis=-1)


def _drive(lane: np.ndarray, s0: float, v0: float, steps: int, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Arclengths and speeds (steps+1,) of a driver who keeps its speed on straights and slows for
    bends ahead (lateral acceleration <= LAT_ACC): the expert depends on the map, not on hidden intent."""
    kappa = np.abs(np.gradient(lane[:, 2])) / SPACING
    s, v = [s0], [v0]
    for _ in range(steps):
        ahead = kappa[min(int((s[-1] + PREVIEW) / SPACING), len(kappa) - 1)]
        target = min(v0, math.sqrt(LAT_ACC / max(ahead, 1e-6)))
        speed = max(v[-1] + float(np.clip(target - v[-1], -2.0 * dt, 1.0 * dt)), 0.0)
        s.append(s[-1] + (v[-1] + speed) / 2 * dt)
        v.append(speed)
    return np.array(s), np.array(v)


def make_scene(rng: np.random.Generator, cfg: PlannerConfig) -> dict[str, np.ndarray]:
    """One scene in the SceneContext layout (unbatched numpy arrays, world frame still to apply)."""
    a_max, m_max, w, l_max, h = cfg.num_agents, cfg.num_polylines, cfg.num_points, cfg.num_lights, cfg.plan_steps
    lanes, lines = [], []  # lanes: (dense line); lines: (dense line, map type index)
    for r in range(1 if rng.random() < 0.5 else 2):
        origin = np.zeros(2) if r == 0 else rng.uniform(-40, 40, size=2)
        centre = _road(rng, origin - 100.0 * np.array([1.0, 0.0]), rng.uniform(-0.3, 0.3) if r == 0
                       else rng.uniform(-math.pi, math.pi))
        n_lanes = int(rng.integers(1, 4))
        offsets = (np.arange(n_lanes) - (n_lanes - 1) / 2) * LANE_WIDTH
        for d in offsets:
            lane = _offset(centre, d)
            lanes.append(lane)
            lines.append((lane, MAP_TYPES.index("lane_vehicle")))
        edge = n_lanes * LANE_WIDTH / 2 + 0.5
        lines += [(_offset(centre, -edge), MAP_TYPES.index("road_edge")),
                  (_offset(centre, edge), MAP_TYPES.index("road_edge"))]

    n_agents = int(rng.integers(2, a_max + 1))
    poses, speeds, sizes = [], [], []
    for i in range(n_agents):
        lane = lanes[0 if i == 0 else int(rng.integers(len(lanes)))]
        s0 = rng.uniform(95.0, 105.0) if i == 0 else rng.uniform(60.0, 140.0)
        v0 = 0.0 if rng.random() < 0.1 else rng.uniform(2.0, 15.0)
        s, v = _drive(lane, s0, v0, h, cfg.dt)
        poses.append(_at(lane, s))  # (H+1, 3)
        speeds.append(v)
        sizes.append([rng.uniform(4.0, 5.5), rng.uniform(1.8, 2.2)])
    poses_a = np.stack(poses)  # (n, H+1, 3)

    polylines = []
    step = int(POINT_SPACING / SPACING)
    for line, kind in lines:
        pts = line[::step]
        for start in range(0, len(pts) - 1, w - 1):
            chunk = pts[start:start + w]
            if len(chunk) >= 2:
                polylines.append((chunk, kind))
    ego = poses_a[0, 0, :2]
    polylines.sort(key=lambda p: float(np.min(np.linalg.norm(p[0][:, :2] - ego, axis=-1))))
    polylines = polylines[:m_max]

    n_lights = int(rng.integers(0, l_max + 1))  # lights are scene tokens only: drivers ignore them
    lights = [_at(lanes[int(rng.integers(len(lanes)))], np.array([rng.uniform(100.0, 200.0)]))[0]
              for _ in range(n_lights)]

    out = {
        "agent_pose": np.zeros((a_max, 3)), "agent_speed": np.zeros(a_max), "agent_size": np.zeros((a_max, 2)),
        "agent_type": np.zeros(a_max, np.int64), "agent_valid": np.zeros(a_max, bool),
        "agent_controlled": np.zeros(a_max, bool), "map_points": np.zeros((m_max, w, 2)),
        "map_pose": np.zeros((m_max, 3)), "map_type": np.zeros(m_max, np.int64),
        "map_valid": np.zeros((m_max, w), bool),
        "tl_pose": np.zeros((l_max, 3)), "tl_state": np.zeros(l_max, np.int64), "tl_valid": np.zeros(l_max, bool),
        "target_pose": np.zeros((a_max, h, 3)), "target_speed": np.zeros((a_max, h)),
        "target_valid": np.zeros((a_max, h), bool),
    }
    out["agent_pose"][:n_agents] = poses_a[:, 0]
    out["agent_speed"][:n_agents] = [v[0] for v in speeds]
    out["agent_size"][:n_agents] = sizes
    out["agent_valid"][:n_agents] = True
    out["agent_controlled"][: int(rng.integers(1, min(4, n_agents) + 1))] = True
    out["target_pose"][:n_agents] = poses_a[:, 1:]
    out["target_speed"][:n_agents] = np.stack(speeds)[:, 1:]
    out["target_valid"][:n_agents] = True
    for i in range(n_agents):  # some tracks end early (left the sensor range)
        if rng.random() < 0.1:
            out["target_valid"][i, int(rng.integers(1, h)):] = False
    for j, (chunk, kind) in enumerate(polylines):
        seg = chunk[1, :2] - chunk[0, :2]
        out["map_pose"][j] = [chunk[0, 0], chunk[0, 1], math.atan2(seg[1], seg[0])]
        out["map_points"][j, : len(chunk)] = chunk[:, :2]  # world for now; made local below
        out["map_valid"][j, : len(chunk)] = True
        out["map_type"][j] = kind
    for j, pose in enumerate(lights):
        out["tl_pose"][j] = pose
        out["tl_state"][j] = int(rng.integers(len(TL_STATES)))
        out["tl_valid"][j] = True
    return out


def _to_frame(pose: np.ndarray, frame: np.ndarray) -> np.ndarray:
    c, s = math.cos(frame[2]), math.sin(frame[2])
    dx, dy = pose[..., 0] - frame[0], pose[..., 1] - frame[1]
    return np.stack([c * dx + s * dy, -s * dx + c * dy, _wrap(pose[..., 2] - frame[2])], axis=-1)


def to_context(scenes: list[dict[str, np.ndarray]]) -> SceneContext:
    """Batch world-frame scenes into a SceneContext in each scene's frame (the first agent, now)."""
    batch: dict[str, list[np.ndarray]] = {}
    for scene in scenes:
        frame = scene["agent_pose"][0].copy()
        sc = dict(scene)
        sc["frame"] = frame
        for key in ("agent_pose", "map_pose", "tl_pose", "target_pose"):
            sc[key] = _to_frame(scene[key], frame)
        # Polyline points into the polyline's own frame (world -> local via its world pose).
        mp = scene["map_pose"]
        c, s = np.cos(mp[:, 2])[:, None], np.sin(mp[:, 2])[:, None]
        dx, dy = scene["map_points"][..., 0] - mp[:, None, 0], scene["map_points"][..., 1] - mp[:, None, 1]
        sc["map_points"] = np.where(scene["map_valid"][..., None], np.stack([c * dx + s * dy, -s * dx + c * dy], -1), 0)
        for key, valid in (("agent_pose", "agent_valid"), ("map_pose", None), ("tl_pose", "tl_valid")):
            mask = scene["map_valid"].any(-1) if valid is None else scene[valid]
            sc[key] = np.where(mask[:, None], sc[key], 0.0)
        for key, value in sc.items():
            batch.setdefault(key, []).append(value)
    tensors = {}
    for key, values in batch.items():
        arr = np.stack(values)
        tensors[key] = torch.from_numpy(arr) if arr.dtype in (np.bool_, np.int64) else torch.from_numpy(
            arr.astype(np.float32))
    return SceneContext(**tensors)


class SyntheticSceneDataset(torch.utils.data.Dataset):
    """``length`` batches of ``batch_size`` synthetic scenes; item i is always the same batch."""

    def __init__(self, config: PlannerConfig, batch_size: int, length: int = 10_000, seed: int = 0) -> None:
        self.config, self.batch_size, self.length, self.seed = config, batch_size, length, seed

    def __len__(self) -> int:
        return self.length

    def __getitem__(self, index: int) -> SceneContext:
        if not 0 <= index < self.length:
            raise IndexError(index)
        rng = np.random.default_rng([self.seed, index])
        return to_context([make_scene(rng, self.config) for _ in range(self.batch_size)])
