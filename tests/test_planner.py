"""Planner model, diffusion and the planning API on a tiny config."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest
import torch

from scorp_sumo.dynamics import ControlNormalizer, rollout
from scorp_sumo.planner import PRESETS, Diffusion, Planner, PlannerConfig, get_preset
from scorp_sumo.planner import model as model_module
from scorp_sumo.planner.diffusion import log_snr_alpha_bar
from scorp_sumo.planner.model import POS_SCALE, SPEED_SCALE, PlannerModel, chunk_features, gather
from scorp_sumo.scene import SceneContext
from scorp_sumo.train import SyntheticSceneDataset

from conftest import TINY_PLANNER

TINY = get_preset("small", **TINY_PLANNER)
pytestmark = pytest.mark.usefixtures("one_thread")


@pytest.fixture(scope="module")
def context():
    return SyntheticSceneDataset(TINY, 2, 1, seed=3)[0]


def through_onednn(monkeypatch, onednn: bool) -> None:
    """Every linear layer through oneDNN, whatever its size and whichever library is faster here, or none."""
    monkeypatch.setattr(model_module, "ONEDNN_MIN_MACS", 0 if onednn else 1 << 62)
    monkeypatch.setattr(model_module, "USE_ONEDNN", onednn)


def perturbed(config: PlannerConfig = TINY) -> Planner:
    """A planner whose zero-initialised layers are perturbed, so outputs depend on the inputs."""
    torch.manual_seed(0)
    planner = Planner(config, normalizer=ControlNormalizer(torch.tensor([0.1, 0.0]), torch.tensor([1.0, 0.2])))
    with torch.no_grad():
        for p in planner.parameters():
            p.add_(torch.randn_like(p) * 0.05)
    return planner.eval()


def test_presets_validate() -> None:
    paper = PRESETS["paper"]
    assert (paper.num_agents, paper.num_polylines, paper.num_points, paper.num_lights) == (32, 256, 30, 16)
    assert (paper.plan_steps, paper.exec_steps, paper.dim, paper.encoder_layers, paper.denoiser_rounds) == (80, 10, 256,
                                                                                                          6, 3)
    assert (paper.mixer_token_hidden, paper.mixer_channel_hidden, paper.diffusion_steps) == (64, 128, 20)
    with pytest.raises(ValueError, match="multiple of heads"):
        dataclasses.replace(paper, heads=7)
    with pytest.raises(ValueError, match="exec_steps"):
        dataclasses.replace(paper, exec_steps=81)
    assert PlannerConfig.from_dict(paper.to_dict()) == paper


def test_schedule_ends_and_posterior() -> None:
    ab = log_snr_alpha_bar(20, 1e-9, 0.0031)
    assert ab[0] == 1 and ab[1] == pytest.approx(1 - 0.0031) and ab[20] == pytest.approx(1e-9)
    assert (ab[1:] < ab[:-1]).all()
    d = Diffusion()
    # The posterior of exact x0 and its own noising is consistent: mean interpolates, k=1 is deterministic.
    assert d.posterior_var[1] == 0 and (d.posterior_var[2:] > 0).all()
    w = d.step_weights()
    assert w[-1] == 1 and w[0] == pytest.approx(0.9 ** 19)


def test_reverse_kernel_matches_gaussian_conditioning_and_a_monte_carlo_check() -> None:
    # Independent of the closed-form DDPM coefficients: condition the joint Gaussian of the forward
    # process (u^{k-1}, u^k) | u^0 on u^k, with only ᾱ and α_k = ᾱ_k / ᾱ_{k-1} from the schedule.
    d = Diffusion()
    ab = log_snr_alpha_bar(20, 1e-9, 0.0031)  # (K+1,) float64
    for k in range(1, 21):
        alpha = ab[k] / ab[k - 1]
        var_prev, var_k = 1 - ab[k - 1], 1 - ab[k]
        cov = alpha.sqrt() * var_prev  # Cov(u^{k-1}, u^k | u^0)
        ck = cov / var_k
        c0 = ab[k - 1].sqrt() - ck * ab[k].sqrt()
        var = var_prev - cov * cov / var_k
        assert float(d.coef_noisy[k]) == pytest.approx(float(ck), rel=1e-5, abs=1e-7), k
        assert float(d.coef_clean[k]) == pytest.approx(float(c0), rel=1e-5, abs=1e-7), k
        assert float(d.posterior_var[k]) == pytest.approx(float(var), rel=1e-5, abs=1e-9), k
    # And by sampling the forward chain u^0 → u^{k-1} → u^k: the regression of u^{k-1} on u^k (u^0 fixed)
    # has the posterior's slope, intercept and residual variance.
    g = torch.Generator().manual_seed(0)
    for k in (3, 10, 17):
        u0 = 0.7
        prev = ab[k - 1].sqrt() * u0 + (1 - ab[k - 1]).sqrt() * torch.randn(400_000, generator=g, dtype=torch.float64)
        alpha = ab[k] / ab[k - 1]
        now = alpha.sqrt() * prev + (1 - alpha).sqrt() * torch.randn(400_000, generator=g, dtype=torch.float64)
        slope = ((prev - prev.mean()) * (now - now.mean())).mean() / now.var()
        intercept = prev.mean() - slope * now.mean()
        residual = (prev - intercept - slope * now).var()
        mean, std = d.posterior(torch.tensor([u0]), torch.tensor([0.0]), torch.tensor([k]))
        assert float(slope) == pytest.approx(float(d.coef_noisy[k]), abs=0.01)
        assert float(intercept) == pytest.approx(float(mean), abs=0.01)
        assert float(residual.sqrt()) == pytest.approx(float(std), rel=0.01)


def test_zero_init_gates_and_ablation(context) -> None:
    model = PlannerModel(TINY)
    for block in model.denoiser.blocks:
        assert torch.all(block.modulation[-1].weight == 0)
    noisy = torch.randn(2, 3, 4, 20, 2)
    step = torch.full((2, 3), 5)
    assert torch.all(model(context, noisy, step) == 0)  # untrained: the mean controls
    off = PlannerModel(dataclasses.replace(TINY, adaln=False))
    assert all(b.modulation is None for b in off.denoiser.blocks)
    assert off(context, noisy, step).shape == (2, 3, 4, 20, 2)


def test_plan_shapes_reproducible_and_log_probs(context) -> None:
    planner = perturbed()
    out = planner.plan(context, num_candidates=3, generator=torch.Generator().manual_seed(7), return_chain=True,
                       sample_sigma_min=0.2)
    b, g, a, t, k = 2, 3, 4, TINY.plan_steps, TINY.diffusion_steps
    assert out.controls.shape == (b, g, a, t, 2) and out.states.shape == (b, g, a, t, 4)
    assert out.chain.shape == (b, g, k + 1, a, t, 2) and out.log_probs.shape == (b, g, k, a)
    assert out.step_weights.shape == (k,)
    torch.testing.assert_close(planner.normalizer.denormalize(out.chain[:, :, -1]), out.controls)
    torch.testing.assert_close(out.states, rollout(context.state[:, None].expand(-1, g, -1, -1), out.controls))
    again = planner.plan(context, num_candidates=3, generator=torch.Generator().manual_seed(7), return_chain=True,
                         sample_sigma_min=0.2)
    assert torch.equal(again.chain, out.chain) and torch.equal(again.controls, out.controls)
    other = planner.plan(context, num_candidates=3, generator=torch.Generator().manual_seed(8))
    assert not torch.equal(other.controls, out.controls)
    # The candidates differ from one another.
    assert not torch.allclose(out.controls[:, 0], out.controls[:, 1])

    # Log-likelihoods: the same numbers as torch.distributions.Normal, and chain_log_prob agrees.
    enc = planner.model.encode(context)
    j = 4
    step = torch.full((b, g), k - j)
    with torch.no_grad():
        mean, std = planner.diffusion.posterior(planner.model.denoise(enc, out.chain[:, :, j], step),
                                                out.chain[:, :, j], step)
    sigma = std.clamp_min(TINY.logprob_sigma_min).expand_as(mean)
    expected = torch.distributions.Normal(mean, sigma).log_prob(out.chain[:, :, j + 1]).sum((-1, -2))
    torch.testing.assert_close(out.log_probs[:, :, j], expected, rtol=1e-5, atol=1e-3)
    recomputed = planner.chain_log_prob(context, out.chain)
    assert recomputed.requires_grad and recomputed.shape == (b, g, k, a)
    torch.testing.assert_close(recomputed.detach(), out.log_probs, rtol=1e-5, atol=1e-3)


def test_scene_frame_invariance(context) -> None:
    """Query-centric: moving the whole scene frame leaves the planned controls unchanged."""
    planner = perturbed()
    angle, shift = 0.7, torch.tensor([12.0, -5.0])
    c, s = torch.cos(torch.tensor(angle)), torch.sin(torch.tensor(angle))
    rot = torch.stack([torch.stack([c, -s]), torch.stack([s, c])])

    def move(pose: torch.Tensor) -> torch.Tensor:
        return torch.cat([pose[..., :2] @ rot.T + shift, pose[..., 2:] + angle], dim=-1)

    moved = dataclasses.replace(context, agent_pose=move(context.agent_pose), map_pose=move(context.map_pose),
                                tl_pose=move(context.tl_pose), target_pose=move(context.target_pose))
    a = planner.plan(context, 2, torch.Generator().manual_seed(1)).controls
    b = planner.plan(moved, 2, torch.Generator().manual_seed(1)).controls
    torch.testing.assert_close(a, b, atol=2e-4, rtol=1e-4)


def test_checkpoint_roundtrip(tmp_path, context) -> None:
    from scorp_sumo.planner import save_checkpoint

    planner = perturbed()
    path = tmp_path / "p.pt"
    save_checkpoint(path, {"config": TINY.to_dict(), "model": planner.model.state_dict(),
                           "normalizer": planner.normalizer.to_dict(), "step": 0})
    loaded = Planner.from_checkpoint(path)
    assert loaded.config == TINY
    gen = torch.Generator().manual_seed(2)
    first = planner.plan(context, 2, gen).controls
    torch.testing.assert_close(loaded.plan(context, 2, torch.Generator().manual_seed(2)).controls, first)


def test_transition_log_prob_equals_the_full_chain_on_the_same_pairs(context) -> None:
    planner = perturbed()
    out = planner.plan(context, num_candidates=3, generator=torch.Generator().manual_seed(2), return_chain=True)
    full = planner.chain_log_prob(context, out.chain)  # (B, G, K, A)
    g = torch.Generator().manual_seed(4)
    b, k = context.agent_valid.shape[0], planner.config.diffusion_steps
    candidate, position = torch.randint(0, 3, (b, 6), generator=g), torch.randint(0, k, (b, 6), generator=g)
    agents = context.agent_valid & context.agent_controlled
    agents[0, 0] = False  # the mask decides which agents count
    pairs = planner.transition_log_prob(context, out.chain, candidate, position, agents)  # (B, 6)
    rows = torch.arange(b)[:, None]
    expected = (full[rows, candidate, position] * agents[:, None]).sum(-1)
    torch.testing.assert_close(pairs, expected, atol=1e-3, rtol=1e-5)
    # Sampling's own log-likelihoods are the same transitions.
    torch.testing.assert_close((out.log_probs[rows, candidate, position] * agents[:, None]).sum(-1), expected,
                               atol=1e-3, rtol=1e-5)
    # Gradients flow to the weights through the pairs alone.
    pairs.sum().backward()
    assert planner.model.denoiser.out.weight.grad.abs().sum() > 0


@pytest.mark.parametrize("padded", [False, True])
def test_fast_attention_gives_the_plans_of_the_reference_attention(context, padded: bool) -> None:
    # The reference: keys and values materialised per (query, neighbour) and attention as a broadcast
    # multiply-sum, written from the definition; the model's matmul forms must plan the same, both where
    # every neighbour is valid (masks skipped) and where a batch's padding makes the masks matter.
    if padded:
        context.agent_valid[1, -2:] = False
        context.map_valid[1, 2:] = False
        context.tl_valid[1] = False

    def reference(attn, x, kv, mask):
        q = attn.to_q(x).unflatten(-1, (attn.heads, -1))  # (..., Q, H, Dh)
        k, v = kv.unflatten(-1, (2, attn.heads, -1)).unbind(-3)  # (..., Q, K, H, Dh)
        logits = (q[..., None, :, :] * k).sum(-1) / math.sqrt(q.shape[-1])  # (..., Q, K, H)
        if mask is None:
            mask = torch.ones(logits.shape[:-1], dtype=torch.bool)
        logits = logits.masked_fill(~mask[..., None], torch.finfo(logits.dtype).min)
        w = logits.softmax(dim=-2) * mask[..., None]
        return attn.out((w[..., None] * v).sum(-3).flatten(-2))

    planner = perturbed()
    model = planner.model
    fast = planner.plan(context, num_candidates=2, generator=torch.Generator().manual_seed(7), return_chain=True)
    layers = model.encoder.layers
    originals = {}
    try:
        for layer in layers:
            a = layer.attn
            originals[a] = (a.gathered, a.self_attend, a.cached)
            a.gathered = lambda h, index, rel, mask, a=a: reference(a, h, gather(a.to_kv(h), index) + a.to_rel(rel),
                                                                   mask)
        for block in model.denoiser.blocks:
            a = block.attn
            originals[a] = (a.gathered, a.self_attend, a.cached)
            a.relative_cache = lambda rel, a=a: (a.to_rel(rel)[:, None],)
            a.scene_cache = lambda tokens, index, rel, a=a: ((a.to_kv(gather(tokens, index)) + a.to_rel(rel))[:, None],)
            a.self_attend = lambda h, rel_kv, mask, a=a: reference(a, h, a.to_kv(h)[..., None, :, :] + rel_kv[0], mask)
            a.cached = lambda h, kv, mask, a=a: reference(a, h, kv[0], mask)
        slow = planner.plan(context, num_candidates=2, generator=torch.Generator().manual_seed(7), return_chain=True)
    finally:
        for a in originals:
            for name in ("gathered", "self_attend", "cached", "relative_cache", "scene_cache"):
                a.__dict__.pop(name, None)
    assert (fast.states - slow.states).abs().max() < 1e-4
    assert (fast.log_probs - slow.log_probs).abs().max() < 1e-3


def test_padding_slots_are_skipped_without_changing_plans() -> None:
    # A batch whose second scene has fewer agents: trimmed to the last valid slot, plans of valid agents
    # equal those of the untrimmed network, and the padded agent slot after it costs nothing.
    planner = perturbed()
    ctx = SyntheticSceneDataset(TINY, 2, 1, seed=5)[0]
    ctx.agent_valid[:, -1] = False
    ctx.map_valid[:, -3:] = False
    trimmed = ctx.trimmed()
    assert trimmed.agent_valid.shape[1] == TINY.num_agents - 1
    assert trimmed.map_valid.shape[1] <= TINY.num_polylines - 3 and trimmed.target_pose.shape[1] == TINY.num_agents - 1
    out = planner.plan(ctx, num_candidates=2, generator=torch.Generator().manual_seed(3), return_chain=True)
    with torch.no_grad():
        enc = planner.model.encode(ctx)
        _, chain, log_probs = planner.diffusion.sample(
            lambda noisy, step: planner.model.denoise(enc, noisy, step), out.chain[:, :, 0].shape,
            torch.Generator().manual_seed(3), "cpu", 0.0, TINY.logprob_sigma_min, True)
    valid = ctx.agent_valid[:, None, None, :, None, None]
    assert ((out.chain - chain).abs() * valid).max() < 1e-4
    assert ((out.log_probs - log_probs).abs() * ctx.agent_valid[:, None, None]).max() < 1e-3


def test_every_step_modulation_tables_denoise_as_the_per_call_modulation(context) -> None:
    # encode(every_step=True) precomputes the AdaLN modulation of all K steps (what planning uses); a batch of
    # candidates at different steps must get the same predictions as the per-call path, and so must one step.
    planner = perturbed()
    model = planner.model
    b, a = context.agent_valid.shape
    noisy = torch.randn(b, 4, a, TINY.plan_steps, 2, generator=torch.Generator().manual_seed(1))
    mixed = torch.tensor([[1, 7, 7, TINY.diffusion_steps]]).expand(b, -1)  # (B, G)
    with torch.no_grad():
        tables, per_call = model.encode(context, every_step=True), model.encode(context)
        assert tables.modulation is not None and per_call.modulation is None
        assert tables.modulation[0].shape == (b, TINY.diffusion_steps, a, 6 * TINY.dim)
        for step in (mixed, torch.full((b, 4), 3)):
            torch.testing.assert_close(model.denoise(tables, noisy, step), model.denoise(per_call, noisy, step),
                                       atol=1e-5, rtol=1e-4)
        # One candidate per scene at its own step (a training or likelihood mini-batch): the per-call path
        # modulates each candidate at its step instead of making a table per distinct step.
        own = torch.tensor([[2], [9]])  # (B, 1)
        torch.testing.assert_close(model.denoise(tables, noisy[:, :1], own), model.denoise(per_call, noisy[:, :1], own),
                                   atol=1e-5, rtol=1e-4)
        # Neighbouring steps predict differently, so the equality above catches a table row off by one.
        assert (model.denoise(tables, noisy, torch.full((b, 4), 3))
                - model.denoise(per_call, noisy, torch.full((b, 4), 4))).abs().max() > 1e-3


def test_onednn_linear_layers_plan_as_torchs_own(context, monkeypatch) -> None:
    # Without autograd the planner's linear layers (and an MLP's GELU) run as oneDNN calls above a size;
    # with every layer forced through oneDNN the plans and likelihoods must be those of plain torch.
    planner = perturbed()
    through_onednn(monkeypatch, False)
    plain = planner.plan(context, 3, torch.Generator().manual_seed(4), return_chain=True)
    calls = []
    original = torch.ops.mkldnn._linear_pointwise
    monkeypatch.setattr(torch.ops.mkldnn, "_linear_pointwise", lambda *a: calls.append(a[3]) or original(*a))
    monkeypatch.setattr(model_module, "ONEDNN_MIN_MACS", 0)  # every size would qualify, but on a CPU where
    monkeypatch.setattr(model_module, "USE_ONEDNN", False)  # MKL is the faster library none takes oneDNN
    planner.plan(context, 3, torch.Generator().manual_seed(4))
    assert not calls
    through_onednn(monkeypatch, True)
    fused = planner.plan(context, 3, torch.Generator().manual_seed(4), return_chain=True)
    assert "gelu" in calls and "none" in calls
    assert (plain.states - fused.states).abs().max() < 1e-4
    assert (plain.log_probs - fused.log_probs).abs().max() < 1e-3


def test_onednn_linear_layers_give_torchs_gradients(context, monkeypatch) -> None:
    # With autograd (pre-training, the post-training likelihood) the oneDNN linear layers have their own
    # backward: the log-likelihood's gradient for every parameter must be plain torch's.
    planner = perturbed()
    out = planner.plan(context, 3, torch.Generator().manual_seed(4), return_chain=True)
    candidate, position = torch.tensor([[0, 2, 1, 2]]).expand(2, -1), torch.tensor([[0, 7, 19, 3]]).expand(2, -1)

    def gradients(onednn: bool) -> list[torch.Tensor]:
        through_onednn(monkeypatch, onednn)
        planner.zero_grad()
        agents = context.agent_valid & context.agent_controlled
        planner.transition_log_prob(context, out.chain, candidate, position, agents).sum().backward()
        return [p.grad.clone() for p in planner.parameters()]

    plain, fused = gradients(False), gradients(True)
    assert sum(bool(g.abs().max() > 0) for g in plain) > len(plain) // 2
    for a, b in zip(plain, fused, strict=True):
        torch.testing.assert_close(b, a, atol=1e-4, rtol=1e-3)


@pytest.mark.parametrize("onednn", [False, True])
def test_compiled_planning_plans_as_eager_and_follows_weight_updates(context, monkeypatch, onednn: bool) -> None:
    # torch.compile'd sampling (Planner.compile_sampling) must give the eager plans, and keep doing so after
    # the weights change in place (an optimiser step): they are inputs of the compiled graph, not constants.
    # Every linear layer through oneDNN (the compiled graph calls it as the opaque scorp_sumo::onednn_linear),
    # or none.
    through_onednn(monkeypatch, onednn)
    eager, compiled = perturbed(), perturbed().compile_sampling()
    for _ in range(2):
        a = eager.plan(context, 3, torch.Generator().manual_seed(5), return_chain=True)
        b = compiled.plan(context, 3, torch.Generator().manual_seed(5), return_chain=True)
        assert (a.states - b.states).abs().max() < 1e-4
        assert (a.log_probs - b.log_probs).abs().max() < 1e-3
        with torch.no_grad():
            for p, q in zip(eager.parameters(), compiled.parameters(), strict=True):
                noise = torch.randn_like(p) * 0.05
                p.add_(noise)
                q.add_(noise)
    assert (a.states - perturbed().plan(context, 3, torch.Generator().manual_seed(5)).states).abs().max() > 1e-3
    with torch.profiler.profile() as profile:
        compiled.plan(context, 3, torch.Generator().manual_seed(5))
    ops = {event.key for event in profile.key_averages()}
    assert ("scorp_sumo::onednn_linear" in ops) == onednn
    assert ("mkldnn::_linear_pointwise" in ops) == onednn


@pytest.mark.parametrize("onednn", [False, True])
def test_compiled_denoiser_breaks_its_graph_only_for_the_distinct_steps(context, monkeypatch, onednn: bool) -> None:
    # One graph break per denoising call (torch.unique of the steps, data-dependent) is all torch.compile
    # may meet: a break in every linear layer (torch.backends queried there once did) leaves most of the
    # network eager and, past dynamo's recompile limit, failed to compile the paper preset at all.
    through_onednn(monkeypatch, onednn)
    planner = perturbed().eval()
    enc = planner.model.encode(context.trimmed(), every_step=True)
    kept = enc.agent_embed.shape[2]
    noisy = torch.randn(context.agent_valid.shape[0], 3, kept, planner.config.plan_steps, 2)  # (B, G, A, T, 2)
    with torch.no_grad():
        explained = torch._dynamo.explain(planner.model.denoise)(enc, noisy, torch.full(noisy.shape[:2], 4))
    assert explained.graph_break_count == 1, [reason.reason.splitlines()[0] for reason in explained.break_reasons]


def test_chunk_features_are_the_rollout_from_the_agents_own_frame() -> None:
    # The denoiser's token features of a noisy chunk must be the kinematics of dynamics.rollout from
    # (0, 0, heading 0, v0), scaled; headings past ±π included (rollout wraps them, the features do not).
    g = torch.Generator().manual_seed(2)
    speed = torch.rand(3, 4, generator=g) * 15  # (B, A)
    controls = torch.randn(3, 4, 40, 2, generator=g) * torch.tensor([2.0, 0.8]) + torch.tensor([0.0, 0.6])
    start = torch.zeros(3, 4, 4)
    start[..., 3] = speed
    states = rollout(start, controls, 0.1)  # (B, A, T, 4)
    assert (controls[..., 1].cumsum(-1) * 0.1).abs().max() > math.pi  # some headings wrap
    expected = torch.cat([states[..., :2] / POS_SCALE, torch.cos(states[..., 2:3]), torch.sin(states[..., 2:3]),
                          states[..., 3:] / SPEED_SCALE], dim=-1)
    torch.testing.assert_close(chunk_features(speed, controls, 0.1), expected, atol=2e-5, rtol=1e-5)


@pytest.mark.parametrize("onednn", [False, True])
def test_plans_are_those_of_the_planner_before_the_speed_ups(monkeypatch, onednn: bool) -> None:
    # tests/data/reference_plans.pt: a tiny planner's weights, a padded scene and the plans the code of
    # commit eb03ed9 made of them (scripts/make_reference_plans.py); today's code must plan the same for
    # the same seed, through torch's linear layers and through oneDNN's.
    ref = torch.load(Path(__file__).parent / "data" / "reference_plans.pt", weights_only=True)
    planner = Planner(PlannerConfig.from_dict(ref["config"]), normalizer=ControlNormalizer.from_dict(ref["normalizer"]))
    planner.model.load_state_dict(ref["model"])
    context = SceneContext(**ref["context"])
    assert not bool(context.agent_valid.all())  # a batch with padding: the masked paths count
    through_onednn(monkeypatch, onednn)
    out = planner.eval().plan(context, 3, torch.Generator().manual_seed(7), return_chain=True, sample_sigma_min=0.2)
    valid = context.agent_valid[:, None, :, None, None]
    assert ((out.states - ref["states"]).abs() * valid).max() < 1e-4
    assert ((out.log_probs - ref["log_probs"]).abs() * context.agent_valid[:, None, None]).max() < 1e-3


def test_likelihood_of_pairs_sharing_scenes_equals_one_scene_row_per_pair(context) -> None:
    # A post-training mini-batch encodes each distinct scene once and selects its rows per pair
    # (SceneEncoding.select); log-likelihoods and their gradients must be those of one scene row per pair.
    planner = perturbed()
    out = planner.plan(context, 3, torch.Generator().manual_seed(6), return_chain=True)  # (B=2, G=3, ...)
    row = torch.tensor([1, 0, 1, 1, 0])  # the scene of each pair
    cand, pos = torch.tensor([[2], [0], [1], [2], [1]]), torch.tensor([[4], [19], [0], [11], [7]])  # (P, 1)
    chain = out.chain[row, cand[:, 0]][:, None]  # (P, 1, K+1, A, T, 2)
    agents = (context.agent_valid & context.agent_controlled)[row]  # (P, A)
    per_pair = SceneContext.cat([SceneContext(**{f.name: None if getattr(context, f.name) is None
                                                 else getattr(context, f.name)[r:r + 1]
                                                 for f in dataclasses.fields(context)}) for r in row.tolist()])

    def likelihood(shared: bool) -> tuple[torch.Tensor, list[torch.Tensor]]:
        planner.zero_grad()
        first = torch.zeros_like(pos)
        if shared:
            encoding = planner.model.encode(context.trimmed()).select(row)
            logp = planner.transition_log_prob(context, chain, first, pos, agents, encoding)
        else:
            logp = planner.transition_log_prob(per_pair, chain, first, pos, agents)
        (logp * torch.arange(1.0, 6.0)[:, None]).sum().backward()
        return logp.detach(), [p.grad.clone() for p in planner.parameters()]

    (a, grads_a), (b, grads_b) = likelihood(True), likelihood(False)
    torch.testing.assert_close(a, b, atol=1e-3, rtol=1e-5)
    for ga, gb in zip(grads_a, grads_b, strict=True):
        torch.testing.assert_close(ga, gb, atol=1e-4, rtol=1e-3)
