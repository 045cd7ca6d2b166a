"""Pre-training straight from WOMD TFRecord shards: the scenario's own road map and lights, targets from the
log, deterministic shuffling, DataLoader workers, bad records, and `scorp pretrain --data FILE.tfrecord`."""

from __future__ import annotations

import dataclasses
import itertools
from pathlib import Path

import numpy as np
import pytest
import shapely
import torch

from converters.errors import RecordError
from converters.womd import read_scenario
from converters.womd.tfrecord import TFRecordFile
from converters.womd.types import SignalState, SignalTable
from scorp_sumo.cli import main
from scorp_sumo.planner import get_preset
from scorp_sumo.roadmap import RoadMap, womd_tl_states
from scorp_sumo.scene import SceneContext
from scorp_sumo.scene_arrays import MAP_TYPES, TL_STATES
from scorp_sumo.train import TrainConfig, TrainResult, train
from scorp_sumo.train.womd_data import NoSamplesError, WomdLoader, WomdRecords

from conftest import BUNDLED_WOMD, TINY_PLANNER

SMALL = get_preset("small")
TINY = get_preset("small", **TINY_PLANNER)
FOUR_WAY = BUNDLED_WOMD / "four_way.tfrecord"
SINGLES = [BUNDLED_WOMD / f"{name}.tfrecord" for name in ("four_way", "highway_merge", "t_junction")]
MIXED = BUNDLED_WOMD / "mixed.tfrecord"  # the three scenarios in one file
pytestmark = pytest.mark.usefixtures("one_thread")


def keys(batches: list[SceneContext]) -> list[bytes]:
    """One key per scene of the batches, in order: its frame, controlled flags and targets."""
    out = []
    for ctx in batches:
        for b in range(ctx.agent_valid.shape[0]):
            out.append(ctx.frame[b].numpy().tobytes() + ctx.agent_controlled[b].numpy().tobytes()
                       + ctx.target_pose[b].numpy().tobytes())
    return out


def epoch(records: WomdRecords, number: int = 0) -> list[SceneContext]:
    records.set_epoch(number)
    return list(records)


def on_shapes(points: np.ndarray, shapes: list[np.ndarray]) -> float:
    """The largest distance (m) of ``points`` (P, 2) from the nearest of the polylines ``shapes``."""
    lines = shapely.multilinestrings([shapely.linestrings(s[:, :2]) for s in shapes if len(s) >= 2])
    return float(shapely.distance(shapely.points(points), lines).max())


def light(state: SignalState) -> str:
    """The light state a WOMD signal state means, by its name."""
    name = state.name.split("_")[-1]
    return {"STOP": "red", "CAUTION": "yellow", "GO": "green"}.get(name, "unknown")


def test_road_map_from_scenario_follows_the_womd_map() -> None:
    s = read_scenario(FOUR_WAY)
    spacing = 1.0
    roadmap = RoadMap.from_scenario(s, width=SMALL.num_points, spacing=spacing)
    chunks = {kind: [roadmap.points[c][roadmap.valid[c]] for c in np.flatnonzero(roadmap.type == MAP_TYPES.index(kind))]
              for kind in ("lane_vehicle", "road_edge", "crosswalk")}
    assert all(chunks.values()) and set(roadmap.type.tolist()) == {MAP_TYPES.index(k) for k in chunks}
    lanes = [lane.polyline for lane in s.lanes.values()]
    outlines = [np.concatenate([c.polygon, c.polygon[:1]]) for c in s.crosswalks.values()]
    for kind, shapes in (("lane_vehicle", lanes), ("road_edge", [e.polyline for e in s.road_edges.values()]),
                         ("crosswalk", outlines)):
        points = np.concatenate(chunks[kind])
        assert on_shapes(points, shapes) < 1e-6, kind
        for chunk in chunks[kind]:
            assert 2 <= len(chunk) <= SMALL.num_points
            assert np.linalg.norm(np.diff(chunk, axis=0), axis=1).max() <= spacing + 1e-9
    ends = np.concatenate(chunks["lane_vehicle"])
    for lane in lanes:  # every lane's ends are kept, as from_net keeps them
        for end in (lane[0, :2], lane[-1, :2]):
            assert np.linalg.norm(ends - end, axis=1).min() < 1e-9

    sig = s.signals
    assert sig.num_lanes > 0 and roadmap.tl_ids == tuple(str(i) for i in sig.lane_ids.tolist())
    np.testing.assert_allclose(roadmap.tl_pose[:, :2], sig.stop_points[:, :2])
    for lane_id, (_, _, heading) in zip(sig.lane_ids.tolist(), roadmap.tl_pose, strict=True):
        d = s.lanes[lane_id].polyline[1, :2] - s.lanes[lane_id].polyline[0, :2]  # stop point at the lane start
        assert heading == pytest.approx(np.arctan2(d[1], d[0]), abs=1e-9)
    seen = set()
    for k in range(s.num_steps):
        got = roadmap.tl_states(womd_tl_states(sig, k))
        assert [TL_STATES[i] for i in got] == [light(SignalState(c)) for c in sig.states[k]]
        seen.update(got.tolist())
    assert seen == {1, 2, 3}


def test_every_womd_signal_state_maps_to_its_light_state() -> None:
    s = read_scenario(FOUR_WAY)
    codes = np.array(list(SignalState), np.int8)
    lanes = list(s.lanes)[:len(codes)]  # one lane per state, stopped at its start
    table = SignalTable(lane_ids=np.array(lanes, np.int64), states=codes[None], observed=np.ones((1, len(codes)), bool),
                        stop_points=np.array([s.lanes[i].polyline[0] for i in lanes]))
    roadmap = RoadMap.from_scenario(dataclasses.replace(s, signals=table))
    names = [TL_STATES[i] for i in roadmap.tl_states(womd_tl_states(table, 0))]
    assert names == [light(c) for c in SignalState]
    assert names[SignalState.FLASHING_STOP] == "red" and names[SignalState.ARROW_CAUTION] == "yellow"


def test_targets_are_the_log_in_the_scene_frame() -> None:
    s = read_scenario(FOUR_WAY)
    records = WomdRecords([FOUR_WAY], SMALL, batch_size=1, shuffle_buffer=1)
    ((k, ctx, chosen),) = list(records.scenes(s))
    assert k == s.current_time_index
    t, h = s.tracks, SMALL.plan_steps
    assert ctx.agent_controlled[0, 0] and t.object_type[chosen[0]] == 1 and t.valid[chosen[0], k]
    x0, y0, a0 = t.x[chosen[0], k], t.y[chosen[0], k], float(t.heading[chosen[0], k])
    np.testing.assert_allclose(ctx.frame[0].numpy(), [x0, y0, a0])
    row = int(np.flatnonzero(t.valid[chosen, k + 1:k + 1 + h].all(axis=1))[-1])  # a valid agent, not the first
    assert row > 0
    i = chosen[row]
    steps = np.arange(k + 1, k + 1 + h)
    dx, dy = t.x[i, steps] - x0, t.y[i, steps] - y0
    local = np.stack([np.cos(a0) * dx + np.sin(a0) * dy, -np.sin(a0) * dx + np.cos(a0) * dy], axis=-1)
    np.testing.assert_allclose(ctx.target_pose[0, row, :, :2].numpy(), local, atol=1e-3)
    dh = ctx.target_pose[0, row, :, 2].numpy() - (t.heading[i, steps] - a0)
    np.testing.assert_allclose(np.arctan2(np.sin(dh), np.cos(dh)), 0.0, atol=1e-5)
    np.testing.assert_allclose(ctx.target_speed[0, row].numpy(), np.hypot(t.vx[i, steps], t.vy[i, steps]), atol=1e-5)
    assert ctx.target_valid[0, :len(chosen)].numpy().tolist() == t.valid[chosen][:, steps].tolist()
    np.testing.assert_allclose(ctx.agent_pose[0, row, :2].numpy(), [
        np.cos(a0) * (t.x[i, k] - x0) + np.sin(a0) * (t.y[i, k] - y0),
        -np.sin(a0) * (t.x[i, k] - x0) + np.cos(a0) * (t.y[i, k] - y0)], atol=1e-3)
    assert ctx.tl_valid.any() and ctx.map_valid.any()
    (batch,) = epoch(records)  # the dataset yields that very scene
    assert keys([batch]) == keys([ctx])


def test_shuffling_is_deterministic_per_seed_and_epoch() -> None:
    def order(seed: int, number: int = 0) -> list[bytes]:
        return keys(epoch(WomdRecords(SINGLES, SMALL, 4, seed=seed, steps_every=10, shuffle_buffer=8), number))

    first = order(0)
    assert len(first) == len(set(first)) == 15  # three scenarios at steps 10, 20, ..., 50
    assert order(0) == first
    assert order(1) != first and order(0, 1) != first


@pytest.mark.parametrize("paths", [SINGLES, [MIXED]], ids=["split-shards", "split-records"])
def test_two_workers_yield_the_same_samples_as_none(paths: list[Path]) -> None:
    records = WomdRecords(paths, SMALL, 4, seed=3, steps_every=10, shuffle_buffer=8)
    alone = epoch(records)
    records.set_epoch(0)
    workers = list(torch.utils.data.DataLoader(records, batch_size=None, num_workers=2))
    assert all(b.agent_valid.shape[0] <= 4 for b in workers)
    assert sorted(keys(workers)) == sorted(keys(alone)) and len(keys(alone)) == 15
    loader = list(itertools.islice(WomdLoader(records, workers=2), 6))  # 24 scenes: into the second epoch
    assert [b.agent_valid.shape[0] for b in loader] == [4] * 6
    assert sorted(keys(loader)[:15]) == sorted(keys(alone))


def _corrupt(tmp_path: Path) -> tuple[Path, Path]:
    """A truncated copy of four_way, and a copy of mixed whose record 1 has a flipped data byte."""
    truncated = tmp_path / "t.tfrecord"
    truncated.write_bytes(FOUR_WAY.read_bytes()[:-100])
    flipped = tmp_path / "f.tfrecord"
    data = bytearray(MIXED.read_bytes())
    data[TFRecordFile(MIXED).offsets()[1] + 100] ^= 0xFF
    flipped.write_bytes(bytes(data))
    return truncated, flipped


@pytest.mark.parametrize("workers", [0, 2])
def test_bad_records_stop_with_one_line_naming_file_and_record(tmp_path: Path, workers: int) -> None:
    truncated, flipped = _corrupt(tmp_path)
    for path, problem in ((truncated, r"t\.tfrecord: record 0: truncated"),
                          (flipped, r"f\.tfrecord: record 1: data CRC mismatch")):
        with pytest.raises(RecordError, match=problem) as info:
            next(iter(WomdLoader(WomdRecords([path], SMALL, 64, steps_every=10), workers)))
        assert "\n" not in str(info.value)
    with pytest.warns(UserWarning, match=r"skipped .*f\.tfrecord: record 1"):
        scenes = keys(epoch(WomdRecords([flipped], SMALL, 64, steps_every=10, skip_invalid=True)))
    assert len(scenes) == 10  # records 0 and 2


def test_an_epoch_without_samples_is_a_one_line_value_error() -> None:
    long_plans = dataclasses.replace(TINY, plan_steps=85)  # 91 logged steps leave none after step 10
    with pytest.raises(ValueError, match=r"four_way\.tfrecord: no training sample") as info:
        next(iter(WomdLoader(WomdRecords([FOUR_WAY], long_plans, 4))))
    assert isinstance(info.value, NoSamplesError) and "\n" not in str(info.value)


def test_pretrain_command_trains_on_a_record(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    args = ["pretrain", "--data", str(MIXED), "--steps", "3", "--batch-size", "4", "--normalizer-batches", "2",
            "--data-steps-every", "10", "--data-workers", "2", "--log-every", "1", "--device", "cpu"]
    assert main([*args, "--out", str(tmp_path / "run")]) == 0
    assert (tmp_path / "run" / "last.pt").is_file()
    assert len((tmp_path / "run" / "log.csv").read_text().splitlines()) == 4
    truncated, _ = _corrupt(tmp_path)
    for data, problem in ((truncated, "record 0: truncated"), (tmp_path / "none.tfrecord", "no scenario bundles")):
        capsys.readouterr()
        assert main([*args[:1], "--data", str(data), *args[3:], "--out", str(tmp_path / "bad")]) == 1
        err = capsys.readouterr().err.strip()
        assert err.startswith("scorp pretrain: error: ") and problem in err and "\n" not in err


def test_resume_on_records_is_exact(tmp_path: Path) -> None:
    def run(folder: str, steps: int, **kw) -> TrainResult:
        config = TrainConfig(steps=steps, batch_size=4, warmup_steps=2, out=str(tmp_path / folder), data=str(MIXED),
                             data_steps_every=10, normalizer_batches=2, device="cpu", **kw)
        return train(config, planner_config=TINY, quiet=True)

    straight = run("a", 6)  # 24 scenes: past the first epoch of 15
    first = run("b", 4)
    second = run("b", 6, resume=str(first.checkpoint))
    assert first.losses + second.losses == straight.losses


def test_real_record_builds_a_batch(real_record: Path) -> None:
    records = WomdRecords([real_record], SMALL, 4, steps_every=10)
    batch = next(iter(WomdLoader(records)))
    assert batch.agent_valid.shape == (4, SMALL.num_agents) and batch.agent_valid.all()
    valid = batch.target_valid
    assert valid.any() and torch.isfinite(batch.target_pose[valid]).all()
    assert torch.isfinite(batch.target_speed[valid]).all() and batch.tl_valid.any()
