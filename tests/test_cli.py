"""The command line: every subcommand documents itself, and config validation reaches the user as one line."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from scorp_sumo.cli import SUBCOMMANDS, build_parser, main

ROOT = Path(__file__).resolve().parents[1]


def test_convert_does_not_import_torch() -> None:
    """`scorp convert` starts without the planner's torch (seconds at every start)."""
    code = "import sys; from scorp_sumo.cli import build_parser; build_parser('convert'); print('torch' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_every_subcommand_has_help(capsys: pytest.CaptureFixture[str]) -> None:
    commands = list(build_parser()._subparsers._group_actions[0].choices)
    assert len(commands) == len(SUBCOMMANDS) and {"inspect", "convert", "pretrain", "generate"} <= set(commands)
    for command in commands:
        with pytest.raises(SystemExit) as exit_info:
            main([command, "--help"])
        assert exit_info.value.code == 0
        assert f"usage: scorp {command}" in capsys.readouterr().out


def test_invalid_config_value_is_one_line(tmp_path, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exit_info:
        main(["convert", "networks/womd/t_junction.tfrecord", "--out", str(tmp_path), "--routes-driver-sigma", "3"])
    assert "driver_sigma must be in [0, 1]" in str(exit_info.value.code)


def _one_line_error(argv: list[str], capsys: pytest.CaptureFixture[str]) -> str:
    assert main(argv) == 1
    captured = capsys.readouterr()
    (line,) = captured.err.strip().splitlines()
    assert line.startswith(f"scorp {argv[0]}: error: ")
    return line


def test_inspect_names_a_path_without_tfrecords(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    assert f"{empty}: no TFRecord files found" in _one_line_error(["inspect", str(empty)], capsys)
    (empty / "notes.txt").write_text("not a record")  # a folder's files count by their name
    assert f"{empty}: no TFRecord files found" in _one_line_error(["inspect", str(empty)], capsys)
    missing = tmp_path / "missing.tfrecord"
    assert f"{missing}: no such file or folder" in _one_line_error(["inspect", str(missing)], capsys)
    # A folder without records among good inputs is named too, not passed over.
    good = ROOT / "networks/womd/t_junction.tfrecord"
    assert f"{empty}: no TFRecord files found" in _one_line_error(["inspect", str(good), str(empty)], capsys)
    assert main(["inspect", str(good)]) == 0


@pytest.mark.parametrize("command", ["pretrain", "generate", "split", "convert", "collect", "render", "plot"])
def test_an_output_below_a_file_is_one_line_and_the_file_is_kept(command: str, tmp_path: Path, four_way_bundle: Path,
                                                                 capsys: pytest.CaptureFixture[str]) -> None:
    """`--out FILE/sub` said "[Errno 17] File exists" (or 20, Not a directory): now the file is named."""
    file = tmp_path / "file"
    file.write_text("my file")
    below = file / "sub"
    run = tmp_path / "run"  # a training log for scorp plot
    run.mkdir()
    (run / "log.csv").write_text("iteration,kl\n1,0.5\n2,0.25\n")
    argv = {
        "pretrain": ["pretrain", "--out", str(below), "--steps", "1"],
        "generate": ["generate", str(ROOT / "networks/sumo/merge/merge.sumocfg"), "--out", str(below)],
        "split": ["split", "--data", str(four_way_bundle), "--out", str(below)],
        "convert": ["convert", str(ROOT / "networks/womd/t_junction.tfrecord"), "--out", str(below)],
        "collect": ["collect", str(below / "rollouts.pt"), "--data", str(four_way_bundle), "--collect-episodes", "1"],
        "render": ["render", str(four_way_bundle), "--out", str(below / "x.gif")],
        "plot": ["plot", str(run), "--out", str(below / "curves.png")],
    }[command]
    assert f"{file} is a file, not a folder" in _one_line_error(argv, capsys)
    assert file.read_text() == "my file" and sorted(p.name for p in tmp_path.iterdir()) == ["file", "run"]
    assert sorted(p.name for p in run.iterdir()) == ["log.csv"]


@pytest.mark.parametrize("command", ["pretrain", "generate", "split"])
def test_an_output_folder_of_the_users_is_refused_untouched(command: str, tmp_path: Path, four_way_bundle: Path,
                                                            capsys: pytest.CaptureFixture[str]) -> None:
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "log.csv").write_text("my log")  # a name the tool writes, too
    argv = {
        "pretrain": ["pretrain", "--out", str(mine), "--steps", "1"],
        "generate": ["generate", str(ROOT / "networks/sumo/merge/merge.sumocfg"), "--out", str(mine)],
        "split": ["split", "--data", str(four_way_bundle), "--out", str(mine)],
    }[command]
    assert f"{mine}: holds files that scorp {command} did not write" in _one_line_error(argv, capsys)
    assert [p.name for p in mine.iterdir()] == ["log.csv"] and (mine / "log.csv").read_text() == "my log"
