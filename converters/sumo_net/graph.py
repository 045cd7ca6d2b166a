"""The WOMD lane graph cleaned for conversion: usable lanes, the links between them, what was dropped."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Hashable, Iterable
from dataclasses import dataclass

import numpy as np

from converters.sumo_net.config import NetworkConfig
from converters.womd.types import Scenario


class UnionFind:
    """Disjoint sets over hashable keys (path halving, no ranks: the sets here are small)."""

    def __init__(self, keys: Iterable[Hashable] = ()) -> None:
        self.parent: dict[Hashable, Hashable] = {k: k for k in keys}

    def find(self, key: Hashable) -> Hashable:
        parent = self.parent.setdefault(key, key)
        while parent != key:
            grand = self.parent[parent]
            self.parent[key] = grand
            key, parent = parent, grand
        return key

    def union(self, a: Hashable, b: Hashable) -> None:
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            self.parent[rb] = ra

    def groups(self) -> list[list[Hashable]]:
        out: dict[Hashable, list[Hashable]] = defaultdict(list)
        for key in self.parent:
            out[self.find(key)].append(key)
        return list(out.values())


def polyline_length(points: np.ndarray) -> float:
    """Plan length of a (P, 2+) polyline."""
    return float(np.linalg.norm(np.diff(points[:, :2], axis=0), axis=1).sum()) if len(points) > 1 else 0.0


def dedup_points(points: np.ndarray, eps: float = 1e-3) -> np.ndarray:
    """(P, 3) → (Q, 3) without consecutive points closer than eps in plan (SUMO rejects zero-length segments)."""
    if len(points) < 2:
        return points
    keep = [0]
    for i in range(1, len(points)):
        if np.linalg.norm(points[i, :2] - points[keep[-1], :2]) >= eps:
            keep.append(i)
    if len(keep) > 1 and keep[-1] != len(points) - 1:
        keep[-1] = len(points) - 1  # keep the true end point, which linked lanes share
    return points[keep]


@dataclass(frozen=True)
class LaneGraph:
    """Kept lanes with clean polylines and the links between kept lanes.

    polylines[id]: (P, 3) float64, P >= 2. links: (lane, exit lane) pairs, both kept, from either side's
    exit/entry lists. exit_links: the subset named in the first lane's WOMD exit_lanes (the topology figure's base).
    """

    scenario_id: str
    polylines: dict[int, np.ndarray]
    links: frozenset[tuple[int, int]]
    exit_links: frozenset[tuple[int, int]]
    dropped_lanes: dict[int, str]
    dropped_links: tuple[tuple[int, int, str], ...]

    def exits(self, lane: int) -> list[int]:
        return self._exits.get(lane, [])

    def entries(self, lane: int) -> list[int]:
        return self._entries.get(lane, [])

    def __post_init__(self) -> None:
        exits: dict[int, list[int]] = defaultdict(list)
        entries: dict[int, list[int]] = defaultdict(list)
        for a, b in sorted(self.links):
            exits[a].append(b)
            entries[b].append(a)
        object.__setattr__(self, "_exits", dict(exits))
        object.__setattr__(self, "_entries", dict(entries))


def lane_graph(scenario: Scenario, config: NetworkConfig) -> LaneGraph:
    """Drop single-point/degenerate lanes and links that dangle or touch dropped lanes, each with a reason."""
    polylines: dict[int, np.ndarray] = {}
    dropped: dict[int, str] = {}
    for lid, lane in scenario.lanes.items():
        pts = dedup_points(np.asarray(lane.polyline, np.float64).reshape(-1, 3))
        if len(lane.polyline) < 2:
            dropped[lid] = f"{len(lane.polyline)} point(s): no centreline"
        elif not np.isfinite(pts).all():
            dropped[lid] = "non-finite coordinates"
        elif len(pts) < 2 or polyline_length(pts) < config.min_lane_length_m:
            dropped[lid] = f"degenerate: {polyline_length(pts):.3f} m long"
        else:
            polylines[lid] = pts

    links: set[tuple[int, int]] = set()
    exit_links: set[tuple[int, int]] = set()
    dropped_links: dict[tuple[int, int], str] = {}
    for lid, lane in scenario.lanes.items():
        candidates = [(lid, x, True) for x in lane.exit_lanes] + [(e, lid, False) for e in lane.entry_lanes]
        for a, b, is_exit in candidates:
            problem = _link_problem(a, b, scenario, dropped)
            if problem:
                dropped_links.setdefault((a, b), problem)
                continue
            links.add((a, b))
            if is_exit:
                exit_links.add((a, b))
    return LaneGraph(scenario.scenario_id, polylines, frozenset(links), frozenset(exit_links), dropped,
                     tuple((a, b, why) for (a, b), why in sorted(dropped_links.items())))


def _link_problem(a: int, b: int, scenario: Scenario, dropped: dict[int, str]) -> str | None:
    for lane in (a, b):
        if lane not in scenario.lanes:
            return f"dangling reference to missing lane {lane}"
        if lane in dropped:
            return f"lane {lane} was dropped"
    return "lane linked to itself" if a == b else None
