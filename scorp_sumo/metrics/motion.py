"""Motion terms over state arrays: progress along a route, kinematic feasibility, constant-velocity prediction.

States are (..., T, 4) arrays [x, y, heading, speed] (box centre, radians CCW from +x, m/s signed along
the heading) at a fixed step ``dt``. Every function works on numpy arrays and torch tensors alike.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import shapely
import torch

from scorp_sumo.metrics.geometry import Array, namespace


@dataclass(frozen=True)
class KinematicsConfig:
    """Limits beyond which a step between two consecutive states is kinematically infeasible."""

    dt: float = field(default=0.1, metadata={"help": "seconds between consecutive states"})
    max_accel: float = field(default=6.0, metadata={"help": "largest feasible |acceleration| (m/s^2)"})
    max_curvature: float = field(default=0.3, metadata={"help": "largest feasible |curvature| (1/m)"})
    min_speed_curvature: float = field(
        default=1.0, metadata={"help": "below this mean speed (m/s) curvature is not checked: heading is ill-posed"})

    def __post_init__(self) -> None:
        for name in ("dt", "max_accel", "max_curvature"):
            if not getattr(self, name) > 0:
                raise ValueError(f"KinematicsConfig.{name} must be > 0, got {getattr(self, name)}")
        if not self.min_speed_curvature >= 0:
            raise ValueError(f"KinematicsConfig.min_speed_curvature must be >= 0, got {self.min_speed_curvature}")


def wrap_angle(a: Array) -> Array:
    """Angles (...) → (-pi, pi]."""
    xp = namespace(a)
    return math.pi - xp.remainder(math.pi - a, 2 * math.pi)


def kinematics(states: Array, dt: float) -> tuple[Array, Array, Array]:
    """(..., T, 4) states → acceleration, curvature, mean speed of each step t → t+1, each (..., T-1).

    acceleration = (v[t+1] - v[t]) / dt; curvature = wrap(h[t+1] - h[t]) / (|v̄| dt) with v̄ the mean of
    the two speeds (the inverse of a kinematic bicycle step); 0 where v̄ = 0.
    """
    xp = namespace(states)
    v, h = states[..., 3], states[..., 2]
    accel = (v[..., 1:] - v[..., :-1]) / dt
    mean_speed = 0.5 * xp.abs(v[..., 1:] + v[..., :-1])
    turn = wrap_angle(h[..., 1:] - h[..., :-1])
    curvature = xp.where(mean_speed > 0, turn / xp.clip(mean_speed * dt, 1e-12, None), 0.0 * turn)
    return accel, curvature, mean_speed


def infeasible_steps(states: Array, valid: Array, config: KinematicsConfig) -> Array:
    """(..., T, 4) states, (..., T) validity → (..., T-1) bool: step t → t+1 (both valid) breaks a limit.

    Curvature counts only where the mean speed is at least ``config.min_speed_curvature``.
    """
    xp = namespace(states)
    accel, curvature, mean_speed = kinematics(states, config.dt)
    bad = (xp.abs(accel) > config.max_accel) | (
        (xp.abs(curvature) > config.max_curvature) & (mean_speed >= config.min_speed_curvature))
    return bad & valid[..., 1:] & valid[..., :-1]


def constant_velocity(states: Array, steps: int, dt: float) -> Array:
    """(..., 4) current states → (..., steps + 1, 4): straight on at constant speed; index 0 is the input."""
    xp = namespace(states)
    k = xp.arange(steps + 1, dtype=states.dtype)
    if xp is torch:
        k = k.to(states.device)
    dist = states[..., 3:4] * dt * k  # (..., steps + 1)
    x = states[..., 0:1] + dist * xp.cos(states[..., 2:3])
    y = states[..., 1:2] + dist * xp.sin(states[..., 2:3])
    return xp.stack([x, y, 0.0 * dist + states[..., 2:3], 0.0 * dist + states[..., 3:4]], axis=-1)


@dataclass(frozen=True)
class Routes:
    """One route centreline per agent, as padded segments for vectorised arc-length projection."""

    start: np.ndarray  # (A, K, 2) segment start points
    direction: np.ndarray  # (A, K, 2) unit directions
    length: np.ndarray  # (A, K) metres; 0 for padding
    s_start: np.ndarray  # (A, K) arc length at each segment start
    valid: np.ndarray  # (A, K) bool: real segment, not padding
    total: np.ndarray  # (A,) route lengths

    @classmethod
    def from_polylines(cls, polylines: list[np.ndarray], simplify: float = 0.01) -> Routes:
        """One (P_a, 2+) centreline per agent (P_a >= 2 distinct points), e.g. the lane shapes of its SUMO route
        chained. Lines are simplified (Douglas-Peucker, ``simplify`` metres; 0 keeps every point) because
        SUMO lane shapes from WOMD have a point every ~0.5 m and the projection cost grows with the points."""
        lines = []
        for a, line in enumerate(polylines):
            xy = np.asarray(line, np.float64)[:, :2]
            xy = xy[np.r_[True, np.any(np.diff(xy, axis=0) != 0, axis=1)]]  # drop repeated points
            if len(xy) < 2:
                raise ValueError(f"Routes: polyline {a} has fewer than 2 distinct points")
            if simplify > 0:
                simplified = shapely.simplify(shapely.LineString(xy), simplify, preserve_topology=False)
                xy = shapely.get_coordinates(simplified)
            lines.append(xy)
        k = max(len(xy) for xy in lines) - 1
        n = len(lines)
        start, direction = np.zeros((n, k, 2)), np.zeros((n, k, 2))
        length, s_start, valid = np.zeros((n, k)), np.zeros((n, k)), np.zeros((n, k), bool)
        for a, xy in enumerate(lines):
            d = np.diff(xy, axis=0)
            seg = np.hypot(d[:, 0], d[:, 1])
            m = len(seg)
            start[a, :m], direction[a, :m], length[a, :m] = xy[:-1], d / seg[:, None], seg
            s_start[a, :m], valid[a, :m] = np.r_[0.0, np.cumsum(seg)[:-1]], True
        return cls(start, direction, length, s_start, valid, length.sum(axis=1))

    def project(self, xy: Array) -> Array:
        """(..., A, T, 2) points → (..., A, T) arc length of the nearest point of each agent's route.

        Points beyond the ends project onto them (0 or the route length); ties go to the earlier segment.
        """
        xp = namespace(xy)
        seg = {k: getattr(self, k) for k in ("start", "direction", "length", "s_start", "valid")}
        if xp is torch:
            seg = {k: torch.as_tensor(v, device=xy.device) for k, v in seg.items()}
            seg = {k: v if v.dtype == torch.bool else v.to(xy.dtype) for k, v in seg.items()}
        # Exact pruning per agent and step: with c, r the centre and half-diagonal of the points' bounding box
        # over the leading dims, the nearest segment of every point is within d(c) + r, so segments whose own
        # bounding box is farther than that from the points' box cannot be the nearest.
        lead = xy.reshape((-1, *xy.shape[-3:])) if xy.ndim > 3 else xy[None]
        lo, hi = xp.amin(lead, axis=0), xp.amax(lead, axis=0)  # (A, T, 2)
        centre = 0.5 * (lo + hi)
        reach = 0.5 * xp.hypot(hi[..., 0] - lo[..., 0], hi[..., 1] - lo[..., 1])  # (A, T)
        a, u = seg["start"][:, None], seg["direction"][:, None]  # (A, 1, K, 2)
        _, d2 = _nearest_on_segments(centre, a, u, seg["length"][:, None], seg["valid"][:, None])  # (A, T, K)
        bound = xp.sqrt(xp.amin(d2, axis=-1)) + reach + 1e-9  # (A, T)
        end = a + u * seg["length"][:, None, :, None]
        gap_lo = xp.maximum(xp.minimum(a, end) - hi[:, :, None], 0.0 * a)  # (A, T, K, 2): box-to-box gaps
        gap_hi = xp.maximum(lo[:, :, None] - xp.maximum(a, end), 0.0 * a)
        gap = xp.maximum(gap_lo, gap_hi)
        keep = seg["valid"][:, None] & (xp.hypot(gap[..., 0], gap[..., 1]) <= bound[..., None])  # (A, T, K)
        width = int(keep.sum(axis=-1).max())
        order = xp.argsort(~keep, axis=-1, stable=True)[..., :width]  # kept segments first, in route order
        take = torch.take_along_dim if xp is torch else np.take_along_axis

        def pick(v: Array) -> Array:  # (A, K) → (A, T, width)
            return take(v[:, None], order, axis=-1)

        sub_a = xp.stack([pick(seg["start"][..., 0]), pick(seg["start"][..., 1])], axis=-1)  # (A, T, width, 2)
        sub_u = xp.stack([pick(seg["direction"][..., 0]), pick(seg["direction"][..., 1])], axis=-1)
        t, d2 = _nearest_on_segments(xy, sub_a, sub_u, pick(seg["length"]), take(keep, order, axis=-1))
        best = xp.argmin(d2, axis=-1)[..., None]  # (..., A, T, 1)
        return take(pick(seg["s_start"]) + t, best, axis=-1)[..., 0]


def _nearest_on_segments(p: Array, a: Array, u: Array, length: Array, valid: Array) -> tuple[Array, Array]:
    """Points (..., 2) against segments a + t u, 0 <= t <= length, broadcast on (..., K) → t and squared
    distance (..., K) of the nearest point of each segment (distance inf for invalid segments)."""
    xp = namespace(p)
    rel_x, rel_y = p[..., 0:1] - a[..., 0], p[..., 1:2] - a[..., 1]  # (..., K)
    t = xp.minimum(xp.maximum(rel_x * u[..., 0] + rel_y * u[..., 1], 0.0 * rel_x), length)
    ex, ey = rel_x - t * u[..., 0], rel_y - t * u[..., 1]
    return t, xp.where(valid, ex * ex + ey * ey, math.inf)


def progress_steps(s: Array, valid: Array, s_max: float, clip: bool = False) -> Array:
    """(..., T) route arc lengths, (..., T) validity → (..., T-1) step rewards max((s[t+1] - s[t]) / s_max, 0),
    capped at 1 when ``clip``; 0 unless both states are valid."""
    xp = namespace(s)
    r = xp.clip((s[..., 1:] - s[..., :-1]) / s_max, 0.0, 1.0 if clip else None)
    return xp.where(valid[..., 1:] & valid[..., :-1], r, 0.0 * r)
