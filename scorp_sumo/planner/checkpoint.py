"""Planner checkpoints: plain dicts of tensors and builtins (torch.load(weights_only=True) reads
them), written atomically, refused with one clear line when unreadable or for another config."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import torch

from scorp_sumo.planner.presets import PlannerConfig

FORMAT = "scorp-planner"
VERSION = 1


class CheckpointError(Exception):
    """A checkpoint that cannot be used; the message names the file."""


def save_checkpoint(path: str | os.PathLike[str], payload: dict[str, Any]) -> None:
    """Write ``payload`` (must hold config, model, normalizer, step) to a temporary name in the same
    folder and rename it over ``path``, so a crash never leaves a half-written checkpoint behind."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    try:
        torch.save({"format": FORMAT, "version": VERSION, **payload}, tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def load_checkpoint(path: str | os.PathLike[str], expect: PlannerConfig | None = None,
                    map_location: str | torch.device = "cpu") -> dict[str, Any]:
    """The checkpoint's dict with ``config`` as a PlannerConfig; with ``expect``, refuse a checkpoint
    whose config differs (another preset or other sizes)."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: no such checkpoint")
    try:
        data = torch.load(path, map_location=map_location, weights_only=True)
    except Exception as err:  # torch raises many kinds for truncated or foreign files
        raise CheckpointError(f"{path}: not a readable checkpoint ({type(err).__name__})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise CheckpointError(f"{path}: not a scorp planner checkpoint")
    if data.get("version") != VERSION:
        raise CheckpointError(f"{path}: checkpoint version {data.get('version')}, expected {VERSION}")
    missing = [key for key in ("config", "model", "normalizer", "step") if key not in data]
    if missing:
        raise CheckpointError(f"{path}: checkpoint lacks {', '.join(missing)}")
    try:
        config = PlannerConfig.from_dict(data["config"])
    except (TypeError, ValueError) as err:
        raise CheckpointError(f"{path}: bad planner config ({err})") from None
    if expect is not None and config != expect:
        diff = "; ".join(expect.differences(config)[:3])
        raise CheckpointError(f"{path}: checkpoint is for planner {config.name!r}, not {expect.name!r} ({diff})")
    return {**data, "config": config}
