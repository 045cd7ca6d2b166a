"""`scorp convert --ray`: the same bundles and outcomes as the process pool, on a local Ray of two CPUs."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ray = pytest.importorskip("ray")

from converters.convert import (  # noqa: E402  (after the skip: these tests need Ray)
    Configs,
    ConvertConfig,
    Outcome,
    convert_all,
    convert_on_ray,
    convert_record,
    summary_line,
)
from converters.ray_cluster import init_ray  # noqa: E402
from scorp_sumo.cli import main  # noqa: E402

from conftest import ROOT  # noqa: E402

# Relative to the project root, as a user types them: sources are recorded in the bundles as given.
SOURCES = [Path("networks/womd/four_way.tfrecord"), Path("networks/womd/t_junction.tfrecord")]
CONFIGS = Configs(convert=ConvertConfig(check_seconds=0))


@pytest.fixture(scope="module", autouse=True)
def in_root():
    with pytest.MonkeyPatch.context() as mp:
        mp.chdir(ROOT)
        yield


@pytest.fixture(scope="module")
def pool_bundles(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The process pool's bundles, made before Ray starts (forking a process that runs Ray's threads is unsafe)."""
    out = tmp_path_factory.mktemp("pool")
    outcomes = list(convert_all(SOURCES, out, CONFIGS, workers=2))
    assert sorted(o.status for o in outcomes) == ["converted"] * 2, [o.message for o in outcomes]
    return out


@pytest.fixture(scope="module")
def local_ray(pool_bundles: Path):
    """A local Ray of two CPUs, started the project's way and shut down after this module."""
    yield init_ray(num_cpus=2)
    ray.shutdown()


def _content(folder: Path) -> dict[str, object]:
    """Every file of a bundle, less what differs from run to run: timings, netconvert's header (its date and the
    temporary folder's paths) and its logs."""

    def untimed(value):
        if isinstance(value, dict):
            return {k: untimed(v) for k, v in value.items() if k != "seconds"}
        return [untimed(v) for v in value] if isinstance(value, list) else value

    out: dict[str, object] = {}
    for path in sorted(p for p in folder.rglob("*") if p.is_file()):
        name = path.relative_to(folder).as_posix()
        if name.endswith(".log"):
            continue
        if path.suffix == ".json":
            out[name] = untimed(json.loads(path.read_text()))
        elif name.endswith(".net.xml"):
            text = path.read_text()
            out[name] = text[text.index("-->") :] if text.lstrip().startswith(("<?xml", "<!--")) else text
        else:
            out[name] = path.read_bytes()
    return out


def _bundles(out: Path) -> dict[str, dict[str, object]]:
    return {p.name: _content(p) for p in sorted(out.iterdir())}


def test_ray_bundles_match_the_pool_and_rerun_skips(local_ray, pool_bundles: Path, tmp_path: Path) -> None:
    outcomes = list(convert_all(SOURCES, tmp_path, CONFIGS, use_ray=True))
    assert sorted((o.source, o.record, o.status) for o in outcomes) == [(str(s), 0, "converted") for s in SOURCES]
    assert all(o.seconds["decode"] >= 0 and "network" in o.seconds for o in outcomes)
    expected = _bundles(pool_bundles)
    assert set(expected) == {"synthetic-four_way-0", "synthetic-t_junction-0"}
    # Bundles appear by rename: nothing is left beside them (no temporary folders).
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(expected)
    got = _bundles(tmp_path)
    for name in expected:
        assert set(got[name]) == set(expected[name])
        for file in expected[name]:
            assert got[name][file] == expected[name][file], f"{name}/{file}"

    again = list(convert_all(SOURCES, tmp_path, CONFIGS, use_ray=True))
    assert [o.status for o in again] == ["skipped"] * 2
    assert summary_line(again) == "0 converted, 2 skipped, 0 invalid, 0 failed"


def test_cli_convert_on_ray(local_ray, pool_bundles: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["convert", *map(str, SOURCES), "--out", str(tmp_path), "--ray", "--workers", "1",
            "--check-seconds", "0"]
    assert main(argv) == 0
    assert capsys.readouterr().out.strip() == f"2 converted, 0 skipped, 0 invalid, 0 failed -> {tmp_path}"
    assert _bundles(tmp_path) == _bundles(pool_bundles)
    assert main(argv) == 0
    assert capsys.readouterr().out.startswith("0 converted, 2 skipped, 0 invalid, 0 failed")


def test_dead_and_failing_tasks_are_reported_while_the_others_go_on(local_ray, tmp_path: Path) -> None:
    def flaky(source: str, record: int, *args) -> Outcome:
        if "t_junction" in source:
            os._exit(3)  # the worker process dies mid-task
        if "raises" in source:
            raise ValueError("boom\nsecond line of the error")
        return convert_record(source, record, *args)

    work = [Outcome("bad.tfrecord", -1, "invalid", message="bad.tfrecord: not a TFRecord file"),
            (str(SOURCES[0]), 0), (str(SOURCES[1]), 0), ("raises.tfrecord", 0)]
    outcomes = {o.source: o for o in convert_on_ray(work, tmp_path, CONFIGS, False, local_ray, 2, task=flaky)}
    assert {s: o.status for s, o in outcomes.items()} == {
        "bad.tfrecord": "invalid", str(SOURCES[0]): "converted", str(SOURCES[1]): "failed",
        "raises.tfrecord": "failed"}
    died, raised = outcomes[str(SOURCES[1])].message, outcomes["raises.tfrecord"].message
    assert died.startswith(f"{SOURCES[1]}: record 0: Ray task died (") and "\n" not in died
    assert raised == "raises.tfrecord: record 0: Ray task raised (ValueError: boom)"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["synthetic-four_way-0"]


def test_ray_is_imported_only_for_ray(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                      capsys: pytest.CaptureFixture[str]) -> None:
    code = ("import sys; from scorp_sumo.cli import build_parser; import converters.convert; "
            "build_parser('convert'); print('ray' in sys.modules)")
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True).stdout.strip() == "False"
    monkeypatch.setitem(sys.modules, "ray", None)  # as if Ray were not installed
    assert main(["convert", str(SOURCES[0]), "--out", str(tmp_path), "--ray"]) == 1
    assert capsys.readouterr().err.strip().endswith(
        "scorp convert: error: Ray is not installed: pip install 'scorp-sumo[ray]'")
