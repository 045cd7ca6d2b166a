"""Seconds per scenario for building a SUMO network: plan + plain XML, and netconvert, separately.

Usage: python scripts/bench_network.py [--reps N] [RECORD ...]   (default: the real record and the
synthetic scenarios in networks/womd that exist).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from converters.sumo_net.config import NetworkConfig  # noqa: E402
from converters.sumo_net.netconvert import run_netconvert  # noqa: E402
from converters.sumo_net.plain_xml import write_plain_xml  # noqa: E402
from converters.sumo_net.topology import plan_network  # noqa: E402
from converters.womd import read_scenario  # noqa: E402

DEFAULT_RECORDS = [ROOT.parent / "shared" / "womd" / "motion_data_one_scenario.tfrecord",
                   *(ROOT / "networks" / "womd" / f"{n}.tfrecord" for n in ("four_way", "highway_merge", "t_junction"))]


def bench(path: Path, reps: int) -> tuple[list[float], list[float]]:
    """(plan+XML seconds, netconvert seconds) for each repetition on one record."""
    scenario = read_scenario(path)
    config = NetworkConfig()
    xml_s, nc_s = [], []
    for _ in range(reps):
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            plain = write_plain_xml(plan_network(scenario, config), Path(tmp), "bench")
            xml_s.append(time.perf_counter() - t0)
            nc_s.append(run_netconvert(plain, Path(tmp) / "bench.net.xml", scenario.scenario_id).seconds)
    return xml_s, nc_s


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("records", nargs="*", type=Path)
    parser.add_argument("--reps", type=int, default=5)
    args = parser.parse_args(argv)
    records = args.records or [p for p in DEFAULT_RECORDS if p.is_file()]
    print(f"{'record':<40} {'xml median s':>12} {'xml min s':>10} {'netconvert median s':>20} {'netconvert min s':>17}")
    for path in records:
        xml_s, nc_s = bench(path, args.reps)
        print(f"{path.name:<40} {statistics.median(xml_s):>12.3f} {min(xml_s):>10.3f} "
              f"{statistics.median(nc_s):>20.3f} {min(nc_s):>17.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
