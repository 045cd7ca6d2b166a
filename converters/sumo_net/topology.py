"""The SUMO network plan: nodes, edges and lane-to-lane connections derived from the WOMD lane graph.

Pure data, no files: `plan_network` decides which WOMD lanes are edges and which are junction
connections, where the nodes are, and which WOMD links every SUMO connection stands for.
"""

from __future__ import annotations

import itertools
from collections import defaultdict
from dataclasses import dataclass

import numpy as np
import shapely

from converters.sumo_net.config import NetworkConfig
from converters.sumo_net.graph import LaneGraph, UnionFind, dedup_points, lane_graph
from converters.sumo_net.intersections import (
    END,
    START,
    crossings,
    intersection_lanes,
    junction_clusters,
    lane_end_nodes,
)
from converters.sumo_net.segments import EdgeGroup, Piece, edge_groups, ungroup
from converters.womd.types import Scenario

PieceEnd = tuple[int, int, int]  # (WOMD lane, piece index, START or END)


@dataclass(frozen=True)
class NodeSpec:
    id: str
    xyz: tuple[float, float, float]
    type: str  # SUMO node type: priority, traffic_light, allway_stop, priority_stop
    junction_lanes: frozenset[int]  # WOMD intersection lanes whose connections this junction holds
    shape: np.ndarray | None = None  # (Q, 3) junction outline; None lets netconvert compute it


@dataclass(frozen=True)
class EdgeSpec:
    group: EdgeGroup
    from_node: str
    to_node: str
    priority: int


@dataclass(frozen=True)
class ConnectionSpec:
    """A SUMO lane-to-lane connection; shape (Q, 3) follows the WOMD lanes `via` inside a junction."""

    from_edge: str
    from_lane: int
    to_edge: str
    to_lane: int
    via: tuple[int, ...]  # WOMD intersection lanes driven through, in order
    links: tuple[tuple[int, int], ...]  # WOMD (lane, exit lane) links this connection stands for
    shape: np.ndarray | None

    @property
    def key(self) -> tuple[str, int, str, int]:
        return self.from_edge, self.from_lane, self.to_edge, self.to_lane


@dataclass(frozen=True)
class NetPlan:
    scenario_id: str
    graph: LaneGraph
    nodes: tuple[NodeSpec, ...]
    edges: tuple[EdgeSpec, ...]
    connections: tuple[ConnectionSpec, ...]
    lane_pieces: dict[int, tuple[tuple[str, int], ...]]  # normal WOMD lane → its SUMO (edge, lane index), in order
    intersection_lanes: frozenset[int]
    signal_lanes: frozenset[int]
    dropped_lanes: dict[int, str]
    dropped_links: tuple[tuple[int, int, str], ...]
    ungrouped_neighbour_sets: int
    crossings_outside_junctions: int


def plan_network(scenario: Scenario, config: NetworkConfig) -> NetPlan:
    """Decide the SUMO structure of a scenario's map (see the module docstring)."""
    graph = lane_graph(scenario, config)
    base = lane_end_nodes(graph, config)
    cross = crossings(graph, config)
    signal = {int(x) for x in scenario.signals.lane_ids} & set(graph.polylines)
    inside = intersection_lanes(graph, base, cross, signal, config)
    dropped = dict(graph.dropped_lanes)
    absorbed: set[tuple[int, int]] = set()  # (lane, piece index) of short pieces that lie within one node
    for _ in range(20):  # each round resolves the loops it finds; a few rounds suffice
        clusters = junction_clusters(inside, base, cross)
        normal = set(graph.polylines) - inside - set(dropped)
        groups, pieces, broken = edge_groups(scenario, graph, normal, config)
        groups = _ungroup_across_junctions(groups, pieces, base, clusters)
        groups, pieces = _absorb(groups, pieces, absorbed)
        nodes = _piece_nodes(base, graph, pieces, groups, clusters, inside)
        loops = [g for g in groups if nodes.find(_start(g)) == nodes.find(_end(g))]
        if not loops:
            break
        in_junction = {nodes.find((lid, 0, START)) for c in clusters for lid in c}
        for g in loops:
            for p in g.pieces:
                if len(pieces[p.lane]) > 1:
                    absorbed.add((p.lane, p.k))  # a piece between two cuts that one node holds: drop the piece
                elif nodes.find(_start(g)) in in_junction and graph.entries(p.lane) and graph.exits(p.lane):
                    inside.add(p.lane)
                else:
                    dropped[p.lane] = "starts and ends at the same node (loop)"
    else:
        raise RuntimeError("lane loops did not resolve")  # unreachable for finite maps; guards the loop cap

    node_specs, node_id = _node_specs(scenario, graph, nodes, pieces, clusters, signal)
    stopped = {lid for sign in scenario.stop_signs.values() for lid in sign.lanes}
    edge_specs = tuple(
        EdgeSpec(g, node_id[nodes.find(_start(g))], node_id[nodes.find(_end(g))],
                 priority=1 if any(p.lane in stopped for p in g.pieces) else 2)
        for g in groups)
    place = {(p.lane, p.k): (g.id, i) for g in groups for i, p in enumerate(g.pieces)}
    connections, duplicate_links = _connections(graph, pieces, place, inside, config)
    lane_map = {lid: tuple(place[(lid, p.k)] for p in ps) for lid, ps in pieces.items()}
    outside = sum(1 for lid, others in cross.items() for o in others if lid < o and not {lid, o} <= inside)
    return NetPlan(scenario.scenario_id, graph, node_specs, edge_specs, connections, lane_map,
                   frozenset(inside), frozenset(signal), dropped, graph.dropped_links + duplicate_links,
                   broken, outside)


def _absorb(groups: list[EdgeGroup], pieces: dict[int, list[Piece]], absorbed: set[tuple[int, int]]
            ) -> tuple[list[EdgeGroup], dict[int, list[Piece]]]:
    """Leave out the absorbed pieces (and edges made only of them)."""
    if not absorbed:
        return groups, pieces
    kept = [g for g in groups if not any((p.lane, p.k) in absorbed for p in g.pieces)]
    out = {lid: [p for p in ps if (lid, p.k) not in absorbed] for lid, ps in pieces.items()}
    return kept, {lid: ps for lid, ps in out.items() if ps}


def _ungroup_across_junctions(groups: list[EdgeGroup], pieces: dict[int, list[Piece]], base: UnionFind,
                              clusters: list[frozenset[int]]) -> list[EdgeGroup]:
    """Split multi-lane edges whose lanes would not all start (or all end) at the same junction.

    Sharing a node with a lane that enters a junction would pull the other lanes' cut points into that
    junction too (and make loops of their next pieces).
    """
    junction_of = {base.find((lid, side)): k for k, c in enumerate(clusters) for lid in c for side in (START, END)}

    def at(p: Piece, side: int) -> int:
        is_end = p.k == 0 if side == START else p.k == len(pieces[p.lane]) - 1
        return junction_of.get(base.find((p.lane, side)), -1) if is_end else -1

    out = []
    for g in groups:
        mixed = len(g.pieces) > 1 and any(len({at(p, side) for p in g.pieces}) > 1 for side in (START, END))
        out += ungroup(g, pieces) if mixed else [g]
    return out


def _start(g: EdgeGroup) -> PieceEnd:
    return g.pieces[0].lane, g.pieces[0].k, START


def _end(g: EdgeGroup) -> PieceEnd:
    return g.pieces[0].lane, g.pieces[0].k, END


def _piece_nodes(base: UnionFind, graph: LaneGraph, pieces: dict[int, list[Piece]], groups: list[EdgeGroup],
                 clusters: list[frozenset[int]], inside: set[int]) -> UnionFind:
    """Union-find over piece ends: lane-end nodes, consecutive pieces, an edge's lanes, a junction's lanes."""
    def lane_end(lid: int, side: int) -> PieceEnd:
        if lid in pieces:
            return (lid, pieces[lid][0].k, START) if side == START else (lid, pieces[lid][-1].k, END)
        return lid, 0, side

    nodes = UnionFind()
    for members in base.groups():
        kept = [lane_end(lid, side) for lid, side in members if lid in pieces or lid in inside]
        for key in kept:
            nodes.union(kept[0], key)
    for lid, ps in pieces.items():
        for prev, p in itertools.pairwise(ps):
            nodes.union((lid, prev.k, END), (lid, p.k, START))
    for g in groups:
        for p in g.pieces[1:]:
            nodes.union(_start(g), (p.lane, p.k, START))
            nodes.union(_end(g), (p.lane, p.k, END))
    for cluster in clusters:
        first = (min(cluster), 0, START)
        for lid in cluster:
            nodes.union(first, (lid, 0, START))
            nodes.union(first, (lid, 0, END))
    return nodes


def _node_specs(scenario: Scenario, graph: LaneGraph, nodes: UnionFind, pieces: dict[int, list[Piece]],
                clusters: list[frozenset[int]], signal: set[int]) -> tuple[tuple[NodeSpec, ...], dict]:
    """One NodeSpec per node root (junctions first, named J<k>; plain nodes n<k>) and root → node id."""
    points: dict[object, list[np.ndarray]] = defaultdict(list)
    for ps in pieces.values():
        for p in ps:
            points[nodes.find((p.lane, p.k, START))].append(p.polyline[0])
            points[nodes.find((p.lane, p.k, END))].append(p.polyline[-1])
    stopped = {lid for sign in scenario.stop_signs.values() for lid in sign.lanes}
    specs, ids = [], {}
    for k, cluster in enumerate(clusters):
        root = nodes.find((min(cluster), 0, START))
        ends = [graph.polylines[lid][i] for lid in cluster for i in (0, -1)]
        approaches = {e for lid in cluster for e in graph.entries(lid) if e not in cluster}
        if cluster & signal:
            kind = "traffic_light"
        elif approaches and approaches <= stopped | cluster:
            kind = "allway_stop"
        elif (approaches | cluster) & stopped:
            kind = "priority_stop"
        else:
            kind = "priority"
        ids[root] = f"J{k}"
        outline = _outline([graph.polylines[lid] for lid in cluster], 0.3)
        specs.append(NodeSpec(f"J{k}", _mean(ends), kind, cluster, outline))
    for root, pts in sorted(points.items(), key=lambda item: tuple(np.mean(item[1], axis=0))):
        if root not in ids:
            ids[root] = f"n{len(ids) - len(clusters)}"
            specs.append(NodeSpec(ids[root], _mean(pts), "priority", frozenset(), _outline([np.vstack(pts)], 0.05)))
    return tuple(specs), ids


def _outline(polylines: list[np.ndarray], margin_m: float) -> np.ndarray:
    """Outline of a node: its lanes (or lane end points) grown by margin_m, holes filled → (Q, 3) ring.

    netconvert cuts lanes where they enter a node's outline: an outline that hugs the WOMD lanes keeps
    the approach lanes whole (a convex hull would swallow curved approaches)."""
    pts = np.vstack([np.reshape(p, (-1, 3)) for p in polylines])
    geoms = [shapely.LineString(p[:, :2]) if len(p) > 1 else shapely.Point(p[0, :2])
             for p in (np.reshape(q, (-1, 3)) for q in polylines)]
    area = shapely.union_all([g.buffer(margin_m, quad_segs=2) for g in geoms])
    if area.geom_type != "Polygon":
        area = area.convex_hull
    ring = np.asarray(shapely.simplify(area, 0.02).exterior.coords)
    return np.column_stack([ring, np.full(len(ring), pts[:, 2].mean())])


def _mean(points: list[np.ndarray]) -> tuple[float, float, float]:
    m = np.mean(np.asarray(points), axis=0)
    return float(m[0]), float(m[1]), float(m[2])


def _connections(graph: LaneGraph, pieces: dict[int, list[Piece]], place: dict[tuple[int, int], tuple[str, int]],
                 inside: set[int], config: NetworkConfig
                 ) -> tuple[tuple[ConnectionSpec, ...], tuple[tuple[int, int, str], ...]]:
    """Lane-to-lane connections: between a lane's pieces, along direct links, and through junction lanes.

    Returns the connections and the WOMD links left out because another path already joins the same two
    SUMO lanes (SUMO allows one connection per lane pair).
    """
    out: dict[tuple[str, int, str, int], ConnectionSpec] = {}
    duplicates: list[tuple[int, int, str]] = []

    def add(spec: ConnectionSpec) -> None:
        if spec.key in out:
            duplicates.extend((a, b, f"SUMO lanes {spec.key} already joined through lanes {out[spec.key].via}")
                              for a, b in spec.links if (a, b) not in out[spec.key].links)
            return
        out[spec.key] = spec

    for lid, ps in pieces.items():
        for prev, p in itertools.pairwise(ps):
            add(ConnectionSpec(*place[(lid, prev.k)], *place[(lid, p.k)], (), (), None))
    for lid in sorted(pieces):
        src = place[(lid, pieces[lid][-1].k)]
        for path in _paths(graph, lid, set(pieces), inside, config.max_path_lanes):
            dst = place[(path[-1], pieces[path[-1]][0].k)]
            via = tuple(path[1:-1])
            shape = dedup_points(np.vstack([graph.polylines[v] for v in via])) if via else None
            add(ConnectionSpec(*src, *dst, via, tuple(itertools.pairwise(path)), shape))
    return tuple(out.values()), tuple(duplicates)


def _paths(graph: LaneGraph, start: int, normal: set[int], inside: set[int], max_via: int) -> list[list[int]]:
    """WOMD lane sequences start → (intersection lanes)* → normal lane, at most max_via lanes between."""
    found: list[list[int]] = []
    stack = [[start]]
    while stack:
        path = stack.pop()
        for nxt in graph.exits(path[-1]):
            if nxt in normal:
                found.append([*path, nxt])
            elif nxt not in path and len(path) <= max_via:
                stack.append([*path, nxt])
    return sorted(found)
