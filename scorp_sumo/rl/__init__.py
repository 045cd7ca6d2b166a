"""Environments that RL libraries accept: a `gymnasium.Env` (registered as ``scorp/Scenario-v0``), a
PettingZoo `ParallelEnv` (one agent per CAV) and vectorised versions (`scorp_sumo.rl.vector`).

Needs the ``rl`` extra: ``pip install -e ".[rl]"`` (gymnasium, pettingzoo).
"""

import gymnasium

from scorp_sumo.rl.gym_env import GymConfig, ScorpGymEnv

ENV_ID = "scorp/Scenario-v0"
if ENV_ID not in gymnasium.registry:
    gymnasium.register(ENV_ID, entry_point="scorp_sumo.rl.gym_env:ScorpGymEnv", disable_env_checker=True)

__all__ = ["ENV_ID", "GymConfig", "ScorpGymEnv"]
