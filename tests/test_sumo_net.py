"""WOMD map → SUMO network: real netconvert, real SUMO/libsumo, the real record where it is present."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import sumolib

from converters.errors import ConversionError
from converters.sumo_net import NetworkConfig, build_network, signal_row
from converters.sumo_net.graph import lane_graph
from converters.sumo_net.intersections import crossings, intersection_lanes, lane_end_nodes
from converters.womd import read_scenario
from converters.womd.types import Lane, LaneNeighbor, LaneType, Scenario, SignalState, SignalTable, Tracks

REAL = Path(__file__).parents[1].parent / "shared" / "womd" / "motion_data_one_scenario.tfrecord"
SYNTHETIC = Path(__file__).parents[1] / "networks" / "womd"


def line(x0: float, y0: float, x1: float, y1: float, z: float = 0.0, step: float = 0.5) -> np.ndarray:
    """Straight (P, 3) polyline with points about `step` apart."""
    n = max(2, round(np.hypot(x1 - x0, y1 - y0) / step) + 1)
    t = np.linspace(0.0, 1.0, n)
    return np.stack([x0 + t * (x1 - x0), y0 + t * (y1 - y0), np.full(n, z)], axis=1)


def scenario(lanes: dict[int, Lane], sid: str = "synthetic-test") -> Scenario:
    empty = np.zeros((0, 0))
    tracks = Tracks(np.zeros(0, np.int64), np.zeros(0, np.int8), *[empty] * 9, np.zeros((0, 0), bool))
    signals = SignalTable(np.zeros(0, np.int64), np.zeros((0, 0), np.int8), np.zeros((0, 0), bool), np.zeros((0, 3)))
    return Scenario(sid, np.zeros(0), 0, -1, tracks, lanes, {}, {}, {}, {}, {}, {}, signals)


def lane(lid: int, pts: np.ndarray, entries=(), exits=(), kind=LaneType.SURFACE_STREET, mph=25.0, **kw) -> Lane:
    return Lane(lid, pts, int(kind), mph, False, tuple(entries), tuple(exits), **kw)


def crossroad(z_north: float = 0.0) -> dict[int, Lane]:
    """East-west road 1→2→3 and north-south road 4→5→6 whose middle lanes (2, 5) cross at the origin."""
    return {
        1: lane(1, line(-60, 0, -10, 0), exits=(2,)), 2: lane(2, line(-10, 0, 10, 0), (1,), (3,)),
        3: lane(3, line(10, 0, 60, 0), (2,)),
        4: lane(4, line(0, -60, 0, -10, z_north), exits=(5,)), 5: lane(5, line(0, -10, 0, 10, z_north), (4,), (6,)),
        6: lane(6, line(0, 10, 0, 60, z_north), (5,)),
    }


@pytest.fixture(scope="module")
def real(tmp_path_factory):
    if not REAL.is_file():
        pytest.skip(f"real WOMD record not found at {REAL}")
    s = read_scenario(REAL)
    return s, build_network(s, tmp_path_factory.mktemp("real") / "net")


def test_real_record_meets_the_fidelity_targets(real):
    s, result = real
    rep = result.report
    assert result.net_path.is_file() and result.net_path.name == f"{s.scenario_id}.net.xml"
    assert rep["topology_pct"] >= 99.0
    assert rep["dropped_lanes"] == {"529": "1 point(s): no centreline"}
    assert rep["shape_gap_m"]["p90"] <= 0.1 and rep["shape_gap_m"]["max"] <= 1.0
    assert rep["sumo_load_errors"] == 0
    assert rep["counts"]["junctions"] >= 3 and rep["counts"]["tls"] == 1 and rep["counts"]["multi_lane_edges"] > 10
    json.dumps(rep)  # JSON-serialisable
    assert json.loads((result.net_path.parent / "report.json").read_text())["topology_pct"] == rep["topology_pct"]


def test_real_record_mappings_point_at_lanes_that_exist(real):
    s, result = real
    net = sumolib.net.readNet(str(result.net_path), withInternal=True)
    assert set(result.lane_to_sumo) == set(s.lanes) - {529}
    for lid, places in result.lane_to_sumo.items():
        for edge, index in places:
            assert net.getLane(f"{edge}_{index}") is not None
            assert result.sumo_to_lane[(edge, index)] == lid or edge.startswith(":")
    # Intersection lanes are carried by internal junction lanes.
    assert result.lane_to_sumo[431][0][0].startswith(":J")


def test_every_real_signal_lane_drives_links_of_one_tls(real):
    s, result = real
    assert set(result.signal_links) == {int(x) for x in s.signals.lane_ids}
    row = signal_row(s.signals, 0)
    states = result.sumo_signal_states(row)
    for lid, (tls, indices) in result.signal_links.items():
        assert len(states[tls]) == result.tls_link_counts[tls]
        expected = {SignalState.STOP: "r", SignalState.ARROW_STOP: "r"}.get(row.get(lid))
        if expected:
            assert {states[tls][i] for i in indices} == {expected}
    assert set(states["J3"]) <= set("rygGso")


def _libsumo_run(net_path: Path, setup, steps: int, probe) -> list:
    import libsumo

    log = net_path.with_suffix(".test.log")
    libsumo.start(["sumo", "-n", str(net_path), "--step-length", "0.1", "--no-step-log", "true",
                   "--collision.check-junctions", "true", "--collision.action", "warn",
                   "--message-log", str(log), "--error-log", str(log)])
    try:
        setup(libsumo)
        out = []
        for _ in range(steps):
            libsumo.simulationStep()
            out.append(probe(libsumo))
        return out
    finally:
        libsumo.close()


def test_red_signal_stops_a_vehicle_at_the_stop_line(real):
    s, result = real
    net = sumolib.net.readNet(str(result.net_path))
    lid = 443  # signalised lane inside junction J3, entered from lane 541
    tls, indices = result.signal_links[lid]
    approach = net.getEdge(result.lane_to_sumo[541][-1][0])
    exit_edge = result.lane_to_sumo[s.lanes[lid].exit_lanes[0]][0][0]

    def setup(ts):
        ts.route.add("r", [approach.getID(), exit_edge])
        ts.vehicle.add("v", "r", departPos="0", departLane=str(result.lane_to_sumo[541][-1][1]), departSpeed="10")
        # Red only on the links lane 443 controls, green everywhere else.
        ts.trafficlight.setRedYellowGreenState(tls, "".join("r" if i in indices else "G"
                                                            for i in range(result.tls_link_counts[tls])))

    trace = _libsumo_run(result.net_path, setup, 400, lambda ts: (ts.vehicle.getRoadID("v"),
                                                                   ts.vehicle.getLanePosition("v"),
                                                                   ts.vehicle.getSpeed("v")))
    road, pos, speed = trace[-1]
    assert road == approach.getID() and speed < 0.1
    assert approach.getLength() - 8.0 < pos <= approach.getLength()


def test_vehicle_changes_lanes_on_a_multi_lane_edge(real):
    _, result = real
    net = sumolib.net.readNet(str(result.net_path))
    edge = max(net.getEdges(), key=lambda e: (len(e.getLanes()), e.getLength()))

    def setup(ts):
        ts.route.add("r", [edge.getID()])
        ts.vehicle.add("v", "r", departPos="0", departLane="0", departSpeed="5")

    def probe(ts):
        if ts.simulation.getTime() == 1.0:
            ts.vehicle.changeLane("v", 1, 5.0)
        return ts.vehicle.getLaneIndex("v") if "v" in ts.vehicle.getIDList() else None

    lanes = _libsumo_run(result.net_path, setup, 60, probe)
    assert 0 in lanes and 1 in lanes


def test_crossing_lanes_become_one_junction_with_conflicts(tmp_path):
    result = build_network(scenario(crossroad()), tmp_path / "x")
    net = sumolib.net.readNet(str(result.net_path), withInternal=True)
    assert result.report["counts"]["junctions"] == 1 and result.report["topology_pct"] == 100.0
    junction = net.getEdge(result.lane_to_sumo[1][-1][0]).getToNode()
    assert junction.getID() == "J0"
    assert sum(1 for c in junction.getConnections() if not c.getFrom().getID().startswith(":")) == 2
    assert junction.areFoes(0, 1)
    assert result.lane_to_sumo[2][0][0].startswith(":J0")

    def setup(ts):
        for v, route in (("a", ["1", "3"]), ("b", ["4", "6"])):
            ts.route.add(v, route)
            ts.vehicle.add(v, v, departPos="0", departSpeed="10")

    def probe(ts):
        ids = ts.vehicle.getIDList()
        if len(ids) < 2:
            return None
        (ax, ay), (bx, by) = ts.vehicle.getPosition("a"), ts.vehicle.getPosition("b")
        return np.hypot(ax - bx, ay - by), min(ts.vehicle.getSpeed(v) for v in ids), ts.simulation.getCollisions()

    trace = [t for t in _libsumo_run(result.net_path, setup, 200, probe) if t]
    assert min(d for d, _, _ in trace) > 3.0  # never together in the conflict area
    assert min(v for _, v, _ in trace) < 6.0  # one of them slowed down from 10 m/s to let the other pass
    assert not any(c for _, _, c in trace)


def test_lane_from_a_junction_back_to_it_is_a_movement_through_it(tmp_path):
    """A lane forking off where a junction begins and merging where it ends (here a left turn beside the
    crossing lanes, longer than any connector) runs through the junction, not as an edge it would swallow."""
    lanes = crossroad()
    a = np.linspace(0.0, np.pi / 2, 40)
    turn = np.stack([-10 + 10 * np.sin(a), 10 - 10 * np.cos(a), np.zeros_like(a)], axis=1)  # (-10, 0) → (0, 10)
    lanes[1] = lane(1, lanes[1].polyline, exits=(2, 7))
    lanes[6] = lane(6, lanes[6].polyline, (5, 7))
    lanes[7] = lane(7, turn, (1,), (6,))
    config = NetworkConfig(max_connector_length_m=5.0)
    graph = lane_graph(scenario(lanes), config)
    nodes = lane_end_nodes(graph, config)
    assert intersection_lanes(graph, nodes, crossings(graph, config), set(), config) == {2, 5, 7}
    result = build_network(scenario(lanes), tmp_path / "x", config)
    assert result.lane_to_sumo[7][0][0].startswith(":J0")
    assert result.report["length_diff_m"]["max"] <= 1.0 and result.report["topology_pct"] == 100.0


def test_overpass_is_not_joined(tmp_path):
    result = build_network(scenario(crossroad(z_north=8.0)), tmp_path / "x")
    assert result.report["counts"]["junctions"] == 0
    assert all(not e.startswith(":") for places in result.lane_to_sumo.values() for e, _ in places)


def test_neighbour_lanes_share_an_edge_with_widths_speed_and_bikes(tmp_path):
    right = line(0, 0, 100, 0)
    left = line(0, 3.2, 100, 3.2)
    lanes = {
        1: lane(1, right, mph=30, left_neighbors=(LaneNeighbor(2, 0, 200, 0, 200),)),
        2: lane(2, left, mph=0, right_neighbors=(LaneNeighbor(1, 0, 200, 0, 200),)),
        3: lane(3, line(0, -2.5, 100, -2.5), kind=LaneType.BIKE_LANE),
    }
    result = build_network(scenario(lanes), tmp_path / "x")
    assert result.lane_to_sumo[1] == (("1", 0),) and result.lane_to_sumo[2] == (("1", 1),)
    net = sumolib.net.readNet(str(result.net_path))
    car0, car1 = net.getEdge("1").getLanes()
    assert car0.getWidth() == pytest.approx(3.2, abs=0.01)
    assert car0.getSpeed() == pytest.approx(30 * 0.44704, abs=0.01)
    assert car1.getSpeed() == pytest.approx(NetworkConfig().default_speed_m_s, abs=0.01)
    bike = net.getEdge("3").getLanes()[0]
    assert bike.allows("bicycle") and not bike.allows("passenger")


def test_neighbour_ranges_split_lanes(tmp_path):
    # Lane 2 runs beside lane 1 only on its second half: lane 1 is cut there into two edges.
    lanes = {
        1: lane(1, line(0, 0, 100, 0), left_neighbors=(LaneNeighbor(2, 100, 200, 0, 100),)),
        2: lane(2, line(50, 3.5, 100, 3.5), right_neighbors=(LaneNeighbor(1, 0, 100, 100, 200),)),
    }
    result = build_network(scenario(lanes), tmp_path / "x")
    assert result.lane_to_sumo[1] == (("1.0", 0), ("1.1", 0)) and result.lane_to_sumo[2] == (("1.1", 1),)
    assert result.report["topology_pct"] == 100.0 and result.report["shape_gap_m"]["max"] < 0.05


def test_bad_lanes_and_links_are_dropped_with_reasons(tmp_path):
    lanes = crossroad()
    lanes[1] = lane(1, lanes[1].polyline, entries=(99,), exits=(2,))  # dangling reference
    lanes[7] = lane(7, line(5, 5, 5, 5)[:1])  # a single point
    lanes[8] = lane(8, np.array([[1.0, 1.0, 0.0], [1.0, 1.0, 0.0]]))  # two identical points
    result = build_network(scenario(lanes), tmp_path / "x")
    rep = result.report
    assert rep["dropped_lanes"]["7"].startswith("1 point") and rep["dropped_lanes"]["8"].startswith("degenerate")
    assert {"lane": 99, "exit": 1, "reason": "dangling reference to missing lane 99"} in rep["dropped_links"]
    assert rep["topology_pct"] == 100.0


def test_maps_without_usable_lanes_fail_with_one_line(tmp_path):
    with pytest.raises(ConversionError, match=r"^scenario empty-map: map has no lanes$"):
        build_network(scenario({}, "empty-map"), tmp_path / "x")
    with pytest.raises(ConversionError, match=r"^scenario bad-map: no usable lanes") as err:
        build_network(scenario({1: lane(1, line(0, 0, 0, 0)[:1])}, "bad-map"), tmp_path / "x")
    assert "\n" not in str(err.value)
    assert list(tmp_path.iterdir()) == []


def test_netconvert_failure_names_the_scenario_and_leaves_nothing(tmp_path):
    config = NetworkConfig(netconvert_options=("--no-such-option", "1"))
    with pytest.raises(ConversionError, match=r"^scenario nc-fail: netconvert failed: Error: .*no-such-option"):
        build_network(scenario(crossroad(), "nc-fail"), tmp_path / "x", config)
    assert list(tmp_path.iterdir()) == []


def test_rebuild_replaces_the_folder(tmp_path):
    first = build_network(scenario(crossroad()), tmp_path / "x")
    (tmp_path / "x" / "stale.txt").write_text("old")
    second = build_network(scenario(crossroad()), tmp_path / "x")
    assert second.net_path == first.net_path and second.net_path.is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x"] and not (tmp_path / "x" / "stale.txt").exists()


def test_config_is_validated():
    with pytest.raises(ValueError, match="max_lane_width_m"):
        NetworkConfig(default_lane_width_m=6.0)
    with pytest.raises(ValueError, match="merge_tolerance_m"):
        NetworkConfig(merge_tolerance_m=-1.0)


@pytest.mark.parametrize("name", ["four_way", "highway_merge", "t_junction"])
def test_synthetic_scenarios_build_faithfully(name, tmp_path):
    path = SYNTHETIC / f"{name}.tfrecord"
    if not path.is_file():
        pytest.skip(f"{path} not written yet")
    rep = build_network(read_scenario(path), tmp_path / name).report
    assert rep["topology_pct"] >= 99.0 and rep["dropped_lanes_pct"] <= 1.0
    assert rep["shape_gap_m"]["p90"] <= 0.1 and rep["shape_gap_m"]["max"] <= 1.0
    assert rep["sumo_load_errors"] == 0


@pytest.fixture(scope="module")
def four_way(tmp_path_factory):
    s = read_scenario(SYNTHETIC / "four_way.tfrecord")
    return s, build_network(s, tmp_path_factory.mktemp("four_way") / "net")


def _crossing_through_lanes(s: Scenario) -> tuple[int, int, np.ndarray]:
    """Two junction lanes of the four-way that go straight across each other, and their crossing point."""
    import shapely

    def straight(lane: Lane) -> bool:
        d0, d1 = lane.polyline[1, :2] - lane.polyline[0, :2], lane.polyline[-1, :2] - lane.polyline[-2, :2]
        sin = abs(d0[0] * d1[1] - d0[1] * d1[0]) / (np.hypot(*d0) * np.hypot(*d1))
        return bool(lane.entry_lanes and lane.exit_lanes) and sin < 0.1

    signalised = set(s.signals.lane_ids.tolist())
    inside = [lane for lane in s.lanes.values() if lane.id in signalised and straight(lane)]
    for a in inside:
        for b in inside:
            hit = shapely.LineString(a.polyline[:, :2]).intersection(shapely.LineString(b.polyline[:, :2]))
            if a.id < b.id and isinstance(hit, shapely.Point):
                return a.id, b.id, np.array([hit.x, hit.y])
    raise AssertionError("no crossing through lanes")


def test_four_way_crossing_vehicles_never_share_the_conflict_area(four_way):
    s, result = four_way
    a, b, crossing = _crossing_through_lanes(s)
    tls = result.signal_links[a][0]
    routes = {}
    for name, lid in (("a", a), ("b", b)):
        lane = s.lanes[lid]
        approach, exit_ = result.lane_to_sumo[lane.entry_lanes[0]][-1], result.lane_to_sumo[lane.exit_lanes[0]][0]
        routes[name] = ([approach[0], exit_[0]], approach[1])

    def setup(ts):
        # Lights off: the junction's own right of way decides who goes first.
        ts.trafficlight.setProgram(tls, "off")
        for name, (route, lane_index) in routes.items():
            ts.route.add(name, route)
            ts.vehicle.add(name, name, departPos="0", departLane=str(lane_index), departSpeed="10")
            ts.vehicle.setSpeedMode(name, 31)

    def probe(ts):
        ids = ts.vehicle.getIDList()
        near = {v: np.hypot(*(np.array(ts.vehicle.getPosition(v)) - crossing)) for v in ids}
        return near, {v: ts.vehicle.getSpeed(v) for v in ids}, len(ts.simulation.getCollisions())

    trace = _libsumo_run(result.net_path, setup, 300, probe)
    both = [t for t in trace if len(t[0]) == 2]
    assert both, "both vehicles drive through the junction"
    # Never both within 3 m of the crossing point at the same step.
    assert not any(all(d < 3.0 for d in near.values()) for near, _, _ in both)
    # One of them yields: on its straight approach it drops below 60 % of the speed it had reached.
    def slowed(v: str) -> bool:
        speeds = [sp[v] for near, sp, _ in both if near[v] > 3.0 and v in sp]
        peak = np.maximum.accumulate(speeds)
        return bool(np.any(np.array(speeds) < 0.6 * peak))

    assert slowed("a") or slowed("b")
    assert not any(c for _, _, c in trace)
    assert trace[-1][0] == {}  # both got through and left


def test_four_way_red_signal_stops_a_vehicle_at_the_stop_line(four_way):
    s, result = four_way
    lid = int(s.signals.lane_ids[0])
    tls, _ = result.signal_links[lid]
    lane = s.lanes[lid]
    approach_edge, approach_lane = result.lane_to_sumo[lane.entry_lanes[0]][-1]
    exit_edge = result.lane_to_sumo[lane.exit_lanes[0]][0][0]
    net = sumolib.net.readNet(str(result.net_path))
    length = net.getEdge(approach_edge).getLength()

    def setup(ts):
        ts.route.add("r", [approach_edge, exit_edge])
        ts.vehicle.add("v", "r", departPos="0", departLane=str(approach_lane), departSpeed="10")
        ts.trafficlight.setRedYellowGreenState(tls, "r" * result.tls_link_counts[tls])

    trace = _libsumo_run(result.net_path, setup, 400, lambda ts: (ts.vehicle.getRoadID("v"),
                                                                   ts.vehicle.getLanePosition("v"),
                                                                   ts.vehicle.getSpeed("v")))
    road, pos, speed = trace[-1]
    assert road == approach_edge and speed < 0.1
    assert length - 6.0 < pos <= length  # front bumper just before the stop line (the end of the approach)


def test_highway_vehicles_change_lanes(tmp_path):
    s = read_scenario(SYNTHETIC / "highway_merge.tfrecord")
    result = build_network(s, tmp_path / "net")
    net = sumolib.net.readNet(str(result.net_path))
    # The mainline from its start to its end, along the multi-lane edges.
    route = [net.getEdge(result.lane_to_sumo[1][0][0])]
    while route[-1].getOutgoing():
        route.append(next(iter(route[-1].getOutgoing())))
    assert len(route[0].getLanes()) >= 2

    def setup(ts):
        ts.route.add("r", [e.getID() for e in route])
        ts.vehicletype.copy("DEFAULT_VEHTYPE", "slow")
        ts.vehicletype.setMaxSpeed("slow", 8.0)
        ts.vehicle.add("slow", "r", typeID="slow", departPos="60", departLane="0", departSpeed="8")
        ts.vehicle.add("fast", "r", departPos="0", departLane="0", departSpeed="20")

    def probe(ts):
        return ts.vehicle.getLaneIndex("fast") if "fast" in ts.vehicle.getIDList() else None

    lanes = [x for x in _libsumo_run(result.net_path, setup, 200, probe) if x is not None]
    # Nobody tells it to: SUMO's own lane-change model takes the fast car past the slow one.
    assert lanes[0] == 0 and any(x > 0 for x in lanes)
