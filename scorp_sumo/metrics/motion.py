"""Motion terms over state arrays: progress along a route, kinematic feasibility, constant-velocity prediction.

States are (..., T, 4) arrays [x, y, heading, speed] (box centre, radians CCW from +x, m/s signed along
the heading) at a fixed step ``dt``. Every function works on numpy arrays and torch tensors alike.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import shapely
import torch

from scorp_sumo.metrics.geometry import Array, namespace, nonzero


@dataclass(frozen=True)
class KinematicsConfig:
    """Limits beyond which a step between two consecutive states is kinematically infeasible."""

    dt: float = field(default=0.1, metadata={"help": "seconds between consecutive states"})
    max_accel: float = field(default=6.0, metadata={"help": "largest feasible |acceleration| (m/s^2)"})
    max_curvature: float = field(default=0.3, metadata={"help": "largest feasible |curvature| (1/m)"})
    min_speed_curvature: float = field(
        default=1.0, metadata={"help": "below this mean speed (m/s) curvature is not checked: heading is ill-posed"})
    limit_rtol: float = field(default=1e-4, metadata={
        "help": "a limit itself is feasible: values up to limit x (1 + limit_rtol) pass (float32 plans and float "
                "rounding put braking at exactly the limit a hair above it)"})

    def __post_init__(self) -> None:
        for name in ("dt", "max_accel", "max_curvature"):
            if not getattr(self, name) > 0:
                raise ValueError(f"KinematicsConfig.{name} must be > 0, got {getattr(self, name)}")
        if not 0 <= self.limit_rtol < 0.01:
            raise ValueError(f"KinematicsConfig.limit_rtol must be in [0, 0.01), got {self.limit_rtol}")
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

    A limit itself is feasible (within ``config.limit_rtol``). Curvature counts only where the mean speed is
    at least ``config.min_speed_curvature``.
    """
    xp = namespace(states)
    accel, curvature, mean_speed = kinematics(states, config.dt)
    slack = 1.0 + config.limit_rtol
    bad = (xp.abs(accel) > config.max_accel * slack) | (
        (xp.abs(curvature) > config.max_curvature * slack) & (mean_speed >= config.min_speed_curvature))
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

    @cached_property
    def _flat(self) -> dict[str, np.ndarray]:
        """The real segments of every agent, unpadded and agent after agent in route order (an agent without
        one keeps its first padding slot: a zero-length segment, as the padded search would fall back to)."""
        keep = self.valid.copy()
        keep[~keep.any(axis=1), 0] = True
        agent, k = np.nonzero(keep)
        count = keep.sum(axis=1)
        return {"agent": agent, "first": np.r_[0, np.cumsum(count)[:-1]],
                "ax": self.start[agent, k, 0], "ay": self.start[agent, k, 1],
                "ux": self.direction[agent, k, 0], "uy": self.direction[agent, k, 1],
                "length": self.length[agent, k], "s_start": self.s_start[agent, k],
                "scale": np.asarray(float(np.abs(self.start).max(initial=0.0) + self.length.max(initial=0.0)))}

    def project(self, xy: Array) -> Array:
        """(..., A, T, 2) points → (..., A, T) arc length of the nearest point of each agent's route.

        Points beyond the ends project onto them (0 or the route length); ties go to the earlier segment.
        """
        xp = namespace(xy)
        if xp is np and not np.issubdtype(np.asarray(xy).dtype, np.floating):
            xy = np.asarray(xy, np.float64)
        *lead, n_agents, steps, _ = xy.shape
        if 0 in xy.shape:
            return xy[..., 0]
        pts = xy.reshape((-1, n_agents, steps, 2))  # (L, A, T, 2): the leading dims merged
        f = self._flat
        if xp is torch:
            f = {k: torch.as_tensor(v, device=xy.device) for k, v in f.items()}
            f = {k: v if k in ("agent", "first") else v.to(xy.dtype) for k, v in f.items()}
        agent = f["agent"]
        # Exact pruning per agent and step. With c, r the centre and half-diagonal of the points' bounding box
        # over the leading dims, each point p is within r of c, so d(p, route) <= d(c, route) + r and the
        # nearest segment k of p has d(c, k) <= d(p, k) + r <= d(c, route) + 2 r: segments farther from c
        # than that (plus a rounding margin) cannot hold the nearest point of any of the points, in whatever
        # shape the route takes (loops included). Non-finite bounds keep every segment.
        lo, hi = xp.amin(pts, axis=0), xp.amax(pts, axis=0)  # (A, T, 2)
        centre = 0.5 * (lo + hi)
        reach = 0.5 * xp.hypot(hi[..., 0] - lo[..., 0], hi[..., 1] - lo[..., 1])  # (A, T)
        cx, cy = centre[..., 0].T[:, agent], centre[..., 1].T[:, agent]  # (T, S)
        _, d2 = _nearest_flat(cx, cy, f)
        d2_min = _segment_min(d2, f["first"], agent)  # (T, A)
        eps = (torch.finfo(xy.dtype) if xp is torch else np.finfo(xy.dtype)).eps
        tol = 1e-6 + 64 * eps * (xp.abs(centre[..., 0]) + xp.abs(centre[..., 1]) + f["scale"]).T  # (T, A)
        bound = xp.sqrt(d2_min) + 2 * reach.T + tol
        keep = (d2 <= (bound * bound)[:, agent]) | (d2 <= d2_min[:, agent]) | ~xp.isfinite(bound)[:, agent]
        step, seg = nonzero(keep)  # (M,): by step, then agent, then route order
        group = step * n_agents + agent[seg]  # each (step, agent) keeps at least its segment nearest to c
        sub = {k: f[k][seg] for k in ("ax", "ay", "ux", "uy", "length", "s_start")}
        t, d2 = _nearest_flat(pts[..., 0][:, agent[seg], step], pts[..., 1][:, agent[seg], step], sub)  # (L, M)
        change = xp.ones_like(group, dtype=torch.bool if xp is torch else bool)
        change[1:] = group[1:] != group[:-1]
        starts = nonzero(change)[0]  # (T A,) where each (step, agent) group begins
        best = _segment_min(d2, starts, group)  # (L, T A)
        idx = xp.arange(group.shape[0], device=xy.device) if xp is torch else np.arange(group.shape[0])
        first = _segment_min(xp.where(d2 == best[:, group], idx, group.shape[0]), starts, group)  # ties: earliest
        first = xp.where(first < group.shape[0], first, starts)  # NaN points: NaN from their first segment
        take = torch.take_along_dim if xp is torch else np.take_along_axis
        s = sub["s_start"][first] + take(t, first, axis=1)  # (L, T A)
        return s.reshape((-1, steps, n_agents)).swapaxes(-1, -2).reshape((*lead, n_agents, steps))


def _nearest_flat(px: Array, py: Array, seg: dict[str, Array]) -> tuple[Array, Array]:
    """Point coordinates (..., M) against segments a + t u, 0 <= t <= length, given as (M,) arrays in ``seg``
    → t and squared distance (..., M) of the nearest point of each segment."""
    xp = namespace(px)
    rel_x, rel_y = px - seg["ax"], py - seg["ay"]
    t = xp.minimum(xp.maximum(rel_x * seg["ux"] + rel_y * seg["uy"], 0.0 * rel_x), seg["length"])
    ex, ey = rel_x - t * seg["ux"], rel_y - t * seg["uy"]
    return t, ex * ex + ey * ey


def _segment_min(x: Array, starts: Array, group: Array) -> Array:
    """Minimum over the last axis of (..., M) in contiguous groups: ``starts`` (G,) where each group begins,
    ``group`` (M,) each entry's group → (..., G). Every group must be non-empty."""
    if isinstance(x, torch.Tensor):
        out = x.new_empty((*x.shape[:-1], starts.shape[0]))
        return out.scatter_reduce_(-1, group.expand_as(x), x, "amin", include_self=False)
    return np.minimum.reduceat(x, starts, axis=-1)


def progress_steps(s: Array, valid: Array, s_max: float, clip: bool = False) -> Array:
    """(..., T) route arc lengths, (..., T) validity → (..., T-1) step rewards max((s[t+1] - s[t]) / s_max, 0),
    capped at 1 when ``clip``; 0 unless both states are valid."""
    xp = namespace(s)
    r = xp.clip((s[..., 1:] - s[..., :-1]) / s_max, 0.0, 1.0 if clip else None)
    return xp.where(valid[..., 1:] & valid[..., :-1], r, 0.0 * r)
