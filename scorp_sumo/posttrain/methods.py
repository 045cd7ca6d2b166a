"""`scorp train --method ...` and `scorp collect`: every post-training method from one pre-trained checkpoint.

    vggrpo       online, in the closed loop (`scorp_sumo.posttrain.run.train`)
    sft          epochs of the pre-training loss on demonstrations (bundles; .sumocfg files first become
                 demonstrations with scorp generate, into OUT/demos)
    dpo          epochs over the best/worst pairs of a rollout dataset (`offline.dpo_epoch`)
    offline-rl   epochs of advantage-weighted regression over a rollout dataset (`offline.awr_epoch`)

The rollout dataset is collected once by the pre-trained planner (`collect`: the rollout phase of VG-GRPO,
candidates scored in SUMO branches), with --dataset FILE from `scorp collect` or into OUT/rollouts.pt first.
Every method writes OUT/last.pt (a planner checkpoint `scorp evaluate` scores; atomic, after each epoch or
iteration, resumable with --resume) and OUT/log.csv.
"""

from __future__ import annotations

import argparse
import copy
import csv
import dataclasses
import math
import sys
import time
from pathlib import Path

import numpy as np
import torch

from scorp_sumo.config import add_config_arguments, config_from_args
from scorp_sumo.evaluate.closed_loop import closed_loop_config
from scorp_sumo.planner import CheckpointError, Planner, load_checkpoint, save_checkpoint
from scorp_sumo.posttrain.offline import awr_epoch, dpo_epoch, load_rollouts, save_rollouts, sft_epoch
from scorp_sumo.posttrain.run import (
    PostTrainConfig,
    RolloutEpisode,
    episode_seed,
    open_pool,
    resumed_log,
    train,
    training_scenarios,
)
from scorp_sumo.sim.env import EnvConfig
from scorp_sumo.sim.workers import Job
from scorp_sumo.train.data import BundleDataset, scene_config

OFFLINE_COLUMNS = ("iteration", "method", "samples", "policy_loss", "grad_norm", "margin", "accuracy", "weight_max",
                   "seconds")


def collect(config: PostTrainConfig, path: str | Path) -> Path:
    """The rollout dataset of ``config.init`` on ``config.data``: ``collect_episodes`` closed-loop episodes (the
    scenarios in turn, seeded as VG-GRPO's first iteration) whose every outer step is a group of G candidates
    scored in SUMO branches; written to ``path``."""
    scenarios = training_scenarios(config)
    planner = Planner.from_checkpoint(config.init)
    cfg = planner.config
    sim = closed_loop_config(planner, config.episode_seconds)
    episode = RolloutEpisode({"config": cfg.to_dict(), "normalizer": planner.normalizer.to_dict(),
                              "model": planner.model.state_dict()},
                             EnvConfig(sim=sim, scene=scene_config(cfg), reward=config.reward_config()),
                             dataclasses.replace(config, reward="sumo"))
    jobs = [Job(scenarios[e % len(scenarios)], episode_seed(config.seed, 0, e), (("episode", e),))
            for e in range(config.collect_episodes)]
    results = []
    with open_pool(config, sim) as pool:
        for result in pool.run(episode, jobs):
            results.append(result)
            if not result.ok:
                print(f"scorp collect: episode skipped ({result.job.scenario}: {result.error})", file=sys.stderr)
    results.sort(key=lambda r: r.job.option("episode"))
    groups = [g for r in results if r.ok for g in r.value.groups]
    if not groups:
        raise RuntimeError(f"every collection episode failed; the first: {results[0].job.scenario}: "
                           f"{results[0].error}")
    save_rollouts(path, groups, planner, source=config.init)
    return Path(path)


def _demonstrations(config: PostTrainConfig, planner: Planner, out: Path) -> BundleDataset:
    """The SFT scenes: --data bundles as they are, --data .sumocfg files as generated demonstration windows."""
    from scorp_sumo.train.generate import GenerateConfig, generate

    scenarios = [Path(p) for p in training_scenarios(config)]
    bundles = [p for p in scenarios if p.suffix != ".sumocfg"]
    plain = [p for p in scenarios if p.suffix == ".sumocfg"]
    if plain:
        demos = out / "demos"
        if not demos.is_dir():
            tmp = out / "demos.tmp"
            generate(plain, tmp, GenerateConfig(windows=config.demo_windows, seed=config.seed), progress=False)
            tmp.rename(demos)
        bundles += sorted(p for p in demos.iterdir() if p.is_dir())
    data = BundleDataset(bundles, planner.config, steps_every=config.demo_steps_every, seed=config.seed)
    if not len(data):
        raise ValueError(f"scorp train --method sft: no demonstration scene in {', '.join(map(str, scenarios))}")
    return data


def train_offline(config: PostTrainConfig, quiet: bool = False) -> list[dict[str, float]]:
    """sft, dpo or offline-rl to ``config.iterations`` epochs; returns this call's log rows."""
    out = Path(config.out)
    last = out / "last.pt"
    planner = Planner.from_checkpoint(config.init)
    reference = copy.deepcopy(planner).eval().requires_grad_(False)
    optimizer = torch.optim.AdamW(planner.model.parameters(), lr=config.lr, weight_decay=0.0)
    generator = torch.Generator().manual_seed(config.seed)
    out.mkdir(parents=True, exist_ok=True)
    if config.method == "sft":
        demos = _demonstrations(config, planner, out)
        scenes = [demos[i] for i in range(len(demos))]
    else:
        dataset = Path(config.dataset) if config.dataset else out / "rollouts.pt"
        if not dataset.is_file() and not config.dataset:
            collect(config, dataset)
        samples = load_rollouts(dataset, planner)
    start = 0
    if config.resume:
        state = load_checkpoint(last, expect=planner.config)
        planner.model.load_state_dict(state["model"])
        optimizer.load_state_dict(state["optimizer"])
        generator.set_state(state["rng"])
        start = int(state["iteration"])
        if (out / "log.csv").is_file():
            resumed_log(out / "log.csv", start, OFFLINE_COLUMNS)
    rows = []
    with (out / "log.csv").open("a" if config.resume else "w", newline="") as f:
        writer = csv.DictWriter(f, OFFLINE_COLUMNS)
        if not config.resume:
            writer.writeheader()
        for epoch in range(start, config.iterations):
            tick = time.perf_counter()
            planner.train()
            if config.method == "sft":
                stats = sft_epoch(planner, scenes, optimizer, generator, config.batch_size, config.grad_clip)
            elif config.method == "dpo":
                stats = dpo_epoch(planner, reference, samples, optimizer, generator, config.batch_size,
                                  config.dpo_beta, config.dpo_transitions, config.grad_clip, config.likelihood)
            else:
                stats = awr_epoch(planner, samples, optimizer, generator, config.batch_size, config.awr_temperature,
                                  config.awr_max_weight, config.grad_clip)
            if not stats:
                raise ValueError(f"scorp train --method {config.method}: nothing to train on (a dataset whose every "
                                 "group has equal rewards gives DPO no pair)")
            row = {"iteration": epoch + 1, "method": config.method, "samples": sum(s["samples"] for s in stats),
                   "policy_loss": float(np.mean([s["loss"] for s in stats])),
                   "grad_norm": max(s["grad_norm"] for s in stats),
                   **{k: float(np.mean([s[k] for s in stats])) if k in stats[0] else math.nan
                      for k in ("margin", "accuracy", "weight_max")},
                   "seconds": round(time.perf_counter() - tick, 2)}
            writer.writerow(row)
            f.flush()
            rows.append(row)
            if not quiet:
                print(f"epoch {epoch + 1}/{config.iterations} ({config.method}): loss {row['policy_loss']:.4f} over "
                      f"{row['samples']} samples, {row['seconds']:.0f} s", file=sys.stderr)
            save_checkpoint(last, {"config": planner.config.to_dict(), "model": planner.model.state_dict(),
                                   "normalizer": planner.normalizer.to_dict(), "step": epoch + 1,
                                   "optimizer": optimizer.state_dict(), "rng": generator.get_state(),
                                   "iteration": epoch + 1, "posttrain_config": dataclasses.asdict(config)})
    planner.eval()
    return rows


def post_train(config: PostTrainConfig, quiet: bool = False) -> list[dict[str, float]]:
    """Run ``config.method``; returns this call's log rows."""
    return train(config, quiet) if config.method == "vggrpo" else train_offline(config, quiet)


def _cmd_train(args: argparse.Namespace) -> int:
    config = config_from_args(PostTrainConfig, args)
    try:
        rows = post_train(config)
    except (CheckpointError, ValueError, RuntimeError) as err:
        print(f"scorp train: error: {err}", file=sys.stderr)
        return 1
    unit = "iterations" if config.method == "vggrpo" else "epochs"
    resumed = f" (resumed: {config.iterations} in all)" if len(rows) < config.iterations else ""
    print(f"post-trained ({config.method}) {len(rows)} {unit}{resumed} -> {Path(config.out) / 'last.pt'}")
    return 0


def _cmd_collect(args: argparse.Namespace) -> int:
    config = config_from_args(PostTrainConfig, args)
    try:
        path = collect(config, args.file)
    except (CheckpointError, ValueError, RuntimeError) as err:
        print(f"scorp collect: error: {err}", file=sys.stderr)
        return 1
    print(f"collected {config.collect_episodes} episodes of {config.init} -> {path}")
    return 0


def add_train_parser(sub: argparse._SubParsersAction, text: str) -> None:
    p = sub.add_parser("train", help=text,
                       description="Post-train a pre-trained planner: online VG-GRPO in the SUMO closed loop "
                                   "(--method vggrpo), SFT on demonstrations, DPO or offline RL on a rollout dataset; "
                                   "writes last.pt and log.csv under --out; --resume continues exactly.")
    add_config_arguments(p, PostTrainConfig)
    p.set_defaults(func=_cmd_train)


def add_collect_parser(sub: argparse._SubParsersAction, text: str) -> None:
    p = sub.add_parser("collect", help=text,
                       description="Collect a rollout dataset for --method dpo / offline-rl: --collect-episodes "
                                   "closed-loop episodes of --init on --data, every candidate scored in SUMO.")
    p.add_argument("file", type=Path, help="the dataset file to write (.pt)")
    add_config_arguments(p, PostTrainConfig)
    p.set_defaults(func=_cmd_collect)
