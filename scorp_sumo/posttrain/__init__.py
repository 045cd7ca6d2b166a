"""Online post-training of the planner (VG-GRPO): advantage, loss, rollout and update, each small and swappable."""

from scorp_sumo.posttrain.advantage import GATE, group_advantages
from scorp_sumo.posttrain.loss import clipped_surrogate, k3_kl, vggrpo_loss

__all__ = ["GATE", "clipped_surrogate", "group_advantages", "k3_kl", "vggrpo_loss"]
