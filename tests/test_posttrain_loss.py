"""VG-GRPO advantages and loss against hand computations: the three gate branches, both clip edges,
the k3 estimator and the step discount."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from scorp_sumo.planner import Diffusion
from scorp_sumo.posttrain import clipped_surrogate, group_advantages, k3_kl, vggrpo_loss


def test_gate_drops_keeps_raw_and_normalises_by_the_group_std() -> None:
    rewards = torch.tensor([
        [1.00, 1.02, 0.98, 1.00],  # population std 0.01414 <= 0.03: dropped
        [1.00, 1.08, 0.92, 1.00],  # std 0.0566 in (0.03, 0.06]: raw differences from the mean
        [0.0, 1.0, 0.5, 0.5],  # std 0.3536 > 0.06: (r - mean) / std
    ])
    adv, kept = group_advantages(rewards, gate=(0.03, 0.06))
    assert kept.tolist() == [False, True, True]
    assert torch.equal(adv[0], torch.zeros(4))
    torch.testing.assert_close(adv[1], torch.tensor([0.0, 0.08, -0.08, 0.0]), atol=1e-6, rtol=0)
    std = math.sqrt((0.25 + 0.25 + 0 + 0) / 4)
    torch.testing.assert_close(adv[2], torch.tensor([-0.5, 0.5, 0.0, 0.0]) / std, atol=1e-5, rtol=0)
    # --gate none: every group normalised, the near-constant one too.
    plain, kept = group_advantages(rewards, gate=None)
    assert kept.all()
    torch.testing.assert_close(plain[0], (rewards[0] - 1.0) / (rewards[0].std(unbiased=False) + 1e-8))
    with pytest.raises(ValueError, match="std1 <= std2"):
        group_advantages(rewards, gate=(0.1, 0.05))


def test_batch_scale_keeps_each_groups_spread_and_leaves_dropped_groups_out() -> None:
    rewards = torch.tensor([
        [0.0, 0.0, 0.0, -2.0],  # a candidate collides: centred 0.5, 0.5, 0.5, -1.5
        [0.1, -0.1, 0.1, -0.1],  # progress only: std 0.1 > std2, normalised to +-1 by the group scale
        [1.0, 1.0, 1.0, 1.0],  # flat: dropped, not in the scale
        [5.0, -5.0, 5.0, -5.0],  # masked out: no group, not in the scale
    ])
    mask = torch.tensor([True, True, True, False])
    adv, kept = group_advantages(rewards, gate=(0.03, 0.06), scale="batch", mask=mask)
    assert kept.tolist() == [True, True, False, False]
    rms = math.sqrt((3 * 0.25 + 2.25 + 4 * 0.01) / 8)  # over the 8 kept centred rewards
    torch.testing.assert_close(adv[0], torch.tensor([0.5, 0.5, 0.5, -1.5]) / rms, atol=1e-6, rtol=0)
    torch.testing.assert_close(adv[1], torch.tensor([0.1, -0.1, 0.1, -0.1]) / rms, atol=1e-6, rtol=0)
    assert torch.equal(adv[2:], torch.zeros(2, 4))
    by_group, _ = group_advantages(rewards, gate=(0.03, 0.06), mask=mask)
    torch.testing.assert_close(by_group[1], torch.tensor([1.0, -1.0, 1.0, -1.0]), atol=1e-5, rtol=0)
    # The collision group weighs 1.5 / 0.1 = 15x the progress one under the batch scale, 1.73x under the group's.
    assert float(adv[0].abs().max() / adv[1].abs().max()) == pytest.approx(15.0, rel=1e-5)
    everything, kept = group_advantages(rewards[:2], gate=None, scale="batch")  # no gate: nothing dropped
    assert kept.all() and float(everything.square().mean()) == pytest.approx(1.0, rel=1e-5)
    with pytest.raises(ValueError, match="scale must be one of"):
        group_advantages(rewards, scale="global")


def test_pairs_of_batch_scale_spans_the_kept_groups_and_cav_rows() -> None:
    from types import SimpleNamespace

    from scorp_sumo.posttrain.update import pairs_of

    chain = torch.zeros(1, 4, 6, 2, 1, 2)  # G = 4, K = 5, A = 2 rows
    collide = np.array([[0.0, 9.0], [0.0, -9.0], [0.0, 9.0], [-2.0, -9.0]])  # row 1 spreads but is no CAV
    progress = np.array([[0.1, 0.0], [-0.1, 0.0], [0.1, 0.0], [-0.1, 0.0]])
    agents = torch.tensor([[True, False]])
    groups = [SimpleNamespace(chain=chain, rewards=r[:, 0], agent_rewards=r, agents=agents)
              for r in (collide, progress)]
    rms = math.sqrt((3 * 0.25 + 2.25 + 4 * 0.01) / 8)
    for credit in ("scene", "agent"):
        pairs, adv = pairs_of(groups, (0.03, 0.06), torch.Generator().manual_seed(0), credit=credit, scale="batch")
        adv = adv if credit == "scene" else adv[:, 0]
        assert pairs.shape == (40, 3)
        expected = torch.tensor(np.stack([collide[:, 0] - collide[:, 0].mean(), progress[:, 0]]),
                                dtype=torch.float32) / rms  # (2, G)
        torch.testing.assert_close(adv, expected[pairs[:, 0], pairs[:, 1]], atol=1e-6, rtol=0)


def test_clip_edges_are_asymmetric() -> None:
    logp_old = torch.zeros(4)
    ratios = torch.tensor([1.5, 1.5, 0.5, 0.5])
    logp = ratios.log()
    adv = torch.tensor([1.0, -1.0, 1.0, -1.0])
    loss = clipped_surrogate(logp, logp_old, adv, clip=(0.15, 0.2))
    # A > 0: the gain is capped at 1 + 0.2 above; below, the unclipped (smaller) ratio counts.
    # A < 0: below, the ratio is held at 1 - 0.15; above, the unclipped (larger) penalty counts.
    torch.testing.assert_close(loss, torch.tensor([-1.2, 1.5, -0.5, 0.85]), atol=1e-6, rtol=0)
    # Inside the range the gradient is the plain importance-weighted one; clipped samples give none.
    logp = logp.clone().requires_grad_(True)
    clipped_surrogate(logp, logp_old, adv).sum().backward()
    torch.testing.assert_close(logp.grad, torch.tensor([0.0, 1.5, -0.5, 0.0]), atol=1e-6, rtol=0)


def test_k3_estimator_is_non_negative_zero_at_equality_and_unbiased() -> None:
    assert float(k3_kl(torch.tensor(0.3), torch.tensor(0.3))) == 0.0
    # By hand: log r = -0.5 -> r - log r - 1 = e^-0.5 + 0.5 - 1.
    assert float(k3_kl(torch.tensor(0.0), torch.tensor(-0.5))) == pytest.approx(math.exp(-0.5) - 0.5, abs=1e-7)
    x = torch.linspace(-5, 5, 101)
    assert (k3_kl(x, torch.zeros_like(x)) >= 0).all()
    # Samples of N(0, 1) scored against N(1, 1): the mean of k3 is KL = 0.5.
    z = torch.randn(400_000, generator=torch.Generator().manual_seed(0), dtype=torch.float64)
    logp, logp_ref = -0.5 * z**2, -0.5 * (z - 1) ** 2
    assert float(k3_kl(logp, logp_ref).mean()) == pytest.approx(0.5, abs=0.02)
    assert float(k3_kl(logp, logp_ref, kl_max=10.0).mean()) == pytest.approx(0.5, abs=0.02)  # the cap is rare here


def test_k3_cap_bounds_an_outlier_and_stops_its_gradient() -> None:
    logp = torch.tensor([0.0, 25.0, -1.0], requires_grad=True)  # the second: log ratio -25 against the reference
    ref = torch.tensor([0.3, 0.0, -1.0])
    uncapped = k3_kl(logp, ref).detach()
    assert float(uncapped[1]) == pytest.approx(24.0, abs=1e-4)  # e^-25 + 25 - 1
    assert float(k3_kl(torch.tensor(0.0), torch.tensor(25.0))) > 1e10  # the other side explodes without the cap
    capped = k3_kl(logp, ref, kl_max=10.0)
    assert float(capped[1].detach()) == 10.0 and float(k3_kl(torch.tensor(0.0), torch.tensor(25.0), 10.0)) == 10.0
    torch.testing.assert_close(capped.detach()[[0, 2]], uncapped[[0, 2]])  # ordinary samples are untouched
    capped.sum().backward()
    assert float(logp.grad[1]) == 0.0 and float(logp.grad[0]) != 0.0


def test_loss_discounts_noisier_steps_and_adds_beta_kl() -> None:
    weights = Diffusion(steps=3, denoise_gamma=0.9).step_weights()  # chain order k = 3, 2, 1
    torch.testing.assert_close(weights, torch.tensor([0.81, 0.9, 1.0]))
    logp_old = torch.zeros(3)
    logp = torch.zeros(3)  # ratio 1: surrogate = -A
    logp_ref = torch.tensor([0.0, -0.5, 0.0])
    adv = torch.tensor([1.0, 2.0, -1.0])
    loss, stats = vggrpo_loss(logp, logp_old, logp_ref, adv, weights, beta=0.1)
    kl = math.exp(-0.5) - 0.5
    expected = (0.81 * -1.0 + 0.9 * (-2.0 + 0.1 * kl) + 1.0 * 1.0) / 3
    assert float(loss) == pytest.approx(expected, abs=1e-6)
    assert stats["clip_fraction"] == 0.0 and stats["kl"] == pytest.approx(kl / 3, abs=1e-6)


def test_pairs_of_draws_per_group_without_replacement_and_skips_dropped_groups() -> None:
    from types import SimpleNamespace

    from scorp_sumo.posttrain.update import pairs_of

    chain = torch.zeros(1, 4, 6, 1, 1, 2)  # G = 4 candidates, K = 5 steps
    kept = SimpleNamespace(chain=chain, rewards=[0.0, 1.0, 2.0, 3.0])
    flat = SimpleNamespace(chain=chain, rewards=[1.0, 1.0, 1.0, 1.0])  # σ = 0: dropped
    pairs, adv = pairs_of([kept, flat, kept], (0.03, 0.06), torch.Generator().manual_seed(0), per_group=7)
    assert pairs.shape == (14, 3) and set(pairs[:, 0].tolist()) == {0, 2}
    for i in (0, 2):
        mine = pairs[pairs[:, 0] == i, 1:]
        assert len({tuple(p) for p in mine.tolist()}) == 7  # distinct (candidate, step) pairs
    expected, _ = group_advantages(torch.tensor(kept.rewards))
    torch.testing.assert_close(adv, expected[pairs[:, 1]])
    everything, _ = pairs_of([kept], None, torch.Generator().manual_seed(0))
    assert everything.shape == (20, 3)  # 0: all G × K


def test_agent_credit_gates_each_cav_row_on_its_own_rewards() -> None:
    from types import SimpleNamespace

    from scorp_sumo.posttrain.update import pairs_of

    chain = torch.zeros(1, 4, 6, 3, 1, 2)  # G = 4, K = 5, A = 3 rows
    own = np.array([[0.0, 0.5, 0.0], [0.1, 0.5, 0.0], [0.2, 0.5, 0.0], [0.3, 0.5, 0.0]])  # (G, A)
    # Row 0 spreads (σ ≈ 0.11 > std2: normalised), row 1 is flat (dropped), row 2 is no CAV.
    group = SimpleNamespace(chain=chain, rewards=own.mean(1), agent_rewards=own,
                            agents=torch.tensor([[True, True, False]]))
    pairs, adv = pairs_of([group], (0.03, 0.06), torch.Generator().manual_seed(0), credit="agent")
    assert pairs.shape == (20, 3) and adv.shape == (20, 3)
    expected, _ = group_advantages(torch.tensor(own[:, 0], dtype=torch.float32))
    torch.testing.assert_close(adv[:, 0], expected[pairs[:, 1]])
    assert (adv[:, 1:] == 0).all()
    flat = SimpleNamespace(chain=chain, rewards=own.mean(1), agent_rewards=own[:, [1, 1, 2]],
                           agents=torch.tensor([[True, True, True]]))
    assert len(pairs_of([flat], (0.03, 0.06), torch.Generator(), credit="agent")[0]) == 0  # no row kept
    with pytest.raises(ValueError, match="credit must be one of"):
        pairs_of([group], None, torch.Generator(), credit="team")


def test_agent_rewards_go_to_each_cavs_scene_row() -> None:
    from scorp_sumo.posttrain.rollout import scene_rows

    own = np.array([[6.4, 3.6], [1.0, 2.0]])  # (G = 2, A_cav = 2)
    # Scene rows are snapshot agents [5, 1, 0, 7]: CAV 1 in row 1, CAV 0 in row 2 (2 CAVs).
    out = scene_rows(own, np.array([5, 1, 0, 7]), 2, 4)
    np.testing.assert_allclose(out, [[0.0, 3.6, 6.4, 0.0], [0.0, 2.0, 1.0, 0.0]])
    flags = scene_rows(own > 3, np.array([5, 1, 0, 7]), 2, 4)
    assert flags.dtype == bool and flags.tolist() == [[False, True, True, False], [False, False, False, False]]


def test_likelihood_scale_is_per_cav_control_dimension() -> None:
    from scorp_sumo.posttrain.update import likelihood_scale

    agents = torch.tensor([True, False, True])
    assert likelihood_scale(agents, 160, "mean") == pytest.approx(1 / 320)
    assert likelihood_scale(agents, 160) == 1.0  # the default: the joint likelihood
    assert likelihood_scale(torch.zeros(3, dtype=torch.bool), 160, "mean") == 1.0  # no CAV: no division by zero
    with pytest.raises(ValueError, match="likelihood must be one of"):
        likelihood_scale(agents, 160, "max")


def test_collapse_alarm_fires_on_spikes_not_on_steady_growth_from_zero() -> None:
    from scorp_sumo.posttrain.run import PostTrainConfig, collapse_alarms

    config = PostTrainConfig(alarm_factor=5.0, alarm_window=3, alarm_kl_floor=0.01, grad_clip=1.0)
    history = {"grad_norm": [2.0, 2.2, 1.8, 2.1], "kl": [1e-5, 1e-4, 1e-3, 2e-3]}
    assert collapse_alarms({"grad_norm": 2.5, "kl": 8e-3}, history, config) == []  # KL 8x its median, under the floor
    assert collapse_alarms({"grad_norm": 11.0, "kl": 0.05}, history, config) == ["grad_norm", "kl"]
    assert collapse_alarms({"grad_norm": 10.0, "kl": 1e-3}, history, config) == []  # under 5 x median(2.2, 1.8, 2.1)
    assert collapse_alarms({"grad_norm": 0.9, "kl": 0.0}, {"grad_norm": [0.01], "kl": [0.0]}, config) == []
    assert collapse_alarms({"grad_norm": math.nan, "kl": 1.0}, {"grad_norm": [], "kl": []}, config) == []


def test_logged_gate_counts_are_the_rows_the_update_keeps_under_agent_credit() -> None:
    """Issue 37: under --credit agent the log counted groups gated on the scene's reward, while the update gates
    each CAV row on its own. The counts now come from the update's gate, in its units."""
    from types import SimpleNamespace

    from scorp_sumo.posttrain.run import gate_counts
    from scorp_sumo.posttrain.update import pairs_of

    g, k = 4, 5
    chain = torch.zeros(1, g, k + 1, 3, 1, 2)  # A = 3 rows: two CAVs and one that is none
    agents = torch.tensor([[True, True, False]])
    # Group a: the CAVs want opposite candidates, so the scene's reward is flat (σ 0: dropped under scene credit)
    # while each CAV row spreads (σ 0.5: normalised). Group b: the scene spreads (σ 0.5), CAV 0 by a little
    # (σ 0.05: raw), CAV 1 not at all (dropped); the non-CAV row spreads and is no unit of either count.
    own_a = np.array([[0.0, 1.0, 9.0], [1.0, 0.0, -9.0], [0.0, 1.0, 9.0], [1.0, 0.0, -9.0]])
    own_b = np.array([[0.05, 0.3, 9.0], [-0.05, 0.3, -9.0], [0.05, 0.3, 9.0], [-0.05, 0.3, -9.0]])
    groups = [SimpleNamespace(chain=chain, agents=agents, agent_rewards=own_a, rewards=np.full(g, 0.5)),
              SimpleNamespace(chain=chain, agents=agents, agent_rewards=own_b, rewards=np.array([0, 1, 0, 1.0]))]
    gate = (0.03, 0.06)
    assert gate_counts(groups, gate, "scene") == (1, 0, 1)  # groups: a dropped, b normalised
    dropped, raw, normalised = gate_counts(groups, gate, "agent")
    assert (dropped, raw, normalised) == (1, 1, 2)  # CAV rows: b's CAV 1; b's CAV 0; both of a's
    # What the update keeps: every CAV row with an advantage, raw (r - mean) or normalised ((r - mean) / σ).
    pairs, adv = pairs_of(groups, gate, torch.Generator().manual_seed(0), credit="agent")
    kept = {}
    for (i, cand, _), a in zip(pairs.tolist(), adv, strict=True):
        for row in np.flatnonzero(a.numpy()):
            own = groups[i].agent_rewards[:, row]
            centred = own[cand] - own.mean()
            kept[(i, row)] = "raw" if np.isclose(float(a[row]), centred) else "normalised"
            assert np.isclose(float(a[row]), centred / (1.0 if kept[(i, row)] == "raw" else own.std()))
    assert sorted(kept) == [(0, 0), (0, 1), (1, 0)] and all(row < 2 for _, row in kept)
    assert list(kept.values()).count("raw") == raw and list(kept.values()).count("normalised") == normalised
    assert dropped == int(agents.sum()) * len(groups) - len(kept)
    # One scale over the batch: the gate only drops, every kept row's advantage is its raw spread over that scale.
    assert gate_counts(groups, gate, "agent", "batch") == (1, 3, 0)
    assert gate_counts(groups, None, "agent") == (0, 0, 4)  # plain GRPO normalises every CAV row
    assert gate_counts([], gate, "agent") == (0, 0, 0)
