"""Parallel co-simulations: one libsumo simulation per worker process, or per Ray actor.

libsumo holds one simulation per process, so parallelism means processes. The pools share one
interface: `run(jobs)` spreads episodes over the workers and yields one `EpisodeResult` per job,
in completion order. An episode is a picklable function ``fn(sim: CoSim, job) -> result`` run in
the worker against that worker's `CoSim` for the job's scenario. A job whose scenario fails in SUMO
(`SimulationError`) is reported with its error (the worker goes on); a worker that dies is replaced and
its job reported as failed: no episode is silently lost. Anything else a job raises is a bug, not a
result: `run` raises `EpisodeCrash` with the job and the traceback from where it was raised, and the
run stops. `InlinePool` runs the same jobs in this process.

    with WorkerPool(2, SimConfig()) as pool:
        for r in pool.run(fn, [Job("runs/bundles/x", seed=s) for s in range(8)]):
            print(r.job, r.ok, r.value if r.ok else r.error)
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import traceback
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Any

from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig, SimulationError


@dataclass(frozen=True)
class Job:
    """One episode: a scenario (bundle folder or .sumocfg), a seed, and free-form options for ``fn``."""

    scenario: str
    seed: int = 0
    options: tuple[tuple[str, Any], ...] = ()

    def option(self, name: str, default: Any = None) -> Any:
        return dict(self.options).get(name, default)


@dataclass(frozen=True)
class EpisodeResult:
    job: Job
    ok: bool
    value: Any = None
    error: str = ""  # one line: what went wrong (the worker's traceback goes to `details`)
    details: str = ""
    crashed: bool = False  # the job raised something other than SimulationError: `run` raises EpisodeCrash


class EpisodeCrash(RuntimeError):
    """A job raised something other than `SimulationError` (a bug): the message names the job and carries the
    traceback from the process where it was raised, so the run stops with it instead of counting a failure."""


EpisodeFn = Callable[[CoSim, Job], Any]


class _SimCache:
    """The worker's CoSim, rebuilt only when the scenario changes (roadmap parsing is not free)."""

    def __init__(self, config: SimConfig) -> None:
        self.config, self.sim, self.scenario = config, None, ""

    def get(self, scenario: str) -> CoSim:
        if self.sim is None or self.scenario != scenario:
            if self.sim is not None:
                self.sim.dispose()  # its temporary episode log goes with it
            self.sim, self.scenario = CoSim(ScenarioSource.open(scenario), self.config), scenario
        return self.sim

    def close(self) -> None:
        if self.sim is not None:
            self.sim.dispose()


def run_job(cache: _SimCache, fn: EpisodeFn, job: Job) -> EpisodeResult:
    """Run one episode, its outcome as a result (shared by every pool): a SUMO failure is a failed episode;
    anything else comes back as a crash, with the traceback, for `_checked` to raise where the results are read."""
    try:
        sim = cache.get(job.scenario)
        return EpisodeResult(job, True, fn(sim, job))
    except Exception as err:  # sent back, not raised: a worker process has no one to raise it to
        first = str(err).splitlines()[0] if str(err) else ""
        return EpisodeResult(job, False, error=f"{type(err).__name__}: {first}", details=traceback.format_exc(),
                             crashed=not isinstance(err, SimulationError))


def _checked(result: EpisodeResult) -> EpisodeResult:
    """``result`` as it is, or `EpisodeCrash` where its job crashed."""
    if result.crashed:
        raise EpisodeCrash(f"{result.job.scenario} (seed {result.job.seed}, options {dict(result.job.options)}): "
                           f"{result.error}\n\nTraceback where it was raised:\n{result.details}")
    return result


def _worker_main(conn: Connection, config: SimConfig) -> None:
    cache = _SimCache(config)
    try:
        while True:
            message = conn.recv()
            if message is None:
                break
            fn, job = message
            conn.send(run_job(cache, fn, job))
    except (EOFError, KeyboardInterrupt):
        pass
    finally:
        cache.close()


class WorkerPool:
    """``num_workers`` processes, each with its own libsumo simulation."""

    def __init__(self, num_workers: int, config: SimConfig = SimConfig(), start_method: str = "spawn") -> None:
        if num_workers < 1:
            raise ValueError(f"WorkerPool needs at least one worker, got {num_workers}")
        self.config = config
        self._ctx = mp.get_context(start_method)
        self._workers: list[tuple[mp.Process, Connection]] = [self._spawn() for _ in range(num_workers)]
        self.replaced = 0  # workers that died and were replaced

    def _spawn(self) -> tuple[mp.Process, Connection]:
        parent, child = self._ctx.Pipe()
        proc = self._ctx.Process(target=_worker_main, args=(child, self.config), daemon=True)
        proc.start()
        child.close()
        return proc, parent

    @property
    def pids(self) -> list[int]:
        return [p.pid for p, _ in self._workers]

    def run(self, fn: EpisodeFn, jobs: Iterable[Job]) -> Iterator[EpisodeResult]:
        """Spread ``jobs`` over the workers; one result per job, in completion order."""
        pending = list(jobs)[::-1]
        busy: dict[int, Job] = {}  # worker slot → its job
        while pending or busy:
            for slot in range(len(self._workers)):
                if slot not in busy and pending:
                    job = pending.pop()
                    try:
                        self._workers[slot][1].send((fn, job))
                        busy[slot] = job
                    except (BrokenPipeError, OSError):
                        pending.append(job)
                        self._replace(slot)
            conns = {self._workers[s][1]: s for s in busy}
            sentinels = {self._workers[s][0].sentinel: s for s in busy}
            for ready in wait(list(conns) + list(sentinels)):
                slot = conns.get(ready, sentinels.get(ready))
                if slot not in busy:
                    continue
                job = busy.pop(slot)
                try:
                    result = self._workers[slot][1].recv() if ready in conns else self._died(slot, job)
                except (EOFError, OSError):
                    result = self._died(slot, job)
                yield _checked(result)

    def _died(self, slot: int, job: Job) -> EpisodeResult:
        proc = self._workers[slot][0]
        proc.join(timeout=5)
        code = proc.exitcode
        self._replace(slot)
        return EpisodeResult(job, False, error=f"worker process {proc.pid} died (exit code {code}) during the episode; "
                                               "it was replaced")

    def _replace(self, slot: int) -> None:
        proc, conn = self._workers[slot]
        conn.close()
        if proc.is_alive():
            proc.kill()
        proc.join(timeout=5)
        self._workers[slot] = self._spawn()
        self.replaced += 1

    def close(self) -> None:
        for _, conn in self._workers:
            with contextlib.suppress(BrokenPipeError, OSError):
                conn.send(None)
        for proc, conn in self._workers:
            proc.join(timeout=10)
            if proc.is_alive():
                proc.kill()
            conn.close()
        self._workers = []

    def __enter__(self) -> WorkerPool:
        return self

    def __exit__(self, *_exc) -> None:
        self.close()


class InlinePool:
    """The same interface in this process (no worker to spawn): one episode after another, the CoSim kept
    between them like a worker's."""

    def __init__(self, config: SimConfig = SimConfig()) -> None:
        self.config, self._cache, self.replaced = config, _SimCache(config), 0

    def run(self, fn: EpisodeFn, jobs: Iterable[Job]) -> Iterator[EpisodeResult]:
        for job in jobs:
            yield _checked(run_job(self._cache, fn, job))

    def close(self) -> None:
        self._cache.close()

    def __enter__(self) -> InlinePool:
        return self

    def __exit__(self, *_exc) -> None:
        self.close()


class _RayWorker:
    """A Ray actor holding one co-simulation (wrapped with ray.remote by RayWorkerPool)."""

    def __init__(self, config: SimConfig) -> None:
        self.cache = _SimCache(config)

    def run(self, fn: EpisodeFn, job: Job) -> EpisodeResult:
        return run_job(self.cache, fn, job)

    def pid(self) -> int:
        import os

        return os.getpid()


class RayWorkerPool:
    """The same interface on Ray actors, so rollouts scale past one machine (``pip install 'scorp-sumo[ray]'``).

    Connects to a running Ray cluster when ``address`` is given (or RAY_ADDRESS is set), otherwise
    starts a local one. An actor that dies is replaced and its job reported as failed.
    """

    def __init__(self, num_workers: int, config: SimConfig = SimConfig(), address: str | None = None,
                 runtime_env: dict | None = None) -> None:
        from converters.ray_cluster import init_ray

        ray = init_ray(address, runtime_env=runtime_env)
        self._ray = ray
        self.config = config
        self._remote = ray.remote(num_cpus=1, max_restarts=0)(_RayWorker)
        self._actors = [self._remote.remote(config) for _ in range(num_workers)]
        self.replaced = 0

    @property
    def pids(self) -> list[int]:
        return self._ray.get([a.pid.remote() for a in self._actors])

    def run(self, fn: EpisodeFn, jobs: Iterable[Job]) -> Iterator[EpisodeResult]:
        ray = self._ray
        pending = list(jobs)[::-1]
        busy: dict[Any, tuple[int, Job]] = {}
        while pending or busy:
            for slot in range(len(self._actors)):
                if pending and slot not in {s for s, _ in busy.values()}:
                    job = pending.pop()
                    busy[self._actors[slot].run.remote(fn, job)] = (slot, job)
            done, _ = ray.wait(list(busy), num_returns=1)
            slot, job = busy.pop(done[0])
            try:
                result = ray.get(done[0])
            except ray.exceptions.RayActorError as err:
                self._actors[slot] = self._remote.remote(self.config)
                self.replaced += 1
                result = EpisodeResult(job, False, error=f"Ray actor died during the episode ({type(err).__name__}); "
                                                        "it was replaced")
            yield _checked(result)

    def close(self) -> None:
        for actor in self._actors:
            self._ray.kill(actor)
        self._actors = []

    def __enter__(self) -> RayWorkerPool:
        return self

    def __exit__(self, *_exc) -> None:
        self.close()


def scenario_jobs(scenarios: Iterable[str | Path], seeds: Iterable[int]) -> list[Job]:
    """Every scenario with every seed."""
    seeds = list(seeds)
    return [Job(str(s), seed) for s in scenarios for seed in seeds]
