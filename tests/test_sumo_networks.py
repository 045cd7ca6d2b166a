"""The bundled plain SUMO scenarios in networks/sumo/: they run in real libsumo and match their generator."""

from __future__ import annotations

import importlib.util
import itertools
import re
import sys
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path

import libsumo
import pytest

from scorp_sumo.sim.versions import PACKAGES, one_sumo_version, sumo_versions

ROOT = Path(__file__).resolve().parents[1]
BUNDLED = ROOT / "networks" / "sumo"
NAMES = ("intersection", "merge", "arterial")
STEP = 0.1  # s, the step length of every bundled .sumocfg


def load_generator(name: str = "make_sumo_networks"):
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


@pytest.fixture
def simulate() -> Iterator:
    """simulate(name, steps) yields the sim time after each step; libsumo holds one simulation per process."""

    def run(name: str, steps: int) -> Iterator[float]:
        libsumo.start(["sumo", "-c", str(BUNDLED / name / f"{name}.sumocfg"), "--no-warnings", "true"])
        for _ in range(steps):
            libsumo.simulationStep()
            yield libsumo.simulation.getTime()

    yield run
    libsumo.close()


@pytest.mark.parametrize("name", NAMES)
def test_runs_30_s_without_teleports_with_every_flow_busy(simulate, name):
    flows = {f.get("id") for f in ET.parse(BUNDLED / name / f"{name}.rou.xml").getroot().iter("flow")}
    departed: set[str] = set()
    teleports = collisions = busiest_after_20_s = 0
    for time in simulate(name, 300):
        teleports += libsumo.simulation.getStartingTeleportNumber()
        collisions += len(libsumo.simulation.getCollisions())
        departed.update(libsumo.simulation.getDepartedIDList())
        if time > 20.0:
            busiest_after_20_s = max(busiest_after_20_s, libsumo.vehicle.getIDCount())
    assert teleports == 0
    assert collisions == 0
    assert busiest_after_20_s >= 10
    # sumo silently ignores a flow listed out of begin order; every flow must have inserted a vehicle.
    assert {vid.rsplit(".", 1)[0] for vid in departed} == flows


def test_intersection_cycles_its_program_and_stops_traffic_at_red(simulate):
    states: set[str] = set()
    stopped_at_red: set[str] = set()
    for _ in simulate("intersection", 1000):  # 100 s: longer than one 90 s cycle
        states.add(libsumo.trafficlight.getRedYellowGreenState("C"))
        for vid in libsumo.vehicle.getIDList():
            upcoming = libsumo.vehicle.getNextTLS(vid)
            if libsumo.vehicle.getSpeed(vid) < 0.1 and upcoming and upcoming[0][0] == "C" and upcoming[0][3] == "r":
                stopped_at_red.add(vid)
    (program,) = libsumo.trafficlight.getAllProgramLogics("C")
    assert len(states) >= 2
    assert states == {phase.state for phase in program.phases}
    assert stopped_at_red


def test_merge_ramp_vehicles_leave_the_acceleration_lane(simulate):
    merged: set[str] = set()
    on_acceleration_lane: set[str] = set()
    for _ in simulate("merge", 300):
        for vid in libsumo.vehicle.getIDList():
            if not vid.startswith("on_ramp."):
                continue
            lane = libsumo.vehicle.getLaneID(vid)
            if lane == "hw_merge_0":
                on_acceleration_lane.add(vid)
            elif vid in on_acceleration_lane and (lane.startswith("hw_out_") or lane in ("hw_merge_1", "hw_merge_2")):
                merged.add(vid)
    assert libsumo.edge.getLaneNumber("hw_merge") == 3
    assert libsumo.edge.getLaneNumber("hw_out") == 2
    assert merged


def test_arterial_has_three_lanes_each_way_and_vehicles_change_lanes(simulate):
    last: dict[str, tuple[str, int]] = {}
    changed: set[str] = set()
    for _ in simulate("arterial", 300):
        for vid in libsumo.vehicle.getIDList():
            now = (libsumo.vehicle.getRoadID(vid), libsumo.vehicle.getLaneIndex(vid))
            if vid in last and last[vid][0] == now[0] and last[vid][1] != now[1]:
                changed.add(vid)
            last[vid] = now
    main = ("W", "J1", "J2", "J3", "E")
    for a, b in itertools.pairwise(main):
        assert libsumo.edge.getLaneNumber(f"{a}_{b}") == 3
        assert libsumo.edge.getLaneNumber(f"{b}_{a}") == 3
    assert set(libsumo.trafficlight.getIDList()) == {"J1", "J2", "J3"}
    assert changed


def net_body(path: Path) -> tuple[str, str]:
    """(netconvert version, the net without its header comment, which holds the date)."""
    text = path.read_text()
    version = re.search(r"by Eclipse SUMO netconvert (?:Version )?(\S+)", text)
    return (version.group(1) if version else "?"), re.sub(r"<!-- generated on .*?-->", "", text, count=1, flags=re.S)


def test_committed_files_match_the_generator(tmp_path):
    written = load_generator().main(tmp_path)
    assert {p.relative_to(tmp_path) for p in written} == {
        p.relative_to(BUNDLED) for name in NAMES for p in (BUNDLED / name).rglob("*") if p.is_file()}
    for path in written:
        committed = BUNDLED / path.relative_to(tmp_path)
        if path.suffixes[-2:] != [".net", ".xml"]:
            assert path.read_text() == committed.read_text(), f"{committed} drifted: rerun the script"
            continue
        (new_version, new), (old_version, old) = net_body(path), net_body(committed)
        assert new_version == old_version, f"{committed.name} was built by netconvert {old_version}, this is " \
                                           f"{new_version}: pyproject pins the SUMO that wrote it"
        assert new == old, f"{committed} drifted from its sources: rerun scripts/make_sumo_networks.py"


def test_one_sumo_version_is_installed_and_loaded():
    found = sumo_versions()
    assert set(found) == {*PACKAGES, "libsumo (loaded)"}
    assert one_sumo_version() == found["eclipse-sumo"] == found["libsumo (loaded)"], found
    # The binaries that netconvert and sumo run are that release too.
    assert load_generator("make_random_scenarios").sumo_version() == found["eclipse-sumo"]


def test_random_scenarios_match_their_generator_and_carry_their_randomness(tmp_path):
    generator = load_generator("make_random_scenarios")
    written = generator.main(tmp_path)
    assert {p.relative_to(tmp_path) for p in written} == {
        p.relative_to(BUNDLED) for name in generator.NAMES for p in (BUNDLED / name).rglob("*") if p.is_file()}
    text = {name: "".join(p.read_text() for p in (BUNDLED / name).glob("*.xml")) for name in generator.NAMES}
    assert all(re.search(r'sigma="0\.[1-9]', t) for t in text.values())
    assert 'type="actuated"' in text["grid_actuated"] and "<person" in text["grid_actuated"]
    assert "exp(" in text["grid_actuated"]  # Poisson flows
    assert "<routeDistribution" in text["spider_routes"] and 'probability="0.25"' in text["spider_routes"]
    assert 'departLane="random"' in text["random_mixed"] and "<person" in text["random_mixed"]
    committed_version = re.search(r"with SUMO (\S+)\. -->", (BUNDLED / "grid_actuated" / "grid_actuated.sumocfg")
                                  .read_text()).group(1)
    # pyproject pins SUMO to the version that wrote them: another one is an install that does not follow it.
    assert committed_version == generator.sumo_version(), \
        f"the scenarios were made with SUMO {committed_version}, this install has {generator.sumo_version()}"
    for path in written:
        assert path.read_text() == (BUNDLED / path.relative_to(tmp_path)).read_text(), f"{path.name} drifted"
