"""One epoch of VG-GRPO updates over a rollout buffer of groups: mini-batches of sampled (candidate,
denoising step) pairs, so an update never pushes all G × K chain steps through the network.

Per pair: the current policy's log-likelihood (with gradients), the behaviour one stored with the group
(θ_old), the frozen reference's, the candidate's gated advantage and the step's discount; the loss is
`scorp_sumo.posttrain.loss.vggrpo_loss`. Groups the gate drops contribute no pair.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from scorp_sumo.planner import Planner
from scorp_sumo.posttrain.advantage import GATE, group_advantages
from scorp_sumo.posttrain.loss import CLIP, vggrpo_loss
from scorp_sumo.posttrain.rollout import Group


def pairs_of(groups: Sequence[Group], gate: tuple[float, float] | None,
             generator: torch.Generator) -> tuple[torch.Tensor, torch.Tensor]:
    """Every (group, candidate, chain position) of the groups the gate keeps, shuffled: (N, 3) long, and the
    advantage of each (N,)."""
    rows, advantages = [], []
    for i, group in enumerate(groups):
        adv, kept = group_advantages(torch.as_tensor(group.rewards, dtype=torch.float32), gate)  # (G,), ()
        if not bool(kept):
            continue
        g, k = group.chain.shape[1], group.chain.shape[2] - 1
        cand, pos = torch.meshgrid(torch.arange(g), torch.arange(k), indexing="ij")
        rows.append(torch.stack([torch.full((g * k,), i), cand.flatten(), pos.flatten()], -1))
        advantages.append(adv[cand.flatten()])
    if not rows:
        return torch.zeros((0, 3), dtype=torch.long), torch.zeros(0)
    rows_t, adv_t = torch.cat(rows), torch.cat(advantages)
    order = torch.randperm(len(rows_t), generator=generator)
    return rows_t[order], adv_t[order]


def update_epoch(policy: Planner, reference: Planner, groups: Sequence[Group], optimizer: torch.optim.Optimizer,
                 generator: torch.Generator, batch_size: int = 16, beta: float = 0.1,
                 clip: tuple[float, float] = CLIP, gate: tuple[float, float] | None = GATE,
                 grad_clip: float = 1.0) -> list[dict[str, float]]:
    """One pass over all kept pairs in mini-batches of ``batch_size``; one optimiser step each. Returns the
    logged figures per step (loss, surrogate, kl, clip_fraction, grad_norm, pairs)."""
    pairs, advantages = pairs_of(groups, gate, generator)
    weights = policy.diffusion.step_weights()  # (K,) chain order
    log = []
    for start in range(0, len(pairs), batch_size):
        by_group = torch.argsort(pairs[start:start + batch_size, 0], stable=True)  # each group's pairs together
        batch, adv = pairs[start:start + batch_size][by_group], advantages[start:start + batch_size][by_group]
        logp, logp_old, logp_ref = [], [], []
        for i in batch[:, 0].unique_consecutive().tolist():
            mine = batch[:, 0] == i
            group = groups[i]
            cand, pos = batch[mine, 1][None], batch[mine, 2][None]  # (1, P_i)
            logp.append(policy.transition_log_prob(group.context, group.chain, cand, pos, group.agents)[0])
            with torch.no_grad():
                logp_ref.append(reference.transition_log_prob(group.context, group.chain, cand, pos, group.agents)[0])
            logp_old.append((group.log_probs[0, cand[0], pos[0]] * group.agents).sum(-1))
        loss, stats = vggrpo_loss(torch.cat(logp), torch.cat(logp_old), torch.cat(logp_ref), adv,
                                  weights[batch[:, 2]], beta, clip)
        if not torch.isfinite(loss):
            raise FloatingPointError(f"post-training loss is {float(loss)} at mini-batch {start // batch_size}")
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        grad_norm = float(nn.utils.clip_grad_norm_(policy.parameters(), grad_clip))
        optimizer.step()
        log.append({"loss": float(loss.detach()), **stats, "grad_norm": grad_norm, "pairs": len(batch)})
    return log


__all__ = ["pairs_of", "update_epoch"]
