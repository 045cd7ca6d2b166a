"""One epoch of VG-GRPO updates over a rollout buffer of groups: mini-batches of sampled (candidate,
denoising step) pairs, so an update never pushes all G × K chain steps through the network.

A mini-batch goes through the network as one batch, one scene row per pair (its group's scene, its
candidate's chain). Per pair: the current policy's log-likelihood (with gradients), the behaviour one
stored with the group (θ_old), the frozen reference's, the candidate's gated advantage and the step's
discount; the loss is `scorp_sumo.posttrain.loss.vggrpo_loss`. Groups the gate drops contribute no pair.

Likelihoods: ``likelihood="sum"`` (default) is a transition's joint log-likelihood over the CAVs' T_p × 2
controls, so the clip range [1 − 0.15, 1 + 0.2] bounds the change of the joint density and β weighs the
joint KL; ``"mean"`` divides by the number of those controls, as DDPO and Flow-GRPO do for images. With
"mean" the ratio hardly ever leaves the clip range and the KL term is ~1/(CAVs · T_p · 2) as strong.

Credit: ``credit="scene"`` (the paper's) weighs a pair's joint transition by its candidate's advantage of
the scene's R_ENV; ``"agent"`` makes each kept CAV row's transition a sample of its own, with that row's
log-likelihoods and the advantage of its own R_ENV (`Group.agent_rewards`), gated per row.

What these choices measured (likelihoods, credit, mini-batch size, learning rates and the reward variants
run on top of them): docs/posttrain-experiments.md.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from scorp_sumo.planner import Planner
from scorp_sumo.posttrain.advantage import GATE, group_advantages, group_branches
from scorp_sumo.posttrain.loss import CLIP, KL_MAX, vggrpo_loss
from scorp_sumo.posttrain.rollout import Group
from scorp_sumo.scene import SceneContext

CREDITS = ("scene", "agent")


def gated_advantages(groups: Sequence[Group], gate: tuple[float, float] | None, credit: str = "scene",
                     scale: str = "group") -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """What the update's gate makes of ``groups`` (at least one): each candidate's advantage, (N, G) of the
    scene's R_ENV (``credit="scene"``) or (N, G, A) of each CAV row's own (``"agent"``, 0 on the rows it drops
    and on non-CAV rows); the groups it keeps, (N,) bool (``"agent"``: those with a kept CAV row); and the gate's
    branch (`advantage.group_branches`: DROPPED, RAW, NORMALISED) of each thing it gates, (U,) long: a group
    each under scene credit, a CAV row of a group each under agent credit (the units of the log's counts)."""
    if credit not in CREDITS:
        raise ValueError(f"credit must be one of {CREDITS}, got {credit!r}")
    if credit == "scene":
        rewards = torch.stack([torch.as_tensor(g.rewards, dtype=torch.float32) for g in groups])  # (N, G)
        advantages, kept = group_advantages(rewards, gate, scale=scale)  # (N, G), (N,)
        return advantages, kept, group_branches(rewards, gate, scale)
    own = torch.stack([torch.as_tensor(g.agent_rewards, dtype=torch.float32).T for g in groups])  # (N, A, G)
    cav = torch.cat([g.agents for g in groups])  # (N, A)
    advantages, kept_rows = group_advantages(own, gate, scale=scale, mask=cav)  # (N, A, G), (N, A)
    return advantages.transpose(1, 2), kept_rows.any(-1), group_branches(own, gate, scale, cav)[cav]


def pairs_of(groups: Sequence[Group], gate: tuple[float, float] | None, generator: torch.Generator,
             per_group: int = 0, credit: str = "scene", scale: str = "group") -> tuple[torch.Tensor, torch.Tensor]:
    """Every (group, candidate, chain position) of the groups the gate keeps, or ``per_group`` of each drawn
    without replacement (0: all G × K), shuffled: (N, 3) long, and the advantage of each (`gated_advantages`):
    (N,) of the scene's R_ENV (``credit="scene"``, the paper's), or (N, A) of each CAV row's own R_ENV, gated per
    row (``"agent"``: a row the gate drops, or no CAV row, has advantage 0 and takes no part in the loss; a group
    is kept while one of its rows is). ``scale``: `group_advantages`' (``"batch"``: one scale over all kept
    groups, or rows)."""
    if not groups:
        return torch.zeros((0, 3), dtype=torch.long), torch.zeros(0)
    group_adv, kept, _ = gated_advantages(groups, gate, credit, scale)  # (N, G) or (N, G, A), (N,)
    rows, advantages = [], []
    for i, group in enumerate(groups):
        if not bool(kept[i]):
            continue
        g, k = group.chain.shape[1], group.chain.shape[2] - 1
        cand, pos = (t.flatten() for t in torch.meshgrid(torch.arange(g), torch.arange(k), indexing="ij"))
        if 0 < per_group < g * k:
            drawn = torch.randperm(g * k, generator=generator)[:per_group]
            cand, pos = cand[drawn], pos[drawn]
        rows.append(torch.stack([torch.full_like(cand, i), cand, pos], -1))
        advantages.append(group_adv[i][cand])
    if not rows:
        return torch.zeros((0, 3), dtype=torch.long), torch.zeros(0)
    rows_t, adv_t = torch.cat(rows), torch.cat(advantages)
    order = torch.randperm(len(rows_t), generator=generator)
    return rows_t[order], adv_t[order]


LIKELIHOODS = ("mean", "sum")


def likelihood_scale(agents: torch.Tensor, dims: int, likelihood: str = "sum") -> float:
    """The factor on a scene's summed transition log-likelihoods, CAV rows ``agents`` (A,) bool: 1 / (CAVs ×
    ``dims``) per control dimension (``"mean"``), 1 for the joint sum (``"sum"``)."""
    if likelihood not in LIKELIHOODS:
        raise ValueError(f"likelihood must be one of {LIKELIHOODS}, got {likelihood!r}")
    return 1.0 / max(int(agents.sum()) * dims, 1) if likelihood == "mean" else 1.0


def optimizer_step(policy: Planner, optimizer: torch.optim.Optimizer, loss: torch.Tensor, grad_clip: float,
                   where: str) -> float:
    """One update of every post-training method: a non-finite loss stops with FloatingPointError naming
    ``where``; returns the gradient norm before clipping to ``grad_clip``."""
    if not torch.isfinite(loss):
        raise FloatingPointError(f"{where}: loss is {float(loss)}")
    optimizer.zero_grad(set_to_none=True)
    loss.backward()
    grad_norm = float(nn.utils.clip_grad_norm_(policy.parameters(), grad_clip))
    optimizer.step()
    return grad_norm


def update_epoch(policy: Planner, reference: Planner, groups: Sequence[Group], optimizer: torch.optim.Optimizer,
                 generator: torch.Generator, batch_size: int = 16, beta: float = 0.1,
                 clip: tuple[float, float] = CLIP, gate: tuple[float, float] | None = GATE,
                 grad_clip: float = 1.0, likelihood: str = "sum", pairs_per_group: int = 0,
                 kl_max: float = KL_MAX, credit: str = "scene", scale: str = "group") -> list[dict[str, float]]:
    """One pass over the kept pairs (all, or ``pairs_per_group`` drawn per group) in mini-batches of
    ``batch_size``; one optimiser step each. Returns the logged figures per step (loss, surrogate, kl,
    clip_fraction, grad_norm, pairs). ``credit="agent"``: each CAV row's transition is a sample of its own, its
    ratio and KL from its own log-likelihood, its advantage from its own R_ENV (see `pairs_of`); ``scale``: the
    advantages' (`group_advantages`)."""
    pairs, advantages = pairs_of(groups, gate, generator, pairs_per_group, credit, scale)
    weights = policy.diffusion.step_weights()  # (K,) chain order
    dims = policy.config.plan_steps * 2
    log = []
    for start in range(0, len(pairs), batch_size):
        batch, adv = pairs[start:start + batch_size], advantages[start:start + batch_size]  # (P, 3), (P,)
        if credit == "agent":
            taking = adv != 0  # (P, A): the kept CAV rows (a kept row's advantage is 0 only by chance)
            if not bool(taking.any()):
                continue
        mine = [groups[i] for i in batch[:, 0].tolist()]
        cand, pos = batch[:, 1].tolist(), batch[:, 2:3]  # pair p: candidate cand[p]'s transition pos[p]
        scenes, row = torch.unique(batch[:, 0], return_inverse=True)  # the batch's scenes (U,), each pair's (P,)
        context = SceneContext.cat([groups[i].context for i in scenes.tolist()])  # U scenes: one batched encode
        trimmed = context.trimmed()
        encoding = policy.model.encode(trimmed).select(row)  # one row per pair, shared per scene
        with torch.no_grad():
            reference_encoding = reference.model.encode(trimmed).select(row)
        chain = torch.cat([g.chain[:, c] for g, c in zip(mine, cand, strict=True)])[:, None]  # (P, 1, K+1, A, T_p, 2)
        agents = torch.cat([g.agents for g in mine])  # (P, A)
        first = torch.zeros_like(pos)  # (P, 1): the one candidate of each row
        step_weights = weights[batch[:, 2]]  # (P,)
        if credit == "scene":
            scale = torch.tensor([likelihood_scale(g.agents[0], dims, likelihood) for g in mine])  # (P,)
            logp = scale * policy.transition_log_prob(context, chain, first, pos, agents, encoding)[:, 0]  # (P,)
            with torch.no_grad():
                logp_ref = scale * reference.transition_log_prob(context, chain, first, pos, agents,
                                                                 reference_encoding)[:, 0]  # (P,)
            logp_old = scale * torch.stack([(g.log_probs[0, c, int(k)] * g.agents[0]).sum()
                                            for g, c, k in zip(mine, cand, pos[:, 0], strict=True)])  # (P,)
        else:  # one sample per kept CAV row of each pair
            scale = likelihood_scale(torch.ones(1, dtype=torch.bool), dims, likelihood)  # one CAV's controls
            logp = scale * policy.transition_log_prob(context, chain, first, pos, agents, encoding,
                                                      per_agent=True)[:, 0]  # (P, A)
            with torch.no_grad():
                logp_ref = scale * reference.transition_log_prob(context, chain, first, pos, agents,
                                                                 reference_encoding, per_agent=True)[:, 0]  # (P, A)
            logp_old = scale * torch.stack([g.log_probs[0, c, int(k)]
                                            for g, c, k in zip(mine, cand, pos[:, 0], strict=True)])  # (P, A)
            logp, logp_ref, logp_old = logp[taking], logp_ref[taking], logp_old[taking]  # (S,)
            step_weights = step_weights[:, None].expand_as(taking)[taking]
            adv = adv[taking]
        loss, stats = vggrpo_loss(logp, logp_old, logp_ref, adv, step_weights, beta, clip, kl_max)
        grad_norm = optimizer_step(policy, optimizer, loss, grad_clip, f"VG-GRPO mini-batch {start // batch_size}")
        log.append({"loss": float(loss.detach()), **stats, "grad_norm": grad_norm, "pairs": len(batch)})
    return log


__all__ = ["CREDITS", "LIKELIHOODS", "gated_advantages", "likelihood_scale", "pairs_of", "update_epoch"]
