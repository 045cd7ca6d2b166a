"""`scorp evaluate`: every planner on every scenario and seed in the closed loop, one table.

The same configuration for every planner: scenario list, CAV selection and count (at most the smallest N_a
among the checkpoints), episode length, replanning every T_a steps, background mode, seeds (each seeds SUMO
and the planner's sampling). Episodes are spread over a worker pool (one SUMO per process; Ray actors with
--ray); an episode that fails is a row with its one-line reason and the others go on. Outputs, written
together when the run is complete: DIR/table.md, DIR/results.csv, DIR/results.json, DIR/config.json.
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch

from converters.files import write_folder, write_json
from scorp_sumo import __version__
from scorp_sumo.config import add_config_arguments, config_from_args
from scorp_sumo.evaluate.closed_loop import drive_episode
from scorp_sumo.evaluate.scenarios import resolve_scenarios
from scorp_sumo.evaluate.table import markdown, results_csv, summarise
from scorp_sumo.planner import Planner
from scorp_sumo.planner.checkpoint import CheckpointError
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig
from scorp_sumo.sim.fork import available_cpus
from scorp_sumo.sim.workers import InlinePool, Job, RayWorkerPool, WorkerPool

BASELINES = ("log", "sumo", "cv")


@dataclass(frozen=True)
class EvaluateConfig:
    planner: tuple[str, ...] = field(default=("log", "sumo", "cv", "networks/checkpoints/small.pt"), metadata={
        "help": "a table row each: log (the CAVs replay their log; bundles only), sumo (SUMO's driver model drives "
                "them), cv (constant velocity), or a planner checkpoint"})
    scenarios: tuple[str, ...] = field(default=(), metadata={
        "help": "bundle folders, folders of bundles / .sumocfg files, .sumocfg files, or list files (one per line)"})
    out: str = field(default="runs/evaluate", metadata={"help": "output folder (table.md, results.csv/.json, "
                                                                "config.json)"})
    seeds: int = field(default=3, metadata={"help": "seeds per scenario (the table gives mean ± std over them)"})
    first_seed: int = field(default=0, metadata={"help": "the seeds are first_seed .. first_seed + seeds - 1"})
    replan_every: int = field(default=10, metadata={"help": "T_a: steps executed between decisions, every row"})
    workers: int = field(default=1, metadata={"help": "worker processes (one SUMO each); 1 runs in this process"})
    ray: bool = field(default=False, metadata={"help": "run the workers as Ray actors (ray must be installed)"})
    compile: bool = field(default=False, metadata={
        "help": "plan through torch.compile (Planner.compile_sampling): faster planning after a first, "
                "compiling call in each worker; needs a C++ compiler"})

    def __post_init__(self) -> None:
        if not self.planner:
            raise ValueError("EvaluateConfig: --planner names no planner")
        if len(set(self.planner)) != len(self.planner):
            raise ValueError(f"EvaluateConfig: a planner is named twice in {self.planner}")
        if self.seeds < 1 or self.workers < 1 or self.replan_every < 1 or self.first_seed < 0:
            raise ValueError("EvaluateConfig: seeds, workers and replan_every must be >= 1, first_seed >= 0")

    @property
    def seed_list(self) -> list[int]:
        return list(range(self.first_seed, self.first_seed + self.seeds))


def row_names(specs: tuple[str, ...]) -> list[str]:
    """Table row names: a baseline's name, a checkpoint's file stem (its path where stems repeat)."""
    stems = [spec if spec in BASELINES else Path(spec).stem for spec in specs]
    return [stem if stems.count(stem) == 1 else spec for stem, spec in zip(stems, specs, strict=True)]


_PLANNERS: dict[tuple[str, bool], Planner] = {}  # a worker's checkpoints, loaded (and compiled) once each


def _planner(path: str, compiled: bool = False) -> Planner:
    if (path, compiled) not in _PLANNERS:
        planner = Planner.from_checkpoint(path)
        _PLANNERS[path, compiled] = planner.compile_sampling() if compiled else planner
    return _PLANNERS[path, compiled]


@dataclass(frozen=True)
class EvaluateEpisode:
    """The episode function the pools run, ``fn(sim, job)``: planner ``job.option("planner")`` on the job's
    scenario and seed. Picklable: checkpoints travel as paths and are loaded once per worker."""

    planners: tuple[str, ...]
    replan_every: int
    threads: int = 0  # torch threads in a worker process (0: leave as is)
    compiled: bool = False  # plan through torch.compile

    def __call__(self, sim: CoSim, job: Job) -> dict[str, Any]:
        if self.threads:
            torch.set_num_threads(self.threads)
        spec = self.planners[job.option("planner")]
        driver, planner = (spec, None) if spec in BASELINES else ("planner", _planner(spec, self.compiled))
        metrics = drive_episode(sim, driver, planner, job.seed, self.replan_every)
        return {"values": metrics.values, "counts": metrics.counts, "cavs": len(sim.cav_ids),
                "selection": sim.selection_note, "lost": sim.lost_cavs}


def _plain(value: Any) -> Any:
    """JSON-ready: NaN as null (strict JSON has no NaN), numpy scalars and tuples as plain values."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if hasattr(value, "item"):
        value = value.item()
    return None if isinstance(value, float) and value != value else value


def file_digest(path: Path) -> str:
    """The first 16 hex digits of the file's SHA-256 (a checkpoint's identity in config.json and caches)."""
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16]


def load_checkpoints(specs: tuple[str, ...], replan_every: int) -> dict[str, Planner]:
    """Every checkpoint row of ``specs``, loaded here first: a bad one is a one-line error before anything runs."""
    out = {}
    for spec in specs:
        if spec in BASELINES:
            continue
        if not Path(spec).is_file():
            raise FileNotFoundError(f"{spec}: no such checkpoint (nor one of the baselines {', '.join(BASELINES)})")
        planner = Planner.from_checkpoint(spec)
        if planner.config.exec_steps < replan_every:
            raise CheckpointError(f"{spec}: the planner executes {planner.config.exec_steps} steps of a plan, "
                                  f"fewer than --replan-every {replan_every}")
        out[spec] = planner
    return out


def shared_sim_config(sim: SimConfig, planners: list[Planner]) -> SimConfig:
    """The one simulation configuration of every row: at most as many CAVs as the smallest N_a among the
    planners, and their polyline width where they agree on one."""
    points = {p.config.num_points for p in planners}
    return dataclasses.replace(sim, max_cavs=min([sim.max_cavs, *(p.config.num_agents for p in planners)]),
                               polyline_points=points.pop() if len(points) == 1 else sim.polyline_points)


def _open_pool(config: EvaluateConfig, sim: SimConfig) -> InlinePool | WorkerPool | RayWorkerPool:
    if config.ray:
        return RayWorkerPool(config.workers, sim)
    return InlinePool(sim) if config.workers == 1 else WorkerPool(config.workers, sim)


def evaluate(config: EvaluateConfig, sim: SimConfig = SimConfig(), progress: bool = True) -> dict[str, Any]:
    """Run the evaluation and write its outputs to ``config.out``; returns what results.json holds."""
    checkpoints = load_checkpoints(config.planner, config.replan_every)
    if not config.scenarios:
        raise ValueError("scorp evaluate: --scenarios names no scenario")
    sim = shared_sim_config(sim, list(checkpoints.values()))
    names = row_names(config.planner)
    notes: list[str] = []
    scenarios = []
    for path in resolve_scenarios(config.scenarios):  # one that cannot be opened is a note; the others go on
        try:
            ScenarioSource.open(path)
            scenarios.append(path)
        except Exception as err:  # the reason goes in the table's notes, whatever it is
            notes.append(f"{path}: not evaluated: {str(err).splitlines()[0] if str(err) else type(err).__name__}")
    if not scenarios:
        raise ValueError(f"scorp evaluate: none of the scenarios could be opened ({'; '.join(notes)})")
    rows: list[dict[str, Any]] = []
    jobs = []
    for scenario in scenarios:
        plain = scenario.suffix == ".sumocfg"
        for seed in config.seed_list:
            for index, spec in enumerate(config.planner):
                if spec == "log" and plain:
                    rows.append({"planner": names[index], "scenario": str(scenario), "seed": seed,
                                 "status": "skipped", "error": "a plain .sumocfg has no log", "cavs": 0})
                    continue
                jobs.append(Job(str(scenario), seed, (("planner", index),)))
    skipped = sum(r["status"] == "skipped" for r in rows)
    if skipped:
        notes.append(f"log: not run on the {skipped // config.seeds} plain .sumocfg scenario(s), which have no log")
    episode = EvaluateEpisode(config.planner, config.replan_every,
                              threads=max(1, available_cpus() // config.workers) if config.workers > 1 else 0,
                              compiled=config.compile)
    from tqdm import tqdm

    with _open_pool(config, sim) as pool, tqdm(total=len(jobs), desc="episodes", unit="ep", file=sys.stderr,
                                                disable=not progress or None) as bar:
        for result in pool.run(episode, jobs):
            job = result.job
            row = {"planner": names[job.option("planner")], "scenario": job.scenario, "seed": job.seed,
                   "status": "ok" if result.ok else "failed", "error": result.error, "cavs": 0}
            if result.ok:
                row.update(result.value)
            else:
                notes.append(f"{row['planner']} on {job.scenario} (seed {job.seed}): {result.error}")
            rows.append(row)
            bar.update()
    order = {name: i for i, name in enumerate(names)}
    rows.sort(key=lambda r: (r["scenario"], r["seed"], order[r["planner"]]))
    summary = summarise(rows, names, config.seed_list)
    heading = (f"# Closed-loop evaluation\n\n{len(scenarios)} scenario(s) × {config.seeds} seed(s); episodes of "
               f"{sim.episode_seconds:g} s, a decision every {config.replan_every} steps "
               f"({config.replan_every * sim.step_length:g} s); background {sim.background}; CAVs: "
               f"{sim.cav_selection}, at most {sim.max_cavs}")
    notes = sorted(set(notes), key=notes.index)
    results = {"summary": summary, "episodes": rows, "notes": notes}
    run_config = {
        "evaluate": dataclasses.asdict(config), "sim": dataclasses.asdict(sim),
        "scenarios": [str(s) for s in scenarios],
        "checkpoints": {spec: {"sha256": file_digest(Path(spec)), "preset": p.config.name}
                        for spec, p in checkpoints.items()},
        "versions": {"scorp_sumo": __version__, "torch": torch.__version__},
        "command": "scorp evaluate " + " ".join(
            [*(f"--planner {p}" for p in config.planner), *(f"--scenarios {s}" for s in config.scenarios),
             f"--out {config.out}", f"--seeds {config.seeds}", f"--first-seed {config.first_seed}",
             f"--replan-every {config.replan_every}", f"--background {sim.background}",
             f"--episode-seconds {sim.episode_seconds:g}", f"--cav-selection {sim.cav_selection}",
             f"--max-cavs {sim.max_cavs}", *(["--compile"] if config.compile else [])]),
    }

    def fill(folder: Path) -> None:
        (folder / "table.md").write_text(markdown(summary, heading, notes))
        (folder / "results.csv").write_text(results_csv(rows))
        write_json(folder / "results.json", _plain(results))
        write_json(folder / "config.json", run_config)

    out = Path(config.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    write_folder(out, fill)
    return results


def _cmd_evaluate(args: argparse.Namespace) -> int:
    config, sim = config_from_args(EvaluateConfig, args), config_from_args(SimConfig, args)
    try:
        results = evaluate(config, sim)
    except (ValueError, CheckpointError) as err:
        print(f"scorp evaluate: error: {err}", file=sys.stderr)
        return 1
    print((Path(config.out) / "table.md").read_text(), end="")
    ok = sum(r["status"] == "ok" for r in results["episodes"])
    print(f"wrote {config.out}{os.sep}table.md, results.csv, results.json, config.json ({ok} episodes)")
    return 0 if ok else 1


def add_evaluate_parser(sub: argparse._SubParsersAction, text: str) -> None:
    p = sub.add_parser("evaluate", help=text,
                       description="Closed-loop evaluation of planners and baselines on scenario bundles and plain "
                                   ".sumocfg files: the paper's CR, OR, AS, ADE and Kin as mean ± std over seeds, "
                                   "one row per planner, with the same configuration for every row.")
    add_config_arguments(p, EvaluateConfig)
    add_config_arguments(p, SimConfig)
    p.set_defaults(func=_cmd_evaluate)
