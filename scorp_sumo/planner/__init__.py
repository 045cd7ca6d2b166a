"""SCORP diffusion planner: scene encoder, multi-agent denoiser, DDPM sampler and checkpoints."""

from scorp_sumo.planner.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from scorp_sumo.planner.diffusion import Diffusion
from scorp_sumo.planner.model import PlannerModel
from scorp_sumo.planner.planner import Planner, PlanOutput
from scorp_sumo.planner.presets import PRESETS, PlannerConfig, get_preset

__all__ = [
    "PRESETS", "CheckpointError", "Diffusion", "PlanOutput", "Planner", "PlannerConfig", "PlannerModel",
    "get_preset", "load_checkpoint", "save_checkpoint",
]
