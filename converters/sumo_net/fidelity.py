"""Reading the built network back and measuring it against the WOMD map: topology kept, shape gaps."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
import sumolib

from converters.sumo_net.graph import polyline_length
from converters.sumo_net.topology import ConnectionSpec, NetPlan


@dataclass(frozen=True)
class BuiltConnection:
    """A planned connection as netconvert built it: SUMO lane ids (via: internal lanes in driving order)."""

    spec: ConnectionSpec
    from_lane: str
    to_lane: str
    via: tuple[str, ...]
    tls: str
    link_index: int  # -1 where no traffic light controls it


def read_net(path: str) -> sumolib.net.Net:
    return sumolib.net.readNet(str(path), withInternal=True, withPrograms=True)


def built_connections(plan: NetPlan, net: sumolib.net.Net) -> list[BuiltConnection]:
    """The planned connections that exist in the net (a missing one is simply absent)."""
    out = []
    for spec in plan.connections:
        if not (net.hasEdge(spec.from_edge) and net.hasEdge(spec.to_edge)):
            continue
        lane = net.getEdge(spec.from_edge).getLanes()[spec.from_lane]
        target = f"{spec.to_edge}_{spec.to_lane}"
        for c in lane.getOutgoing():
            if c.getToLane().getID() == target:
                out.append(BuiltConnection(spec, lane.getID(), target, _via_chain(net, c.getViaLaneID()),
                                           c.getTLSID() or "", c.getTLLinkIndex() if c.getTLSID() else -1))
                break
    return out


def _via_chain(net: sumolib.net.Net, first: str) -> tuple[str, ...]:
    """Internal lanes from `first` on until a normal lane (SUMO splits some at internal junctions)."""
    chain = []
    lane_id = first
    while lane_id and lane_id.startswith(":") and lane_id not in chain:
        chain.append(lane_id)
        nxt = [c.getViaLaneID() or c.getToLane().getID() for c in net.getLane(lane_id).getOutgoing()]
        lane_id = nxt[0] if nxt else ""
    return tuple(chain)


def topology_figures(plan: NetPlan, net: sumolib.net.Net, carriers: dict[int, list[str]]) -> dict:
    """Share of WOMD exit links between kept lanes that the built net holds, read from SUMO's own connections
    (not from what the builder planned): link a → b is there when a's last SUMO lane leads to b's first,
    directly or through junction-internal lanes, or when both lie on one SUMO lane."""
    kept = {(a, b) for a, b in plan.graph.exit_links if a not in plan.dropped_lanes and b not in plan.dropped_lanes}
    realised = {(a, b) for a, b in kept if _leads(net, carriers.get(a, []), set(carriers.get(b, [])))}
    missing = sorted(kept - realised)
    return {
        "exit_links": len(kept),
        "exit_links_kept": len(realised),
        "topology_pct": round(100.0 * len(realised) / len(kept), 3) if kept else 100.0,
        "links_missing": [list(m) for m in missing[:50]],
    }


def _leads(net: sumolib.net.Net, lanes_a: list[str], lanes_b: set[str]) -> bool:
    """Some SUMO connection chain (at most four internal lanes) takes the last of ``lanes_a`` to one of ``lanes_b``."""
    if not lanes_a or not lanes_b:
        return False
    if lanes_a[-1] in lanes_b:
        return True
    frontier = [lanes_a[-1]]
    for _ in range(5):
        following = []
        for lane_id in frontier:
            for con in net.getLane(lane_id).getOutgoing():
                nxt = con.getViaLaneID() or con.getToLane().getID()
                if nxt in lanes_b or con.getToLane().getID() in lanes_b:
                    return True
                if nxt.startswith(":"):
                    following.append(nxt)
        frontier = following
    return False


def length_figures(plan: NetPlan, net: sumolib.net.Net, carriers: dict[int, list[str]]) -> dict:
    """SUMO lane length against WOMD lane length, per WOMD lane (a SUMO lane carrying several WOMD lanes shares
    its length among them): p50/p90/max of the absolute difference and the lanes that changed most."""
    share: dict[str, int] = {}
    for lanes in carriers.values():
        for lane_id in set(lanes):
            share[lane_id] = share.get(lane_id, 0) + 1
    rows = []
    for lid, lanes in carriers.items():
        womd = polyline_length(plan.graph.polylines[lid])
        sumo = sum(net.getLane(i).getLength() / share[i] for i in set(lanes))
        rows.append((abs(sumo - womd), lid, womd, sumo))
    if not rows:
        return {"length_diff_m": None}
    return {
        "length_diff_m": _spread([np.array([r[0] for r in rows])], 3),
        "length_worst_lanes": [{"lane": lid, "womd_m": round(w, 2), "sumo_m": round(m, 2)}
                               for _, lid, w, m in sorted(rows, reverse=True)[:5]],
    }


def reverse_gaps(plan: NetPlan, net: sumolib.net.Net, carriers: dict[int, list[str]]) -> dict[str, np.ndarray]:
    """SUMO lane → (P,) distance of each of its shape points to the WOMD centrelines it carries (the other way
    round from `shape_gaps`: a SUMO lane that runs past or beside its WOMD lane shows here)."""
    carried: dict[str, list[int]] = {}
    for lid, lanes in carriers.items():
        for lane_id in lanes:
            carried.setdefault(lane_id, []).append(lid)
    out = {}
    for lane_id, lids in carried.items():
        lines = [shapely.LineString(plan.graph.polylines[lid][:, :2]) for lid in lids
                 if len(plan.graph.polylines[lid]) > 1]
        shape = net.getLane(lane_id).getShape()
        if lines and len(shape) > 1:
            out[lane_id] = shapely.distance(shapely.points(np.asarray(shape)[:, :2]), shapely.MultiLineString(lines))
    return out


def lane_shapes(plan: NetPlan, net: sumolib.net.Net, built: list[BuiltConnection]) -> dict[int, list[str]]:
    """WOMD lane → the SUMO lanes (normal, or internal for intersection lanes) that carry it."""
    out: dict[int, list[str]] = {lid: [f"{e}_{i}" for e, i in places] for lid, places in plan.lane_pieces.items()}
    for b in built:
        for lid in b.spec.via:
            out.setdefault(lid, []).extend(v for v in b.via if v not in out[lid])
    return out


def shape_gaps(plan: NetPlan, net: sumolib.net.Net, carriers: dict[int, list[str]],
               built: list[BuiltConnection]) -> dict[int, np.ndarray]:
    """WOMD lane → (P,) plan distance of each of its centreline points to the SUMO lanes carrying it.

    The stretches netconvert hands to a node (between a lane's end and the next lane's start) count as
    carried by the internal lanes of the connections leaving and entering that lane.
    """
    around: dict[str, list[str]] = {}
    for b in built:
        around.setdefault(b.from_lane, []).extend(b.via)
        around.setdefault(b.to_lane, []).extend(b.via)
    gaps = {}
    for lid, lanes in carriers.items():
        ids = set(lanes) | {v for lane in lanes for v in around.get(lane, ())}
        lines = [shapely.LineString(net.getLane(i).getShape()) for i in ids if len(net.getLane(i).getShape()) > 1]
        if not lines:
            continue
        pts = shapely.points(plan.graph.polylines[lid][:, :2])
        gaps[lid] = shapely.distance(pts, shapely.MultiLineString(lines))
    return gaps


def _spread(values: list[np.ndarray], digits: int) -> dict:
    """p50, p90 and max of all the values, rounded to ``digits``."""
    every = np.concatenate(values)
    p50, p90 = np.percentile(every, [50, 90])
    return {"p50": round(float(p50), digits), "p90": round(float(p90), digits),
            "max": round(float(every.max()), digits)}


def gap_figures(gaps: dict[int, np.ndarray], lanes_total: int, reverse: dict[str, np.ndarray]) -> dict:
    """p50/p90/max of all point gaps (metres) both ways, WOMD points to their SUMO lanes and SUMO lane points
    to their WOMD lanes, and the lanes with the largest ones."""
    if not gaps:
        return {"shape_gap_m": None, "lanes_measured": 0}
    worst = sorted(((float(g.max()), lid) for lid, g in gaps.items()), reverse=True)[:5]
    worst_back = sorted(((float(g.max()), lane) for lane, g in reverse.items()), reverse=True)[:5]
    return {
        "shape_gap_m": _spread(list(gaps.values()), 4),
        "lanes_measured": len(gaps),
        "lanes_unmeasured": lanes_total - len(gaps),
        "worst_lanes": [{"lane": lid, "max_gap_m": round(g, 3)} for g, lid in worst],
        "shape_gap_back_m": _spread(list(reverse.values()), 4) if reverse else None,
        "worst_sumo_lanes": [{"sumo_lane": lane, "max_gap_m": round(g, 3)} for g, lane in worst_back],
    }
