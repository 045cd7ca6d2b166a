"""The drivable area of a SUMO network for some vehicle classes: every lane (internal lanes too) that one of
them may use, buffered by half its width with flat caps, plus the junction shapes, without the holes that
lie where vehicles drive:

- joins: where a lane ends up to `JOIN_GAP_M` before the next lane of a connection starts (netconvert's
  minimal junction shapes leave ~0.3 m), or where the two caps meet turned against each other, the hull of
  the two flat caps, which SUMO moves a vehicle across in one step;
- junction holes: a hole inside one junction's footprint (the convex hull of its shape and its internal
  lanes) is paved intersection, not an island: SUMO has no islands inside a junction, and minimal junction
  shapes leave such holes between the internal lanes;
- narrow holes: a hole no wider than `NARROW_HOLE_M` anywhere (between neighbour lanes drawn narrower
  than their spacing, as WOMD's lanes are) is a lane line, not a median;

slivers closed first with a tiny buffer out and in (5 cm). Nothing is added outside the lanes, joins and
junction shapes but the filled holes. Sidewalks and bike lanes are not road for a car.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
import shapely
import sumolib

JOIN_GAP_M = 1.0  # a larger gap between a lane's end and the next lane's start is missing road, not a sliver
NARROW_HOLE_M = 0.5  # narrower than any vehicle, wider than the lane-line slivers of converted WOMD lanes
_SLIVER_M = 0.05


def drivable_area(net: sumolib.net.Net, vclasses: Iterable[str] = ("passenger",)) -> shapely.Geometry:
    """Union polygon of the lane areas open to any of ``vclasses``, the joins between them and the junction
    shapes, with the junction and narrow holes filled (net read with withInternal=True); prepared."""
    vclasses = tuple(vclasses)
    if not vclasses:
        raise ValueError("drivable_area: no vehicle class given")
    lanes, shapes = [], []
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            shape = lane.getShape()
            if len(shape) < 2 or not any(lane.allows(v) for v in vclasses):
                continue
            xy = np.asarray(shape, np.float64).reshape(len(shape), -1)[:, :2]
            xy = xy[np.r_[True, np.any(np.diff(xy, axis=0) != 0, axis=1)]]  # repeated points have no direction
            if len(xy) >= 2:
                lanes.append(lane)
                shapes.append(xy)
    index = {lane.getID(): i for i, lane in enumerate(lanes)}
    width = np.array([lane.getWidth() for lane in lanes])
    polygons = shapely.buffer(shapely.linestrings(np.concatenate(shapes), indices=np.repeat(
        np.arange(len(shapes)), [len(s) for s in shapes])), width / 2, cap_style="flat") if lanes else np.zeros(0)
    parts = [*polygons, *_joins(lanes, shapes, width, index)]
    footprints = []
    for node in net.getNodes():
        pieces = [polygons[index[lid]] for lid in node.getInternal() if lid in index]
        if len(node.getShape()) >= 3:
            pieces.append(shapely.Polygon(node.getShape()).buffer(0))
            parts.append(pieces[-1])
        if pieces:
            footprints.append(shapely.convex_hull(shapely.multipoints(shapely.get_coordinates(pieces))))
    area = _fill_holes(shapely.union_all(parts).buffer(_SLIVER_M).buffer(-_SLIVER_M), footprints)
    shapely.prepare(area)
    return area


def _caps(shapes: list[np.ndarray], width: np.ndarray, end: bool) -> np.ndarray:
    """(L, 2, 2) the two corners of each lane's flat cap at its end (or start)."""
    a = np.array([s[-2] if end else s[0] for s in shapes]).reshape(-1, 2)
    b = np.array([s[-1] if end else s[1] for s in shapes]).reshape(-1, 2)
    d = (b - a) / np.linalg.norm(b - a, axis=1, keepdims=True)
    normal = 0.5 * width[:, None] * np.stack([-d[:, 1], d[:, 0]], axis=1)
    point = b if end else a
    return np.stack([point + normal, point - normal], axis=1)


def _joins(lanes: list, shapes: list[np.ndarray], width: np.ndarray, index: dict[str, int]) -> list[shapely.Geometry]:
    """The hull of each open lane's end cap and the start cap of the next open lane of each of its connections
    (the internal lane, or the outgoing lane where there is none), where the two lie up to JOIN_GAP_M apart."""
    pairs = [(i, index[nxt]) for i, lane in enumerate(lanes) for con in lane.getOutgoing()
             if (nxt := con.getViaLaneID() or con.getToLane().getID()) in index]
    if not pairs:
        return []
    src, dst = np.array(pairs).T
    end, start = _caps(shapes, width, True)[src], _caps(shapes, width, False)[dst]  # (J, 2, 2)
    near = np.linalg.norm(end.mean(axis=1) - start.mean(axis=1), axis=1) <= JOIN_GAP_M
    hulls = shapely.convex_hull(shapely.multipoints(np.concatenate([end, start], axis=1)[near]))
    return list(hulls[shapely.area(hulls) > 0])  # caps that coincide leave nothing to join


def _fill_holes(area: shapely.Geometry, footprints: list[shapely.Geometry]) -> shapely.Geometry:
    """``area`` with every hole filled that lies inside one of the ``footprints`` or is nowhere wider than
    NARROW_HOLE_M."""
    holes = np.array([shapely.Polygon(ring) for part in shapely.get_parts(area) for ring in part.interiors])
    if not len(holes):
        return area
    narrow = shapely.is_empty(shapely.buffer(holes, -NARROW_HOLE_M / 2))
    in_junction = np.zeros(len(holes), bool)
    if footprints:
        in_junction[shapely.STRtree(footprints).query(holes, "covered_by")[0]] = True
    filled = holes[narrow | in_junction]
    return shapely.union_all([area, *filled]) if len(filled) else area
