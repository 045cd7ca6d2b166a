"""Vectorised environments: one `ScorpGymEnv` per process (libsumo holds one simulation per process), over
several scenarios, with dead workers replaced.

``make_vector_env(scenarios, config)``: `gymnasium.vector.AsyncVectorEnv` in a wrapper that, when a worker
process dies, starts the vector afresh and reports the cut episodes as truncated with
``infos["worker_restarted"]``. ``RayVectorEnv``: the same over Ray actors, for more than one machine; a
dead actor is replaced alone. Both autoreset on the step after an episode ends (Gymnasium's NEXT_STEP).
"""

from __future__ import annotations

import contextlib
import functools
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np
from gymnasium.vector import AsyncVectorEnv, VectorEnv
from gymnasium.vector.utils import batch_space, concatenate, create_empty_array

from scorp_sumo.rl.gym_env import GymConfig, ScorpGymEnv
from scorp_sumo.rl.spaces import action_space, observation_space

_DEAD_WORKER = (EOFError, BrokenPipeError, ConnectionError, OSError)


def _factories(scenarios: Sequence[str | Path], config: GymConfig) -> list[Callable[[], gymnasium.Env]]:
    return [functools.partial(ScorpGymEnv, str(s), config) for s in scenarios]


class ResilientVectorEnv(VectorEnv):
    """`AsyncVectorEnv` over ``env_fns`` that survives a worker that dies (killed, out of memory, a crash)."""

    def __init__(self, env_fns: list[Callable[[], gymnasium.Env]], **async_options: Any) -> None:
        self.env_fns, self.async_options = env_fns, async_options
        self.env = AsyncVectorEnv(env_fns, **async_options)
        self.num_envs = self.env.num_envs
        self.single_observation_space, self.observation_space = self.env.single_observation_space, \
            self.env.observation_space
        self.single_action_space, self.action_space = self.env.single_action_space, self.env.action_space
        self.metadata = self.env.metadata
        self.restarts = 0

    def _restart(self) -> None:
        with contextlib.suppress(Exception):  # the old one is broken: close what can be closed
            self.env.close(terminate=True)
        self.env = AsyncVectorEnv(self.env_fns, **self.async_options)
        self.restarts += 1

    def reset(self, *, seed: int | list[int] | None = None, options: dict | None = None) -> tuple[Any, dict]:
        try:
            return self.env.reset(seed=seed, options=options)
        except _DEAD_WORKER:
            self._restart()
            return self.env.reset(seed=seed, options=options)

    def step(self, actions: np.ndarray) -> tuple[Any, np.ndarray, np.ndarray, np.ndarray, dict]:
        try:
            return self.env.step(actions)
        except _DEAD_WORKER:
            self._restart()
            obs, infos = self.env.reset()
            n = self.num_envs
            infos = {**infos, "worker_restarted": np.ones(n, bool), "_worker_restarted": np.ones(n, bool)}
            return obs, np.zeros(n), np.zeros(n, bool), np.ones(n, bool), infos

    @property
    def processes(self) -> list:
        return self.env.processes

    def close_extras(self, **kwargs: Any) -> None:
        self.env.close(**kwargs)


def make_vector_env(scenarios: Sequence[str | Path], config: GymConfig = GymConfig(),
                    **async_options: Any) -> ResilientVectorEnv:
    """One worker process per scenario (repeat a scenario for several copies of it)."""
    if not scenarios:
        raise ValueError("make_vector_env: no scenario")
    return ResilientVectorEnv(_factories(scenarios, config), **async_options)


class RayVectorEnv(VectorEnv):
    """One `ScorpGymEnv` per Ray actor: on the Ray already running, the cluster at ``address`` (or RAY_ADDRESS),
    else a local one started here, as the co-simulation's Ray worker pool does."""

    def __init__(self, scenarios: Sequence[str | Path], config: GymConfig = GymConfig(),
                 num_cpus_per_env: float = 1.0, address: str | None = None) -> None:
        from converters.ray_cluster import init_ray

        ray = init_ray(address)
        if not scenarios:
            raise ValueError("RayVectorEnv: no scenario")
        self._ray = ray
        self.scenarios, self.config = [str(s) for s in scenarios], config
        self._actor = ray.remote(num_cpus=num_cpus_per_env, max_restarts=0)(_RemoteEnv)
        self.actors = [self._actor.remote(s, config) for s in self.scenarios]
        self.num_envs = len(self.scenarios)
        self.single_observation_space = observation_space(config.env.scene, config.cav_slots)
        self.single_action_space = action_space(config.cav_slots, config.chunk_steps)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.metadata = {"autoreset_mode": gymnasium.vector.AutoresetMode.NEXT_STEP}
        self._needs_reset = np.zeros(self.num_envs, bool)
        self.restarts = 0

    def _batch(self, observations: list[dict]) -> Any:
        out = create_empty_array(self.single_observation_space, self.num_envs)
        return concatenate(self.single_observation_space, observations, out)

    def _replace(self, i: int) -> None:
        with contextlib.suppress(Exception):
            self._ray.kill(self.actors[i])
        self.actors[i] = self._actor.remote(self.scenarios[i], self.config)
        self.restarts += 1

    def reset(self, *, seed: int | list[int] | None = None, options: dict | None = None) -> tuple[Any, dict]:
        seeds = seed if isinstance(seed, list) else [None if seed is None else seed + i for i in range(self.num_envs)]
        results = []
        for i in range(self.num_envs):
            try:
                results.append(self._ray.get(self.actors[i].reset.remote(seeds[i], options)))
            except self._ray.exceptions.RayActorError:
                self._replace(i)
                results.append(self._ray.get(self.actors[i].reset.remote(seeds[i], options)))
        self._needs_reset[:] = False
        infos: dict = {}
        for i, (_, info) in enumerate(results):
            infos = self._add_info(infos, info, i)
        return self._batch([obs for obs, _ in results]), infos

    def step(self, actions: np.ndarray) -> tuple[Any, np.ndarray, np.ndarray, np.ndarray, dict]:
        calls = [a.reset.remote(None, None) if self._needs_reset[i] else a.step.remote(actions[i])
                 for i, a in enumerate(self.actors)]
        observations, rewards = [], np.zeros(self.num_envs)
        terminated, truncated = np.zeros(self.num_envs, bool), np.zeros(self.num_envs, bool)
        infos: dict = {}
        for i, call in enumerate(calls):
            try:
                result = self._ray.get(call)
            except self._ray.exceptions.RayActorError:
                self._replace(i)
                obs, info = self._ray.get(self.actors[i].reset.remote(None, None))
                observations.append(obs)
                truncated[i] = True
                infos = self._add_info(infos, {**info, "worker_restarted": True}, i)
                continue
            if self._needs_reset[i]:
                obs, info = result
            else:
                obs, rewards[i], terminated[i], truncated[i], info = result
            observations.append(obs)
            infos = self._add_info(infos, info, i)
        self._needs_reset = terminated | truncated
        return self._batch(observations), rewards, terminated, truncated, infos

    def close_extras(self, **kwargs: Any) -> None:
        for actor in self.actors:
            with contextlib.suppress(Exception):
                self._ray.get(actor.close.remote())
                self._ray.kill(actor)


class _RemoteEnv:
    """What a Ray actor holds: one env and its calls (plain arguments and results, picklable)."""

    def __init__(self, scenario: str, config: GymConfig) -> None:
        self.env = ScorpGymEnv(scenario, config)

    def reset(self, seed: int | None, options: dict | None) -> tuple[dict, dict]:
        return self.env.reset(seed=seed, options=options)

    def step(self, action: np.ndarray) -> tuple[dict, float, bool, bool, dict]:
        return self.env.step(action)

    def close(self) -> None:
        self.env.close()
