"""Off-the-shelf RL on the co-simulation, with no adapter written for either library.

1. Stable-Baselines3 PPO (MultiInputPolicy) on the Gymnasium env ``scorp/Scenario-v0``.
2. A plain per-agent loop on the PettingZoo ParallelEnv: every CAV its own linear Gaussian policy over a few
   features of its own observation, trained by REINFORCE on its own reward.

    python scripts/rl_example.py --scenario networks/sumo/merge/merge.sumocfg --ppo-steps 20000 --agent-steps 5000

Prints, for each, environment steps, simulated seconds, wall time and the mean reward of the first and
last quarter of the episodes (small budgets learn little: this shows the libraries run, not a result).
Needs ``pip install -e ".[rl]" stable-baselines3``.
"""

from __future__ import annotations

import argparse
import time

import gymnasium
import numpy as np
import torch

import scorp_sumo.rl  # noqa: F401 - registers scorp/Scenario-v0
from scorp_sumo.rl.gym_env import GymConfig
from scorp_sumo.rl.parallel_env import ScorpParallelEnv
from scorp_sumo.scene import SceneConfig
from scorp_sumo.sim.cosim import SimConfig
from scorp_sumo.sim.env import EnvConfig


def small_config(episode_seconds: float) -> GymConfig:
    """A compact scene (8 agents, 32 polylines of 10 points) so that an MLP policy stays small."""
    return GymConfig(env=EnvConfig(sim=SimConfig(max_cavs=4, polyline_points=10, episode_seconds=episode_seconds),
                                   scene=SceneConfig(num_agents=8, num_polylines=32, points_per_polyline=10,
                                                     num_lights=4)))


def _quarters(returns: list[float]) -> tuple[float, float]:
    q = max(1, len(returns) // 4)
    return float(np.mean(returns[:q])), float(np.mean(returns[-q:]))


def run_ppo(scenario: str, steps: int, config: GymConfig, seed: int = 0) -> dict[str, float]:
    from stable_baselines3 import PPO
    from stable_baselines3.common.monitor import Monitor

    env = Monitor(gymnasium.make("scorp/Scenario-v0", scenario=scenario, config=config))
    model = PPO("MultiInputPolicy", env, n_steps=64, batch_size=32, n_epochs=2, seed=seed, device="cpu", verbose=0)
    tick = time.perf_counter()
    model.learn(total_timesteps=steps)
    seconds = time.perf_counter() - tick
    returns = list(env.get_episode_rewards())
    env.close()
    first, last = _quarters(returns) if returns else (float("nan"), float("nan"))
    return {"env_steps": model.num_timesteps, "episodes": len(returns), "wall_s": seconds,
            "sim_s": model.num_timesteps * config.chunk_steps * config.env.sim.step_length,
            "return_first_quarter": first, "return_last_quarter": last}


def _features(obs: dict[str, np.ndarray]) -> np.ndarray:
    """Its own speed and the nearest other agents' positions in its frame (it is context row 0)."""
    pose, valid = obs["agent_pose"], obs["agent_valid"].astype(bool)
    others = pose[1:][valid[1:]][:3, :2].ravel()
    return np.concatenate([[obs["agent_speed"][0] / 10.0, 1.0], np.pad(others, (0, 6 - others.size)) / 30.0])


def run_independent_agents(scenario: str, steps: int, config: GymConfig, seed: int = 0,
                           lr: float = 1e-2) -> dict[str, float]:
    """REINFORCE per agent: action (T, 2) = tanh(W x) scaled into the action box, W per CAV slot."""
    env = ScorpParallelEnv(scenario, config)
    rng = torch.Generator().manual_seed(seed)
    space = env.action_space(env.possible_agents[0])
    low, high = torch.as_tensor(space.low), torch.as_tensor(space.high)
    weights = {a: torch.zeros(8, int(np.prod(space.shape)), requires_grad=True) for a in env.possible_agents}
    optimiser = torch.optim.Adam(list(weights.values()), lr=lr)
    done_steps, returns, tick = 0, [], time.perf_counter()
    episode = 0
    while done_steps < steps:
        observations, _ = env.reset(seed=seed + episode)
        episode += 1
        log_probs: dict[str, list[torch.Tensor]] = {a: [] for a in env.agents}
        rewards: dict[str, list[float]] = {a: [] for a in env.agents}
        while env.agents:
            actions = {}
            for agent in env.agents:
                mean = torch.tanh(torch.as_tensor(_features(observations[agent]), dtype=torch.float32)
                                  @ weights[agent]).view(space.shape)
                noise = torch.randn(space.shape, generator=rng) * 0.3
                sample = (mean + noise).detach()
                log_probs[agent].append(-((sample - mean) ** 2).sum() / (2 * 0.3**2))
                actions[agent] = (low + (sample.clamp(-1, 1) + 1) / 2 * (high - low)).numpy()
            observations, reward, _, _, _ = env.step(actions)
            for agent, value in reward.items():
                rewards[agent].append(value)
            done_steps += 1
        loss = torch.zeros(())
        for agent, values in rewards.items():
            if values:
                ret = float(np.sum(values))
                returns.append(ret)
                loss = loss - ret * torch.stack(log_probs[agent]).sum()
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
    env.close()
    first, last = _quarters(returns)
    return {"env_steps": done_steps, "episodes": episode, "agent_episodes": len(returns),
            "wall_s": time.perf_counter() - tick, "sim_s": done_steps * config.chunk_steps * config.env.sim.step_length,
            "return_first_quarter": first, "return_last_quarter": last,
            "weights_moved": float(sum(w.detach().abs().sum() for w in weights.values()))}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", default="networks/sumo/merge/merge.sumocfg")
    parser.add_argument("--ppo-steps", type=int, default=20_000, help="PPO environment steps (0: skip)")
    parser.add_argument("--agent-steps", type=int, default=5_000, help="per-agent loop environment steps (0: skip)")
    parser.add_argument("--episode-seconds", type=float, default=4.0)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    torch.set_num_threads(1)
    config = small_config(args.episode_seconds)
    if args.ppo_steps:
        print("ppo", {k: round(v, 3) for k, v in run_ppo(args.scenario, args.ppo_steps, config, args.seed).items()})
    if args.agent_steps:
        result = run_independent_agents(args.scenario, args.agent_steps, config, args.seed)
        print("independent agents", {k: round(v, 3) for k, v in result.items()})


if __name__ == "__main__":
    main()
