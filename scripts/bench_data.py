"""WOMD TFRecord pipeline throughput against pre-training throughput, and what feeding a GPU takes.

Per preset, measured in one run on this machine: where a single process spends its time (decode and road
map per scenario, scene per sample; the fastest of 3 runs each), and samples/s of `WomdLoader` over
`WomdRecords` with 0, 1 and 2 DataLoader workers after its first batch (the time to that first batch, worker
start-up included, is printed apart; the file list is repeated so that one epoch covers the measurement), on
the bundled synthetic records (networks/womd/*.tfrecord) and on the real record when present; against the
samples/s of one pre-training step (forward + backward + AdamW step of `pretrain_loss`) at the same batch
size. Then, for a GPU trainer at --gpu-samples-per-s, the scenarios per hour it eats and the data workers
(at this machine's per-core speed) it needs.

    python scripts/bench_data.py [--presets small paper] [--batch-size 8] [--samples 64] [--steps-every 0]
                                 [--gpu-samples-per-s 1000]
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import torch
from torch.utils.flop_counter import FlopCounterMode

from converters.womd.decode import decode_scenario, scenario_files
from converters.womd.tfrecord import TFRecordFile
from scorp_sumo.planner import Planner, get_preset
from scorp_sumo.roadmap import RoadMap
from scorp_sumo.scene import SceneContext
from scorp_sumo.train.pretrain import fit_normalizer, pretrain_loss
from scorp_sumo.train.womd_data import WomdLoader, WomdRecords

ROOT = Path(__file__).resolve().parents[1]
SOURCES = {"synthetic": [ROOT / "networks" / "womd"],
           "real": [ROOT.parent / "shared" / "womd" / "motion_data_one_scenario.tfrecord"]}
# An assumption, not a measurement: the paper preset at ~127 TFLOP/s effective on an H100 (about an eighth of
# its bf16 dense peak; the FLOPs per sample are printed below). Pass the samples_per_s of a GPU run's log.csv.
GPU_SAMPLES_PER_S = 1000.0
WORKERS = (0, 1, 2)


def fastest(fn, repeats: int = 3) -> float:
    """The shortest of ``repeats`` timed calls (s): the machine may be shared."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def breakdown(records: WomdRecords) -> tuple[float, float, float, float]:
    """In this process: (decode s/scenario, road map s/scenario, scene s/sample, samples/scenario)."""
    decode = roadmap = scenes = 0.0
    scenarios = samples = 0
    for path in records.files:
        for index, data in enumerate(TFRecordFile(path)):
            scenario = decode_scenario(data, str(path), index)
            built = sum(1 for _ in records.scenes(scenario))
            decode += fastest(lambda data=data, index=index, path=path: decode_scenario(data, str(path), index))
            map_s = fastest(lambda s=scenario: RoadMap.from_scenario(s, width=records.config.points_per_polyline))
            roadmap += map_s
            scenes += fastest(lambda s=scenario: list(records.scenes(s))) - map_s  # that builds the road map too
            scenarios, samples = scenarios + 1, samples + built
    return decode / scenarios, roadmap / scenarios, scenes / max(samples, 1), samples / scenarios


def pipeline_rate(files: list[Path], cfg, batch: int, steps_every: int, samples: int, per_pass: int,
                  workers: int) -> tuple[float, float]:
    """(seconds to the first batch, samples/s of the next ``samples`` scenes) of a WomdLoader, in one epoch
    (the files repeated)."""
    repeat = math.ceil((samples + batch * (workers + 3)) / max(per_pass, 1)) + 1
    records = WomdRecords(files * repeat, cfg, batch, steps_every=steps_every, shuffle_buffer=batch)
    start = time.perf_counter()
    batches = iter(WomdLoader(records, workers))
    next(batches)
    first = time.perf_counter()
    got = 0
    while got < samples:
        got += next(batches).agent_valid.shape[0]
    return first - start, got / (time.perf_counter() - first)


def train_rate(cfg, ctx: SceneContext, repeats: int) -> tuple[float, float]:
    """(samples/s of a pre-training step on ``ctx``, FLOPs per sample)."""
    planner = Planner(cfg)
    planner.model.normalizer = fit_normalizer([ctx], cfg)
    optimizer = torch.optim.AdamW(planner.model.parameters(), lr=2e-4, weight_decay=0.01)
    generator = torch.Generator().manual_seed(0)

    def step(batch: SceneContext) -> None:
        loss = pretrain_loss(planner.model, planner.model, planner.diffusion, batch, generator)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()

    step(ctx)  # warm-up
    start = time.perf_counter()
    for _ in range(repeats):
        step(ctx)
    seconds = (time.perf_counter() - start) / repeats
    counter = FlopCounterMode(display=False)
    with counter:
        step(ctx.index(slice(0, 1)))
    return ctx.agent_valid.shape[0] / seconds, counter.get_total_flops()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--presets", nargs="+", default=["small", "paper"])
    parser.add_argument("--batch-size", type=int, default=8, help="scenes per batch, pipeline and training")
    parser.add_argument("--samples", type=int, default=64, help="scenes per pipeline measurement")
    parser.add_argument("--steps-every", type=int, default=0, help="as scorp pretrain --data-steps-every")
    parser.add_argument("--repeats", type=int, default=1, help="timed training steps (small: 3x as many)")
    parser.add_argument("--gpu-samples-per-s", type=float, default=GPU_SAMPLES_PER_S,
                        help=f"training rate of one GPU to feed (default {GPU_SAMPLES_PER_S:.0f}: an assumption)")
    args = parser.parse_args()
    sources = {name: scenario_files(paths) for name, paths in SOURCES.items() if all(p.exists() for p in paths)}
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads; batch {args.batch_size}, "
          f"steps_every {args.steps_every}, {args.samples} scenes per pipeline figure")
    rates: dict[tuple[str, str], tuple[float, list[float]]] = {}  # (preset, source) -> (samples/scenario, rates)
    for name in args.presets:
        cfg = get_preset(name)
        batch = None
        for source, files in sources.items():
            records = WomdRecords(files, cfg, args.batch_size, steps_every=args.steps_every)
            decode, roadmap, scene, per_scenario = breakdown(records)
            per_pass = round(per_scenario * sum(len(TFRecordFile(f)) for f in files))
            measured = [pipeline_rate(files, cfg, args.batch_size, args.steps_every, args.samples, per_pass, w)
                        for w in WORKERS]
            figures = [rate for _, rate in measured]
            rates[name, source] = per_scenario, figures
            alone = 1 / ((decode + roadmap) / per_scenario + scene)
            print(f"{name} / {source} ({len(files)} file{'s' * (len(files) != 1)}, {per_scenario:.1f} samples per "
                  f"scenario): decode {decode * 1e3:.1f} ms + road map {roadmap * 1e3:.1f} ms per scenario, scene "
                  f"{scene * 1e3:.1f} ms per sample -> {alone:.1f} samples/s in one process")
            print(f"{name} / {source} pipeline: " + ", ".join(
                f"{w} workers {rate:.1f} samples/s (first batch {wait:.2f} s)"
                for w, (wait, rate) in zip(WORKERS, measured, strict=True)))
            if batch is None or source == "real":
                batch = next(iter(WomdLoader(records)))
        repeats = args.repeats * (3 if name == "small" else 1)
        train, flops = train_rate(cfg, batch, repeats)
        print(f"{name}: training step (batch {args.batch_size}, this CPU) {train:.1f} samples/s, "
              f"{flops / 1e9:.2f} GFLOP per sample; pipeline / training: " + "; ".join(
                  f"{source} " + ", ".join(f"{w}w {r / train:.1f}x" for w, r in zip(WORKERS, figures, strict=True))
                  for (preset, source), (_, figures) in rates.items() if preset == name))
        gpu = args.gpu_samples_per_s
        print(f"{name}: one GPU at {gpu:.0f} samples/s ({gpu * flops / 1e12:.1f} TFLOP/s effective) eats "
              + "; ".join(f"{source} {gpu * 3600 / per_scenario:,.0f} scenarios/h and needs "
                          f"{gpu / figures[1]:.0f} data workers (1-worker rate)"
                          for (preset, source), (per_scenario, figures) in rates.items() if preset == name))


if __name__ == "__main__":
    main()
