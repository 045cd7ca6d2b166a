"""Closed-loop episodes of a driver: the log driver reproduces the log, the others are scored the same way."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from scorp_sumo.evaluate import closed_loop_episode
from scorp_sumo.planner import Planner

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.usefixtures("one_thread")


def test_log_driver_tracks_the_log_and_the_planner_is_scored_against_it(four_way_bundle: Path) -> None:
    planner = Planner.from_checkpoint(ROOT / "networks/checkpoints/small.pt")
    log = closed_loop_episode(planner, four_way_bundle, seed=0, driver="log", episode_seconds=3.0)
    assert log["ADE"] < 0.3 and log["CR"] == 0.0 and log["OR"] == 0.0  # the recorded drive is clean
    cv = closed_loop_episode(planner, four_way_bundle, seed=0, driver="cv", episode_seconds=3.0)
    planned = closed_loop_episode(planner, four_way_bundle, seed=0, driver="planner", episode_seconds=3.0)
    again = closed_loop_episode(planner, four_way_bundle, seed=0, driver="planner", episode_seconds=3.0)
    assert planned == again  # seeded: SUMO and the planner's sampling
    for row in (cv, planned):
        assert set(row) >= {"CR", "OR", "AS", "ADE"} and all(math.isfinite(row[k]) for k in ("CR", "OR", "AS", "ADE"))
        assert row["ADE"] > log["ADE"]  # leaving the log shows in ADE
    with pytest.raises(ValueError, match="driver must be one of"):
        closed_loop_episode(planner, four_way_bundle, seed=0, driver="idm")


def test_log_driver_takes_a_cav_out_where_its_log_ends(real_bundle: Path) -> None:
    """The real record: of the 31 vehicles nearest its SDC, many tracks end within 8 s (WOMD loses the object,
    and may go on with the same car under a new id). Held at its last pose, such a CAV became a parked car that
    others drove into: the log row collided at 13 of 31 CAVs, every contact with an agent the log had no pose
    for. Each CAV is now in the simulation exactly while its log has a pose left, and sits on its log there."""
    from scorp_sumo.evaluate.closed_loop import EpisodeTrace, drive_episode
    from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig
    from scorp_sumo.sim.env import stack_snapshots

    config = SimConfig(cav_selection="all", max_cavs=32, episode_seconds=8.0)
    with CoSim(ScenarioSource.open(real_bundle), config) as sim:
        trace = EpisodeTrace()
        metrics = drive_episode(sim, "log", None, seed=0, trace=trace)
        ref, ref_valid = sim.reference  # (A, S - 1, 3), (A, S - 1): the log after the start
        ctrl, _, valid, *_ = stack_snapshots(trace.snapshots)  # (A, S, 5), (A, S)
        ended = np.flip(np.cumsum(np.flip(ref_valid, 1), 1), 1) == 0  # (A, S - 1): no logged pose from then on
        lost = sim.lost_cavs
    assert ended.any(axis=1).sum() >= 10  # the case is there: tracks that end within the episode
    assert np.array_equal(valid[:, 1:], ~ended)  # in exactly while its log has a pose left
    assert {v for v, why in lost.items() if why.startswith("its log ends")} == {
        v for v, gone in zip(sim.cav_ids, ended.any(axis=1), strict=True) if gone}
    both = valid[:, 1:] & ref_valid
    assert np.abs(ctrl[:, 1:, :2][both] - ref[..., :2][both]).max() < 0.01  # where it is, it is on its log
    assert metrics.values["CR"] < 5.0  # was 41.9 %: one contact is left, with a car SUMO drove on past its log


# --- scorp evaluate ---------------------------------------------------------------------------------

def queue_scenario(folder: Path) -> Path:
    """A straight 600 m road with a queue standing at its middle (a stopped leader and two behind it) and the
    vehicle 'cav' coming up behind at 15 m/s, built with netconvert; returns its .sumocfg."""
    import subprocess

    import sumo

    folder.mkdir(parents=True, exist_ok=True)
    (folder / "q.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="600" y="0"/></nodes>\n')
    (folder / "q.edg.xml").write_text('<edges><edge id="ab" from="a" to="b" numLanes="1" speed="20"/></edges>\n')
    subprocess.run([str(Path(sumo.SUMO_HOME) / "bin" / "netconvert"), "-n", "q.nod.xml", "-e", "q.edg.xml",
                    "-o", "q.net.xml", "--no-warnings"], cwd=folder, check=True, capture_output=True)
    (folder / "q.rou.xml").write_text(
        '<routes><route id="r" edges="ab"/>'
        '<vehicle id="lead" route="r" depart="0" departPos="300" departSpeed="0">'
        '<stop lane="ab_0" endPos="300" duration="1000"/></vehicle>'
        '<vehicle id="q1" route="r" depart="0" departPos="290" departSpeed="0"/>'
        '<vehicle id="q2" route="r" depart="0" departPos="280" departSpeed="0"/>'
        '<vehicle id="cav" route="r" depart="0" departPos="200" departSpeed="15"/></routes>\n')
    (folder / "q.sumocfg").write_text(
        '<configuration><input><net-file value="q.net.xml"/><route-files value="q.rou.xml"/></input>'
        '</configuration>\n')
    return folder / "q.sumocfg"


def _evaluate(out: Path, planners: tuple[str, ...], scenarios: tuple[str, ...], workers: int = 1,
              **sim: object) -> dict:
    from scorp_sumo.evaluate.run import EvaluateConfig, evaluate
    from scorp_sumo.sim.cosim import SimConfig

    config = EvaluateConfig(planner=planners, scenarios=scenarios, out=str(out), seeds=2, workers=workers)
    return evaluate(config, SimConfig(**{"episode_seconds": 3.0, **sim}), progress=False)


def test_evaluate_tables_repeat_exactly_and_rank_the_obvious_cases(four_way_bundle: Path, tmp_path: Path) -> None:
    import json

    small = str(ROOT / "networks/checkpoints/small.pt")
    scenarios = (str(four_way_bundle), str(ROOT / "networks/sumo/intersection/intersection.sumocfg"))
    first = _evaluate(tmp_path / "a", ("log", "sumo", "cv", small), scenarios)
    _evaluate(tmp_path / "b", ("log", "sumo", "cv", small), scenarios, workers=2)  # whatever the worker count
    for name in ("table.md", "results.csv", "results.json"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    rows = {(r["planner"], r["scenario"], r["seed"]): r for r in first["episodes"]}
    assert len(rows) == 4 * 2 * 2
    for seed in (0, 1):
        log = rows[("log", str(four_way_bundle), seed)]
        assert log["status"] == "ok" and log["values"]["ADE"] < 1e-6  # the log driver is the log
        assert rows[("log", scenarios[1], seed)]["status"] == "skipped"  # a plain .sumocfg has no log
        assert rows[("small", str(four_way_bundle), seed)]["values"]["ADE"] > 0.0
    table = (tmp_path / "a" / "table.md").read_text()
    assert "| small |" in table and "no log" in table
    config = json.loads((tmp_path / "a" / "config.json").read_text())
    assert config["sim"]["max_cavs"] == 8  # the small preset's N_a bounds every row's CAVs
    assert config["checkpoints"][small]["preset"] == "small"


def test_constant_velocity_into_a_queue_collides_where_sumo_brakes(tmp_path: Path) -> None:
    sumocfg = queue_scenario(tmp_path / "queue")
    results = _evaluate(tmp_path / "out", ("sumo", "cv"), (str(sumocfg),), cavs="cav", start_time=1.0,
                        episode_seconds=8.0)
    by = {row["planner"]: row["metrics"]["CR"][0] for row in results["summary"]}
    assert by["cv"] == 100.0 and by["sumo"] == 0.0


def test_plain_sumocfgs_of_others_evaluate_unchanged(tmp_path: Path) -> None:
    """Random flows and persons (random_mixed), actuated lights and persons (grid_actuated): files untouched."""
    import hashlib

    folders = [ROOT / "networks/sumo/random_mixed", ROOT / "networks/sumo/grid_actuated"]
    digest = {p: hashlib.sha256(p.read_bytes()).hexdigest() for f in folders for p in f.iterdir()}
    results = _evaluate(tmp_path / "out", ("sumo", "cv"), tuple(str(f) for f in folders))
    assert {r["status"] for r in results["episodes"]} == {"ok"} and len(results["episodes"]) == 2 * 2 * 2
    assert all(r["cavs"] >= 1 for r in results["episodes"])
    assert digest == {p: hashlib.sha256(p.read_bytes()).hexdigest() for f in folders for p in f.iterdir()}


def test_a_scenario_that_cannot_open_is_a_note_and_the_others_go_on(four_way_bundle: Path, tmp_path: Path) -> None:
    broken = tmp_path / "broken"
    broken.mkdir()
    (broken / "bundle.json").write_text("{not json")
    results = _evaluate(tmp_path / "out", ("cv",), (str(broken), str(four_way_bundle)))
    assert [r["status"] for r in results["episodes"]] == ["ok", "ok"]
    assert any(note.startswith(f"{broken}: not evaluated: ") for note in results["notes"])
    assert f"{broken}: not evaluated" in (tmp_path / "out" / "table.md").read_text()


def test_bad_checkpoint_stops_before_anything_runs(four_way_bundle: Path, tmp_path: Path) -> None:
    from scorp_sumo.cli import main

    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a checkpoint")
    code = main(["evaluate", "--planner", "cv", "--planner", str(bad), "--scenarios", str(four_way_bundle),
                 "--out", str(tmp_path / "out")])
    assert code != 0 and not (tmp_path / "out").exists()


def test_scenarios_resolve_from_folders_files_and_lists(four_way_bundle: Path, tmp_path: Path) -> None:
    from scorp_sumo.evaluate.scenarios import resolve_scenarios

    sumo = ROOT / "networks/sumo"
    found = resolve_scenarios([sumo])
    assert found == sorted(sumo.glob("*/*.sumocfg")) and len(found) == 6
    listing = tmp_path / "list.txt"
    listing.write_text(f"# held-out\n{four_way_bundle}\n\n{sumo / 'merge/merge.sumocfg'}  # a merge\n"
                       f"{four_way_bundle}\n")
    assert resolve_scenarios([listing, four_way_bundle]) == [four_way_bundle, sumo / "merge/merge.sumocfg"]
    # A bundle's own .sumocfg is the bundle, not a scenario of its own.
    assert resolve_scenarios([four_way_bundle.parent]) == [four_way_bundle]
    listing.write_text("missing/scenario\n")
    with pytest.raises(FileNotFoundError, match=r"list\.txt line 1: .*missing/scenario"):
        resolve_scenarios([listing])


def test_pooled_metrics_weigh_episodes_by_their_agents_and_steps() -> None:
    from scorp_sumo.evaluate.table import summarise
    from scorp_sumo.metrics import pooled

    one = {"CR": (1.0, 4), "OR": (0.0, 4), "AS": (40.0, 10), "ADE": (5.0, 10), "Kin": (0.0, 9),
           "CR_step": (3.0, 10), "OR_step": (0.0, 10)}
    two = {"CR": (0.0, 1), "OR": (math.nan, 0), "AS": (10.0, 10), "ADE": (1.0, 10), "Kin": (3.0, 9),
           "CR_step": (0.0, 10), "OR_step": (math.nan, 0)}
    got = pooled([one, two])
    assert got["CR"] == pytest.approx(20.0) and got["OR"] == 0.0 and got["AS"] == 2.5
    assert got["ADE"] == pytest.approx(0.3) and got["Kin"] == pytest.approx(100 * 3 / 18)
    assert got["CR_step"] == pytest.approx(15.0) and got["OR_step"] == 0.0
    assert math.isnan(pooled([two])["OR"]) and math.isnan(pooled([two])["OR_step"])
    rows = [{"planner": "p", "scenario": "a", "seed": s, "status": "ok", "counts": c} for s, c in ((0, one), (1, two))]
    rows.append({"planner": "p", "scenario": "b", "seed": 1, "status": "failed", "counts": {}})
    (summary,) = summarise(rows, ["p"], [0, 1])
    assert summary["metrics"]["CR"] == pytest.approx((12.5, math.sqrt(2 * 12.5**2)))  # seeds 25 % and 0 %
    assert summary["episodes"] == {"ok": 2, "failed": 1, "skipped": 0} and summary["compared"] == 2


def test_on_the_bundled_scenarios_constant_velocity_fails_more_than_sumo(four_way_bundle: Path, tmp_path: Path) -> None:
    results = _evaluate(tmp_path / "out", ("sumo", "cv"), (str(ROOT / "networks/sumo"), str(four_way_bundle)),
                        episode_seconds=8.0)
    by = {row["planner"]: row["metrics"] for row in results["summary"]}
    assert {r["status"] for r in results["episodes"]} == {"ok"}
    assert by["cv"]["CR"][0] >= by["sumo"]["CR"][0] and by["cv"]["OR"][0] > by["sumo"]["OR"][0] + 5.0


def test_an_episode_that_fails_is_a_row_with_its_reason_and_the_others_go_on(four_way_bundle: Path,
                                                                              tmp_path: Path) -> None:
    sumocfg = queue_scenario(tmp_path / "queue")  # by t = 1500 s every vehicle has left: nothing to control
    results = _evaluate(tmp_path / "out", ("cv",), (str(sumocfg), str(four_way_bundle)), start_time=1500.0)
    status = {(r["scenario"], r["seed"]): r["status"] for r in results["episodes"]}
    assert status == {(str(sumocfg), 0): "failed", (str(sumocfg), 1): "failed",
                      (str(four_way_bundle), 0): "ok", (str(four_way_bundle), 1): "ok"}
    table = (tmp_path / "out" / "table.md").read_text()
    assert f"cv on {sumocfg} (seed 0): SimulationError: " in table and "no vehicle to control" in table
    assert "| cv |" in table and "2 / 4" in table
