"""The losses of the paper's other post-training methods, as pure functions beside VG-GRPO's (loss.py).

- DPO (Rafailov et al. 2023; Diffusion-DPO, Wallace et al. 2024, for chains): for a preferred chain w and a
  dispreferred one l of the same scene, −log σ(β [(log π(w) − log π_ref(w)) − (log π(l) − log π_ref(l))]),
  with log π the chain's log-likelihood estimated on the same sampled denoising transitions of both.
- AWR (Peng et al. 2019) for a diffusion policy: the pre-training regression loss of each sampled plan, as
  its own target, weighted by exp(A / τ) with A its reward less its group's mean (capped at ``max_weight``);
  the loss is Σ w·loss / Σ w·count over the batch. Equal rewards give weight 1 each: exactly the supervised
  loss on those samples.
"""

from __future__ import annotations

import torch
from torch import nn


def dpo_loss(logp_w: torch.Tensor, logp_l: torch.Tensor, ref_w: torch.Tensor, ref_l: torch.Tensor,
             beta: float = 0.1) -> tuple[torch.Tensor, dict[str, float]]:
    """All (P,) per pair: log-likelihoods of the preferred (w) and dispreferred (l) chains under the policy and
    the frozen reference. Returns the mean loss and the logged figures (margin, preference accuracy)."""
    margin = (logp_w - ref_w) - (logp_l - ref_l)  # (P,) implicit reward difference / beta
    loss = -nn.functional.logsigmoid(beta * margin).mean()
    stats = {"margin": float(margin.detach().mean()), "accuracy": float((margin.detach() > 0).float().mean())}
    return loss, stats


def awr_weights(rewards: torch.Tensor, temperature: float = 0.05, max_weight: float = 20.0) -> torch.Tensor:
    """(N, G) rewards of N groups → (N, G) weights exp((r − group mean) / τ), capped at ``max_weight``."""
    if temperature <= 0 or max_weight <= 0:
        raise ValueError("awr_weights: temperature and max_weight must be > 0")
    advantages = rewards - rewards.mean(dim=-1, keepdim=True)
    return torch.exp(advantages / temperature).clamp(max=max_weight)


def weighted_regression(losses: torch.Tensor, counts: torch.Tensor, weights: torch.Tensor) -> torch.Tensor:
    """(B,) summed per-sample regression losses, (B,) their element counts, (B,) weights → the weighted masked
    mean Σ w·loss / Σ w·count; with equal weights the plain masked mean of supervised training."""
    return (weights * losses).sum() / (weights * counts).sum().clamp_min(1e-12)


__all__ = ["awr_weights", "dpo_loss", "weighted_regression"]
