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

The bound asks every matmul to run at the large matmul's rate, which small shapes cannot: the "matmul floor"
is the sum, over the plan's matmuls (recorded with their shapes), of each one timed alone at its shape, hot
in cache, through the fastest kernel torch has for it (MKL, oneDNN; bmm for batched ones). floor/bound is
what this CPU's libraries lose to the shapes alone; measured/floor what the rest of the plan costs.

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
from collections import Counter

import torch
from torch.utils._python_dispatch import TorchDispatchMode
from torch.utils.flop_counter import FlopCounterMode, register_flop_formula

from scorp_sumo.planner import Planner, get_preset
from scorp_sumo.planner import model as planner_model
from scorp_sumo.scene import SceneContext
from scorp_sumo.train.pretrain import fit_normalizer, pretrain_loss
from scorp_sumo.train.synthetic import SyntheticSceneDataset


def matmul_rates(n: int = 2048, repeats: int = 5) -> dict[str, float]:
    """FLOP/s of an n x n float32 matmul through each CPU kernel library torch has: MKL (``a @ b``, torch's
    default) and oneDNN (`scorp_sumo.planner.model.Linear` takes oneDNN where the CPU has AVX-512,
    `USE_ONEDNN`). Between CPUs either may win, by up to ~2x; the bound takes the faster, which is what the
    hardware can do. Each the best of ``repeats`` calls, as the planner's timings are."""
    a, b, zero = torch.randn(n, n), torch.randn(n, n), torch.zeros(n)
    kernels = {"mkl": lambda: a @ b}
    if planner_model.ONEDNN_AVAILABLE:
        kernels["onednn"] = lambda: planner_model.onednn_linear(a, b, zero)
    return {name: 2 * n**3 / best_seconds(kernel, repeats) for name, kernel in kernels.items()}


def matmul_rate() -> tuple[float, str]:
    """The best rate of `matmul_rates` and, for the printout, all of them."""
    rates = matmul_rates()
    return max(rates.values()), ", ".join(f"{name} {rate / 1e9:.0f}" for name, rate in rates.items())


@register_flop_formula(torch.ops.mkldnn._linear_pointwise)
def onednn_linear_flops(x_shape, w_shape, *args, **kwargs) -> int:
    """The planner's oneDNN linear layers count as the matmul they are (the counter knows only aten's)."""
    return 2 * math.prod(x_shape) * w_shape[0]


def flops(fn) -> int:
    counter = FlopCounterMode(display=False)
    with counter:
        fn()
    return counter.get_total_flops()


class MatmulShapes(TorchDispatchMode):
    """Counts the matmuls that run under it by shape: shapes[(batch, m, k, n)] (batch 1 for a 2-D one)."""

    def __init__(self) -> None:
        super().__init__()
        self.shapes: Counter[tuple[int, int, int, int]] = Counter()

    def __torch_dispatch__(self, func, types, args=(), kwargs=None):
        aten = torch.ops.aten
        if func in (aten.mm.default, aten.addmm.default):
            a, b = args[-2:]
            self.shapes[(1, *a.shape, b.shape[1])] += 1
        elif func is aten.bmm.default:
            a, b = args
            self.shapes[(*a.shape, b.shape[2])] += 1
        elif func is torch.ops.mkldnn._linear_pointwise.default:
            x, weight = args[:2]
            self.shapes[(1, math.prod(x.shape[:-1]), x.shape[-1], weight.shape[0])] += 1
        return func(*args, **(kwargs or {}))


def best_seconds(fn, rounds: int, round_seconds: float = 0.0) -> float:
    """Best per-call time over ``rounds`` rounds of enough calls to fill ``round_seconds`` (one call by default),
    after a warm-up: on a shared machine the slower rounds carry the neighbours' load."""
    fn()
    calls = 1
    while round_seconds and timed_calls(fn, calls) < round_seconds:
        calls *= 2
    return min(timed_calls(fn, calls) for _ in range(rounds)) / calls


def timed_calls(fn, calls: int) -> float:
    start = time.perf_counter()
    for _ in range(calls):
        fn()
    return time.perf_counter() - start


def alone_seconds(batch: int, m: int, k: int, n: int) -> float:
    """One matmul of this shape, timed alone and hot in cache through the fastest of torch's CPU kernels."""
    if batch > 1:
        a, b = torch.randn(batch, m, k), torch.randn(batch, k, n)
        b_transposed = b.transpose(1, 2).contiguous().transpose(1, 2)
        kernels = [lambda: torch.bmm(a, b), lambda: torch.bmm(a, b_transposed)]
    else:
        a, weight, bias = torch.randn(m, k), torch.randn(n, k), torch.zeros(n)
        b = weight.t().contiguous()
        kernels = [lambda: torch.addmm(bias, a, weight.t()), lambda: torch.mm(a, b)]
        if planner_model.ONEDNN_AVAILABLE:
            kernels.append(lambda: planner_model.onednn_linear(a, weight, bias))
    return min(best_seconds(kernel, 3, 0.005) for kernel in kernels)


def matmul_floor(fn) -> tuple[float, int]:
    """(seconds, count) of the matmuls ``fn`` runs, each timed alone at its shape (`alone_seconds`)."""
    recorder = MatmulShapes()
    with recorder, torch.no_grad():
        fn()
    seconds = sum(count * alone_seconds(*shape) for shape, count in recorder.shapes.items())
    return seconds, sum(recorder.shapes.values())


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
    library = "oneDNN" if planner_model.USE_ONEDNN else "MKL"
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads, CPU capability "
          f"{torch.backends.cpu.get_cpu_capability()}: linear layers through {library} (model.USE_ONEDNN)")
    for name in args.presets:
        cfg = get_preset(name)
        planner = Planner(cfg).eval()
        ctx = full_scene(cfg)

        def plan(planner: Planner = planner, ctx=ctx) -> None:
            planner.plan(ctx, args.candidates, torch.Generator().manual_seed(0))
        work = flops(plan)
        rate, rates = matmul_rate()
        seconds = best_seconds(plan, args.repeats)
        floor, matmuls = matmul_floor(plan)
        rate_after, _ = matmul_rate()
        rate = max(rate, rate_after)  # the rate moves: the faster reading gives the stricter bound
        bound = work / rate
        print(f"{name}: plan B=1 G={args.candidates} A={cfg.num_agents} T_p={cfg.plan_steps} K={cfg.diffusion_steps}: "
              f"{seconds * 1e3:.0f} ms, {work / 1e9:.2f} GFLOP at {rate / 1e9:.1f} GFLOP/s ({rates}, then "
              f"{rate_after / 1e9:.0f}) -> matmul bound {bound * 1e3:.0f} ms, measured/bound {seconds / bound:.2f}")
        print(f"{name}: its {matmuls} matmuls each timed alone at its shape: floor {floor * 1e3:.0f} ms = "
              f"{floor / bound:.2f}x the bound; measured/floor {seconds / floor:.2f}")
        if args.compile:
            planner.compile_sampling()
            tick = time.perf_counter()
            plan()  # compiles
            first = time.perf_counter() - tick
            rate, _ = matmul_rate()
            seconds = best_seconds(plan, args.repeats)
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
    seconds = best_seconds(step, args.repeats)
    data_seconds = best_seconds(lambda: batches[1], args.repeats)
    print(f"small: pre-training step batch {args.train_batch}: {seconds * 1e3:.0f} ms "
          f"= {args.train_batch / seconds:.1f} samples/s (+ {data_seconds * 1e3:.0f} ms synthetic data), "
          f"{work / 1e9:.2f} GFLOP -> bound {work / rate * 1e3:.0f} ms, measured/bound {seconds * rate / work:.1f}")


if __name__ == "__main__":
    main()
