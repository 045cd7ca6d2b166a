"""Unicycle dynamics f and its inverse f⁻¹ over control chunks, on any batch shape.

State (x, y, heading, speed), controls (acceleration m/s², yaw rate rad/s), step dt = 0.1 s. The
discretisation is semi-implicit Euler: speed and heading are updated first and the position moves
with the *new* ones::

    v' = v + a dt,   ψ' = ψ + ω dt,   p' = p + v' (cos ψ', sin ψ') dt

so one displacement determines (v', ψ') exactly, and `inverse` can recover controls whose rollout
passes through the logged positions (as in Waymax's invertible model). Where a vehicle barely moves
its heading from displacement is noise: there the logged heading is kept and the speed is the
displacement projected on it. The inverse tracks the rolled-out state, so that small error is
corrected at the next step instead of accumulating.
"""

from __future__ import annotations

import math

import torch
from torch import nn

DT = 0.1
# Physical control limits (m/s², rad/s) for imitation targets: hard braking to SUMO's emergency
# deceleration, strong acceleration, a tight turn. Logged steps beyond them (a lane change that SUMO
# makes in one step, a position glitch) are followed as closely as the limits allow instead.
ACCEL_LIMITS = (-9.0, 6.0)
MAX_YAW_RATE = 1.2


def wrap_angle(angle: torch.Tensor) -> torch.Tensor:
    """Angles into [-π, π)."""
    return torch.remainder(angle + math.pi, 2 * math.pi) - math.pi


def rollout(state: torch.Tensor, controls: torch.Tensor, dt: float = DT) -> torch.Tensor:
    """States after each control step: state (..., 4), controls (..., T, 2) -> (..., T, 4)."""
    heading = state[..., None, 2] + torch.cumsum(controls[..., 1], dim=-1) * dt  # (..., T)
    speed = state[..., None, 3] + torch.cumsum(controls[..., 0], dim=-1) * dt  # (..., T)
    x = state[..., None, 0] + torch.cumsum(speed * torch.cos(heading), dim=-1) * dt  # (..., T)
    y = state[..., None, 1] + torch.cumsum(speed * torch.sin(heading), dim=-1) * dt  # (..., T)
    return torch.stack([x, y, wrap_angle(heading), speed], dim=-1)  # (..., T, 4)


def inverse(states: torch.Tensor, valid: torch.Tensor, dt: float = DT, min_speed: float = 0.5,
            accel_limits: tuple[float, float] = (-math.inf, math.inf),
            max_yaw_rate: float = math.inf) -> tuple[torch.Tensor, torch.Tensor]:
    """Controls that reproduce logged positions: states (..., T+1, 3 or 4), valid (..., T+1).

    The last dimension is (x, y, heading[, speed]); without a logged speed the initial speed is
    taken from the first displacement. Returns controls (..., T, 2) and their validity (..., T):
    a control is valid where both of its end states are; after a gap the tracked state restarts
    from the log. Below ``min_speed`` the heading from displacement is not trusted (see module doc).
    Controls are clamped to ``accel_limits`` and ±``max_yaw_rate`` (unbounded by default: exact
    inverse). Where the exact control is beyond them, and while the tracked state is then off the log
    by more than 5 cm, it pursues the logged position 1 s ahead at the logged speed (pure pursuit,
    stable where aiming at the next step would oscillate): a one-step lane change becomes a lane
    change within the limits.
    """
    pos, head = states[..., :2], states[..., 2]  # (..., T+1, 2), (..., T+1)
    steps = states.shape[-2] - 1
    if states.shape[-1] >= 4:
        speed0 = states[..., 3]  # (..., T+1)
    else:  # from the displacement that follows each state, signed by the logged heading
        d = torch.cat([pos[..., 1:, :] - pos[..., :-1, :], torch.zeros_like(pos[..., :1, :])], dim=-2)
        speed0 = (d[..., 0] * torch.cos(head) + d[..., 1] * torch.sin(head)) / dt
    pair_valid = valid[..., :-1] & valid[..., 1:]  # (..., T)
    bounded = max(-accel_limits[0], accel_limits[1], max_yaw_rate) < math.inf
    lookahead, off_log = 10, 0.05  # steps, m
    cur_p, cur_h, cur_v = pos[..., 0, :], head[..., 0], speed0[..., 0]
    controls = []
    for t in range(steps):
        if t > 0:  # restart the tracked state at the first valid step after a gap
            restart = valid[..., t] & ~valid[..., t - 1]
            cur_p = torch.where(restart[..., None], pos[..., t, :], cur_p)
            cur_h = torch.where(restart, head[..., t], cur_h)
            cur_v = torch.where(restart, speed0[..., t], cur_v)
        d = pos[..., t + 1, :] - cur_p  # (..., 2)
        ref = head[..., t + 1]
        dist = torch.linalg.vector_norm(d, dim=-1)
        along = torch.atan2(d[..., 1], d[..., 0])
        forward = torch.cos(along - ref) >= 0  # reversing: heading opposite the displacement
        moving = dist >= min_speed * dt
        new_h = torch.where(moving, torch.where(forward, along, along + math.pi), ref)
        new_v = torch.where(moving, torch.where(forward, dist, -dist),
                            d[..., 0] * torch.cos(ref) + d[..., 1] * torch.sin(ref)) / dt
        if bounded:  # beyond the limits, or off the log after such a step: pure pursuit of the log 1 s ahead
            j = min(t + lookahead, steps)
            aim = torch.where(valid[..., j, None], pos[..., j, :], pos[..., t + 1, :]) - cur_p  # (..., 2)
            back = speed0[..., t + 1] < 0
            accel, yaw_rate = (new_v - cur_v) / dt, wrap_angle(new_h - cur_h) / dt
            beyond = (accel < accel_limits[0]) | (accel > accel_limits[1]) | (yaw_rate.abs() > max_yaw_rate)
            pursue = moving & (beyond | (torch.linalg.vector_norm(pos[..., t, :] - cur_p, dim=-1) > off_log))
            new_h = torch.where(pursue, torch.atan2(aim[..., 1], aim[..., 0]) + back * math.pi, new_h)
            new_v = torch.where(pursue, speed0[..., t + 1], new_v)
        ok = pair_valid[..., t]
        accel = torch.where(ok, ((new_v - cur_v) / dt).clamp(*accel_limits), 0.0)
        yaw_rate = torch.where(ok, (wrap_angle(new_h - cur_h) / dt).clamp(-max_yaw_rate, max_yaw_rate), 0.0)
        controls.append(torch.stack([accel, yaw_rate], dim=-1))
        # Advance exactly as `rollout` does (same arithmetic), so positions are reproduced.
        cur_h = cur_h + yaw_rate * dt
        cur_v = cur_v + accel * dt
        cur_p = cur_p + torch.stack([torch.cos(cur_h), torch.sin(cur_h)], dim=-1) * cur_v[..., None] * dt
    if not controls:
        return states.new_zeros(states.shape[:-2] + (0, 2)), pair_valid
    return torch.stack(controls, dim=-2), pair_valid  # (..., T, 2), (..., T)


def to_frame(pose: torch.Tensor, frame: torch.Tensor) -> torch.Tensor:
    """Poses (..., 3) given in the parent frame, expressed in ``frame`` (..., 3) of that parent."""
    c, s = torch.cos(frame[..., 2]), torch.sin(frame[..., 2])
    dx, dy = pose[..., 0] - frame[..., 0], pose[..., 1] - frame[..., 1]
    return torch.stack([c * dx + s * dy, -s * dx + c * dy, wrap_angle(pose[..., 2] - frame[..., 2])], dim=-1)


def from_frame(pose: torch.Tensor, frame: torch.Tensor) -> torch.Tensor:
    """Poses (..., 3) given in ``frame``, expressed in the frame's parent; inverse of `to_frame`."""
    c, s = torch.cos(frame[..., 2]), torch.sin(frame[..., 2])
    x = frame[..., 0] + c * pose[..., 0] - s * pose[..., 1]
    y = frame[..., 1] + s * pose[..., 0] + c * pose[..., 1]
    return torch.stack([x, y, wrap_angle(pose[..., 2] + frame[..., 2])], dim=-1)


class ControlNormalizer(nn.Module):
    """Per-dimension mean/std of the controls; the diffusion works on normalised controls.

    The buffers are not persistent: checkpoints store them separately as plain tensors.
    """

    def __init__(self, mean: torch.Tensor | None = None, std: torch.Tensor | None = None) -> None:
        super().__init__()
        self.register_buffer("mean", torch.zeros(2) if mean is None else mean.detach().float().clone(),
                             persistent=False)
        self.register_buffer("std", torch.ones(2) if std is None else std.detach().float().clone(),
                             persistent=False)

    @classmethod
    def fit(cls, controls: torch.Tensor, valid: torch.Tensor, min_std: float = 1e-3,
            tail: float = 1e-3) -> ControlNormalizer:
        """From controls (..., 2) and their validity (...): mean and std of the values winsorised at
        the ``tail`` and 1 - ``tail`` quantiles per dimension, so that a few extreme steps do not set the
        scale of the noise for all others."""
        values = controls[valid].double()  # (n, 2)
        if values.shape[0] < 2:
            raise ValueError("ControlNormalizer.fit: fewer than two valid controls")
        lo, hi = torch.quantile(values, tail, dim=0), torch.quantile(values, 1 - tail, dim=0)  # (2,), (2,)
        values = torch.minimum(torch.maximum(values, lo), hi)
        return cls(values.mean(0), values.std(0).clamp_min(min_std))

    def normalize(self, controls: torch.Tensor) -> torch.Tensor:
        return (controls - self.mean) / self.std

    def denormalize(self, normalized: torch.Tensor) -> torch.Tensor:
        return normalized * self.std + self.mean

    def to_dict(self) -> dict[str, torch.Tensor]:
        return {"mean": self.mean.detach().cpu().clone(), "std": self.std.detach().cpu().clone()}

    @classmethod
    def from_dict(cls, values: dict[str, torch.Tensor]) -> ControlNormalizer:
        return cls(values["mean"], values["std"])
