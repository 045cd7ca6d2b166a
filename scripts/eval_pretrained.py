"""Score the pre-trained `small` planner on held-out networks and on the real WOMD record, beside its baselines.

    python scripts/eval_pretrained.py [--checkpoint networks/checkpoints/small.pt] [--work runs/make_checkpoint]

The split is the one scripts/make_checkpoint.py wrote (WORK/split.json): held-out windows come from
networks that no training window saw, and the real WOMD record (../shared/womd/, converted here with
`scorp convert`'s defaults) was never used in training. Open loop: ADE over the plan horizon (T_p
steps, every valid step) of the controlled agents (the first N_a/2 vehicles a closed loop could hand
to the planner, at every 5th log step) for the planner (mean over --samples plans), constant velocity
and the nearest-neighbour lookup over the training windows (`scorp_sumo.planner.baselines`), with the
planner's ratio to each. Closed loop: the planner drives the CAVs (roles: SDC and tracks_to_predict)
in the co-simulation for 8 s episodes on held-out windows spread over the held-out networks, replanning
every second and executing the first T_a = 10 steps of each plan; beside it constant velocity and the
log (the recorded poses) drive them; CR, OR, AS, ADE as mean ± std over episodes. Figures go to WORK/eval.json.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from converters.convert import Configs, convert_all
from converters.files import write_json
from scorp_sumo.evaluate import DRIVERS, closed_loop_episode
from scorp_sumo.metrics import aggregate, format_aggregate
from scorp_sumo.planner import Planner
from scorp_sumo.planner.baselines import NearestNeighbour, constant_velocity
from scorp_sumo.sim.background import BACKGROUNDS
from scorp_sumo.sim.cosim import SimConfig
from scorp_sumo.train.data import BundleDataset

ROOT = Path(__file__).resolve().parents[1]
REAL = ROOT.parent / "shared/womd/motion_data_one_scenario.tfrecord"


def open_loop(planner: Planner, data: BundleDataset, nearest: NearestNeighbour, samples: int) -> dict[str, float]:
    """ADE (m) over the plan horizon of the controlled agents' valid steps: planner, cv, nn, and counts."""
    t, dt = planner.config.plan_steps, planner.config.dt
    errors: dict[str, list[torch.Tensor]] = {"planner": [], "cv": [], "nn": []}
    for i in range(len(data)):
        ctx = data[i]
        mask = ctx.target_valid[:, :, :t] & (ctx.agent_valid & ctx.agent_controlled)[..., None]  # (1, A, T)
        target = ctx.target_pose[:, :, :t, :2]  # (1, A, T, 2)
        plans = [planner.plan(ctx, generator=torch.Generator().manual_seed(1000 * i + s)).states[:, 0, ..., :2]
                 for s in range(samples)]
        errors["planner"].append(torch.stack([(p - target).norm(dim=-1)[mask] for p in plans]).mean(0))
        errors["cv"].append((constant_velocity(ctx, t, dt) - target).norm(dim=-1)[mask])
        errors["nn"].append((nearest.predict(ctx) - target).norm(dim=-1)[mask])
    ade = {k: torch.cat(v).mean().item() for k, v in errors.items()}
    ade["points"] = int(sum(e.numel() for e in errors["cv"]))
    ade["scenes"] = len(data)
    return ade


def report(name: str, ade: dict[str, float]) -> str:
    return (f"open loop, {name} ({ade['scenes']} scenes, {ade['points']} agent-steps): ADE planner "
            f"{ade['planner']:.3f} m, constant velocity {ade['cv']:.3f} m, nearest neighbour {ade['nn']:.3f} m; "
            f"planner/cv {ade['planner'] / ade['cv']:.3f}, planner/nn {ade['planner'] / ade['nn']:.3f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--checkpoint", type=Path, default=ROOT / "networks/checkpoints/small.pt")
    parser.add_argument("--work", type=Path, default=ROOT / "runs/make_checkpoint",
                        help="what scripts/make_checkpoint.py wrote (split.json, train/, held_out/)")
    parser.add_argument("--samples", type=int, default=4, help="plans averaged per scene for the open-loop ADE")
    parser.add_argument("--episodes", type=int, default=12, help="closed-loop episodes (held-out bundles)")
    parser.add_argument("--background", choices=BACKGROUNDS, default=SimConfig.background,
                        help="what the bundles' routed vehicles do (SimConfig.background)")
    args = parser.parse_args()
    torch.set_num_threads(2)
    split_file = args.work / "split.json"
    if not split_file.is_file():
        raise SystemExit(f"{split_file}: no split (run scripts/make_checkpoint.py first)")
    split = json.loads(split_file.read_text())
    planner = Planner.from_checkpoint(args.checkpoint)
    cfg = planner.config
    train_data = BundleDataset([args.work / "train" / n for n in split["train_bundles"]], cfg, steps_every=10)
    nearest = NearestNeighbour([train_data[i] for i in range(len(train_data))], cfg.plan_steps)
    print(f"split {split_file}: {len(split['train'])} training networks, {len(split['held_out'])} held-out networks "
          f"(disjoint by network digest); nearest-neighbour table of {len(nearest)} training states")
    held = [args.work / "held_out" / n for n in split["held_out_bundles"]]
    results = {"split": str(split_file), "checkpoint": str(args.checkpoint)}
    sets = {"held-out networks": held}
    if REAL.is_file():
        womd = args.work / "womd_eval"
        (outcome,) = convert_all([REAL], womd, Configs())
        if outcome.status not in ("converted", "skipped"):
            raise SystemExit(f"{REAL}: {outcome.message}")
        sets["real WOMD record"] = [womd / outcome.folder]
    else:
        print(f"{REAL}: not found; the real-record row is left out")
    for name, folders in sets.items():
        ade = open_loop(planner, BundleDataset(folders, cfg, steps_every=5, controlled="first"), nearest, args.samples)
        results[name] = ade
        print(report(name, ade))
    chosen = held[:: max(1, len(held) // args.episodes)][: args.episodes]  # spread over the held-out networks
    results["closed loop"] = {}
    for driver in DRIVERS:
        rows = [closed_loop_episode(planner, f, i, args.background, driver) for i, f in enumerate(chosen)]
        agg = aggregate(rows)
        results["closed loop"][driver] = {k: list(agg[k]) for k in ("CR", "OR", "AS", "ADE")}
        networks = len({f.name.split("-")[0] for f in chosen})
        print(f"closed loop, {driver}: {len(rows)} held-out episodes of 8 s on {networks} networks, replanning at "
              f"1 Hz: {format_aggregate({k: agg[k] for k in ('CR', 'OR', 'AS', 'ADE')})}")
    tmp = args.work / "eval.json.tmp"
    write_json(tmp, results)
    tmp.replace(args.work / "eval.json")


if __name__ == "__main__":
    main()
