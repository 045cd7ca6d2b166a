"""Imitation pre-training of the planner (the paper's Algorithm 1) and the `scorp pretrain` command.

Per batch: expert controls from the logged future by the inverse dynamics f⁻¹, normalised; noise
at a random step k; the denoiser predicts the clean chunk conditioned on the encoded scene; the
prediction is rolled out through f from each agent's current state and compared with the expert
trajectory (x, y, heading in each agent's frame) by a masked Smooth-L1 loss.

The data is anything that yields SceneContext batches with targets. A map-style dataset
(``__getitem__`` + ``__len__``) is indexed by the global step, which makes resume exact; a plain
iterable is re-iterated when exhausted and fast-forwarded on resume.

Under torchrun (DDP, WORLD_SIZE processes) each item of the data is the *global* batch of a step
(batch_size × world scenes) and every process trains on its own contiguous slice of it; diffusion
steps and noise are drawn for the whole global batch from one generator in the same state on every
process, and the loss is normalised by the global count of valid elements. W processes of batch b
therefore take the same steps as one process of batch W·b (up to float summation order).
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import itertools
import math
import os
import sys
import time
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import torch
from torch import nn

from converters.files import MARKER, check_folder, claim_folder, write_json
from scorp_sumo.config import add_config_arguments, config_from_args
from scorp_sumo.dynamics import ACCEL_LIMITS, MAX_YAW_RATE, ControlNormalizer, inverse, rollout, to_frame, wrap_angle
from scorp_sumo.planner.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from scorp_sumo.planner.diffusion import Diffusion
from scorp_sumo.planner.model import PlannerModel
from scorp_sumo.planner.presets import PRESETS, PlannerConfig, get_preset
from scorp_sumo.scene import SceneContext
from scorp_sumo.train.data import BatchedBundles, BundleDataset, bundle_folders
from scorp_sumo.train.synthetic import SyntheticSceneDataset

# The paper's warm-up / decay period (steps) and decay factor; the small preset trains for far fewer steps.
SCHEDULE_PERIOD = {"paper": 3000, "small": 100}
SCHEDULE_DECAY = {"paper": 0.02, "small": 0.98}
TOOL = "scorp pretrain"  # the name in RUN/config.json: only scorp pretrain writes (or resumes) there


@dataclass(frozen=True)
class TrainConfig:
    preset: str = field(default="small", metadata={"help": f"planner preset ({', '.join(PRESETS)})"})
    adaln: bool = field(default=True, metadata={"help": "AdaLN-Zero conditioning (--no-adaln: the ablation)"})
    steps: int = field(default=2000, metadata={"help": "optimiser steps in total (a resumed run continues to it)"})
    batch_size: int = field(default=16, metadata={
        "help": "scenes per step and process (under torchrun a step trains on batch_size × world scenes)"})
    lr: float = field(default=2e-4, metadata={"help": "peak AdamW learning rate"})
    weight_decay: float = field(default=0.01, metadata={"help": "AdamW weight decay"})
    warmup_steps: int | None = field(default=None, metadata={"help": "linear warm-up (default: 3000, small 100)"})
    decay_every: int | None = field(default=None, metadata={"help": "decay period after warm-up (default: as warm-up)"})
    lr_decay: float | None = field(default=None, metadata={
        "help": "learning-rate factor applied every decay period (default: the paper's 0.02 for the paper "
                "preset; 0.98 for small, whose short CPU runs would stall at 2 % of the rate)"})
    grad_clip: float = field(default=1.0, metadata={"help": "gradient-norm clip"})
    seed: int = field(default=0, metadata={"help": "seed of weights, noise and synthetic data"})
    out: str = field(default="runs/pretrain", metadata={
        "help": "folder for config.json, last.pt, log.csv (and TensorBoard): a new or empty one, or one scorp "
                "pretrain wrote"})
    resume: str | None = field(default=None, metadata={"help": "checkpoint to resume from"})
    checkpoint_every: int = field(default=500, metadata={"help": "steps between checkpoints"})
    log_every: int = field(default=10, metadata={"help": "steps between log rows"})
    device: str = field(default="auto", metadata={"help": "cpu, cuda, cuda:N or auto"})
    synthetic_batches: int = field(default=10_000, metadata={
        "help": "(global) batches in the synthetic dataset (with --data: batches per pass of the batch sequence)"})
    normalizer_batches: int = field(default=20, metadata={
        "help": "(global) batches used to fit the control normalizer"})
    data: str = field(default="", metadata={
        "help": "folder of scenario bundles to imitate (scorp convert / scorp generate), or WOMD TFRecord shards "
                "read as they are (a file, a folder of them or a glob pattern); empty: synthetic scenes"})
    data_steps_every: int = field(default=0, metadata={
        "help": "with --data: also sample every n-th log step after the current one (0: the current step only)"})
    data_workers: int = field(default=0, metadata={
        "help": "DataLoader worker processes for TFRecord data (0: decode in the training process)"})
    data_shuffle_buffer: int = field(default=256, metadata={
        "help": "scenes in the shuffle buffer of each TFRecord data worker"})
    data_skip_invalid: bool = field(default=False, metadata={
        "help": "skip bad TFRecord records (with a warning) instead of stopping at the first"})

    def __post_init__(self) -> None:
        if self.preset not in PRESETS:
            raise ValueError(f"unknown preset {self.preset!r}; choose from {', '.join(PRESETS)}")
        for name in ("data_steps_every", "data_workers"):
            if getattr(self, name) < 0:
                raise ValueError(f"TrainConfig.{name} must be >= 0, got {getattr(self, name)}")
        for name in ("steps", "batch_size", "checkpoint_every", "log_every", "synthetic_batches",
                     "normalizer_batches", "data_shuffle_buffer"):
            if getattr(self, name) < 1:
                raise ValueError(f"TrainConfig.{name} must be >= 1, got {getattr(self, name)}")
        for name in ("warmup_steps", "decay_every"):
            value = getattr(self, name)
            if value is not None and value < 1:
                raise ValueError(f"TrainConfig.{name} must be >= 1, got {value}")
        if self.lr <= 0 or self.weight_decay < 0 or self.grad_clip <= 0 or not 0 < self.decay() <= 1:
            raise ValueError("TrainConfig: need lr > 0, weight_decay >= 0, grad_clip > 0, 0 < lr_decay <= 1")

    def planner_config(self) -> PlannerConfig:
        return get_preset(self.preset, adaln=self.adaln)

    def decay(self) -> float:
        return self.lr_decay if self.lr_decay is not None else SCHEDULE_DECAY.get(self.preset, 0.02)

    def schedule(self) -> tuple[int, int]:
        period = SCHEDULE_PERIOD.get(self.preset, 3000)
        warmup = self.warmup_steps if self.warmup_steps is not None else period
        return warmup, self.decay_every if self.decay_every is not None else warmup


class TrainingError(Exception):
    """Training cannot go on (non-finite loss); the message names the step."""


@dataclass
class TrainResult:
    losses: list[float]  # one per step run by this call
    checkpoint: Path
    step: int


def lr_factor(step: int, warmup: int, decay_every: int, decay: float) -> float:
    """Linear warm-up over ``warmup`` steps, then ×decay every ``decay_every`` steps."""
    if step < warmup:
        return (step + 1) / warmup
    return decay ** ((step - warmup) // decay_every)


def expert_controls(ctx: SceneContext, steps: int, dt: float) -> tuple[torch.Tensor, torch.Tensor]:
    """Controls (B, A, T, 2) and validity (B, A, T) that follow the expert's first ``steps`` states within
    the physical limits of `scorp_sumo.dynamics`."""
    if ctx.target_pose is None or ctx.target_speed is None or ctx.target_valid is None:
        raise ValueError("pre-training needs SceneContext targets (target_pose/target_speed/target_valid)")
    if ctx.target_pose.shape[2] < steps:
        raise ValueError(f"targets cover {ctx.target_pose.shape[2]} steps, the planner plans {steps}")
    future = torch.cat([ctx.target_pose[:, :, :steps], ctx.target_speed[:, :, :steps, None]], dim=-1)
    states = torch.cat([ctx.state[:, :, None], future], dim=2)  # (B, A, T+1, 4)
    valid = torch.cat([ctx.agent_valid[..., None], ctx.target_valid[:, :, :steps]], dim=2)  # (B, A, T+1)
    return inverse(states, valid, dt, accel_limits=ACCEL_LIMITS, max_yaw_rate=MAX_YAW_RATE)


def pretrain_terms(model: nn.Module, core: PlannerModel, diffusion: Diffusion, ctx: SceneContext,
                   generator: torch.Generator, rank: int = 0, world: int = 1) -> tuple[torch.Tensor, torch.Tensor]:
    """Algorithm 1 on one batch: the summed masked loss and the count of valid (agent, step) elements."""
    total, count = pretrain_rows(model, core, diffusion, ctx, generator, rank, world)
    return total.sum(), count.sum()


def pretrain_rows(model: nn.Module, core: PlannerModel, diffusion: Diffusion, ctx: SceneContext,
                  generator: torch.Generator, rank: int = 0, world: int = 1) -> tuple[torch.Tensor, torch.Tensor]:
    """Algorithm 1 on one batch, per scene: the summed masked loss (B,) and the count of valid (agent, step)
    elements (B,) of each (weighted regressions weigh them: `scorp_sumo.posttrain.offline`).

    ``model`` is ``core`` or its DDP wrapper. ``ctx`` is slice ``rank`` of ``world`` equal slices of a
    global batch: the diffusion steps and noise are drawn for the whole global batch (``world`` × B
    scenes) and this slice's rows taken, so that a scene's noise does not depend on the world size.
    """
    cfg = core.cfg
    t = cfg.plan_steps
    controls, control_valid = expert_controls(ctx, t, cfg.dt)  # (B, A, T, 2), (B, A, T)
    clean = torch.where(control_valid[..., None], core.normalizer.normalize(controls), 0.0)
    b = clean.shape[0]
    device = clean.device
    rows = slice(rank * b, (rank + 1) * b)
    step = torch.randint(1, cfg.diffusion_steps + 1, (b * world, 1), generator=generator, device=device)[rows]
    noise = torch.randn((b * world, *clean[:, None].shape[1:]), generator=generator, device=device)[rows]
    noisy = diffusion.q_sample(clean[:, None], step, noise)  # (B, 1, A, T, 2)
    predicted = model(ctx, noisy, step)[:, 0].float()  # (B, A, T, 2)
    start = torch.zeros(ctx.agent_speed.shape + (4,), device=device)
    start[..., 3] = ctx.agent_speed
    states = rollout(start, core.normalizer.denormalize(predicted), cfg.dt)  # (B, A, T, 4) agent frame
    target = to_frame(ctx.target_pose[:, :, :t], ctx.agent_pose[:, :, None])  # (B, A, T, 3)
    error = torch.cat([states[..., :2] - target[..., :2], wrap_angle(states[..., 2:3] - target[..., 2:3])], -1)
    loss = nn.functional.smooth_l1_loss(error, torch.zeros_like(error), reduction="none").sum(-1)  # (B, A, T)
    mask = (ctx.target_valid[:, :, :t] & ctx.agent_valid[..., None]).float()
    return (loss * mask).sum((1, 2)), mask.sum((1, 2))  # (B,), (B,)


def pretrain_loss(model: nn.Module, core: PlannerModel, diffusion: Diffusion, ctx: SceneContext,
                  generator: torch.Generator) -> torch.Tensor:
    """Algorithm 1 on one batch in one process: the masked mean loss."""
    total, count = pretrain_terms(model, core, diffusion, ctx, generator)
    return total / count.clamp_min(1.0)


def fit_normalizer(batches: Iterable[SceneContext], cfg: PlannerConfig) -> ControlNormalizer:
    controls, valid = zip(*(expert_controls(ctx, cfg.plan_steps, cfg.dt) for ctx in batches), strict=True)
    return ControlNormalizer.fit(torch.cat([c.flatten(0, 2) for c in controls]),
                                 torch.cat([v.flatten() for v in valid]))


def _global_batches(data: Iterable[SceneContext], start: int) -> Iterator[SceneContext]:
    """The global batches of the steps from ``start`` on (the same on every process)."""
    if hasattr(data, "__getitem__") and hasattr(data, "__len__"):
        for step in itertools.count(start):
            yield data[step % len(data)]  # type: ignore[index]
    else:
        index = 0
        while True:
            for batch in data:
                if index >= start:
                    yield batch
                index += 1


def _batches(data: Iterable[SceneContext], start: int, rank: int, world: int) -> Iterator[SceneContext]:
    """This process's share of each global batch from step ``start`` on: rows
    [rank·b, (rank+1)·b) of a global batch of world·b scenes."""
    for step, ctx in enumerate(_global_batches(data, start), start):
        if world == 1:
            yield ctx
            continue
        size = ctx.agent_valid.shape[0]
        if size % world:
            raise TrainingError(f"step {step}: the global batch holds {size} scenes, not a multiple of the "
                                f"{world} processes")
        share = size // world
        yield ctx.index(slice(rank * share, (rank + 1) * share))


def _device(name: str) -> torch.device:
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    return torch.device(name)


def train(config: TrainConfig, data: Iterable[SceneContext] | None = None, planner_config: PlannerConfig | None = None,
          quiet: bool = False) -> TrainResult:
    """Run pre-training to ``config.steps`` (from ``config.resume`` if given); returns this call's losses
    (global ones under torchrun). ``planner_config`` replaces the preset's (tests use a tiny one).
    ``data`` yields global batches: batch_size × world scenes per step, each process trains on its slice."""
    world, rank = int(os.environ.get("WORLD_SIZE", "1")), int(os.environ.get("RANK", "0"))
    device = _device(config.device)
    if world > 1:  # torchrun
        import torch.distributed as dist

        local = int(os.environ.get("LOCAL_RANK", "0"))
        if device.type == "cuda":
            device = torch.device("cuda", local)
            torch.cuda.set_device(device)
        dist.init_process_group("nccl" if device.type == "cuda" else "gloo")
    pcfg = planner_config if planner_config is not None else config.planner_config()
    out = Path(config.out)
    if rank == 0:  # the process that writes RUN checks it before anything is loaded: a refusal costs nothing
        check_folder(out, TOOL)
    checkpoint_path = out / "last.pt"
    global_batch = config.batch_size * world  # scenes per step over all processes
    if data is None and config.data:
        folders = bundle_folders(config.data)
        if folders:
            data = BatchedBundles(BundleDataset(folders, pcfg, config.data_steps_every, config.seed), global_batch,
                                  config.seed, config.synthetic_batches)
        else:  # WOMD TFRecord shards, streamed as they are
            import glob

            from converters.womd.decode import scenario_files
            from scorp_sumo.train.womd_data import WomdLoader, WomdRecords

            files = scenario_files(sorted(glob.glob(config.data)) or [config.data])
            missing = [p for p in files if not p.is_file()]
            if missing or not files:
                raise TrainingError(f"{missing[0] if missing else config.data}: no scenario bundles or "
                                    "TFRecord files found")
            data = WomdLoader(WomdRecords(files, pcfg, global_batch, config.seed, config.data_steps_every,
                                          config.data_shuffle_buffer, config.data_skip_invalid), config.data_workers)
    elif data is None:
        data = SyntheticSceneDataset(pcfg, global_batch, config.synthetic_batches, config.seed)

    torch.manual_seed(config.seed)
    resumed = load_checkpoint(config.resume, expect=pcfg) if config.resume else None
    if rank == 0:  # RUN claimed once every input has been read: a folder holding anything else is refused
        claim_folder(out, TOOL)
        write_json(out / MARKER, {"tool": TOOL, "config": dataclasses.asdict(config)})
    if resumed is not None:
        normalizer = ControlNormalizer.from_dict(resumed["normalizer"])
    else:
        # Every process fits it from the same global batches.
        normalizer = fit_normalizer(itertools.islice(_global_batches(data, 0), config.normalizer_batches), pcfg)
    core = PlannerModel(pcfg, normalizer).to(device)
    optimizer = torch.optim.AdamW(core.parameters(), lr=config.lr, weight_decay=config.weight_decay)
    # Steps and noise are drawn for the global batch: the generator is in the same state on every process.
    generator = torch.Generator(device=device)
    generator.manual_seed(config.seed)
    start = 0
    if resumed is not None:
        try:
            core.load_state_dict(resumed["model"])
            optimizer.load_state_dict(resumed["optimizer"])
        except (RuntimeError, ValueError, KeyError) as err:
            raise CheckpointError(f"{config.resume}: cannot resume ({str(err).splitlines()[0]})") from None
        generator.set_state(resumed["rng"][0].cpu())
        start = int(resumed["step"])
    model: nn.Module = core
    if world > 1:
        model = nn.parallel.DistributedDataParallel(core, device_ids=[device.index] if device.type == "cuda" else None)
    diffusion = Diffusion(pcfg.diffusion_steps, pcfg.alpha_bar_min, pcfg.first_noise, pcfg.denoise_gamma)
    warmup, decay_every = config.schedule()
    use_bf16 = device.type == "cuda" and torch.cuda.is_bf16_supported()
    main = rank == 0

    def save(step: int) -> None:
        if main:
            save_checkpoint(checkpoint_path, {
                "config": pcfg.to_dict(), "model": core.state_dict(), "normalizer": normalizer.to_dict(),
                "step": step, "optimizer": optimizer.state_dict(), "rng": [generator.get_state().cpu()],
                "schedule": {"lr": config.lr, "warmup": warmup, "decay_every": decay_every, "decay": config.decay()},
                "train_config": dataclasses.asdict(config)})

    writer = None
    if main:
        log_path = out / "log.csv"
        new_log = not log_path.exists() or resumed is None
        log_file = log_path.open("w" if new_log else "a", newline="")
        log = csv.writer(log_file)
        if new_log:
            log.writerow(["step", "loss", "lr", "grad_norm", "samples_per_s"])
        try:
            from torch.utils.tensorboard import SummaryWriter

            writer = SummaryWriter(str(out / "tensorboard"))
        except ImportError:
            writer = None
    from tqdm import tqdm

    losses: list[float] = []
    bar = tqdm(total=config.steps, initial=start, desc="pretrain", unit="step", disable=quiet or not main or None,
               file=sys.stderr)
    model.train()
    tick = time.perf_counter()
    try:
        batches = _batches(data, start, rank, world)
        for step in range(start, config.steps):
            ctx = next(batches).to(device)
            lr = config.lr * lr_factor(step, warmup, decay_every, config.decay())
            for group in optimizer.param_groups:
                group["lr"] = lr
            with torch.autocast(device.type, dtype=torch.bfloat16, enabled=use_bf16):
                total, count = pretrain_terms(model, core, diffusion, ctx, generator, rank, world)
            global_total, global_count = total.detach(), count
            if world > 1:  # the global masked mean: DDP averages the gradients of total · world / global count
                sums = torch.stack([global_total.float(), global_count.float()])
                torch.distributed.all_reduce(sums)
                global_total, global_count = sums[0], sums[1]
            denominator = global_count.clamp_min(1.0)
            loss = total * world / denominator if world > 1 else total / denominator
            value = (global_total / denominator).item()
            if not math.isfinite(value):
                raise TrainingError(f"step {step}: loss is {value}; stopped (checkpoint {checkpoint_path} "
                                    "is from before this step)")
            optimizer.zero_grad(set_to_none=True)
            loss.backward()
            grad_norm = float(nn.utils.clip_grad_norm_(core.parameters(), config.grad_clip))
            if not math.isfinite(grad_norm):
                raise TrainingError(f"step {step}: gradient norm is {grad_norm}; stopped before the update")
            optimizer.step()
            losses.append(value)
            done = step + 1
            bar.update(1)
            if main and (done % config.log_every == 0 or done == config.steps):
                rate = config.log_every * config.batch_size * world / max(time.perf_counter() - tick, 1e-9)
                tick = time.perf_counter()
                log.writerow([done, f"{value:.6f}", f"{lr:.3e}", f"{grad_norm:.4f}", f"{rate:.1f}"])
                log_file.flush()
                bar.set_postfix(loss=f"{value:.4f}", lr=f"{lr:.2e}")
                if writer is not None:
                    writer.add_scalar("loss", value, done)
                    writer.add_scalar("lr", lr, done)
            if done % config.checkpoint_every == 0 or done == config.steps:
                save(done)
    finally:
        bar.close()
        if main:
            log_file.close()
            if writer is not None:
                writer.close()
        if world > 1:
            torch.distributed.destroy_process_group()
    return TrainResult(losses, checkpoint_path, max(start, config.steps))


def _cmd_pretrain(args: argparse.Namespace) -> int:
    config = config_from_args(TrainConfig, args)
    try:
        result = train(config)
    except (CheckpointError, TrainingError) as err:
        print(f"scorp pretrain: error: {err}", file=sys.stderr)
        return 1
    last = f", last loss {result.losses[-1]:.4f}" if result.losses else ""
    print(f"pretrained to step {result.step}{last} -> {result.checkpoint}")
    return 0


def add_pretrain_parser(sub: argparse._SubParsersAction, text: str) -> None:
    p = sub.add_parser("pretrain", help=text,
                       description="Pre-train the planner by imitation (the paper's Algorithm 1) on scenario "
                                   "bundles (--data) or synthetic scenes; writes last.pt and log.csv under --out. "
                                   "--resume continues a run exactly.")
    add_config_arguments(p, TrainConfig)
    p.set_defaults(func=_cmd_pretrain)
