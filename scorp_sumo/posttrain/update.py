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
Measured on the small preset (15 iterations, seed 0, 18 closed-loop episodes on the training scenarios):
"mean" drove the planner faster and into more collisions (CR 2.8 → 11.1 %, AS 10.6 → 13.3 m/s), "sum"
did not (CR 0.0 %, AS 10.8 m/s).

Credit: ``credit="scene"`` (the paper's) weighs a pair's joint transition by its candidate's advantage of
the scene's R_ENV; ``"agent"`` makes each kept CAV row's transition a sample of its own, with that row's
log-likelihoods and the advantage of its own R_ENV (`Group.agent_rewards`), gated per row. Measured
(scripts/posttrain_experiment.py, 15 iterations, seeds 0-2, 30 held-out windows each): "agent" CR 14.2 %,
OR 48.6 %; "scene" CR 13.9 %, OR 50.6 %; the pre-trained planner CR 14.4 %, OR 48.6 %: neither moves the
held-out figures beyond the spread between seeds in that budget (with 480 pairs per step at lr 5e-5: the
last item below).

Mini-batch size on a CPU budget. A transition's score (x − μ) / σ² spans the CAVs' T_p × 2 control dimensions,
almost all of them sampling noise the reward does not depend on; a mini-batch of 16 pairs is mostly that noise,
and Adam turns it into full-size steps. On 4 fixed scenes (fast reward, 16 groups of 40 pairs per update,
the expected R_ENV under fixed sampling noise): B = 16 at lr 1e-5 moved it 1.577 → 1.592 in 12 updates, at
lr 1e-4 it fell to 1.238 in 8; B = 160 at lr 1e-4 raised it steadily, 1.577 → 1.716 in 8. In the closed loop
(15 iterations of 6 episodes, seeds 0-2, scored on 30 held-out windows per seed) on the six bundled
scenarios, B = 480 at lr 1e-4: reward slopes +0.023, +0.013, +0.017 per iteration (B = 16, lr 1e-5: −0.011,
−0.010, +0.031; on the same episodes B = 480 is +0.31, −0.15, +0.02 above it on average: the episodes' own
variety is in both); held-out OR 48.6 ± 0.5 → 39.2 ± 8.3 % (lower for every seed), CR 14.4 ± 0.5 → 19.7 ±
4.9 % (higher for the two seeds whose planner got faster, AS 8.2 → 9.7 and 9.0 m/s). On 48 windows generated
on the pre-training networks (scripts/posttrain_experiment.py's default since; episodes as the held-out ones:
a recorded window, the SDC and its 3 nearest vehicles as CAVs):
- lr 1e-4: OR 37.5 / 30.0 / 60.8 %, CR 15.8 / 10.8 / 19.2 % (seed 2 got faster, 9.3 m/s, and worse in both);
  KL to the reference 1.9-2.5 per control dimension by the end.
- lr 5e-5 (the script's default until per-CAV credit, below): OR 45.0 / 33.3 / 41.7 % (48.6 ± 0.5 → 40.0 ±
  6.0), CR 15.8 / 15.8 / 14.2 % (14.4 ± 0.5 → 15.3 ± 1.0), AS 8.2 → 8.3 m/s; KL 0.8-1.0 by the end.
- lr 1e-4 with --w-collision 32 (seed 0): OR 35.8 %, CR 16.7 %; on the same episodes the candidates'
  collision rate per iteration did not fall below that of the run at 8.
- lr 5e-5, seed 0, reward shaped toward CR (`RewardConfig`): --collision-persists (a contact costs the rest
  of the horizon) OR 49.2 → 35.8 %, CR 14.2 → 15.0 %, AS 8.2 → 8.6 m/s; with --clip-progress --s-max 1.4 as
  well (no progress reward beyond 14 m/s, the held-out networks' limit being 12.9) OR 35.0 %, CR 15.8 %;
  on 30 training windows CR 10.8 → 11.7 and → 15.0 %. The reward itself ranks collisions right: executing
  the best of G = 10 candidates by their SUMO-branch R_ENV, as the rollouts do, the pre-trained planner
  scores CR 10.0 %, OR 30.8 % on the same 30 held-out windows (one sample: 14.2 %, 49.2 %); over seeds 0-2
  CR 9.4 ± 0.5 %, OR 27.5 ± 3.8 % (one sample: 14.4 ± 0.5 %, 48.6 ± 0.5 %). 15 iterations carry the
  off-road part of that gap into the policy, not the collision part.
- More iterations (seed 0, the lr 5e-5 run resumed to 25): OR 44.2 %, CR 17.5 % (at 15: 45.0 %, 15.8 %).
- lr 5e-5, seed 0, --collision-persists with --advantage-scale batch (one scale over the rollout batch, so
  a group where a candidate collides outweighs the many that differ by progress only): OR 49.2 → 51.7 %,
  CR 14.2 → 18.3 %; on 30 training windows OR 46.7 → 50.8 %, CR 10.8 → 15.0 %: worse in both.
- lr 5e-5, --collision-persists with --credit agent (scripts/posttrain_experiment.py's default since), seeds
  0-2: reward slopes +0.015, +0.006, +0.017 per iteration; held-out OR 48.6 ± 0.5 → 40.6 ± 4.7 % (45.8 / 36.7
  / 39.2, lower for every seed), CR 14.4 ± 0.5 → 13.9 ± 0.5 % (14.2 → 14.2, 14.2 → 14.2, 15.0 → 13.3: two
  CAVs of 120 fewer for one seed, equal for two), AS 8.2 → 8.5 m/s; on 30 training windows OR 47.2 → 42.5 %
  but CR 11.7 ± 2.2 → 12.8 ± 0.5 %. On all 60 held-out windows (--episodes 60): OR 47.1 ± 4.6 → 40.6 ± 3.2 %
  (42.1 → 37.1, 51.3 → 43.3, 47.9 → 41.3), CR 18.8 ± 1.5 → 19.2 ± 2.2 % (17.1 → 16.7, 20.0 → 20.8, 19.2 →
  20.0): the collision figure moves within the spread between seeds and episodes; off-road falls.
- The same on the faster update (each scene encoded once per mini-batch, oneDNN kernels: 17-29 s an
  iteration instead of 75-105 s; plans differ in the last bits, so runs diverge from the above after the
  first update), all 60 held-out windows, seeds 0-2: reward slopes +0.001, +0.009, +0.011; OR 47.2 ± 4.7 →
  42.4 ± 4.6 % (42.1 → 37.1, 51.3 → 44.6, 48.3 → 45.4), CR 18.8 ± 1.5 → 19.0 ± 2.7 % (17.1 → 16.3, 20.0 →
  21.7, 19.2 → 19.2), AS 8.5 → 8.8 m/s; 60 training windows CR 13.5 ± 2.0 → 12.5 ± 2.6 %, OR 44.7 → 41.7 %.
  Resumed to 45 iterations: CR 20.8 ± 2.2 % (18.3, 21.7, 22.5), OR 43.9 ± 4.6 %, AS 9.1 m/s, reward slopes
  −0.002, +0.002, +0.004: more iterations make the planner faster, not safer.
- Best-of-G distillation beside the policy gradient (`--distill-epochs 4`, run.py; the same experiment and
  episodes, all 60 held-out windows). On every CAV row of the executed candidates (`--distill-rows all`,
  seed 0): CR 17.1 → 40.4 %, OR 42.1 → 70.0 %, AS 8.4 → 15.8 m/s, the progress reward's s_max: imitating
  the best of G compounds its bias to speed each iteration. Only on the rows the executed plan keeps clear of
  a collision another candidate has (`averted`, 13-41 rows an iteration), seeds 0-2: CR 18.8 ± 1.5 → 22.9 ±
  6.5 % (30.4, 19.2, 19.2), OR 47.2 → 55.6 ± 7.3 %, AS 8.5 → 11.2 m/s; 60 training windows CR 13.5 → 16.4 %.
  Worse in both, and faster: the averted-collision plans are not the slower ones.
- A headway penalty in R_ENV (`--w-headway`, metrics/reward.py: a step at which the CAV would reach another
  agent within `--headway-s` at its speed), so that the steps before a contact and the near misses carry a
  signal; same experiment, seeds 0-2, all 60 held-out windows. --w-headway 4 (1 s): CR 18.8 ± 1.5 → 18.6 ±
  2.4 % (17.1 → 15.8, 20.0 → 20.4, 19.2 → 19.6: lower for one seed), OR 47.2 → 43.2 ± 2.8 %, AS 8.5 → 8.7
  m/s; training windows CR 13.5 → 12.4 ± 4.3 %. --w-headway 8 --headway-s 1.5: CR 19.7 ± 2.7 %, OR 41.5 ±
  4.3 %, AS 8.8 m/s. Off-road falls as before; collisions stay within the spread between seeds.
  --w-headway 4 resumed to 30 iterations: CR 17.5 ± 0.8 % (16.7, 18.3, 17.5: lower for every seed), OR
  41.1 ± 4.7 % on those 60 windows; but on 60 fresh windows of the same held-out networks (generate seed
  5000, never scored before) CR 17.1 ± 3.8 → 19.7 ± 1.9 %, OR 49.0 → 44.7 %: after many variants scored on
  them, the 60 windows select; the collision figure is within the sampling noise (the pre-trained planner
  alone reads CR 12.9-20.4 % on the fresh windows across evaluation seeds).
- Scored on 360 windows generated afresh on the held-out networks (scripts/posttrain_experiment.py
  --held-out-windows 360: generate seed 6000, demand 0.6 / 1 / 1.5), post − pre paired on the same episodes
  (mean ± standard error): that 30-iteration run, CR +2.4 ± 0.9, −0.5 ± 0.8, +1.3 ± 0.8 points (pooled +1.1
  ± 0.5; 21.3 ± 1.1 → 22.3 ± 0.9 %), OR −9.2 ± 1.1, −4.4 ± 0.8, −5.8 ± 1.0 (pooled −6.5 ± 0.6; 45.7 → 39.2
  %), AS +0.35 m/s. Off-road falls for certain; collisions rise by about a point.
- Seed 0, --w-headway 4, 40 iterations on 240 training windows (generate seed 2000, demand 0.6 / 1 / 1.5;
  the 48 above are its first), paired on the 60 held-out windows: CR −0.4 ± 1.8, OR −6.3 ± 2.4 points; on
  30 training windows CR +3.3 ± 2.6, OR −11.7 ± 2.9. The same executing one sample of the policy instead of
  the best (`--execute sample`, rollout.py), so the rollouts visit the states the planner reaches by itself:
  CR −0.4 ± 1.8, OR −8.8 ± 2.8; training windows CR +2.5 ± 1.8, OR −8.3 ± 3.0. Driving the 120 validation
  windows (those 60 and the 60 fresh ones) with the rollouts' sampling std (σ_min 0.2 instead of the DDPM
  std) raises CR for both planners (pre-trained 22.5 %) and leaves the difference within its error (−1.0 ±
  1.5 and −0.4 ± 1.5). Neither more and denser training scenes nor on-policy states carry the collision
  part of best-of-G into the policy.
- A gate that keeps only the CAV rows whose candidates differ by more than progress (`--gate 0.3,0.6`: a
  1 m/s speed difference is ~0.27 of a step's reward, a contact at mid-horizon ~4; 52-92 % of groups
  dropped, 71 % on average), seed 0, 30 iterations on the 48 windows: on the 60 held-out windows CR −2.5 ±
  2.1, OR −8.3 ± 3.0 points, but on the 120 validation windows CR −0.2 ± 1.4, OR −8.8 ± 1.9; training
  windows CR +1.7 ± 2.9; seed 1: CR +0.6 ± 1.3, OR −6.7 ± 1.5 on the 120. Concentrating the update on the
  groups with contacts does not lower CR either.
- Where the collision part is lost: on the scenes it trains on, the update does lower CR, but only with many
  visits per scene. Seed 0, 30 iterations of 4 episodes on 4 training windows where the pre-trained planner
  collides (one per episode, each visited 30 times): the candidates' collision rate falls from 0.27 (first 5
  iterations) to 0.19 (last 5), and driving those 4 windows 10 times each with fresh seeds, CR 58.1 → 48.8 %
  (paired −9.4 ± 4.4 points), OR −6.9 ± 2.4. Spread over 91 such windows (those of the 240 where the
  pre-trained planner collided with evaluation seed 0; 30 iterations of 6 episodes, each window visited about
  twice), CR rises on those same windows under a fresh seed (+2.8 ± 1.3 points, OR −5.5 ± 1.9, AS +0.26 m/s)
  and on the 120 validation windows (+1.5 ± 1.6, OR −7.3 ± 1.9); with all 200 pairs per group instead of 40
  (5 times the update work per episode) +1.7 ± 2.0 on them and +0.2 ± 1.6 on the 120 (OR −4.8 ± 1.8, AS
  +0.34 m/s). What a scene's contacts teach stays with that scene, while what every group teaches (keep to
  the road, go faster) carries over: in a 30-minute CPU budget, too few visits per scene. Both levers
  together on the 91 windows (`--gate 0.3,0.6`, 200 pairs per group), on the 120: CR −1.3 ± 1.5, OR −9.4 ±
  1.8 points, AS +0.16 m/s after 30 iterations; its checkpoint one iteration earlier read CR +1.5 ± 1.6:
  from one iteration to the next CR moves by more than the differences measured here. On the 360 windows
  (seed 0): CR +1.1 ± 1.0, OR −11.2 ± 1.2 points, AS +0.08 m/s.
- Whose contacts they are: of the pre-trained planner's 88 counted collisions on the 120 validation windows
  (evaluation seed 0), 50 are with another CAV, 16 of those the rear-ended CAV's; SUMO's own driver taking
  the CAVs over collides twice (CR 0.4 %). With per-CAV credit the CAV hit from behind is penalised too, and
  its escaping candidates are the faster ones. `--at-fault` (RewardConfig.at_fault, nuPlan's rule) charges
  only the agent at fault: on the 91 collision windows, seed 0, scored on the 360 held-out windows (seed 0),
  CR +0.4 ± 0.8, OR −5.0 ± 0.8 points, AS +0.34 m/s; the same run without it CR +2.5 ± 0.7, OR −8.0 ± 1.0,
  AS +0.22: paired between the two, at-fault CR −2.1 ± 0.7, OR +3.0 ± 0.8 points (4 of its 180 episodes,
  the scenes without background agents, were skipped by a defect since fixed). Seed 1 (none skipped), 360
  windows with evaluation seed 1: CR −0.3 ± 0.9, OR −4.8 ± 0.9 points, AS +0.28 m/s. On the 120 validation
  windows the order is the other way round: pre-trained 88, without 95, at-fault 102 collisions of 480 CAVs
  (scripts/collision_anatomy.py; head-on contacts with oncoming traffic 13 → 21 and 15, at higher speed).
  With the gate and 200 pairs as well (seed 0, 360 windows): CR +0.8 ± 0.8, OR −6.7 ± 1.2 points, AS +0.07
  (without --at-fault: CR +1.1, OR −11.2). The difference between two runs' checkpoints is within the spread
  of one run's; no variant lowers CR.
- Without the progress term (`--w-efficiency 0 --at-fault`: R_ENV is −8 R_coll − R_offroad), the same 91 windows
  and 30 iterations (19.0-21.8 min a run), seeds 0-2: the candidates' collision rate falls during training for
  every seed (0.096 → 0.076, 0.094 → 0.081, 0.099 → 0.064, first against last 5 iterations; with progress 0.097 →
  0.089 and 0.110 → 0.088). On the 360 held-out windows (evaluation seed 0): CR −0.8 ± 0.8, 0.0 ± 0.8, −0.2 ± 0.9
  points (20.97 → 20.65 ± 0.39 %, mean ± std over the seeds), OR −9.5 ± 1.0, −11.7 ± 1.1, −10.8 ± 1.1 (45.83 →
  35.19 ± 1.08 %), AS −0.45, −0.34, −0.33 m/s (7.79 → 7.41); evaluation seed 1: CR −2.4 ± 0.9, −1.6 ± 0.9, −1.9 ±
  0.9 (22.43 → 20.44 ± 0.42 %); seed 2: CR −1.5 ± 0.8, −1.3 ± 0.9, −1.7 ± 0.9 (20.35 → 18.87 ± 0.21 %). All three
  pooled (1080 episodes a checkpoint, `scripts/posttrain_experiment.py --train-data mined --eval-seeds 0 1 2`,
  README): CR 21.25 → 19.98 ± 0.31 %, paired −1.57 ± 0.48, −0.95 ± 0.49, −1.27 ± 0.52 points; OR 45.69 → 35.49 ±
  1.07 %; AS 7.76 → 7.38 m/s. On the 120 validation windows
  (scripts/collision_anatomy.py, evaluation seed 0): 70, 85, 73 collisions of 480 CAVs against the pre-trained
  planner's 88 (CR 18.3 → 15.8 ± 1.6 %), 36, 45, 34 of them with another CAV (50), head-on with oncoming traffic
  14 for seed 0 (13). With progress every run got faster (AS +0.07 to +0.35 m/s on the 360) and CR did not fall
  beyond its error there; without it the planner drives 5 % slower, leaves the road as seldom as the best variant
  above (−11.2 points), and CR falls for every seed, on the 120 and on the 360 (there by 2-3 standard errors over
  the three evaluation seeds). The
  fast reward (`--reward fast --agreement-every 0`, with progress, 12 episodes an iteration, seed 0) rolls out 3.8
  times as many episodes a second as SUMO branching (360 episodes in 764 s against 180 in 1439 s) and reads CR
  +2.2 ± 0.8, OR −4.0 ± 0.9 points, AS +0.32 m/s on the 360.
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
