"""The drivable area (converters.geometry.drivable) on real netconvert networks: the lanes of the asked vehicle
classes, joins across the gaps that netconvert's minimal junction shapes leave between a lane and the next,
junctions and lane-line slivers without holes, and nothing else added (no kerb corner filled in)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import shapely
import sumolib

from converters.convert import Configs, ConvertConfig, convert_all
from converters.geometry.drivable import JOIN_GAP_M, NARROW_HOLE_M, drivable_area

from conftest import BUNDLED_WOMD, ROOT

SUMO_NETS = ROOT / "networks" / "sumo"


def read(path: Path) -> sumolib.net.Net:
    return sumolib.net.readNet(str(path), withInternal=True)


def lanes_and_junctions(net: sumolib.net.Net, vclass: str = "passenger") -> shapely.Geometry:
    """The union of the open lanes (buffered by half their width, flat caps) and the junction shapes, slivers
    closed by 5 cm out and in: the area before joins and filled holes."""
    parts = [shapely.LineString(lane.getShape()).buffer(lane.getWidth() / 2, cap_style="flat")
             for edge in net.getEdges(withInternal=True) for lane in edge.getLanes() if lane.allows(vclass)]
    parts += [shapely.Polygon(n.getShape()).buffer(0) for n in net.getNodes() if len(n.getShape()) >= 3]
    return shapely.union_all(parts).buffer(0.05).buffer(-0.05)


def holes(area: shapely.Geometry) -> list[shapely.Polygon]:
    return [shapely.Polygon(ring) for part in shapely.get_parts(area) for ring in part.interiors]


def outline(area: shapely.Geometry) -> shapely.Geometry:
    """The area with every hole filled."""
    return shapely.union_all([shapely.Polygon(part.exterior) for part in shapely.get_parts(area)])


@pytest.fixture(scope="module")
def t_junction(tmp_path_factory: pytest.TempPathFactory) -> sumolib.net.Net:
    out = tmp_path_factory.mktemp("t-junction")
    quick = Configs(convert=ConvertConfig(check_seconds=0))
    (outcome,) = convert_all([BUNDLED_WOMD / "t_junction.tfrecord"], out, quick)
    assert outcome.status == "converted", outcome.message
    return read(out / outcome.folder / "network.net.xml")


def test_the_gap_between_a_lane_and_its_junction_lane_is_road(t_junction: sumolib.net.Net) -> None:
    area, plain = drivable_area(t_junction), lanes_and_junctions(t_junction)
    # Points across each gap, from the lane's end cap to the next lane's start cap, where a box corner passes.
    gaps, points = [], []
    for edge in t_junction.getEdges(withInternal=True):
        for lane in edge.getLanes():
            for con in lane.getOutgoing():
                nxt = t_junction.getLane(con.getViaLaneID()) if con.getViaLaneID() else con.getToLane()
                a, b = np.array(lane.getShape()[-2:]), np.array(nxt.getShape()[:2])
                gap = float(np.hypot(*(b[0] - a[1])))
                if not 0 < gap <= JOIN_GAP_M:
                    continue
                gaps.append(gap)
                da, db = (a[1] - a[0]) / np.hypot(*(a[1] - a[0])), (b[1] - b[0]) / np.hypot(*(b[1] - b[0]))
                for side in np.linspace(-0.45, 0.45, 7):  # across the lane, short of its edges
                    p = a[1] + side * lane.getWidth() * np.array([-da[1], da[0]])
                    q = b[0] + side * nxt.getWidth() * np.array([-db[1], db[0]])
                    points += [p + f * (q - p) for f in np.linspace(0, 1, 5)]
    pts = shapely.points(np.array(points))
    assert gaps and max(gaps) > 0.2, "netconvert's minimal junction shapes leave ~0.3 m gaps in converted nets"
    assert (shapely.distance(plain, pts) > 0.01).any(), "lanes and junction shapes alone leave the gaps open"
    assert (shapely.distance(area, pts) < 1e-3).all()


def test_holes_inside_a_junction_are_filled_and_blocks_between_roads_are_not(four_way_bundle: Path) -> None:
    net = read(four_way_bundle / "network.net.xml")
    inside = holes(lanes_and_junctions(net))
    assert inside, "minimal junction shapes leave holes between the internal lanes"
    area = drivable_area(net)
    assert not holes(area) and all(area.covers(h.representative_point()) for h in inside)
    # A network built by netconvert's own junction shapes: its holes are the blocks between the roads, kept.
    grid = read(SUMO_NETS / "grid_actuated" / "grid_actuated.net.xml")
    blocks = holes(lanes_and_junctions(grid))
    kept = drivable_area(grid)
    assert len(blocks) == len(holes(kept)) == 4
    assert not any(kept.covers(b.representative_point()) for b in blocks)


def test_lane_line_slivers_are_filled_and_wider_islands_kept(real_bundle: Path) -> None:
    net = read(real_bundle / "network.net.xml")
    before = holes(lanes_and_junctions(net))
    narrow = [h for h in before if shapely.buffer(h, -NARROW_HOLE_M / 2).is_empty]
    assert narrow, "WOMD lanes drawn narrower than their spacing leave slivers between neighbour lanes"
    area = drivable_area(net)
    assert all(area.covers(h.representative_point()) for h in narrow)
    left = holes(area)
    assert left and not any(shapely.buffer(h, -NARROW_HOLE_M / 2).is_empty for h in left)


@pytest.mark.parametrize("name", ["merge", "t_junction"])
def test_the_outline_grows_only_across_joins(name: str, t_junction: sumolib.net.Net) -> None:
    """No kerb corner is filled in: a morphological closing of 0.25 m would widen the merge's gore by ~0.2 m."""
    net = t_junction if name == "t_junction" else read(SUMO_NETS / name / f"{name}.net.xml")
    grown = outline(drivable_area(net)).difference(outline(lanes_and_junctions(net)))
    near_a_lane_end = shapely.union_all([shapely.Point(lane.getShape()[-1]).buffer(0.5 * lane.getWidth() + JOIN_GAP_M)
                                         for edge in net.getEdges(withInternal=True) for lane in edge.getLanes()])
    assert grown.difference(near_a_lane_end).area < 1e-4  # the sliver closing's rounding, nothing more
    closed = lanes_and_junctions(net).buffer(0.25).buffer(-0.25)
    if name == "merge":
        assert outline(closed).difference(outline(lanes_and_junctions(net))).area > 0.1  # what this test guards
