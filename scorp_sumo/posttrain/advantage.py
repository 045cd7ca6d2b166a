"""Variance-gated group-relative advantages (the paper's VG-GRPO), a pure function over reward arrays.

A group is the G candidates sampled for one scene at one outer step, each scored by R_ENV. With σ the
group's reward standard deviation (population std, over the G candidates):

- σ ≤ std1: the candidates are indistinguishable; the group is dropped (no gradient from it);
- std1 < σ ≤ std2: the raw difference from the group mean, r - mean (small spreads are not blown up
  to unit scale, which would turn reward noise into a full-size signal);
- σ > std2: the usual GRPO normalisation, (r - mean) / σ.

``gate=None`` is plain GRPO: (r - mean) / (σ + eps) for every group.

``scale="batch"`` (not the paper's) divides every kept group's r - mean by one figure instead, the root mean
square of r - mean over all kept groups of the batch (as REINFORCE++ and Dr. GRPO do without the per-group
std); the gate then only drops. A group's weight in the update stays proportional to its reward spread: a
group where one candidate collides (a spread of the order of w_collision) outweighs the many that differ
by progress only, which per-group normalisation brings to the same unit scale.
"""

from __future__ import annotations

import torch

GATE = (0.03, 0.06)  # the paper's std1, std2


DROPPED, RAW, NORMALISED = 0, 1, 2
SCALES = ("group", "batch")


def gate_branch(std: torch.Tensor, gate: tuple[float, float] | None = GATE) -> torch.Tensor:
    """Which branch of the gate groups of reward std ``std`` (...) take: DROPPED, RAW or NORMALISED (long, ...)."""
    if gate is None:
        return torch.full(std.shape, NORMALISED, dtype=torch.long, device=std.device)
    low, high = gate
    if not 0 <= low <= high:
        raise ValueError(f"group_advantages: need 0 <= std1 <= std2, got {gate}")
    return torch.where(std <= low, DROPPED, torch.where(std <= high, RAW, NORMALISED))


def group_branches(rewards: torch.Tensor, gate: tuple[float, float] | None = GATE, scale: str = "group",
                   mask: torch.Tensor | None = None) -> torch.Tensor:
    """What `group_advantages` does with each group (...) of ``rewards`` (..., G), long (...): DROPPED (σ ≤ std1,
    or no group where ``mask`` is False), RAW (r - mean: std1 < σ ≤ std2; under ``scale="batch"`` every kept
    group, its r - mean over the one scale shared by all), NORMALISED ((r - mean) / σ: σ > std2, every group
    under ``gate=None``). The one place the gate is decided: the update's advantages and the log's counts."""
    if scale not in SCALES:
        raise ValueError(f"group_advantages: scale must be one of {SCALES}, got {scale!r}")
    branch = gate_branch(rewards.std(-1, unbiased=False), gate)  # (...)
    if scale == "batch":
        branch = branch.clamp_max(RAW)
    return branch if mask is None else torch.where(mask, branch, DROPPED)


def group_advantages(rewards: torch.Tensor, gate: tuple[float, float] | None = GATE, eps: float = 1e-8,
                     scale: str = "group", mask: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """rewards (..., G) → advantages (..., G) and kept (...) bool (False: the group is dropped, its
    advantages are zero), by `group_branches`. ``scale="batch"``: the kept groups' r - mean over the root mean
    square of r - mean of all kept groups in ``rewards``. ``mask`` (...) bool: the groups that exist (the others
    are dropped and take no part in the batch scale)."""
    branch = group_branches(rewards, gate, scale, mask)  # (...)
    kept = branch != DROPPED  # (...)
    std = rewards.std(-1, unbiased=False, keepdim=True)  # (..., 1)
    centred = rewards - rewards.mean(-1, keepdim=True)  # (..., G)
    if scale == "batch":
        rms = centred[kept].square().mean().sqrt() if bool(kept.any()) else torch.ones(())  # ()
        centred = centred / rms.clamp_min(eps)  # (..., G)
    normaliser = std + eps if gate is None else std.clamp_min(eps)  # plain GRPO's (σ + eps)
    advantages = torch.where((branch == NORMALISED)[..., None], centred / normaliser, centred)  # (..., G)
    return torch.where(kept[..., None], advantages, torch.zeros_like(advantages)), kept


__all__ = ["DROPPED", "GATE", "NORMALISED", "RAW", "SCALES", "gate_branch", "group_advantages", "group_branches"]
