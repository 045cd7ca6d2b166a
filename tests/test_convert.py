"""`scorp convert` and the scenario bundle: SUMO runs the bundles, routes, fidelity, bad input, loader."""

from __future__ import annotations

import dataclasses
import itertools
import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from converters.bundle_format import FILES, MANIFEST, folder_name
from converters.convert import Configs, convert_all, convert_scenario
from converters.errors import ConversionError
from converters.womd import encode_scenario, read_scenario, write_tfrecord
from converters.womd.types import ObjectType
from scorp_sumo.bundle import BundleError, load_bundle
from scorp_sumo.cli import main

from conftest import BUNDLED_WOMD

SYNTHETIC = ("four_way", "highway_merge", "t_junction")


@pytest.fixture(scope="module")
def converted(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """Every bundled synthetic scenario (and the real record when present), converted once."""
    out = tmp_path_factory.mktemp("bundles")
    sources = [BUNDLED_WOMD / f"{name}.tfrecord" for name in SYNTHETIC]
    real = Path(__file__).resolve().parents[1].parent / "shared" / "womd" / "motion_data_one_scenario.tfrecord"
    if real.is_file():
        sources.append(real)
    outcomes = list(convert_all(sources, out, Configs(), workers=2))
    assert [o.status for o in outcomes] == ["converted"] * len(sources), [o.message for o in outcomes]
    return {Path(o.source).stem: out / o.folder for o in outcomes}


def _report(folder: Path) -> dict:
    return json.loads((folder / FILES["report"]).read_text())


@pytest.mark.parametrize("name", [*SYNTHETIC, "motion_data_one_scenario"])
def test_sumo_runs_bundle_and_inserts_vehicles(converted: dict[str, Path], name: str) -> None:
    if name not in converted:
        pytest.skip("real WOMD record absent")
    report = _report(converted[name])
    check, bundle = report["sumo_check"], load_bundle(converted[name])
    assert check["errors"] == []
    assert "teleports" in check and not isinstance(check["teleports"], int)  # none possible: not a fake 0
    # Every routed vehicle enters plain SUMO; those that stand where their log moves are listed.
    assert check["routed"] == len(bundle.tracks.where("routed")) > 0 and check["never_inserted"] == []
    assert all(s["standing_s"] >= 2.0 for s in check["stuck_over_2s"])
    assert check["moving_vehicle_steps"] > 0 and 0 < check["sumo_driven_pct"] <= 100.0
    assert check["displacement_m"]["max"] >= check["displacement_m"]["p90"] >= check["displacement_m"]["median"]


@pytest.mark.parametrize("name", [*SYNTHETIC, "motion_data_one_scenario"])
def test_plain_sumo_shows_the_logged_signal_states(converted: dict[str, Path], name: str) -> None:
    """The bundle's .sumocfg alone (no co-simulation setting anything) replays every logged light state."""
    if name not in converted:
        pytest.skip("real WOMD record absent")
    import libsumo

    bundle = load_bundle(converted[name])
    signals = bundle.signals
    libsumo.start(["sumo", "-c", str(bundle.sumocfg), "--no-warnings", "true", "--no-step-log", "true"])
    try:
        checked = 0
        for _ in range(bundle.num_steps + 20):
            k = round(libsumo.simulation.getTime() / bundle.dt)
            if k >= bundle.num_steps:
                break
            for j, tls in enumerate(signals.tls_ids):
                if signals.tls_states[k, j]:
                    assert libsumo.trafficlight.getRedYellowGreenState(tls) == signals.tls_states[k, j], (tls, k)
                    checked += 1
            libsumo.simulationStep()
    finally:
        libsumo.close()
    assert checked >= (bundle.num_steps - bundle.current_time_index) * len(signals.tls_ids)


@pytest.mark.parametrize("name", [*SYNTHETIC, "motion_data_one_scenario"])
def test_routes_and_log_fidelity(converted: dict[str, Path], name: str) -> None:
    if name not in converted:
        pytest.skip("real WOMD record absent")
    report = _report(converted[name])
    agents = report["agents"]
    # "Moving": every vehicle that moves more than 1 m in its log, counted from the log itself.
    bundle = load_bundle(converted[name])
    t = bundle.tracks
    moving = {int(t.ids[i]) for i in range(len(t.ids)) if t.object_type[i] == 1 and t.valid[i].any() and np.hypot(
        t.x[i, t.valid[i]] - t.x[i, t.valid[i]][0], t.y[i, t.valid[i]] - t.y[i, t.valid[i]][0]).max() > 1.0}
    assert agents["moving_vehicles"] == len(moving) > 0
    routed = {int(t.ids[i]) for i in t.where("routed")}
    assert agents["moving_vehicles_routed"] == len(moving & routed)
    # Every moving vehicle that is not routed is listed with its reason, and every route cut short too.
    assert {a["track_id"] for a in agents["moving_not_routed"]} == moving - routed
    assert all(a["reason"] for a in agents["moving_not_routed"])
    assert agents["moving_routed_full_path_pct"] >= 85.0
    fidelity = report["log_fidelity"]
    assert fidelity["offroad_pct_vs_road_edges"] < 1.0
    assert fidelity["offroad_pct_vs_sumo_lanes"] is not None


@pytest.mark.parametrize("name", [*SYNTHETIC, "motion_data_one_scenario"])
def test_network_fidelity_is_measured_both_ways(converted: dict[str, Path], name: str) -> None:
    """Shape gaps WOMD → SUMO and SUMO → WOMD, lane lengths, topology from SUMO's own connections; thresholds
    any converted record meets, and the worst length figure recomputed here from the bundle's own files."""
    if name not in converted:
        pytest.skip("real WOMD record absent")
    import sumolib

    network = _report(converted[name])["network"]
    assert network["topology_pct"] >= 95.0 and network["exit_links_kept"] <= network["exit_links"]
    assert network["shape_gap_m"]["p90"] <= 0.1 and network["shape_gap_m"]["max"] <= 1.0
    # No SUMO lane strays more than 1 m from the WOMD lanes it carries (netconvert's overlap avoidance moved
    # lane starts 2 m sideways); none loses or gains more than 5 m (a lane swallowed by a junction did: 40 m
    # became 0.5 m).
    assert network["shape_gap_back_m"]["p90"] <= 0.1 and network["shape_gap_back_m"]["max"] <= 1.0
    assert network["length_diff_m"]["p50"] <= 0.5 and network["length_diff_m"]["max"] <= 5.0
    bundle = load_bundle(converted[name])
    worst = network["length_worst_lanes"][0]
    k = int(np.flatnonzero((bundle.map.kind == 0) & (bundle.map.feature_id == worst["lane"]))[0])
    points = bundle.map.points[bundle.map.offsets[k]:bundle.map.offsets[k + 1], :2]
    assert np.hypot(*np.diff(points, axis=0).T).sum() == pytest.approx(worst["womd_m"], abs=0.01)
    net = sumolib.net.readNet(str(bundle.net), withInternal=True)
    pieces = bundle.manifest["lane_to_sumo"][str(worst["lane"])]
    if all(not e.startswith(":") for e, _ in pieces):  # normal lanes only: their lengths add up
        carried = sum(net.getLane(f"{e}_{i}").getLength() for e, i in pieces)
        assert carried >= worst["sumo_m"] - 0.01


@pytest.mark.parametrize("name", SYNTHETIC)
def test_routes_pass_the_last_logged_position(converted: dict[str, Path], name: str) -> None:
    """A log that ends on the network (inside a junction, mid-turn, too) ends on its route: the route continues
    along the turn the log took, not the straightest way on."""
    import shapely
    import sumolib

    bundle = load_bundle(converted[name])
    net = sumolib.net.readNet(str(bundle.net), withInternal=True)
    everywhere = shapely.MultiLineString([np.asarray(lane.getShape())[:, :2] for e in net.getEdges()
                                          for lane in e.getLanes()])
    t = bundle.tracks
    far = []
    for agent in bundle.agents:
        if agent["disposition"] != "routed":
            continue
        edges = [net.getEdge(e) for e in agent["route"]]
        lanes = [lane.getShape() for e in edges for lane in e.getLanes()]
        for a, b in itertools.pairwise(edges):
            lanes += [net.getLane(c.getViaLaneID()).getShape() for c in a.getConnections(b) if c.getViaLaneID()]
        i = agent["index"]
        k = int(np.flatnonzero(t.valid[i])[-1])
        front = (t.x[i, k] + 0.5 * t.length[i, k] * np.cos(t.heading[i, k]),
                 t.y[i, k] + 0.5 * t.length[i, k] * np.sin(t.heading[i, k]))
        gap = shapely.distance(shapely.Point(front), shapely.MultiLineString([np.asarray(s)[:, :2] for s in lanes]))
        if gap > 2.0 and shapely.distance(shapely.Point(front), everywhere) <= 1.0:
            far.append((agent["sumo_id"], round(float(gap), 1)))
    assert far == []


def test_lane_changer_gets_a_route(converted: dict[str, Path]) -> None:
    bundle = load_bundle(converted["highway_merge"])
    net_lanes = {}
    for agent in bundle.agents:
        if agent["disposition"] == "routed":
            net_lanes[agent["track_id"]] = agent["route"]
    assert len(net_lanes) == len(bundle.tracks.where("routed"))
    # The merge's ramp vehicles and lane changers are all routed (the report would list them otherwise).
    assert not _report(converted["highway_merge"])["agents"]["not_routed"]


def test_bundle_loads_with_consistent_parts(converted: dict[str, Path]) -> None:
    bundle = load_bundle(converted["four_way"])
    s = read_scenario(BUNDLED_WOMD / "four_way.tfrecord")
    assert bundle.scenario_id == s.scenario_id
    np.testing.assert_array_equal(bundle.tracks.x, s.tracks.x)
    assert bundle.tracks.is_sdc.sum() == 1 and bundle.tracks.is_sdc[s.sdc_track_index]
    assert bundle.begin_time == pytest.approx(s.current_time_index * 0.1)
    assert len(bundle.map.polylines("lane")) == len(s.lanes)
    assert len(bundle.map.polylines("road_edge")) == len(s.road_edges)
    # The signal table drives SUMO traffic lights: one state string per step and tls, right length.
    assert bundle.signals.tls_states.shape == (s.num_steps, len(bundle.signals.tls_ids)) and bundle.signals.tls_ids
    assert len({len(x) for x in bundle.signals.tls_states[:, 0]}) == 1
    assert set("".join(bundle.signals.tls_states[:, 0])) & set("rR") and set("".join(
        bundle.signals.tls_states[:, 0])) & set("gG")
    routed = [a for a in bundle.agents if a["disposition"] == "routed"]
    assert all(bundle.tracks.sumo_id[a["index"]] == a["sumo_id"] for a in routed)
    assert 'insertionChecks="none"' in bundle.routes.read_text()
    assert bundle.sumocfg.is_file()


def test_rerun_skips_and_force_rebuilds(tmp_path: Path) -> None:
    src = BUNDLED_WOMD / "t_junction.tfrecord"
    first = list(convert_all([src], tmp_path, Configs()))
    assert [o.status for o in first] == ["converted"]
    stamp = (tmp_path / first[0].folder / MANIFEST).stat().st_mtime_ns
    assert [o.status for o in convert_all([src], tmp_path, Configs())] == ["skipped"]
    assert [o.status for o in convert_all([src], tmp_path, Configs(), force=True)] == ["converted"]
    assert (tmp_path / first[0].folder / MANIFEST).stat().st_mtime_ns != stamp
    assert [p.name for p in tmp_path.iterdir()] == [first[0].folder]  # no temporary leftovers


# --- bad input ----------------------------------------------------------------------------------

def _pedestrians_only(scenario):
    t = scenario.tracks
    kinds = np.full_like(t.object_type, ObjectType.PEDESTRIAN)
    return dataclasses.replace(scenario, scenario_id="peds", tracks=dataclasses.replace(t, object_type=kinds),
                               sdc_track_index=-1, tracks_to_predict=())


def test_bad_scenarios_fail_alone_and_leave_nothing(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    good = read_scenario(BUNDLED_WOMD / "t_junction.tfrecord")
    crafted = dataclasses.replace(good, scenario_id="../x")
    degenerate = dataclasses.replace(
        good, scenario_id="degenerate",
        lanes={k: dataclasses.replace(v, polyline=v.polyline[:1]) for k, v in good.lanes.items()})
    src = tmp_path / "mixed.tfrecord"
    write_tfrecord(src, [encode_scenario(s) for s in (_pedestrians_only(good), crafted, degenerate, good)])
    out = tmp_path / "out"
    assert main(["convert", str(src), "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert "scenario peds: no vehicle tracks" in err
    assert "scenario degenerate: no usable lanes" in err
    # The crafted id stays inside --out; the good scenario converts beside it.
    assert sorted(p.name for p in out.iterdir()) == sorted([folder_name("../x", ""), folder_name(good.scenario_id,
                                                                                                 "")])
    assert not (tmp_path / "x").exists()
    assert all((p / MANIFEST).is_file() for p in out.iterdir())


def test_ids_that_sanitise_alike_get_their_own_folders(tmp_path: Path) -> None:
    good = read_scenario(BUNDLED_WOMD / "t_junction.tfrecord")
    src = tmp_path / "alike.tfrecord"
    write_tfrecord(src, [encode_scenario(dataclasses.replace(good, scenario_id=i)) for i in ("a/b", "a_b", "a b")])
    out = tmp_path / "out"
    configs = Configs(convert=dataclasses.replace(Configs().convert, check_seconds=0))
    outcomes = list(convert_all([src], out, configs))
    assert [o.status for o in outcomes] == ["converted"] * 3
    assert len({o.folder for o in outcomes}) == 3 and "a_b" in {o.folder for o in outcomes}
    assert sorted(load_bundle(out / o.folder).scenario_id for o in outcomes) == ["a b", "a/b", "a_b"]
    # A complete bundle of another scenario in a folder is not taken for this one: rerunning rebuilds it.
    shutil.rmtree(out / "a_b")
    shutil.copytree(out / next(o.folder for o in outcomes if o.scenario_id == "a/b"), out / "a_b")
    again = {o.scenario_id: o.status for o in convert_all([src], out, configs)}
    assert again == {"a/b": "skipped", "a_b": "converted", "a b": "skipped"}
    assert load_bundle(out / "a_b").scenario_id == "a_b"


def test_failure_mid_way_leaves_no_half_bundle(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import converters.convert as convert

    def broken_check(*_args, **_kwargs):
        raise ConversionError("scenario x: SUMO run of the bundle failed: injected")

    monkeypatch.setattr(convert, "run_scenario", broken_check)
    good = read_scenario(BUNDLED_WOMD / "t_junction.tfrecord")
    with pytest.raises(ConversionError, match="injected"):
        convert_scenario(good, tmp_path, Configs())
    assert list(tmp_path.iterdir()) == []


def test_unwritable_output_folder(unwritable_folder: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["convert", str(BUNDLED_WOMD / "t_junction.tfrecord"), "--out", str(unwritable_folder)]) == 1
    assert "cannot write there" in capsys.readouterr().err
    assert list(unwritable_folder.iterdir()) == []


@pytest.mark.parametrize("where", ["file", "file/below"])
def test_output_path_that_cannot_be_a_folder(tmp_path: Path, capsys: pytest.CaptureFixture[str], where: str) -> None:
    (tmp_path / "file").write_text("not a folder")
    out = tmp_path / where
    assert main(["convert", str(BUNDLED_WOMD / "t_junction.tfrecord"), "--out", str(out)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(tmp_path / "file") in err[0]
    assert (tmp_path / "file").read_text() == "not a folder"


def test_loader_refuses_broken_bundles(converted: dict[str, Path], tmp_path: Path) -> None:
    copy = tmp_path / "b"
    shutil.copytree(converted["t_junction"], copy)
    manifest = json.loads((copy / MANIFEST).read_text())
    (copy / MANIFEST).write_text(json.dumps({**manifest, "version": 999}))
    with pytest.raises(BundleError, match="format version 999"):
        load_bundle(copy)
    (copy / MANIFEST).write_text(json.dumps(manifest))
    (copy / FILES["tracks"]).write_bytes(b"garbage")
    with pytest.raises(BundleError, match=r"tracks\.npz: not a readable \.npz file"):
        load_bundle(copy)
    (copy / FILES["tracks"]).unlink()
    with pytest.raises(BundleError, match=r"tracks\.npz: missing"):
        load_bundle(copy)
