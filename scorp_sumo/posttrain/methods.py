"""`scorp train --method ...` and `scorp collect`: every post-training method from one pre-trained checkpoint.

    vggrpo       online, in the closed loop (`scorp_sumo.posttrain.run.train`)
    sft          epochs of the pre-training loss on demonstrations (bundles; .sumocfg files first become
                 demonstrations with scorp generate, into OUT/demos)
    dpo          epochs over the best/worst pairs of a rollout dataset (`offline.dpo_epoch`)
    offline-rl   epochs of advantage-weighted regression over a rollout dataset (`offline.awr_epoch`)

The rollout dataset is collected once by the pre-trained planner (`collect`: the rollout phase of VG-GRPO,
candidates scored in SUMO branches), with --dataset FILE from `scorp collect` or into OUT/rollouts.pt first.
Every method writes OUT/config.json first (OUT is a new or empty folder, or one scorp train wrote: any other is
refused), then OUT/last.pt (a planner checkpoint `scorp evaluate` scores; atomic, after each epoch or iteration,
resumable with --resume) and OUT/log.csv (whole, atomically, with each row).
"""

from __future__ import annotations

import argparse
import copy
import dataclasses
import math
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from converters.files import check_folder, claim_folder, write_folder
from scorp_sumo.config import add_config_arguments, config_from_args
from scorp_sumo.evaluate.closed_loop import closed_loop_config
from scorp_sumo.planner import CheckpointError, Planner, load_checkpoint, save_checkpoint
from scorp_sumo.posttrain.offline import awr_epoch, dpo_epoch, load_rollouts, save_rollouts, sft_epoch
from scorp_sumo.posttrain.run import (
    TOOL,
    PostTrainConfig,
    RolloutEpisode,
    claim_run,
    episode_seed,
    open_pool,
    resumed_log,
    train,
    training_scenarios,
    write_log,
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
    path = Path(path)
    scenarios = training_scenarios(config)
    planner = Planner.from_checkpoint(config.init)
    if not path.parent.is_dir():  # made before the episodes run; a file where a folder must be: one line
        claim_folder(path.parent, "scorp collect")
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
    return path


def _demonstrations(config: PostTrainConfig, planner: Planner, out: Path, scenarios: list[Path]) -> BundleDataset:
    """The SFT scenes: --data bundles as they are, --data .sumocfg files as demonstration windows generated into
    OUT/demos (whole or not at all: reused when there)."""
    from scorp_sumo.train.generate import GenerateConfig, generate

    bundles = [p for p in scenarios if p.suffix != ".sumocfg"]
    plain = [p for p in scenarios if p.suffix == ".sumocfg"]
    if plain:
        demos = out / "demos"
        if not demos.is_dir():
            write_folder(demos, lambda tmp: generate(plain, tmp, GenerateConfig(windows=config.demo_windows,
                                                                                seed=config.seed), progress=False))
        bundles += sorted(p for p in demos.iterdir() if p.is_dir())
    data = BundleDataset(bundles, planner.config, steps_every=config.demo_steps_every, seed=config.seed)
    if not len(data):
        raise ValueError(f"scorp train --method sft: no demonstration scene in {', '.join(map(str, scenarios))}")
    return data


def train_offline(config: PostTrainConfig, quiet: bool = False) -> list[dict[str, float]]:
    """sft, dpo or offline-rl to ``config.iterations`` epochs; returns this call's log rows."""
    check_folder(config.out, TOOL)  # before anything is loaded: a refused --out costs nothing
    last = Path(config.out) / "last.pt"
    planner = Planner.from_checkpoint(config.init)
    reference = copy.deepcopy(planner).eval().requires_grad_(False)
    optimizer = torch.optim.AdamW(planner.model.parameters(), lr=config.lr, weight_decay=0.0)
    generator = torch.Generator().manual_seed(config.seed)
    start = 0
    if config.resume:
        state = load_checkpoint(last, expect=planner.config)
        planner.model.load_state_dict(state["model"])
        optimizer.load_state_dict(state["optimizer"])
        generator.set_state(state["rng"])
        start = int(state["iteration"])
    # Every input is checked before RUN is claimed: a bad one leaves nothing behind.
    collected = Path(config.out) / "rollouts.pt"  # the rollout dataset collected here where --dataset names none
    needs_data = config.method == "sft" or not (config.dataset or collected.is_file())
    scenarios = [Path(p) for p in training_scenarios(config)] if needs_data else []
    samples = load_rollouts(config.dataset, planner) if config.method != "sft" and config.dataset else None
    out = claim_run(config)
    if config.method == "sft":
        demos = _demonstrations(config, planner, out, scenarios)
        scenes = [demos[i] for i in range(len(demos))]
    elif samples is None:
        if not collected.is_file():
            collect(config, collected)
        samples = load_rollouts(collected, planner)
    log_path = out / "log.csv"
    logged: list[dict[str, Any]] = resumed_log(log_path, start, OFFLINE_COLUMNS) if config.resume else []
    rows = []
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
        logged.append(row)
        write_log(log_path, logged, OFFLINE_COLUMNS)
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
