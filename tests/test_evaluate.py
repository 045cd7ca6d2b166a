"""Closed-loop episodes of a driver: the log driver reproduces the log, the others are scored the same way."""

from __future__ import annotations

import math
from pathlib import Path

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
