"""DDPM over chunks of normalised controls: schedule, posterior, sampler with chain log-likelihoods.

Steps are k = 1..K (K = 20); u^0 is the clean chunk, u^K is (almost) pure noise.

Noise schedule. The paper gives a "log schedule (ᾱ_min = 1e-9, 0.0031)". We read it as a schedule
that is linear in log SNR, log(ᾱ_k / (1 - ᾱ_k)), from k = 1 with 1 - ᾱ_1 = 0.0031 to k = K with
ᾱ_K = 1e-9. At the noisy end log SNR ≈ log ᾱ (so ᾱ_min = 1e-9 holds as stated) and at the clean end
log SNR ≈ -log(1 - ᾱ) (so 0.0031 is the first step's noise variance), i.e. the schedule is
logarithmic at both ends. (Spacing log ᾱ itself linearly would put ᾱ_3 ≈ 0.1 and waste most of the
20 steps on near-pure noise.)

Chains are ordered as sampled: chain[j] = u^{K-j}, so chain[0] is the initial noise and chain[K]
the result; log_probs[j] is log p(u^{K-j-1} | u^{K-j}), the transition at step k = K - j.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import torch

# (noisy (B, G, A, T, 2), step (B, G) long) -> predicted clean chunk (B, G, A, T, 2)
DenoiseFn = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]


def log_snr_alpha_bar(steps: int, alpha_bar_min: float, first_noise: float) -> torch.Tensor:
    """ᾱ_0..ᾱ_K (K+1,) float64 with ᾱ_0 = 1 and log SNR linear in k over 1..K."""
    hi = math.log((1 - first_noise) / first_noise)
    lo = math.log(alpha_bar_min / (1 - alpha_bar_min))
    log_snr = torch.linspace(hi, lo, steps, dtype=torch.float64) if steps > 1 else torch.tensor([lo])
    return torch.cat([torch.ones(1, dtype=torch.float64), torch.sigmoid(log_snr)])


class Diffusion:
    """Schedule tensors and the DDPM transitions; ``denoise`` functions do the network work."""

    def __init__(self, steps: int = 20, alpha_bar_min: float = 1e-9, first_noise: float = 0.0031,
                 denoise_gamma: float = 0.9) -> None:
        self.steps = steps
        ab = log_snr_alpha_bar(steps, alpha_bar_min, first_noise)  # (K+1,)
        beta = 1 - ab[1:] / ab[:-1]  # (K,) for k = 1..K
        self.alpha_bar = ab.float()
        # Posterior q(u^{k-1} | u^k, u^0) = N(c0_k u^0 + ck_k u^k, var_k), index k (0 unused).
        pad = torch.zeros(1, dtype=torch.float64)
        self.coef_clean = torch.cat([pad, ab[:-1].sqrt() * beta / (1 - ab[1:])]).float()
        self.coef_noisy = torch.cat([pad, (1 - beta).sqrt() * (1 - ab[:-1]) / (1 - ab[1:])]).float()
        self.posterior_var = torch.cat([pad, beta * (1 - ab[:-1]) / (1 - ab[1:])]).float()
        self.denoise_gamma = denoise_gamma

    def q_sample(self, clean: torch.Tensor, step: torch.Tensor, noise: torch.Tensor) -> torch.Tensor:
        """u^k = sqrt(ᾱ_k) u^0 + sqrt(1 - ᾱ_k) ε; step broadcasts against the leading dims of clean."""
        ab = self.alpha_bar.to(clean.device)[step].reshape(step.shape + (1,) * (clean.dim() - step.dim()))
        return ab.sqrt() * clean + (1 - ab).sqrt() * noise

    def posterior(self, clean: torch.Tensor, noisy: torch.Tensor,
                  step: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Mean (like noisy) and std (step.shape + trailing ones) of q(u^{k-1} | u^k = noisy, u^0 = clean)."""
        shape = step.shape + (1,) * (noisy.dim() - step.dim())
        c0 = self.coef_clean.to(noisy.device)[step].reshape(shape)
        ck = self.coef_noisy.to(noisy.device)[step].reshape(shape)
        std = self.posterior_var.to(noisy.device)[step].sqrt().reshape(shape)
        return c0 * clean + ck * noisy, std

    def step_weights(self, device: torch.device | str = "cpu") -> torch.Tensor:
        """(K,) γ_denoise^(k-1) in chain order (k = K..1): the policy loss discounts noisier steps."""
        k = torch.arange(self.steps, 0, -1, device=device, dtype=torch.float32)
        return self.denoise_gamma ** (k - 1)

    @staticmethod
    def gaussian_log_prob(x: torch.Tensor, mean: torch.Tensor, std: torch.Tensor) -> torch.Tensor:
        """log N(x; mean, std²) summed over the chunk's last two dims (T, 2)."""
        var = std * std
        log_p = -((x - mean) ** 2) / (2 * var) - std.log() - 0.5 * math.log(2 * math.pi)
        return log_p.sum((-1, -2))

    def sample(self, denoise: DenoiseFn, shape: tuple[int, ...], generator: torch.Generator | None = None,
               device: torch.device | str = "cpu", sample_sigma_min: float = 0.0, logprob_sigma_min: float = 0.1,
               return_chain: bool = False) -> tuple[torch.Tensor, torch.Tensor | None, torch.Tensor | None]:
        """Ancestral sampling of (B, G, A, T, 2) chunks. Returns u^0 and, with return_chain, the chain
        (B, G, K+1, A, T, 2) and the per-step log-likelihoods (B, G, K, A) under std clamped at
        logprob_sigma_min (the sampling std is clamped at sample_sigma_min)."""
        x = torch.randn(shape, generator=generator, device=device)
        chain, log_probs = [x], []
        for k in range(self.steps, 0, -1):
            step = torch.full(shape[:2], k, dtype=torch.long, device=device)  # (B, G)
            # Every candidate is at step k: the posterior's coefficients are scalars (`posterior`'s values).
            c0, ck, var = (float(t[k]) for t in (self.coef_clean, self.coef_noisy, self.posterior_var))
            std = math.sqrt(var)
            mean = torch.add(denoise(x, step) * c0, x, alpha=ck)  # (B, G, A, T, 2)
            noise = torch.randn(shape, generator=generator, device=device)
            x = torch.add(mean, noise, alpha=max(std, sample_sigma_min))  # (B, G, A, T, 2)
            if return_chain:
                chain.append(x)
                likelihood_std = torch.tensor(max(std, logprob_sigma_min), device=device)
                log_probs.append(self.gaussian_log_prob(x, mean, likelihood_std))  # (B, G, A)
        if not return_chain:
            return x, None, None
        return x, torch.stack(chain, dim=2), torch.stack(log_probs, dim=2)

    def chain_log_prob(self, denoise: DenoiseFn, chain: torch.Tensor, logprob_sigma_min: float = 0.1) -> torch.Tensor:
        """Log-likelihood (B, G, K, A) of each transition of chain (B, G, K+1, A, T, 2) under ``denoise``.
        All K steps go through the network in one batch (as extra candidates), with gradients."""
        b, g, kp1 = chain.shape[:3]
        k = kp1 - 1
        if k != self.steps:
            raise ValueError(f"chain has {k} transitions, the schedule {self.steps}")
        src = chain[:, :, :-1].flatten(1, 2)  # (B, G*K, A, T, 2)
        step = torch.arange(k, 0, -1, device=chain.device).repeat(g).expand(b, -1)  # (B, G*K)
        mean, std = self.posterior(denoise(src, step), src, step)
        log_p = self.gaussian_log_prob(chain[:, :, 1:].flatten(1, 2), mean, std.clamp_min(logprob_sigma_min))
        return log_p.unflatten(1, (g, k))  # (B, G, K, A)

    def transition_log_prob(self, denoise: DenoiseFn, chain: torch.Tensor, candidate: torch.Tensor,
                            position: torch.Tensor, logprob_sigma_min: float = 0.1) -> torch.Tensor:
        """Log-likelihood (B, P, A) of P chosen transitions per scene of chain (B, G, K+1, A, T, 2): pair p is
        chain[b, candidate[b, p], position[b, p]] -> chain[b, candidate[b, p], position[b, p] + 1], at step
        k = K - position (candidate, position (B, P) long). Only these P go through the network (with
        gradients): a mini-batch of (denoising step, candidate) pairs for a post-training update."""
        if chain.shape[2] - 1 != self.steps:
            raise ValueError(f"chain has {chain.shape[2] - 1} transitions, the schedule {self.steps}")
        rows = torch.arange(chain.shape[0], device=chain.device)[:, None]  # (B, 1)
        src = chain[rows, candidate, position]  # (B, P, A, T, 2)
        dst = chain[rows, candidate, position + 1]  # (B, P, A, T, 2)
        step = self.steps - position  # (B, P)
        mean, std = self.posterior(denoise(src, step), src, step)
        return self.gaussian_log_prob(dst, mean, std.clamp_min(logprob_sigma_min))  # (B, P, A)
