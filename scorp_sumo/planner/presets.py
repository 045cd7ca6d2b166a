"""Planner sizes and diffusion settings as one frozen, validated dataclass; named presets in PRESETS."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class PlannerConfig:
    """Everything that fixes the planner's weights and sampling; stored in checkpoints as a plain dict."""

    name: str = field(default="custom", metadata={"help": "preset name, reported when checkpoints mismatch"})
    num_agents: int = field(default=32, metadata={"help": "agent slots N_a of the scene context"})
    num_polylines: int = field(default=256, metadata={"help": "polyline slots N_m"})
    num_points: int = field(default=30, metadata={"help": "points per polyline M_w"})
    num_lights: int = field(default=16, metadata={"help": "traffic-light slots N_t"})
    plan_steps: int = field(default=80, metadata={"help": "planned control steps T_p"})
    exec_steps: int = field(default=10, metadata={"help": "control steps executed per replanning T_a"})
    dt: float = field(default=0.1, metadata={"help": "control step (s)"})
    dim: int = field(default=256, metadata={"help": "token width D"})
    heads: int = field(default=8, metadata={"help": "attention heads"})
    encoder_layers: int = field(default=6, metadata={"help": "query-centric scene encoder layers"})
    encoder_knn: int = field(default=64, metadata={"help": "scene tokens each encoder query attends to"})
    denoiser_rounds: int = field(default=3, metadata={"help": "denoiser rounds (agent self-attn + scene cross-attn)"})
    cross_knn: int = field(default=64, metadata={"help": "scene tokens each agent cross-attends to"})
    mixer_tokens: int = field(default=32, metadata={"help": "nearby road tokens the MLP-Mixer densifies per agent"})
    mixer_token_hidden: int = field(default=64, metadata={"help": "MLP-Mixer token-mixing hidden size"})
    mixer_channel_hidden: int = field(default=128, metadata={"help": "MLP-Mixer channel-mixing hidden size"})
    adaln: bool = field(default=True, metadata={"help": "AdaLN-Zero conditioning (off: cross-attention only)"})
    diffusion_steps: int = field(default=20, metadata={"help": "denoising steps K"})
    alpha_bar_min: float = field(default=1e-9, metadata={"help": "ᾱ_K at the noisiest step"})
    first_noise: float = field(default=0.0031, metadata={"help": "1 - ᾱ_1 at the cleanest step"})
    sample_sigma_min: float = field(default=0.0, metadata={"help": "lower clamp of the sampling std"})
    logprob_sigma_min: float = field(default=0.1, metadata={"help": "lower clamp of the std in log-likelihoods"})
    denoise_gamma: float = field(default=0.9, metadata={"help": "per-step discount over denoising steps"})

    def __post_init__(self) -> None:
        positive = ("num_agents", "num_polylines", "num_points", "num_lights", "plan_steps", "exec_steps", "dim",
                    "heads", "encoder_layers", "encoder_knn", "denoiser_rounds", "cross_knn", "mixer_tokens",
                    "mixer_token_hidden", "mixer_channel_hidden", "diffusion_steps")
        for name in positive:
            if getattr(self, name) < 1:
                raise ValueError(f"PlannerConfig.{name} must be >= 1, got {getattr(self, name)}")
        if self.num_points < 2:
            raise ValueError(f"PlannerConfig.num_points must be >= 2, got {self.num_points}")
        if self.exec_steps > self.plan_steps:
            raise ValueError(f"PlannerConfig.exec_steps ({self.exec_steps}) exceeds plan_steps ({self.plan_steps})")
        if self.dim % self.heads:
            raise ValueError(f"PlannerConfig.dim ({self.dim}) must be a multiple of heads ({self.heads})")
        if self.dt <= 0:
            raise ValueError(f"PlannerConfig.dt must be > 0, got {self.dt}")
        if not 0 < self.alpha_bar_min < 1 - self.first_noise < 1:
            raise ValueError(f"PlannerConfig: need 0 < alpha_bar_min ({self.alpha_bar_min}) < 1 - first_noise "
                             f"({1 - self.first_noise}) < 1")
        if self.sample_sigma_min < 0 or self.logprob_sigma_min <= 0:
            raise ValueError("PlannerConfig: sample_sigma_min must be >= 0 and logprob_sigma_min > 0")
        if not 0 < self.denoise_gamma <= 1:
            raise ValueError(f"PlannerConfig.denoise_gamma must be in (0, 1], got {self.denoise_gamma}")

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, values: dict[str, Any]) -> PlannerConfig:
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise ValueError(f"PlannerConfig: unknown fields {unknown}")
        return cls(**values)

    def differences(self, other: PlannerConfig) -> list[str]:
        """Fields that differ, as 'name: mine != other'."""
        return [f"{f.name}: {getattr(self, f.name)!r} != {getattr(other, f.name)!r}"
                for f in dataclasses.fields(self) if getattr(self, f.name) != getattr(other, f.name)]


PRESETS: dict[str, PlannerConfig] = {
    # The paper's planner.
    "paper": PlannerConfig(name="paper"),
    # Trains on a 2-core CPU in minutes: same horizon structure (T_a=10, K=20), 4 s plans, narrow tokens.
    "small": PlannerConfig(name="small", num_agents=8, num_polylines=64, num_points=20, num_lights=8, plan_steps=40,
                           dim=64, heads=4, encoder_layers=2, encoder_knn=24, denoiser_rounds=2, cross_knn=24,
                           mixer_tokens=16, mixer_token_hidden=32, mixer_channel_hidden=64),
}


def get_preset(preset: str, **overrides: Any) -> PlannerConfig:
    if preset not in PRESETS:
        raise ValueError(f"unknown planner preset {preset!r}; choose from {', '.join(PRESETS)}")
    return dataclasses.replace(PRESETS[preset], **overrides)
