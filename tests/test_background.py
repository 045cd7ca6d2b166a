"""Background traffic of converted bundles: log-guided until disturbed, SUMO's own drivers, or a replay."""

from __future__ import annotations

from pathlib import Path

import libsumo
import numpy as np
import pytest

from converters.convert import Configs, convert_all
from scorp_sumo.bundle import load_bundle
from scorp_sumo.metrics import box_overlap
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig
from scorp_sumo.sim.fidelity import log_tracking

from conftest import BUNDLED_WOMD

SYNTHETIC = ("four_way", "t_junction", "highway_merge")


@pytest.fixture(scope="module")
def bundles(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("background-bundles")
    sources = [BUNDLED_WOMD / f"{name}.tfrecord" for name in SYNTHETIC]
    outcomes = list(convert_all(sources, out, Configs(), workers=2))
    assert all(o.status == "converted" for o in outcomes), [o.message for o in outcomes]
    return {Path(o.source).stem: out / o.folder for o in outcomes}


@pytest.mark.parametrize("name", [*SYNTHETIC, "real"])
def test_undisturbed_log_mode_tracks_the_log(bundles: dict[str, Path], request: pytest.FixtureRequest,
                                              name: str) -> None:
    folder = request.getfixturevalue("real_bundle") if name == "real" else bundles[name]
    figures = log_tracking(folder, SimConfig(background="log"))
    assert figures["moving_vehicles"] > 0 and figures["never_inserted"] == []
    assert figures["sumo_driven_pct"] >= 95.0, figures
    assert figures["displacement_m"]["median"] <= 0.5 and figures["displacement_m"]["mean"] <= 1.5, figures
    replay = log_tracking(folder, SimConfig(background="replay"))
    assert replay["sumo_driven_pct"] == 0.0 and replay["displacement_m"]["median"] < 0.05


def _follower_pair(folder: Path) -> tuple[str, str]:
    """A routed vehicle and the routed vehicle right behind it on its lane at the episode start."""
    with CoSim(ScenarioSource.open(folder), SimConfig(background="sumo")) as sim:
        sim.reset()
        routed = set(load_bundle(folder).tracks.sumo_id.tolist()) - {""}
        for vid in libsumo.vehicle.getIDList():
            follower = libsumo.vehicle.getFollower(vid, 60.0)
            if vid in routed and follower[0] in routed and libsumo.vehicle.getSpeed(follower[0]) > 3.0:
                return vid, follower[0]
    raise AssertionError("no leader-follower pair")


def _drive(folder: Path, leader: str, follower: str, accel: float, background: str = "log", steps: int = 40):
    """The leader as the only CAV, driving straight on from its logged state at ``accel`` m/s² (speed >= 0);
    per step the follower's (box, speed) and the leader's box, and the follower's logged speeds."""
    bundle = load_bundle(folder)
    t = bundle.tracks
    f = int(np.flatnonzero(t.sumo_id == follower)[0])
    with CoSim(ScenarioSource.open(folder), SimConfig(cavs=leader, background=background)) as sim:
        sim.reset()
        x, y, h, v = sim.cav_states()[0][0]
        speed = np.maximum(v + accel * 0.1 * np.arange(1, steps + 1), 0.0)
        s = np.cumsum(speed * 0.1)
        plan = np.stack([x + s * np.cos(h), y + s * np.sin(h), np.full(steps, h), speed], -1)[None]
        k0 = sim.step_index
        out = []
        for snap in sim.execute(plan):
            j = snap.ids.index(follower) if follower in snap.ids else None
            out.append((snap.boxes()[j] if j is not None else None, snap.agents.speed[j] if j is not None else None,
                        snap.boxes()[0]))
        logged = np.hypot(t.vx[f], t.vy[f])[k0 + 1:k0 + 1 + steps]
    return out, logged


def test_a_cav_braking_in_front_of_a_log_guided_follower_makes_it_brake(bundles: dict[str, Path]) -> None:
    folder = bundles["highway_merge"]
    leader, follower = _follower_pair(folder)
    run, logged = _drive(folder, leader, follower, accel=-6.0, steps=70)
    boxes = [(f, c) for f, _, c in run if f is not None]
    assert len(boxes) == len(run)
    assert not any(box_overlap(f, c) for f, c in boxes)
    speeds = np.array([v for _, v, _ in run])
    assert logged[-1] > 10.0 and speeds[-1] < 0.4 * logged[-1]  # braking behind the CAV, where its log drives on


def test_a_cav_leaving_a_gap_does_not_pull_the_follower_past_its_logged_speed(bundles: dict[str, Path]) -> None:
    folder = bundles["highway_merge"]
    leader, follower = _follower_pair(folder)
    run, logged = _drive(folder, leader, follower, accel=3.0)
    speeds = np.array([v for _, v, _ in run])
    # The speed cap is the log's 0.5 s mean speed: a few centimetres per second above a noisy logged sample.
    assert (speeds <= logged + 0.5).all(), np.c_[speeds, logged]
    free, _ = _drive(folder, leader, follower, accel=3.0, background="sumo")
    free_speeds = np.array([v for _, v, _ in free])
    assert (free_speeds > logged + 0.5).any()  # SUMO's own driver takes the gap
