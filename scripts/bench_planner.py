"""Planner latency and pre-training throughput on this machine, against a FLOP-count bound.

One planning step = encode the scene once + K denoising steps for G candidates × N_a agents. The
FLOPs of that same computation (torch.utils.flop_counter: matmuls only; the model computes no
redundant work, see `scorp_sumo.planner.model.RelativeAttention`) divided by the measured rate of a
large float32 matmul (the faster of torch's two CPU kernel libraries, `matmul_rates`) give the time the
matmul work alone would take; the ratio measured / bound
says how far from compute-bound the rest (attention glue, gathers, small ops) is. Every figure is
printed with 1 and with 2 threads. Then the post-training likelihood call: peak memory (resident set
growth in a fresh process, planning's own peak left out) of log-likelihood + backward for a mini-batch of
B = 16 sampled (candidate, denoising step) pairs of the paper preset, against all G × K transitions.

With --compile, each preset is timed again through `Planner.compile_sampling` (torch.compile of the
sampling denoiser; its first, compiling call is left out of the timing) against the same bound.

    python scripts/bench_planner.py [--presets small paper] [--candidates 10] [--repeats 3] [--threads 1 2] [--compile]
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
import time

import torch
from torch.utils.flop_counter import FlopCounterMode, register_flop_formula

from scorp_sumo.planner import Planner, get_preset
from scorp_sumo.scene import SceneContext
from scorp_sumo.train.pretrain import fit_normalizer, pretrain_loss
from scorp_sumo.train.synthetic import SyntheticSceneDataset


def matmul_rates(n: int = 2048, repeats: int = 5) -> dict[str, float]:
    """FLOP/s of an n x n float32 matmul through each CPU kernel library torch has: MKL (``a @ b``, torch's
    default) and oneDNN (the planner's linear layers, `scorp_sumo.planner.model.Linear`). On AMD CPUs they
    differ ~2x; the bound takes the faster, which is what the hardware can do."""
    a, b, zero = torch.randn(n, n), torch.randn(n, n), torch.zeros(n)
    kernels = {"mkl": lambda: a @ b}
    if torch.backends.mkldnn.is_available():
        kernels["onednn"] = lambda: torch.ops.mkldnn._linear_pointwise(a, b, zero, "none", [], "")
    rates = {}
    for name, kernel in kernels.items():
        kernel()
        start = time.perf_counter()
        for _ in range(repeats):
            kernel()
        rates[name] = 2 * n**3 * repeats / (time.perf_counter() - start)
    return rates


def matmul_rate() -> tuple[float, str]:
    """The best rate of `matmul_rates` and, for the printout, all of them."""
    rates = matmul_rates()
    return max(rates.values()), ", ".join(f"{name} {rate / 1e9:.0f}" for name, rate in rates.items())


def timed(fn, repeats: int) -> float:
    fn()  # warm-up
    start = time.perf_counter()
    for _ in range(repeats):
        fn()
    return (time.perf_counter() - start) / repeats


@register_flop_formula(torch.ops.mkldnn._linear_pointwise)
def onednn_linear_flops(x_shape, w_shape, *args, **kwargs) -> int:
    """The planner's oneDNN linear layers count as the matmul they are (the counter knows only aten's)."""
    return 2 * math.prod(x_shape) * w_shape[0]


def flops(fn) -> int:
    counter = FlopCounterMode(display=False)
    with counter:
        fn()
    return counter.get_total_flops()


def full_scene(cfg) -> SceneContext:
    """The first synthetic scene whose N_a agent slots are all valid: the planner skips padding, so the
    figures at "A = N_a" need a scene without any."""
    for seed in range(10_000):
        ctx = SyntheticSceneDataset(cfg, 1, 1, seed=seed)[0]
        if bool(ctx.agent_valid.all()):
            return ctx
    raise RuntimeError(f"no synthetic scene with {cfg.num_agents} valid agents")


def likelihood_memory(candidates: int, pairs: int, mode: str) -> float:
    """Resident-set growth (MB) of one log-likelihood + backward of the paper preset: ``mode`` "pairs" (a
    mini-batch of sampled pairs) or "full" (all G x K transitions). Run in a fresh process (see main)."""
    cfg = get_preset("paper")
    planner = Planner(cfg)
    ctx = full_scene(cfg)
    out = planner.plan(ctx, candidates, torch.Generator().manual_seed(0), return_chain=True)
    agents = ctx.agent_valid & ctx.agent_controlled
    g = torch.Generator().manual_seed(1)
    candidate = torch.randint(0, candidates, (1, pairs), generator=g)
    position = torch.randint(0, cfg.diffusion_steps, (1, pairs), generator=g)
    with open("/proc/self/clear_refs", "w") as f:  # the peak so far (planning's) must not count: reset it
        f.write("5")
    start = resident_mb("VmRSS")
    if mode == "pairs":
        planner.transition_log_prob(ctx, out.chain, candidate, position, agents).sum().backward()
    else:
        planner.chain_log_prob(ctx, out.chain).sum().backward()
    return resident_mb("VmHWM") - start


def resident_mb(field: str) -> float:
    """VmRSS (now) or VmHWM (peak since the last reset) of this process, MB."""
    with open("/proc/self/status") as f:
        line = next(line for line in f if line.startswith(field + ":"))
    return int(line.split()[1]) / 1024


def memory_report(candidates: int, pairs: int) -> None:
    def probe(mode: str) -> float:
        cmd = [sys.executable, __file__, "--memory-probe", mode, "--candidates", str(candidates), "--pairs", str(pairs)]
        return float(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.split()[-1])

    mini, full = probe("pairs"), probe("full")
    print(f"paper: log-likelihood + backward of {pairs} sampled (candidate, step) pairs: peak +{mini:.0f} MB; of all "
          f"{candidates} x {get_preset('paper').diffusion_steps} transitions: peak +{full:.0f} MB "
          f"({full / max(mini, 1.0):.1f}x)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--presets", nargs="+", default=["small", "paper"])
    parser.add_argument("--candidates", type=int, default=10)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--train-batch", type=int, default=16)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--pairs", type=int, default=16, help="sampled pairs of the likelihood mini-batch")
    parser.add_argument("--compile", action="store_true",
                        help="also time each preset through Planner.compile_sampling")
    parser.add_argument("--memory-probe", choices=["pairs", "full"], help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.memory_probe:  # the child of memory_report
        print(f"{likelihood_memory(args.candidates, args.pairs, args.memory_probe):.1f}")
        return
    for threads in args.threads:
        torch.set_num_threads(threads)
        run(args)
    memory_report(args.candidates, args.pairs)


def run(args: argparse.Namespace) -> None:
    """Every bound uses the matmul rate measured just before its timing: on a shared machine the rate moves
    by tens of percent within minutes."""
    torch.manual_seed(0)
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads")
    for name in args.presets:
        cfg = get_preset(name)
        planner = Planner(cfg).eval()
        ctx = full_scene(cfg)

        def plan(planner: Planner = planner, ctx=ctx) -> None:
            planner.plan(ctx, args.candidates, torch.Generator().manual_seed(0))
        repeats = 1 if name == "paper" else args.repeats
        work = flops(plan)
        rate, rates = matmul_rate()
        seconds = timed(plan, repeats)
        bound = work / rate
        print(f"{name}: plan B=1 G={args.candidates} A={cfg.num_agents} T_p={cfg.plan_steps} K={cfg.diffusion_steps}: "
              f"{seconds * 1e3:.0f} ms, {work / 1e9:.2f} GFLOP at {rate / 1e9:.1f} GFLOP/s ({rates}) -> matmul "
              f"bound {bound * 1e3:.0f} ms, measured/bound {seconds / bound:.2f}")
        if args.compile:
            planner.compile_sampling()
            tick = time.perf_counter()
            plan()  # compiles
            first = time.perf_counter() - tick
            rate, _ = matmul_rate()
            seconds = timed(plan, repeats)
            print(f"{name}: compiled (first call {first:.0f} s): {seconds * 1e3:.0f} ms, at {rate / 1e9:.1f} "
                  f"GFLOP/s measured/bound {seconds * rate / work:.2f}")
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

    work = flops(step)
    rate, _ = matmul_rate()
    seconds = timed(step, args.repeats)
    data_seconds = timed(lambda: batches[1], args.repeats)
    print(f"small: pre-training step batch {args.train_batch}: {seconds * 1e3:.0f} ms "
          f"= {args.train_batch / seconds:.1f} samples/s (+ {data_seconds * 1e3:.0f} ms synthetic data), "
          f"{work / 1e9:.2f} GFLOP -> bound {work / rate * 1e3:.0f} ms, measured/bound {seconds * rate / work:.1f}")


if __name__ == "__main__":
    main()
