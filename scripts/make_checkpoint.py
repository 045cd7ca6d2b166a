"""Generate SUMO demonstrations on many networks, pre-train the `small` planner, write networks/checkpoints/small.pt.

    python scripts/make_checkpoint.py [--steps 6000] [--work runs/make_checkpoint] [--data-only]

Networks are built with SUMO's own tools (`scorp_sumo.train.networks`: netgenerate grids, spiders and
random networks, randomTrips.py demand with random departures and sigma > 0). Training windows come
from --train-networks of them plus the bundled `networks/sumo/*` scenarios; the held-out windows that
scripts/eval_pretrained.py scores come from --held-out-networks others, never seen in training (the
split, with each network's digest, is written to WORK/split.json and checked disjoint). The real WOMD
record in ../shared/womd/ is never used here. The checkpoint is a model-only export (config, weights,
normalizer, step; no optimizer state) that `Planner.from_checkpoint` loads with weights_only=True.
Everything is seeded: a rerun writes the same demonstrations and trains the same weights. --data-only
writes the networks, windows and split.json and stops, leaving the shipped checkpoint as it is: what
scripts/eval_pretrained.py and scripts/posttrain_experiment.py read, without the training run.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import torch

from converters.files import write_json
from scorp_sumo.planner.checkpoint import load_checkpoint, save_checkpoint
from scorp_sumo.train import TrainConfig, train
from scorp_sumo.train.generate import GenerateConfig, generate
from scorp_sumo.train.networks import build_scenario, network_split, split_networks

ROOT = Path(__file__).resolve().parents[1]
BUNDLED = sorted((ROOT / "networks/sumo").glob("*/*.sumocfg"))
CHECKPOINT = ROOT / "networks/checkpoints/small.pt"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=6000, help="optimiser steps (batch 16; ~0.25 s each on 2 cores)")
    parser.add_argument("--work", type=Path, default=ROOT / "runs/make_checkpoint", help="networks, demos, runs")
    parser.add_argument("--train-networks", type=int, default=24, help="generated training networks")
    parser.add_argument("--held-out-networks", type=int, default=6, help="generated held-out networks")
    parser.add_argument("--windows", type=int, default=600, help="training windows (9.1 s each)")
    parser.add_argument("--out", type=Path, default=CHECKPOINT, help="where the model-only checkpoint goes")
    parser.add_argument("--data-only", action="store_true", help="write the data and split.json, train nothing")
    args = parser.parse_args()
    torch.set_num_threads(2)
    t0 = time.perf_counter()
    train_specs, held_specs = split_networks(args.train_networks, args.held_out_networks)
    train_cfgs = [build_scenario(s, args.work / "networks") for s in train_specs] + BUNDLED
    held_cfgs = [build_scenario(s, args.work / "networks") for s in held_specs]
    split = network_split(train_cfgs, held_cfgs)
    train_names = generate(train_cfgs, args.work / "train",
                           GenerateConfig(windows=args.windows, windows_per_run=6, seed=0, workers=2))
    held_names = generate(held_cfgs, args.work / "held_out",
                          GenerateConfig(windows=10 * len(held_cfgs), windows_per_run=5, seed=1000, workers=2))
    split["train_bundles"], split["held_out_bundles"] = train_names, held_names
    write_json(args.work / "split.json", split)
    print(f"{len(train_cfgs)} training networks ({len(train_names)} windows), {len(held_cfgs)} held-out networks "
          f"({len(held_names)} windows) in {time.perf_counter() - t0:.0f} s -> {args.work / 'split.json'}")
    if args.data_only:
        return
    t0 = time.perf_counter()
    config = TrainConfig(preset="small", data=str(args.work / "train"), data_steps_every=10, steps=args.steps,
                         batch_size=16, lr=1e-3, out=str(args.work / "pretrain"), checkpoint_every=500,
                         normalizer_batches=40)
    result = train(config)
    print(f"trained {result.step} steps in {time.perf_counter() - t0:.0f} s; loss first 50 "
          f"{sum(result.losses[:50]) / 50:.3f}, last 50 {sum(result.losses[-50:]) / 50:.3f}")
    full = load_checkpoint(result.checkpoint)
    save_checkpoint(args.out, {"config": full["config"].to_dict(), "model": full["model"],
                               "normalizer": full["normalizer"], "step": full["step"],
                               "train_config": full["train_config"]})
    scale = json.dumps({k: v.tolist() for k, v in full["normalizer"].items()})
    print(f"{args.out}: {args.out.stat().st_size / 1e6:.2f} MB; control normalizer {scale}")


if __name__ == "__main__":
    main()
