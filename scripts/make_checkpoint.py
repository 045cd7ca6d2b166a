"""Generate SUMO demonstrations, pre-train the `small` planner on them, write networks/checkpoints/small.pt.

    python scripts/make_checkpoint.py [--steps 1500] [--work runs/make_checkpoint]

Training windows come from seeds 0.. of the bundled plain SUMO scenarios, the held-out windows that
scripts/eval_pretrained.py scores from seeds 1000.. (other runs, so other traffic). The checkpoint is
a model-only export (config, weights, normalizer, step; no optimizer state) that
`Planner.from_checkpoint` loads with weights_only=True.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import torch

from scorp_sumo.planner.checkpoint import load_checkpoint, save_checkpoint
from scorp_sumo.train import TrainConfig, train
from scorp_sumo.train.generate import GenerateConfig, generate

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = sorted((ROOT / "networks/sumo").glob("*/*.sumocfg"))
TRAIN = GenerateConfig(windows=180, windows_per_run=10, seed=0, workers=2)
HELD_OUT = GenerateConfig(windows=30, windows_per_run=5, seed=1000, workers=2)
CHECKPOINT = ROOT / "networks/checkpoints/small.pt"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=1500, help="optimiser steps (batch 16; ~0.2 s each on 2 cores)")
    parser.add_argument("--work", type=Path, default=ROOT / "runs/make_checkpoint", help="demos and training runs")
    args = parser.parse_args()
    torch.set_num_threads(2)
    t0 = time.perf_counter()
    train_names = generate(SCENARIOS, args.work / "train", TRAIN)
    held_names = generate(SCENARIOS, args.work / "held_out", HELD_OUT)
    print(f"{len(train_names)} training and {len(held_names)} held-out windows in {time.perf_counter() - t0:.0f} s")
    t0 = time.perf_counter()
    config = TrainConfig(preset="small", data=str(args.work / "train"), data_steps_every=10, steps=args.steps,
                         batch_size=16, lr=1e-3, out=str(args.work / "pretrain"), checkpoint_every=args.steps,
                         normalizer_batches=20)
    result = train(config)
    print(f"trained {result.step} steps in {time.perf_counter() - t0:.0f} s; loss first 50 "
          f"{sum(result.losses[:50]) / 50:.3f}, last 50 {sum(result.losses[-50:]) / 50:.3f}")
    full = load_checkpoint(result.checkpoint)
    save_checkpoint(CHECKPOINT, {"config": full["config"].to_dict(), "model": full["model"],
                                 "normalizer": full["normalizer"], "step": full["step"],
                                 "train_config": full["train_config"]})
    print(f"{CHECKPOINT.relative_to(ROOT)}: {CHECKPOINT.stat().st_size / 1e6:.2f} MB")


if __name__ == "__main__":
    main()
