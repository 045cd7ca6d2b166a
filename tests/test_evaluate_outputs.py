"""`scorp evaluate`'s output folder, failures and rows: a user's files are never touched, bad inputs are one-line
errors before anything runs, episodes stream to disk and an interrupted run resumes to the same table, bugs stop
the run, failed episodes leave every row's comparison, and the calibration rows stand beside every planner."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from scorp_sumo.cli import main
from scorp_sumo.evaluate.run import ROWS
from scorp_sumo.evaluate.table import compare, summarise
from scorp_sumo.sim.cosim import CoSim, SimConfig, SimulationError
from scorp_sumo.sim.workers import EpisodeCrash, InlinePool, Job, WorkerPool

ROOT = Path(__file__).resolve().parents[1]
SMALL = str(ROOT / "networks/checkpoints/small.pt")
MERGE = str(ROOT / "networks/sumo/merge/merge.sumocfg")
QUICK = ["--seeds", "2", "--episode-seconds", "2"]
pytestmark = pytest.mark.usefixtures("one_thread")


def evaluate_cli(out: Path, *args: str) -> int:
    return main(["evaluate", *QUICK, *args, "--out", str(out)])


def tree(folder: Path) -> dict[str, bytes]:
    """Every file below ``folder`` with its bytes."""
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def one_error_line(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and err.startswith("scorp evaluate: error: "), err
    return err.strip()


# --- the output folder ----------------------------------------------------------------------------------------

def test_a_folder_of_the_users_is_refused_and_left_untouched(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    user = tmp_path / "user"
    user.mkdir()
    (user / "notes.txt").write_bytes(b"my notes\n")
    before = tree(tmp_path)
    assert evaluate_cli(user, "--planner", "cv", "--scenarios", MERGE) == 1
    assert f"{user}: holds files that scorp evaluate did not write" in one_error_line(capsys)
    monkeypatch.chdir(user)  # --out . was renamed away and removed after every episode had run
    assert evaluate_cli(Path("."), "--planner", "cv", "--scenarios", MERGE) == 1
    assert "holds files that scorp evaluate did not write" in one_error_line(capsys)
    assert tree(tmp_path) == before


def test_bad_outputs_and_planners_are_one_line_errors_and_write_nothing(
        tmp_path: Path, unwritable_folder: Path, capsys: pytest.CaptureFixture[str]) -> None:
    a_file = tmp_path / "a_file"
    a_file.write_bytes(b"not a folder")
    run = tmp_path / "run"  # a training run's folder: the checkpoint is in it
    run.mkdir()
    (run / "last.pt").symlink_to(SMALL)
    unwritable = unwritable_folder / "out"
    before = tree(tmp_path)
    cases = [
        ((tmp_path / "out", "--planner", str(run), "--planner", "cv"),
         f"{run}: a folder, not a checkpoint (did you mean {run / 'last.pt'}?); --planner takes a checkpoint file or "
         "one of the baselines log, sumo, cv"),
        ((a_file / "sub", "--planner", "cv"), f"{a_file / 'sub'}: {a_file} is a file, not a folder"),
        ((a_file, "--planner", "cv"), f"{a_file}: a file, not a folder"),
        ((unwritable, "--planner", "cv"), f"{unwritable}: cannot write there"),
        ((tmp_path / "out", "--planner", str(tmp_path / "missing.pt")), "missing.pt: no such checkpoint"),
    ]
    for (out, *args), message in cases:
        assert evaluate_cli(out, *args, "--scenarios", MERGE) == 1
        assert message in one_error_line(capsys)
    assert tree(tmp_path) == before and not (tmp_path / "out").exists() and not unwritable.exists()


def test_a_bad_out_fails_before_anything_is_loaded(tmp_path: Path) -> None:
    from converters.files import OutputError
    from scorp_sumo.evaluate.run import EvaluateConfig, prepare

    # A checkpoint that does not exist and a scenario folder with no scenario: the output folder is refused first.
    config = EvaluateConfig(planner=(str(tmp_path / "missing.pt"),), scenarios=(str(tmp_path),),
                            out=str(tmp_path / "a_file" / "out"))
    (tmp_path / "a_file").write_text("")
    with pytest.raises(OutputError, match="is a file, not a folder"):
        prepare(config)


def test_an_interrupted_run_keeps_its_episodes_and_resumes_to_the_same_table(
        four_way_bundle: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    args = ("--planner", "log", "--planner", "sumo", "--planner", "cv", "--scenarios", str(four_way_bundle),
            "--scenarios", MERGE)
    assert evaluate_cli(tmp_path / "whole", *args) == 0
    total = len((tmp_path / "whole" / ROWS).read_text().splitlines())
    assert total == 3 * 2 + 2 * 2  # no log on the plain .sumocfg
    cut = tmp_path / "cut"
    # Ctrl-C, for real: SIGINT to a `scorp evaluate` process once three episodes are on disk.
    command = [sys.executable, "-m", "scorp_sumo.cli", "evaluate", *QUICK, *args, "--out", str(cut)]
    proc = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, cwd=ROOT,
                            env={**os.environ, "OMP_NUM_THREADS": "1"})
    deadline = time.monotonic() + 120
    while not ((cut / ROWS).is_file() and (cut / ROWS).read_text().count("\n") >= 3) and proc.poll() is None \
            and time.monotonic() < deadline:
        time.sleep(0.005)
    proc.send_signal(signal.SIGINT)
    assert proc.wait(timeout=60) == 130
    assert "interrupted; the finished episodes are kept in" in proc.stderr.read()
    kept = (cut / ROWS).read_text()
    assert 3 <= len(kept.splitlines()) < total and not (cut / "table.md").exists()
    with (cut / ROWS).open("a") as f:  # a run killed while writing a row leaves part of a line
        f.write('{"spec": "cv", "digest": "", "scen')
    # Without --resume an unfinished run is refused: its finished episodes are not thrown away.
    assert evaluate_cli(cut, *args) == 1
    assert f"{cut}: holds an unfinished scorp evaluate run" in one_error_line(capsys)
    assert evaluate_cli(cut, *args, "--resume") == 0
    reused = len(kept.splitlines())
    assert f"{reused} finished episode(s) reused, {total - reused} to run" in capsys.readouterr().err
    for name in ("table.md", "results.csv", "results.json"):
        assert (cut / name).read_bytes() == (tmp_path / "whole" / name).read_bytes(), name
    assert len((cut / ROWS).read_text().splitlines()) == total


def test_a_rerun_replaces_only_this_tools_files_and_resume_refuses_other_settings_and_reruns_a_new_checkpoint(
        four_way_bundle: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import torch

    out = tmp_path / "out"
    ckpt = tmp_path / "planner.pt"
    ckpt.write_bytes(Path(SMALL).read_bytes())
    args = ("--planner", "sumo", "--planner", str(ckpt), "--scenarios", MERGE)
    assert evaluate_cli(out, *args) == 0
    (out / "mine.txt").write_bytes(b"a user's file in the folder")
    digest = json.loads((out / "config.json").read_text())["checkpoints"][str(ckpt)]["sha256"]
    before = tree(out)
    assert evaluate_cli(out, *args, "--resume", "--episode-seconds", "3") == 1
    assert "--resume: that run had sim.episode_seconds 2.0, this one 3.0" in one_error_line(capsys)
    state = torch.load(ckpt, weights_only=False)  # the checkpoint trained on: another digest
    state["model"] = {k: v + 1e-3 if v.is_floating_point() else v for k, v in state["model"].items()}
    torch.save(state, ckpt)
    assert tree(out) == before
    assert evaluate_cli(out, *args, "--resume") == 0  # the other checkpoint's episodes run again, sumo's are reused
    assert "2 finished episode(s) reused, 2 to run" in capsys.readouterr().err
    assert evaluate_cli(out, *args) == 0  # a finished run is replaced afresh, and only what this tool wrote
    assert (out / "mine.txt").read_bytes() == b"a user's file in the folder"
    config = json.loads((out / "config.json").read_text())
    assert config["tool"] == "scorp evaluate" and config["checkpoints"][str(ckpt)]["sha256"] != digest
    rows = [json.loads(line) for line in (out / ROWS).read_text().splitlines()]
    assert len(rows) == 4 and {r["digest"] for r in rows if r["spec"] == str(ckpt)} == {
        config["checkpoints"][str(ckpt)]["sha256"]}


# --- failures -------------------------------------------------------------------------------------------------

def _episode(sim: CoSim, job: Job) -> float:
    sim.reset(job.seed)
    if job.option("fail"):
        raise SimulationError(f"{sim.source.name}: a scenario SUMO cannot run")
    if job.option("bug"):
        return 1 / 0
    return sim.time


@pytest.mark.parametrize("pool", ["inline", "worker"])
def test_a_bug_in_an_episode_stops_the_run_with_its_traceback(pool: str) -> None:
    jobs = [Job(MERGE, 0, (("fail", True),)), Job(MERGE, 1), Job(MERGE, 2, (("bug", True),))]
    config = SimConfig(episode_seconds=1.0)
    with InlinePool(config) if pool == "inline" else WorkerPool(1, config) as workers:
        results = workers.run(_episode, jobs)
        failed, ok = next(results), next(results)
        assert not failed.ok and failed.error == "SimulationError: merge: a scenario SUMO cannot run"
        assert ok.ok and ok.value == pytest.approx(20.0)
        with pytest.raises(EpisodeCrash) as crash:
            next(results)
    text = str(crash.value)
    assert text.startswith(f"{MERGE} (seed 2, options {{'bug': True}}): ZeroDivisionError: division by zero")
    assert "Traceback where it was raised:" in text and "return 1 / 0" in text and "in _episode" in text


def test_failed_episodes_leave_every_rows_comparison() -> None:
    def row(planner: str, scenario: str, seed: int, status: str, cr: float = 0.0) -> dict:
        counts = {m: (cr, 1) for m in ("CR", "OR", "AS", "ADE", "Kin", "CR_step", "OR_step")}
        return {"planner": planner, "scenario": scenario, "seed": seed, "status": status, "counts": counts}

    rows = [row("p", "a", 0, "ok", 1.0), row("q", "a", 0, "ok"),  # compared
            row("p", "b", 0, "failed"), row("q", "b", 0, "ok", 1.0),  # p failed: left out of q too
            row("log", "plain", 0, "skipped"), row("p", "plain", 0, "ok"), row("q", "plain", 0, "ok")]
    common, left_out = compare(rows)
    assert common == [("a", 0), ("plain", 0)] and left_out == {("b", 0): ["p"]}
    p, q = summarise(rows, ["p", "q"], [0])
    assert p["compared"] == q["compared"] == 2
    assert p["metrics"]["CR"][0] == 50.0 and q["metrics"]["CR"][0] == 0.0  # q's episode b is not in its figure
    assert q["episodes"] == {"ok": 3, "failed": 0, "skipped": 0}


def test_failed_episodes_are_listed_and_the_exit_code_says_so(four_way_bundle: Path, tmp_path: Path,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    from test_evaluate import queue_scenario

    queue = queue_scenario(tmp_path / "queue")  # at t = 1500 s every vehicle has left: nothing to control
    out = tmp_path / "out"
    assert evaluate_cli(out, "--planner", "cv", "--scenarios", str(queue), "--scenarios", str(four_way_bundle),
                        "--start-time", "1500") == 3
    assert "2 of 4 episodes failed (listed in table.md): exit code 3" in capsys.readouterr().err
    table = (out / "table.md").read_text()
    assert "Compared on the 2 episode(s) (scenario × seed) that every row finished; 2 left out" in table
    assert f"left out: {queue} (seed 0): failed by cv" in table
    results = json.loads((out / "results.json").read_text())
    assert results["compared"]["left_out"] == [{"scenario": str(queue), "seed": s, "failed_by": ["cv"]}
                                               for s in (0, 1)]


# --- calibration rows and per-step rates ----------------------------------------------------------------------

def test_the_calibration_rows_stand_beside_a_planner(four_way_bundle: Path, tmp_path: Path) -> None:
    import csv

    assert evaluate_cli(tmp_path / "a", "--planner", SMALL, "--scenarios", str(four_way_bundle), "--seeds", "1") == 0
    results = json.loads((tmp_path / "a" / "results.json").read_text())
    assert [row["planner"] for row in results["summary"]] == ["log", "sumo", "small"]
    assert "log, sumo: added beside the checkpoints as calibration rows" in (tmp_path / "a" / "table.md").read_text()
    table = (tmp_path / "a" / "table.md").read_text()
    assert "| CR (%) ↓ | CR/step (%) ↓ | OR (%) ↓ | OR/step (%) ↓ |" in table
    with (tmp_path / "a" / "results.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert {"CR_step", "OR_step", "compared"} <= set(rows[0]) and all(r["compared"] == "True" for r in rows)
    # On plain .sumocfg scenarios only sumo is added (they have no log); --no-calibration adds nothing.
    assert evaluate_cli(tmp_path / "b", "--planner", SMALL, "--scenarios", MERGE, "--seeds", "1") == 0
    assert [r["planner"] for r in json.loads((tmp_path / "b" / "results.json").read_text())["summary"]] == \
        ["sumo", "small"]
    assert evaluate_cli(tmp_path / "c", "--planner", SMALL, "--scenarios", MERGE, "--seeds", "1",
                        "--no-calibration") == 0
    assert [r["planner"] for r in json.loads((tmp_path / "c" / "results.json").read_text())["summary"]] == ["small"]
