"""Online post-training of the planner (VG-GRPO): advantages and losses as small pure functions."""

from scorp_sumo.posttrain.advantage import GATE, group_advantages
from scorp_sumo.posttrain.loss import clipped_surrogate, k3_kl, vggrpo_loss

__all__ = ["GATE", "clipped_surrogate", "group_advantages", "k3_kl", "vggrpo_loss"]
