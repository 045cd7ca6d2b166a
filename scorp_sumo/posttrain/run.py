"""`scorp train`: online VG-GRPO post-training in the SUMO closed loop, read top to bottom.

    for iteration:
        for each episode of the iteration (scenarios cycled, seeded by (seed, iteration, episode)):
            reset; every T_a steps: rollout_step (G candidates scored in SUMO, the best executed) -> group
        update_epoch over the iteration's groups (mini-batches of sampled (candidate, step) pairs)
        log.csv row, collapse alarm, atomic checkpoint RUN/last.pt

One process drives the co-simulation (libsumo: one simulation per process; branches fork exact copies).
An episode whose scenario fails (a SUMO error mid-rollout) is logged and skipped. `--resume` continues
from RUN/last.pt exactly: every episode is seeded by its (iteration, episode), and the checkpoint holds
model, optimiser, reference weights, generator state and iteration.
"""

from __future__ import annotations

import argparse
import copy
import csv
import dataclasses
import math
import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from scorp_sumo.config import add_config_arguments, config_from_args
from scorp_sumo.planner import CheckpointError, Planner, load_checkpoint, save_checkpoint
from scorp_sumo.posttrain.advantage import DROPPED, NORMALISED, RAW, gate_branch
from scorp_sumo.posttrain.rollout import Group, rollout_step
from scorp_sumo.posttrain.update import update_epoch
from scorp_sumo.sim.cosim import ScenarioSource, SimConfig
from scorp_sumo.sim.env import EnvConfig, ScorpEnv
from scorp_sumo.sim.sumo_log import SimulationError
from scorp_sumo.train.data import scene_config

COLUMNS = ("iteration", "env_steps", "reward_mean", "reward_std", "gate_dropped", "gate_raw", "gate_normalised",
           "kl", "grad_norm", "clip_fraction", "policy_loss", "alarm", "failed_episodes", "seconds")


@dataclass(frozen=True)
class PostTrainConfig:
    init: str = field(default="networks/checkpoints/small.pt", metadata={"help": "pre-trained checkpoint"})
    data: tuple[str, ...] = field(default=(), metadata={"help": "scenario bundle folders or .sumocfg files (repeat)"})
    out: str = field(default="runs/posttrain", metadata={"help": "run folder (last.pt, log.csv)"})
    method: str = field(default="vggrpo", metadata={"help": "post-training method (vggrpo)"})
    iterations: int = field(default=10, metadata={"help": "rollout-then-update iterations"})
    episodes: int = field(default=2, metadata={"help": "closed-loop episodes per iteration"})
    episode_seconds: float = field(default=8.0, metadata={"help": "episode length (s)"})
    candidates: int = field(default=10, metadata={"help": "G, candidates per outer step"})
    horizon_steps: int = field(default=40, metadata={"help": "reward horizon (steps of 0.1 s)"})
    batch_size: int = field(default=16, metadata={"help": "sampled (candidate, step) pairs per update"})
    lr: float = field(default=1e-5, metadata={"help": "AdamW learning rate"})
    beta: float = field(default=0.1, metadata={"help": "KL weight (k3 estimator, frozen reference)"})
    clip_low: float = field(default=0.15, metadata={"help": "ratio clip below 1"})
    clip_high: float = field(default=0.2, metadata={"help": "ratio clip above 1"})
    gate: str = field(default="0.03,0.06", metadata={"help": "variance gate STD1,STD2, or none (plain GRPO)"})
    sample_sigma_min: float = field(default=0.2, metadata={"help": "lower clamp of the sampling std"})
    grad_clip: float = field(default=1.0, metadata={"help": "gradient-norm clip"})
    alarm_factor: float = field(default=5.0, metadata={
        "help": "collapse alarm when grad norm or KL exceeds this multiple of its running median"})
    seed: int = field(default=0, metadata={"help": "seed of sampling and episodes"})
    resume: bool = field(default=False, metadata={"help": "continue from OUT/last.pt"})

    def __post_init__(self) -> None:
        if self.method != "vggrpo":
            raise ValueError(f"PostTrainConfig.method: only 'vggrpo' so far, got {self.method!r}")
        for name in ("iterations", "episodes", "candidates", "horizon_steps", "batch_size"):
            if getattr(self, name) < 1:
                raise ValueError(f"PostTrainConfig.{name} must be >= 1, got {getattr(self, name)}")
        if self.candidates < 2:
            raise ValueError("PostTrainConfig.candidates must be >= 2 (a group needs a spread)")
        self.gate_values()  # validates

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


def gate_counts(groups: list[Group], gate: tuple[float, float] | None) -> tuple[int, int, int]:
    """(dropped, raw, normalised) groups under the gate."""
    if not groups:
        return 0, 0, 0
    stds = torch.stack([torch.as_tensor(g.rewards, dtype=torch.float32).std(unbiased=False) for g in groups])
    counts = torch.bincount(gate_branch(stds, gate), minlength=3)
    return int(counts[DROPPED]), int(counts[RAW]), int(counts[NORMALISED])


def _mean(stats: list[dict[str, float]], key: str) -> float:
    return float(np.mean([s[key] for s in stats])) if stats else math.nan


def run_episode(env: ScorpEnv, planner: Planner, generator: torch.Generator, config: PostTrainConfig,
                seed: int) -> tuple[list[Group], int]:
    """One closed-loop episode: the groups of its outer steps and the simulation steps it ran."""
    env.reset(seed=seed)
    groups, steps = [], 0
    while True:
        group, (_, _, terminated, truncated, info) = rollout_step(
            env, planner, generator, config.candidates, config.horizon_steps, config.sample_sigma_min)
        groups.append(group)
        steps += len(info["snapshots"])
        if terminated or truncated:
            return groups, steps


def train(config: PostTrainConfig, quiet: bool = False) -> list[dict[str, float]]:
    """Run post-training to ``config.iterations``; returns this call's log rows."""
    if not config.data:
        raise ValueError("scorp train: --data names no scenario")
    sources = [ScenarioSource.open(path) for path in config.data]  # a bad one fails here, before RUN is written
    out = Path(config.out)
    last = out / "last.pt"
    planner = Planner.from_checkpoint(config.init)
    reference = copy.deepcopy(planner).eval().requires_grad_(False)
    optimizer = torch.optim.AdamW(planner.model.parameters(), lr=config.lr, weight_decay=0.0)
    generator = torch.Generator().manual_seed(config.seed)
    start = 0
    if config.resume:
        state = load_checkpoint(last, expect=planner.config)
        planner.model.load_state_dict(state["model"])
        reference.model.load_state_dict(state["reference"])
        optimizer.load_state_dict(state["optimizer"])
        generator.set_state(state["rng"])
        start = int(state["iteration"])
    cfg = planner.config
    env_config = EnvConfig(sim=SimConfig(cav_selection="roles", max_cavs=cfg.num_agents,
                                         polyline_points=cfg.num_points, episode_seconds=config.episode_seconds),
                           scene=scene_config(cfg))
    gate, clip = config.gate_values(), (config.clip_low, config.clip_high)
    out.mkdir(parents=True, exist_ok=True)
    log_path = out / "log.csv"
    history: dict[str, list[float]] = {"grad_norm": [], "kl": []}
    if config.resume and log_path.is_file():
        with log_path.open() as f:
            for row in csv.DictReader(f):
                history["grad_norm"].append(float(row["grad_norm"]))
                history["kl"].append(float(row["kl"]))
    rows = []
    with log_path.open("a" if config.resume else "w", newline="") as f:
        writer = csv.DictWriter(f, COLUMNS)
        if not config.resume:
            writer.writeheader()
        for iteration in range(start, config.iterations):
            tick = time.perf_counter()
            groups, steps, failed = [], 0, 0
            for e in range(config.episodes):
                env = ScorpEnv(sources[(iteration * config.episodes + e) % len(sources)], env_config)
                try:
                    seed = config.seed * 100_003 + iteration * 97 + e
                    new, n = run_episode(env, planner, generator, config, seed)
                    groups += new
                    steps += n
                except SimulationError as err:
                    failed += 1
                    print(f"scorp train: episode skipped ({err})", file=sys.stderr)
                finally:
                    env.close()
            stats = update_epoch(planner, reference, groups, optimizer, generator, config.batch_size, config.beta,
                                 clip, gate, config.grad_clip)
            rewards = np.concatenate([g.rewards for g in groups]) if groups else np.zeros(0)
            dropped, raw, normalised = gate_counts(groups, gate)

            row = {"iteration": iteration + 1, "env_steps": steps,
                   "reward_mean": float(rewards.mean()) if rewards.size else math.nan,
                   "reward_std": float(rewards.std()) if rewards.size else math.nan,
                   "gate_dropped": dropped, "gate_raw": raw, "gate_normalised": normalised, "kl": _mean(stats, "kl"),
                   "grad_norm": max((s["grad_norm"] for s in stats), default=math.nan),
                   "clip_fraction": _mean(stats, "clip_fraction"), "policy_loss": _mean(stats, "loss"),
                   "failed_episodes": failed}
            alarms = [k for k in ("grad_norm", "kl") if history[k] and math.isfinite(row[k])
                      and row[k] > config.alarm_factor * statistics.median(history[k])]
            row["alarm"] = "+".join(alarms)
            if alarms:
                print(f"scorp train: collapse alarm at iteration {iteration + 1}: {row['alarm']} beyond "
                      f"{config.alarm_factor}x its running median", file=sys.stderr)
            for k in history:
                if math.isfinite(row[k]):
                    history[k].append(row[k])
            row["seconds"] = round(time.perf_counter() - tick, 2)
            writer.writerow(row)
            f.flush()
            rows.append(row)
            if not quiet:
                print(f"iteration {iteration + 1}/{config.iterations}: reward {row['reward_mean']:.4f}, "
                      f"dropped {dropped}/{len(groups)} groups, kl {row['kl']:.2e}", file=sys.stderr)
            save_checkpoint(last, {"config": cfg.to_dict(), "model": planner.model.state_dict(),
                                   "normalizer": planner.normalizer.to_dict(), "step": iteration + 1,
                                   "reference": reference.model.state_dict(), "optimizer": optimizer.state_dict(),
                                   "rng": generator.get_state(), "iteration": iteration + 1,
                                   "posttrain_config": dataclasses.asdict(config)})
    return rows


def _cmd_train(args: argparse.Namespace) -> int:
    config = config_from_args(PostTrainConfig, args)
    try:
        rows = train(config)
    except (CheckpointError, ValueError) as err:
        print(f"scorp train: error: {err}", file=sys.stderr)
        return 1
    print(f"post-trained {len(rows)} iterations -> {Path(config.out) / 'last.pt'}")
    return 0


def add_train_parser(sub: argparse._SubParsersAction, text: str) -> None:
    p = sub.add_parser("train", help=text,
                       description="Post-train a pre-trained planner online with VG-GRPO in the SUMO closed loop "
                                   "(rollouts scored by SUMO branches, the background reacting); writes last.pt and "
                                   "log.csv under --out; --resume continues exactly.")
    add_config_arguments(p, PostTrainConfig)
    p.set_defaults(func=_cmd_train)
