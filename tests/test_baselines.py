"""Open-loop baselines: constant velocity and the nearest-neighbour lookup of training states."""

from __future__ import annotations

import torch

from scorp_sumo.dynamics import rollout
from scorp_sumo.planner import get_preset
from scorp_sumo.planner.baselines import NearestNeighbour, constant_velocity, state_features
from scorp_sumo.train import SyntheticSceneDataset

SMALL = get_preset("small")


def test_constant_velocity_is_the_rollout_of_zero_controls() -> None:
    ctx = SyntheticSceneDataset(SMALL, 3, 1, seed=1)[0]
    cv = constant_velocity(ctx, 40, 0.1)  # (B, A, 40, 2)
    zero = rollout(ctx.state, torch.zeros(ctx.agent_speed.shape + (40, 2)))[..., :2]
    torch.testing.assert_close(cv, zero, atol=1e-4, rtol=0)


def test_nearest_neighbour_copies_the_closest_training_future() -> None:
    train = [SyntheticSceneDataset(SMALL, 4, 3, seed=2)[i] for i in range(3)]
    nn = NearestNeighbour(train, 40)
    ctx = train[1]
    full = ctx.agent_valid & ctx.target_valid[:, :, :40].all(-1)  # (B, A)
    assert len(nn) == int(sum((c.agent_valid & c.target_valid[:, :, :40].all(-1)).sum() for c in train))
    # A training state finds itself (or a state with the same features and future): its own future, to fp.
    error = (nn.predict(ctx) - ctx.target_pose[:, :, :40, :2]).norm(dim=-1)[full]
    assert error.max() < 1e-3
    # Moved and turned as a whole, the scene gives the same features and the same futures, moved along.
    c, s = torch.cos(torch.tensor(0.7)), torch.sin(torch.tensor(0.7))
    moved = type(ctx)(**{**vars(ctx)})
    xy = ctx.agent_pose[..., :2]
    moved.agent_pose = torch.stack([c * xy[..., 0] - s * xy[..., 1] + 30, s * xy[..., 0] + c * xy[..., 1] - 5,
                                    ctx.agent_pose[..., 2] + 0.7], -1)
    mp = ctx.map_pose[..., :2]
    moved.map_pose = torch.stack([c * mp[..., 0] - s * mp[..., 1] + 30, s * mp[..., 0] + c * mp[..., 1] - 5,
                                  ctx.map_pose[..., 2] + 0.7], -1)
    tp = ctx.tl_pose[..., :2]
    moved.tl_pose = torch.stack([c * tp[..., 0] - s * tp[..., 1] + 30, s * tp[..., 0] + c * tp[..., 1] - 5,
                                 ctx.tl_pose[..., 2] + 0.7], -1)
    torch.testing.assert_close(torch.from_numpy(state_features(moved)), torch.from_numpy(state_features(ctx)),
                               atol=1e-3, rtol=0)
    pred, pred_moved = nn.predict(ctx), nn.predict(moved)
    back = torch.stack([c * pred[..., 0] - s * pred[..., 1] + 30, s * pred[..., 0] + c * pred[..., 1] - 5], -1)
    torch.testing.assert_close(pred_moved[full], back[full], atol=1e-2, rtol=0)
