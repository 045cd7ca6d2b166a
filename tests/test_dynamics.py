"""Dynamics: f(f⁻¹(log)) reproduces logged positions on real WOMD tracks and on generated ones."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import torch

from scorp_sumo.dynamics import ACCEL_LIMITS, MAX_YAW_RATE, ControlNormalizer, from_frame, inverse, rollout, to_frame

REAL = Path(__file__).resolve().parents[1].parent / "shared" / "womd" / "motion_data_one_scenario.tfrecord"


def test_real_womd_roundtrip_within_centimetres() -> None:
    if not REAL.is_file():
        pytest.skip(f"real WOMD record not found at {REAL}")
    from converters.womd import read_scenario
    from converters.womd.types import ObjectType

    tracks = read_scenario(REAL).tracks
    states = torch.tensor(np.stack([tracks.x, tracks.y, tracks.heading, np.hypot(tracks.vx, tracks.vy)], -1))
    valid = torch.tensor(tracks.valid)
    vehicle = torch.tensor(tracks.object_type == ObjectType.VEHICLE)
    errors = []
    for start in range(0, states.shape[1] - 80):  # every 8 s window
        seg, seg_valid = states[:, start:start + 81], valid[:, start:start + 81]
        controls, control_valid = inverse(seg, seg_valid)
        rolled = rollout(seg[:, 0], controls)
        path = (seg[:, 1:, :2] - seg[:, :-1, :2]).norm(dim=-1).sum(-1)
        keep = seg_valid.all(-1) & vehicle & (path > 2.0)  # fully valid moving vehicles
        assert control_valid[keep].all()
        errors.append((rolled[keep, :, :2] - seg[keep, 1:, :2]).norm(dim=-1).flatten())
    err = torch.cat(errors)
    assert err.numel() > 1000
    p99, worst = torch.quantile(err, 0.99).item(), err.max().item()
    print(f"WOMD f(f⁻¹(log)) over 8 s: {err.numel()} points, p99 {100 * p99:.2f} cm, max {100 * worst:.2f} cm")
    assert p99 < 0.03 and worst < 0.06


def test_generated_roundtrip_is_exact_for_moving_vehicles() -> None:
    g = torch.Generator().manual_seed(0)
    state = torch.cat([torch.randn(64, 2, generator=g) * 50, torch.rand(64, 1, generator=g) * 6 - 3,
                       torch.rand(64, 1, generator=g) * 10 + 3], dim=-1).double()
    controls = torch.stack([torch.randn(64, 80, generator=g) * 0.5, torch.randn(64, 80, generator=g) * 0.1], -1)
    log = torch.cat([state[:, None], rollout(state, controls.double())], dim=1)  # (64, 81, 4)
    recovered, valid = inverse(log, torch.ones(64, 81, dtype=torch.bool))
    assert valid.all()
    torch.testing.assert_close(recovered, controls.double(), atol=1e-6, rtol=0)
    positions = rollout(state, recovered)[..., :2]
    assert (positions - log[:, 1:, :2]).norm(dim=-1).max() < 1e-6


def test_reversing_stationary_and_gaps() -> None:
    # Reversing at 2 m/s along +x with heading 0; a parked car with position noise; a track with a gap.
    t = torch.arange(41, dtype=torch.float64) * 0.1
    rev = torch.stack([-2 * t, 0 * t, 0 * t, -2 + 0 * t], -1)
    noise = torch.randn(41, 2, generator=torch.Generator().manual_seed(1), dtype=torch.float64) * 0.01
    parked = torch.cat([noise, torch.tensor([[0.5, 0.0]], dtype=torch.float64).expand(41, 2)], -1)
    gap = torch.stack([5 * t, 0 * t, 0 * t, 5 + 0 * t], -1)
    log = torch.stack([rev, parked, gap])
    valid = torch.ones(3, 41, dtype=torch.bool)
    valid[2, 10:15] = False
    controls, control_valid = inverse(log, valid)
    assert control_valid[2, 9:15].logical_not().all() and control_valid[2, 15:].all()
    rolled = rollout(log[:2, 0], controls[:2])
    assert (rolled[0, :, :2] - rev[1:, :2]).norm(dim=-1).max() < 1e-9 and (rolled[0, :, 3] < 0).all()
    # The parked car keeps its logged heading (no yaw noise) and stays within the noise.
    assert controls[1, :, 1].abs().max() < 1e-9
    assert (rolled[1, :, :2] - parked[1:, :2]).norm(dim=-1).max() < 0.05
    # After the gap the tracked state restarts from the log.
    after = rollout(log[2, 15], controls[2, 15:])
    assert (after[:, :2] - gap[16:, :2]).norm(dim=-1).max() < 1e-9


def test_batch_shapes_frames_and_normalizer() -> None:
    state = torch.zeros(2, 3, 5, 4)
    assert rollout(state, torch.zeros(2, 3, 5, 7, 2)).shape == (2, 3, 5, 7, 4)
    controls, valid = inverse(torch.zeros(2, 3, 8, 3), torch.ones(2, 3, 8, dtype=torch.bool))
    assert controls.shape == (2, 3, 7, 2) and valid.shape == (2, 3, 7)
    pose, frame = torch.tensor([[3.0, 4.0, 1.0]]), torch.tensor([[1.0, -2.0, math.pi / 3]])
    torch.testing.assert_close(from_frame(to_frame(pose, frame), frame), pose)
    x = torch.randn(1000, 2) * torch.tensor([2.0, 0.3]) + torch.tensor([0.5, -0.1])
    norm = ControlNormalizer.fit(x, torch.ones(1000, dtype=torch.bool))
    torch.testing.assert_close(norm.denormalize(norm.normalize(x)), x)
    assert ControlNormalizer.from_dict(norm.to_dict()).std.allclose(norm.std)


def test_bounded_inverse_follows_a_one_step_lane_change_within_the_limits() -> None:
    # SUMO moves a vehicle to the next lane (3.2 m) within one step at 10 m/s; the exact inverse
    # needs a yaw rate of several rad/s for it, the bounded one steers over and settles on the new lane.
    t = torch.arange(81, dtype=torch.float64) * 0.1
    y = torch.where(t >= 2.0, 3.2, 0.0)
    log = torch.stack([10 * t, y, 0 * t, 10 + 0 * t], -1)[None]  # (1, 81, 4)
    valid = torch.ones(1, 81, dtype=torch.bool)
    exact, _ = inverse(log, valid)
    assert exact[..., 1].abs().max() > 5.0
    controls, control_valid = inverse(log, valid, accel_limits=ACCEL_LIMITS, max_yaw_rate=MAX_YAW_RATE)
    assert control_valid.all()
    assert controls[..., 0].min() >= ACCEL_LIMITS[0] and controls[..., 0].max() <= ACCEL_LIMITS[1]
    assert controls[..., 1].abs().max() <= MAX_YAW_RATE + 1e-9
    rolled = rollout(log[:, 0], controls)  # (1, 80, 4)
    lateral = (rolled[0, :, 1] - log[0, 1:, 1]).abs()
    assert lateral[:19].max() < 1e-9  # exact before the jump
    assert lateral[50:].max() < 0.3 and (rolled[0, 50:, 3] - 10).abs().max() < 1.0  # back on the lane by 7 s


def test_normalizer_scale_is_robust_to_a_few_extreme_controls() -> None:
    x = torch.randn(20_000, 2, generator=torch.Generator().manual_seed(0)) * torch.tensor([1.2, 0.1])
    valid = torch.ones(20_000, dtype=torch.bool)
    spiked = x.clone()
    spiked[:10, 0] = 500.0  # 0.05 % of steps from one-step position jumps
    clean, robust = ControlNormalizer.fit(x, valid), ControlNormalizer.fit(spiked, valid)
    assert spiked[:, 0].std() > 5 * x[:, 0].std()  # what a plain std would give
    torch.testing.assert_close(robust.std, clean.std, rtol=0.05, atol=0)
