"""The scene context builder: fixed shapes, local frames, masks, nearest selection."""

from __future__ import annotations

import math

import libsumo
import numpy as np
import pytest
import torch

from scorp_sumo.roadmap import RoadMap
from scorp_sumo.scene import SceneConfig, build_context
from scorp_sumo.scene_arrays import MAP_TYPES, AgentArrays
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig
from scorp_sumo.sim.poses import from_sumo

from conftest import ROOT

INTERSECTION = ROOT / "networks" / "sumo" / "intersection"


@pytest.fixture(scope="module")
def roadmap() -> RoadMap:
    return RoadMap.from_net(INTERSECTION / "intersection.net.xml", width=20)


def agents(n: int, controlled: int, rng: np.random.Generator) -> AgentArrays:
    return AgentArrays(
        x=rng.uniform(-60, 60, n), y=rng.uniform(-60, 60, n), heading=rng.uniform(-math.pi, math.pi, n),
        speed=rng.uniform(0, 15, n), length=np.full(n, 4.5), width=np.full(n, 1.9), kind=np.zeros(n, np.int64),
        controlled=np.arange(n) < controlled, valid=np.ones(n, bool))


def test_context_shapes_frames_and_masks(roadmap: RoadMap) -> None:
    config = SceneConfig(num_agents=8, num_polylines=32, points_per_polyline=20, num_lights=4, horizon=10)
    a = agents(12, 3, np.random.default_rng(0))
    ctx, chosen = build_context(a, roadmap, np.full(len(roadmap.tl_link), 3), config)
    assert ctx.agent_pose.shape == (1, 8, 3) and ctx.map_points.shape == (1, 32, 20, 2)
    assert ctx.tl_pose.shape == (1, 4, 3)
    # The first controlled agent defines the scene frame: it sits at the origin, heading 0.
    np.testing.assert_allclose(ctx.agent_pose[0, 0].numpy(), [0.0, 0.0, 0.0], atol=1e-5)
    assert ctx.frame.dtype == torch.float64 and ctx.frame[0, 0].item() == pytest.approx(a.x[0])
    # Controlled first, then the nearest others; 8 rows all valid (12 agents available).
    assert chosen[:3].tolist() == [0, 1, 2] and ctx.agent_controlled[0].tolist() == [True] * 3 + [False] * 5
    d = np.hypot(a.x[chosen[3:], None] - a.x[:3], a.y[chosen[3:], None] - a.y[:3]).min(axis=1)
    assert np.all(np.diff(d) >= 0)
    # Every polyline starts at its own origin and runs along +x at first.
    pts = ctx.map_points[0]
    np.testing.assert_allclose(pts[:, 0].numpy(), 0.0, atol=1e-5)
    assert torch.all(pts[:, 1, 1].abs() < 1e-4) and torch.all(pts[:, 1, 0] > 0)
    assert ctx.map_valid[0].any(dim=1).all() and int(ctx.map_type.max()) < len(MAP_TYPES)
    assert ctx.tl_valid[0].all() and torch.all(ctx.tl_state[0] == 3)
    # Rotating and shifting the whole world leaves the context unchanged (frames are local).
    c, s = math.cos(0.7), math.sin(0.7)
    moved = AgentArrays(x=c * a.x - s * a.y + 500, y=s * a.x + c * a.y - 300, heading=a.heading + 0.7, speed=a.speed,
                        length=a.length, width=a.width, kind=a.kind, controlled=a.controlled, valid=a.valid)
    rm = RoadMap(np.stack([c * roadmap.points[..., 0] - s * roadmap.points[..., 1] + 500,
                           s * roadmap.points[..., 0] + c * roadmap.points[..., 1] - 300], -1), roadmap.valid,
                 roadmap.type, np.stack([c * roadmap.centre[:, 0] - s * roadmap.centre[:, 1] + 500,
                                         s * roadmap.centre[:, 0] + c * roadmap.centre[:, 1] - 300], -1),
                 roadmap.tl_ids, roadmap.tl_index, roadmap.tl_link,
                 np.stack([c * roadmap.tl_pose[:, 0] - s * roadmap.tl_pose[:, 1] + 500,
                           s * roadmap.tl_pose[:, 0] + c * roadmap.tl_pose[:, 1] - 300,
                           roadmap.tl_pose[:, 2] + 0.7], -1))
    ctx2, _ = build_context(moved, rm, np.full(len(roadmap.tl_link), 3), config)
    np.testing.assert_allclose(ctx2.agent_pose.numpy(), ctx.agent_pose.numpy(), atol=1e-3)
    np.testing.assert_allclose(ctx2.map_points.numpy(), ctx.map_points.numpy(), atol=1e-3)
    np.testing.assert_allclose(ctx2.map_pose[..., :2].numpy(), ctx.map_pose[..., :2].numpy(), atol=1e-3)


def test_a_scene_needs_a_controlled_agent(roadmap: RoadMap) -> None:
    with pytest.raises(ValueError, match="controlled agent"):
        build_context(agents(4, 0, np.random.default_rng(1)), roadmap, np.zeros(len(roadmap.tl_link), np.int64),
                      SceneConfig(points_per_polyline=20))


def test_plain_sumo_reference_is_sumos_own_continuation() -> None:
    config = SimConfig(cav_selection="all", max_cavs=40, start_time=30.0, episode_seconds=3.0)
    cfg = INTERSECTION / "intersection.sumocfg"
    with CoSim(ScenarioSource.from_sumocfg(cfg), config) as sim:
        start = sim.reset()
        ref, valid = sim.reference
        cavs = sim.cav_ids
        assert ref.shape == (len(cavs), 30, 3) and len(cavs) > 10 and valid[:, 0].all()
        # Computing the reference left the simulation at the start.
        assert sim.time == pytest.approx(30.0)
        np.testing.assert_allclose(sim.snapshot().boxes(), start.boxes(), atol=1e-5)
    # An independent plain SUMO run of the same scenario drives those vehicles the same way.
    libsumo.start(["sumo", "-c", str(cfg), "--no-warnings", "true", "--seed", str(config.seed)])
    try:
        while libsumo.simulation.getTime() < 30.0 - 1e-6:
            libsumo.simulationStep()
        plain = np.zeros_like(ref)
        for k in range(30):
            libsumo.simulationStep()
            for a, vid in enumerate(cavs):
                if vid in libsumo.vehicle.getIDList():
                    fx, fy = libsumo.vehicle.getPosition(vid)
                    plain[a, k] = (*from_sumo(fx, fy, libsumo.vehicle.getAngle(vid), 4.5)[:2], 0.0)
    finally:
        libsumo.close()
    np.testing.assert_allclose(plain[..., :2][valid], ref[..., :2][valid], atol=1e-3)
    assert np.hypot(*(ref[:, -1, :2] - ref[:, 0, :2]).T)[valid[:, -1]].max() > 1.0  # somebody drove
