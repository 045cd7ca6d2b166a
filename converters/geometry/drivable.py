"""The drivable area of a SUMO network for some vehicle classes: every lane (internal lanes too) that one of
them may use, buffered by half its width with flat caps, plus the junction shapes, closed with a tiny
buffer out and in. Sidewalks and bike lanes are not road for a car."""

from __future__ import annotations

from collections.abc import Iterable

import shapely
import sumolib


def drivable_area(net: sumolib.net.Net, vclasses: Iterable[str] = ("passenger",)) -> shapely.Geometry:
    """Union polygon of the lane areas open to any of ``vclasses`` and the junction shapes (net read with
    withInternal=True)."""
    vclasses = tuple(vclasses)
    parts = []
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            shape = lane.getShape()
            if len(shape) >= 2 and any(lane.allows(v) for v in vclasses):
                parts.append(shapely.LineString(shape).buffer(lane.getWidth() / 2, cap_style="flat"))
    for node in net.getNodes():
        shape = node.getShape()
        if len(shape) >= 3:
            parts.append(shapely.Polygon(shape).buffer(0))
    area = shapely.union_all(parts).buffer(0.05).buffer(-0.05)
    shapely.prepare(area)
    return area
