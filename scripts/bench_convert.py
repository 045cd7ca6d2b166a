"""End-to-end `scorp convert` cost per scenario, split by stage, on one core.

    python scripts/bench_convert.py [FILE.tfrecord ...] [--repeat 3] [--no-check]

Defaults to the real record in ../shared/womd/ plus the bundled synthetic scenarios. Each file's
first scenario is converted --repeat times into a temporary folder (forced); the median of each
stage is printed. Target: at most 2 s per scenario on one core.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
from pathlib import Path

from converters.convert import Configs, ConvertConfig, convert_record

ROOT = Path(__file__).resolve().parents[1]
DEFAULTS = [ROOT.parent / "shared" / "womd" / "motion_data_one_scenario.tfrecord",
            *sorted((ROOT / "networks" / "womd").glob("[!m]*.tfrecord"))]
STAGES = ("decode", "network_xml", "netconvert", "map_matching", "writing", "checks")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="*", type=Path, default=[p for p in DEFAULTS if p.is_file()])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--no-check", action="store_true", help="leave out the SUMO check run")
    args = parser.parse_args()
    configs = Configs(convert=ConvertConfig(check_seconds=0.0 if args.no_check else 8.0))
    print(f"{'scenario':28s}" + "".join(f"{s:>13s}" for s in STAGES) + f"{'total':>9s}")
    for path in args.files:
        runs = []
        with tempfile.TemporaryDirectory() as tmp:
            for _ in range(args.repeat):
                outcome = convert_record(str(path), 0, Path(tmp), configs, force=True)
                if outcome.status != "converted":
                    raise SystemExit(f"{path}: {outcome.message}")
                sec = dict(outcome.seconds)
                sec["network_xml"] = sec.pop("network") - sec["netconvert"]
                runs.append(sec)
        med = {s: statistics.median(r[s] for r in runs) for s in STAGES}
        total = sum(med.values())
        print(f"{path.stem[:28]:28s}" + "".join(f"{med[s]:12.3f}s" for s in STAGES)
              + f"{total:8.2f}s  ({'meets' if total <= 2.0 else 'misses'} the 2 s target)")


if __name__ == "__main__":
    main()
