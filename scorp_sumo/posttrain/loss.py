"""The VG-GRPO policy loss over sampled denoising transitions, as pure functions.

Each sample is one (candidate, denoising step) transition of a chain: its log-likelihood under the
current weights (logp), under the behaviour policy that sampled it (logp_old) and under the frozen
pre-trained reference (logp_ref), the advantage of its candidate, and the step's discount γ^(k-1)
(`Diffusion.step_weights`: noisier steps count less).

- Surrogate: DAPO-style asymmetric clipping of the per-step importance ratio ρ = exp(logp - logp_old),
  −min(ρ A, clip(ρ, 1 − ε_low, 1 + ε_high) A) with (ε_low, ε_high) = (0.15, 0.2).
- KL to the reference by the k3 estimator, exp(logp_ref − logp) − (logp_ref − logp) − 1 ≥ 0, weight β;
  per sample the log ratio is clamped to ±20 and the estimate capped at ``kl_max`` = 10 (verl's
  low_var_kl): with joint likelihoods over hundreds of control dimensions one transition's log ratio
  can reach −25, its k3 1e10 (measured), and its gradient would take over the update.
- Loss: the mean over samples of γ^(k-1) (surrogate + β KL).
"""

from __future__ import annotations

import math

import torch

CLIP = (0.15, 0.2)
KL_MAX = 10.0
LOG_RATIO_MAX = 20.0


def k3_kl(logp: torch.Tensor, logp_ref: torch.Tensor, kl_max: float = math.inf) -> torch.Tensor:
    """Per-sample k3 estimate of KL(π ‖ π_ref) from samples of π: r − log r − 1 with r = π_ref / π; ≥ 0.
    A finite ``kl_max`` caps it there, the log ratio clamped to ±LOG_RATIO_MAX first."""
    log_ratio = logp_ref - logp
    if math.isfinite(kl_max):
        log_ratio = log_ratio.clamp(-LOG_RATIO_MAX, LOG_RATIO_MAX)
        return (torch.exp(log_ratio) - log_ratio - 1).clamp(max=kl_max)
    return torch.exp(log_ratio) - log_ratio - 1


def clipped_surrogate(logp: torch.Tensor, logp_old: torch.Tensor, advantages: torch.Tensor,
                      clip: tuple[float, float] = CLIP) -> torch.Tensor:
    """Per-sample clipped policy loss (to minimise): −min(ρ A, clip(ρ, 1 − clip[0], 1 + clip[1]) A)."""
    ratio = torch.exp(logp - logp_old)
    clipped = ratio.clamp(1 - clip[0], 1 + clip[1])
    return -torch.minimum(ratio * advantages, clipped * advantages)


def vggrpo_loss(logp: torch.Tensor, logp_old: torch.Tensor, logp_ref: torch.Tensor, advantages: torch.Tensor,
                step_weights: torch.Tensor, beta: float = 0.1, clip: tuple[float, float] = CLIP,
                kl_max: float = KL_MAX) -> tuple[torch.Tensor, dict[str, float]]:
    """All inputs (P,) per sampled transition. Returns the scalar loss and the logged figures (mean
    surrogate, mean KL, fraction of samples whose ratio was clipped)."""
    surrogate = clipped_surrogate(logp, logp_old, advantages, clip)  # (P,)
    kl = k3_kl(logp, logp_ref, kl_max)  # (P,)
    loss = (step_weights * (surrogate + beta * kl)).mean()
    ratio = torch.exp(logp - logp_old).detach()
    clipped = ((ratio < 1 - clip[0]) | (ratio > 1 + clip[1])).float().mean()
    stats = {"surrogate": float(surrogate.detach().mean()), "kl": float(kl.detach().mean()),
             "clip_fraction": float(clipped)}
    return loss, stats


__all__ = ["CLIP", "KL_MAX", "LOG_RATIO_MAX", "clipped_surrogate", "k3_kl", "vggrpo_loss"]
