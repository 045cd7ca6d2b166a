"""Imitation data straight from WOMD TFRecord shards: no conversion, no SUMO network.

`WomdRecords` streams the scenarios of the shards (one record in memory at a time) and builds SceneContext
batches with targets by `scorp_sumo.scene.build_context`, the closed loop's builder, on each scenario's own
map (`RoadMap.from_scenario`). A sample is one scenario at one log step k: the logged tracks at k, the logged
signal states at k, the next plan_steps logged states as targets, and a random subset of the vehicles valid
at k marked controlled (`controlled_subset`, at most `max_controlled`), as `BundleDataset` does.

Shuffling: the shard order is permuted per epoch by (seed, epoch), and the samples pass through a shuffle
buffer seeded by (seed, epoch, worker). DataLoader workers split the shards (or, with fewer shards than
workers, the records of each shard) and each yields whole batches, so the DataLoader runs with
``batch_size=None``. `WomdLoader` runs the epochs one after the other through such a DataLoader, endlessly,
in batches of one fixed size (as `scorp_sumo.train.pretrain` needs them under torchrun).
"""

from __future__ import annotations

import itertools
import warnings
import zlib
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

import numpy as np
import torch

from converters.errors import ConversionError, RecordError
from converters.womd.decode import decode_scenario, scenario_files
from converters.womd.tfrecord import TFRecordFile
from converters.womd.types import ObjectType, Scenario
from scorp_sumo.planner.presets import PlannerConfig
from scorp_sumo.roadmap import RoadMap, womd_tl_states
from scorp_sumo.scene import SceneContext, build_context
from scorp_sumo.train.data import (
    agents_at,
    controlled_subset,
    future_at,
    max_controlled,
    rank_vehicles,
    scene_config,
)

T = TypeVar("T")


class NoSamplesError(ConversionError, ValueError):
    """An epoch of the records held no sample at all; one line naming the files."""


def controlled_candidates(scenario: Scenario, k: int, limit: int) -> np.ndarray:
    """Up to ``limit`` track indices the planner may control at step k, in row order: `controlled_order`
    without its SUMO condition (the vehicles valid at k, ranked by `rank_vehicles`)."""
    t = scenario.tracks
    ok = np.flatnonzero((t.object_type == ObjectType.VEHICLE) & t.valid[:, k])
    rows = np.arange(t.num_tracks)
    predict = np.isin(rows, [p.track_index for p in scenario.tracks_to_predict])
    interest = np.isin(t.ids, list(scenario.objects_of_interest))
    return rank_vehicles(ok, rows == scenario.sdc_track_index, predict, interest, t.x[:, k], t.y[:, k], limit)


def _shuffled(items: Iterable[T], size: int, rng: np.random.Generator) -> Iterator[T]:
    """``items`` through a shuffle buffer of ``size``: each new item replaces a random one, which goes out."""
    buffer: list[T] = []
    for item in items:
        if len(buffer) < size:
            buffer.append(item)
            continue
        i = int(rng.integers(size))
        yield buffer[i]
        buffer[i] = item
    rng.shuffle(buffer)
    yield from buffer


@dataclass(frozen=True)
class _Failure:
    """A worker's RecordError, passed on to the main process as an item."""

    path: str
    index: int | None
    problem: str
    recoverable: bool

    def error(self) -> RecordError:
        return RecordError(self.path, self.index, self.problem, recoverable=self.recoverable)


class WomdRecords(torch.utils.data.IterableDataset):
    """One epoch (`set_epoch`) of SceneContext batches with targets from WOMD TFRecord shards, streamed.

    paths: TFRecord files or folders of them. Each scenario is sampled at its current_time_index and, with
    steps_every = n > 0, at every n-th step after it, as long as k + plan_steps stays inside the log; steps
    without a valid vehicle are left out. The controlled subset of a sample is seeded by (seed, epoch, scenario
    id, k), so a sample does not depend on the worker that builds it. A bad record raises its one-line
    RecordError (naming file and record); with ``skip_invalid`` it is skipped with a warning (a file whose
    framing breaks: the rest of that file). Each worker's last batch of an epoch may be smaller. The shuffle
    buffer holds built scenes (some 0.1 MB each for the paper preset) in every worker.
    """

    def __init__(self, paths: Sequence[str | Path], planner_config: PlannerConfig, batch_size: int, seed: int = 0,
                 steps_every: int = 0, shuffle_buffer: int = 256, skip_invalid: bool = False) -> None:
        if batch_size < 1 or steps_every < 0 or shuffle_buffer < 1:
            raise ValueError(f"WomdRecords: need batch_size >= 1, steps_every >= 0, shuffle_buffer >= 1; got "
                             f"{batch_size}, {steps_every}, {shuffle_buffer}")
        self.files = scenario_files(list(paths))
        self.config = scene_config(planner_config)
        self.batch_size, self.seed, self.steps_every = batch_size, seed, steps_every
        self.shuffle_buffer, self.skip_invalid = shuffle_buffer, skip_invalid
        self.epoch = 0

    def set_epoch(self, epoch: int) -> None:
        """Which epoch the next iteration runs (shard order, shuffle buffer and controlled subsets)."""
        self.epoch = epoch

    def steps(self, scenario: Scenario) -> range:
        """The log steps k a scenario is sampled at (before leaving out those without a vehicle)."""
        k0, last = scenario.current_time_index, scenario.num_steps - 1 - self.config.horizon
        return range(k0, last + 1, self.steps_every) if self.steps_every else range(k0, min(k0, last) + 1)

    def scenes(self, scenario: Scenario, epoch: int = 0) -> Iterator[tuple[int, SceneContext, np.ndarray]]:
        """(k, scene with targets (B = 1), chosen track indices) for every sampled step of ``scenario``."""
        roadmap = None
        key = zlib.crc32(scenario.scenario_id.encode())
        limit = max_controlled(self.config.num_agents)
        for k in self.steps(scenario):
            ok = controlled_candidates(scenario, k, self.config.num_agents)
            if ok.size == 0:
                continue
            if roadmap is None:
                roadmap = RoadMap.from_scenario(scenario, width=self.config.points_per_polyline)
            controlled = controlled_subset(ok, np.random.default_rng([self.seed, epoch, key, k]), limit)
            # agents_at and future_at read only `.tracks`, whose fields WOMD's Tracks share.
            future, future_valid = future_at(scenario, k, self.config.horizon)
            ctx, chosen = build_context(agents_at(scenario, k, controlled), roadmap,
                                        roadmap.tl_states(womd_tl_states(scenario.signals, k)), self.config,
                                        future, future_valid)
            yield k, ctx, chosen

    def _scenarios(self, epoch: int, worker: int, workers: int) -> Iterator[Scenario]:
        """The scenarios of this worker's share of the epoch: its shards, or its records of every shard."""
        order = np.random.default_rng([self.seed, epoch]).permutation(len(self.files))
        files = [self.files[i] for i in order]
        by_file = len(files) >= workers
        for path in files[worker::workers] if by_file else files:
            for index, item in TFRecordFile(path).scan():
                if not by_file and index % workers != worker:
                    continue
                if not isinstance(item, RecordError):
                    try:
                        item = decode_scenario(item, str(path), index)
                    except RecordError as err:
                        item = err
                if isinstance(item, Scenario):
                    yield item
                elif self.skip_invalid:
                    warnings.warn(f"skipped {item}", stacklevel=1)
                else:
                    raise item

    def _batches(self, epoch: int, worker: int, workers: int) -> Iterator[SceneContext]:
        """This worker's scenes of the epoch, shuffled, in batches of batch_size (the last one maybe fewer)."""
        scenarios = self._scenarios(epoch, worker, workers)
        scenes = (ctx for scenario in scenarios for _, ctx, _ in self.scenes(scenario, epoch))
        shuffled = _shuffled(scenes, self.shuffle_buffer, np.random.default_rng([self.seed, epoch, worker]))
        while batch := list(itertools.islice(shuffled, self.batch_size)):
            yield SceneContext.cat(batch)

    def __iter__(self) -> Iterator[SceneContext | _Failure]:
        """The batches of the epoch; in a DataLoader worker a RecordError ends them as a `_Failure` item, which
        `WomdLoader` raises (the DataLoader itself would turn it into a multi-line RuntimeError)."""
        info = torch.utils.data.get_worker_info()
        if info is None:
            yield from self._batches(self.epoch, 0, 1)
            return
        try:
            yield from self._batches(self.epoch, info.id, info.num_workers)
        except RecordError as err:
            yield _Failure(err.path, err.index, err.problem, err.recoverable)


def _rebatch(batches: Iterable[SceneContext], size: int) -> Iterator[SceneContext]:
    """Batches of exactly ``size`` scenes from batches of any size; the rest waits for the next batch."""
    held: SceneContext | None = None
    for batch in batches:
        held = batch if held is None else SceneContext.cat([held, batch])
        while held is not None and held.agent_valid.shape[0] >= size:
            if held.agent_valid.shape[0] == size:
                yield held
                held = None
            else:
                yield held.index(slice(0, size))
                held = held.index(slice(size, None))


class WomdLoader:
    """Every epoch of ``records``, in order, endlessly, as batches of exactly ``records.batch_size`` scenes
    (a worker's short last batch of an epoch is topped up from the next); epoch e runs through a DataLoader of
    ``workers`` processes (0: in this process).

    Each iteration starts again at epoch 0, so the batch sequence depends on the records and the seed only
    (a resumed run fast-forwards through it exactly). A worker's RecordError is raised here as itself; an
    epoch without any sample raises NoSamplesError.
    """

    def __init__(self, records: WomdRecords, workers: int = 0) -> None:
        if workers < 0:
            raise ValueError(f"WomdLoader: workers must be >= 0, got {workers}")
        self.records, self.workers = records, workers

    def __iter__(self) -> Iterator[SceneContext]:
        return _rebatch(self._epochs(), self.records.batch_size)

    def _epochs(self) -> Iterator[SceneContext]:
        for epoch in itertools.count():
            self.records.set_epoch(epoch)
            batches: Iterable[SceneContext | _Failure] = self.records
            if self.workers:
                batches = torch.utils.data.DataLoader(self.records, batch_size=None, num_workers=self.workers)
            count = 0
            for batch in batches:
                if isinstance(batch, _Failure):
                    raise batch.error()
                count += 1
                yield batch
            if count == 0:
                files = self.records.files
                names = ", ".join(map(str, files[:3])) + (f" and {len(files) - 3} more" if len(files) > 3 else "")
                raise NoSamplesError(f"{names or 'no files'}: no training sample (no scenario has a valid vehicle "
                                     f"at a sampled step with {self.records.config.horizon} logged steps after it)")


__all__ = ["NoSamplesError", "WomdLoader", "WomdRecords", "controlled_candidates"]
