"""The paper's other post-training methods: SFT on demonstrations, and DPO and offline RL (AWR) on a fixed
rollout dataset collected once by the pre-trained planner in the co-simulation.

The rollout dataset (`collect`, `scorp collect`) is a torch file of plain tensors, reusable by anyone: per
outer step (group) the scene, the G candidates' denoising chains, their R_ENV rewards scored in SUMO
branches, the CAV rows and which candidate was executed. Each method's epoch reads top to bottom: batch,
likelihoods or regression losses, the pure loss (`offline_loss`), one optimiser step.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Sequence
from typing import Any

import torch

from converters.files import replace_file
from scorp_sumo.dynamics import rollout
from scorp_sumo.planner import CheckpointError, Planner
from scorp_sumo.posttrain.offline_loss import awr_weights, dpo_loss, weighted_regression
from scorp_sumo.posttrain.rollout import Group
from scorp_sumo.posttrain.update import likelihood_scale, optimizer_step
from scorp_sumo.scene import SceneContext
from scorp_sumo.train.pretrain import pretrain_loss, pretrain_rows

ROLLOUTS_FORMAT, ROLLOUTS_VERSION = "scorp-rollouts", 1


def save_rollouts(path: str | os.PathLike[str], groups: Sequence[Group], planner: Planner, source: str) -> None:
    """Write the groups as a rollout dataset into ``path`` (its folder exists), atomically (`replace_file`)."""
    data = {"format": ROLLOUTS_FORMAT, "version": ROLLOUTS_VERSION, "planner": planner.config.to_dict(),
            "source": source, "groups": [
                {"context": {f.name: getattr(g.context, f.name) for f in dataclasses.fields(SceneContext)},
                 "chain": g.chain, "agents": g.agents, "rewards": torch.as_tensor(g.rewards, dtype=torch.float64),
                 "best": int(g.best)} for g in groups]}
    replace_file(path, lambda tmp: torch.save(data, tmp))


@dataclasses.dataclass(frozen=True)
class Sample:
    """One group of a rollout dataset."""

    context: SceneContext  # (1, ...)
    chain: torch.Tensor  # (1, G, K+1, A, T_p, 2)
    agents: torch.Tensor  # (1, A) bool
    rewards: torch.Tensor  # (G,)
    best: int


def load_rollouts(path: str | os.PathLike[str], planner: Planner) -> list[Sample]:
    """The groups of a rollout dataset planned by ``planner``'s architecture; one-line errors naming the file."""
    try:
        data = torch.load(path, map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise FileNotFoundError(f"{path}: no such rollout dataset (write one with scorp collect)") from None
    except Exception as err:  # any unreadable file is the same error to the user
        raise CheckpointError(f"{path}: not a rollout dataset ({str(err).splitlines()[0]})") from None
    if not isinstance(data, dict) or data.get("format") != ROLLOUTS_FORMAT:
        raise CheckpointError(f"{path}: not a rollout dataset (no {ROLLOUTS_FORMAT!r} format mark)")
    if data.get("version") != ROLLOUTS_VERSION:
        raise CheckpointError(f"{path}: rollout dataset version {data.get('version')}, this reads {ROLLOUTS_VERSION}")
    if data["planner"] != planner.config.to_dict():
        raise CheckpointError(f"{path}: collected with planner preset {data['planner'].get('name')!r}, which is not "
                              f"the architecture of {planner.config.name!r} being trained")
    if not data["groups"]:
        raise CheckpointError(f"{path}: the rollout dataset holds no group")
    return [Sample(SceneContext(**g["context"]), g["chain"], g["agents"], g["rewards"].float(), int(g["best"]))
            for g in data["groups"]]


def preference_pairs(samples: Sequence[Sample]) -> list[tuple[int, int, int]]:
    """(group, preferred, dispreferred): the best and the worst candidate of every group whose rewards differ."""
    out = []
    for i, s in enumerate(samples):
        best, worst = int(s.rewards.argmax()), int(s.rewards.argmin())
        if s.rewards[best] > s.rewards[worst]:
            out.append((i, best, worst))
    return out


def pair_log_probs(planner: Planner, samples: Sequence[Sample], pairs: Sequence[tuple[int, int, int]],
                   positions: torch.Tensor, likelihood: str = "sum") -> tuple[torch.Tensor, torch.Tensor]:
    """(P,) log-likelihoods of the preferred and of the dispreferred chains of ``pairs``, each summed over the
    same sampled denoising transitions ``positions`` (P, M) and the CAV rows (scaled as ``likelihood``)."""
    mine = [samples[i] for i, _, _ in pairs]
    context = SceneContext.cat([s.context for s in mine])  # one scene row per pair
    chain = torch.cat([s.chain[:, [good, bad]] for s, (_, good, bad) in zip(mine, pairs, strict=True)])  # (P, 2, ..)
    agents = torch.cat([s.agents for s in mine])  # (P, A)
    m = positions.shape[1]
    candidate = torch.cat([torch.zeros_like(positions), torch.ones_like(positions)], 1)  # (P, 2M)
    logp = planner.transition_log_prob(context, chain, candidate, positions.repeat(1, 2), agents)  # (P, 2M)
    scale = torch.tensor([likelihood_scale(s.agents[0], planner.config.plan_steps * 2, likelihood) for s in mine])
    logp_w, logp_l = scale * logp[:, :m].sum(1), scale * logp[:, m:].sum(1)  # (P,), (P,)
    # A pair of one chain twice is one likelihood: computed in two batch rows it would differ in rounding.
    same = torch.tensor([good == bad for _, good, bad in pairs])
    return logp_w, torch.where(same, logp_w, logp_l)


def dpo_epoch(policy: Planner, reference: Planner, samples: Sequence[Sample], optimizer: torch.optim.Optimizer,
              generator: torch.Generator, batch_size: int = 16, beta: float = 0.1, transitions: int = 4,
              grad_clip: float = 1.0, likelihood: str = "sum") -> list[dict[str, float]]:
    """One pass over the preference pairs in mini-batches; each pair's likelihoods on ``transitions`` sampled
    denoising steps (the same for both chains)."""
    pairs = preference_pairs(samples)
    order = torch.randperm(len(pairs), generator=generator).tolist()
    k = policy.config.diffusion_steps
    log = []
    for start in range(0, len(order), batch_size):
        batch = [pairs[i] for i in order[start:start + batch_size]]
        positions = torch.randint(0, k, (len(batch), transitions), generator=generator)  # (P, M)
        logp_w, logp_l = pair_log_probs(policy, samples, batch, positions, likelihood)
        with torch.no_grad():
            ref_w, ref_l = pair_log_probs(reference, samples, batch, positions, likelihood)
        loss, stats = dpo_loss(logp_w, logp_l, ref_w, ref_l, beta)
        grad_norm = optimizer_step(policy, optimizer, loss, grad_clip, f"DPO mini-batch {start // batch_size}")
        log.append({"loss": float(loss.detach()), **stats, "grad_norm": grad_norm, "samples": len(batch)})
    return log


def planned_targets(planner: Planner, sample: Sample | Group, candidates: Sequence[int] | None = None) -> SceneContext:
    """The group's scene once per candidate (G rows, or one per index of ``candidates``) with that candidate's
    plan as the target: the states the dynamics roll out from its clean controls u^0, valid on the CAV rows only
    (the policy's actions)."""
    chosen = list(range(sample.chain.shape[1])) if candidates is None else list(candidates)
    g = len(chosen)
    ctx = SceneContext.cat([sample.context] * g)
    controls = planner.normalizer.denormalize(sample.chain[0, chosen, -1])  # (G, A, T, 2)
    states = rollout(ctx.state, controls, planner.config.dt)  # (G, A, T, 4) scene frame
    valid = (sample.agents[0] & sample.context.agent_valid[0])[None, :, None].expand(g, -1, states.shape[2])
    return dataclasses.replace(ctx, target_pose=states[..., :3], target_speed=states[..., 3],
                               target_valid=valid.clone())


def awr_epoch(policy: Planner, samples: Sequence[Sample], optimizer: torch.optim.Optimizer,
              generator: torch.Generator, batch_size: int = 16, temperature: float = 0.05, max_weight: float = 20.0,
              grad_clip: float = 1.0) -> list[dict[str, float]]:
    """One pass over every candidate of every group in mini-batches: its plan regressed as in pre-training,
    weighted by `awr_weights` of its group's rewards."""
    targets = [planned_targets(policy, s) for s in samples]  # G rows each
    weights = [awr_weights(s.rewards[None], temperature, max_weight)[0] for s in samples]  # (G,) each
    items = [(i, c) for i, s in enumerate(samples) for c in range(s.chain.shape[1])]
    order = torch.randperm(len(items), generator=generator).tolist()
    log = []
    for start in range(0, len(order), batch_size):
        batch = [items[j] for j in order[start:start + batch_size]]
        ctx = SceneContext.cat([targets[i].index(slice(c, c + 1)) for i, c in batch])
        w = torch.stack([weights[i][c] for i, c in batch])  # (B,)
        losses, counts = pretrain_rows(policy.model, policy.model, policy.diffusion, ctx, generator)
        loss = weighted_regression(losses, counts, w)
        grad_norm = optimizer_step(policy, optimizer, loss, grad_clip, f"AWR mini-batch {start // batch_size}")
        log.append({"loss": float(loss.detach()), "weight_max": float(w.max()), "grad_norm": grad_norm,
                    "samples": len(batch)})
    return log


DISTILL_ROWS = ("averted", "all")


def executed_targets(planner: Planner, groups: Sequence[Group], rows: str = "averted") -> list[SceneContext]:
    """The groups' scenes (1, ...) with the executed candidate's plan, the best of G by R_ENV, as the target
    (`planned_targets`) on ``rows``: ``"all"`` its CAV rows; ``"averted"`` the CAV rows it keeps clear of the
    collision that another candidate's row has within the reward horizon (`Group.agent_collided`). Groups with
    no such row give no scene."""
    if rows not in DISTILL_ROWS:
        raise ValueError(f"executed_targets: rows must be one of {DISTILL_ROWS}, got {rows!r}")
    out = []
    for g in groups:
        demo = planned_targets(planner, g, [g.best])
        if rows == "averted":
            collided = torch.as_tensor(g.agent_collided)  # (G, A)
            averted = ~collided[g.best] & collided.any(0)  # (A,)
            demo = dataclasses.replace(demo, target_valid=demo.target_valid & averted[None, :, None])
        if bool(demo.target_valid.any()):
            out.append(demo)
    return out


def sft_epoch(policy: Planner, scenes: Sequence[SceneContext], optimizer: torch.optim.Optimizer,
              generator: torch.Generator, batch_size: int = 16, grad_clip: float = 1.0) -> list[dict[str, Any]]:
    """One pass over demonstration scenes (each (1, ...) with targets) in mini-batches: the pre-training loss."""
    order = torch.randperm(len(scenes), generator=generator).tolist()
    log = []
    for start in range(0, len(order), batch_size):
        ctx = SceneContext.cat([scenes[i] for i in order[start:start + batch_size]])
        loss = pretrain_loss(policy.model, policy.model, policy.diffusion, ctx, generator)
        grad_norm = optimizer_step(policy, optimizer, loss, grad_clip, f"SFT mini-batch {start // batch_size}")
        log.append({"loss": float(loss.detach()), "grad_norm": grad_norm, "samples": ctx.agent_valid.shape[0]})
    return log


__all__ = ["DISTILL_ROWS", "ROLLOUTS_FORMAT", "Sample", "awr_epoch", "dpo_epoch", "executed_targets", "load_rollouts",
           "pair_log_probs", "planned_targets", "preference_pairs", "save_rollouts", "sft_epoch"]
