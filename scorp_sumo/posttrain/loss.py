"""The VG-GRPO policy loss over sampled denoising transitions, as pure functions.

Each sample is one (candidate, denoising step) transition of a chain: its log-likelihood under the
current weights (logp), under the behaviour policy that sampled it (logp_old) and under the frozen
pre-trained reference (logp_ref), the advantage of its candidate, and the step's discount γ^(k-1)
(`Diffusion.step_weights`: noisier steps count less).

- Surrogate: DAPO-style asymmetric clipping of the per-step importance ratio ρ = exp(logp - logp_old),
  −min(ρ A, clip(ρ, 1 − ε_low, 1 + ε_high) A) with (ε_low, ε_high) = (0.15, 0.2).
- KL to the reference by the k3 estimator, exp(logp_ref − logp) − (logp_ref − logp) − 1 ≥ 0, weight β.
- Loss: the mean over samples of γ^(k-1) (surrogate + β KL).
"""

from __future__ import annotations

import torch

CLIP = (0.15, 0.2)


def k3_kl(logp: torch.Tensor, logp_ref: torch.Tensor) -> torch.Tensor:
    """Per-sample k3 estimate of KL(π ‖ π_ref) from samples of π: r − log r − 1 with r = π_ref / π; ≥ 0."""
    log_ratio = logp_ref - logp
    return torch.exp(log_ratio) - log_ratio - 1


def clipped_surrogate(logp: torch.Tensor, logp_old: torch.Tensor, advantages: torch.Tensor,
                      clip: tuple[float, float] = CLIP) -> torch.Tensor:
    """Per-sample clipped policy loss (to minimise): −min(ρ A, clip(ρ, 1 − clip[0], 1 + clip[1]) A)."""
    ratio = torch.exp(logp - logp_old)
    clipped = ratio.clamp(1 - clip[0], 1 + clip[1])
    return -torch.minimum(ratio * advantages, clipped * advantages)


def vggrpo_loss(logp: torch.Tensor, logp_old: torch.Tensor, logp_ref: torch.Tensor, advantages: torch.Tensor,
                step_weights: torch.Tensor, beta: float = 0.1,
                clip: tuple[float, float] = CLIP) -> tuple[torch.Tensor, dict[str, float]]:
    """All inputs (P,) per sampled transition. Returns the scalar loss and the logged figures (mean
    surrogate, mean KL, fraction of samples whose ratio was clipped)."""
    surrogate = clipped_surrogate(logp, logp_old, advantages, clip)  # (P,)
    kl = k3_kl(logp, logp_ref)  # (P,)
    loss = (step_weights * (surrogate + beta * kl)).mean()
    ratio = torch.exp(logp - logp_old).detach()
    clipped = ((ratio < 1 - clip[0]) | (ratio > 1 + clip[1])).float().mean()
    stats = {"surrogate": float(surrogate.detach().mean()), "kl": float(kl.detach().mean()),
             "clip_fraction": float(clipped)}
    return loss, stats


__all__ = ["CLIP", "clipped_surrogate", "k3_kl", "vggrpo_loss"]
