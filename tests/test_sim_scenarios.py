"""The co-simulation on scenarios as users bring them: their errors, GUI options, no roles, SUMO persons,
replayed log agents, SUMO's own collision list and warnings."""

from __future__ import annotations

import math
import shutil
import subprocess
from pathlib import Path

import libsumo
import numpy as np
import pytest
import shapely
import sumo
import sumolib

from converters.bundle_format import DISPOSITIONS
from converters.convert import Configs, convert_all
from converters.geometry.drivable import drivable_area
from scorp_sumo.evaluate.closed_loop import score_episode
from scorp_sumo.metrics import OffroadMap, box_overlap, episode_metrics
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig, SimulationError
from scorp_sumo.sim.env import road_map, stack_snapshots

from conftest import BUNDLED_WOMD, ROOT

GRID = ROOT / "networks" / "sumo" / "grid_actuated"
INTERSECTION = ROOT / "networks" / "sumo" / "intersection" / "intersection.sumocfg"


@pytest.fixture(scope="module")
def four_way(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("scenario-bundles")
    (outcome,) = convert_all([BUNDLED_WOMD / "four_way.tfrecord"], out, Configs())
    assert outcome.status == "converted", outcome.message
    return out / outcome.folder


def hold(states: np.ndarray, steps: int) -> np.ndarray:
    """(A, 4) → (A, steps, 4) standing where they are."""
    out = np.repeat(states[:, None], steps, axis=1)
    out[..., 3] = 0.0
    return out


def write_cfg(path: Path, routes: str, extra: str = "") -> Path:
    path.write_text(f'<configuration>\n  <input>\n    <net-file value="{GRID / "grid_actuated.net.xml"}"/>\n'
                    f'    <route-files value="{routes}"/>\n  </input>\n{extra}</configuration>\n')
    return path


def test_sumo_error_mid_episode_is_one_line_naming_scenario_step_and_reason(tmp_path: Path) -> None:
    (tmp_path / "broken.rou.xml").write_text(
        '<routes>\n    <vehicle id="broken" depart="21.0"><route edges="A0A1 C2C1"/></vehicle>\n</routes>\n')
    cfg = write_cfg(tmp_path / "user.sumocfg", f"{GRID / 'grid_actuated.rou.xml'},{tmp_path / 'broken.rou.xml'}")
    with CoSim(ScenarioSource.open(cfg), SimConfig(start_time=20.0)) as sim:
        sim.reset()
        with pytest.raises(SimulationError) as caught:
            for _ in range(20):
                sim.step(None)
        message = str(caught.value)
        assert "\n" not in message and message.startswith("user: SUMO error at step 210 (t=21.0 s)")
        assert "Vehicle 'broken' has no valid route" in message
        # The episode is over, and a reset starts a clean one.
        with pytest.raises(SimulationError, match="not running"):
            sim.step(None)
        assert sim.reset().time == pytest.approx(20.0)


def test_failed_start_names_sumos_real_reason(tmp_path: Path) -> None:
    cfg = write_cfg(tmp_path / "missing.sumocfg", str(tmp_path / "nowhere.rou.xml"))
    with pytest.raises(SimulationError) as caught, CoSim(ScenarioSource.open(cfg)) as sim:
        sim.reset()
    message = str(caught.value)
    assert "\n" not in message and "SUMO could not start" in message and "nowhere.rou.xml" in message
    assert "Process Error" not in message and "see " not in message
    # An option plain sumo does not know: SUMO's own words reach the user, not 'could not load configuration'.
    cfg = write_cfg(tmp_path / "typo.sumocfg", str(GRID / "grid_actuated.rou.xml"),
                    '  <processing>\n    <time-to-teleprt value="-1"/>\n  </processing>\n')
    with pytest.raises(SimulationError, match="No option with the name 'time-to-teleprt' exists"), \
            CoSim(ScenarioSource.open(cfg)) as sim:
        sim.reset()


def test_a_sumocfg_whose_net_file_is_missing_is_one_line_naming_both(tmp_path: Path) -> None:
    cfg = tmp_path / "lost.sumocfg"
    cfg.write_text('<configuration><input><net-file value="gone.net.xml"/></input></configuration>')
    with pytest.raises(FileNotFoundError) as caught:
        ScenarioSource.open(cfg)
    message = str(caught.value)
    assert "\n" not in message and str(cfg) in message and "gone.net.xml does not exist" in message
    cfg.write_text('<configuration><input><route-files value="r.rou.xml"/></input></configuration>')
    with pytest.raises(ValueError, match="names no net-file"):
        ScenarioSource.open(cfg)


def test_gui_only_options_are_left_out_with_a_note(tmp_path: Path) -> None:
    scenario = tmp_path / "mine"
    shutil.copytree(GRID, scenario)
    plain = scenario / "grid_actuated.sumocfg"
    gui = scenario / "gui.sumocfg"
    text = plain.read_text()
    gui.write_text(text.replace("</configuration>", '    <gui_only>\n        <gui-settings-file value="view.xml"/>\n'
                                '        <start value="true"/>\n        <osg-view value="true"/>\n'
                                '    </gui_only>\n</configuration>'))
    runs = []
    for cfg in (plain, gui):
        source = ScenarioSource.open(cfg)
        with CoSim(source, SimConfig(start_time=25.0, area_radius_m=1e5)) as sim:
            snap = sim.reset(seed=4)
            runs.append((snap.ids, snap.boxes(), source.notes, sim.log_file.read_text()))
    assert runs[0][0] == runs[1][0]
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    assert runs[0][2] == () and len(runs[1][2]) == 1
    note = runs[1][2][0]
    assert "gui-settings-file" in note and "osg-view" in note and "start" in note
    assert note in runs[1][3]  # the note is in the episode log too


def test_plain_sumocfg_default_picks_a_few_cars_near_the_centre_and_leaves_background() -> None:
    with CoSim(ScenarioSource.open(GRID / "grid_actuated.sumocfg"), SimConfig(start_time=40.0)) as sim:
        sim.reset()
        present = [v for v in libsumo.vehicle.getIDList() if libsumo.vehicle.getVehicleClass(v) == "passenger"]
        assert len(present) > 5 and len(sim.cav_ids) == 4
        (x0, y0), (x1, y1) = sim.net.getBBoxXY()
        d = {v: math.dist(libsumo.vehicle.getPosition(v), ((x0 + x1) / 2, (y0 + y1) / 2)) for v in present}
        assert set(sim.cav_ids) == set(sorted(present, key=d.get)[:4])
        assert "nearest the network centre" in sim.selection_note and sim.selection_note in sim.log_file.read_text()
        assert all(v in sim.selection_note for v in sim.cav_ids)
    everyone = SimConfig(start_time=40.0, cav_selection="all", cav_classes="all")
    with CoSim(ScenarioSource.open(GRID / "grid_actuated.sumocfg"), everyone) as sim:
        sim.reset()
        assert len(sim.cav_ids) == len(libsumo.vehicle.getIDList()) - 1  # never everyone


def test_sidewalks_are_not_road_for_a_car() -> None:
    net = sumolib.net.readNet(str(GRID / "grid_actuated.net.xml"), withInternal=True)
    car, walk = drivable_area(net), drivable_area(net, ("pedestrian",))
    sidewalk = next(lane for edge in net.getEdges(withInternal=False) for lane in edge.getLanes()
                    if lane.allows("pedestrian") and not lane.allows("passenger"))
    road = next(lane for lane in sidewalk.getEdge().getLanes() if lane.allows("passenger"))
    mid = [sumolib.geomhelper.positionAtShapeOffset(lane.getShape(), lane.getLength() / 2) for lane in (sidewalk, road)]
    assert not car.covers(shapely.Point(mid[0])) and car.covers(shapely.Point(mid[1]))
    assert walk.covers(shapely.Point(mid[0]))


def test_a_sumo_person_in_the_cavs_path_is_a_collision() -> None:
    config = SimConfig(start_time=40.0, area_radius_m=1e5)
    with CoSim(ScenarioSource.open(GRID / "grid_actuated.sumocfg"), config) as sim:
        snap = sim.reset(seed=1)
        states, _ = sim.cav_states()
        persons = [i for i, v in enumerate(snap.ids) if v.startswith("person:")]
        assert persons, "persons walk in this scenario"
        d = np.hypot(snap.agents.x[persons] - states[0, 0], snap.agents.y[persons] - states[0, 1])
        person = snap.ids[persons[int(np.argmin(d))]]
        # Where the person will be in 2 s (branches are exact), then drive the CAV there in a straight line.
        ahead = sim.branch(hold(states, 20)[None])
        target = ahead.others[0, ahead.others_ids.index(person), 20, :2]
        plan = hold(states, 20)
        w = np.linspace(0, 1, 21)[1:, None]
        plan[0, :, :2] = (1 - w) * states[0, :2] + w * target
        plan[0, :, 2] = math.atan2(*(target - states[0, :2])[::-1])
        plan[0, :, 3] = np.linalg.norm(target - states[0, :2]) / 2.0
        snaps = [snap, *sim.execute(plan)]
    ctrl_boxes, ctrl_speed, ctrl_valid, bg_boxes, bg_valid, bg_ids = stack_snapshots(snaps)
    p = bg_ids.index(person)
    assert box_overlap(ctrl_boxes[0, -1], bg_boxes[p, -1])
    metrics = episode_metrics(ctrl_boxes, ctrl_speed, ctrl_valid, bg_boxes, bg_valid, None,
                              np.zeros((*ctrl_valid.shape, 2)), np.zeros_like(ctrl_valid))
    assert metrics.first_collision[0] >= 0 and metrics.values["CR"] > 0


def test_background_vehicle_brakes_for_a_replayed_pedestrian_standing_in_its_lane(four_way: Path,
                                                                                 tmp_path: Path) -> None:
    config = SimConfig(area_radius_m=1e5)
    with CoSim(ScenarioSource.open(four_way), config) as sim:
        snap = sim.reset()
        cavs = set(sim.cav_ids)
        snaps = sim.execute(hold(sim.cav_states()[0], 40))
    # A background vehicle that SUMO drives at least 25 m in those 4 s, and where it is after 3 s.
    track = {v: [s.boxes()[s.ids.index(v)] for s in snaps if v in s.ids] for v in snap.ids if v not in cavs}
    moving = [v for v, b in track.items() if len(b) == 40 and snap.source[snap.ids.index(v)] == 1
              and math.dist(b[0][:2], b[-1][:2]) > 25]
    assert moving
    victim = moving[0]
    spot = track[victim][30]
    edited = tmp_path / "with-pedestrian"
    shutil.copytree(four_way, edited)
    t = dict(np.load(four_way / "tracks.npz"))
    steps = t["x"].shape[1]
    new = {"ids": 999_999, "object_type": 2, "x": spot[0], "y": spot[1], "z": 0.0, "heading": spot[2] + math.pi / 2,
           "vx": 0.0, "vy": 0.0, "length": 0.6, "width": 0.6, "height": 1.7, "valid": True, "is_sdc": False,
           "to_predict": False, "of_interest": False, "sumo_id": "", "disposition": DISPOSITIONS.index("replay")}
    for key, value in new.items():
        column = np.full((1, steps), value, t[key].dtype) if t[key].ndim == 2 else np.array([value], t[key].dtype)
        t[key] = np.concatenate([t[key], column])
    np.savez(edited / "tracks.npz", **t)
    with CoSim(ScenarioSource.open(edited), config) as sim:
        snap = sim.reset()
        assert "log999999" in snap.ids and snap.source[snap.ids.index("log999999")] == 2
        assert "log999999" in libsumo.vehicle.getIDList()  # SUMO knows it is there
        snaps = sim.execute(hold(sim.cav_states()[0], 80))
    boxes = [s.boxes()[s.ids.index(victim)] for s in snaps if victim in s.ids]
    ped = snaps[-1].boxes()[snaps[-1].ids.index("log999999")]
    assert len(boxes) == 80
    assert not any(box_overlap(b, ped) for b in boxes)
    assert snaps[-1].agents.speed[snaps[-1].ids.index(victim)] < 0.5
    assert box_overlap(track[victim][30], ped)  # without the pedestrian it drove through that spot


def test_sumo_collision_list_and_warnings_reach_the_caller() -> None:
    with CoSim(ScenarioSource.open(INTERSECTION), SimConfig(start_time=30.0, num_cavs=6)) as sim:
        sim.reset()
        states, _ = sim.cav_states()
        leader = next(((a, lead) for a, v in enumerate(sim.cav_ids)
                       if (lead := libsumo.vehicle.getLeader(v, 60.0)) and lead[0] not in sim.cav_ids), None)
        assert leader, "some CAV follows a background vehicle"
        a, (lead_id, _) = leader
        snap = sim.snapshot()
        row = snap.ids.index(lead_id)
        plan = hold(states, 1)
        plan[a, 0, :3] = [snap.agents.x[row], snap.agents.y[row], snap.agents.heading[row]]  # onto the leader
        (after,) = sim.execute(plan)
        involved = {frozenset((c[0], c[1])) for c in after.sumo_collisions}
        assert frozenset((sim.cav_ids[a], lead_id)) in involved
        assert "collision" in sim.log_file.read_text()


def test_sumo_persons_and_bicycles_reach_the_scene_context() -> None:
    from scorp_sumo.scene_arrays import AGENT_TYPES
    from scorp_sumo.sim.env import EnvConfig, ScorpEnv

    env = ScorpEnv(GRID / "grid_actuated.sumocfg", EnvConfig(sim=SimConfig(start_time=60.0, area_radius_m=1e5)))
    try:
        obs, info = env.reset(seed=0)
        snap = info["snapshot"]
        bikes = [v for v in snap.ids if not v.startswith("person:") and v in libsumo.vehicle.getIDList()
                 and libsumo.vehicle.getVehicleClass(v) == "bicycle"]
        assert bikes, "bicycles ride in this scenario"
        assert (snap.agents.kind[[snap.ids.index(v) for v in bikes]] == AGENT_TYPES.index("cyclist")).all()
        kinds = set(obs.agent_type[0, obs.agent_valid[0]].tolist())
        assert AGENT_TYPES.index("pedestrian") in kinds
    finally:
        env.close()


def test_a_disposed_simulation_leaves_no_temporary_log_and_a_given_log_dir_stays(tmp_path: Path) -> None:
    cfg = GRID / "grid_actuated.sumocfg"
    with CoSim(ScenarioSource.open(cfg), SimConfig(start_time=20.0)) as sim:
        sim.reset()
        temporary = sim.log_file.parent
        sim.reset()  # a reset keeps the folder: the episode log is read while the simulation lives
        assert temporary.is_dir() and sim.log_file.is_file()
    assert not temporary.exists()
    with CoSim(ScenarioSource.open(cfg), SimConfig(start_time=20.0, log_dir=str(tmp_path / "logs"))) as sim:
        sim.reset()
    assert (tmp_path / "logs" / "sumo.log").is_file()


def classes_of(ids: tuple[str, ...]) -> set[str]:
    return {libsumo.vehicle.getVehicleClass(v) for v in ids}


@pytest.mark.parametrize("name", ["grid_actuated", "random_mixed"])
def test_default_cavs_are_passenger_cars_and_other_classes_on_request(name: str) -> None:
    cfg = ROOT / "networks" / "sumo" / name / f"{name}.sumocfg"
    with CoSim(ScenarioSource.open(cfg), SimConfig(start_time=40.0, cav_selection="all")) as sim:
        sim.reset()
        others = {v: libsumo.vehicle.getVehicleClass(v) for v in libsumo.vehicle.getIDList() if v not in sim.cav_ids}
        assert classes_of(sim.cav_ids) == {"passenger"} and set(sim.cav_classes) == {"passenger"}
        assert {"truck"} <= set(others.values()), "trucks drive in this scenario: the filter has work to do"
        assert "of the passenger vehicles only (not candidates: " in sim.selection_note
        assert f"{sum(c == 'truck' for c in others.values())} truck" in sim.selection_note
        nearest = SimConfig(start_time=40.0, cav_classes="passenger,truck", num_cavs=32)
        explicit = next(v for v, c in others.items() if c != "passenger" and c != "truck")
    with CoSim(ScenarioSource.open(cfg), nearest) as sim:
        sim.reset()
        assert classes_of(sim.cav_ids) == {"passenger", "truck"}
        assert tuple(libsumo.vehicle.getVehicleClass(v) for v in sim.cav_ids) == sim.cav_classes
    with CoSim(ScenarioSource.open(cfg), SimConfig(start_time=40.0, cavs=explicit)) as sim:
        sim.reset()  # a listed vehicle is controlled whatever its class
        assert sim.cav_ids == (explicit,) and "passenger vehicles only" not in sim.selection_note
    with CoSim(ScenarioSource.open(cfg), SimConfig(start_time=40.0, cav_selection="all", cav_classes="all")) as sim:
        sim.reset()
        assert len(classes_of(sim.cav_ids)) > 2 and "vehicles only" not in sim.selection_note


def test_an_unknown_cav_class_is_a_clear_error() -> None:
    with pytest.raises(ValueError, match="cav_classes: bike is no SUMO vehicle class"):
        SimConfig(cav_classes="passenger,bike")
    with pytest.raises(ValueError, match="none given"):
        SimConfig(cav_classes=" , ")


@pytest.fixture(scope="module")
def bike_lanes(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 2 x 2 grid with a bike lane beside every car lane (netgenerate), cars and bicycles on the same roads."""
    folder = tmp_path_factory.mktemp("bike-lanes")
    subprocess.run([str(Path(sumo.SUMO_HOME) / "bin" / "netgenerate"), "--grid", "--grid.number", "2",
                    "--grid.length", "60", "--bikelanes.guess", "true", "--no-turnarounds", "true",
                    "-o", str(folder / "bikes.net.xml")], check=True, capture_output=True)
    trips = "".join(f'    <trip id="{kind}{i}" type="{kind}" depart="{i}" from="A0A1" to="B1B0"/>\n'
                    for i in range(3) for kind in ("car", "bike"))
    (folder / "bikes.rou.xml").write_text(
        '<routes>\n    <vType id="car" vClass="passenger"/>\n    <vType id="bike" vClass="bicycle"/>\n'
        f"{trips}</routes>\n")
    (folder / "bikes.sumocfg").write_text(
        '<configuration>\n  <input>\n    <net-file value="bikes.net.xml"/>\n    <route-files value="bikes.rou.xml"/>\n'
        "  </input>\n</configuration>\n")
    return folder / "bikes.sumocfg"


def test_bike_lanes_are_road_for_bicycles_only(bike_lanes: Path) -> None:
    net = sumolib.net.readNet(str(bike_lanes.with_name("bikes.net.xml")), withInternal=True)
    bike, car = (next(lane for lane in net.getEdge("A0A1").getLanes() if lane.allows(v) and not lane.allows(w))
                 for v, w in (("bicycle", "passenger"), ("passenger", "bicycle")))
    mid = [shapely.Point(sumolib.geomhelper.positionAtShapeOffset(lane.getShape(), lane.getLength() / 2))
           for lane in (bike, car)]
    cars, bikes = drivable_area(net), drivable_area(net, ("bicycle",))
    both = drivable_area(net, ("passenger", "bicycle"))
    assert cars.covers(mid[1]) and not cars.covers(mid[0])
    assert bikes.covers(mid[0]) and not bikes.covers(mid[1])
    assert both.covers(mid[0]) and both.covers(mid[1])
    with pytest.raises(ValueError, match="no vehicle class"):
        drivable_area(net, ())


def test_a_bicycle_cav_is_scored_against_the_bike_lanes_and_a_car_against_the_car_lanes(bike_lanes: Path) -> None:
    config = SimConfig(start_time=3.0, episode_seconds=6.0, cav_selection="all", cav_classes="all")
    with CoSim(ScenarioSource.open(bike_lanes), config) as sim:
        sim.reset(seed=0)
        assert set(sim.cav_classes) == {"passenger", "bicycle"}
        sim.hand_back_cavs()  # SUMO drives them, on their own lanes
        snaps = [sim.snapshot(), *sim.execute(None, config.episode_steps)]
        metrics = score_episode(sim, snaps)
        assert metrics.values["OR"] == 0.0
        road = road_map(sim)
        ctrl, _, valid, *_ = stack_snapshots(snaps)
        bicycles = np.array([c == "bicycle" for c in sim.cav_classes])
        assert valid[bicycles].any() and valid[~bicycles].any()
        # Against the other class's lanes each of them is off the road.
        car_map, bike_map = (road.maps[road.rows[np.flatnonzero(bicycles == b)[0]]] for b in (False, True))
        assert car_map.boxes_offroad(ctrl[bicycles], valid[bicycles]).any(axis=-1).all()
        assert bike_map.boxes_offroad(ctrl[~bicycles], valid[~bicycles]).any(axis=-1).all()
    with CoSim(ScenarioSource.open(bike_lanes), SimConfig(start_time=3.0, cav_selection="all")) as sim:
        sim.reset(seed=0)
        assert set(sim.cav_classes) == {"passenger"}


def test_evaluation_scores_with_the_environments_road_and_a_bundles_road_edges(real_bundle: Path) -> None:
    """The real record's logged vehicles replaying their own log are on the road: inside its WOMD road edges,
    though not always inside the SUMO lanes (WOMD lanes are narrower than the paved road)."""
    from scorp_sumo.evaluate.closed_loop import EpisodeTrace, drive_episode
    from scorp_sumo.sim.env import EnvConfig, ScorpEnv

    env = ScorpEnv(real_bundle, EnvConfig(sim=SimConfig(cav_selection="all", episode_seconds=4.0)))
    try:
        env.reset(seed=0)
        trace = EpisodeTrace()
        metrics = drive_episode(env.sim, "log", None, 0, trace=trace)
        road = road_map(env.sim)
        assert road.maps == env.road.maps and road.maps[0].road_edges is not None  # one builder, cached
        assert metrics.values["OR"] == 0.0
        ctrl, speed, valid, bg, bg_valid, _ = stack_snapshots(trace.snapshots)
        lanes_only = OffroadMap.build(drivable_area(env.sim.net))
        assert episode_metrics(ctrl, speed, valid, bg, bg_valid, lanes_only, ctrl[..., :2], valid).values["OR"] > 0
    finally:
        env.close()
