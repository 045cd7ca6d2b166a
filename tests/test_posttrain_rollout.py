"""One outer step of the closed-loop rollout: G candidates scored in SUMO, the best executed, and the
behaviour log-likelihoods that the update's importance ratios start from."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest
import torch

from scorp_sumo.planner import Planner
from scorp_sumo.posttrain.rollout import fast_rewards, rollout_step
from scorp_sumo.sim.cosim import SimConfig
from scorp_sumo.sim.env import EnvConfig, ScorpEnv
from scorp_sumo.train.data import scene_config

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.usefixtures("one_thread")


@pytest.fixture(scope="module")
def bundle(four_way_bundle: Path) -> Path:
    return four_way_bundle


def _planner_and_env(bundle: Path) -> tuple[Planner, ScorpEnv]:
    """The shipped planner and an environment over ``bundle`` sized for it (branches one at a time)."""
    planner = Planner.from_checkpoint(ROOT / "networks/checkpoints/small.pt")
    cfg = planner.config
    config = EnvConfig(sim=SimConfig(cav_selection="roles", max_cavs=cfg.num_agents, polyline_points=cfg.num_points,
                                     branch_workers=1), scene=scene_config(cfg))
    return planner, ScorpEnv(bundle, config)


def test_rollout_step_scores_candidates_in_sumo_and_executes_the_best(bundle: Path) -> None:
    planner, env = _planner_and_env(bundle)
    cfg = planner.config
    try:
        env.reset(seed=0)
        start = env.snapshot.time
        group, (_, reward, terminated, truncated, info) = rollout_step(env, planner, torch.Generator().manual_seed(0),
                                                                      candidates=4, horizon_steps=40)
        assert group.rewards.shape == (4,) and group.best == group.executed == int(np.argmax(group.rewards))
        assert len(set(np.round(group.rewards, 6))) > 1  # the candidates differ, and SUMO tells them apart
        assert group.plans.shape[:3] == (4, len(env.sim.cav_ids), 40)
        # The best candidate's first T_a steps were executed: the CAVs are where it planned them.
        assert env.snapshot.time == pytest.approx(start + cfg.exec_steps * cfg.dt)
        cav = np.stack([[s.agents.x[:s.num_cavs], s.agents.y[:s.num_cavs]] for s in info["snapshots"]])  # (T_a, 2, A)
        planned = group.plans[group.best, :, : cfg.exec_steps, :2].transpose(1, 2, 0)  # (T_a, 2, A)
        assert np.abs(cav - planned).max() < 0.05
        assert np.isfinite(reward) and not terminated and not truncated
        # Before any update θ = θ_old: recomputed likelihoods of sampled pairs equal the behaviour ones (ratio 1).
        g = torch.Generator().manual_seed(1)
        candidate = torch.randint(0, 4, (1, 8), generator=g)
        position = torch.randint(0, cfg.diffusion_steps, (1, 8), generator=g)
        with torch.no_grad():
            again = planner.transition_log_prob(group.context, group.chain, candidate, position, group.agents)
        behaviour = (group.log_probs[0, candidate[0], position[0]] * group.agents).sum(-1)[None]
        torch.testing.assert_close(again, behaviour, atol=1e-3, rtol=1e-5)
        assert bool(group.agents.any())
    finally:
        env.close()


def test_sample_mode_executes_one_draw_of_the_policy_not_the_best(bundle: Path) -> None:
    planner, env = _planner_and_env(bundle)
    cfg = planner.config
    try:
        for seed in range(6):  # a step whose best candidate is not the first draw, so the two modes differ
            env.reset(seed=0)
            group, (_, _, _, _, info) = rollout_step(env, planner, torch.Generator().manual_seed(seed), candidates=4,
                                                     execute="sample")
            if group.best != 0:
                break
        assert group.best == int(np.argmax(group.rewards)) != 0 and group.executed == 0
        cav = np.stack([[s.agents.x[:s.num_cavs], s.agents.y[:s.num_cavs]] for s in info["snapshots"]])  # (T_a, 2, A)
        drawn, best = (group.plans[c, :, : cfg.exec_steps, :2].transpose(1, 2, 0) for c in (0, group.best))
        assert np.abs(cav - drawn).max() < 0.05 < np.abs(cav - best).max()
        with pytest.raises(ValueError, match="execute must be one of"):
            rollout_step(env, planner, torch.Generator(), execute="worst")
    finally:
        env.close()


def test_one_update_moves_the_policy_toward_the_better_candidate(bundle: Path) -> None:
    import copy

    from scorp_sumo.posttrain.update import update_epoch

    planner, env = _planner_and_env(bundle)
    reference = copy.deepcopy(planner).eval()
    cfg = planner.config
    try:
        env.reset(seed=0)
        group, _ = rollout_step(env, planner, torch.Generator().manual_seed(0), candidates=4, horizon_steps=40)
    finally:
        env.close()
    best, worst = int(np.argmax(group.rewards)), int(np.argmin(group.rewards))
    k = cfg.diffusion_steps

    def chain_logp(p: Planner, c: int) -> float:
        with torch.no_grad():
            cand, pos = torch.full((1, k), c), torch.arange(k)[None]
            return float(p.transition_log_prob(group.context, group.chain, cand, pos, group.agents).sum())

    before = chain_logp(planner, best) - chain_logp(planner, worst)
    optimizer = torch.optim.AdamW(planner.model.parameters(), lr=1e-4, weight_decay=0.0)
    log = update_epoch(planner, reference, [group], optimizer, torch.Generator().manual_seed(0), batch_size=16,
                       gate=None)
    assert len(log) == (4 * k + 15) // 16 and all(np.isfinite(r["loss"]) and r["kl"] >= 0 for r in log)
    after = chain_logp(planner, best) - chain_logp(planner, worst)
    assert after > before  # the better candidate's chain became likelier relative to the worse one
    # A group whose candidates all scored the same is dropped by the gate: no step, no change.
    group.rewards = np.full_like(group.rewards, group.rewards.mean())
    state = {n: p.detach().clone() for n, p in planner.model.named_parameters()}
    assert update_epoch(planner, reference, [group], optimizer, torch.Generator().manual_seed(0)) == []
    assert all(torch.equal(p, state[n]) for n, p in planner.model.named_parameters())


def test_agent_credit_moves_each_cav_toward_its_own_better_candidate(bundle: Path) -> None:
    import copy

    from scorp_sumo.posttrain.update import update_epoch

    planner, env = _planner_and_env(bundle)
    reference = copy.deepcopy(planner).eval()
    k = planner.config.diffusion_steps
    try:
        env.reset(seed=0)
        group, _ = rollout_step(env, planner, torch.Generator().manual_seed(0), candidates=4, horizon_steps=40)
    finally:
        env.close()
    cav_rows = group.agents[0].numpy()
    rows = np.flatnonzero(cav_rows).tolist()
    assert len(rows) >= 2 and group.agent_rewards.shape == (4, len(cav_rows))
    assert not group.agent_rewards[:, ~cav_rows].any() and group.agent_rewards[:, cav_rows].any()
    # Opposite preferences for two CAV rows: the first prefers candidate 0, the second candidate 1, others flat.
    own = np.zeros_like(group.agent_rewards)
    own[:, rows[0]], own[:, rows[-1]] = [1.0, 0.0, 0.5, 0.5], [0.0, 1.0, 0.5, 0.5]
    group.agent_rewards = own

    def row_logp(p: Planner, c: int, row: int) -> float:
        with torch.no_grad():
            cand, pos = torch.full((1, k), c), torch.arange(k)[None]
            return float(p.transition_log_prob(group.context, group.chain, cand, pos, group.agents,
                                               per_agent=True)[0, :, row].sum())

    before = [row_logp(planner, 0, r) - row_logp(planner, 1, r) for r in (rows[0], rows[-1])]
    optimizer = torch.optim.AdamW(planner.model.parameters(), lr=1e-4, weight_decay=0.0)
    update_epoch(planner, reference, [group], optimizer, torch.Generator().manual_seed(0), gate=None, credit="agent")
    after = [row_logp(planner, 0, r) - row_logp(planner, 1, r) for r in (rows[0], rows[-1])]
    assert after[0] > before[0] and after[1] < before[1]  # each row toward its own better candidate


def test_scorp_train_logs_checkpoints_and_resumes_exactly(bundle: Path, tmp_path: Path) -> None:
    from scorp_sumo.cli import main

    common = ["train", "--data", str(bundle), "--iterations", "2", "--episodes", "1", "--episode-seconds", "2",
              "--candidates", "3", "--horizon-steps", "20", "--batch-size", "16", "--lr", "1e-4", "--gate", "none",
              "--distill-epochs", "1", "--distill-batch-size", "2", "--distill-rows", "all"]
    assert main([*common, "--out", str(tmp_path / "straight")]) == 0
    assert main([*common, "--out", str(tmp_path / "cut"), "--iterations", "1"]) == 0
    assert main([*common, "--out", str(tmp_path / "cut"), "--resume"]) == 0
    a = torch.load(tmp_path / "straight" / "last.pt", weights_only=True)
    b = torch.load(tmp_path / "cut" / "last.pt", weights_only=True)
    assert a["iteration"] == b["iteration"] == 2
    assert all(torch.equal(a["model"][k], b["model"][k]) for k in a["model"])
    assert any(not torch.equal(a["model"][k], a["reference"][k]) for k in a["model"])  # it did train
    assert all(torch.equal(a["reference"][k], b["reference"][k]) for k in a["reference"])
    logs = [list(csv.DictReader((tmp_path / run / "log.csv").open())) for run in ("straight", "cut")]
    assert list(logs[0][0])[:4] == ["iteration", "env_steps", "reward_mean", "reward_std"]
    assert logs[0][0]["gate_unit"] == "group"  # --credit scene gates groups
    assert json.loads((tmp_path / "cut" / "config.json").read_text())["tool"] == "scorp train"
    assert len(logs[0]) == len(logs[1]) == 2
    assert all(math.isfinite(float(row["distill_loss"])) for row in logs[0])
    untimed = [[{k: v for k, v in row.items() if not k.startswith("seconds")} for row in log] for log in logs]
    assert untimed[0] == untimed[1]  # the same log but for the timings
    # A log an older version wrote (a column fewer), with a row its checkpoint never saw: the resumed log
    # keeps the checkpoint's rows under today's header.
    old = tmp_path / "cut" / "log.csv"
    with old.open(newline="") as f:
        rows = list(csv.DictReader(f))
    with old.open("w", newline="") as f:
        writer = csv.DictWriter(f, [k for k in rows[0] if k != "headway_rate"], extrasaction="ignore")
        writer.writeheader()
        writer.writerows([rows[0], rows[1], {**rows[1], "iteration": "3"}])
    assert main([*common, "--out", str(tmp_path / "cut"), "--iterations", "3", "--resume"]) == 0
    with old.open(newline="") as f:
        resumed = list(csv.DictReader(f))
    assert [r["iteration"] for r in resumed] == ["1", "2", "3"]
    assert resumed[0]["headway_rate"] == "" and resumed[2]["headway_rate"] == "nan"  # today's header throughout
    assert resumed[1]["reward_mean"] == rows[1]["reward_mean"] != resumed[2]["reward_mean"]
    with pytest.raises(SystemExit, match="STD1 <= STD2"):  # a one-line error before anything runs
        main([*common, "--out", str(tmp_path / "bad"), "--gate", "0.1,0.01"])
    assert not (tmp_path / "bad").exists()
    missing = ["train", "--data", str(tmp_path / "no-such-bundle"), "--out", str(tmp_path / "missing")]
    assert main(missing) == 1  # a one-line error naming the scenario, and no run folder
    assert not (tmp_path / "missing").exists()


def test_scorp_train_scores_with_the_reward_weights_it_is_given(bundle: Path, tmp_path: Path) -> None:
    from scorp_sumo.cli import main

    common = ["train", "--data", str(bundle), "--iterations", "1", "--episodes", "1", "--episode-seconds", "2",
              "--candidates", "3", "--horizon-steps", "20", "--lr", "1e-4", "--gate", "none", "--pairs-per-group", "4"]
    weights = {"default": (8.0, 1.0, 4.0), "progress only": (0.0, 0.0, 1.0), "safety first": (50.0, 3.0, 0.5)}
    for name, (wc, wo, we) in weights.items():
        flags = [] if name == "default" else [
            "--w-collision", str(wc), "--w-offroad", str(wo), "--w-efficiency", str(we)]
        assert main([*common, *flags, "--out", str(tmp_path / name)]) == 0
        (row,) = csv.DictReader((tmp_path / name / "log.csv").open())
        # R_ENV is linear in its per-agent-step terms, which the log gives unweighted.
        expected = we * float(row["progress"]) - wo * float(row["offroad_rate"]) - wc * float(row["collision_rate"])
        assert float(row["reward_mean"]) == pytest.approx(expected, abs=1e-9), name
        assert float(row["progress"]) > 0
    with pytest.raises(SystemExit, match="w_collision must be >= 0"):
        main([*common, "--out", str(tmp_path / "bad"), "--w-collision", "-1"])
    assert not (tmp_path / "bad").exists()


def test_scorp_train_reward_and_advantage_flags_make_the_config() -> None:
    import argparse

    from scorp_sumo.config import add_config_arguments, config_from_args
    from scorp_sumo.metrics import RewardConfig
    from scorp_sumo.posttrain.run import PostTrainConfig

    parser = argparse.ArgumentParser()
    add_config_arguments(parser, PostTrainConfig)

    def reward(*flags: str) -> RewardConfig:
        return config_from_args(PostTrainConfig, parser.parse_args(list(flags))).reward_config()

    assert reward() == RewardConfig()  # the paper's R_ENV unless told otherwise
    assert reward("--collision-persists", "--clip-progress", "--s-max", "1.4", "--w-offroad", "2",
                  "--at-fault") == RewardConfig(w_offroad=2.0, collision_persists=True, clip_progress=True, s_max=1.4,
                                                at_fault=True)
    with pytest.raises(SystemExit, match="s_max must be > 0"):  # a one-line error
        reward("--s-max", "0")
    config = config_from_args(PostTrainConfig, parser.parse_args(["--advantage-scale", "batch"]))
    assert config.advantage_scale == "batch" and config.reward_config() == RewardConfig()
    with pytest.raises(SystemExit, match="advantage_scale must be one of"):
        config_from_args(PostTrainConfig, parser.parse_args(["--advantage-scale", "global"]))
    assert config.execute == "best"  # the paper's rollouts unless told otherwise
    assert config_from_args(PostTrainConfig, parser.parse_args(["--execute", "sample"])).execute == "sample"
    with pytest.raises(SystemExit, match="execute must be one of"):
        config_from_args(PostTrainConfig, parser.parse_args(["--execute", "worst"]))


def test_fast_reward_mode_scores_without_sumo_and_checks_agreement_when_asked(bundle: Path,
                                                                              monkeypatch: pytest.MonkeyPatch) -> None:
    planner, env = _planner_and_env(bundle)
    try:
        env.reset(seed=0)
        snap = env.snapshot
        branched = []
        real_branch = env.sim.branch
        monkeypatch.setattr(env.sim, "branch", lambda plans: branched.append(1) or real_branch(plans))
        group, _ = rollout_step(env, planner, torch.Generator().manual_seed(0), candidates=4, reward="fast",
                                check=False)
        assert branched == [] and group.agree is None  # fast mode without the check never branches SUMO
        np.testing.assert_allclose(group.rewards, fast_rewards(env, snap, group.plans).total)
        assert group.best == int(np.argmax(group.rewards)) and set(group.seconds) >= {"sample", "reward"}
        group, _ = rollout_step(env, planner, torch.Generator().manual_seed(0), candidates=4, reward="fast")
        assert branched == [1] and isinstance(group.agree, bool)
        group, _ = rollout_step(env, planner, torch.Generator().manual_seed(0), candidates=4, reward="sumo")
        assert branched == [1, 1] and isinstance(group.agree, bool)
        with pytest.raises(ValueError, match="reward must be one of"):
            rollout_step(env, planner, torch.Generator(), reward="exact")
    finally:
        env.close()


def test_scorp_train_gives_the_same_run_with_two_worker_processes(bundle: Path, tmp_path: Path) -> None:
    from scorp_sumo.cli import main

    common = ["train", "--data", str(bundle), "--iterations", "1", "--episodes", "2", "--episode-seconds", "2",
              "--candidates", "3", "--horizon-steps", "20", "--lr", "1e-4", "--gate", "none", "--pairs-per-group", "8"]
    assert main([*common, "--out", str(tmp_path / "one")]) == 0
    assert main([*common, "--out", str(tmp_path / "two"), "--workers", "2"]) == 0
    a = torch.load(tmp_path / "one" / "last.pt", weights_only=True)
    b = torch.load(tmp_path / "two" / "last.pt", weights_only=True)
    # Episodes are seeded by (seed, iteration, episode) and used in episode order: who ran them does not matter.
    for k in a["model"]:
        torch.testing.assert_close(a["model"][k], b["model"][k], atol=1e-6, rtol=1e-5)
    logs = [next(csv.DictReader((tmp_path / run / "log.csv").open())) for run in ("one", "two")]
    assert logs[0]["env_steps"] == logs[1]["env_steps"] and logs[0]["reward_mean"] == logs[1]["reward_mean"]


def test_scorp_train_killed_mid_run_resumes_to_the_uninterrupted_run(bundle: Path, tmp_path: Path) -> None:
    import os
    import subprocess
    import sys
    import time

    common = [sys.executable, "-m", "scorp_sumo.cli", "train", "--data", str(bundle), "--iterations", "3",
              "--episodes", "1", "--episode-seconds", "2", "--candidates", "3", "--horizon-steps", "20",
              "--batch-size", "16", "--lr", "1e-4", "--gate", "none"]
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    subprocess.run([*common, "--out", str(tmp_path / "straight")], check=True, env=env, capture_output=True)
    run = tmp_path / "killed"
    victim = subprocess.Popen([*common, "--out", str(run)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    while not (run / "last.pt").is_file() and victim.poll() is None:  # killed once its first checkpoint is down
        time.sleep(0.02)
    victim.kill()
    assert victim.wait() == -9, "the run finished before it could be killed"
    assert torch.load(run / "last.pt", weights_only=True)["iteration"] < 3
    subprocess.run([*common, "--out", str(run), "--resume"], check=True, env=env, capture_output=True)
    a = torch.load(tmp_path / "straight" / "last.pt", weights_only=True)
    b = torch.load(run / "last.pt", weights_only=True)
    assert a["iteration"] == b["iteration"] == 3
    assert all(torch.equal(a["model"][k], b["model"][k]) for k in a["model"])
    assert all(torch.equal(a["optimizer"]["state"][i]["exp_avg"], b["optimizer"]["state"][i]["exp_avg"])
               for i in a["optimizer"]["state"])
    logs = [[{k: v for k, v in row.items() if not k.startswith("seconds")}
             for row in csv.DictReader((folder / "log.csv").open())] for folder in (tmp_path / "straight", run)]
    assert logs[0] == logs[1] and len(logs[0]) == 3
    assert sorted(p.name for p in run.iterdir()) == sorted(p.name for p in (tmp_path / "straight").iterdir())


def test_scorp_train_writes_only_into_a_run_folder_of_its_own(bundle: Path, tmp_path: Path,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    import os
    import subprocess
    import sys
    import time

    from scorp_sumo.cli import main

    common = ["train", "--data", str(bundle), "--iterations", "1", "--episodes", "1", "--candidates", "3",
              "--horizon-steps", "20", "--lr", "1e-4", "--pairs-per-group", "4"]

    def refused(out: Path, *flags: str) -> str:
        assert main([*common, "--out", str(out), *flags]) == 1
        (line,) = capsys.readouterr().err.strip().splitlines()  # one line
        return line

    user = tmp_path / "mine"
    user.mkdir()
    (user / "notes.txt").write_text("my notes")
    assert "mine: holds files that scorp train did not write" in refused(user)
    assert "mine: holds files" in refused(user, "--resume")  # --resume continues only a run of scorp train's
    assert [p.name for p in user.iterdir()] == ["notes.txt"] and (user / "notes.txt").read_text() == "my notes"
    assert f"{user / 'notes.txt'} is a file, not a folder" in refused(user / "notes.txt" / "run")
    assert "never/last.pt: no such checkpoint" in refused(tmp_path / "never", "--resume")
    assert not (tmp_path / "never").exists()
    # Killed before its first iteration ends: RUN holds its config.json, no log.csv with a header and no row.
    run = tmp_path / "killed"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    victim = subprocess.Popen([sys.executable, "-m", "scorp_sumo.cli", *common, "--episode-seconds", "8",
                               "--out", str(run)], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while not (run / "config.json").is_file() and victim.poll() is None:
        time.sleep(0.02)
    victim.kill()
    assert victim.wait() == -9, "the run finished before it could be killed"
    assert sorted(p.name for p in run.iterdir()) == ["config.json"]
    assert json.loads((run / "config.json").read_text())["tool"] == "scorp train"
    # The folder is scorp train's: a new run goes into it. Under --credit agent the gate counts CAV rows.
    assert main([*common, "--episode-seconds", "2", "--credit", "agent", "--out", str(run)]) == 0
    (row,) = csv.DictReader((run / "log.csv").open())
    assert row["gate_unit"] == "cav_row"
    assert sorted(p.name for p in run.iterdir()) == ["config.json", "last.pt", "log.csv"]
