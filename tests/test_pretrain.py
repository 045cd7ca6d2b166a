"""Pre-training: it learns, resumes exactly, stops cleanly on NaN, and refuses bad checkpoints."""

from __future__ import annotations

import dataclasses
import re

import pytest
import torch

from scorp_sumo.planner import CheckpointError, Planner, get_preset, load_checkpoint
from scorp_sumo.train import SyntheticSceneDataset, TrainConfig, TrainingError, train
from scorp_sumo.train.pretrain import add_pretrain_parser, lr_factor

from conftest import TINY_PLANNER

TINY = get_preset("small", **TINY_PLANNER)
pytestmark = pytest.mark.usefixtures("one_thread")


def tiny_run(tmp_path, steps: int, **kw) -> TrainConfig:
    values = dict(steps=steps, batch_size=8, lr=2e-3, warmup_steps=5, decay_every=1000, out=str(tmp_path),
                  checkpoint_every=1000, log_every=5, normalizer_batches=4, synthetic_batches=200)
    values.update(kw)
    return TrainConfig(**values)


def ade(planner: Planner, batches: list) -> float:
    errors = []
    for i, ctx in enumerate(batches):
        out = planner.plan(ctx, generator=torch.Generator().manual_seed(i))
        t = planner.config.plan_steps
        err = (out.states[:, 0, :, :, :2] - ctx.target_pose[:, :, :t, :2]).norm(dim=-1)
        mask = ctx.target_valid[:, :, :t] & ctx.agent_valid[..., None]
        errors.append(err[mask])
    return torch.cat(errors).mean().item()


def test_lr_schedule() -> None:
    assert lr_factor(0, 3000, 3000, 0.98) == pytest.approx(1 / 3000)
    assert lr_factor(2999, 3000, 3000, 0.98) == 1.0
    assert lr_factor(3000, 3000, 3000, 0.98) == 1.0
    assert lr_factor(6000, 3000, 3000, 0.98) == pytest.approx(0.98)
    assert TrainConfig(preset="paper").schedule() == (3000, 3000)
    assert TrainConfig(preset="small").schedule() == (100, 100)


def test_learns_and_beats_untrained(tmp_path) -> None:
    result = train(tiny_run(tmp_path, 400), planner_config=TINY, quiet=True)
    first, last = sum(result.losses[:15]) / 15, sum(result.losses[-15:]) / 15
    print(f"loss first 15 {first:.3f} last 15 {last:.3f}")
    assert last < 0.6 * first
    held_out = [SyntheticSceneDataset(TINY, 16, 3, seed=99)[i] for i in range(3)]
    trained = Planner.from_checkpoint(result.checkpoint)
    untrained = Planner(TINY, normalizer=trained.normalizer).eval()
    ade_trained, ade_untrained = ade(trained, held_out), ade(untrained, held_out)
    print(f"open-loop ADE over {TINY.plan_steps} steps: trained {ade_trained:.3f} m, untrained {ade_untrained:.3f} m")
    assert ade_trained < 0.85 * ade_untrained
    assert (tmp_path / "log.csv").read_text().startswith("step,loss,lr,grad_norm,samples_per_s")


def test_resume_is_exact(tmp_path) -> None:
    straight = train(tiny_run(tmp_path / "a", 6), planner_config=TINY, quiet=True)
    first = train(tiny_run(tmp_path / "b", 3), planner_config=TINY, quiet=True)
    assert load_checkpoint(first.checkpoint)["step"] == 3
    second = train(tiny_run(tmp_path / "b", 6, resume=str(first.checkpoint)), planner_config=TINY, quiet=True)
    assert first.losses + second.losses == straight.losses
    a = torch.load(straight.checkpoint, weights_only=True)["model"]
    b = torch.load(second.checkpoint, weights_only=True)["model"]
    assert all(torch.equal(a[k], b[k]) for k in a)


class NaNAfter:
    """A dataset whose batch ``bad`` carries a NaN target."""

    def __init__(self, base: SyntheticSceneDataset, bad: int) -> None:
        self.base, self.bad = base, bad

    def __len__(self) -> int:
        return len(self.base)

    def __getitem__(self, index: int):
        ctx = self.base[index]
        if index == self.bad:
            ctx.target_pose[0, 0, 3, 0] = float("nan")
        return ctx


def test_nan_loss_stops_with_step_and_keeps_checkpoint(tmp_path) -> None:
    data = NaNAfter(SyntheticSceneDataset(TINY, 8, 50), bad=6)
    config = tiny_run(tmp_path, 10, checkpoint_every=3)
    # The normalizer is fitted on batches 0..3, so the NaN shows up in training only.
    with pytest.raises(TrainingError, match="step 6: loss is nan"):
        train(config, data=data, planner_config=TINY, quiet=True)
    saved = load_checkpoint(tmp_path / "last.pt")
    assert saved["step"] == 6
    assert all(torch.isfinite(v).all() for v in saved["model"].values())
    assert not list(tmp_path.glob(".*tmp*"))


def test_bad_checkpoints_are_refused(tmp_path) -> None:
    result = train(tiny_run(tmp_path, 1), planner_config=TINY, quiet=True)
    corrupt = tmp_path / "corrupt.pt"
    corrupt.write_bytes(result.checkpoint.read_bytes()[:1000])
    with pytest.raises(CheckpointError, match=re.escape("corrupt.pt: not a readable checkpoint")):
        Planner.from_checkpoint(corrupt)
    garbage = tmp_path / "garbage.pt"
    garbage.write_bytes(b"not a checkpoint at all")
    with pytest.raises(CheckpointError, match=re.escape("garbage.pt")):
        load_checkpoint(garbage)
    with pytest.raises(CheckpointError, match=re.escape("last.pt: checkpoint is for planner 'tiny', not 'small'")):
        train(tiny_run(tmp_path / "other", 2, resume=str(result.checkpoint)), quiet=True)
    with pytest.raises(CheckpointError, match=re.escape("last.pt: checkpoint is for planner 'tiny', not 'paper'")):
        Planner.from_checkpoint(result.checkpoint, expect=get_preset("paper"))
    # The file itself holds only plain types (weights_only loading) with the config as a dict.
    raw = torch.load(result.checkpoint, weights_only=True)
    assert raw["config"] == dataclasses.asdict(TINY) and set(raw["normalizer"]) == {"mean", "std"}


def test_cli_parser(tmp_path) -> None:
    import argparse

    parser = argparse.ArgumentParser()
    add_pretrain_parser(parser.add_subparsers(dest="command"), "imitation pre-training")
    args = parser.parse_args(["pretrain", "--preset", "small", "--steps", "5", "--no-adaln", "--out", str(tmp_path)])
    assert args.func.__name__ == "_cmd_pretrain" and args.steps == 5 and args.adaln is False
    assert args.warmup_steps is None and args.resume is None
