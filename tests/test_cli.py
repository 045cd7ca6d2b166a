"""The command line: every subcommand documents itself, and config validation reaches the user as one line."""

from __future__ import annotations

import subprocess
import sys

import pytest

from scorp_sumo.cli import SUBCOMMANDS, build_parser, main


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
