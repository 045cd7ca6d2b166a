"""Post-train the shipped `small` checkpoint with VG-GRPO on its pre-training networks and compare it with
the pre-trained one in closed loop on held-out networks; the variance-gate ablation.

    python scripts/posttrain_experiment.py [--seeds 0 1 2] [--iterations 15] [--work runs/make_checkpoint]
    python scripts/posttrain_experiment.py --ablation [--ablation-iterations 5]

Training data (`scorp train --data`), --train-data:
- generated (the default): --train-windows windows (OUT/train_windows, `scorp generate` with seed 2000, two per
  SUMO run) on the netgenerate networks that scripts/make_checkpoint.py pre-trained on. They are episodes
  as the held-out ones are: a recorded window, the SDC and its 3 nearest vehicles as CAVs, background
  driven along the log.
- mined: of those generated windows, the ones where a CAV collided when the pre-trained planner drove each
  once (evaluation seed --mine-seed), listed in OUT/mined.txt: hard-example mining.
- bundled: the six `networks/sumo/*/*.sumocfg` scenarios (SUMO's random flows and routes, seeded per
  episode; the 4 vehicles nearest the network centre as CAVs).
Held-out: the windows that scripts/make_checkpoint.py generated on its held-out networks (netgenerate +
randomTrips, never seen in pre-training), --episodes of them; or, with --held-out-windows N, N windows
generated afresh on those networks (OUT/held_out_windows, `scorp generate` with --held-out-seed, scales
0.6/1/1.5, five per SUMO run), never used to choose a variant. The script checks by network digest that no
held-out network is a training one.
Every training run is a `scorp train` command line, printed before it runs (a finished run is reused).
Closed loop: the planner drives the CAVs for 8 s, one plan per second; for each seed s the pre-trained
and seed s's post-trained checkpoint drive the same --episodes held-out episodes with evaluation seed s
(with --eval-seeds E...: with each of those, the episodes of all pooled); CR / OR / AS / ADE are the
episode means of each, and the table gives mean ± std over the seeds (the same on --train-episodes
training episodes, as many by default, to see whether the objective moves the metrics). Beside it, the
paired difference post − pre on the same episodes: per seed its mean ± standard error over the episodes, and
over all seeds' episodes together (a 1-2 point CR difference on 60 episodes is within that error). The floors
beside them, on the same episodes and evaluation seeds: log (the CAVs replay the recording), sumo (SUMO's own
driver) and cv (constant velocity). Every episode's scores are kept in OUT/closed_loop.json (by checkpoint
digest or baseline, scenario names and seed): a rerun, or one that was interrupted, drives each only once. The
training runs use 480 pairs per update step at lr 5e-5 (--extra; the paper's 16 at 1e-5 hardly moves the
policy in a CPU budget, and 1e-4 moves it too far for some seeds), a contact costing the rest of the reward
horizon and per-CAV credit (the best of the variants in docs/posttrain-experiments.md).
--best-of G adds the pre-trained planner with each decision the best of G samples by SUMO-branch R_ENV
(what the rollouts execute: the target the update pulls the policy toward) on the held-out episodes.
The ablation runs --ablation-iterations iterations per gate (none, 0.00,0.06, 0.03,0.06, 0.03,0.09) from
seed 0 and reads each log: the fraction of the gate's units (groups, or CAV rows under --credit agent) dropped /
raw / normalised, the grad-norm maximum and median, and the collapse alarms. Figures go to OUT/experiment.json
(or OUT/ablation.json). OUT is the script's own (OUT/config.json): a folder holding anything else is refused.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import json
import shlex
import subprocess
import sys
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch

from converters.files import MARKER, OutputError, claim_folder, write_folder, write_json, write_text
from scorp_sumo.evaluate import closed_loop_config, closed_loop_episode, score_episode
from scorp_sumo.evaluate.run import file_digest
from scorp_sumo.metrics import aggregate, format_aggregate
from scorp_sumo.planner import Planner
from scorp_sumo.posttrain.rollout import rollout_step
from scorp_sumo.sim.env import EnvConfig, ScorpEnv
from scorp_sumo.train.data import scene_config
from scorp_sumo.train.generate import GenerateConfig, generate
from scorp_sumo.train.networks import network_split

ROOT = Path(__file__).resolve().parents[1]
BUNDLED = [ROOT / f"networks/sumo/{n}/{n}.sumocfg"
           for n in ("arterial", "intersection", "merge", "grid_actuated", "random_mixed", "spider_routes")]
GATES = ("none", "0.00,0.06", "0.03,0.06", "0.03,0.09")
METRICS = ("CR", "OR", "AS", "ADE")
BASELINES = ("log", "sumo", "cv")  # scored beside the planners on the same episodes
TOOL = "scripts/posttrain_experiment.py"  # the name in OUT/config.json


def training_data(args: argparse.Namespace, split: dict) -> tuple[list[Path], list[Path], list[Path]]:
    """For --train-data: (what `scorp train --data` gets, the training episodes' scenarios, their networks)."""
    if args.train_data == "bundled":
        return BUNDLED, BUNDLED, BUNDLED
    generated = (args.work / "networks").resolve()
    networks = [Path(r["sumocfg"]) for r in split["train"] if Path(r["sumocfg"]).resolve().is_relative_to(generated)]
    out = args.out / "train_windows"
    if not out.is_dir():  # written atomically: a folder there is complete
        config = GenerateConfig(windows=args.train_windows, windows_per_run=2, seed=2000, workers=2)
        write_folder(out, lambda tmp: generate(networks, tmp, config))
    windows = sorted(p for p in out.iterdir() if p.is_dir())
    if args.train_data == "generated":
        return [out], windows, networks
    rows = scored(args, args.init, windows, args.mine_seed)
    hard = [w.resolve() for w, r in zip(windows, rows, strict=True) if r["CR"] > 0]
    if not hard:
        sys.exit(f"{out}: the pre-trained planner collided in none of the {len(windows)} windows; nothing to mine")
    listed = args.out / "mined.txt"
    write_text(listed, f"# {len(hard)} of {len(windows)} windows where {args.init} collided, evaluation seed "
                       f"{args.mine_seed}\n" + "".join(f"{w}\n" for w in hard))
    print(f"mined: {len(hard)} of {len(windows)} training windows with a collision -> {listed}")
    return [listed], hard, networks


def train(out: Path, seed: int, iterations: int, init: Path, data: list[Path], extra: list[str]) -> Path:
    """Run (or reuse) one `scorp train` (6 episodes per iteration); returns its last.pt."""
    last = out / "last.pt"
    if last.is_file() and torch.load(last, weights_only=True)["iteration"] >= iterations:
        print(f"reusing {last} ({iterations} iterations)")
        return last
    cmd = ["scorp", "train", "--init", str(init), *(a for d in data for a in ("--data", str(d))),
           "--episodes", "6", "--iterations", str(iterations), "--seed", str(seed), "--out", str(out), *extra]
    print("$ " + shlex.join(cmd), flush=True)
    subprocess.run(cmd, check=True)
    return last


def log_rows(run: Path) -> list[dict[str, float | str]]:
    """RUN/log.csv's rows, the numbers as floats (alarm and gate_unit are words)."""
    with (run / "log.csv").open() as f:
        return [{k: v if k in ("alarm", "gate_unit") else float(v) for k, v in row.items()}
                for row in csv.DictReader(f)]


def scored(args: argparse.Namespace, checkpoint: Path, scenarios: list[Path], seed: int,
           candidates: int = 0, driver: str = "planner") -> list[dict[str, float]]:
    """`closed_loop` rows (`best_of` with ``candidates`` > 0; a baseline ``driver`` in the planner's place, the
    checkpoint giving the episodes' settings), kept in OUT/closed_loop.json under the checkpoint's digest (or the
    baseline's name), the scenarios' names and the seed, written after each: every (driver, episodes) is driven
    once."""
    cache_file = args.out / "closed_loop.json"
    try:
        cache = json.loads(cache_file.read_text()) if cache_file.is_file() else {}
    except ValueError as err:
        sys.exit(f"{cache_file}: not a score cache ({err}); remove it to score afresh")
    if not checkpoint.is_file():
        sys.exit(f"{checkpoint}: no such checkpoint")
    names = hashlib.sha256("\n".join(p.name for p in scenarios).encode()).hexdigest()[:16]
    key = f"{file_digest(checkpoint) if driver == 'planner' else driver}|{names}|{seed}|{candidates}"
    if key not in cache:
        tick = time.perf_counter()
        cache[key] = best_of(checkpoint, scenarios, seed, candidates) if candidates else \
            closed_loop(checkpoint, scenarios, seed, driver)
        args.out.mkdir(parents=True, exist_ok=True)
        write_json(cache_file, cache)
        print(f"  {checkpoint if driver == 'planner' else driver}{f', best of {candidates}' if candidates else ''}: "
              f"{len(scenarios)} episodes, evaluation seed {seed} ({time.perf_counter() - tick:.0f} s)", flush=True)
    return cache[key]


def closed_loop(checkpoint: Path, held: list[Path], seed: int, driver: str = "planner") -> list[dict[str, float]]:
    planner = Planner.from_checkpoint(checkpoint)
    return [closed_loop_episode(planner, folder, seed * 1000 + i, driver=driver) for i, folder in enumerate(held)]


def best_of(checkpoint: Path, held: list[Path], seed: int, candidates: int) -> list[dict[str, float]]:
    """The episodes of `closed_loop`, each decision the best of ``candidates`` samples by their SUMO-branch
    R_ENV (`rollout_step`, the paper's reward): what post-training's rollouts execute, the policy's target."""
    planner, rows = Planner.from_checkpoint(checkpoint), []
    env_config = EnvConfig(sim=closed_loop_config(planner), scene=scene_config(planner.config))
    for i, folder in enumerate(held):
        env = ScorpEnv(folder, env_config)
        try:
            env.reset(seed=seed * 1000 + i)
            generator, snaps, done = torch.Generator().manual_seed(seed * 1000 + i), [env.snapshot], False
            while not done:
                _, (_, _, terminated, truncated, info) = rollout_step(env, planner, generator, candidates,
                                                                      check=False)
                snaps, done = snaps + info["snapshots"], terminated or truncated
            rows.append(score_episode(env.sim, snaps).values)
        finally:
            env.close()
    return rows


def spread(scenarios: list[Path], n: int) -> list[Path]:
    """n of ``scenarios`` spread over the list (over its networks, as windows are listed by network), cycling
    where there are fewer."""
    return [scenarios[i * len(scenarios) // n] for i in range(n)] if len(scenarios) >= n else \
        [scenarios[i % len(scenarios)] for i in range(n)]


def experiment(args: argparse.Namespace, data: list[Path], trained_on: list[Path], held: list[Path]) -> dict:
    """Train every seed, then score pre- and post-trained in closed loop on held-out windows and, beside
    them, on training episodes (is the objective the metrics' one?)."""
    runs = {s: train(args.out / f"seed{s}", s, args.iterations, args.init, data, args.extra) for s in args.seeds}
    results: dict = {"train": [str(c) for c in trained_on], "held_out": [str(h) for h in held], "seeds": {}}
    print("mean group reward R_ENV per iteration (rows: seeds)")
    for s, last in runs.items():
        rewards = [r["reward_mean"] for r in log_rows(last.parent)]
        slope = float(np.polyfit(np.arange(len(rewards)), rewards, 1)[0]) if len(rewards) > 1 else float("nan")
        half = len(rewards) // 2
        print(f"  seed {s}: " + " ".join(f"{r:.3f}" for r in rewards)
              + f" | first half {np.mean(rewards[:half]):.3f}, second half {np.mean(rewards[half:]):.3f}, "
                f"slope {slope:+.4f} per iteration")
        results["seeds"][s] = {"reward_mean": rewards, "slope": slope}
    train_episodes = len(held) if args.train_episodes is None else args.train_episodes
    sets = [("held-out", held)] + ([("training", spread(trained_on, train_episodes))] if train_episodes else [])
    for where, scenarios in sets:
        per_seed: dict[str, list] = {"pre-trained": [], "post-trained": []}
        best = f"pre-trained, best of {args.best_of}"
        if args.best_of and where == "held-out":
            per_seed[best] = []
        for s, last in runs.items():
            eval_seeds = args.eval_seeds or [s]
            for name in per_seed:
                rows = [r for e in eval_seeds for r in
                        scored(args, last if name == "post-trained" else args.init, scenarios, e,
                               args.best_of if name == best else 0)]
                agg = aggregate(rows)
                per_seed[name].append({k: agg[k][0] for k in METRICS})
                results["seeds"][s][f"{name}, {where}"] = rows
                print(f"  seed {s}, {name}: {len(rows)} {where} episodes (evaluation seeds {eval_seeds}): "
                      f"{format_aggregate({k: agg[k] for k in METRICS})}", flush=True)
        print(f"closed loop on {len(scenarios)} {where} scenarios, mean ± std over seeds {args.seeds}:")
        for name, rows in per_seed.items():
            agg = aggregate(rows)
            results[f"{name}, {where}"] = {k: list(agg[k]) for k in METRICS}
            print(f"  {name}: {format_aggregate({k: agg[k] for k in METRICS})}")
        # The floors a planner is judged against, on the same episodes: the log, SUMO's driver, constant velocity.
        for driver in BASELINES:
            rows = [r for e in sorted({e for s in runs for e in (args.eval_seeds or [s])})
                    for r in scored(args, args.init, scenarios, e, driver=driver)]
            agg = aggregate(rows)
            results[f"{driver}, {where}"] = {k: list(agg[k]) for k in METRICS}
            print(f"  {driver} (episode means over {len(rows)} episodes): "
                  f"{format_aggregate({k: agg[k] for k in METRICS})}")
        pairs = {s: (results["seeds"][s][f"post-trained, {where}"], results["seeds"][s][f"pre-trained, {where}"])
                 for s in runs}
        results[f"post - pre, {where}"] = {str(s): paired_difference(*p) for s, p in pairs.items()}
        pooled = paired_difference([r for p in pairs.values() for r in p[0]], [r for p in pairs.values() for r in p[1]])
        results[f"post - pre, {where}"]["pooled"] = pooled
        print(f"  post − pre on the same {where} episodes, mean ± standard error:")
        for s, diff in results[f"post - pre, {where}"].items():
            print(f"    {'seed ' + s if s != 'pooled' else 'all seeds'}: {format_aggregate(diff)}")
    return results


def paired_difference(post: list[dict[str, float]], pre: list[dict[str, float]]) -> dict[str, tuple[float, float]]:
    """Per metric, the mean over episodes of post − pre (the same episodes in the same order) and its standard
    error; an episode where either value is NaN (ADE without a log) is left out."""
    out = {}
    for k in METRICS:
        d = np.array([a[k] - b[k] for a, b in zip(post, pre, strict=True)])
        d = d[~np.isnan(d)]
        out[k] = (float(d.mean()), float(d.std(ddof=1) / np.sqrt(d.size)) if d.size > 1 else 0.0) if d.size \
            else (float("nan"), float("nan"))
    return out


def fresh_held_out(args: argparse.Namespace, split: dict) -> list[Path]:
    """--held-out-windows windows generated on the held-out networks (reused when complete)."""
    out = args.out / "held_out_windows"
    config = GenerateConfig(windows=args.held_out_windows, windows_per_run=5, seed=args.held_out_seed, workers=2)
    stamp = out / "generate.json"
    if out.is_dir() and json.loads(stamp.read_text()) != json.loads(json.dumps(asdict(config))):
        sys.exit(f"{out}: generated with other settings ({stamp}); remove it or choose another --out")
    if not out.is_dir():  # written atomically: a folder there is complete

        def write(tmp: Path) -> None:
            generate([ROOT / r["sumocfg"] for r in split["held_out"]], tmp, config)
            write_json(tmp / "generate.json", asdict(config))

        write_folder(out, write)
    return sorted(p for p in out.iterdir() if p.is_dir())


def ablation(args: argparse.Namespace, data: list[Path]) -> dict:
    results = {}
    print(f"gate ablation, seed 0, {args.ablation_iterations} iterations each:")
    for gate in GATES:
        run = args.out / f"gate-{gate.replace(',', '-')}"
        train(run, 0, args.ablation_iterations, args.init, data, [*args.extra, "--gate", gate])
        rows = log_rows(run)
        units = sum(r["gate_dropped"] + r["gate_raw"] + r["gate_normalised"] for r in rows)
        unit = rows[0].get("gate_unit") or "group"  # CAV rows under --credit agent (the default --extra)
        frac = {k: sum(r[f"gate_{k}"] for r in rows) / units for k in ("dropped", "raw", "normalised")}
        norms = [r["grad_norm"] for r in rows]
        alarms = sum(1 for r in rows if r["alarm"])
        results[gate] = {**frac, "gate_unit": unit, "grad_norm_max": max(norms),
                         "grad_norm_median": float(np.median(norms)), "alarms": alarms,
                         "reward_mean": [r["reward_mean"] for r in rows]}
        print(f"  --gate {gate:10s}: dropped {100 * frac['dropped']:5.1f} %, raw {100 * frac['raw']:5.1f} %, "
              f"normalised {100 * frac['normalised']:5.1f} % of {units:.0f} {unit}s; grad norm max {max(norms):.3f}, "
              f"median {np.median(norms):.3f} (max/median {max(norms) / np.median(norms):.2f}); {alarms} alarms")
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--init", type=Path, default=ROOT / "networks/checkpoints/small.pt")
    parser.add_argument("--work", type=Path, default=ROOT / "runs/make_checkpoint",
                        help="what scripts/make_checkpoint.py wrote (split.json, held_out/)")
    parser.add_argument("--out", type=Path, default=ROOT / "runs/posttrain")
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--iterations", type=int, default=15)
    parser.add_argument("--episodes", type=int, default=12, help="held-out closed-loop episodes per seed")
    parser.add_argument("--held-out-windows", type=int, default=0, metavar="N",
                        help="score on N windows generated afresh on the held-out networks instead (--episodes "
                             "is then N; 0: make_checkpoint's held-out windows)")
    parser.add_argument("--held-out-seed", type=int, default=6000, help="generate seed of --held-out-windows")
    parser.add_argument("--train-episodes", type=int, default=None,
                        help="training closed-loop episodes per seed (default: as many as held-out; 0: none)")
    parser.add_argument("--eval-seeds", type=int, nargs="+", default=None, metavar="E",
                        help="drive every checkpoint with each of these evaluation seeds (default: seed s's "
                             "checkpoint and the pre-trained one with evaluation seed s)")
    parser.add_argument("--train-data", choices=("generated", "mined", "bundled"), default="generated",
                        help="what post-training runs on (see above)")
    parser.add_argument("--train-windows", type=int, default=48, help="generated training windows")
    parser.add_argument("--mine-seed", type=int, default=0, help="evaluation seed of --train-data mined")
    parser.add_argument("--best-of", type=int, default=0, metavar="G",
                        help="also drive the held-out episodes with the pre-trained planner's best of G samples "
                             "by SUMO-branch R_ENV, what the rollouts execute (0: not)")
    parser.add_argument("--ablation", action="store_true", help="run the gate ablation instead")
    parser.add_argument("--ablation-iterations", type=int, default=5)
    parser.add_argument("--extra", type=shlex.split,
                        default=shlex.split("--pairs-per-group 40 --batch-size 480 --lr 5e-5 --collision-persists "
                                            "--credit agent"),
                        help="further `scorp train` options, one string (default: %(default)s)")
    args = parser.parse_args()
    if args.best_of < 0:
        parser.error(f"--best-of must be >= 0, got {args.best_of}")
    for name in ("held_out_windows", "train_episodes"):
        if (getattr(args, name) or 0) < 0:
            parser.error(f"--{name.replace('_', '-')} must be >= 0, got {getattr(args, name)}")
    torch.set_num_threads(2)
    split_file = args.work / "split.json"
    if not split_file.is_file():
        sys.exit(f"{split_file}: no split (run scripts/make_checkpoint.py first)")
    split = json.loads(split_file.read_text())
    try:  # OUT is this script's: a folder holding anything else is refused, in one line
        claim_folder(args.out, TOOL)
    except OutputError as err:
        sys.exit(str(err))
    write_json(args.out / MARKER, {"tool": TOOL, "arguments": sys.argv[1:]})
    data, trained_on, networks = training_data(args, split)
    network_split(networks, [ROOT / r["sumocfg"] for r in split["held_out"]])  # raises if a network is shared
    if args.ablation:
        write_json(args.out / "ablation.json", ablation(args, data))
        return
    held = (fresh_held_out(args, split) if args.held_out_windows else
            spread([args.work / "held_out" / n for n in split["held_out_bundles"]], args.episodes))
    print(f"training: {len(trained_on)} {args.train_data} scenarios on {len(networks)} networks; held-out: "
          f"{len(held)} windows of {len({h.name.split('-')[0] for h in held})} networks disjoint from them by "
          "network digest")
    results = experiment(args, data, trained_on, held)
    write_json(args.out / "experiment.json", results)


if __name__ == "__main__":
    main()
