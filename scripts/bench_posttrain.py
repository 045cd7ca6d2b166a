"""Post-training throughput: outer steps per second and where the time goes, with 1 and 2 rollout workers.

Each setting is one `scorp train` iteration from the shipped checkpoint over the same episodes (the
bundled scenarios, seeded per episode, so both settings roll out identical episodes), run as its own
process one after the other. From its log.csv: outer steps (groups) per second of rollout wall time
and of the whole iteration (rollout + update), and the split of the rollout time into sampling (scene +
G candidate chains), SUMO branching, reward, and executing the best candidate (summed over workers,
so with 2 workers it can exceed the wall time), beside the update epoch.

    python scripts/bench_posttrain.py [--workers 1 2] [--episodes 4] [--reward sumo]
"""

from __future__ import annotations

import argparse
import csv
import shlex
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = [ROOT / f"networks/sumo/{n}/{n}.sumocfg" for n in ("arterial", "intersection", "merge", "grid_actuated")]
PARTS = ("sample", "branch", "reward", "execute")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--episodes", type=int, default=4, help="8 s episodes in the iteration")
    parser.add_argument("--reward", choices=("sumo", "fast"), default="sumo")
    parser.add_argument("--pairs-per-group", type=int, default=40)
    args = parser.parse_args()
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for workers in args.workers:
            out = Path(tmp) / f"w{workers}"
            cmd = ["scorp", "train", *(a for c in SCENARIOS for a in ("--data", str(c))), "--iterations", "1",
                   "--episodes", str(args.episodes), "--reward", args.reward, "--workers", str(workers),
                   "--pairs-per-group", str(args.pairs_per_group), "--out", str(out)]
            print("$ " + shlex.join(cmd), flush=True)
            subprocess.run(cmd, check=True, capture_output=True)
            with (out / "log.csv").open() as f:
                row = {k: float(v) if k != "alarm" else v for k, v in next(csv.DictReader(f)).items()}
            groups = row["env_steps"] / 10  # one group per outer step of T_a = 10 steps
            rollout = row["seconds"] - row["seconds_update"]
            results[workers] = groups / rollout
            parts = ", ".join(f"{p} {row[f'seconds_{p}']:.1f} s" for p in PARTS)
            print(f"{workers} worker(s): {groups:.0f} outer steps; rollout {rollout:.1f} s wall = "
                  f"{groups / rollout:.2f} outer steps/s ({parts}); update {row['seconds_update']:.1f} s; "
                  f"whole iteration {groups / row['seconds']:.2f} outer steps/s")
    if len(results) > 1:
        base = min(results)
        for workers, rate in results.items():
            if workers != base:
                print(f"rollout speed-up, {workers} workers / {base}: {rate / results[base]:.2f}x")


if __name__ == "__main__":
    main()
