"""Bundle datasets and generated demonstrations: the planner sees the same features, frames and masks
in training and in closed loop, and generated bundles replay in the co-simulation."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import torch

from scorp_sumo.bundle import load_bundle
from scorp_sumo.planner import get_preset
from scorp_sumo.scene import build_context
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig
from scorp_sumo.train.data import BatchedBundles, BundleDataset, controlled_order, in_sumo, max_controlled, track_keys
from scorp_sumo.train.generate import GenerateConfig, complete_routes, generate

ROOT = Path(__file__).resolve().parents[1]
SMALL = get_preset("small")


def _order(pose: torch.Tensor, kind: torch.Tensor) -> np.ndarray:
    """A canonical order of map or light tokens (B=1): by type, then scene-frame position rounded to 0.1 m.

    The nearest-first selection keeps equally distant tokens (the synthetic networks are symmetric) in an
    order that a millimetre of difference in the scene frame can swap.
    """
    p = np.round(pose[0, :, :2].numpy(), 1)
    return np.lexsort((p[:, 1], p[:, 0], kind[0].numpy()))


def _close(a: torch.Tensor, b: torch.Tensor, atol: float) -> bool:
    """Poses (..., 3) equal to ``atol`` (m, and rad for the heading, compared across ±π)."""
    dh = torch.remainder(a[..., 2] - b[..., 2] + torch.pi, 2 * torch.pi) - torch.pi
    return bool(torch.allclose(a[..., :2], b[..., :2], atol=atol) and dh.abs().max() < atol)


@pytest.fixture(scope="module")
def generated(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    out = tmp_path_factory.mktemp("generated")
    config = GenerateConfig(windows=2, windows_per_run=1, warmup_s=30.0, scales=(1.0,))
    names = generate([ROOT / "networks/sumo/intersection/intersection.sumocfg",
                      ROOT / "networks/sumo/arterial/arterial.sumocfg"], out, config, progress=False)
    assert len(names) == 2
    return [out / n for n in names]


def _live(folder: Path, dataset: BundleDataset, index: int, atol: float) -> np.ndarray:
    """Build the closed-loop context of scene ``index`` from the co-simulation and compare it with the offline
    one to ``atol`` metres (radians); returns the mask (len(chosen),) of chosen agents SUMO has not inserted yet."""
    offline, chosen = dataset.scene(index)
    bundle = dataset.bundles[dataset.samples[index][0]]
    keys = track_keys(bundle)[chosen]
    controlled = offline.agent_controlled[0, : len(chosen)].numpy()
    cavs = ",".join(keys[controlled])
    with CoSim(ScenarioSource.from_bundle(folder), SimConfig(cavs=cavs, max_cavs=SMALL.num_agents,
                                                                   polyline_points=SMALL.num_points)) as sim:
        snap = sim.reset()
        assert snap.time == pytest.approx(bundle.begin_time)
        assert list(sim.cav_ids) == list(keys[controlled])
        rows = {vid: r for r, vid in enumerate(snap.ids)}
        # Agents SUMO has not inserted yet (inside a junction at the current step) are in the log only.
        later = ~in_sumo(bundle, bundle.current_time_index)[chosen] & (bundle.tracks.disposition[chosen] == 0)
        assert all(k in rows for k in keys[~later])
        assert not controlled[later].any()
        live_chosen = np.array([rows[k] for k in keys[~later]])
        roadmap = sim.roadmap
        live, _ = build_context(snap.agents, roadmap, roadmap.tl_states(snap.tls_states), dataset.config,
                                chosen=live_chosen)
    both = np.flatnonzero(~later)
    n = len(both)
    assert _close(live.frame, offline.frame, atol)
    pose_off, pose_live = offline.agent_pose[0, both], live.agent_pose[0, :n]
    assert _close(pose_live, pose_off, 2 * atol)
    assert torch.allclose(live.agent_size[0, :n], offline.agent_size[0, both], atol=1e-2)
    for name in ("agent_type", "agent_valid", "agent_controlled"):
        assert torch.equal(getattr(live, name)[0, :n], getattr(offline, name)[0, both]), name
    assert int(live.agent_valid.sum()) == n
    mo, ml = _order(offline.map_pose, offline.map_type), _order(live.map_pose, live.map_type)
    assert torch.equal(live.map_type[0, ml], offline.map_type[0, mo])
    assert torch.equal(live.map_valid[0, ml], offline.map_valid[0, mo])
    assert torch.allclose(live.map_points[0, ml], offline.map_points[0, mo], atol=1e-6)  # own frames
    assert _close(live.map_pose[0, ml], offline.map_pose[0, mo], 4 * atol)  # scene frame
    lo, ll = _order(offline.tl_pose, offline.tl_state), _order(live.tl_pose, live.tl_state)
    assert torch.equal(live.tl_state[0, ll], offline.tl_state[0, lo])
    assert torch.equal(live.tl_valid[0, ll], offline.tl_valid[0, lo])
    assert _close(live.tl_pose[0, ll], offline.tl_pose[0, lo], 4 * atol)
    return later


def test_training_and_closed_loop_see_the_same_scene(four_way_bundle: Path) -> None:
    dataset = BundleDataset([four_way_bundle], SMALL)
    assert len(dataset) == 1
    ctx = dataset[0]
    assert ctx.target_pose.shape == (1, SMALL.num_agents, SMALL.plan_steps, 3)
    assert bool(ctx.agent_controlled[0, 0]) and bool(ctx.tl_valid.any())
    # `scorp convert` writes departure positions and vehicle lengths with 2 decimals: SUMO places the
    # converted vehicles to within a few millimetres of the log.
    later = _live(four_way_bundle, dataset, 0, atol=1e-2)
    # The converted four-way scenario has one vehicle inside the junction at the current step.
    assert later.sum() <= 1


def test_generated_bundles_load_and_replay_exactly(generated: list[Path]) -> None:
    dataset = BundleDataset(generated, SMALL, steps_every=20)
    for folder in generated:
        bundle = load_bundle(folder)
        t = bundle.tracks
        assert bundle.num_steps == 91 and bundle.current_time_index == 10
        assert t.is_sdc.sum() == 1 and t.valid[t.is_sdc].all() and t.to_predict.sum() >= 2
        assert bundle.signals.tls_states.shape == (91, len(bundle.signals.tls_ids)) and bundle.signals.tls_ids
        assert (t.sumo_id != "").all()
        ids = {json.loads((folder / name).read_text())["scenario_id"] for name in ("bundle.json", "report.json")}
        assert ids == {folder.name}  # not the temporary name the bundle was written under
    # Several steps per bundle (10, 30, 50 with 40 planned steps in a 91-step log), then closed loop at k = 10.
    assert [k for _, k in dataset.samples] == [10, 30, 50, 10, 30, 50]
    later = _live(generated[0], dataset, 0, atol=1e-3)
    assert not later.any()  # the saved state puts every vehicle where it was, junctions included
    bundle = dataset.bundles[0]
    with CoSim(ScenarioSource.from_bundle(generated[0]), SimConfig(cav_selection="sdc")) as sim:
        sim.reset()
        ids = {str(s): i for i, s in enumerate(bundle.tracks.sumo_id)}
        sdc = ids[sim.cav_ids[0]]
        t = bundle.tracks
        errors = []
        for _ in range(20):  # the SDC follows its recorded path, and everyone else follows the recording
            k = sim.step_index + 1
            sim.step(np.array([[t.x[sdc, k], t.y[sdc, k], t.heading[sdc, k], 0.0]]))
            snap = sim.snapshot()
            recorded = dict(zip(bundle.signals.tls_ids, bundle.signals.tls_states[k], strict=True))
            assert snap.tls_states == recorded  # the bundle's signal program replays the recorded lights
            for r in range(snap.num_cavs, len(snap.ids)):
                i = ids[snap.ids[r]]
                assert t.valid[i, k]
                errors.append(np.hypot(snap.agents.x[r] - t.x[i, k], snap.agents.y[r] - t.y[i, k]))
        # Exact but for the followers of the CAV, which react to its moveToXY-implied speed.
        assert np.median(errors) < 1e-3 and max(errors) < 2.0


def _route_gaps(state: str) -> set[str]:
    """Routes the vehicles of a saved state refer to that it does not define."""
    root = ET.fromstring(state)
    return {v.get("route") for v in root.iter("vehicle")} - {r.get("id") for r in root.iter("route")}


def test_scaled_copies_keep_their_routes_in_the_saved_state(tmp_path: Path) -> None:
    # With --scale 2 every trip gets a copy ("v3.1") that shares its route ("!v3"); the light and the turn
    # hold the copy back, so at a window's save its original has often arrived, and SUMO 1.28 then saves no
    # such route (4 of these 8 windows before complete_routes).
    trips = "".join(f'<trip id="v{i}" depart="{4 * i}" from="W_J1" to="J1_S1"/>' for i in range(60))
    (tmp_path / "scaled.rou.xml").write_text(f"<routes>{trips}</routes>")
    (tmp_path / "scaled.sumocfg").write_text(
        f'<configuration><input><net-file value="{ROOT / "networks/sumo/arterial/arterial.net.xml"}"/>'
        '<route-files value="scaled.rou.xml"/></input></configuration>')
    config = GenerateConfig(windows=8, windows_per_run=8, warmup_s=30.0, stride_s=1.7, scales=(2.0,))
    names = generate([tmp_path / "scaled.sumocfg"], tmp_path / "out", config, progress=False)
    assert len(names) == 8
    for name in names:
        folder = tmp_path / "out" / name
        assert not _route_gaps((folder / "state.xml").read_text()), name
        with CoSim(ScenarioSource.from_bundle(folder), SimConfig(cav_selection="sdc")) as sim:
            assert sim.reset().ids  # SUMO loads the state


def test_complete_routes_adds_the_missing_definitions_and_names_the_unknown(tmp_path: Path) -> None:
    state = tmp_path / "state.xml"
    state.write_text('<snapshot>\n    <route id="!a" state="0" edges="e1 e2"/>\n'
                     '    <vehicle id="a" route="!a" pos="0"/>\n    <vehicle id="a.1" route="!b" pos="0"/>\n'
                     '    <flowState id="f"/>\n</snapshot>')
    text = complete_routes(state, {"!b": ("e3", "e4"), "!c": ("e5",)})
    root = ET.fromstring(text)
    assert {r.get("id"): r.get("edges") for r in root.iter("route")} == {"!a": "e1 e2", "!b": "e3 e4"}
    assert not _route_gaps(text) and "flowState" not in text
    with pytest.raises(ValueError, match=r"state\.xml: .*\['!b'\]"):
        complete_routes(state, {})


def test_batches_are_deterministic_and_train_ready(generated: list[Path]) -> None:
    scenes = BundleDataset(generated, SMALL, steps_every=20)
    batches = BatchedBundles(scenes, batch_size=4, seed=3, length=5)
    a, b = batches[2], BatchedBundles(scenes, batch_size=4, seed=3, length=5)[2]
    assert a.agent_valid.shape == (4, SMALL.num_agents)
    assert all(torch.equal(getattr(a, f), getattr(b, f)) for f in ("agent_pose", "map_points", "target_pose"))
    assert a.target_valid[a.agent_controlled].any()


def test_controlled_rows_are_a_random_subset_as_in_closed_loop(generated: list[Path]) -> None:
    limit = max_controlled(SMALL.num_agents)
    counts = []
    for seed in range(6):
        scenes = BundleDataset(generated, SMALL, steps_every=20, seed=seed)
        for i in range(len(scenes)):
            ctx, chosen = scenes.scene(i)
            b, k = scenes.samples[i]
            candidates = controlled_order(scenes.bundles[b], k, SMALL.num_agents)
            ctrl = ctx.agent_controlled[0, : len(chosen)].numpy()
            assert set(chosen[ctrl]) <= set(candidates) and 1 <= ctrl.sum() <= limit
            assert not ctx.agent_controlled[0, len(chosen):].any()
            counts.append(int(ctrl.sum()))
    assert len(set(counts)) >= 3  # the subset size varies
    assert min(counts) == 1 and max(counts) == limit
    first = BundleDataset(generated, SMALL, steps_every=20, controlled="first")
    ctx, chosen = first.scene(0)
    b, k = first.samples[0]
    assert set(chosen[:limit]) == set(controlled_order(first.bundles[b], k, SMALL.num_agents)[:limit])
    assert int(ctx.agent_controlled.sum()) == limit


def test_generated_roles_are_of_the_default_cav_classes(tmp_path: Path) -> None:
    """random_mixed's demand is 30 % trucks and motorcycles: a window whose SDC were a truck would have no CAV
    to control under the default --cav-classes (evaluation refused it: 'no vehicle to control')."""
    scenario = ROOT / "networks/sumo/random_mixed/random_mixed.sumocfg"
    classes = {}
    for role_classes in ("all", SimConfig.cav_classes):
        config = GenerateConfig(windows=4, windows_per_run=4, warmup_s=30.0, scales=(1.0,), role_classes=role_classes)
        out = tmp_path / role_classes
        names = generate([scenario], out, config, progress=False)
        assert len(names) == 4
        classes[role_classes] = []
        for name in names:  # every role, whatever its class, as a CAV: which classes the roles have
            with CoSim(ScenarioSource.open(out / name), SimConfig(cav_classes="all")) as sim:
                sim.reset()
                assert len(sim.cav_ids) == config.num_predict + 1
                classes[role_classes] += sim.cav_classes
    assert set(classes["all"]) > {"passenger"}  # the case is there: roles of other classes
    assert set(classes[SimConfig.cav_classes]) == {"passenger"}
    with pytest.raises(ValueError, match="no SUMO vehicle class"):
        GenerateConfig(role_classes="hovercraft")
