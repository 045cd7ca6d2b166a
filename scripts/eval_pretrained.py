"""Score the pre-trained `small` planner on held-out generated scenes (written by scripts/make_checkpoint.py).

    python scripts/eval_pretrained.py [--checkpoint networks/checkpoints/small.pt] [--bundles DIR]

Open loop: ADE over the plan horizon (T_p steps) of the controlled agents against the recording,
for the planner (mean over --samples plans of G=1 each) and for constant velocity, and their ratio.
Closed loop: the planner drives the CAVs (roles: SDC and tracks_to_predict) in the co-simulation for
8 s episodes, replanning every second and executing the first T_a = 10 steps of each plan; CR, OR, AS
(scorp_sumo.metrics.episode_metrics) as mean ± std over episodes.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from converters.geometry.drivable import drivable_area
from scorp_sumo.dynamics import from_frame
from scorp_sumo.metrics import OffroadMap, aggregate, episode_metrics, format_aggregate
from scorp_sumo.planner import Planner
from scorp_sumo.scene import build_context
from scorp_sumo.sim.background import BACKGROUNDS
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig
from scorp_sumo.sim.env import stack_snapshots
from scorp_sumo.train.data import BundleDataset, bundle_folders, scene_config

ROOT = Path(__file__).resolve().parents[1]


def open_loop(planner: Planner, folders: list[Path], samples: int) -> tuple[float, float]:
    """(planner ADE, constant-velocity ADE) in metres over the plan horizon, controlled agents, valid steps."""
    data = BundleDataset(folders, planner.config, steps_every=10)
    t = planner.config.plan_steps
    steps = torch.arange(1, t + 1) * planner.config.dt  # (T,)
    err_p, err_cv = [], []
    for i in range(len(data)):
        ctx = data[i]
        mask = ctx.target_valid[:, :, :t] & (ctx.agent_valid & ctx.agent_controlled)[..., None]  # (1, A, T)
        target = ctx.target_pose[:, :, :t, :2]
        plans = [planner.plan(ctx, generator=torch.Generator().manual_seed(1000 * i + s)).states[:, 0, ..., :2]
                 for s in range(samples)]
        err_p.append(torch.stack([(p - target).norm(dim=-1)[mask] for p in plans]).mean(0))
        pose, v = ctx.agent_pose, ctx.agent_speed
        cv = pose[..., None, :2] + (v[..., None] * steps)[..., None] * torch.stack(
            [torch.cos(pose[..., 2]), torch.sin(pose[..., 2])], -1)[..., None, :]  # (1, A, T, 2)
        err_cv.append((cv - target).norm(dim=-1)[mask])
    return torch.cat(err_p).mean().item(), torch.cat(err_cv).mean().item()


def episode(planner: Planner, folder: Path, seed: int, background: str) -> dict[str, float]:
    """One closed-loop episode; the metrics of scorp_sumo.metrics.episode_metrics."""
    cfg = planner.config
    config = SimConfig(cav_selection="roles", max_cavs=cfg.num_agents, episode_seconds=8.0,
                       polyline_points=cfg.num_points, background=background)
    scene = scene_config(cfg)
    with CoSim(ScenarioSource.from_bundle(folder), config) as sim:
        snap = sim.reset()
        roadmap = sim.roadmap
        road = OffroadMap.build(drivable_area(sim.net))
        a = len(sim.cav_ids)
        snaps = [snap]
        generator = torch.Generator().manual_seed(seed)
        while len(snaps) <= config.episode_steps:
            ctx, chosen = build_context(snap.agents, roadmap, roadmap.tl_states(snap.tls_states), scene)
            out = planner.plan(ctx, generator=generator)
            states = out.states[0, 0, :, : cfg.exec_steps].double()  # (A_ctx, T_a, 4) scene frame
            world = from_frame(states[..., :3], ctx.frame[0])
            plan = np.zeros((a, cfg.exec_steps, 4))
            current = np.stack([snap.agents.x[:a], snap.agents.y[:a], snap.agents.heading[:a],
                                snap.agents.speed[:a]], -1)
            plan[:] = current[:, None]
            for row, idx in enumerate(chosen):
                if idx < a:  # a CAV row of the snapshot
                    plan[idx, :, :3], plan[idx, :, 3] = world[row].numpy(), states[row, :, 3].numpy()
            steps = min(cfg.exec_steps, config.episode_steps + 1 - len(snaps))
            snaps += sim.execute(plan[:, :steps])
            snap = snaps[-1]
    s = len(snaps)
    ctrl, speed, valid, bg, bg_valid, _ = stack_snapshots(snaps)
    ref, ref_valid = sim.reference
    ref_xy = np.concatenate([ctrl[:, :1, :2], ref[:, : s - 1, :2]], 1)
    ref_ok = np.concatenate([valid[:, :1], ref_valid[:, : s - 1]], 1)
    return episode_metrics(ctrl, speed, valid, bg, bg_valid, road, ref_xy, ref_ok).values


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--checkpoint", type=Path, default=ROOT / "networks/checkpoints/small.pt")
    parser.add_argument("--bundles", type=Path, default=ROOT / "runs/make_checkpoint/held_out")
    parser.add_argument("--samples", type=int, default=4, help="plans averaged per scene for the open-loop ADE")
    parser.add_argument("--episodes", type=int, default=12, help="closed-loop episodes (held-out bundles)")
    parser.add_argument("--background", choices=BACKGROUNDS, default=SimConfig.background,
                        help="what the bundles' routed vehicles do (SimConfig.background)")
    args = parser.parse_args()
    torch.set_num_threads(2)
    planner = Planner.from_checkpoint(args.checkpoint)
    folders = bundle_folders(args.bundles)
    if not folders:
        raise SystemExit(f"{args.bundles}: no bundles (run scripts/make_checkpoint.py first)")
    ade_p, ade_cv = open_loop(planner, folders, args.samples)
    print(f"open loop, {len(folders)} held-out windows, {planner.config.plan_steps} steps: ADE planner "
          f"{ade_p:.3f} m, constant velocity {ade_cv:.3f} m, ratio {ade_p / ade_cv:.3f}")
    rows = [episode(planner, f, i, args.background) for i, f in enumerate(folders[: args.episodes])]
    agg = aggregate(rows)
    print(f"closed loop, {len(rows)} episodes of 8 s, replanning at 1 Hz: "
          f"{format_aggregate({k: agg[k] for k in ('CR', 'OR', 'AS')})}")


if __name__ == "__main__":
    main()
