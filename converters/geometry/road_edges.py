"""Signed distance from points to the nearest WOMD road edge.

WOMD road edges are polylines oriented with the road on their left (the convention Waymax's
off-road metric relies on): a point to the right of its nearest edge is off the road. The
distance is exact to the polyline segments (not only their sample points); at a vertex shared by
two segments the side comes from the sum of both segments' normals, so convex and concave
corners both get the right sign.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely


@dataclass(frozen=True)
class RoadEdgeIndex:
    """Segments of every road-edge polyline, with a spatial index for nearest queries."""

    start: np.ndarray  # (E, 2) segment start points
    end: np.ndarray  # (E, 2) segment end points
    has_prior: np.ndarray  # (E,) bool: segment e-1 continues into e on the same polyline
    has_next: np.ndarray  # (E,) bool: segment e+1 continues from e
    tree: shapely.STRtree

    @classmethod
    def from_polylines(cls, polylines: list[np.ndarray]) -> RoadEdgeIndex:
        """``polylines``: list of (P, 2+) arrays; polylines of fewer than 2 points are skipped."""
        starts, ends, prior, nxt = [], [], [], []
        for line in polylines:
            xy = np.asarray(line, np.float64)[:, :2]
            keep = np.r_[True, np.any(np.diff(xy, axis=0) != 0, axis=1)]  # drop repeated points
            xy = xy[keep]
            if len(xy) < 2:
                continue
            n = len(xy) - 1
            starts.append(xy[:-1])
            ends.append(xy[1:])
            prior.append(np.arange(n) > 0)
            nxt.append(np.arange(n) < n - 1)
        if not starts:
            raise ValueError("no road edge with two or more distinct points")
        start, end = np.concatenate(starts), np.concatenate(ends)
        segments = shapely.linestrings(np.stack([start, end], axis=1))
        return cls(start, end, np.concatenate(prior), np.concatenate(nxt), shapely.STRtree(segments))

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        """(..., 2) points → (...) metres; positive means off the road (right of the nearest edge)."""
        pts = np.asarray(points, np.float64)
        flat = pts.reshape(-1, 2)
        if flat.shape[0] == 0:
            return np.zeros(pts.shape[:-1])
        query, seg = self.tree.query_nearest(shapely.points(flat), all_matches=False)
        order = np.argsort(query)
        seg = seg[order]
        a, b = self.start[seg], self.end[seg]
        d = b - a
        t = np.clip(np.einsum("ij,ij->i", flat - a, d) / np.einsum("ij,ij->i", d, d), 0.0, 1.0)
        closest = a + t[:, None] * d
        offset = flat - closest
        dist = np.linalg.norm(offset, axis=1)
        normal = _right_normal(d)
        # At a shared vertex, the side is decided by the pseudo-normal of both adjoining segments.
        at_start = (t <= 0.0) & self.has_prior[seg]
        at_end = (t >= 1.0) & self.has_next[seg]
        normal[at_start] += _right_normal(self.end[seg[at_start] - 1] - self.start[seg[at_start] - 1])
        normal[at_end] += _right_normal(self.end[seg[at_end] + 1] - self.start[seg[at_end] + 1])
        side = np.sign(np.einsum("ij,ij->i", offset, normal))
        side[side == 0] = -1.0  # exactly on the edge counts as on the road
        return (dist * side).reshape(pts.shape[:-1])


def _right_normal(direction: np.ndarray) -> np.ndarray:
    """Unit normals pointing to the right of (E, 2) directions."""
    n = np.stack([direction[:, 1], -direction[:, 0]], axis=1)
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
