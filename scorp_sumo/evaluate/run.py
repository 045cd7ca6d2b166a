"""`scorp evaluate`: every planner on every scenario and seed in the closed loop, one table.

The same configuration for every planner: scenario list, CAV selection and count (at most the smallest N_a
among the checkpoints), episode length, replanning every T_a steps, background mode, seeds (each seeds SUMO
and the planner's sampling). Beside checkpoint rows the table always has the calibration rows a planner is
judged against, sumo and (where a scenario is a bundle) log, added where they are not named. Episodes are
spread over a worker pool (one SUMO per process; Ray actors with --ray); an episode whose scenario fails in
SUMO is a row with its one-line reason and the others go on; anything else an episode raises stops the run
with its traceback. The table compares every row on the episodes that every row finished (`table.compare`).

The output folder: checked before anything is loaded and claimed (created, checked writable) before the first
episode; a folder holding anything this tool did not write is refused, and nothing in it but this tool's own
files is ever replaced. DIR/config.json comes first, then DIR/episodes.jsonl gets one line per episode as it
finishes (flushed), so an interrupted run keeps every finished episode and `--resume` runs only the others;
DIR/table.md, DIR/results.csv and DIR/results.json are written, each whole, when the run is complete. A
rerun without --resume starts afresh over a finished run and refuses an unfinished one.
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import json
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch

from converters.files import MARKER, OutputError, check_folder, claim_folder, write_json, write_text
from scorp_sumo import __version__
from scorp_sumo.config import add_config_arguments, config_from_args
from scorp_sumo.evaluate.closed_loop import drive_episode
from scorp_sumo.evaluate.scenarios import resolve_scenarios
from scorp_sumo.evaluate.table import compare, comparison_notes, markdown, results_csv, summarise
from scorp_sumo.planner import Planner
from scorp_sumo.planner.checkpoint import CheckpointError
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig, SimulationError
from scorp_sumo.sim.fork import available_cpus
from scorp_sumo.sim.versions import sumo_versions
from scorp_sumo.sim.workers import InlinePool, Job, RayWorkerPool, WorkerPool

BASELINES = ("log", "sumo", "cv")
CALIBRATION = ("log", "sumo")  # the floors a planner is judged against: the recorded drive, SUMO's driver model
TOOL = "scorp evaluate"  # config.json's "tool": the folders this tool may write into again
ROWS = "episodes.jsonl"  # one finished episode a line, in the order they finished
RESULTS = ("table.md", "results.csv", "results.json")  # written when the run is complete
# Simulation settings that change no episode's outcome, so a resumed run may differ in them.
NOT_IN_RESULTS = ("log_dir", "branch_workers")
EXIT_FAILED_EPISODES = 3  # the results are written, but some episodes failed (1: bad input, 130: interrupted)


@dataclass(frozen=True)
class EvaluateConfig:
    planner: tuple[str, ...] = field(default=("log", "sumo", "cv", "networks/checkpoints/small.pt"), metadata={
        "help": "a table row each: log (the CAVs replay their log; bundles only), sumo (SUMO's driver model drives "
                "them), cv (constant velocity), or a planner checkpoint"})
    scenarios: tuple[str, ...] = field(default=(), metadata={
        "help": "bundle folders, folders of bundles / .sumocfg files, .sumocfg files, or list files (one per line)"})
    out: str = field(default="runs/evaluate", metadata={
        "help": "output folder (config.json, episodes.jsonl, table.md, results.csv/.json): new, empty, or one "
                "this command wrote"})
    seeds: int = field(default=3, metadata={"help": "seeds per scenario (the table gives mean ± std over them)"})
    first_seed: int = field(default=0, metadata={"help": "the seeds are first_seed .. first_seed + seeds - 1"})
    replan_every: int = field(default=10, metadata={"help": "T_a: steps executed between decisions, every row"})
    workers: int = field(default=1, metadata={"help": "worker processes (one SUMO each); 1 runs in this process"})
    ray: bool = field(default=False, metadata={"help": "run the workers as Ray actors (ray must be installed)"})
    compile: bool = field(default=False, metadata={
        "help": "plan through torch.compile (Planner.compile_sampling): faster planning after a first, "
                "compiling call in each worker; needs a C++ compiler"})
    resume: bool = field(default=False, metadata={
        "help": "continue the run in --out: reuse its finished episodes (same planner and checkpoint digest, "
                "scenario, seed) and run only the others (a checkpoint trained on since runs again); refused where a "
                "setting that changes results differs"})
    calibration: bool = field(default=True, metadata={
        "help": "where a checkpoint is named, add the calibration rows missing from --planner: sumo, and log where "
                "a scenario is a bundle (--no-calibration leaves them out)"})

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


def calibrated(specs: tuple[str, ...], bundles: bool) -> tuple[str, ...]:
    """``specs`` with the calibration rows they lack in front where they name a checkpoint: sumo, and log where
    ``bundles`` (a plain .sumocfg has no log)."""
    if all(spec in BASELINES for spec in specs):
        return specs
    return (*(c for c in CALIBRATION if c not in specs and (bundles or c != "log")), *specs)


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


def _row_line(row: dict[str, Any]) -> str:
    """An episode row as its line of DIR/episodes.jsonl: NaN kept as Python's json writes it, so that a row read
    back is the row written, value for value."""
    return json.dumps(row, default=lambda v: v.item()) + "\n"


def read_rows(path: Path) -> list[dict[str, Any]]:
    """The episode rows of an episodes.jsonl (none where it is missing). A last line cut short by a killed run
    is left out; any other line that is not a row is an error."""
    if not path.is_file():
        return []
    lines = path.read_text().split("\n")  # the last piece is "" after a whole last line
    rows = []
    for number, line in enumerate(lines, 1):
        if not line:
            continue
        try:
            rows.append(json.loads(line))
        except ValueError:
            if number < len(lines):  # only the unterminated last piece may be a line cut short
                raise ValueError(f"{path} line {number}: not an episode row") from None
    return rows


def file_digest(path: Path) -> str:
    """The first 16 hex digits of the file's SHA-256 (a checkpoint's identity in config.json and caches)."""
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16]


def load_checkpoints(specs: tuple[str, ...], replan_every: int) -> dict[str, Planner]:
    """Every checkpoint row of ``specs``, loaded here first: a bad one is a one-line error before anything runs."""
    out = {}
    for spec in specs:
        if spec in BASELINES:
            continue
        path = Path(spec)
        if path.is_dir():
            hint = f" (did you mean {path / 'last.pt'}?)" if (path / "last.pt").is_file() else ""
            raise CheckpointError(f"{spec}: a folder, not a checkpoint{hint}; --planner takes a checkpoint file or "
                                  f"one of the baselines {', '.join(BASELINES)}")
        if not path.is_file():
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


def _open_scenarios(paths: tuple[str, ...]) -> tuple[list[Path], list[str]]:
    """The scenarios ``paths`` name that open, and a note for each that does not (the others go on)."""
    notes: list[str] = []
    scenarios = []
    for path in resolve_scenarios(paths):
        try:
            ScenarioSource.open(path)
            scenarios.append(path)
        except (OSError, ValueError, SimulationError) as err:  # what a broken bundle or .sumocfg raises
            notes.append(f"{path}: not evaluated: {str(err).splitlines()[0] if str(err) else type(err).__name__}")
    if not scenarios:
        raise ValueError(f"scorp evaluate: none of the scenarios could be opened ({'; '.join(notes)})")
    return scenarios, notes


def _key(row: dict[str, Any]) -> tuple[str, str, str, int]:
    """What makes two episode rows the same episode: planner spec, checkpoint digest, scenario, seed."""
    return row["spec"], row["digest"], row["scenario"], row["seed"]


def _settings(run_config: dict[str, Any]) -> dict[str, Any]:
    """What a resumed run must share with the run it continues, by name: every setting that changes an episode."""
    return {**{f"sim.{k}": v for k, v in run_config["sim"].items() if k not in NOT_IN_RESULTS},
            "replan_every": run_config["evaluate"]["replan_every"], "compile": run_config["evaluate"]["compile"],
            **{f"versions.{k}": v for k, v in run_config["versions"].items()}}


class ResumeError(ValueError):
    """--resume of a run made with other settings: its episodes are not this run's."""


def _earlier_rows(out: Path, run_config: dict[str, Any], resume: bool) -> list[dict[str, Any]]:
    """The finished episodes of the run in ``out`` that this one reuses: with ``resume``, those of its rows (the
    same checkpoint digests), scenarios and seeds, `ResumeError` where a setting differs; else none, refused
    where that run is unfinished (its episodes would be lost)."""
    if not (out / MARKER).is_file():  # a new or empty folder
        return []
    rows = read_rows(out / ROWS)
    if not resume:
        if rows and not (out / RESULTS[-1]).is_file():
            raise OutputError(f"{out}: holds an unfinished {TOOL} run ({len(rows)} finished episodes): pass "
                              f"--resume to continue it, or delete {out / ROWS} to start afresh")
        return []
    then, now = _settings(json.loads((out / MARKER).read_text())), _settings(run_config)
    for name in sorted(then.keys() | now.keys()):
        if then.get(name) != now.get(name):
            raise ResumeError(f"{out}: --resume: that run had {name} {then.get(name)}, this one {now.get(name)}; "
                              "rerun without --resume, or name another --out")
    # A row is reused only with its checkpoint's digest: the episodes of a checkpoint trained on since run again.
    wanted = {_key(row) for row in _planned(run_config)}
    return [row for row in rows if _key(row) in wanted]


def _planned(run_config: dict[str, Any]) -> list[dict[str, Any]]:
    """Every episode of the run, in table order, as a row without outcome: spec, digest, scenario, seed, index
    (of the spec among the rows)."""
    seeds = range(run_config["evaluate"]["first_seed"], run_config["evaluate"]["first_seed"]
                  + run_config["evaluate"]["seeds"])
    digests = {spec: c["sha256"] for spec, c in run_config["checkpoints"].items()}
    return [{"spec": spec, "digest": digests.get(spec, ""), "scenario": scenario, "seed": seed, "index": index}
            for scenario in run_config["scenarios"] for seed in seeds for index, spec in enumerate(run_config["rows"])]


@dataclass(frozen=True)
class Plan:
    """An evaluation whose inputs were all found good and whose output folder is claimed: what `run` runs."""

    config: EvaluateConfig
    sim: SimConfig
    out: Path
    run_config: dict[str, Any]  # config.json
    earlier: list[dict[str, Any]]  # the finished episodes reused from the run resumed
    notes: list[str]  # scenarios that could not be opened, calibration rows added


def prepare(config: EvaluateConfig, sim: SimConfig = SimConfig()) -> Plan:
    """Check every input of the evaluation, then claim its output folder (created, checked writable); a bad input
    is a one-line error (`OutputError`, ValueError, `CheckpointError`, OSError) and nothing is created or written."""
    out = check_folder(config.out, TOOL)  # before anything is loaded: a refused --out costs nothing
    if not config.scenarios:
        raise ValueError("scorp evaluate: --scenarios names no scenario")
    checkpoints = load_checkpoints(config.planner, config.replan_every)
    sim = shared_sim_config(sim, list(checkpoints.values()))
    scenarios, notes = _open_scenarios(config.scenarios)
    bundles = any(s.suffix != ".sumocfg" for s in scenarios)
    specs = calibrated(config.planner, bundles) if config.calibration else config.planner
    added = specs[:len(specs) - len(config.planner)]
    if added:
        notes.append(f"{', '.join(added)}: added beside the checkpoints as calibration rows (--no-calibration "
                     "leaves them out)")
    run_config = {
        "tool": TOOL, "evaluate": dataclasses.asdict(config), "sim": dataclasses.asdict(sim),
        "rows": list(specs), "scenarios": [str(s) for s in scenarios],
        "checkpoints": {spec: {"sha256": file_digest(Path(spec)), "preset": p.config.name}
                        for spec, p in checkpoints.items()},
        "versions": {"scorp_sumo": __version__, "torch": torch.__version__, **sumo_versions()},
        "command": "scorp evaluate " + " ".join(
            [*(f"--planner {p}" for p in config.planner), *(f"--scenarios {s}" for s in config.scenarios),
             f"--out {config.out}", f"--seeds {config.seeds}", f"--first-seed {config.first_seed}",
             f"--replan-every {config.replan_every}", f"--background {sim.background}",
             f"--episode-seconds {sim.episode_seconds:g}", f"--cav-selection {sim.cav_selection}",
             f"--max-cavs {sim.max_cavs}", *(["--compile"] if config.compile else []),
             *([] if config.calibration else ["--no-calibration"])]),
    }
    earlier = _earlier_rows(out, run_config, config.resume)
    claim_folder(out, TOOL)  # created and checked writable: the last check, once every input is good
    return Plan(config, sim, out, run_config, earlier, notes)


def _open_pool(config: EvaluateConfig, sim: SimConfig) -> InlinePool | WorkerPool | RayWorkerPool:
    if config.ray:
        return RayWorkerPool(config.workers, sim)
    return InlinePool(sim) if config.workers == 1 else WorkerPool(config.workers, sim)


def run(plan: Plan, progress: bool = True) -> dict[str, Any]:
    """Run the episodes of ``plan`` that it does not reuse, each appended to DIR/episodes.jsonl as it finishes,
    then write the tables; returns what results.json holds."""
    config, sim, out, run_config = plan.config, plan.sim, plan.out, plan.run_config
    write_json(out / MARKER, run_config)
    for name in RESULTS:  # an earlier run's tables: they would describe episodes this run replaces
        (out / name).unlink(missing_ok=True)
    write_text(out / ROWS, "".join(_row_line(row) for row in plan.earlier))
    done = {_key(row) for row in plan.earlier}
    finished, skipped = list(plan.earlier), []
    planned: dict[Job, dict[str, Any]] = {}  # the episodes to run, in table order
    for row in _planned(run_config):
        index = row.pop("index")
        if row["spec"] == "log" and row["scenario"].endswith(".sumocfg"):
            skipped.append({**row, "status": "skipped", "error": "a plain .sumocfg has no log", "cavs": 0})
        elif _key(row) not in done:
            planned[Job(row["scenario"], row["seed"], (("planner", index),))] = row
    if plan.earlier and progress:
        print(f"scorp evaluate: resuming {out}: {len(plan.earlier)} finished episode(s) reused, {len(planned)} to "
              "run", file=sys.stderr)
    episode = EvaluateEpisode(tuple(run_config["rows"]), config.replan_every,
                              threads=max(1, available_cpus() // config.workers) if config.workers > 1 else 0,
                              compiled=config.compile)
    from tqdm import tqdm

    with (out / ROWS).open("a") as rows_file, _open_pool(config, sim) as pool, \
            tqdm(total=len(planned), desc="episodes", unit="ep", file=sys.stderr, disable=not progress or None) as bar:
        for result in pool.run(episode, list(planned)):
            row = {**planned[result.job], "status": "ok" if result.ok else "failed", "error": result.error,
                   "cavs": 0, **(result.value if result.ok else {})}
            line = _row_line(row)
            rows_file.write(line)
            rows_file.flush()  # on disk as it finishes: an interrupted run loses no finished episode
            finished.append(json.loads(line))  # as a resumed run reads it back: the same table either way
            bar.update()
    return _write_results(plan, [*finished, *skipped])


def _write_results(plan: Plan, rows: list[dict[str, Any]]) -> dict[str, Any]:
    """The tables of a complete run from its episode rows: DIR/table.md, results.csv, results.json."""
    config, sim, specs = plan.config, plan.sim, tuple(plan.run_config["rows"])
    names = row_names(specs)
    order = {spec: i for i, spec in enumerate(specs)}
    rows = sorted(({"planner": names[order[r["spec"]]], **r} for r in rows),
                  key=lambda r: (r["scenario"], r["seed"], order[r["spec"]]))
    summary = summarise(rows, names, config.seed_list)
    common, left_out = compare(rows)
    account = comparison_notes(rows)
    notes = [*account[1:], *plan.notes,
             *(f"{r['planner']} on {r['scenario']} (seed {r['seed']}): {r['error']}" for r in rows
               if r["status"] == "failed")]
    heading = (f"# Closed-loop evaluation\n\n{len(plan.run_config['scenarios'])} scenario(s) × {config.seeds} "
               f"seed(s); episodes of {sim.episode_seconds:g} s, a decision every {config.replan_every} steps "
               f"({config.replan_every * sim.step_length:g} s); background {sim.background}; CAVs: "
               f"{sim.cav_selection}, at most {sim.max_cavs}, of the classes {sim.cav_classes}.\n\n{account[0]}")
    results = {"summary": summary, "episodes": rows, "notes": notes,
               "compared": {"episodes": common, "left_out": [{"scenario": s, "seed": seed, "failed_by": by}
                                                             for (s, seed), by in left_out.items()]}}
    write_text(plan.out / "table.md", markdown(summary, heading, notes))
    write_text(plan.out / "results.csv", results_csv(rows))
    write_json(plan.out / "results.json", _plain(results))
    return results


def evaluate(config: EvaluateConfig, sim: SimConfig = SimConfig(), progress: bool = True) -> dict[str, Any]:
    """Run the evaluation and write its outputs to ``config.out`` (`prepare`, then `run`); returns what
    results.json holds."""
    return run(prepare(config, sim), progress)


def _cmd_evaluate(args: argparse.Namespace) -> int:
    config, sim = config_from_args(EvaluateConfig, args), config_from_args(SimConfig, args)
    try:
        plan = prepare(config, sim)
    except (ValueError, CheckpointError, OutputError, OSError) as err:
        print(f"scorp evaluate: error: {err}", file=sys.stderr)
        return 1
    try:
        results = run(plan)
    except KeyboardInterrupt:
        print(f"scorp evaluate: interrupted; the finished episodes are kept in {plan.out / ROWS}: rerun with "
              "--resume to run only the others", file=sys.stderr)
        return 130
    print((plan.out / "table.md").read_text(), end="")
    ran = [r for r in results["episodes"] if r["status"] != "skipped"]
    failed = sum(r["status"] == "failed" for r in ran)
    print(f"wrote {config.out}{os.sep}table.md, results.csv, results.json, config.json, {ROWS} "
          f"({len(ran) - failed} episodes ok, {failed} failed)")
    if failed:
        print(f"scorp evaluate: {failed} of {len(ran)} episodes failed (listed in table.md): exit code "
              f"{EXIT_FAILED_EPISODES}", file=sys.stderr)
        return EXIT_FAILED_EPISODES
    return 0


def add_evaluate_parser(sub: argparse._SubParsersAction, text: str) -> None:
    p = sub.add_parser("evaluate", help=text,
                       description="Closed-loop evaluation of planners and baselines on scenario bundles and plain "
                                   ".sumocfg files: the paper's CR, OR, AS, ADE and Kin (and CR, OR per step) as "
                                   "mean ± std over seeds, one row per planner beside the sumo and log rows, with "
                                   "the same configuration and the same episodes for every row. Exit code 0: every "
                                   f"episode ran; {EXIT_FAILED_EPISODES}: written, some episodes failed; 1: a bad "
                                   "input; 130: interrupted (--resume continues).")
    add_config_arguments(p, EvaluateConfig)
    add_config_arguments(p, SimConfig)
    p.set_defaults(func=_cmd_evaluate)
