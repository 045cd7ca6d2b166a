"""Random SUMO scenarios for demonstrations, built with SUMO's own tools, and a split by network.

A `NetworkSpec` names a family (netgenerate grid, spider or random network) and a seed; the seed
draws the network's size, lanes, junction and light types, and the demand (randomTrips.py trips with
random departures over a vehicle-type mix with driver imperfection sigma > 0). `build_scenario`
writes the network, demand and a .sumocfg into a folder. `split_networks` hands out disjoint seeds
for training and held-out networks, so an evaluation never sees a network (or its demand) that
training saw.
"""

from __future__ import annotations

import hashlib
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sumo

from converters.files import write_folder

BIN = Path(sumo.SUMO_HOME) / "bin"
RANDOM_TRIPS = Path(sumo.SUMO_HOME) / "tools" / "randomTrips.py"
FAMILIES = ("grid", "spider", "random")
END_S = 200  # seconds of demand; enough for scorp generate's default warm-up and 10 windows


@dataclass(frozen=True)
class NetworkSpec:
    family: str
    seed: int

    def __post_init__(self) -> None:
        if self.family not in FAMILIES:
            raise ValueError(f"NetworkSpec.family must be one of {', '.join(FAMILIES)}, got {self.family!r}")
        if self.seed < 0:
            raise ValueError(f"NetworkSpec.seed must be >= 0, got {self.seed}")

    @property
    def name(self) -> str:
        return f"{self.family}{self.seed}"


def netgenerate_args(spec: NetworkSpec) -> list[str]:
    """The netgenerate options the spec's seed draws (sizes, lanes, junction and light types)."""
    rng = np.random.default_rng([sum(map(ord, spec.family)), spec.seed])
    lanes = str(rng.choice([1, 2, 2, 3]))
    common = ["--seed", str(spec.seed), "--no-turnarounds", "true", "--default.lanenumber", lanes,
              "--default.speed", f"{rng.uniform(11.0, 19.5):.1f}"]
    if spec.family == "grid":
        args = ["--grid", "--grid.x-number", str(rng.integers(2, 5)), "--grid.y-number", str(rng.integers(2, 4)),
                "--grid.x-length", f"{rng.uniform(70, 200):.0f}", "--grid.y-length", f"{rng.uniform(70, 200):.0f}",
                "--grid.attach-length", f"{rng.uniform(60, 150):.0f}"]
    elif spec.family == "spider":
        args = ["--spider", "--spider.arm-number", str(rng.integers(3, 7)),
                "--spider.circle-number", str(rng.integers(2, 4)),
                "--spider.space-radius", f"{rng.uniform(50, 110):.0f}"]
    else:
        args = ["--rand", "--rand.iterations", str(rng.integers(20, 60)), "--rand.min-distance", "70",
                "--rand.max-distance", f"{rng.uniform(120, 250):.0f}", "--rand.min-angle", "50"]
    junction = rng.choice(["traffic_light", "priority", "right_before_left", "traffic_light"])
    if junction == "traffic_light":
        args += ["--tls.guess", "true", "--tls.default-type", str(rng.choice(["static", "actuated"])),
                 "--tls.cycle.time", str(rng.choice([60, 80, 90]))]
    else:
        args += ["--default-junction-type", str(junction)]
    return common + args


def vtypes_xml(spec: NetworkSpec) -> str:
    """A car / truck / van mix with the spec's driver imperfection (sigma 0.3-0.9) and speed spread."""
    rng = np.random.default_rng([7, sum(map(ord, spec.family)), spec.seed])
    sigma = rng.uniform(0.3, 0.9, 3)
    dev = rng.uniform(0.05, 0.2)
    return ('<vTypeDistribution id="mix">\n'
            f'    <vType id="car" vClass="passenger" sigma="{sigma[0]:.2f}" speedDev="{dev:.2f}" probability="0.8"/>\n'
            f'    <vType id="truck" vClass="truck" length="10" sigma="{sigma[1]:.2f}" probability="0.1"/>\n'
            f'    <vType id="van" vClass="delivery" length="6.5" sigma="{sigma[2]:.2f}" probability="0.1"/>\n'
            '</vTypeDistribution>')


def _run(cmd: list[str], cwd: Path) -> None:
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=300, check=False)
    if proc.returncode != 0:
        lines = proc.stderr.strip().splitlines() or [f"exit status {proc.returncode}"]
        raise RuntimeError(f"{Path(cmd[1] if cmd[0] == sys.executable else cmd[0]).name}: {lines[-1]}")


def build_scenario(spec: NetworkSpec, root: Path) -> Path:
    """Write ``root/<name>/`` (net, vehicle types, trips, .sumocfg) and return the .sumocfg; kept if there.
    The folder appears complete or not at all."""
    folder = Path(root) / spec.name
    net = f"{spec.name}.net.xml"
    rng = np.random.default_rng([11, sum(map(ord, spec.family)), spec.seed])

    def fill(tmp: Path) -> None:
        _run([str(BIN / "netgenerate"), *netgenerate_args(spec), "--output-file", net], tmp)
        (tmp / "vtypes.add.xml").write_text(f"<additional>\n{vtypes_xml(spec)}\n</additional>\n")
        _run([sys.executable, str(RANDOM_TRIPS), "-n", net, "-o", "trips.rou.xml", "-e", str(END_S),
              "--seed", str(spec.seed), "--period", f"{rng.uniform(0.5, 1.6):.2f}", "--random-depart",
              "--fringe-factor", f"{rng.uniform(2, 10):.1f}", "--min-distance", "100", "--validate",
              "--additional-file", "vtypes.add.xml",
              "--trip-attributes", 'type="mix" departLane="best" departSpeed="max"'], tmp)
        (tmp / f"{spec.name}.sumocfg").write_text(
            "<configuration>\n"
            f'    <input>\n        <net-file value="{net}"/>\n'
            '        <additional-files value="vtypes.add.xml"/>\n'
            '        <route-files value="trips.rou.xml"/>\n    </input>\n'
            f'    <time>\n        <begin value="0"/>\n        <end value="{END_S}"/>\n'
            '        <step-length value="0.1"/>\n    </time>\n'
            "</configuration>\n")

    cfg = folder / f"{spec.name}.sumocfg"
    if not cfg.is_file():
        write_folder(folder, fill)
    return cfg


def split_networks(train: int, held_out: int, families: tuple[str, ...] = FAMILIES) -> tuple[list[NetworkSpec],
                                                                                             list[NetworkSpec]]:
    """``train`` and ``held_out`` specs cycling over ``families``; held-out seeds start after every training one."""
    def specs(count: int, first: int) -> list[NetworkSpec]:
        return [NetworkSpec(families[i % len(families)], first + i // len(families)) for i in range(count)]

    training = specs(train, 0)
    return training, specs(held_out, 1 + max((s.seed for s in training), default=-1))


def net_digest(sumocfg: Path) -> str:
    """sha1 of the .sumocfg's network file without its comments (netgenerate dates them): two scenarios share
    a network exactly when these are equal."""
    import sumolib

    (net,) = list(sumolib.xml.parse(str(sumocfg), "net-file"))
    text = re.sub(r"<!--.*?-->", "", (sumocfg.parent / net.value).read_text(), flags=re.S)
    return hashlib.sha1(text.encode()).hexdigest()


def network_split(train: list[Path], held_out: list[Path]) -> dict[str, list[dict[str, str]]]:
    """The split as written next to a checkpoint: each .sumocfg with its network's digest. Raises ValueError
    if a held-out scenario shares its network with a training one."""
    rows = {name: [{"sumocfg": str(c), "net_sha1": net_digest(c)} for c in cfgs]
            for name, cfgs in (("train", train), ("held_out", held_out))}
    shared = {r["net_sha1"] for r in rows["train"]} & {r["net_sha1"] for r in rows["held_out"]}
    if shared:
        bad = next(r["sumocfg"] for r in rows["held_out"] if r["net_sha1"] in shared)
        raise ValueError(f"{bad}: its network is also a training network")
    return rows


__all__ = ["FAMILIES", "NetworkSpec", "build_scenario", "net_digest", "netgenerate_args", "network_split",
           "split_networks", "vtypes_xml"]
