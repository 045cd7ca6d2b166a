"""The paper reproduction scripts at a tiny scale: each runs its whole pipeline and writes its table."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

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
    assert [row["planner"] for row in results["summary"]] == rows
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
