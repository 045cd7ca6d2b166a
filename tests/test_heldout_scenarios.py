"""scripts/make_random_scenarios.py --held-out: a family of plain SUMO scenarios other than the bundled ones, with
long trucks and bicycles on bike lanes, that runs in real libsumo."""

from __future__ import annotations

import re
from pathlib import Path

import libsumo
from test_sumo_networks import BUNDLED, load_generator


def test_held_out_family_runs_with_long_trucks_and_bicycles_and_follows_its_seed(tmp_path: Path) -> None:
    generator = load_generator("make_random_scenarios")
    written = generator.held_out(tmp_path / "a", seed=5)
    cfgs = sorted(p for p in written if p.suffix == ".sumocfg")
    assert [p.stem for p in cfgs] == sorted(generator.HELD_OUT_NETGENERATE)
    assert not {p.stem for p in cfgs} & {p.name for p in BUNDLED.iterdir()}
    routes = (tmp_path / "a" / "heldout_grid" / "heldout_grid.rou.xml").read_text()
    assert re.search(r'sigma="0\.[1-9]', routes) and 'length="16.25"' in routes and 'vClass="bicycle"' in routes
    other = generator.write_held_out_scenario("heldout_grid", tmp_path / "b", seed=6)
    assert other[1].read_text() != routes, "another seed, other trips"
    libsumo.start(["sumo", "-c", str(cfgs[0]), "--no-warnings", "true"])
    try:
        seen = {}
        for _ in range(600):
            libsumo.simulationStep()
            seen.update((libsumo.vehicle.getVehicleClass(v), libsumo.vehicle.getLength(v))
                        for v in libsumo.vehicle.getIDList())
    finally:
        libsumo.close()
    assert seen.get("truck") == 16.25 and "bicycle" in seen and "passenger" in seen
