"""The RL environments: what Gymnasium's and PettingZoo's own checkers accept, off-the-shelf learners running
on them, SUMO errors mid-episode, and vector envs whose dead workers are replaced."""

from __future__ import annotations

import importlib.util
import os
import signal
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")
pytest.importorskip("pettingzoo")

import scorp_sumo.rl  # noqa: E402 - after the skips: registers scorp/Scenario-v0
from scorp_sumo.rl.gym_env import GymConfig, ScorpGymEnv  # noqa: E402
from scorp_sumo.rl.parallel_env import ScorpParallelEnv  # noqa: E402
from scorp_sumo.rl.vector import make_vector_env  # noqa: E402
from scorp_sumo.scene import SceneConfig  # noqa: E402
from scorp_sumo.sim.cosim import SimConfig  # noqa: E402
from scorp_sumo.sim.env import EnvConfig  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
PLAIN = ROOT / "networks/sumo/random_mixed/random_mixed.sumocfg"  # randomTrips flows, persons, sigma > 0
pytestmark = pytest.mark.usefixtures("one_thread")


def small(episode_seconds: float = 3.0) -> GymConfig:
    return GymConfig(env=EnvConfig(sim=SimConfig(max_cavs=4, polyline_points=10, episode_seconds=episode_seconds),
                                   scene=SceneConfig(num_agents=8, num_polylines=32, points_per_polyline=10,
                                                     num_lights=4)))


def broken(tmp_path: Path) -> Path:
    """The soak script's scenario whose route breaks 1 s into the episode (grid_actuated plus a bad vehicle)."""
    spec = importlib.util.spec_from_file_location("soak", ROOT / "scripts" / "soak.py")
    soak = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(soak)
    return soak.broken_scenario(tmp_path)


@pytest.mark.parametrize("which", ["bundle", "plain"])
def test_gymnasium_env_checker_passes(which: str, four_way_bundle: Path) -> None:
    from gymnasium.utils.env_checker import check_env

    scenario = four_way_bundle if which == "bundle" else PLAIN
    env = gymnasium.make(scorp_sumo.rl.ENV_ID, scenario=str(scenario), config=small(), render_mode="rgb_array")
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*infinity.*")  # positions are unbounded by nature
        check_env(env.unwrapped, skip_render_check=False)
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs) and len(info["cav_ids"]) >= 1
    rows = obs["cav_row"][obs["cav_row"] >= 0]
    assert obs["agent_controlled"][rows].all() and obs["agent_controlled"].sum() == len(rows)
    total, over = 0, False
    while not over:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs) and np.isfinite(reward)
        assert set(info["reward_terms"]) == {"collision", "offroad", "efficiency", "kinematics"}
        total, over = total + 1, terminated or truncated
    assert truncated and total == 3  # 3 s of 1 s chunks
    frame = env.render()
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.std() > 5
    env.close()


@pytest.mark.parametrize("which", ["bundle", "plain"])
def test_pettingzoo_parallel_api_passes(which: str, four_way_bundle: Path) -> None:
    from pettingzoo.test import parallel_api_test

    scenario = four_way_bundle if which == "bundle" else PLAIN
    env = ScorpParallelEnv(scenario, small())
    parallel_api_test(env, num_cycles=20)
    observations, infos = env.reset(seed=0)
    assert env.agents and set(observations) == set(env.agents) == set(infos)
    for agent, obs in observations.items():  # each agent sees the scene in its own frame, itself first
        assert obs["agent_controlled"][0] == 1 and np.allclose(obs["agent_pose"][0], 0, atol=1e-4)
        assert obs["cav_row"][int(agent.split("_")[1])] == 0
    _, rewards, _, _, infos = env.step({a: env.action_space(a).sample() for a in env.agents})
    weights = env.single.config.env.reward
    for agent, reward in rewards.items():  # its own terms of R_ENV, per step
        terms = infos[agent]["reward_terms"]
        assert reward == pytest.approx(sum(weights.weight(k) * v for k, v in terms.items()) / 10)
    env.close()


def test_sumo_error_mid_episode_ends_it_in_info_and_reset_is_clean(tmp_path: Path) -> None:
    env = ScorpGymEnv(broken(tmp_path), small(episode_seconds=4.0))
    for _ in range(2):  # the same error each episode, and each reset starts cleanly
        env.reset(seed=0)
        _, reward, terminated, truncated, info = env.step(np.zeros(env.action_space.shape, np.float32))
        assert not terminated and "SimulationError" not in info  # t = 20 .. 21 s: before the broken departure
        obs2, reward, terminated, truncated, info = env.step(np.zeros(env.action_space.shape, np.float32))
        assert terminated and not truncated and reward == 0.0
        assert "Vehicle 'broken' has no valid route" in info["SimulationError"] and "\n" not in info["SimulationError"]
        assert env.observation_space.contains(obs2)
        with pytest.raises(RuntimeError, match="call reset"):
            env.step(np.zeros(env.action_space.shape, np.float32))
    env.close()


def test_vector_env_over_scenarios_replaces_a_killed_worker(four_way_bundle: Path) -> None:
    env = make_vector_env([four_way_bundle, PLAIN], small(episode_seconds=2.0))
    try:
        obs, _ = env.reset(seed=0)
        assert obs["frame"].shape == (2, 3) and not np.allclose(obs["frame"][0], obs["frame"][1])
        ends = 0
        for _ in range(5):  # episodes of 2 steps, autoreset on the step after
            obs, rewards, terminated, truncated, _ = env.step(env.action_space.sample())
            assert env.observation_space.contains(obs) and np.isfinite(rewards).all()
            ends += int(truncated.sum())
        assert ends == 4
        os.kill(env.processes[1].pid, signal.SIGKILL)
        time.sleep(0.5)
        _, _, terminated, truncated, infos = env.step(env.action_space.sample())
        assert env.restarts == 1 and truncated.all() and not terminated.any() and infos["worker_restarted"].all()
        obs, rewards, _, _, _ = env.step(env.action_space.sample())  # and it goes on
        assert np.isfinite(rewards).all() and all(p.is_alive() for p in env.processes)
    finally:
        env.close()


def test_ray_vector_env_replaces_a_dead_actor(four_way_bundle: Path) -> None:
    ray = pytest.importorskip("ray")
    from scorp_sumo.rl.vector import RayVectorEnv

    running = ray.is_initialized()  # another test's Ray (and its runtime_env) is used, and left as it was
    env = RayVectorEnv([four_way_bundle, PLAIN], small(episode_seconds=2.0))  # a local Ray, or the one running
    try:
        obs, _ = env.reset(seed=0)
        assert env.observation_space.contains(obs)
        ray.kill(env.actors[0])
        _, _, _, truncated, infos = env.step(env.action_space.sample())
        assert env.restarts == 1 and truncated[0] and infos["worker_restarted"][0]
        obs, rewards, _, _, _ = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs) and np.isfinite(rewards).all()
    finally:
        env.close()
        if not running:  # a Ray started here would carry no runtime_env into later tests
            ray.shutdown()


def test_stable_baselines3_ppo_and_a_per_agent_loop_run_unadapted() -> None:
    pytest.importorskip("stable_baselines3")
    result = subprocess.run([sys.executable, str(ROOT / "scripts/rl_example.py"), "--scenario",
                             str(ROOT / "networks/sumo/merge/merge.sumocfg"), "--ppo-steps", "512",
                             "--agent-steps", "200", "--episode-seconds", "4"],
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-2000:]
    ppo, agents = (line for line in result.stdout.splitlines() if line.startswith(("ppo", "independent")))
    assert "'env_steps': 512" in ppo and "'episodes': 128" in ppo  # 512 chunks of 1 s = 5120 SUMO steps
    assert "'env_steps': 200" in agents and "'weights_moved': 0.0" not in agents
