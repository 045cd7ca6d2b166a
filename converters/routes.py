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


# A vehicle's front may stand this far past the end of its lane (over the stop line) and still depart there.
_NOSE_OVER_STOP_LINE_M = 3.0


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
        """(P, 2) points, (P,) headings → per point, the edges with a lane within ``radius`` in that heading."""
        pts, seg = self.tree.query(shapely.points(xy), predicate="dwithin", distance=radius)
        dh = np.abs(np.remainder(self.heading[seg] - heading[pts] + np.pi, 2 * np.pi) - np.pi)
        keep = dh <= max_dh_rad
        out: list[list[str]] = [[] for _ in range(len(xy))]
        for p, e in zip(pts[keep].tolist(), self.edge[seg[keep]].tolist(), strict=True):
            name = self.edges[e]
            if name not in out[p]:
                out[p].append(name)
        return out


def _departure(t, i: int, steps: np.ndarray, edges: list) -> tuple[int, int, int, float]:
    """(step, route edge index, lane index, position) of the vehicle's first state on a route lane.

    SUMO cannot insert vehicles on junction-internal lanes: a vehicle inside a junction at the current
    time departs at its first later step where its front bumper lies on a lane of its route.
    """
    for k in steps.tolist():
        length, heading = float(t.length[i, k]), float(t.heading[i, k])
        front = (t.x[i, k] + 0.5 * length * math.cos(heading), t.y[i, k] + 0.5 * length * math.sin(heading))
        for j in range(min(3, len(edges))):
            for lane in edges[j].getLanes():
                if not lane.allows("passenger"):
                    continue
                pos, dist = lane.getClosestLanePosAndDist(front)
                if 0.0 < pos < lane.getLength() and dist <= 0.5 * lane.getWidth() + 0.5:
                    return k, j, lane.getIndex(), pos
                if pos >= lane.getLength() and dist <= _NOSE_OVER_STOP_LINE_M:
                    # Queued with its nose over the stop line, where the junction begins.
                    return k, j, lane.getIndex(), lane.getLength() - 0.1
    raise RouteError("never on a lane of its route (inside junctions for all its logged steps)")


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
    from_depart = _dedupe(matched[indices[at_depart]:])
    edges = _connected_run(net, from_depart, config.fill_gaps_m)
    visited = len(from_depart)
    logged = len(edges)
    edges = extend(edges, config.extend_m)
    s, start, lane, pos = _departure(t, i, steps[steps >= plan.depart_step], edges[:logged])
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
        height=float(np.median(t.height[i, steps])), speed_factor=factor,
    )


def _connected_run(net: sumolib.net.Net, edges: list, max_gap_m: float) -> list:
    """The longest prefix of ``edges`` that `connect` can make into a connected route."""
    for end in range(len(edges), 0, -1):
        try:
            return connect(net, edges[:end], max_gap_m)
        except RouteError:
            continue
    return edges[:1]


def routes_xml(routes: list[VehicleRoute], dt: float, config: RouteConfig, begin_step: int) -> str:
    """The .rou.xml text: one vType per vehicle (its logged size), vehicles sorted by departure.

    Departures are written one step early (see `converters.convert`): at SUMO time k * dt a vehicle
    stands where the log has it at step k. Vehicles present at the current step (``begin_step``) are
    inserted exactly where the log has them,
    even close together (insertionChecks none); later ones use SUMO's checks and wait if SUMO's own
    traffic, which no longer follows the log, occupies their place.
    """
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             '<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
             'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">']
    for r in sorted(routes, key=lambda r: (r.depart_step, r.sumo_id)):
        lines.append(f'    <vType id="{r.sumo_id}_type" vClass="passenger" length="{r.length:.3f}" '
                     f'width="{r.width:.3f}" height="{r.height:.3f}" minGap="{config.min_gap_m:.2f}" '
                     f'sigma="{config.driver_sigma:.2f}" speedFactor="{r.speed_factor:.3f}" speedDev="0"/>')
    for r in sorted(routes, key=lambda r: (r.depart_step, r.sumo_id)):
        checks = ' insertionChecks="none"' if r.depart_step == begin_step else ""
        lines.append(f'    <vehicle id={quoteattr(r.sumo_id)} type="{r.sumo_id}_type" '
                     f'depart="{(r.depart_step - 1) * dt:.2f}" departLane="{r.depart_lane}" '
                     f'departPos="{r.depart_pos:.3f}" departSpeed="{r.depart_speed:.3f}"{checks}>')
        lines.append(f'        <route edges="{" ".join(r.edges)}"/>')
        lines.append('    </vehicle>')
    lines.append('</routes>')
    return "\n".join(lines) + "\n"
