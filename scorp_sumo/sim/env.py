"""A Gymnasium-style environment over the co-simulation: always the same 5-tuple.

    env = ScorpEnv("runs/bundles/637f20cafde22ff8")
    obs, info = env.reset(seed=0)              # obs: SceneContext (B = 1)
    obs, reward, terminated, truncated, info = env.step(controls)   # controls (A_cav, T, 2)

Actions are CAV control chunks (acceleration m/s², yaw rate rad/s) for the CAVs in
``info["cav_ids"]`` order, executed through the planner's dynamics; T is usually T_a = 10 (one
replanning period). The reward is the paper's dense planning reward R_ENV
(`scorp_sumo.metrics.planning_reward`: collision, off-road and progress terms, weighted
8 / 1 / 4 by default) over the executed chunk, with the background as SUMO drove it;
``info["reward_terms"]`` has the per-CAV terms.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from converters.geometry.drivable import drivable_area
from converters.geometry.road_edges import RoadEdgeIndex
from scorp_sumo.metrics import AgentRoads, OffroadMap, Reward, RewardConfig, Routes, planning_reward
from scorp_sumo.scene import SceneConfig, SceneContext, build_context, select_agents
from scorp_sumo.sim.cosim import BranchResult, CoSim, ScenarioSource, SimConfig, Snapshot

T = TypeVar("T")


@dataclass(frozen=True)
class EnvConfig:
    sim: SimConfig = field(default_factory=SimConfig)
    scene: SceneConfig = field(default_factory=SceneConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)  # its horizon is set to each chunk's length

    def __post_init__(self) -> None:
        if self.sim.polyline_points != self.scene.points_per_polyline:
            raise ValueError(f"EnvConfig: sim.polyline_points ({self.sim.polyline_points}) must equal "
                             f"scene.points_per_polyline ({self.scene.points_per_polyline})")


class ScorpEnv:
    """One scenario, one process (libsumo): reset → step → ... until truncated (time) or terminated."""

    def __init__(self, scenario: str | Path | ScenarioSource | CoSim, config: EnvConfig = EnvConfig()) -> None:
        """``scenario``: a bundle folder or .sumocfg, an opened source, or a co-simulation built with
        ``config.sim`` already (a worker pool's, kept between episodes)."""
        self.config = config
        if isinstance(scenario, CoSim):
            if scenario.config != config.sim:
                raise ValueError("ScorpEnv: the co-simulation was built with another SimConfig than config.sim")
            self.sim = scenario
        else:
            source = scenario if isinstance(scenario, ScenarioSource) else ScenarioSource.open(scenario)
            self.sim = CoSim(source, config.sim)
        self._owns_sim = not isinstance(scenario, CoSim)
        self.road: AgentRoads | None = None  # at every reset: each CAV against its vehicle class's road
        self.routes: Routes | None = None
        self._start = 0.0
        self._last: Snapshot | None = None
        self._scene_memo: tuple[Snapshot, int | None, tuple[SceneContext, np.ndarray]] | None = None

    @property
    def snapshot(self) -> Snapshot | None:
        """The current state (after the last reset or step)."""
        return self._last

    def observe(self, snapshot: Snapshot) -> SceneContext:
        return self.scene(snapshot)[0]

    def scene(self, snapshot: Snapshot, first: int | None = None) -> tuple[SceneContext, np.ndarray]:
        """The planner's scene of ``snapshot`` and its chosen agents (row a is snapshot agent chosen[a]), in the
        frame of snapshot agent ``first`` when given (it becomes row 0), else of the first CAV.

        The last scene is kept: `step` observes the new snapshot, and the next decision (a rollout step, a
        wrapper's observation) asks for the same one again."""
        if self._scene_memo is not None and self._scene_memo[0] is snapshot and self._scene_memo[1] == first:
            return self._scene_memo[2]
        limit = self.config.scene.num_agents
        chosen = select_agents(snapshot.agents, limit)
        if first is not None:
            chosen = np.concatenate([[first], chosen[chosen != first]])[:limit]
        lights = self.sim.roadmap.tl_states(snapshot.tls_states)
        scene = build_context(snapshot.agents, self.sim.roadmap, lights, self.config.scene, chosen=chosen)
        self._scene_memo = (snapshot, first, scene)
        return scene

    def reset(self, seed: int | None = None, options: dict | None = None) -> tuple[SceneContext, dict]:
        del options  # no reset options yet; accepted for the Gymnasium signature
        snap = self.sim.reset(seed)
        self.routes = Routes.from_polylines([self.sim.route_polyline(v) for v in self.sim.cav_ids])
        self.road = road_map(self.sim)
        self._start, self._last = snap.time, snap
        return self.observe(snap), self._info(snap, [], {})

    def step(self, action: np.ndarray) -> tuple[SceneContext | None, float, bool, bool, dict]:
        controls = np.asarray(action, np.float64)
        if controls.ndim != 3 or controls.shape[0] != len(self.sim.cav_ids) or controls.shape[2] != 2:
            raise ValueError(f"action must be (num CAVs={len(self.sim.cav_ids)}, T, 2) controls, got {controls.shape}")
        return self.follow(self.sim.plan_from_controls(controls))

    def follow(self, states: np.ndarray) -> tuple[SceneContext | None, float, bool, bool, dict]:
        """`step` for planned CAV states (A_cav, T, 4) in SUMO coordinates instead of controls. The observation
        is None once every CAV has left (terminated)."""
        before = self._last
        snaps = self.sim.execute(states)
        after = snaps[-1]
        self._last = after
        reward = chunk_reward([before, *snaps], self.routes, self.road,
                              dataclasses.replace(self.config.reward, horizon=len(snaps)))
        terminated = not after.agents.valid[: after.num_cavs].any()  # every CAV has left the map
        truncated = after.time - self._start >= self.config.sim.episode_seconds - 1e-6
        terms = {k: v[0] for k, v in reward.terms.items()}
        obs = None if terminated else self.observe(after)  # no scene without a CAV
        return obs, float(reward.total[0]), terminated, truncated, self._info(after, snaps, terms)

    def _info(self, snap: Snapshot, snaps: list[Snapshot], terms: dict) -> dict:
        return {"time": snap.time, "cav_ids": self.sim.cav_ids, "snapshot": snap, "snapshots": snaps,
                "reward_terms": terms}

    def close(self) -> None:
        """Close SUMO; a simulation this env made is disposed of (its temporary log removed), one handed in
        stays its owner's."""
        if self._owns_sim:
            self.sim.dispose()
        else:
            self.sim.close()


# Per process: what an episode needs of a scenario's network beside the simulation, built once a network.
_NETWORK_CACHE: dict[tuple[str, str, str], Any] = {}
_MAX_CACHED = 64


def network_cached(sim: CoSim, what: str, build: Callable[[], T]) -> T:
    """``build()`` once per process for the scenario and network of ``sim`` and ``what``, then from memory."""
    key = (str(sim.source.path), str(sim.source.net), what)
    if key not in _NETWORK_CACHE:
        if len(_NETWORK_CACHE) >= _MAX_CACHED:  # a long evaluation over many networks: keep the memory bounded
            _NETWORK_CACHE.clear()
        _NETWORK_CACHE[key] = build()
    return _NETWORK_CACHE[key]


def road_map(sim: CoSim) -> AgentRoads:
    """Where each CAV of ``sim`` (after its reset) may drive, for the reward, the environment and the evaluation
    alike: `converters.geometry.drivable.drivable_area` for the CAV's own SUMO vehicle class (its lanes, the
    joins between them and the junctions, without holes), widened by the WOMD road edges where the scenario
    has them; each class's map is built once a network (up to ~0.3 s)."""
    classes = sorted(set(sim.cav_classes))
    return AgentRoads(tuple(network_cached(sim, f"road:{c}", lambda c=c: _class_road(sim, c)) for c in classes),
                      np.array([classes.index(c) for c in sim.cav_classes], np.int64))


def _class_road(sim: CoSim, vclass: str) -> OffroadMap:
    bundle = sim.source.bundle
    edges = bundle.map.polylines("road_edge") if bundle else []
    return OffroadMap.build(drivable_area(sim.net, (vclass,)),
                            road_edges=RoadEdgeIndex.from_polylines(edges) if edges else None)


def branch_reward(result: BranchResult, routes: Routes, road: AgentRoads | None, config: RewardConfig) -> Reward:
    """R_ENV of each branch candidate over its horizon, the background as SUMO drove it in that candidate."""
    g, a, t, _ = result.cav.shape
    boxes = np.concatenate([result.cav[..., :3], np.broadcast_to(result.cav_size[None, :, None], (g, a, t, 2))], -1)
    return planning_reward(boxes, result.cav[..., 3], result.cav_valid, result.others, result.others_valid, routes,
                           road, dataclasses.replace(config, horizon=t - 1))


def stack_snapshots(snaps: list[Snapshot]) -> tuple[np.ndarray, ...]:
    """Consecutive snapshots (same CAVs) → agent-major arrays with one row per agent over all of them:
    ctrl_boxes (A, S, 5), ctrl_speed (A, S), ctrl_valid (A, S), bg_boxes (B, S, 5), bg_valid (B, S), and the
    background ids (B,), as `scorp_sumo.metrics.episode_metrics` and `planning_reward` take them."""
    n, steps = snaps[0].num_cavs, len(snaps)
    column: dict[str, int] = {}
    for snap in snaps:
        for vid in snap.ids[n:]:
            column.setdefault(vid, len(column))
    ctrl_boxes, ctrl_speed, ctrl_valid = np.zeros((n, steps, 5)), np.zeros((n, steps)), np.zeros((n, steps), bool)
    bg_boxes, bg_valid = np.zeros((len(column), steps, 5)), np.zeros((len(column), steps), bool)
    for k, snap in enumerate(snaps):
        boxes = snap.boxes()
        ctrl_boxes[:, k], ctrl_speed[:, k], ctrl_valid[:, k] = boxes[:n], snap.agents.speed[:n], snap.agents.valid[:n]
        rows = [column[v] for v in snap.ids[n:]]
        bg_boxes[rows, k], bg_valid[rows, k] = boxes[n:], snap.agents.valid[n:]
    return ctrl_boxes, ctrl_speed, ctrl_valid, bg_boxes, bg_valid, tuple(column)


def chunk_reward(snaps: list[Snapshot], routes: Routes, road: AgentRoads | None, config: RewardConfig) -> Reward:
    """R_ENV of the CAVs over consecutive snapshots (the first one is the state before the chunk)."""
    ctrl_boxes, ctrl_speed, ctrl_valid, bg_boxes, bg_valid, _ = stack_snapshots(snaps)
    return planning_reward(ctrl_boxes[None], ctrl_speed[None], ctrl_valid[None], bg_boxes[None], bg_valid[None],
                           routes, road, config)
