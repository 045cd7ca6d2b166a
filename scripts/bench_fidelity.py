"""How closely each background mode follows the log, undisturbed (the CAVs replay their own logs).

    python scripts/bench_fidelity.py [BUNDLE_OR_RECORD ...]

Defaults to the real record in ../shared/womd/ and the bundled synthetic ones, converted into a
temporary folder. Per scenario and mode (log, sumo, replay): moving vehicles (more than 1 m in the
log, no other filter) and their logged steps, the share SUMO drives, displacement of box centres from
the log over the steps they are simulated (median / mean / p90 / max), routed vehicles never inserted
(see scorp_sumo.sim.fidelity).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from converters.convert import Configs, convert_all
from scorp_sumo.sim.cosim import SimConfig
from scorp_sumo.sim.fidelity import log_tracking

ROOT = Path(__file__).resolve().parents[1]
DEFAULTS = [ROOT.parent / "shared" / "womd" / "motion_data_one_scenario.tfrecord",
            *sorted((ROOT / "networks" / "womd").glob("[!m]*.tfrecord"))]


def bundles(paths: list[Path], out: Path) -> list[Path]:
    """Bundle folders as given, records converted into ``out``."""
    folders = [p for p in paths if p.is_dir()]
    records = [p for p in paths if p.is_file()]
    if records:
        for outcome in convert_all(records, out, Configs()):
            if outcome.status != "converted":
                raise SystemExit(f"{outcome.source}: {outcome.status}: {outcome.message}")
            folders.append(out / outcome.folder)
    return folders


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="*", type=Path, default=[p for p in DEFAULTS if p.exists()])
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="scorp-fidelity-") as tmp:
        for folder in bundles(args.paths, Path(tmp)):
            for mode in ("log", "sumo", "replay"):
                r = log_tracking(folder, SimConfig(background=mode))
                d = r["displacement_m"]
                print(f"{folder.name:28s} {mode:6s}: {r['moving_vehicles']:3d} moving, {r['moving_vehicle_steps']:5d} "
                      f"steps, SUMO drives {r['sumo_driven_pct']:5.1f} %, displacement median {d['median']:5.2f} m "
                      f"mean {d['mean']:5.2f} m p90 {d['p90']:5.2f} m max {d['max']:6.2f} m, never inserted "
                      f"{len(r['never_inserted'])} of {r['routed']}")


if __name__ == "__main__":
    main()
