"""`Planner`: the planning API that post-training and the co-simulation call."""

from __future__ import annotations

import os
from dataclasses import dataclass

import torch
from torch import nn

from scorp_sumo.dynamics import ControlNormalizer, rollout
from scorp_sumo.planner.checkpoint import CheckpointError, load_checkpoint
from scorp_sumo.planner.diffusion import Diffusion
from scorp_sumo.planner.model import PlannerModel, SceneEncoding
from scorp_sumo.planner.presets import PlannerConfig
from scorp_sumo.scene import SceneContext


@dataclass
class PlanOutput:
    controls: torch.Tensor  # (B, G, A, T_p, 2) acceleration, yaw rate (physical units)
    states: torch.Tensor  # (B, G, A, T_p, 4) x, y, heading, speed in the scene frame after each step
    chain: torch.Tensor | None = None  # (B, G, K+1, A, T_p, 2) normalised u^K..u^0
    log_probs: torch.Tensor | None = None  # (B, G, K, A) log p(chain[j+1] | chain[j])
    step_weights: torch.Tensor | None = None  # (K,) γ_denoise^(k-1) per transition, chain order


class Planner(nn.Module):
    def __init__(self, config: PlannerConfig, model: PlannerModel | None = None,
                 normalizer: ControlNormalizer | None = None) -> None:
        super().__init__()
        self.config = config
        if model is None:
            model = PlannerModel(config, normalizer)
        elif normalizer is not None:
            model.normalizer = normalizer
        self.model = model
        self.diffusion = Diffusion(config.diffusion_steps, config.alpha_bar_min, config.first_noise,
                                   config.denoise_gamma)
        self._compiled_denoise = None  # set by `compile_sampling`; the likelihood calls stay eager

    def compile_sampling(self, **options) -> Planner:
        """Plan through ``torch.compile`` (``options`` go to it): fused elementwise kernels and less per-operation
        Python, after a first call that compiles (3-20 s; cached on disk afterwards). Measured on a 2-core AMD
        EPYC (scripts/bench_planner.py --compile): small preset 1.6x faster than eager, paper preset 1.01-1.04x.
        Only sampling is compiled; the log-likelihood calls with gradients stay eager. The weights stay inputs
        of the compiled graph, so updates in place (an optimiser step, load_state_dict) are planned with; the
        linear layers take the library eager planning takes (`model.USE_ONEDNN`). Returns self."""
        self._compiled_denoise = torch.compile(self.model.denoise, **options)
        return self

    @property
    def normalizer(self) -> ControlNormalizer:
        return self.model.normalizer

    @classmethod
    def from_checkpoint(cls, path: str | os.PathLike[str], expect: PlannerConfig | None = None,
                        map_location: str | torch.device = "cpu") -> Planner:
        data = load_checkpoint(path, expect, map_location)
        planner = cls(data["config"], normalizer=ControlNormalizer.from_dict(data["normalizer"]))
        try:
            planner.model.load_state_dict(data["model"])
        except RuntimeError as err:
            first = str(err).splitlines()[0]
            raise CheckpointError(f"{path}: weights do not fit the planner ({first})") from None
        return planner.eval()

    def _denoise(self, enc: SceneEncoding, agents: int, sampling: bool = False):
        """The denoiser over the ``agents`` slots of the full batch: the network sees only the slots of the
        trimmed scene encoded in ``enc`` (padding costs nothing); padded slots are predicted as zeros.
        ``sampling``: through the compiled denoiser where `compile_sampling` was called."""
        kept = enc.agent_embed.shape[2]
        network = self._compiled_denoise if sampling and self._compiled_denoise is not None else self.model.denoise

        def denoise(noisy: torch.Tensor, step: torch.Tensor) -> torch.Tensor:
            if kept == agents:
                return network(enc, noisy, step)  # (B, G, A, T, 2)
            clean = network(enc, noisy[:, :, :kept], step)  # (B, G, A_kept, T, 2)
            return nn.functional.pad(clean, (0, 0, 0, 0, 0, agents - kept))  # (B, G, A, T, 2)

        return denoise

    def _shape(self, context: SceneContext, candidates: int) -> tuple[int, ...]:
        b, a = context.agent_valid.shape
        return (b, candidates, a, self.config.plan_steps, 2)

    @torch.no_grad()
    def plan(self, context: SceneContext, num_candidates: int = 1, generator: torch.Generator | None = None,
             return_chain: bool = False, sample_sigma_min: float | None = None) -> PlanOutput:
        """Sample ``num_candidates`` joint plans per scene; the scene is encoded once for all of them. Padding
        slots are left out of the network (their rows of the outputs carry no plan); the noise is drawn for
        every slot, so a seed gives the same plans whatever the padding."""
        device = context.agent_pose.device
        enc = self.model.encode(context.trimmed(), every_step=True)
        sigma = self.config.sample_sigma_min if sample_sigma_min is None else sample_sigma_min
        clean, chain, log_probs = self.diffusion.sample(
            self._denoise(enc, context.agent_valid.shape[1], sampling=True), self._shape(context, num_candidates),
            generator, device, sigma, self.config.logprob_sigma_min, return_chain)
        controls = self.normalizer.denormalize(clean)  # (B, G, A, T, 2)
        states = rollout(context.state[:, None].expand(-1, num_candidates, -1, -1), controls, self.config.dt)
        weights = self.diffusion.step_weights(device) if return_chain else None
        return PlanOutput(controls, states, chain, log_probs, weights)

    def chain_log_prob(self, context: SceneContext, chain: torch.Tensor) -> torch.Tensor:
        """Log-likelihood (B, G, K, A) of chains (B, G, K+1, A, T_p, 2) under the current weights, with grad."""
        enc = self.model.encode(context.trimmed(), every_step=True)
        denoise = self._denoise(enc, context.agent_valid.shape[1])
        return self.diffusion.chain_log_prob(denoise, chain, self.config.logprob_sigma_min)

    def transition_log_prob(self, context: SceneContext, chain: torch.Tensor, candidate: torch.Tensor,
                            position: torch.Tensor, agents: torch.Tensor,
                            encoding: SceneEncoding | None = None, per_agent: bool = False) -> torch.Tensor:
        """Log-likelihood (B, P) of P sampled (candidate, chain position) transitions per scene under the
        current weights, with grad, summed over the agents in ``agents`` (B, A) bool (the controlled, valid
        ones: the policy's actions). chain (B, G, K+1, A, T_p, 2); candidate, position (B, P) long.
        ``encoding``: the scenes encoded by these weights already, one row per pair row of ``chain``
        (``model.encode(context.trimmed())``, or its `SceneEncoding.select` where pairs share scenes: then
        ``context`` holds the distinct scenes and serves only for the agent slots), to share it between calls.
        ``per_agent``: (B, P, A), each agent's own (0 outside ``agents``), not summed."""
        enc = self.model.encode(context.trimmed()) if encoding is None else encoding
        log_p = self.diffusion.transition_log_prob(self._denoise(enc, context.agent_valid.shape[1]), chain,
                                                   candidate, position,
                                                   self.config.logprob_sigma_min)  # (B, P, A)
        masked = log_p * agents[:, None].to(log_p.dtype)  # (B, P, A)
        return masked if per_agent else masked.sum(-1)  # (B, P, A) or (B, P)
