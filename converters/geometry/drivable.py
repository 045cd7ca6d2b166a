"""The drivable area of a SUMO network: every lane (internal lanes too) buffered by half its width
with flat caps, plus the junction shapes, closed with a tiny buffer out and in."""

from __future__ import annotations

import shapely
import sumolib


def drivable_area(net: sumolib.net.Net) -> shapely.Geometry:
    """Union polygon of the net's lane areas and junction shapes (net read with withInternal=True)."""
    parts = []
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            shape = lane.getShape()
            if len(shape) >= 2:
                parts.append(shapely.LineString(shape).buffer(lane.getWidth() / 2, cap_style="flat"))
    for node in net.getNodes():
        shape = node.getShape()
        if len(shape) >= 3:
            parts.append(shapely.Polygon(shape).buffer(0))
    area = shapely.union_all(parts).buffer(0.05).buffer(-0.05)
    shapely.prepare(area)
    return area
