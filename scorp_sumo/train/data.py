"""Imitation data from scenario bundles (converted WOMD scenarios or `scorp generate` recordings).

`BundleDataset` is a map-style, deterministic dataset of single scenes (SceneContext, B = 1) built
with `scorp_sumo.scene.build_context`, the builder the closed loop uses, so that the planner sees
the same features, frames and masks in training and in the co-simulation. `BatchedBundles` groups
them into the fixed batches `scorp_sumo.train.pretrain.train` indexes by step.

A sample is one bundle at one log step k: agents from the logged tracks at k, the map of the
bundle's SUMO network (`RoadMap.from_net`, one per distinct network file), the logged light states
at k, and the next plan_steps logged states as targets.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch

from converters.bundle_format import DISPOSITIONS, MANIFEST
from scorp_sumo.bundle import Bundle, load_bundle
from scorp_sumo.planner.presets import PlannerConfig
from scorp_sumo.roadmap import RoadMap
from scorp_sumo.scene import SceneConfig, SceneContext, build_context
from scorp_sumo.scene_arrays import AGENT_TYPES, AgentArrays
from scorp_sumo.sim.cosim import SimConfig

_WOMD_KIND = {1: 0, 2: 1, 3: 2}  # WOMD ObjectType → AGENT_TYPES index (others: "other")
_VEHICLE = 1
_ROUTED = DISPOSITIONS.index("routed")


def bundle_folders(root: str | Path) -> list[Path]:
    """Every bundle folder directly under ``root`` (sorted), or ``root`` itself if it is one."""
    root = Path(root)
    if (root / MANIFEST).is_file():
        return [root]
    return sorted(p.parent for p in root.glob(f"*/{MANIFEST}"))


def scene_config(planner: PlannerConfig) -> SceneConfig:
    """The scene sizes of a planner preset (N_a, N_m, M_w, N_t, T_p)."""
    return SceneConfig(planner.num_agents, planner.num_polylines, planner.num_points, planner.num_lights,
                       planner.plan_steps)


def track_keys(bundle: Bundle) -> np.ndarray:
    """(N,) the id each track has in a co-simulation snapshot: its SUMO id if routed, else 'log<track id>'."""
    t = bundle.tracks
    return np.array([str(s) if d == _ROUTED and s else f"log{int(i)}"
                     for s, d, i in zip(t.sumo_id, t.disposition, t.ids, strict=True)])


def in_sumo(bundle: Bundle, k: int) -> np.ndarray:
    """(N,) bool: routed tracks that SUMO has inserted by log step k (departure at or before k)."""
    depart = np.array([int(a.get("depart_step", 0)) for a in bundle.agents])
    return (bundle.tracks.disposition == _ROUTED) & (bundle.tracks.sumo_id != "") & (depart <= k)


def controlled_order(bundle: Bundle, k: int, limit: int) -> np.ndarray:
    """Up to ``limit`` track indices for the planner to imitate at step k, in row order.

    Vehicles valid at k that SUMO drives at k (routed and inserted: exactly the vehicles a closed
    loop can hand to the planner), the SDC first, then tracks_to_predict, objects_of_interest, and
    then the others by distance to the first.
    """
    t = bundle.tracks
    ok = np.flatnonzero((t.object_type == _VEHICLE) & t.valid[:, k] & in_sumo(bundle, k))
    return rank_vehicles(ok, t.is_sdc, t.to_predict, t.of_interest, t.x[:, k], t.y[:, k], limit)


def rank_vehicles(ok: np.ndarray, is_sdc: np.ndarray, to_predict: np.ndarray, of_interest: np.ndarray,
                  x: np.ndarray, y: np.ndarray, limit: int) -> np.ndarray:
    """Up to ``limit`` of the track indices ``ok``: the SDC first, then tracks_to_predict, objects_of_interest,
    and then the others, each rank by distance to the first. Roles (N,) bool, positions (N,) at the step."""
    if ok.size == 0:
        return ok
    rank = np.where(is_sdc[ok], 0, np.where(to_predict[ok], 1, np.where(of_interest[ok], 2, 3)))
    first = ok[np.argsort(rank, kind="stable")[0]]
    d = np.hypot(x[ok] - x[first], y[ok] - y[first])
    return ok[np.lexsort((d, rank))][:limit]


def max_controlled(num_agents: int) -> int:
    """At most half the agent slots are controlled, so that a scene always shows traffic around the CAVs."""
    return max(1, num_agents // 2)


def controlled_subset(candidates: np.ndarray, rng: np.random.Generator, limit: int) -> np.ndarray:
    """A random non-empty subset of ``candidates`` (kept in their order) of uniformly random size <= ``limit``.

    In closed loop only the CAV rows of a scene are controlled, a few of the vehicles around them;
    training marks a random subset controlled so that both values of the flag are learnt.
    """
    if candidates.size == 0:
        return candidates
    count = int(rng.integers(1, min(candidates.size, limit) + 1))
    return candidates[np.sort(rng.choice(candidates.size, count, replace=False))]


def agents_at(bundle: Bundle, k: int, controlled: np.ndarray,
              radius: float = SimConfig.area_radius_m) -> AgentArrays:
    """Every logged track at step k as AgentArrays (N,); ``controlled``: the track indices the planner drives.
    Tracks farther than ``radius`` from every controlled one are invalid: a co-simulation snapshot
    leaves them out (`SimConfig.area_radius_m`)."""
    t = bundle.tracks
    mask = np.zeros(len(t.ids), bool)
    mask[controlled] = True
    d2 = (t.x[:, k, None] - t.x[controlled, k]) ** 2 + (t.y[:, k, None] - t.y[controlled, k]) ** 2  # (N, C)
    near = (d2 <= radius**2).any(axis=1) if controlled.size else np.zeros(len(t.ids), bool)
    kind = np.array([_WOMD_KIND.get(int(o), len(AGENT_TYPES) - 1) for o in t.object_type], np.int64)
    return AgentArrays(
        x=t.x[:, k].astype(np.float64), y=t.y[:, k].astype(np.float64), heading=t.heading[:, k].astype(np.float64),
        speed=np.hypot(t.vx[:, k], t.vy[:, k]).astype(np.float64), length=t.length[:, k].astype(np.float64),
        width=t.width[:, k].astype(np.float64), kind=kind, controlled=mask, valid=t.valid[:, k] & near)


def future_at(bundle: Bundle, k: int, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """The log's (x, y, heading, speed) after each of the next ``steps`` steps: (N, steps, 4), valid (N, steps)."""
    t = bundle.tracks
    ks = np.arange(k + 1, k + 1 + steps)
    future = np.stack([t.x[:, ks], t.y[:, ks], t.heading[:, ks], np.hypot(t.vx[:, ks], t.vy[:, ks])], axis=-1)
    return future.astype(np.float64), t.valid[:, ks].copy()


def light_states(bundle: Bundle, roadmap: RoadMap, k: int) -> np.ndarray:
    """(K,) TL_STATES index per controlled link of ``roadmap`` from the logged SUMO states at step k."""
    sig = bundle.signals
    states = {tls: str(sig.tls_states[k, j]) for j, tls in enumerate(sig.tls_ids)} if sig.tls_states.size else {}
    return roadmap.tl_states(states)


class BundleDataset(torch.utils.data.Dataset):
    """Single scenes (B = 1, with targets) from scenario bundles; item i is always the same scene.

    paths: bundle folders. steps_every: 0 samples each bundle at its current step only; n > 0 also
    at every n-th step after it, as long as k + plan_steps stays inside the log. Bundles (or steps)
    without a vehicle to control are left out. controlled: "random" marks a random subset of the
    vehicles SUMO drives controlled in scene i (`controlled_subset`, seeded by (seed, i)); "first"
    the first `max_controlled` of them in `controlled_order` (evaluation). Built scenes are cached.
    """

    def __init__(self, paths: Sequence[str | Path], planner_config: PlannerConfig, steps_every: int = 0,
                 seed: int = 0, controlled: str = "random") -> None:
        if controlled not in ("random", "first"):
            raise ValueError(f"BundleDataset: controlled must be 'random' or 'first', got {controlled!r}")
        if steps_every < 0:
            raise ValueError(f"BundleDataset: steps_every must be >= 0, got {steps_every}")
        self.planner_config, self.seed, self.controlled = planner_config, seed, controlled
        self.config = scene_config(planner_config)
        self.bundles = [load_bundle(p) for p in paths]
        self._maps: dict[str, RoadMap] = {}
        self._bundle_map: list[str] = []
        for bundle in self.bundles:
            key = hashlib.sha1(bundle.net.read_bytes()).hexdigest()
            if key not in self._maps:
                self._maps[key] = RoadMap.from_net(bundle.net, width=self.config.points_per_polyline)
            self._bundle_map.append(key)
        horizon = planner_config.plan_steps
        self.samples: list[tuple[int, int]] = []  # (bundle, step k)
        for b, bundle in enumerate(self.bundles):
            last = bundle.num_steps - 1 - horizon
            k0 = bundle.current_time_index
            ks = [k0] if steps_every == 0 else list(range(k0, last + 1, steps_every))
            self.samples += [(b, k) for k in ks if k <= last and controlled_order(bundle, k, 1).size]
        self._cache: dict[int, tuple[SceneContext, np.ndarray]] = {}

    def __len__(self) -> int:
        return len(self.samples)

    def roadmap(self, bundle_index: int) -> RoadMap:
        return self._maps[self._bundle_map[bundle_index]]

    def scene(self, index: int) -> tuple[SceneContext, np.ndarray]:
        """Scene ``index`` and its chosen track indices (row a of the context is track chosen[a])."""
        if not 0 <= index < len(self.samples):
            raise IndexError(index)
        if index not in self._cache:
            b, k = self.samples[index]
            bundle, roadmap = self.bundles[b], self.roadmap(b)
            candidates = controlled_order(bundle, k, self.config.num_agents)
            limit = max_controlled(self.config.num_agents)
            controlled = (candidates[:limit] if self.controlled == "first" else
                          controlled_subset(candidates, np.random.default_rng([self.seed, index]), limit))
            future, future_valid = future_at(bundle, k, self.config.horizon)
            self._cache[index] = build_context(agents_at(bundle, k, controlled), roadmap,
                                               light_states(bundle, roadmap, k), self.config, future, future_valid)
        return self._cache[index]

    def __getitem__(self, index: int) -> SceneContext:
        return self.scene(index)[0]


def collate(samples: Sequence[SceneContext]) -> SceneContext:
    """Single scenes → one batch (B = len(samples))."""
    return SceneContext.cat(list(samples))


class BatchedBundles(torch.utils.data.Dataset):
    """``length`` batches of ``batch_size`` scenes drawn from a BundleDataset: each epoch over the scenes
    is a fresh permutation seeded by (seed, epoch), so item i is always the same batch (exact resume)."""

    def __init__(self, scenes: BundleDataset, batch_size: int, seed: int = 0, length: int = 10_000) -> None:
        if len(scenes) == 0:
            raise ValueError("BatchedBundles: the bundle dataset holds no scenes")
        self.scenes, self.batch_size, self.seed, self.length = scenes, batch_size, seed, length
        self._epoch: tuple[int, np.ndarray] = (-1, np.zeros(0, np.int64))  # the permutation last used

    def __len__(self) -> int:
        return self.length

    def _scene_index(self, position: int) -> int:
        epoch, offset = divmod(position, len(self.scenes))
        if self._epoch[0] != epoch:
            self._epoch = (epoch, np.random.default_rng([self.seed, epoch]).permutation(len(self.scenes)))
        return int(self._epoch[1][offset])

    def __getitem__(self, index: int) -> SceneContext:
        if not 0 <= index < self.length:
            raise IndexError(index)
        start = index * self.batch_size
        return collate([self.scenes[self._scene_index(p)] for p in range(start, start + self.batch_size)])


__all__ = ["BatchedBundles", "BundleDataset", "agents_at", "bundle_folders", "collate", "controlled_order",
           "controlled_subset", "future_at", "in_sumo", "light_states", "max_controlled", "rank_vehicles",
           "scene_config", "track_keys"]
