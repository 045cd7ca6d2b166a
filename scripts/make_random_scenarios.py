"""Regenerate the bundled SUMO scenarios that are built the way SUMO users build theirs, with SUMO's own tools.

    python scripts/make_random_scenarios.py [folder]
    python scripts/make_random_scenarios.py --held-out FOLDER [--seed N]

Unlike the hand-made scenarios of scripts/make_sumo_networks.py (fixed flows, sigma = 0), these have
everything that makes a SUMO simulation hard to branch exactly: random departures, route
distributions, driver imperfection (sigma > 0), vehicle-type distributions, actuated traffic lights,
SUMO persons and bicycles. netgenerate builds the nets, randomTrips.py the demand; both are seeded, and
the date lines the tools write into their headers are dropped, so reruns write the same bytes.

- grid_actuated: 3 x 3 grid, 2 lanes a direction, actuated lights, sidewalks and crossings; Poisson
  flows of a car/truck/bicycle mix (sigma 0.5-0.7) and person trips.
- spider_routes: spider net (5 arms, 3 rings), priority and right-before-left junctions; Bernoulli
  flows (``probability``) over route distributions, sigma 0.8.
- random_mixed: random net (netgenerate --rand) with static lights; trips at random times, lanes,
  positions and speeds, cars, trucks, motorcycles, sigma 0.5, and person trips.

``--held-out`` writes instead a family the project is never tuned on, into FOLDER, its nets and demand seeded
by N (one family per seed): a spider net (6 arms, 4 rings, 2 lanes), a random net (another netgenerate
seed, 1-2 lanes, static lights) and a 4 x 3 grid of one-lane streets with right-before-left junctions (tight
turns), all with bike lanes, and random trips of cars, vans, 16.25 m trucks (a semitrailer's length) and
bicycles, sigma 0.5-0.6.
"""

from __future__ import annotations

import argparse
import functools
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import sumo

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_FOLDER = ROOT / "networks" / "sumo"
BIN = Path(sumo.SUMO_HOME) / "bin"
RANDOM_TRIPS = Path(sumo.SUMO_HOME) / "tools" / "randomTrips.py"
END = 300  # s of demand; the .sumocfg ends there too
_DATED = re.compile(r"<!-- generated on .*?-->\s*", re.S)


@functools.cache
def sumo_version() -> str:
    out = subprocess.run([str(BIN / "sumo"), "--version"], capture_output=True, text=True, check=True).stdout
    return out.split("\n", 1)[0].removeprefix("Eclipse SUMO sumo ").strip()


def header() -> str:
    return (f'<?xml version="1.0" encoding="UTF-8"?>\n<!-- Written by scripts/make_random_scenarios.py with SUMO '
            f"{sumo_version()}. -->\n")

VTYPES = {
    "grid_actuated": ('<vTypeDistribution id="mix">\n'
                      '        <vType id="car" vClass="passenger" sigma="0.5" probability="0.75"/>\n'
                      '        <vType id="truck" vClass="truck" length="10" sigma="0.7" probability="0.15"/>\n'
                      '        <vType id="bike" vClass="bicycle" sigma="0.6" probability="0.1"/>\n'
                      '    </vTypeDistribution>'),
    "spider_routes": ('<vTypeDistribution id="mix">\n'
                      '        <vType id="car" vClass="passenger" sigma="0.8" probability="0.85"/>\n'
                      '        <vType id="van" vClass="delivery" length="6.5" sigma="0.8" probability="0.15"/>\n'
                      '    </vTypeDistribution>'),
    "random_mixed": ('<vTypeDistribution id="mix">\n'
                     '        <vType id="car" vClass="passenger" sigma="0.5" probability="0.7"/>\n'
                     '        <vType id="truck" vClass="truck" length="12" sigma="0.5" probability="0.15"/>\n'
                     '        <vType id="moto" vClass="motorcycle" sigma="0.5" probability="0.15"/>\n'
                     '    </vTypeDistribution>'),
}
NETGENERATE = {
    "grid_actuated": ["--grid", "--grid.number", "3", "--grid.length", "120", "--default.lanenumber", "2",
                      "--tls.guess", "true", "--tls.default-type", "actuated", "--sidewalks.guess", "true",
                      "--crossings.guess", "true"],
    "spider_routes": ["--spider", "--spider.arm-number", "5", "--spider.circle-number", "3",
                      "--spider.space-radius", "70", "--default-junction-type", "right_before_left",
                      "--default.lanenumber", "1"],
    "random_mixed": ["--rand", "--rand.iterations", "40", "--rand.min-distance", "80", "--rand.max-distance", "180",
                     "--default.lanenumber", "2", "--tls.guess", "true", "--sidewalks.guess", "true"],
}


HELD_OUT_VTYPES = ('<vTypeDistribution id="mix">\n'
                   '        <vType id="car" vClass="passenger" sigma="0.6" probability="0.6"/>\n'
                   '        <vType id="van" vClass="delivery" length="6.5" sigma="0.6" probability="0.1"/>\n'
                   '        <vType id="truck" vClass="truck" length="16.25" sigma="0.5" probability="0.15"/>\n'
                   '        <vType id="bike" vClass="bicycle" sigma="0.5" probability="0.15"/>\n'
                   '    </vTypeDistribution>')
HELD_OUT_NETGENERATE = {
    "heldout_spider": ["--spider", "--spider.arm-number", "6", "--spider.circle-number", "4",
                       "--spider.space-radius", "55", "--default.lanenumber", "2", "--bikelanes.guess", "true"],
    "heldout_rand": ["--rand", "--rand.iterations", "60", "--rand.min-distance", "60", "--rand.max-distance", "150",
                     "--default.lanenumber", "2", "--random-lanenumber", "true", "--tls.guess", "true",
                     "--bikelanes.guess", "true"],
    "heldout_grid": ["--grid", "--grid.x-number", "4", "--grid.y-number", "3", "--grid.length", "70",
                     "--default.lanenumber", "1", "--default-junction-type", "right_before_left",
                     "--bikelanes.guess", "true"],
}


def run(cmd: list[str], cwd: Path) -> None:
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=300, check=False)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd[:2])}: exit status {proc.returncode}\n{proc.stderr.strip()}")


def random_trips(cwd: Path, net: str, out: str, *args: str) -> None:
    run([sys.executable, str(RANDOM_TRIPS), "-n", net, "-o", out, "-e", str(END), "--additional-file", "vtypes.add.xml",
         *args], cwd)


def undated(path: Path) -> str:
    return _DATED.sub("", path.read_text())


def route_distribution_flows(routes: Path) -> str:
    """Routes duarouter found for random trips → two route distributions and Bernoulli flows over them."""
    found = re.findall(r'<route edges="([^"]+)"', routes.read_text())
    if len(found) < 6:
        raise RuntimeError(f"{routes}: duarouter found only {len(found)} routes")
    lines, flows = [], []
    for d, half in enumerate((found[: len(found) // 2], found[len(found) // 2:])):
        lines.append(f'    <routeDistribution id="dist{d}">')
        lines += [f'        <route id="dist{d}_{i}" edges="{edges}" probability="{1 + i % 3}"/>'
                  for i, edges in enumerate(half)]
        lines.append("    </routeDistribution>")
        flows.append(f'    <flow id="flow{d}" type="mix" route="dist{d}" begin="0" end="{END}" probability="0.25" '
                     'departLane="best" departSpeed="max"/>')
    return "\n".join(lines + flows)


def write_scenario(name: str, folder: Path) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    net = f"{name}.net.xml"
    with tempfile.TemporaryDirectory(prefix=f"scorp-{name}-") as tmp_name:
        tmp = Path(tmp_name)
        run([str(BIN / "netgenerate"), *NETGENERATE[name], "--seed", "7", "--no-turnarounds", "true",
             "--output-file", net], tmp)
        (tmp / "vtypes.add.xml").write_text(f"<additional>\n    {VTYPES[name]}\n</additional>\n")
        if name == "grid_actuated":
            random_trips(tmp, net, "trips.xml", "--flows", "12", "--poisson", "--period", "1.5", "--seed", "3",
                         "--fringe-factor", "5", "--trip-attributes", 'type="mix" departLane="best"')
            demand = _body(undated(tmp / "trips.xml"))
        elif name == "spider_routes":
            random_trips(tmp, net, "trips.xml", "-r", "routes.rou.xml", "--period", "3", "--seed", "5",
                         "--fringe-factor", "10", "--min-distance", "150")
            demand = route_distribution_flows(tmp / "routes.rou.xml")
        else:
            random_trips(tmp, net, "trips.xml", "--period", "1.2", "--seed", "11", "--random-depart",
                         "--random-departpos", "--fringe-factor", "3", "--validate",
                         "--trip-attributes", 'type="mix" departLane="random" departSpeed="random"')
            demand = _body(undated(tmp / "trips.xml"))
        files = {f"{name}.rou.xml": f"    {VTYPES[name]}\n" + demand}
        if name in PERSONS:
            random_trips(tmp, net, "persons.xml", "--persontrips", "--period", "3", "--seed", "4", "--prefix", "p")
            files[f"{name}.persons.xml"] = _body(undated(tmp / "persons.xml"))
        (folder / net).write_text(undated(tmp / net))
    for file, body in files.items():  # persons apart: SUMO wants each file sorted by departure
        (folder / file).write_text(f"{header()}<routes>\n{body}\n</routes>\n")
    (folder / f"{name}.sumocfg").write_text(sumocfg(name, tuple(files)))
    return [folder / f for f in (net, *files, f"{name}.sumocfg")]


def write_held_out_scenario(name: str, folder: Path, seed: int) -> list[Path]:
    """One scenario of the held-out family (see the module docstring): trips routed by SUMO at departure, each
    for its own vehicle class."""
    folder.mkdir(parents=True, exist_ok=True)
    net, routes = f"{name}.net.xml", f"{name}.rou.xml"
    with tempfile.TemporaryDirectory(prefix=f"scorp-{name}-") as tmp_name:
        tmp = Path(tmp_name)
        run([str(BIN / "netgenerate"), *HELD_OUT_NETGENERATE[name], "--seed", str(seed), "--no-turnarounds", "true",
             "--output-file", net], tmp)
        (tmp / "vtypes.add.xml").write_text(f"<additional>\n    {HELD_OUT_VTYPES}\n</additional>\n")
        random_trips(tmp, net, "trips.xml", "--period", "1", "--seed", str(seed + 1), "--random-depart",
                     "--fringe-factor", "5", "--min-distance", "100",
                     "--trip-attributes", 'type="mix" departLane="best" departSpeed="max"')
        (folder / net).write_text(undated(tmp / net))
        (folder / routes).write_text(f"{header()}<routes>\n    {HELD_OUT_VTYPES}\n{_body(undated(tmp / 'trips.xml'))}"
                                     "\n</routes>\n")
    (folder / f"{name}.sumocfg").write_text(sumocfg(name, (routes,)))
    return [folder / f for f in (net, routes, f"{name}.sumocfg")]


def _body(routes_xml: str) -> str:
    """The elements inside <routes>, sorted by departure as randomTrips wrote them (SUMO needs that order)."""
    inner = routes_xml.split("<routes", 1)[1].split(">", 1)[1].rsplit("</routes>", 1)[0]
    return "\n".join(line for line in inner.strip("\n").splitlines() if line.strip())


def sumocfg(name: str, routes: tuple[str, ...]) -> str:
    return (f"{header()}<configuration>\n"
            "    <input>\n"
            f'        <net-file value="{name}.net.xml"/>\n'
            f'        <route-files value="{",".join(routes)}"/>\n'
            "    </input>\n"
            "    <time>\n"
            '        <begin value="0"/>\n'
            f'        <end value="{END}"/>\n'
            '        <step-length value="0.1"/>\n'
            "    </time>\n"
            "    <random_number>\n"
            '        <seed value="42"/>\n'
            "    </random_number>\n"
            "</configuration>\n")


NAMES = tuple(VTYPES)
PERSONS = ("grid_actuated", "random_mixed")


def main(folder: Path = DEFAULT_FOLDER) -> list[Path]:
    return [path for name in NAMES for path in write_scenario(name, Path(folder) / name)]


def held_out(folder: Path, seed: int) -> list[Path]:
    return [path for name in HELD_OUT_NETGENERATE for path in write_held_out_scenario(name, Path(folder) / name, seed)]


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", nargs="?", type=Path, help=f"output folder (default: {DEFAULT_FOLDER}; "
                                                             "--held-out needs one)")
    parser.add_argument("--held-out", action="store_true", help="write the held-out family instead")
    parser.add_argument("--seed", type=int, default=101, help="--held-out: the seed of the family (default: 101)")
    args = parser.parse_args()
    if args.held_out and args.folder is None:
        parser.error("--held-out needs a folder to write into")
    for path in held_out(args.folder, args.seed) if args.held_out else main(args.folder or DEFAULT_FOLDER):
        print(f"{path}: {path.stat().st_size:,} bytes")
