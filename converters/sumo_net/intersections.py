"""Finding intersections in a WOMD lane graph from geometry and topology.

Real WOMD records do not set `interpolating`, so a lane counts as inside an intersection when it carries
a traffic signal, crosses another lane at the same height, is a connector that branches off and merges
with such lanes (right turns), or runs from a junction's node back to it. Lanes inside intersections
become SUMO junction connections; each cluster of them (sharing ends or crossing) becomes one SUMO junction.
"""

from __future__ import annotations

from collections import defaultdict

import numpy as np
import shapely
from shapely import LineString, STRtree

from converters.sumo_net.config import NetworkConfig
from converters.sumo_net.graph import LaneGraph, UnionFind, polyline_length

START, END = 0, 1
EndKey = tuple[int, int]  # (WOMD lane id, START or END)


def lane_end_nodes(graph: LaneGraph, config: NetworkConfig) -> UnionFind:
    """Union-find over lane ends: linked ends, and unlinked ends within the merge tolerance at a similar height."""
    nodes = UnionFind((lid, side) for lid in graph.polylines for side in (START, END))
    for a, b in graph.links:
        nodes.union((a, END), (b, START))
    tol = config.merge_tolerance_m
    if tol <= 0:
        return nodes
    cells: dict[tuple[int, int], list[tuple[EndKey, np.ndarray]]] = defaultdict(list)
    for lid, pts in graph.polylines.items():
        for side, p in ((START, pts[0]), (END, pts[-1])):
            cells[(int(p[0] // tol), int(p[1] // tol))].append(((lid, side), p))
    for (cx, cy), members in cells.items():
        for key, p in members:
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    for other, q in cells.get((cx + dx, cy + dy), ()):
                        if (other > key and np.linalg.norm(p[:2] - q[:2]) <= tol
                                and abs(p[2] - q[2]) < config.overpass_dz_m):
                            nodes.union(key, other)
    return nodes


def crossings(graph: LaneGraph, config: NetworkConfig) -> dict[int, set[int]]:
    """lane id → lanes whose centrelines cross it in plan at a height difference below overpass_dz_m."""
    ids = list(graph.polylines)
    lines = [LineString(graph.polylines[i]) for i in ids]
    out: dict[int, set[int]] = defaultdict(set)
    if not lines:
        return {}
    left, right = STRtree(lines).query(lines, predicate="crosses")
    for a, b in zip(left.tolist(), right.tolist(), strict=True):
        if a < b and _same_level(lines[a], lines[b], config.overpass_dz_m):
            out[ids[a]].add(ids[b])
            out[ids[b]].add(ids[a])
    return dict(out)


def _same_level(a: LineString, b: LineString, max_dz: float) -> bool:
    """True when the lines are within max_dz of each other in height at some crossing point."""
    points = shapely.get_parts(shapely.intersection(shapely.force_2d(a), shapely.force_2d(b)))
    for p in points:
        if p.geom_type != "Point":
            return True  # overlapping collinear stretch: same road
        za = a.interpolate(a.project(p)).z
        zb = b.interpolate(b.project(p)).z
        if abs(za - zb) < max_dz:
            return True
    return False


def intersection_lanes(graph: LaneGraph, nodes: UnionFind, crossing: dict[int, set[int]],
                       signal_lanes: set[int], config: NetworkConfig) -> set[int]:
    """WOMD lanes inside intersections: signalised or crossing lanes, short lanes branching off with them, and
    lanes that start and end in the same junction.

    Lanes with no kept entry or no kept exit are left out: a junction connection needs an edge on both sides.
    """
    inside = {lid for lid in graph.polylines if lid in signal_lanes or crossing.get(lid)}
    short = {lid for lid, p in graph.polylines.items() if polyline_length(p) <= config.max_connector_length_m}
    changed = True
    while changed:
        starts = {nodes.find((lid, START)) for lid in inside}
        # A branch point where one branch enters an intersection is that intersection's entry: its other
        # short branches (right turns beside crossing lanes) are movements through the junction too.
        grown = {lid for lid in short - inside if nodes.find((lid, START)) in starts}
        kept = {lid for lid in inside | grown if graph.entries(lid) and graph.exits(lid)}
        # A lane of any length from a junction's node back to it (from the fork at its entry to the merge at
        # its exit, beside the crossing lanes) is a movement through it: as an edge, the junction would swallow it.
        junction_of = {nodes.find((lid, side)): k for k, cluster in enumerate(junction_clusters(kept, nodes, crossing))
                       for lid in cluster for side in (START, END)}
        kept |= {lid for lid in set(graph.polylines) - kept if graph.entries(lid) and graph.exits(lid)
                 and junction_of.get(nodes.find((lid, START)), -1) == junction_of.get(nodes.find((lid, END)), -2)}
        changed = kept != inside
        inside = kept
    return inside


def junction_clusters(inside: set[int], nodes: UnionFind, crossing: dict[int, set[int]]) -> list[frozenset[int]]:
    """Intersection lanes grouped into junctions: lanes sharing a node or crossing each other, (K,) sets."""
    clusters = UnionFind(inside)
    by_node: dict[object, int] = {}
    for lid in sorted(inside):
        for side in (START, END):
            root = nodes.find((lid, side))
            if root in by_node:
                clusters.union(by_node[root], lid)
            else:
                by_node[root] = lid
        for other in crossing.get(lid, ()):
            if other in inside:
                clusters.union(lid, other)
    return sorted((frozenset(g) for g in clusters.groups()), key=min)
