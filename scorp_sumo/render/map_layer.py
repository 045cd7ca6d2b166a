"""What a picture shows of a scenario's roads, in SUMO coordinates, built once per scenario.

From the SUMO network: the drivable area of cars (`converters.geometry.drivable`, as the passenger CAVs are
scored: lanes open to cars, the joins between them, junctions without holes), sidewalks, lane centre
lines, pedestrian crossings and, per traffic-light link, the stop-line segment its state colours. From a
converted bundle also the logged map's road edges and crosswalks (what WOMD drew, beside what SUMO built).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
import sumolib

from converters.geometry.drivable import drivable_area
from scorp_sumo.bundle import Bundle


@dataclass(frozen=True)
class StopLine:
    """One traffic-light link's part of its incoming lane's stop line: segment (2, 2) in SUMO coordinates."""

    tls: str
    link: int  # index into the light's state string
    segment: np.ndarray


@dataclass(frozen=True)
class MapLayer:
    road: shapely.Geometry  # drivable area
    sidewalks: shapely.Geometry
    crossings: shapely.Geometry  # SUMO crossings and the log's crosswalks
    centre_lines: tuple[np.ndarray, ...]  # (P, 2) each, normal lanes open to cars
    road_edges: tuple[np.ndarray, ...]  # (P, 2) each, the log's road edges (bundles only)
    stop_lines: tuple[StopLine, ...]

    @classmethod
    def build(cls, net: sumolib.net.Net, bundle: Bundle | None = None) -> MapLayer:
        """``net`` read with withInternal=True (as `CoSim.net` is)."""
        sidewalks, crossings, centres = [], [], []
        for edge in net.getEdges(withInternal=True):
            function = edge.getFunction()
            for lane in edge.getLanes():
                shape = np.asarray(lane.getShape())[:, :2]
                if len(shape) < 2:
                    continue
                area = shapely.LineString(shape).buffer(lane.getWidth() / 2, cap_style="flat")
                if function == "crossing":
                    crossings.append(area)
                elif function != "walkingarea" and lane.allows("pedestrian") and not lane.allows("passenger"):
                    sidewalks.append(area)
                elif function == "" and lane.allows("passenger"):
                    centres.append(shape)
        road_edges: list[np.ndarray] = []
        if bundle is not None:
            road_edges = [p[:, :2] for p in bundle.map.polylines("road_edge") if len(p) >= 2]
            for polygon in bundle.map.polylines("crosswalk"):
                if len(polygon) >= 3:
                    crossings.append(shapely.Polygon(polygon[:, :2]).buffer(0))
        return cls(drivable_area(net), shapely.union_all(sidewalks), shapely.union_all(crossings), tuple(centres),
                   tuple(road_edges), _stop_lines(net))


def _stop_lines(net: sumolib.net.Net) -> tuple[StopLine, ...]:
    """Each light's links at the end of their incoming lanes; a lane with several links has its stop line
    split between them, left to right in link order."""
    by_lane: dict[str, list[tuple[str, int]]] = {}
    lanes = {}
    for tls in net.getTrafficLights():
        for incoming, _outgoing, link in tls.getConnections():
            by_lane.setdefault(incoming.getID(), []).append((tls.getID(), int(link)))
            lanes[incoming.getID()] = incoming
    out = []
    for lane_id, links in by_lane.items():
        lane = lanes[lane_id]
        shape = np.asarray(lane.getShape())[:, :2]
        if len(shape) < 2:
            continue
        end, before = shape[-1], shape[-2]
        direction = (end - before) / max(float(np.linalg.norm(end - before)), 1e-9)
        left = np.array([-direction[1], direction[0]])
        half = lane.getWidth() / 2
        links = sorted(set(links), key=lambda item: item[1])
        edges = np.linspace(half, -half, len(links) + 1)
        for (tls, link), a, b in zip(links, edges[:-1], edges[1:], strict=True):
            out.append(StopLine(tls, link, np.stack([end + a * left, end + b * left])))
    return tuple(out)
