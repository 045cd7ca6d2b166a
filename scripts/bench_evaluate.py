"""Episodes per second of `scorp evaluate` with 1 and 2 workers, measured in one run on the same jobs.

    python scripts/bench_evaluate.py [--planner cv --planner ...] [--seeds 2] [--episode-seconds 8] [--workers 1 2]

Scenarios: the bundled WOMD records (converted into a temporary folder first, not timed) and the bundled
plain SUMO scenarios of networks/sumo. Each worker count runs the whole evaluation (same planners, scenarios
and seeds); the figure is episodes run / wall time, start-up of the workers included.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from converters.convert import Configs, convert_all
from scorp_sumo.evaluate.run import EvaluateConfig, evaluate
from scorp_sumo.sim.cosim import SimConfig

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--planner", action="append", help="rows (default: sumo, cv and the small checkpoint)")
    parser.add_argument("--seeds", type=int, default=2)
    parser.add_argument("--episode-seconds", type=float, default=8.0)
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    args = parser.parse_args()
    planners = tuple(args.planner or ("sumo", "cv", str(ROOT / "networks/checkpoints/small.pt")))
    with tempfile.TemporaryDirectory() as tmp:
        outcomes = convert_all(sorted((ROOT / "networks/womd").glob("*.tfrecord")), Path(tmp) / "bundles", Configs())
        scenarios = [str(Path(tmp) / "bundles" / o.folder) for o in outcomes if o.status == "converted"]
        scenarios += [str(p) for p in sorted((ROOT / "networks/sumo").glob("*/*.sumocfg"))]
        timings = {}
        for workers in args.workers:
            config = EvaluateConfig(planner=planners, scenarios=tuple(scenarios), out=f"{tmp}/out{workers}",
                                    seeds=args.seeds, workers=workers, calibration=False)
            start = time.perf_counter()
            results = evaluate(config, SimConfig(episode_seconds=args.episode_seconds), progress=False)
            seconds = time.perf_counter() - start
            run = [r for r in results["episodes"] if r["status"] != "skipped"]
            ok = sum(r["status"] == "ok" for r in run)
            timings[workers] = len(run) / seconds
            print(f"{workers} worker(s): {len(run)} episodes ({ok} ok) of {args.episode_seconds:g} s on "
                  f"{len(scenarios)} scenarios in {seconds:.1f} s: {timings[workers]:.2f} episodes/s")
        base = timings[args.workers[0]]
        for workers, rate in timings.items():
            print(f"{workers} worker(s): {rate / base:.2f}x the rate of {args.workers[0]}")


if __name__ == "__main__":
    main()
