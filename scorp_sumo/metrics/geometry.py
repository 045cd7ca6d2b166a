"""Box geometry for metrics and rewards: oriented-box overlap (separating axis theorem) and off-road.

Boxes are (..., 5) arrays [x, y, heading, length, width]: box centre, heading in radians CCW from +x
(the scene convention of scorp_sumo.scene). The overlap functions are written once over the array
namespace of their input (numpy or torch), so the same code serves evaluation and training. Off-road
uses shapely and is numpy only.

Touching counts as overlap: boxes are closed sets, as for shapely's ``intersects``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np
import shapely
import torch

from converters.geometry.boxes import box_corners
from converters.geometry.road_edges import RoadEdgeIndex

Array = Any  # np.ndarray or torch.Tensor

# Cell classes of OffroadMap.grid.
_OUTSIDE, _INSIDE, _BOUNDARY = 0, 1, 2
_MAX_CELLS = 4_000_000


def namespace(a: Array) -> ModuleType:
    """torch for tensors, numpy otherwise: both accept the numpy-style calls used in this package."""
    return torch if isinstance(a, torch.Tensor) else np


def nonzero(mask: Array) -> tuple[Array, ...]:
    """Index arrays of the True entries, one per dimension."""
    return mask.nonzero(as_tuple=True) if isinstance(mask, torch.Tensor) else np.nonzero(mask)


def _features(boxes: Array) -> Array:
    """(..., 5) boxes → (..., 7) x, y, cos h, sin h, half length, half width, bounding radius."""
    xp = namespace(boxes)
    half_l, half_w = 0.5 * boxes[..., 3], 0.5 * boxes[..., 4]
    return xp.stack([boxes[..., 0], boxes[..., 1], xp.cos(boxes[..., 2]), xp.sin(boxes[..., 2]), half_l, half_w,
                     xp.hypot(half_l, half_w)], axis=-1)


def _separated(fa: Array, fb: Array) -> Array:
    """Broadcastable (..., 7) features → (...) bool: some axis of either box separates them."""
    xp = namespace(fa)
    dx, dy = fb[..., 0] - fa[..., 0], fb[..., 1] - fa[..., 1]
    ca, sa, la, wa = fa[..., 2], fa[..., 3], fa[..., 4], fa[..., 5]
    cb, sb, lb, wb = fb[..., 2], fb[..., 3], fb[..., 4], fb[..., 5]
    # |cos| and |sin| of the relative heading: how much of one box's extents projects onto the other's axes.
    c, s = xp.abs(ca * cb + sa * sb), xp.abs(sa * cb - ca * sb)
    return ((xp.abs(dx * ca + dy * sa) > la + lb * c + wb * s)
            | (xp.abs(dy * ca - dx * sa) > wa + lb * s + wb * c)
            | (xp.abs(dx * cb + dy * sb) > lb + la * c + wa * s)
            | (xp.abs(dy * cb - dx * sb) > wb + la * s + wa * c))


def box_overlap(a: Array, b: Array) -> Array:
    """Broadcastable (..., 5) boxes → (...) bool, dense: True where the two boxes overlap or touch."""
    return ~_separated(_features(a), _features(b))


def _merge_leading(x: Array, lead: tuple[int, ...], keep: int) -> Array:
    """x with its leading dims broadcast to ``lead`` and merged into one: (L, *its last ``keep`` dims)."""
    xp = namespace(x)
    tail = tuple(x.shape[x.ndim - keep:])
    return xp.broadcast_to(x, (*lead, *tail)).reshape((int(np.prod(lead)), *tail))  # not -1: tail may hold a 0


def _bool_zeros(shape: tuple[int, ...], like: Array) -> Array:
    if isinstance(like, torch.Tensor):
        return torch.zeros(shape, dtype=torch.bool, device=like.device)
    return np.zeros(shape, bool)


def _overlap_hits(boxes: Array, valid: Array, others: Array, others_valid: Array,
                  pairwise: bool) -> tuple[tuple[int, ...], tuple[Array, ...]]:
    """The overlapping pairs of boxes (..., A, T, 5) and others (..., B, T, 5) at the same step, both valid.

    → the broadcast leading shape and index arrays (m, i, j, t) of every overlap, m over the leading dims
    merged into one; ``pairwise`` (others is boxes): each unordered pair once, i < j.
    """
    xp = namespace(boxes)
    n_a, steps, n_b = boxes.shape[-3], boxes.shape[-2], others.shape[-3]
    lead = tuple(np.broadcast_shapes(tuple(boxes.shape[:-3]), tuple(valid.shape[:-2]), tuple(others.shape[:-3]),
                                     tuple(others_valid.shape[:-2])))
    empty = nonzero(_bool_zeros((1, 1, 1, 1), boxes))
    if 0 in (*lead, n_a, n_b, steps):
        return lead, empty
    box_a, ok_a = _merge_leading(boxes, lead, 3), _merge_leading(valid, lead, 2)  # (L, A, T, 5), (L, A, T)
    if pairwise:
        box_b, ok_b = box_a, ok_a
    else:
        box_b, ok_b = _merge_leading(others, lead, 3), _merge_leading(others_valid, lead, 2)
    x_a, y_a, r_a = box_a[..., 0], box_a[..., 1], xp.hypot(0.5 * box_a[..., 3], 0.5 * box_a[..., 4])  # (L, A, T)
    x_b, y_b, r_b = (x_a, y_a, r_a) if pairwise else (
        box_b[..., 0], box_b[..., 1], xp.hypot(0.5 * box_b[..., 3], 0.5 * box_b[..., 4]))
    # Pairs whose bounding boxes over every step and candidate (widened by the box radii) never meet cannot
    # overlap; then pairs whose bounding circles are apart at a step; the SAT runs on the remaining pair-steps
    # only. Invalid boxes do not widen the bounds. Neither test changes the answer.
    inf = math.inf

    def bounds(x: Array, y: Array, r: Array, ok: Array) -> tuple[Array, ...]:
        def reduce(v: Array, fill: float) -> Array:  # over the leading dims, then the steps: (A,)
            op = xp.amin if fill > 0 else xp.amax
            return op(op(xp.where(ok, v, fill), axis=0), axis=-1)

        return reduce(x - r, inf), reduce(x + r, -inf), reduce(y - r, inf), reduce(y + r, -inf)

    xlo_a, xhi_a, ylo_a, yhi_a = bounds(x_a, y_a, r_a, ok_a)
    xlo_b, xhi_b, ylo_b, yhi_b = (xlo_a, xhi_a, ylo_a, yhi_a) if pairwise else bounds(x_b, y_b, r_b, ok_b)
    meet = ((xlo_a[:, None] <= xhi_b[None]) & (xlo_b[None] <= xhi_a[:, None])
            & (ylo_a[:, None] <= yhi_b[None]) & (ylo_b[None] <= yhi_a[:, None]))  # (A, B)
    if pairwise:  # the SAT is symmetric in its two boxes, to the bit: i < j only
        meet = meet & (xp.triu(xp.ones_like(meet), 1) if xp is torch else np.triu(meet, 1))
    i, j = nonzero(meet)  # (P,) candidate pairs
    dx, dy = x_b[:, j] - x_a[:, i], y_b[:, j] - y_a[:, i]  # (L, P, T)
    reach = r_a[:, i] + r_b[:, j]
    near = (dx * dx + dy * dy <= reach * reach) & ok_a[:, i] & ok_b[:, j]
    m, p, t = nonzero(near)
    i, j = i[p], j[p]
    hit = ~_separated(_features(box_a[m, i, t]), _features(box_b[m, j, t]))  # SAT on the near pair-steps only
    return lead, (m[hit], i[hit], j[hit], t[hit])


def _dense(boxes: Array, others: Array, lead: tuple[int, ...], hits: tuple[Array, ...], mirror: bool) -> Array:
    m, i, j, t = hits
    out = _bool_zeros((int(np.prod(lead)), boxes.shape[-3], others.shape[-3], boxes.shape[-2]), boxes)
    out[m, i, j, t] = True
    if mirror:
        out[m, j, i, t] = True
    return out.reshape((*lead, *out.shape[1:]))


def cross_overlap(boxes: Array, valid: Array, others: Array, others_valid: Array) -> Array:
    """Overlap of every box with every other box at the same step.

    boxes (..., A, T, 5), valid (..., A, T); others (..., B, T, 5), others_valid (..., B, T)
    → (..., A, B, T) bool, False wherever either box is invalid.
    """
    lead, hits = _overlap_hits(boxes, valid, others, others_valid, pairwise=False)
    return _dense(boxes, others, lead, hits, mirror=False)


def pairwise_overlap(boxes: Array, valid: Array) -> Array:
    """boxes (..., A, T, 5), valid (..., A, T) → (..., A, A, T) bool; an agent never overlaps itself."""
    lead, hits = _overlap_hits(boxes, valid, boxes, valid, pairwise=True)
    return _dense(boxes, boxes, lead, hits, mirror=True)


def overlaps_any(boxes: Array, valid: Array, others: Array | None = None, others_valid: Array | None = None) -> Array:
    """(..., A, T) bool: the agent overlaps another of ``boxes`` or any of ``others`` (shapes as cross_overlap)."""
    n_a, steps = boxes.shape[-3], boxes.shape[-2]

    def flags(lead: tuple[int, ...], hits: tuple[Array, ...], both: bool) -> Array:
        m, i, j, t = hits
        out = _bool_zeros((int(np.prod(lead)), n_a, steps), boxes)
        out[m, i, t] = True
        if both:
            out[m, j, t] = True
        return out.reshape((*lead, n_a, steps))

    hit = flags(*_overlap_hits(boxes, valid, boxes, valid, pairwise=True), both=True)
    if others is not None:
        hit = hit | flags(*_overlap_hits(boxes, valid, others, others_valid, pairwise=False), both=False)
    return hit


def at_fault(box: Array, speed: Array, other: Array, stopped: float = 0.05) -> Array:
    """Broadcastable boxes (..., 5), speeds (...) of agents in contact with ``other`` (..., 5) → (...) bool: the
    agent is moving (|speed| > ``stopped`` m/s) and the other's centre is not behind its own along its heading."""
    xp = namespace(box)
    ahead = (other[..., 0] - box[..., 0]) * xp.cos(box[..., 2]) + (other[..., 1] - box[..., 1]) * xp.sin(box[..., 2])
    return (ahead >= 0) & (xp.abs(speed) > stopped)


def overlaps_at_fault(boxes: Array, speed: Array, valid: Array, others: Array, others_valid: Array,
                      stopped: float = 0.05) -> Array:
    """(..., A, T) bool: the agent overlaps another agent and is at fault for it, as nuPlan's at-fault
    collisions: not when it is stopped (|speed| <= ``stopped`` m/s) nor when the other's centre lies behind its
    own along its heading (it is hit from behind). A contact can be both agents' fault (head-on, a side-swipe
    of two moving agents abreast) or neither's.

    boxes (..., A, T, 5), speed (..., A, T), valid (..., A, T); others (..., B, T, 5), others_valid (..., B, T)
    as cross_overlap; the others' own fault is not asked.
    """
    n_a, steps = boxes.shape[-3], boxes.shape[-2]

    def flags(lead: tuple[int, ...], hits: tuple[Array, ...], partners: Array, both: bool) -> Array:
        out = _bool_zeros((int(np.prod(lead)), n_a, steps), boxes)
        box_a, v_a = _merge_leading(boxes, lead, 3), _merge_leading(speed, lead, 2)  # (L, A, T, 5), (L, A, T)
        box_b = _merge_leading(partners, lead, 3)
        m, i, j, t = hits

        hit = at_fault(box_a[m, i, t], v_a[m, i, t], box_b[m, j, t], stopped)  # (P,)
        out[m[hit], i[hit], t[hit]] = True
        if both:  # pairwise: j against i as well
            hit = at_fault(box_a[m, j, t], v_a[m, j, t], box_a[m, i, t], stopped)
            out[m[hit], j[hit], t[hit]] = True
        return out.reshape((*lead, n_a, steps))

    hit = flags(*_overlap_hits(boxes, valid, boxes, valid, pairwise=True), boxes, both=True)
    return hit | flags(*_overlap_hits(boxes, valid, others, others_valid, pairwise=False), others, both=False)


@dataclass(frozen=True)
class OffroadMap:
    """Where a point is on the road: the drivable-area polygon, optionally widened by WOMD road edges.

    A point is on the road when the area (eroded by ``margin`` > 0, dilated by ``margin`` < 0) covers
    it, boundary included, or when road edges are given and their signed distance is <= -margin.
    Queries first look the point up in a grid of ``cell``-sized squares classified once as inside,
    outside or boundary; only points in boundary cells reach shapely, so the answer stays exact.
    """

    area: shapely.Geometry  # prepared; already eroded/dilated by the margin
    margin: float  # metres; > 0 demands that much clearance inside the road
    road_edges: RoadEdgeIndex | None
    origin: tuple[float, float]  # lower-left corner of the grid
    cell: float  # metres
    grid: np.ndarray  # (NY, NX) int8: 0 outside, 1 inside, 2 boundary

    @classmethod
    def build(cls, area: shapely.Geometry, margin: float = 0.0, road_edges: RoadEdgeIndex | None = None,
              cell: float = 0.25) -> OffroadMap:
        """``area``: e.g. converters.geometry.drivable.drivable_area(net); ``cell`` grows on nets so large that
        the grid would pass 4 M cells."""
        if not cell > 0:
            raise ValueError(f"OffroadMap: cell must be > 0, got {cell}")
        if margin:
            area = area.buffer(-margin)  # rounded corners are polygons: within 0.5 % of the margin there
        area = shapely.make_valid(area)
        shapely.prepare(area)
        x0, y0, x1, y1 = area.bounds if not area.is_empty else (0.0, 0.0, 0.0, 0.0)
        cell = max(cell, math.sqrt((x1 - x0) * (y1 - y0) / _MAX_CELLS))  # bound the grid's memory on huge nets
        x0, y0 = x0 - cell, y0 - cell
        nx, ny = int((x1 - x0) / cell) + 2, int((y1 - y0) / cell) + 2
        grid = cls._classify(area, (x0, y0), cell, nx, ny)
        return cls(area, float(margin), road_edges, (float(x0), float(y0)), float(cell), grid)

    @staticmethod
    def _classify(area: shapely.Geometry, origin: tuple[float, float], cell: float, nx: int, ny: int) -> np.ndarray:
        # Boundary cells: every cell that a piece of the boundary (pieces shorter than a cell) may touch,
        # taken from each piece's bounding box widened by a hair; marking too many only costs speed.
        grid = np.zeros((ny, nx), np.int8)
        if area.is_empty:
            return grid
        lines = shapely.get_parts(shapely.segmentize(shapely.get_parts(area.boundary), 0.5 * cell))
        xy, which = shapely.get_coordinates(lines, return_index=True)
        same = which[1:] == which[:-1]
        a, b = xy[:-1][same], xy[1:][same]
        eps = 1e-6
        lo = np.floor((np.minimum(a, b) - origin - eps) / cell).astype(np.int64)
        hi = np.floor((np.maximum(a, b) - origin + eps) / cell).astype(np.int64)
        for di in range(3):
            for dj in range(3):
                ix, iy = lo[:, 0] + di, lo[:, 1] + dj
                keep = (ix <= hi[:, 0]) & (iy <= hi[:, 1])
                grid[iy[keep], ix[keep]] = _BOUNDARY
        # Every other cell lies wholly on one side: its centre decides.
        iy, ix = np.nonzero(grid != _BOUNDARY)
        inside = shapely.contains_xy(area, origin[0] + (ix + 0.5) * cell, origin[1] + (iy + 0.5) * cell)
        grid[iy[inside], ix[inside]] = _INSIDE
        return grid

    def covers_xy(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Broadcastable (...) coordinates → (...) bool: the (margin-adjusted) area covers the point."""
        x, y = np.broadcast_arrays(np.asarray(x, np.float64), np.asarray(y, np.float64))
        ix = np.floor((x - self.origin[0]) / self.cell)
        iy = np.floor((y - self.origin[1]) / self.cell)
        ny, nx = self.grid.shape
        in_grid = (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny)  # NaN compares False: off the grid
        cls = np.full(x.shape, _OUTSIDE, np.int8)
        cls[in_grid] = self.grid[iy[in_grid].astype(np.int64), ix[in_grid].astype(np.int64)]
        out = cls == _INSIDE
        edge = cls == _BOUNDARY
        out[edge] = shapely.intersects_xy(self.area, x[edge], y[edge])  # intersects a point = covers it
        return out

    def points_offroad(self, xy: np.ndarray) -> np.ndarray:
        """(..., 2) points → (...) bool off the road (see the class docstring)."""
        xy = np.asarray(xy, np.float64)
        off = ~self.covers_xy(xy[..., 0], xy[..., 1])
        if self.road_edges is not None and off.any():
            off[off] = self.road_edges.signed_distance(xy[off]) > -self.margin
        return off

    def boxes_offroad(self, boxes: np.ndarray, valid: np.ndarray | None = None) -> np.ndarray:
        """(..., 5) boxes, (...) validity → (...) bool: some corner is off the road (False where invalid)."""
        boxes = np.asarray(boxes, np.float64)
        corners = box_corners(boxes[..., 0], boxes[..., 1], boxes[..., 2], boxes[..., 3], boxes[..., 4])  # (..., 4, 2)
        if valid is None:
            return self.points_offroad(corners).any(axis=-1)
        valid = np.asarray(valid, bool)
        out = np.zeros(boxes.shape[:-1], bool)
        out[valid] = self.points_offroad(corners[valid]).any(axis=-1)
        return out


@dataclass(frozen=True)
class AgentRoads:
    """Off-road per controlled agent, each against the road of its own vehicle class: agent row a against
    ``maps[rows[a]]`` (a bicycle against the bike lanes, a car against the car lanes). It answers
    `boxes_offroad` like an `OffroadMap`, with the agent axis third from last of the boxes."""

    maps: tuple[OffroadMap, ...]
    rows: np.ndarray  # (A,) int: which map each agent row is scored against

    def __post_init__(self) -> None:
        rows = np.asarray(self.rows)
        if rows.ndim != 1 or (len(rows) and (rows.min() < 0 or rows.max() >= len(self.maps))):
            raise ValueError(f"AgentRoads: rows must be (A,) indices into the {len(self.maps)} maps, got {rows}")

    def boxes_offroad(self, boxes: np.ndarray, valid: np.ndarray | None = None) -> np.ndarray:
        """(..., A, T, 5) boxes, (..., A, T) validity → (..., A, T) bool: some corner is off agent a's road (False
        where invalid)."""
        boxes = np.asarray(boxes, np.float64)
        if boxes.ndim < 3 or boxes.shape[-3] != len(self.rows):
            raise ValueError(f"AgentRoads.boxes_offroad: boxes must be (..., A={len(self.rows)}, T, 5), "
                             f"got {boxes.shape}")
        if len(self.maps) == 1:
            return self.maps[0].boxes_offroad(boxes, valid)
        valid = np.broadcast_to(True if valid is None else np.asarray(valid, bool), boxes.shape[:-1])
        out = np.zeros(boxes.shape[:-1], bool)
        for k, road in enumerate(self.maps):
            rows = np.flatnonzero(np.asarray(self.rows) == k)
            out[..., rows, :] = road.boxes_offroad(boxes[..., rows, :, :], valid[..., rows, :])
        return out
