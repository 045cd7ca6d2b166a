"""Planner latency and pre-training throughput on this machine, against a FLOP-count bound.

One planning step = encode the scene once + K denoising steps for G candidates × N_a agents. The
FLOPs of that same computation (torch.utils.flop_counter: matmuls only) divided by the measured
rate of a large float32 matmul give the time the matmul work alone would take; the ratio
measured / bound says how far from compute-bound the rest (attention glue, gathers, small ops) is.

    python scripts/bench_planner.py [--presets small paper] [--candidates 10] [--repeats 3]
"""

from __future__ import annotations

import argparse
import time

import torch
from torch.utils.flop_counter import FlopCounterMode

from scorp_sumo.planner import Planner, get_preset
from scorp_sumo.train.pretrain import fit_normalizer, pretrain_loss
from scorp_sumo.train.synthetic import SyntheticSceneDataset


def matmul_rate(n: int = 2048, repeats: int = 5) -> float:
    a, b = torch.randn(n, n), torch.randn(n, n)
    a @ b
    start = time.perf_counter()
    for _ in range(repeats):
        a @ b
    return 2 * n**3 * repeats / (time.perf_counter() - start)


def timed(fn, repeats: int) -> float:
    fn()  # warm-up
    start = time.perf_counter()
    for _ in range(repeats):
        fn()
    return (time.perf_counter() - start) / repeats


def flops(fn) -> int:
    counter = FlopCounterMode(display=False)
    with counter:
        fn()
    return counter.get_total_flops()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--presets", nargs="+", default=["small", "paper"])
    parser.add_argument("--candidates", type=int, default=10)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--train-batch", type=int, default=16)
    args = parser.parse_args()
    torch.manual_seed(0)
    rate = matmul_rate()
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads, matmul rate {rate / 1e9:.1f} GFLOP/s")
    for name in args.presets:
        cfg = get_preset(name)
        planner = Planner(cfg).eval()
        ctx = SyntheticSceneDataset(cfg, 1, 1)[0]

        def plan(planner: Planner = planner, ctx=ctx) -> None:
            planner.plan(ctx, args.candidates, torch.Generator().manual_seed(0))
        seconds = timed(plan, 1 if name == "paper" else args.repeats)
        work = flops(plan)
        bound = work / rate
        print(f"{name}: plan B=1 G={args.candidates} A={cfg.num_agents} T_p={cfg.plan_steps} K={cfg.diffusion_steps}: "
              f"{seconds * 1e3:.0f} ms, {work / 1e9:.2f} GFLOP -> matmul bound {bound * 1e3:.0f} ms, "
              f"measured/bound {seconds / bound:.1f}")
    cfg = get_preset("small")
    planner = Planner(cfg)
    batches = SyntheticSceneDataset(cfg, args.train_batch, args.repeats + 1)
    ctx = batches[0]
    planner.model.normalizer = fit_normalizer([ctx], cfg)
    optimizer = torch.optim.AdamW(planner.model.parameters(), lr=2e-4, weight_decay=0.01)
    generator = torch.Generator().manual_seed(0)

    def step() -> None:
        loss = pretrain_loss(planner.model, planner.model, planner.diffusion, ctx, generator)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()

    seconds = timed(step, args.repeats)
    data_seconds = timed(lambda: batches[1], args.repeats)
    work = flops(step)
    print(f"small: pre-training step batch {args.train_batch}: {seconds * 1e3:.0f} ms "
          f"= {args.train_batch / seconds:.1f} samples/s (+ {data_seconds * 1e3:.0f} ms synthetic data), "
          f"{work / 1e9:.2f} GFLOP -> bound {work / rate * 1e3:.0f} ms, measured/bound {seconds * rate / work:.1f}")


if __name__ == "__main__":
    main()
