"""`scorp train`: online VG-GRPO post-training in the SUMO closed loop, read top to bottom.

    for iteration:
        rollouts: the iteration's episodes (scenarios cycled) over the worker pool, each with θ_old's weights;
                  every T_a steps rollout_step: G candidates scored (SUMO branches or fast), the best executed
                  (--execute sample: the first, one draw of the policy)
        update_epoch over the iteration's groups (mini-batches of sampled (candidate, step) pairs)
        --distill-epochs (0 by default): epochs of the pre-training loss on the executed candidates' plans
        log.csv row (the whole file rewritten atomically; TensorBoard when installed), collapse alarm, atomic
        checkpoint RUN/last.pt

libsumo holds one simulation per process: `--workers N` runs episodes in N processes (`--ray`: Ray actors,
the way past one machine), `--workers 1` in this one. Episode e of iteration i samples and resets with its
own seed (from (seed, i, e)) and its groups are used in episode order, so a run does not depend on how many
workers ran it. An episode that fails (a SUMO error mid-rollout) is logged and skipped; an iteration whose
episodes all fail stops the run. `--resume` continues from RUN/last.pt exactly: it holds model, optimiser,
reference weights, the update's generator state and the iteration.
"""

from __future__ import annotations

import copy
import csv
import dataclasses
import io
import json
import math
import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from converters.files import MARKER, check_folder, claim_folder, write_json, write_text
from scorp_sumo.dynamics import ControlNormalizer
from scorp_sumo.evaluate.closed_loop import closed_loop_config
from scorp_sumo.evaluate.scenarios import resolve_scenarios
from scorp_sumo.metrics.reward import RewardConfig
from scorp_sumo.planner import Planner, PlannerConfig, load_checkpoint, save_checkpoint
from scorp_sumo.posttrain.advantage import DROPPED, NORMALISED, RAW, SCALES
from scorp_sumo.posttrain.offline import DISTILL_ROWS, executed_targets, sft_epoch
from scorp_sumo.posttrain.rollout import EXECUTE_MODES, REWARD_MODES, Group, rollout_step
from scorp_sumo.posttrain.update import CREDITS, LIKELIHOODS, gated_advantages, update_epoch
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig
from scorp_sumo.sim.env import EnvConfig, ScorpEnv
from scorp_sumo.sim.fork import available_cpus, trim_heap
from scorp_sumo.sim.workers import InlinePool, Job, RayWorkerPool, WorkerPool
from scorp_sumo.train.data import scene_config

METHODS = ("vggrpo", "sft", "dpo", "offline-rl")
_REWARD_FIELDS = {f.name: f for f in dataclasses.fields(RewardConfig)}
TIMES = ("sample", "branch", "reward", "execute")
COLUMNS = ("iteration", "env_steps", "reward_mean", "reward_std", "gate_dropped", "gate_raw", "gate_normalised",
           "gate_unit", "collision_rate", "offroad_rate", "headway_rate", "progress", "kl", "grad_norm",
           "clip_fraction", "policy_loss", "distill_loss", "distill_samples", "alarm", "failed_episodes", "agreement",
           *(f"seconds_{t}" for t in TIMES), "seconds_update", "seconds")
# What the gate counts count, by --credit: the update gates each group on the scene's R_ENV, or each CAV row of
# each group on its own R_ENV (`update.gated_advantages`).
GATE_UNITS = {"scene": "group", "agent": "cav_row"}
TOOL = "scorp train"  # the name in RUN/config.json: `claim_folder` lets only scorp train write (or resume) there



@dataclass(frozen=True)
class PostTrainConfig:
    init: str = field(default="networks/checkpoints/small.pt", metadata={"help": "pre-trained checkpoint"})
    data: tuple[str, ...] = field(default=(), metadata={"help": "scenario bundle folders or .sumocfg files (repeat)"})
    out: str = field(default="runs/posttrain", metadata={
        "help": "run folder (config.json, last.pt, log.csv): a new or empty one, or one scorp train wrote"})
    method: str = field(default="vggrpo", metadata={
        "help": "vggrpo (online, in the closed loop), sft (the pre-training loss on demonstrations: --data bundles, "
                "or .sumocfg files whose demonstrations are generated first), dpo (best against worst candidate of "
                "each group of a rollout dataset), offline-rl (advantage-weighted regression on a rollout dataset)"})
    iterations: int = field(default=10, metadata={
        "help": "vggrpo: rollout-then-update iterations; sft, dpo, offline-rl: epochs over their data"})
    episodes: int = field(default=2, metadata={"help": "closed-loop episodes per iteration"})
    episode_seconds: float = field(default=8.0, metadata={"help": "episode length (s)"})
    candidates: int = field(default=10, metadata={"help": "G, candidates per outer step"})
    horizon_steps: int = field(default=40, metadata={"help": "reward horizon (steps of 0.1 s)"})
    reward: str = field(default="sumo", metadata={
        "help": "sumo: every candidate scored in a SUMO branch, the background reacting; fast: planned "
                "trajectories against a constant-velocity background"})
    execute: str = field(default="best", metadata={
        "help": "best: each outer step executes the best candidate by R_ENV (the paper's); sample: one candidate "
                "as drawn, as evaluation drives the planner, so the rollouts visit the states it reaches by itself"})
    # R_ENV's options (REWARD_OPTIONS): RewardConfig's fields of the same names, defaults and help texts.
    w_collision: float = field(default=RewardConfig.w_collision, metadata=_REWARD_FIELDS["w_collision"].metadata)
    w_offroad: float = field(default=RewardConfig.w_offroad, metadata=_REWARD_FIELDS["w_offroad"].metadata)
    w_efficiency: float = field(default=RewardConfig.w_efficiency, metadata=_REWARD_FIELDS["w_efficiency"].metadata)
    collision_persists: bool = field(default=RewardConfig.collision_persists,
                                     metadata=_REWARD_FIELDS["collision_persists"].metadata)
    at_fault: bool = field(default=RewardConfig.at_fault, metadata=_REWARD_FIELDS["at_fault"].metadata)
    w_headway: float = field(default=RewardConfig.w_headway, metadata=_REWARD_FIELDS["w_headway"].metadata)
    headway_s: float = field(default=RewardConfig.headway_s, metadata=_REWARD_FIELDS["headway_s"].metadata)
    s_max: float = field(default=RewardConfig.s_max, metadata=_REWARD_FIELDS["s_max"].metadata)
    clip_progress: bool = field(default=RewardConfig.clip_progress, metadata=_REWARD_FIELDS["clip_progress"].metadata)
    agreement_every: int = field(default=4, metadata={
        "help": "in fast mode, every Nth outer step also branches in SUMO to log how often both modes pick the "
                "same best candidate (0: never); SUMO mode checks every step (free)"})
    batch_size: int = field(default=16, metadata={"help": "sampled (candidate, step) pairs per update"})
    pairs_per_group: int = field(default=0, metadata={
        "help": "(candidate, step) pairs drawn per kept group for the epoch (0: all G x K; fewer: a cheaper "
                "update, the time of a CPU run goes to it)"})
    lr: float = field(default=1e-5, metadata={"help": "AdamW learning rate"})
    beta: float = field(default=0.1, metadata={"help": "KL weight (k3 estimator, frozen reference)"})
    kl_max: float = field(default=10.0, metadata={
        "help": "per-sample cap of the k3 KL, its log ratio clamped to +-20 (verl's low_var_kl); inf: no cap"})
    clip_low: float = field(default=0.15, metadata={"help": "ratio clip below 1"})
    clip_high: float = field(default=0.2, metadata={"help": "ratio clip above 1"})
    gate: str = field(default="0.03,0.06", metadata={"help": "variance gate STD1,STD2, or none (plain GRPO)"})
    advantage_scale: str = field(default="group", metadata={
        "help": "group: each kept group's advantages by its own reward std (the paper's gate); batch: every kept "
                "group's r - mean by one scale, their root mean square over the rollout batch (the gate only drops)"})
    likelihood: str = field(default="sum", metadata={
        "help": "sum: the joint log-likelihood of a transition over the CAVs' controls, the scale the clip range "
                "and beta are meant for; mean: per control dimension (as DDPO / Flow-GRPO)"})
    credit: str = field(default="scene", metadata={
        "help": "scene: every CAV's transition weighed by the group advantage of the scene's R_ENV (the paper's); "
                "agent: each CAV's own transition by the advantage of its own R_ENV, gated per CAV"})
    distill_epochs: int = field(default=0, metadata={
        "help": "vggrpo: after each update epoch, this many epochs of the pre-training loss on the iteration's "
                "executed candidates (each outer step's best of G by R_ENV) as demonstrations, on --distill-rows: "
                "best-of-G distillation beside the policy gradient (0: none, the paper's)"})
    distill_rows: str = field(default="averted", metadata={
        "help": "averted: the CAV rows whose executed plan keeps clear of a collision another candidate has; all: "
                "every CAV row (measured: the planner races to the progress reward's s_max)"})
    distill_batch_size: int = field(default=16, metadata={"help": "scenes per mini-batch of --distill-epochs"})
    sample_sigma_min: float = field(default=0.2, metadata={"help": "lower clamp of the sampling std"})
    compile: bool = field(default=False, metadata={
        "help": "vggrpo: sample the rollouts through torch.compile (Planner.compile_sampling; the update stays "
                "eager): faster sampling after a first, compiling call in each worker; needs a C++ compiler"})
    grad_clip: float = field(default=1.0, metadata={"help": "gradient-norm clip"})
    alarm_factor: float = field(default=5.0, metadata={
        "help": "collapse alarm when grad norm or KL exceeds this multiple of its median over the last "
                "--alarm-window iterations (and grad norm the clip, KL --alarm-kl-floor)"})
    alarm_window: int = field(default=10, metadata={"help": "iterations of the alarm's running median"})
    alarm_kl_floor: float = field(default=0.01, metadata={
        "help": "KL (per dimension, k3) below which no alarm fires: KL grows geometrically from ~0 as the policy "
                "leaves the reference, which is no collapse"})
    workers: int = field(default=1, metadata={"help": "rollout worker processes (1: this process)"})
    ray: bool = field(default=False, metadata={"help": "rollout workers as Ray actors (RAY_ADDRESS: a cluster)"})
    seed: int = field(default=0, metadata={"help": "seed of sampling and episodes"})
    resume: bool = field(default=False, metadata={"help": "continue from OUT/last.pt"})
    dataset: str = field(default="", metadata={
        "help": "dpo, offline-rl: the rollout dataset (scorp collect); empty: collect one into OUT/rollouts.pt "
                "first, --collect-episodes episodes of --init on --data"})
    collect_episodes: int = field(default=8, metadata={"help": "episodes of the rollout dataset collected first"})
    dpo_beta: float = field(default=0.1, metadata={"help": "dpo: beta of the preference loss"})
    dpo_transitions: int = field(default=4, metadata={
        "help": "dpo: denoising transitions sampled per pair (the same for both chains) to estimate its likelihoods"})
    awr_temperature: float = field(default=0.05, metadata={
        "help": "offline-rl: tau of the weights exp(A / tau), A = reward - group mean (R_ENV is per step)"})
    awr_max_weight: float = field(default=20.0, metadata={"help": "offline-rl: cap of the weights"})
    demo_windows: int = field(default=40, metadata={
        "help": "sft: demonstration windows generated from the --data .sumocfg files (scorp generate)"})
    demo_steps_every: int = field(default=10, metadata={
        "help": "sft: also imitate every n-th log step of a demonstration after its current one (0: that only)"})

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ValueError(f"PostTrainConfig.method must be one of {METHODS}, got {self.method!r}")
        for name in ("iterations", "episodes", "candidates", "horizon_steps", "batch_size", "workers",
                     "alarm_window", "collect_episodes", "dpo_transitions", "demo_windows", "distill_batch_size"):
            if getattr(self, name) < 1:
                raise ValueError(f"PostTrainConfig.{name} must be >= 1, got {getattr(self, name)}")
        if not self.kl_max > 0:
            raise ValueError(f"PostTrainConfig.kl_max must be > 0, got {self.kl_max}")
        for name in ("pairs_per_group", "distill_epochs"):
            if getattr(self, name) < 0:
                raise ValueError(f"PostTrainConfig.{name} must be >= 0, got {getattr(self, name)}")
        if self.candidates < 2:
            raise ValueError("PostTrainConfig.candidates must be >= 2 (a group needs a spread)")
        if self.reward not in REWARD_MODES:
            raise ValueError(f"PostTrainConfig.reward must be one of {REWARD_MODES}, got {self.reward!r}")
        if self.execute not in EXECUTE_MODES:
            raise ValueError(f"PostTrainConfig.execute must be one of {EXECUTE_MODES}, got {self.execute!r}")
        if self.credit not in CREDITS:
            raise ValueError(f"PostTrainConfig.credit must be one of {CREDITS}, got {self.credit!r}")
        if self.advantage_scale not in SCALES:
            raise ValueError(f"PostTrainConfig.advantage_scale must be one of {SCALES}, got {self.advantage_scale!r}")
        if self.distill_rows not in DISTILL_ROWS:
            raise ValueError(f"PostTrainConfig.distill_rows must be one of {DISTILL_ROWS}, got {self.distill_rows!r}")
        if self.likelihood not in LIKELIHOODS:
            raise ValueError(f"PostTrainConfig.likelihood must be one of {LIKELIHOODS}, got {self.likelihood!r}")
        if self.dpo_beta <= 0 or self.awr_temperature <= 0 or self.awr_max_weight <= 0 or self.demo_steps_every < 0:
            raise ValueError("PostTrainConfig: dpo_beta, awr_temperature, awr_max_weight > 0, demo_steps_every >= 0")
        if self.agreement_every < 0:
            raise ValueError(f"PostTrainConfig.agreement_every must be >= 0, got {self.agreement_every}")
        self.gate_values()  # validates
        self.reward_config()  # validates the weights

    def reward_config(self) -> RewardConfig:
        """R_ENV's config: the REWARD_OPTIONS given here, RewardConfig's other defaults (horizon: set per step)."""
        return RewardConfig(**{name: getattr(self, name) for name in REWARD_OPTIONS})

    def gate_values(self) -> tuple[float, float] | None:
        if self.gate == "none":
            return None
        try:
            low, high = (float(v) for v in self.gate.split(","))
        except ValueError:
            raise ValueError(f"PostTrainConfig.gate must be STD1,STD2 or none, got {self.gate!r}") from None
        if not 0 <= low <= high:
            raise ValueError(f"PostTrainConfig.gate: need 0 <= STD1 <= STD2, got {self.gate!r}")
        return low, high



# RewardConfig's fields that PostTrainConfig repeats (and so `scorp train` exposes); the others keep their defaults.
REWARD_OPTIONS = tuple(f.name for f in dataclasses.fields(PostTrainConfig) if f.name in _REWARD_FIELDS)

def gate_counts(groups: list[Group], gate: tuple[float, float] | None, credit: str = "scene",
                scale: str = "group") -> tuple[int, int, int]:
    """(dropped, raw, normalised): what the update's gate did with ``groups``, counted by the function the update
    gates with (`gated_advantages`), in its units: groups under scene credit, CAV rows under agent credit."""
    if not groups:
        return 0, 0, 0
    counts = torch.bincount(gated_advantages(groups, gate, credit, scale)[2], minlength=3)
    return int(counts[DROPPED]), int(counts[RAW]), int(counts[NORMALISED])


def collapse_alarms(row: dict[str, float], history: dict[str, list[float]], config: PostTrainConfig) -> list[str]:
    """Which of grad_norm and kl in ``row`` spike: above alarm_factor × the median of their last alarm_window
    values in ``history`` and above their floor (the clip for grad norm, alarm_kl_floor for KL)."""
    floors = {"grad_norm": config.grad_clip, "kl": config.alarm_kl_floor}
    return [k for k in ("grad_norm", "kl") if history[k] and math.isfinite(row[k]) and row[k] > max(
        config.alarm_factor * statistics.median(history[k][-config.alarm_window:]), floors[k])]


def episode_seed(seed: int, iteration: int, episode: int) -> int:
    """The seed of episode ``episode`` of iteration ``iteration`` (sampling and SUMO), whoever runs it; below
    2**31, as SUMO's --seed takes it."""
    return int(np.random.SeedSequence([seed, iteration, episode]).generate_state(1)[0]) % 2**31


@dataclass
class EpisodeRollout:
    groups: list[Group]
    steps: int  # simulation steps executed


# A worker's planner, built once per (architecture, compile setting); weights loaded per episode.
_PLANNERS: dict[tuple[str, bool], Planner] = {}


@dataclass(frozen=True)
class RolloutEpisode:
    """The episode function the pools run, ``fn(sim, job)``: one closed-loop episode of rollout steps with θ_old.
    Picklable: θ_old's weights travel with it to the workers, once per iteration."""

    planner: dict[str, Any]  # config (dict), normalizer (dict), model (state dict)
    env: EnvConfig
    config: PostTrainConfig
    threads: int = 0  # torch threads in a worker process (0: leave as is)

    def policy(self) -> Planner:
        key = (json.dumps(self.planner["config"], sort_keys=True), self.config.compile)
        if key not in _PLANNERS:
            planner = Planner(PlannerConfig.from_dict(self.planner["config"])).eval()
            _PLANNERS[key] = planner.compile_sampling() if self.config.compile else planner
        planner = _PLANNERS[key]
        planner.model.load_state_dict(self.planner["model"])
        planner.model.normalizer = ControlNormalizer.from_dict(self.planner["normalizer"])
        return planner

    def __call__(self, sim: CoSim, job: Job) -> EpisodeRollout:
        if self.threads:
            torch.set_num_threads(self.threads)
        config, planner = self.config, self.policy()
        generator = torch.Generator().manual_seed(job.seed)
        env = ScorpEnv(sim, self.env)
        env.reset(seed=job.seed)
        groups, steps = [], 0
        while True:
            check = config.reward == "sumo" or (config.agreement_every > 0
                                                and len(groups) % config.agreement_every == 0)
            group, (_, _, terminated, truncated, info) = rollout_step(
                env, planner, generator, config.candidates, config.horizon_steps, config.sample_sigma_min,
                config.reward, check, config.execute)
            groups.append(group)
            steps += len(info["snapshots"])
            if terminated or truncated:
                return EpisodeRollout(groups, steps)


def training_scenarios(config: PostTrainConfig) -> list[str]:
    """--data resolved (folders, list files from scorp split), each opened here: a bad one fails before RUN is
    written."""
    if not config.data:
        raise ValueError("scorp train: --data names no scenario")
    scenarios = [str(p) for p in resolve_scenarios(config.data)]
    for path in scenarios:
        ScenarioSource.open(path)
    return scenarios


def open_pool(config: PostTrainConfig, sim: SimConfig) -> InlinePool | WorkerPool | RayWorkerPool:
    if config.ray:
        return RayWorkerPool(config.workers, sim)
    return InlinePool(sim) if config.workers == 1 else WorkerPool(config.workers, sim)


def _mean(stats: list[dict[str, float]], key: str) -> float:
    return float(np.mean([s[key] for s in stats])) if stats else math.nan


def _tensorboard(out: Path) -> Any:
    """A SummaryWriter on RUN/ when tensorboard is installed, else None."""
    try:
        from torch.utils.tensorboard import SummaryWriter
    except ImportError:
        return None
    return SummaryWriter(str(out))


def _progress(text: str) -> None:
    if sys.stderr.isatty():
        print(f"\r{text}", end="", file=sys.stderr, flush=True)


def claim_run(config: PostTrainConfig) -> Path:
    """RUN (``config.out``) claimed for scorp train and its RUN/config.json written, by every method once its inputs
    have been checked (and RUN with `check_folder` before them): a folder holding anything else is refused, one
    line naming it (`OutputError`), and --resume continues only a run of scorp train's."""
    out = claim_folder(config.out, TOOL)
    write_json(out / MARKER, {"tool": TOOL, "config": dataclasses.asdict(config)})
    return out


def write_log(path: Path, rows: list[dict[str, Any]], columns: tuple[str, ...] = COLUMNS) -> None:
    """log.csv ``path`` with the header ``columns`` and ``rows`` (a column a row lacks left empty), written whole
    and atomically after each iteration: a run never leaves a header without rows, nor half a row."""
    text = io.StringIO()
    writer = csv.DictWriter(text, columns, restval="", extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    write_text(path, text.getvalue())


def resumed_log(path: Path, iterations: int, columns: tuple[str, ...] = COLUMNS) -> list[dict[str, str]]:
    """The rows of log.csv ``path`` up to the checkpoint's ``iterations`` (none where there is no log), the file
    rewritten where it holds more (a run stopped between its log row and its checkpoint) or other columns than
    ``columns`` (an older version's: the missing ones left empty), so that it matches the checkpoint."""
    if not path.is_file():
        return []
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        header = tuple(reader.fieldnames or ())
    kept = [r for r in rows if int(r["iteration"]) <= iterations]
    if header != columns or len(kept) < len(rows):
        write_log(path, kept, columns)
    return kept


def train(config: PostTrainConfig, quiet: bool = False) -> list[dict[str, float]]:
    """Run VG-GRPO post-training to ``config.iterations``; returns this call's log rows (every method:
    `scorp_sumo.posttrain.methods.post_train`)."""
    if config.method != "vggrpo":
        raise ValueError(f"posttrain.run.train runs vggrpo; {config.method} runs in posttrain.methods.post_train")
    check_folder(config.out, TOOL)  # before anything is loaded: a refused --out costs nothing
    scenarios = training_scenarios(config)
    last = Path(config.out) / "last.pt"
    planner = Planner.from_checkpoint(config.init)
    reference = copy.deepcopy(planner).eval().requires_grad_(False)
    optimizer = torch.optim.AdamW(planner.model.parameters(), lr=config.lr, weight_decay=0.0)
    generator = torch.Generator().manual_seed(config.seed)  # the update's mini-batch order
    start = 0
    if config.resume:
        state = load_checkpoint(last, expect=planner.config)
        planner.model.load_state_dict(state["model"])
        reference.model.load_state_dict(state["reference"])
        optimizer.load_state_dict(state["optimizer"])
        generator.set_state(state["rng"])
        start = int(state["iteration"])
    cfg = planner.config
    pooled = config.workers > 1 or config.ray
    share = max(1, available_cpus() // config.workers)  # a worker's threads and branch processes
    sim = dataclasses.replace(closed_loop_config(planner, config.episode_seconds),
                              branch_workers=share if pooled else 0)
    env_config = EnvConfig(sim=sim, scene=scene_config(cfg), reward=config.reward_config())
    gate, clip = config.gate_values(), (config.clip_low, config.clip_high)
    out = claim_run(config)
    log_path = out / "log.csv"
    logged: list[dict[str, Any]] = resumed_log(log_path, start) if config.resume else []
    history = {k: [float(row[k]) for row in logged] for k in ("grad_norm", "kl")}
    board = _tensorboard(out)
    rows = []
    with open_pool(config, sim) as pool:
        for iteration in range(start, config.iterations):
            tick = time.perf_counter()
            episode = RolloutEpisode({"config": cfg.to_dict(), "normalizer": planner.normalizer.to_dict(),
                                      "model": planner.model.state_dict()}, env_config, config,
                                     threads=share if pooled else 0)
            jobs = [Job(scenarios[(iteration * config.episodes + e) % len(scenarios)],
                        episode_seed(config.seed, iteration, e), (("episode", e),)) for e in range(config.episodes)]
            results = []
            for result in pool.run(episode, jobs):
                results.append(result)
                _progress(f"iteration {iteration + 1}/{config.iterations}: episode {len(results)}/{len(jobs)}")
                if not result.ok:
                    print(f"\nscorp train: episode skipped ({result.job.scenario}: {result.error})", file=sys.stderr)
            results.sort(key=lambda r: r.job.option("episode"))
            rollouts = [r.value for r in results if r.ok]
            if not rollouts:
                raise RuntimeError(f"every episode of iteration {iteration + 1} failed; the first: "
                                   f"{results[0].job.scenario}: {results[0].error}")
            groups = [g for r in rollouts for g in r.groups]
            updating = time.perf_counter()
            stats = update_epoch(planner, reference, groups, optimizer, generator, config.batch_size, config.beta,
                                 clip, gate, config.grad_clip, config.likelihood, config.pairs_per_group,
                                 config.kl_max, config.credit, config.advantage_scale)
            demonstrations = executed_targets(planner, groups, config.distill_rows) if config.distill_epochs else []
            distilled = [step for _ in range(config.distill_epochs) for step in sft_epoch(
                planner, demonstrations, optimizer, generator, config.distill_batch_size, config.grad_clip)]
            trim_heap()  # the next rollouts fork SUMO branches from this process
            update_seconds = time.perf_counter() - updating
            rewards = np.concatenate([g.rewards for g in groups])
            dropped, raw, normalised = gate_counts(groups, gate, config.credit, config.advantage_scale)
            checked = [g.agree for g in groups if g.agree is not None]

            row = {"iteration": iteration + 1, "env_steps": sum(r.steps for r in rollouts),
                   "reward_mean": float(rewards.mean()), "reward_std": float(rewards.std()),
                   "gate_dropped": dropped, "gate_raw": raw, "gate_normalised": normalised,
                   "gate_unit": GATE_UNITS[config.credit],
                   "collision_rate": -float(np.concatenate([g.terms["collision"] for g in groups]).mean()),
                   "offroad_rate": -float(np.concatenate([g.terms["offroad"] for g in groups]).mean()),
                   "headway_rate": -float(np.concatenate([g.terms["headway"] for g in groups]).mean())
                   if "headway" in groups[0].terms else math.nan,
                   "progress": float(np.concatenate([g.terms["efficiency"] for g in groups]).mean()),
                   "kl": _mean(stats, "kl"),
                   "grad_norm": max((s["grad_norm"] for s in stats), default=math.nan),
                   "clip_fraction": _mean(stats, "clip_fraction"), "policy_loss": _mean(stats, "loss"),
                   "distill_loss": _mean(distilled, "loss"),
                   "distill_samples": sum(int(d.target_valid.any(-1).sum()) for d in demonstrations),
                   "failed_episodes": len(results) - len(rollouts),
                   "agreement": float(np.mean(checked)) if checked else math.nan,
                   **{f"seconds_{t}": round(sum(g.seconds[t] for g in groups), 3) for t in TIMES},
                   "seconds_update": round(update_seconds, 3)}
            alarms = collapse_alarms(row, history, config)
            row["alarm"] = "+".join(alarms)
            if alarms:
                print(f"\nscorp train: collapse alarm at iteration {iteration + 1}: {row['alarm']} beyond "
                      f"{config.alarm_factor}x its running median", file=sys.stderr)
            for k in history:
                if math.isfinite(row[k]):
                    history[k].append(row[k])
            row["seconds"] = round(time.perf_counter() - tick, 2)
            logged.append(row)
            write_log(log_path, logged)
            if board is not None:
                for k, v in row.items():
                    if k not in ("iteration", "alarm", "gate_unit"):
                        board.add_scalar(k, v, iteration + 1)
                board.flush()
            rows.append(row)
            if not quiet:
                print(f"\riteration {iteration + 1}/{config.iterations}: reward {row['reward_mean']:.4f}, gate dropped "
                      f"{dropped}/{dropped + raw + normalised} {row['gate_unit']}s, kl {row['kl']:.2e}, "
                      f"{row['seconds']:.0f} s", file=sys.stderr)
            save_checkpoint(last, {"config": cfg.to_dict(), "model": planner.model.state_dict(),
                                   "normalizer": planner.normalizer.to_dict(), "step": iteration + 1,
                                   "reference": reference.model.state_dict(), "optimizer": optimizer.state_dict(),
                                   "rng": generator.get_state(), "iteration": iteration + 1,
                                   "posttrain_config": dataclasses.asdict(config)})
    if board is not None:
        board.close()
    return rows
