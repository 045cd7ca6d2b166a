"""Normal (non-intersection) WOMD lanes → pieces → SUMO edges, side-by-side neighbours sharing an edge.

A lane is cut where a neighbour range starts or ends (cuts propagate across neighbour ranges), so that
each piece runs beside the same neighbours over its whole length; neighbouring pieces form one
multi-lane edge, ordered right to left (SUMO lane index 0 is the rightmost).
"""

from __future__ import annotations

import itertools
from collections import defaultdict
from dataclasses import dataclass

import numpy as np
import shapely

from converters.sumo_net.config import NetworkConfig
from converters.sumo_net.graph import LaneGraph, UnionFind
from converters.womd.types import Lane, LaneType, Scenario

MPH = 0.44704


@dataclass(frozen=True, eq=False)  # identity hashing: pieces are unique objects, polylines are arrays
class Piece:
    """Stretch [s0, s1] metres along WOMD lane `lane`; k is its position among the lane's pieces."""

    lane: int
    k: int
    s0: float
    s1: float
    polyline: np.ndarray  # (P, 3)


@dataclass(frozen=True)
class EdgeGroup:
    """One SUMO edge: pieces ordered right to left (index = SUMO lane index), per lane width and speed."""

    id: str
    pieces: tuple[Piece, ...]
    widths: tuple[float, ...]
    speeds: tuple[float, ...]
    bike: tuple[bool, ...]


@dataclass(frozen=True)
class _Pair:
    """Lane b runs on the left of lane a between [a0, a1] on a and [b0, b1] on b (metres)."""

    a: int
    b: int
    a0: float
    a1: float
    b0: float
    b1: float

    def a_to_b(self, s: float) -> float:
        return self.b0 + (s - self.a0) / (self.a1 - self.a0) * (self.b1 - self.b0)

    def b_to_a(self, s: float) -> float:
        return self.a0 + (s - self.b0) / (self.b1 - self.b0) * (self.a1 - self.a0)


def cumulative(points: np.ndarray) -> np.ndarray:
    """(P, 2+) → (P,) arc length at each point."""
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points[:, :2], axis=0), axis=1))])


def sub_polyline(points: np.ndarray, s0: float, s1: float) -> np.ndarray:
    """The (Q, 3) stretch of a polyline between arc lengths s0 < s1, end points interpolated."""
    cum = cumulative(points)
    inner = points[(cum > s0 + 1e-3) & (cum < s1 - 1e-3)]
    ends = [np.array([np.interp(s, cum, points[:, d]) for d in range(3)]) for s in (s0, s1)]
    return np.vstack([ends[0], inner, ends[1]])


def neighbour_pairs(scenario: Scenario, graph: LaneGraph, normal: set[int]) -> list[_Pair]:
    """Left-of relations between normal lanes, ranges in metres; each relation listed once."""
    pairs: dict[tuple[int, int], _Pair] = {}
    for a in sorted(normal):
        lane = scenario.lanes[a]
        for side, neighbours in (("left", lane.left_neighbors), ("right", lane.right_neighbors)):
            for n in neighbours:
                b = n.feature_id
                if b not in normal:
                    continue
                sa = _range_m(lane, n.self_start_index, n.self_end_index)
                sb = _range_m(scenario.lanes[b], n.neighbor_start_index, n.neighbor_end_index)
                if sa is None or sb is None:
                    continue
                pair = _Pair(a, b, *sa, *sb) if side == "left" else _Pair(b, a, *sb, *sa)
                pairs.setdefault((pair.a, pair.b), pair)
    return list(pairs.values())


def _range_m(lane: Lane, i0: int, i1: int) -> tuple[float, float] | None:
    cum = cumulative(np.asarray(lane.polyline).reshape(-1, 3))
    lo, hi = sorted((int(np.clip(i0, 0, len(cum) - 1)), int(np.clip(i1, 0, len(cum) - 1))))
    return (float(cum[lo]), float(cum[hi])) if cum[hi] - cum[lo] > 1e-3 else None


def lane_cuts(graph: LaneGraph, pairs: list[_Pair], config: NetworkConfig) -> dict[int, list[float]]:
    """Inner cut positions (metres, sorted) per lane: neighbour range ends, propagated across ranges."""
    lengths = {lid: float(cumulative(p)[-1]) for lid, p in graph.polylines.items()}
    cuts: dict[int, set[float]] = defaultdict(set)
    snap = config.min_segment_length_m

    def add(lane: int, s: float) -> bool:
        if s < snap or s > lengths[lane] - snap or any(abs(s - c) < snap for c in cuts[lane]):
            return False
        cuts[lane].add(s)
        return True

    for p in pairs:
        for s in (p.a0, p.a1):
            add(p.a, s)
        for s in (p.b0, p.b1):
            add(p.b, s)
    for _ in range(20):  # propagation converges in a few rounds; the cap guards odd range layouts
        grew = False
        for p in pairs:
            for c in sorted(cuts[p.a]):
                if p.a0 < c < p.a1:
                    grew |= add(p.b, p.a_to_b(c))
            for c in sorted(cuts[p.b]):
                if p.b0 < c < p.b1:
                    grew |= add(p.a, p.b_to_a(c))
        if not grew:
            break
    return {lid: sorted(c) for lid, c in cuts.items()}


def lane_pieces(graph: LaneGraph, normal: set[int], cuts: dict[int, list[float]]) -> dict[int, list[Piece]]:
    """lane id → its pieces in driving order."""
    out: dict[int, list[Piece]] = {}
    for lid in sorted(normal):
        pts = graph.polylines[lid]
        marks = [0.0, *cuts.get(lid, []), float(cumulative(pts)[-1])]
        if len(marks) == 2:
            out[lid] = [Piece(lid, 0, marks[0], marks[1], pts)]
            continue
        out[lid] = [Piece(lid, k, s0, s1, sub_polyline(pts, s0, s1))
                    for k, (s0, s1) in enumerate(itertools.pairwise(marks))]
    return out


def group_pieces(pieces: dict[int, list[Piece]], pairs: list[_Pair]) -> tuple[list[list[Piece]], int]:
    """Pieces side by side over their whole length → right-to-left chains; also the count of groups that
    were no simple chain and were split back into one-lane edges."""
    left_of: dict[Piece, set[Piece]] = defaultdict(set)  # piece → pieces directly on its left
    groups = UnionFind(p for ps in pieces.values() for p in ps)
    for pair in pairs:
        for pa in pieces[pair.a]:
            mid = 0.5 * (pa.s0 + pa.s1)
            if not pair.a0 <= mid <= pair.a1:
                continue
            lo, hi = sorted((pair.a_to_b(max(pa.s0, pair.a0)), pair.a_to_b(min(pa.s1, pair.a1))))
            for pb in pieces[pair.b]:
                overlap = min(hi, pb.s1) - max(lo, pb.s0)
                if overlap > 0.5 * (pb.s1 - pb.s0) and overlap > 0.5 * (hi - lo):
                    left_of[pa].add(pb)
                    groups.union(pa, pb)
    chains: list[list[Piece]] = []
    broken = 0
    for members in groups.groups():
        chain = _chain(members, left_of)
        if chain is None:
            broken += 1
            chains += [[m] for m in members]
        else:
            chains.append(chain)
    return sorted(chains, key=lambda c: (c[0].lane, c[0].k)), broken


def _chain(members: list[Piece], left_of: dict[Piece, set[Piece]]) -> list[Piece] | None:
    """Order members right to left when each has at most one left and one right neighbour; else None."""
    if len(members) == 1:
        return members
    inside = set(members)
    lefts = {m: left_of[m] & inside for m in members}
    rights: dict[Piece, set[Piece]] = defaultdict(set)
    for m, ls in lefts.items():
        for other in ls:
            rights[other].add(m)
    if any(len(v) > 1 for v in lefts.values()) or any(len(v) > 1 for v in rights.values()):
        return None
    if len({p.lane for p in members}) != len(members):
        return None
    start = [m for m in members if not rights[m]]
    if len(start) != 1:
        return None
    chain = [start[0]]
    while lefts[chain[-1]]:
        chain.append(next(iter(lefts[chain[-1]])))
    return chain if len(chain) == len(members) else None


def half_widths(scenario: Scenario, graph: LaneGraph, lid: int, config: NetworkConfig) -> np.ndarray:
    """(P, 2) left and right half width at each point of lane lid: half the distance to a neighbour
    centreline, else the distance to a boundary line, else the other side's, else half the default width."""
    pts = graph.polylines[lid]
    lane = scenario.lanes[lid]
    cum = cumulative(pts)
    raw_cum = cumulative(np.asarray(lane.polyline).reshape(-1, 3))
    points = shapely.points(pts[:, :2])
    out = np.full((len(pts), 2), np.nan)
    for col, neighbours, boundaries in ((0, lane.left_neighbors, lane.left_boundaries),
                                        (1, lane.right_neighbors, lane.right_boundaries)):
        for b in boundaries:
            line = _boundary_line(scenario, b.boundary_feature_id)
            if line is not None:
                mask = _index_mask(cum, raw_cum, b.lane_start_index, b.lane_end_index)
                out[mask, col] = shapely.distance(points[mask], line)
        for n in neighbours:
            if n.feature_id in graph.polylines:
                mask = _index_mask(cum, raw_cum, n.self_start_index, n.self_end_index)
                line = shapely.LineString(graph.polylines[n.feature_id][:, :2])
                out[mask, col] = 0.5 * shapely.distance(points[mask], line)
    out = np.where(np.isnan(out), out[:, ::-1], out)
    return np.where(np.isnan(out), 0.5 * config.default_lane_width_m, out)


def _boundary_line(scenario: Scenario, fid: int) -> shapely.LineString | None:
    feature = scenario.road_lines.get(fid) or scenario.road_edges.get(fid)
    if feature is None or len(feature.polyline) < 2:
        return None
    return shapely.LineString(feature.polyline[:, :2])


def _index_mask(cum: np.ndarray, raw_cum: np.ndarray, i0: int, i1: int) -> np.ndarray:
    lo, hi = sorted((int(np.clip(i0, 0, len(raw_cum) - 1)), int(np.clip(i1, 0, len(raw_cum) - 1))))
    return (cum >= raw_cum[lo] - 1e-6) & (cum <= raw_cum[hi] + 1e-6)


def lane_speed(lane: Lane, config: NetworkConfig) -> float:
    """WOMD speed limit (mph) → m/s, the default where the map gives 0."""
    return lane.speed_limit_mph * MPH if lane.speed_limit_mph > 0 else config.default_speed_m_s


def edge_groups(scenario: Scenario, graph: LaneGraph, normal: set[int],
                config: NetworkConfig) -> tuple[list[EdgeGroup], dict[int, list[Piece]], int]:
    """Normal lanes → SUMO edge groups, each lane's pieces, and the count of neighbour groups given up."""
    pairs = neighbour_pairs(scenario, graph, normal) if config.multi_lane_edges else []
    pieces = lane_pieces(graph, normal, lane_cuts(graph, pairs, config))
    chains, broken = group_pieces(pieces, pairs)
    widths = {lid: _piece_widths(scenario, graph, lid, pieces[lid], config) for lid in pieces}
    out = []
    for chain in chains:
        first = chain[0]
        eid = str(first.lane) if len(pieces[first.lane]) == 1 else f"{first.lane}.{first.k}"
        lanes = [scenario.lanes[p.lane] for p in chain]
        bike = tuple(lane.type == LaneType.BIKE_LANE for lane in lanes)
        out.append(EdgeGroup(
            id=eid, pieces=tuple(chain),
            widths=tuple(config.bike_lane_width_m if b else widths[p.lane][p.k]
                         for p, b in zip(chain, bike, strict=True)),
            speeds=tuple(lane_speed(lane, config) for lane in lanes), bike=bike))
    return out, pieces, broken


def _piece_widths(scenario: Scenario, graph: LaneGraph, lid: int, pieces: list[Piece],
                  config: NetworkConfig) -> list[float]:
    halves = half_widths(scenario, graph, lid, config).sum(axis=1)
    cum = cumulative(graph.polylines[lid])
    out = []
    for p in pieces:
        mask = (cum >= p.s0) & (cum <= p.s1)
        width = float(np.median(halves[mask])) if mask.any() else config.default_lane_width_m
        out.append(float(np.clip(width, config.min_lane_width_m, config.max_lane_width_m)))
    return out


def ungroup(group: EdgeGroup, pieces: dict[int, list[Piece]]) -> list[EdgeGroup]:
    """A multi-lane edge split back into one-lane edges (same pieces, widths and speeds)."""
    return [EdgeGroup(str(p.lane) if len(pieces[p.lane]) == 1 else f"{p.lane}.{p.k}", (p,), (w,), (v,), (b,))
            for p, w, v, b in zip(group.pieces, group.widths, group.speeds, group.bike, strict=True)]
