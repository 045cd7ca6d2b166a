"""The paper's other post-training methods (SFT, DPO, offline RL) and `scorp split`."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import torch

from scorp_sumo.planner import CheckpointError, Planner
from scorp_sumo.posttrain.offline_loss import awr_weights, dpo_loss, weighted_regression

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ROOT / "networks/checkpoints/small.pt"
MERGE = ROOT / "networks/sumo/merge/merge.sumocfg"
pytestmark = pytest.mark.usefixtures("one_thread")


def _config(out: Path, **kw: object):
    from scorp_sumo.posttrain.run import PostTrainConfig

    return PostTrainConfig(**{"init": str(SHIPPED), "data": (str(MERGE),), "out": str(out), "episode_seconds": 3.0,
                              "candidates": 4, "collect_episodes": 1, "iterations": 1, **kw})


@pytest.fixture(scope="module")
def rollouts(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from scorp_sumo.posttrain.methods import collect

    path = tmp_path_factory.mktemp("rollouts") / "rollouts.pt"
    return collect(_config(path.parent / "run"), path)


def test_dpo_loss_matches_a_hand_computation() -> None:
    w, lo = torch.tensor([1.0, -2.0]), torch.tensor([0.5, 0.0])
    rw, rl = torch.tensor([0.0, -1.0]), torch.tensor([0.0, 0.0])
    loss, stats = dpo_loss(w, lo, rw, rl, beta=2.0)
    margins = [(1.0 - 0.0) - (0.5 - 0.0), (-2.0 + 1.0) - 0.0]  # 0.5, -1
    expected = sum(-math.log(1 / (1 + math.exp(-2.0 * m))) for m in margins) / 2
    assert float(loss) == pytest.approx(expected) and stats["accuracy"] == 0.5 and stats["margin"] == -0.25


def test_awr_weights_and_weighted_regression_by_hand() -> None:
    weights = awr_weights(torch.tensor([[0.0, 0.1, -0.1], [1.0, 1.0, 1.0]]), temperature=0.1, max_weight=2.0)
    assert torch.allclose(weights, torch.tensor([[1.0, 2.0, math.exp(-1.0)], [1.0, 1.0, 1.0]]))
    losses, counts = torch.tensor([2.0, 6.0]), torch.tensor([1.0, 3.0])
    assert float(weighted_regression(losses, counts, torch.tensor([1.0, 1.0]))) == pytest.approx(8 / 4)
    assert float(weighted_regression(losses, counts, torch.tensor([3.0, 1.0]))) == pytest.approx(12 / 6)


def test_dpo_with_an_identical_pair_gives_zero_gradient(rollouts: Path) -> None:
    from scorp_sumo.posttrain.offline import load_rollouts, pair_log_probs

    policy, reference = Planner.from_checkpoint(SHIPPED), Planner.from_checkpoint(SHIPPED)
    samples = load_rollouts(rollouts, policy)
    with torch.no_grad():  # let the policy differ from the reference, so that the loss has a gradient at all
        for p in policy.parameters():
            p.add_(0.01 * torch.randn_like(p))
    positions = torch.tensor([[0, 7, 19]])
    same = [(0, 1, 1)]
    logp_w, logp_l = pair_log_probs(policy, samples, same, positions)
    with torch.no_grad():
        ref_w, ref_l = pair_log_probs(reference, samples, same, positions)
    loss, _ = dpo_loss(logp_w, logp_l, ref_w, ref_l, beta=0.1)
    loss.backward()
    assert float(loss.detach()) == pytest.approx(math.log(2.0))
    assert all(p.grad is None or not p.grad.any() for p in policy.parameters())
    policy.zero_grad()
    logp_w, logp_l = pair_log_probs(policy, samples, [(0, 1, 2)], positions)
    dpo_loss(logp_w, logp_l, ref_w, ref_l, beta=0.1)[0].backward()  # a real pair does move the policy
    assert any(p.grad is not None and p.grad.any() for p in policy.parameters())


def test_awr_with_equal_rewards_equals_sft_on_those_samples(rollouts: Path) -> None:
    from scorp_sumo.posttrain.offline import load_rollouts, planned_targets
    from scorp_sumo.train.pretrain import pretrain_loss, pretrain_rows

    planner = Planner.from_checkpoint(SHIPPED)
    (sample, *_) = load_rollouts(rollouts, planner)
    ctx = planned_targets(planner, sample)  # G rows, each candidate's plan its target
    weights = awr_weights(torch.zeros(1, ctx.agent_valid.shape[0]))[0]
    losses, counts = pretrain_rows(planner.model, planner.model, planner.diffusion, ctx,
                                   torch.Generator().manual_seed(3))
    awr = weighted_regression(losses, counts, weights)
    awr.backward()
    awr_grads = [p.grad.clone() for p in planner.parameters()]
    planner.zero_grad()
    sft = pretrain_loss(planner.model, planner.model, planner.diffusion, ctx, torch.Generator().manual_seed(3))
    sft.backward()
    assert float(awr.detach()) == pytest.approx(float(sft.detach()), rel=1e-6) and float(sft.detach()) > 0
    for a, b in zip(awr_grads, (p.grad for p in planner.parameters()), strict=True):
        torch.testing.assert_close(a, b, rtol=1e-5, atol=1e-7)


def test_distillation_imitates_each_groups_executed_plan_on_the_cav_rows(rollouts: Path) -> None:
    from scorp_sumo.posttrain.offline import executed_targets, load_rollouts, planned_targets, sft_epoch
    from scorp_sumo.scene import SceneContext
    from scorp_sumo.train.pretrain import pretrain_loss

    planner = Planner.from_checkpoint(SHIPPED)
    samples = load_rollouts(rollouts, planner)
    demos = executed_targets(planner, samples, rows="all")
    assert len(demos) == len(samples) > 1
    for sample, demo in zip(samples, demos, strict=True):
        every = planned_targets(planner, sample)  # (G, ...): each candidate's plan
        assert torch.equal(demo.target_pose[0], every.target_pose[sample.best])
        others = [c for c in range(every.target_pose.shape[0]) if c != sample.best]
        assert all(not torch.equal(demo.target_pose[0], every.target_pose[c]) for c in others)
        cav = sample.agents[0] & sample.context.agent_valid[0]  # (A,)
        assert torch.equal(demo.target_valid[0].any(-1), cav) and cav.any()
    batch = SceneContext.cat(demos)

    def loss() -> float:  # the same diffusion steps and noise each time
        with torch.no_grad():
            return float(pretrain_loss(planner.model, planner.model, planner.diffusion, batch,
                                       torch.Generator().manual_seed(5)))

    # "averted": only the CAV rows the executed plan keeps clear of a collision another candidate has.
    sample = samples[0]
    cav = (sample.agents[0] & sample.context.agent_valid[0]).nonzero().flatten().tolist()
    assert len(cav) >= 3
    g = sample.chain.shape[1]
    other = (sample.best + 1) % g
    collided = np.zeros((g, sample.agents.shape[1]), bool)
    collided[other, cav[0]] = True  # averted
    collided[[sample.best, other], cav[1]] = True  # the executed plan collides too
    group = SimpleNamespace(context=sample.context, chain=sample.chain, agents=sample.agents, best=sample.best,
                            agent_collided=collided)
    (demo,) = executed_targets(planner, [group])
    assert demo.target_valid[0].any(-1).nonzero().flatten().tolist() == [cav[0]]
    calm = SimpleNamespace(**{**vars(group), "agent_collided": np.zeros_like(collided)})
    assert executed_targets(planner, [calm]) == []  # no candidate collides: nothing to imitate
    with pytest.raises(ValueError, match="rows must be one of"):
        executed_targets(planner, [group], rows="some")

    before = loss()
    optimizer = torch.optim.AdamW(planner.model.parameters(), lr=1e-3, weight_decay=0.0)
    generator = torch.Generator().manual_seed(0)
    for _ in range(8):
        stats = sft_epoch(planner, demos, optimizer, generator, batch_size=4)
    assert all(math.isfinite(s["loss"]) for s in stats)
    assert loss() < 0.7 * before, (before, loss())


def test_rollout_dataset_refuses_other_files_and_architectures(rollouts: Path, tmp_path: Path) -> None:
    from scorp_sumo.planner import get_preset
    from scorp_sumo.posttrain.offline import load_rollouts

    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"not torch")
    with pytest.raises(CheckpointError, match=r"junk\.pt: not a rollout dataset"):
        load_rollouts(junk, Planner.from_checkpoint(SHIPPED))
    with pytest.raises(CheckpointError, match="collected with planner preset 'small'"):
        load_rollouts(rollouts, Planner(get_preset("small", dim=32)))
    with pytest.raises(FileNotFoundError, match="scorp collect"):
        load_rollouts(tmp_path / "missing.pt", Planner.from_checkpoint(SHIPPED))


@pytest.mark.parametrize("method", ["sft", "dpo", "offline-rl"])
def test_each_method_writes_a_checkpoint_evaluate_scores(method: str, rollouts: Path, tmp_path: Path,
                                                         four_way_bundle: Path) -> None:
    from scorp_sumo.evaluate.closed_loop import closed_loop_episode
    from scorp_sumo.posttrain.methods import post_train

    extra = {"dataset": str(rollouts)} if method != "sft" else {"data": (str(four_way_bundle), str(MERGE)),
                                                                 "demo_windows": 2}
    rows = post_train(_config(tmp_path / method, method=method, **extra), quiet=True)
    assert len(rows) == 1 and math.isfinite(rows[0]["policy_loss"]) and rows[0]["samples"] > 0
    tuned = Planner.from_checkpoint(tmp_path / method / "last.pt")
    shipped = Planner.from_checkpoint(SHIPPED)
    moved = sum(float((a - b).abs().sum()) for a, b in zip(tuned.model.state_dict().values(),
                                                           shipped.model.state_dict().values(), strict=True))
    assert moved > 0  # one epoch changed the weights
    metrics = closed_loop_episode(tuned, four_way_bundle, seed=0, episode_seconds=2.0)
    assert math.isfinite(metrics["ADE"])
    with (tmp_path / method / "log.csv").open() as f:
        (logged,) = list(csv.DictReader(f))
    assert logged["method"] == method


def test_an_offline_method_resumes_to_the_same_weights_and_log(rollouts: Path, tmp_path: Path) -> None:
    from scorp_sumo.posttrain.methods import post_train

    def run(name: str, iterations: int, resume: bool = False) -> None:
        post_train(_config(tmp_path / name, method="dpo", dataset=str(rollouts), iterations=iterations,
                           resume=resume), quiet=True)

    run("straight", 2)
    run("cut", 1)
    log = tmp_path / "cut" / "log.csv"
    with log.open(newline="") as f:
        (first,) = list(csv.DictReader(f))
    with log.open("a", newline="") as f:  # a row its checkpoint never saw (stopped between the two)
        csv.DictWriter(f, list(first)).writerow({**first, "iteration": "2"})
    run("cut", 2, resume=True)
    a, b = (torch.load(tmp_path / n / "last.pt", weights_only=True) for n in ("straight", "cut"))
    assert all(torch.equal(a["model"][k], b["model"][k]) for k in a["model"])
    logs = []
    for name in ("straight", "cut"):
        with (tmp_path / name / "log.csv").open(newline="") as f:
            logs.append([{k: v for k, v in row.items() if k != "seconds"} for row in csv.DictReader(f)])
    assert [r["iteration"] for r in logs[1]] == ["1", "2"] and logs[0] == logs[1]


def test_split_lists_agree_with_the_scores_it_wrote(four_way_bundle: Path, tmp_path: Path) -> None:
    from scorp_sumo.evaluate.split import SplitConfig, split
    from scorp_sumo.sim.cosim import SimConfig

    config = SplitConfig(planner=str(SHIPPED), data=(str(ROOT / "networks/sumo"), str(four_way_bundle)),
                         out=str(tmp_path), high_fraction=0.5)
    split(config, SimConfig(episode_seconds=3.0))
    with (tmp_path / "scores.csv").open() as f:
        scores = list(csv.DictReader(f))
    lists = {name: (tmp_path / f"{name}.txt").read_text().split() for name in ("low", "high", "full")}
    resolved = {str(Path(s["scenario"]).resolve()): s for s in scores}
    assert len(scores) == 7 and sorted(lists["full"]) == sorted(resolved)  # every scenario scored
    for path in lists["low"]:
        assert float(resolved[path]["CR"]) + float(resolved[path]["OR"]) > 0
    clean = [p for p, s in resolved.items() if float(s["CR"]) + float(s["OR"]) == 0]
    assert sorted(clean + lists["low"]) == sorted(lists["full"])
    assert set(lists["high"]) <= set(clean) and len(lists["high"]) == min(len(clean), math.ceil(0.5 * 7))
    slowest_high = min(float(resolved[p]["AS"]) for p in lists["high"])
    assert all(float(resolved[p]["AS"]) <= slowest_high for p in set(clean) - set(lists["high"]))
    # The lists are what scorp train --data and scorp evaluate --scenarios take.
    from scorp_sumo.evaluate.scenarios import resolve_scenarios

    assert [str(p) for p in resolve_scenarios([tmp_path / "full.txt"])] == lists["full"]


def test_an_offline_method_that_fails_leaves_no_log_and_a_bad_input_no_folder(rollouts: Path, tmp_path: Path) -> None:
    from scorp_sumo.posttrain.methods import post_train

    data = torch.load(rollouts, weights_only=True)
    for group in data["groups"]:  # every candidate equally good: DPO has no pair
        group["rewards"] = torch.zeros_like(group["rewards"])
    flat = tmp_path / "flat.pt"
    torch.save(data, flat)
    run = tmp_path / "run"
    with pytest.raises(ValueError, match="nothing to train on"):
        post_train(_config(run, method="dpo", dataset=str(flat)), quiet=True)
    assert sorted(p.name for p in run.iterdir()) == ["config.json"]  # no log.csv with a header and no row
    with pytest.raises(FileNotFoundError, match=r"missing\.pt: no such rollout dataset"):
        post_train(_config(tmp_path / "none", method="dpo", dataset=str(tmp_path / "missing.pt")), quiet=True)
    with pytest.raises(FileNotFoundError, match=r"no-such\.sumocfg"):
        post_train(_config(tmp_path / "none", method="sft", data=(str(tmp_path / "no-such.sumocfg"),)), quiet=True)
    assert not (tmp_path / "none").exists()
