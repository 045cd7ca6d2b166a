"""Logged vehicles → SUMO routes: map matching, departure state, route extension, .rou.xml.

Map matching uses `sumolib.route.mapTrace` on a net read WITHOUT internal edges (with them it
picks junction-internal edges and the routes look disconnected), then checks that every pair of
consecutive edges is connected in the net, filling short gaps with the shortest path. Each
vehicle departs at its first valid step at or after the current time, on the lane and at the
position (SUMO positions the front bumper) and speed of the log.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from xml.sax.saxutils import quoteattr

import numpy as np
import shapely
import sumolib
from sumolib.route import mapTrace

from converters.agents import AgentPlan
from converters.womd.types import Scenario


@dataclass(frozen=True)
class RouteConfig:
    search_radius_m: float = field(default=4.0, metadata={
        "help": "map matching: candidate lanes this close to a point"})
    trace_stride: int = field(default=5, metadata={"help": "map matching: use every n-th logged position (10 Hz)"})
    max_heading_diff_deg: float = field(default=60.0, metadata={
        "help": "map matching: a lane is a candidate only where its direction is this close to the vehicle's"})
    fill_gaps_m: float = field(default=150.0, metadata={"help": "map matching: bridge gaps up to this route length"})
    extend_m: float = field(default=200.0, metadata={
        "help": "continue each route past its last logged edge by about this far, straightest way first"})
    driver_sigma: float = field(default=0.0, metadata={
        "help": "Krauss driver imperfection of the background vehicles (0: reproducible branches)"})
    min_gap_m: float = field(default=2.0, metadata={"help": "SUMO minGap of the background vehicles"})

    def __post_init__(self) -> None:
        if self.search_radius_m <= 0 or self.trace_stride < 1 or self.fill_gaps_m < 0 or self.extend_m < 0:
            raise ValueError("RouteConfig: search_radius_m > 0, trace_stride >= 1, fill_gaps_m and extend_m >= 0")
        if not 0.0 <= self.driver_sigma <= 1.0 or self.min_gap_m < 0:
            raise ValueError("RouteConfig: driver_sigma must be in [0, 1] and min_gap_m >= 0")


@dataclass(frozen=True)
class VehicleRoute:
    """A routed vehicle as written to the .rou.xml."""

    index: int
    track_id: int
    sumo_id: str
    edges: tuple[str, ...]
    logged_edges: int  # leading edges of `edges` that follow the log (the rest is the extension)
    visited_edges: int  # edges the log visits from the departure; > logged_edges where SUMO cannot follow
    depart_step: int
    depart_lane: int
    depart_pos: float
    depart_speed: float
    length: float
    width: float
    height: float
    speed_factor: float  # logged top speed over the route's speed limits: drivers who speed keep doing so
    inside_junction: bool = False  # its log begins inside a junction: it departs at the end of the lane before


# Map matching: candidate lanes of a trace point at most this much farther from it than its nearest lane.
_CLOSER_M = 1.0
# A vehicle's front may stand this far past the end of its lane (over the stop line) and still depart there.
_NOSE_OVER_STOP_LINE_M = 3.0
# A vehicle whose log begins inside a junction, at most this far past the end of the lane it came from, and
# this close to that lane's connection through the junction.
_INSIDE_JUNCTION_M = 100.0
_ENTRY_M = 3.0
_TAIL_STEPS = 50  # a log ending inside a junction: its last 5 s at most decide the turn it takes
_EXIT_ALONG_M = 20.0  # ... compared with each connection and the first metres of the lane it leads to


class RouteError(ValueError):
    """A vehicle that cannot be routed; the message is the reason written to the report."""


def _dedupe(edges: list) -> list:
    return [e for i, e in enumerate(edges) if i == 0 or e is not edges[i - 1]]


def connect(net: sumolib.net.Net, edges: list, max_gap_m: float) -> list:
    """Make consecutive edges connected, bridging gaps by shortest paths; RouteError if impossible."""
    out = [edges[0]]
    for edge in edges[1:]:
        prev = out[-1]
        if edge in prev.getOutgoing():
            out.append(edge)
            continue
        path, _ = net.getShortestPath(prev, edge, maxCost=max_gap_m + prev.getLength() + edge.getLength())
        if path is None:
            raise RouteError(f"route not connected: no path from edge {prev.getID()} to {edge.getID()}")
        out.extend(path[1:])
    return out


def _heading(edge, at_end: bool) -> float:
    shape = edge.getShape()
    (x0, y0), (x1, y1) = (shape[-2], shape[-1]) if at_end else (shape[0], shape[1])
    return math.atan2(y1 - y0, x1 - x0)


def extend(edges: list, length_m: float, vclass: str = "passenger") -> list:
    """Continue a route past its last edge along the straightest outgoing edges, for about ``length_m``."""
    out = list(edges)
    seen = {e.getID() for e in out}
    travelled = 0.0
    while travelled < length_m:
        last = out[-1]
        h = _heading(last, at_end=True)
        options = [e for e in last.getOutgoing() if e.allows(vclass) and e.getID() not in seen]
        if not options:
            break
        nxt = min(options, key=lambda e: abs(math.remainder(_heading(e, at_end=False) - h, math.tau)))
        out.append(nxt)
        seen.add(nxt.getID())
        travelled += nxt.getLength()
    return out


class LaneIndex:
    """Segments of every passenger lane of a net, for vectorised candidate look-ups.

    sumolib's per-lane geometry is pure Python; looking up the candidates of all trace points of all
    vehicles at once through a shapely tree is ~50x faster.
    """

    def __init__(self, net: sumolib.net.Net) -> None:
        starts, ends, edge_ids = [], [], []
        self.edges: list[str] = []
        for edge in net.getEdges(withInternal=False):
            for lane in edge.getLanes():
                if not lane.allows("passenger"):
                    continue
                shape = np.asarray(lane.getShape(), np.float64)[:, :2]
                starts.append(shape[:-1])
                ends.append(shape[1:])
                edge_ids.append(np.full(len(shape) - 1, len(self.edges)))
            self.edges.append(edge.getID())
        self.start = np.concatenate(starts)
        self.end = np.concatenate(ends)
        self.edge = np.concatenate(edge_ids)
        d = self.end - self.start
        self.heading = np.arctan2(d[:, 1], d[:, 0])
        self.tree = shapely.STRtree(shapely.linestrings(np.stack([self.start, self.end], axis=1)))

    def candidates(self, xy: np.ndarray, heading: np.ndarray, radius: float, max_dh_rad: float) -> list[list[str]]:
        """(P, 2) points, (P,) headings → per point, the edges with a lane within ``radius`` in that heading,
        nearest first, leaving out those more than `_CLOSER_M` farther than the nearest (a point on one lane
        is not a candidate of the parallel lane beside it, which map matching would otherwise pick as well)."""
        points = shapely.points(xy)
        pts, seg = self.tree.query(points, predicate="dwithin", distance=radius)
        dh = np.abs(np.remainder(self.heading[seg] - heading[pts] + np.pi, 2 * np.pi) - np.pi)
        pts, seg = pts[dh <= max_dh_rad], seg[dh <= max_dh_rad]
        dist = shapely.distance(points[pts], self.tree.geometries[seg])
        nearest = np.full(len(xy), np.inf)
        np.minimum.at(nearest, pts, dist)
        out: list[list[str]] = [[] for _ in range(len(xy))]
        for k in np.lexsort((dist, pts)).tolist():
            p, name = int(pts[k]), self.edges[self.edge[seg[k]]]
            if dist[k] <= nearest[p] + _CLOSER_M and name not in out[p]:
                out[p].append(name)
        return out


def front_of(t, i: int, k: int) -> tuple[float, float]:
    """Front-bumper centre of track i at step k (what SUMO positions)."""
    half, heading = 0.5 * float(t.length[i, k]), float(t.heading[i, k])
    return float(t.x[i, k]) + half * math.cos(heading), float(t.y[i, k]) + half * math.sin(heading)


def _on_edges(edges: list, front: tuple[float, float]) -> bool:
    """The point lies on a lane of one of ``edges``."""
    return any(lane.getClosestLanePosAndDist(front)[1] <= 0.5 * lane.getWidth() + 0.5
               for edge in edges for lane in edge.getLanes())


def _entry_edge(first, front: tuple[float, float]):
    """The edge a vehicle came from when its front lies inside the junction before route edge ``first``: the
    incoming edge whose connection into ``first`` passes within `_ENTRY_M` of it; None when the front is on
    ``first`` or none passes near."""
    best, best_d = None, _ENTRY_M
    point = shapely.Point(front)
    if _on_edges([first], front):
        return None  # on it already
    for edge, connections in first.getIncoming().items():
        for con in connections:
            d = shapely.distance(_connection_curve(con, 0.0), point)
            if d < best_d:
                best, best_d = edge, d
    return best


def _exit_edge(last, fronts: list[tuple[float, float]], vclass: str = "passenger"):
    """The edge a vehicle turns into when its log ends inside the junction after route edge ``last``: the
    outgoing edge whose connection passes nearest to those logged fronts (mean within `_ENTRY_M`), else None."""
    points = shapely.points(np.asarray(fronts))
    best, best_d = None, _ENTRY_M
    for edge, connections in last.getOutgoing().items():
        if not edge.allows(vclass):
            continue
        for con in connections:
            d = float(shapely.distance(_connection_curve(con, _EXIT_ALONG_M), points).mean())
            if d < best_d:
                best, best_d = edge, d
    return best


def _past_end(t, i: int, steps: np.ndarray, last) -> list[tuple[float, float]]:
    """The fronts logged after the vehicle left route edge ``last`` through its end, up to `_TAIL_STEPS`."""
    out = []
    for k in steps[::-1][:_TAIL_STEPS].tolist():
        front = front_of(t, i, k)
        if _on_edges([last], front):
            break
        lane = min(last.getLanes(), key=lambda la: la.getClosestLanePosAndDist(front)[1])
        if lane.getClosestLanePosAndDist(front)[0] >= lane.getLength() - 0.5:
            out.append(front)
    return out


def _connection_curve(con, along_m: float) -> shapely.LineString:
    """A connection drawn as the quadratic curve its two lanes' directions span, and its to-lane's first
    ``along_m`` metres."""
    a, b = con.getFromLane().getShape(), con.getToLane().getShape()
    p0, p1, p2 = np.array(a[-1][:2]), np.array(b[0][:2]), np.array(b[1][:2]) if len(b) > 1 else None
    d0 = p0 - np.array(a[-2][:2]) if len(a) > 1 else np.zeros(2)
    control = _corner(p0, d0, p1, p1 - p2 if p2 is not None else np.zeros(2))
    u = np.linspace(0.0, 1.0, 17)[:, None]
    curve = (1 - u) ** 2 * p0 + 2 * (1 - u) * u * control + u ** 2 * p1
    after = np.asarray(b)[:, :2]
    keep = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(after, axis=0).T))]) <= along_m
    return shapely.LineString(np.vstack([curve, after[keep]]))


def _corner(p0: np.ndarray, d0: np.ndarray, p1: np.ndarray, d1: np.ndarray) -> np.ndarray:
    """Where the line through p0 along d0 meets the line through p1 along d1 (the midpoint where they do not)."""
    m = np.column_stack([d0, -d1])
    if abs(np.linalg.det(m)) < 1e-9:
        return 0.5 * (p0 + p1)
    u, v = np.linalg.solve(m, p1 - p0)
    return p0 + u * d0 if u > 0 and v > 0 else 0.5 * (p0 + p1)


def _departure(t, i: int, steps: np.ndarray, edges: list) -> tuple[int, int, int, float, bool]:
    """(step, route edge index, lane index, position, inside a junction) where the vehicle enters SUMO: its
    first logged step.

    On a lane of its route: there. Inside a junction (SUMO cannot insert on junction-internal lanes): at the
    end of the lane it came from (the co-simulation moves it to its logged pose at once; plain sumo has it
    that far behind). A vehicle on neither departs at its first later step on a route lane.
    """
    for n, k in enumerate(steps.tolist()):
        front = front_of(t, i, k)
        inside = None
        for j in range(min(3, len(edges))):
            for lane in edges[j].getLanes():
                if not lane.allows("passenger"):
                    continue
                pos, dist = lane.getClosestLanePosAndDist(front)
                if 0.0 < pos < lane.getLength() and dist <= 0.5 * lane.getWidth() + 0.5:
                    return k, j, lane.getIndex(), pos, False
                if pos >= lane.getLength() and dist <= _NOSE_OVER_STOP_LINE_M:
                    # Queued with its nose over the stop line, where the junction begins.
                    return k, j, lane.getIndex(), lane.getLength() - 0.1, False
                past = pos >= lane.getLength() - 0.5 and dist <= _INSIDE_JUNCTION_M and j + 1 < len(edges)
                if n == 0 and past and (inside is None or dist < inside[3]):
                    inside = (k, j, lane.getIndex(), dist, lane.getLength() - 0.1)
        if inside is not None:
            return inside[0], inside[1], inside[2], inside[4], True
    raise RouteError("never on a lane of its route, nor inside a junction just after one")


def match_vehicle(scenario: Scenario, plan: AgentPlan, net: sumolib.net.Net, lanes: LaneIndex,
                  config: RouteConfig) -> VehicleRoute:
    """Route one vehicle; raises RouteError with the reason when it cannot be routed.

    The whole valid trace (history included) is matched, then the route starts at the edge the vehicle
    is on at its departure step. Where the log changes between lanes that SUMO does not connect, the
    route keeps the connected part that contains the departure and continues from there
    (``logged_edges`` < the edges the log visits; the report counts those vehicles apart).
    """
    t, i = scenario.tracks, plan.index
    steps = np.flatnonzero(t.valid[i])
    picked = np.union1d(steps[:: config.trace_stride], [steps[-1], plan.depart_step])
    xy = np.stack([t.x[i, picked], t.y[i, picked]], axis=1)
    found = lanes.candidates(xy, t.heading[i, picked].astype(np.float64), config.search_radius_m,
                             math.radians(config.max_heading_diff_deg))
    trace, vias, trace_steps = [], {}, []
    for k, point, candidates in zip(picked.tolist(), xy.tolist(), found, strict=True):
        if candidates:
            vias[len(trace)] = candidates
            trace.append(tuple(point))
            trace_steps.append(k)
    if not any(k >= plan.depart_step for k in trace_steps):
        raise RouteError(f"no SUMO lane within {config.search_radius_m} m of its trace in its heading")
    # Candidates come from lanes (not edge centre lines, which lie metres from the outer lanes of a wide
    # edge) and agree with the vehicle's heading; points inside junctions have none and are bridged.
    indices: list[int | None] = []
    matched = list(mapTrace(trace, net, config.search_radius_m, fillGaps=config.fill_gaps_m, vClass="passenger",
                            vias=vias, resultIndices=indices))
    if not matched:
        raise RouteError("map matching found no consistent edge sequence")
    at_depart = next((j for j, k in enumerate(trace_steps) if k >= plan.depart_step and j < len(indices)
                      and indices[j] is not None), None)
    if at_depart is None:
        raise RouteError("map matching lost the vehicle at its departure")
    # From the edge before the one matched at the departure: a vehicle inside a junction came from there.
    from_depart = _dedupe(matched[max(indices[at_depart] - 1, 0):])
    edges = _connected_run(net, from_depart, config.fill_gaps_m)
    visited = len(from_depart)
    logged = len(edges)
    tail = _past_end(t, i, steps, edges[-1])
    turn = _exit_edge(edges[-1], tail) if tail else None  # its log ends inside the junction: the turn it took
    edges = extend([*edges, turn] if turn is not None else edges, config.extend_m)
    k0 = int(steps[steps >= plan.depart_step][0])
    front = front_of(t, i, k0)
    for j in range(min(2, logged)):  # its log begins inside the junction before route edge j: it came from there
        entry = _entry_edge(edges[j], front) if not _on_edges(edges[:j], front) else None
        if entry is not None:
            edges, logged, visited = [entry, *edges[j:]], logged - j + 1, visited - j + 1
            break
    s, start, lane, pos, inside = _departure(t, i, steps[steps >= plan.depart_step], edges[:logged])
    edges, logged, visited = edges[start:], logged - start, visited - start
    speed = np.hypot(t.vx[i, steps], t.vy[i, steps])
    limit = min(e.getSpeed() for e in edges[:logged])
    factor = float(np.clip(1.05 * speed.max() / limit, 1.0, 2.0))
    # SUMO refuses a departure faster than the first lane allows for this vehicle.
    depart_speed = min(float(np.hypot(t.vx[i, s], t.vy[i, s])), 0.999 * factor * edges[0].getLanes()[lane].getSpeed())
    return VehicleRoute(
        index=i, track_id=plan.track_id, sumo_id=f"veh{plan.track_id}", edges=tuple(e.getID() for e in edges),
        logged_edges=logged, visited_edges=visited, depart_step=s, depart_lane=lane, depart_pos=pos,
        depart_speed=depart_speed,
        length=float(np.median(t.length[i, steps])), width=float(np.median(t.width[i, steps])),
        height=float(np.median(t.height[i, steps])), speed_factor=factor, inside_junction=inside,
    )


def _connected_run(net: sumolib.net.Net, edges: list, max_gap_m: float) -> list:
    """The longest prefix of ``edges`` that `connect` can make into a connected route."""
    for end in range(len(edges), 0, -1):
        try:
            return connect(net, edges[:end], max_gap_m)
        except RouteError:
            continue
    return edges[:1]


def routes_xml(routes: list[VehicleRoute], dt: float, config: RouteConfig) -> str:
    """The .rou.xml text: one vType per vehicle (its logged size), vehicles sorted by departure.

    Departures are written one step early (see `converters.convert`): at SUMO time k * dt a vehicle
    stands where the log has it at step k. Every vehicle is inserted at its logged step and place, even
    close to others or behind a light held red (insertionChecks none): where SUMO's traffic does not
    follow the log, that can be a collision SUMO reports, never a vehicle left pending. One whose log
    begins inside a junction departs a step earlier still, at the end of the lane before it, so that the
    co-simulation can move it to its logged place by its first logged step.
    """
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             '<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
             'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">']
    for r in sorted(routes, key=lambda r: (r.depart_step, r.sumo_id)):
        lines.append(f'    <vType id="{r.sumo_id}_type" vClass="passenger" length="{r.length:.3f}" '
                     f'width="{r.width:.3f}" height="{r.height:.3f}" minGap="{config.min_gap_m:.2f}" '
                     f'sigma="{config.driver_sigma:.2f}" speedFactor="{r.speed_factor:.3f}" speedDev="0"/>')
    for r in sorted(routes, key=lambda r: (r.depart_step - r.inside_junction, r.sumo_id)):  # SUMO skips unsorted
        lines.append(f'    <vehicle id={quoteattr(r.sumo_id)} type="{r.sumo_id}_type" '
                     f'depart="{(r.depart_step - 1 - r.inside_junction) * dt:.2f}" departLane="{r.depart_lane}" '
                     f'departPos="{r.depart_pos:.3f}" departSpeed="{r.depart_speed:.3f}" insertionChecks="none">')
        lines.append(f'        <route edges="{" ".join(r.edges)}"/>')
        lines.append('    </vehicle>')
    lines.append('</routes>')
    return "\n".join(lines) + "\n"
