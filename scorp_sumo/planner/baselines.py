"""Open-loop baselines for the planner: constant velocity and a nearest-neighbour lookup.

Both predict positions (B, A, T, 2) in the scene frame from a SceneContext, like the planner.

`NearestNeighbour` copies the future of the closest training state. Training and evaluation scenes
come from different networks, so "closest" cannot be a world position: a state is described in its
own frame by what decides its next seconds in the scene the planner sees (`state_features`): its
speed, the gap to and speed of the agent ahead in its lane, the distance to and state of the light
ahead, and where the lane goes (the lateral offset of the aligned lane points nearest to 10, 20 and
30 m ahead). Features are standardised by the training set; the neighbour's future, in its own
frame, is placed at the queried agent.
"""

from __future__ import annotations

import numpy as np
import torch

from scorp_sumo.dynamics import from_frame, to_frame
from scorp_sumo.scene import SceneContext
from scorp_sumo.scene_arrays import MAP_TYPES, TL_STATES

_LANES = [MAP_TYPES.index(t) for t in MAP_TYPES if t.startswith("lane")]
_RED = TL_STATES.index("red")
_AHEAD_M = (10.0, 20.0, 30.0)
_FAR_M = 60.0  # gaps and distances are capped here (nothing ahead)


def constant_velocity(ctx: SceneContext, steps: int, dt: float) -> torch.Tensor:
    """(B, A, T, 2): every agent keeps its speed and heading."""
    t = torch.arange(1, steps + 1, dtype=ctx.agent_pose.dtype) * dt  # (T,)
    pose, v = ctx.agent_pose, ctx.agent_speed  # (B, A, 3), (B, A)
    direction = torch.stack([torch.cos(pose[..., 2]), torch.sin(pose[..., 2])], -1)  # (B, A, 2)
    return pose[..., None, :2] + (v[..., None] * t)[..., None] * direction[..., None, :]  # (B, A, T, 2)


def state_features(ctx: SceneContext) -> np.ndarray:
    """(B, A, 8) per agent, in its own frame: speed, gap and relative speed to the agent ahead, distance to
    the light ahead and whether it is red, lateral offset of the lane 10/20/30 m ahead."""
    pose = ctx.agent_pose.double()  # (B, A, 3)
    b, a = ctx.agent_valid.shape
    out = np.zeros((b, a, 8))
    out[..., 0] = ctx.agent_speed.numpy()
    # Agents ahead within half a lane width either side.
    rel = to_frame(pose[:, None, :, :], pose[:, :, None, :]).numpy()  # (B, A, A, 3): j in the frame of i
    heading_j = np.stack([np.cos(rel[..., 2]), np.sin(rel[..., 2])], -1)
    ahead = ctx.agent_valid.numpy()[:, None, :] & (rel[..., 0] > 0) & (np.abs(rel[..., 1]) < 2.0)
    ahead &= ~np.eye(a, dtype=bool)[None]
    gap = np.where(ahead, rel[..., 0], _FAR_M).min(-1)  # (B, A)
    lead = np.where(ahead, rel[..., 0], np.inf).argmin(-1)  # (B, A)
    along = ctx.agent_speed.numpy()[:, None, :] * heading_j[..., 0]  # (B, A, A): j's speed along i's heading
    lead_speed = np.take_along_axis(along, lead[..., None], -1)[..., 0]
    out[..., 1] = np.minimum(gap, _FAR_M)
    out[..., 2] = np.where(gap < _FAR_M, lead_speed - out[..., 0], 0.0)
    # The light ahead: a stop point within 3 m laterally, heading within 60 degrees.
    tl = to_frame(ctx.tl_pose.double()[:, None], pose[:, :, None]).numpy()  # (B, A, T, 3)
    facing = ctx.tl_valid.numpy()[:, None] & (tl[..., 0] > 0) & (np.abs(tl[..., 1]) < 3.0) & (np.cos(tl[..., 2]) > 0.5)
    dist = np.where(facing, tl[..., 0], _FAR_M)
    near = dist.argmin(-1)
    out[..., 3] = np.minimum(dist.min(-1), _FAR_M)
    red = np.take_along_axis(ctx.tl_state.numpy()[:, None].repeat(a, 1), near[..., None], -1)[..., 0] == _RED
    out[..., 4] = (red & (out[..., 3] < _FAR_M)).astype(float)
    # Lane points ahead, aligned with the agent.
    pts, mp = ctx.map_points.double(), ctx.map_pose.double()  # (B, M, W, 2), (B, M, 3)
    c, s = torch.cos(mp[..., 2])[..., None], torch.sin(mp[..., 2])[..., None]
    world = torch.stack([mp[..., None, 0] + c * pts[..., 0] - s * pts[..., 1],
                         mp[..., None, 1] + s * pts[..., 0] + c * pts[..., 1]], -1)  # (B, M, W, 2) scene frame
    step = torch.diff(world, dim=2, append=world[:, :, -1:] + (world[:, :, -1:] - world[:, :, -2:-1]))
    head = torch.atan2(step[..., 1], step[..., 0])  # (B, M, W)
    lane = ctx.map_valid & torch.isin(ctx.map_type, torch.tensor(_LANES))[..., None]  # (B, M, W)
    flat = torch.cat([world, head[..., None]], -1).flatten(1, 2)  # (B, M*W, 3)
    local = to_frame(flat[:, None], pose[:, :, None]).numpy()  # (B, A, M*W, 3)
    ok = lane.flatten(1).numpy()[:, None] & (np.cos(local[..., 2]) > 0.5)
    for i, d in enumerate(_AHEAD_M):
        score = np.where(ok, np.hypot(local[..., 0] - d, local[..., 1]), np.inf)
        best = score.argmin(-1)
        y = np.take_along_axis(local[..., 1], best[..., None], -1)[..., 0]
        out[..., 5 + i] = np.where(np.isfinite(score.min(-1)), y, 0.0)
    return out


class NearestNeighbour:
    """Copy the future of the closest training state (see module doc)."""

    def __init__(self, contexts: list[SceneContext], steps: int) -> None:
        feats, futures = [], []
        for ctx in contexts:
            full = (ctx.agent_valid & ctx.target_valid[:, :, :steps].all(-1)).numpy()  # (B, A)
            fut = to_frame(ctx.target_pose[:, :, :steps].double(), ctx.agent_pose.double()[:, :, None])
            feats.append(state_features(ctx)[full])
            futures.append(fut[..., :2].numpy()[full])
        self.features = np.concatenate(feats)  # (N, 8)
        self.futures = np.concatenate(futures)  # (N, T, 2) in each state's own frame
        if len(self.features) == 0:
            raise ValueError("NearestNeighbour: no training state with a complete future")
        self.mean, self.scale = self.features.mean(0), self.features.std(0) + 1e-6
        self._table = (self.features - self.mean) / self.scale  # (N, 8) standardised
        self._table_sq = (self._table**2).sum(-1)  # (N,)
        self.steps = steps

    def __len__(self) -> int:
        return len(self.features)

    def predict(self, ctx: SceneContext) -> torch.Tensor:
        """(B, A, T, 2) in the scene frame."""
        q = (state_features(ctx) - self.mean) / self.scale  # (B, A, 8)
        d2 = (q**2).sum(-1)[..., None] - 2 * q @ self._table.T + self._table_sq  # (B, A, N)
        future = torch.from_numpy(self.futures[d2.argmin(-1)])  # (B, A, T, 2)
        pose = torch.cat([future, torch.zeros_like(future[..., :1])], -1)
        return from_frame(pose, ctx.agent_pose.double()[:, :, None])[..., :2].to(ctx.agent_pose.dtype)


__all__ = ["NearestNeighbour", "constant_velocity", "state_features"]
