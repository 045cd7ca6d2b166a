"""The paper reproduction scripts at a tiny scale: each runs its whole pipeline and writes its table."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from scorp_sumo.evaluate.run import CALIBRATION

ROOT = Path(__file__).resolve().parents[1]
TINY = ["--seeds", "1", "--episode-seconds", "2", "--iterations", "1", "--episodes", "1", "--candidates", "2",
        "--pretrain-steps", "3", "--train", str(ROOT / "networks/sumo/merge/merge.sumocfg")]


@pytest.mark.parametrize(("script", "rows"), [
    ("paper_benchmark.py", ["log", "sumo", "cv", "pretrained", "vggrpo"]),
    ("paper_adaln_ablation.py", ["cv", "adaln-zero", "no-adaln"]),
    ("paper_gate_ablation.py", ["pretrained", "gate-none", "gate-0.03-0.06"]),
    ("paper_methods.py", ["pretrained", "vggrpo", "sft", "dpo", "offline-rl"]),
    ("paper_data_ablation.py", ["pretrained", "low", "high", "full"]),
])
def test_paper_script_runs_its_pipeline(script: str, rows: list[str], tmp_path: Path) -> None:
    extra = {"paper_gate_ablation.py": ["--gates", "none", "0.03,0.06"],
             "paper_data_ablation.py": ["--train", str(ROOT / "networks/sumo")]}.get(script, [])
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / script), "--work", str(tmp_path), *TINY, *extra],
                          capture_output=True, text=True, timeout=600, env={**os.environ, "OMP_NUM_THREADS": "1"},
                          cwd=ROOT)
    assert done.returncode == 0, done.stderr[-2000:]
    results = json.loads((tmp_path / "table" / "results.json").read_text())
    if script == "paper_data_ablation.py":  # a subset the split left empty has no row
        rows = [r for r in rows if r == "pretrained" or (tmp_path / "split" / f"{r}.txt").read_text().strip()]
        assert "full" in rows
    # scorp evaluate puts the calibration rows a script does not name (sumo, log) in front of its rows.
    assert [row["planner"] for row in results["summary"]] == [c for c in CALIBRATION if c not in rows] + rows
    run = [r for r in results["episodes"] if r["status"] != "skipped"]
    assert run and all(r["status"] == "ok" for r in run), results["notes"]
    # Evaluation on the converted WOMD records: networks no stage trained on.
    assert all("eval-bundles" in r["scenario"] for r in results["episodes"])
    for name in rows:
        assert f"| {name} |" in done.stdout


def _posttrain_experiment():
    import importlib.util

    spec = importlib.util.spec_from_file_location("posttrain_experiment", ROOT / "scripts/posttrain_experiment.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_posttrain_experiment_pairs_post_and_pre_on_the_same_episodes() -> None:
    import math

    module = _posttrain_experiment()
    pre = [{"CR": 25.0, "OR": 50.0, "AS": 8.0, "ADE": 2.0}, {"CR": 0.0, "OR": 25.0, "AS": 9.0, "ADE": math.nan},
           {"CR": 50.0, "OR": 0.0, "AS": 7.0, "ADE": 3.0}]
    post = [{"CR": 0.0, "OR": 25.0, "AS": 8.5, "ADE": 1.0}, {"CR": 0.0, "OR": 25.0, "AS": 9.5, "ADE": 1.0},
            {"CR": 25.0, "OR": 0.0, "AS": 7.0, "ADE": 4.0}]
    diff = module.paired_difference(post, pre)
    # CR differences -25, 0, -25: mean -50/3, sample std 25/sqrt(3), standard error (25/sqrt(3)) / sqrt(3).
    assert diff["CR"] == pytest.approx((-50 / 3, 25 / 3))
    assert diff["OR"] == pytest.approx((-25 / 3, 25 / 3))  # -25, 0, 0
    assert diff["ADE"] == pytest.approx((0.0, 1.0))  # the NaN episode left out: -1, +1 (std sqrt(2), n = 2)
    with pytest.raises(ValueError):  # not the same episodes
        module.paired_difference(post[:2], pre)


def test_posttrain_experiment_drives_each_checkpoint_and_seed_once(four_way_bundle: Path, tmp_path: Path) -> None:
    import argparse

    module = _posttrain_experiment()
    args, checkpoint = argparse.Namespace(out=tmp_path), ROOT / "networks/checkpoints/small.pt"
    rows = module.scored(args, checkpoint, [four_way_bundle], 0)
    cache_file = tmp_path / "closed_loop.json"
    cache = json.loads(cache_file.read_text())
    assert list(cache.values()) == [rows] and set(rows[0]) >= {"CR", "OR", "AS", "ADE"}
    key = next(iter(cache))
    cache[key][0]["CR"] = -1.0  # a marker only a read of the cache returns
    cache_file.write_text(json.dumps(cache))
    assert module.scored(args, checkpoint, [four_way_bundle], 0)[0]["CR"] == -1.0
    module.scored(args, checkpoint, [four_way_bundle], 1)  # another seed: driven, kept beside the first
    assert len(json.loads(cache_file.read_text())) == 2
    cache_file.write_text("{broken")  # a cache cut short: a one-line error naming it, not a traceback
    with pytest.raises(SystemExit, match=r"closed_loop\.json: not a score cache"):
        module.scored(args, checkpoint, [four_way_bundle], 0)
    with pytest.raises(SystemExit, match=r"no-such\.pt: no such checkpoint"):
        module.scored(argparse.Namespace(out=tmp_path / "other"), tmp_path / "no-such.pt", [four_way_bundle], 0)


def test_table_uses_a_checkpoint_kept_under_its_row_name_in_place(four_way_bundle: Path, tmp_path: Path) -> None:
    """Issue 37: a --pretrained file kept as WORK/checkpoints/pretrained.pt was deleted and replaced by a link to
    itself. A file there is used in place when it is the row's checkpoint and refused otherwise; links are
    the script's own and are re-pointed."""
    import dataclasses
    import shutil

    from converters.files import OutputError
    from scorp_sumo.evaluate import experiments as ex

    shipped = ROOT / "networks/checkpoints/small.pt"
    links = tmp_path / "checkpoints"
    links.mkdir()
    kept = links / "pretrained.pt"
    shutil.copyfile(shipped, kept)
    scale = dataclasses.replace(ex.SCALES["small"], seeds=1, episode_seconds=2.0)
    results = ex.table(scale, {"pretrained": str(kept), "cv": "cv"}, [str(four_way_bundle)], tmp_path / "table")
    assert "pretrained" in [row["planner"] for row in results["summary"]]
    assert not kept.is_symlink() and kept.read_bytes() == shipped.read_bytes()
    # Elsewhere: a link named after the row, re-pointed when the row's checkpoint changes.
    other = tmp_path / "other.pt"
    shutil.copyfile(shipped, other)
    assert ex.named_checkpoint(links, "tuned", str(shipped)).resolve() == shipped.resolve()
    assert ex.named_checkpoint(links, "tuned", str(other)).resolve() == other.resolve()
    assert (links / "tuned.pt").is_symlink() and shipped.is_file()
    # A file there that is not the row's checkpoint is the user's: refused, kept.
    with pytest.raises(OutputError, match=r"pretrained\.pt: a file this script did not write"):
        ex.named_checkpoint(links, "pretrained", str(other))
    assert not kept.is_symlink() and kept.read_bytes() == shipped.read_bytes()


def _script(script: str, *argv: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(ROOT / "scripts" / script), *argv], capture_output=True, text=True,
                          timeout=300, env={**os.environ, "OMP_NUM_THREADS": "1"}, cwd=ROOT)


def test_paper_scripts_refuse_bad_options_in_one_line_before_writing(tmp_path: Path) -> None:
    merge = str(ROOT / "networks/sumo/merge/merge.sumocfg")
    # --scale full pre-trains on the WOMD shards --pretrain-data names; without them it used synthetic scenes.
    work = tmp_path / "full"
    for script in ("paper_benchmark.py", "paper_adaln_ablation.py"):
        done = _script(script, "--scale", "full", "--work", str(work), "--train", merge, "--eval", merge)
        (line,) = done.stderr.strip().splitlines()
        assert done.returncode == 1 and "--pretrain-data names" in line and "--pretrain-data synthetic" in line, line
        assert ("--pretrained" in line) == (script == "paper_benchmark.py")  # the ablation pre-trains its own
    assert not work.exists()
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "table").write_text("my table")
    for argv, expected in (
        (["--work", str(mine)], f"{mine}: holds files that scripts/paper_gate_ablation.py did not write"),
        (["--work", str(work), "--pretrained", str(tmp_path / "none.pt")], "none.pt: no such checkpoint"),
        (["--work", str(work), "--scale", "full", "--pretrained", str(ROOT / "networks/checkpoints/small.pt"),
          "--eval", merge], "--scale full: name the post-training scenarios with --train"),
    ):
        done = _script("paper_gate_ablation.py", *argv)
        (line,) = done.stderr.strip().splitlines()
        assert done.returncode == 1 and expected in line, line
    assert [p.name for p in mine.iterdir()] == ["table"] and (mine / "table").read_text() == "my table"
    assert not work.exists()


def test_posttrain_experiment_refuses_an_out_it_did_not_write(tmp_path: Path) -> None:
    work = tmp_path / "work"
    work.mkdir()
    (work / "split.json").write_text(json.dumps({"train": [], "held_out": []}))
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "closed_loop.json").write_text("my scores")
    done = _script("posttrain_experiment.py", "--work", str(work), "--out", str(mine))
    (line,) = done.stderr.strip().splitlines()
    assert done.returncode == 1 and f"{mine}: holds files that scripts/posttrain_experiment.py did not write" in line
    assert [p.name for p in mine.iterdir()] == ["closed_loop.json"]
    assert (mine / "closed_loop.json").read_text() == "my scores"


def test_full_scale_pre_trains_on_synthetic_scenes_only_when_asked(tmp_path: Path,
                                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    from scorp_sumo.evaluate import experiments as ex

    merge = str(ROOT / "networks/sumo/merge/merge.sumocfg")
    monkeypatch.setattr(sys, "argv", ["paper_benchmark.py", "--scale", "full", "--pretrain-data", ex.SYNTHETIC,
                                      "--work", str(tmp_path / "work"), "--train", merge, "--eval", merge])
    args, scale, work = ex.parse("doc", "benchmark")
    assert (scale.name, scale.preset, scale.pretrain_data) == ("full", "paper", ex.SYNTHETIC) and args.train == [merge]
    assert json.loads((work / "config.json").read_text())["tool"] == "scripts/paper_benchmark.py"
    assert ex.SCALES["small"].pretrain_data == ex.SYNTHETIC and not ex.SCALES["full"].pretrain_data
