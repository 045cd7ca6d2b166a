"""Regenerate the bundled plain SUMO scenarios in networks/sumo/ (deterministic: same files every run).

    python scripts/make_sumo_networks.py [folder]

Writes one folder per scenario (intersection, merge, arterial) with the plain XML sources
(<name>.nod.xml, <name>.edg.xml and, where lanes are wired by hand, <name>.con.xml), the
<name>.net.xml netconvert builds from them, <name>.rou.xml and <name>.sumocfg, which opens with
`sumo -c` and sumo-gui. After editing the sources by hand, rebuild the net with the netconvert
command in the net's header comment; to keep the change, make it here and rerun this script.
"""

from __future__ import annotations

import itertools
import os
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import sumo

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_FOLDER = ROOT / "networks" / "sumo"

# Our coordinates are kept as written (no shift), so the sources and the net agree point for point.
NETCONVERT_OPTIONS = (
    "--offset.disable-normalization", "true",
    "--no-turnarounds", "true",
    "--tls.default-type", "static",
    "--junctions.join", "false",
    "--geometry.remove", "false",
)

CITY_SPEED = 13.89  # 50 km/h
HIGHWAY_SPEED = 27.8  # 100 km/h
RAMP_SPEED = 22.22  # 80 km/h
DEMAND_END = 300  # s; the .sumocfg ends there too


@dataclass(frozen=True)
class Node:
    id: str
    x: float
    y: float
    type: str = "priority"


@dataclass(frozen=True)
class Edge:
    id: str
    src: str
    dst: str
    lanes: int
    speed: float
    priority: int
    shape: tuple[tuple[float, float], ...] = ()


@dataclass(frozen=True)
class Connection:
    src: str
    dst: str
    from_lane: int
    to_lane: int


@dataclass(frozen=True)
class Flow:
    id: str
    src: str
    dst: str
    period: float  # s between departures; fixed periods (not probabilities) keep the demand reproducible
    begin: float = 0.0


@dataclass(frozen=True)
class Scenario:
    name: str
    description: str
    nodes: tuple[Node, ...]
    edges: tuple[Edge, ...]
    flows: tuple[Flow, ...]
    connections: tuple[Connection, ...] = field(default=())


def two_way(a: str, b: str, lanes: int, speed: float, priority: int) -> tuple[Edge, Edge]:
    """Edges a_b and b_a with the same lanes and speed."""
    return Edge(f"{a}_{b}", a, b, lanes, speed, priority), Edge(f"{b}_{a}", b, a, lanes, speed, priority)


def intersection() -> Scenario:
    """Signalised four-way crossing: 180 m arms, 2 lanes each way, lefts permitted from the inner lane."""
    arms = {"N": (0.0, 180.0), "E": (180.0, 0.0), "S": (0.0, -180.0), "W": (-180.0, 0.0)}
    nodes = (Node("C", 0.0, 0.0, "traffic_light"), *(Node(a, x, y) for a, (x, y) in arms.items()))
    edges = tuple(e for a in arms for e in two_way(a, "C", 2, CITY_SPEED, 2))
    # Every origin goes straight, left and right; through traffic is the heaviest.
    turns = {"N": ("S", "E", "W"), "E": ("W", "S", "N"), "S": ("N", "W", "E"), "W": ("E", "N", "S")}
    flows = []
    for i, (a, (straight, left, right)) in enumerate(turns.items()):
        flows += [Flow(f"{a}_{straight}", f"{a}_C", f"C_{straight}", 10.0, begin=i * 0.5),
                  Flow(f"{a}_{left}", f"{a}_C", f"C_{left}", 30.0, begin=2.0 + i * 0.5),
                  Flow(f"{a}_{right}", f"{a}_C", f"C_{right}", 30.0, begin=4.0 + i * 0.5)]
    return Scenario("intersection", "Signalised four-way intersection, 2 lanes per direction, traffic light C.",
                    nodes, edges, tuple(flows))


def merge() -> Scenario:
    """Two-lane highway with a one-lane on-ramp whose acceleration lane ends 200 m after the gore."""
    nodes = (Node("H0", 0.0, 0.0), Node("H1", 250.0, 0.0), Node("H2", 450.0, 0.0), Node("H3", 650.0, 0.0),
             Node("R0", 50.0, -40.0))
    edges = (Edge("hw_in", "H0", "H1", 2, HIGHWAY_SPEED, 3),
             Edge("hw_merge", "H1", "H2", 3, HIGHWAY_SPEED, 3),  # lane 0 is the acceleration lane
             Edge("hw_out", "H2", "H3", 2, HIGHWAY_SPEED, 3),
             # Runs parallel to the highway for its last 60 m, so it meets the acceleration lane head-on
             # instead of at an angle that would stretch junction H1 over the highway.
             Edge("ramp", "R0", "H1", 1, RAMP_SPEED, 1, shape=((50.0, -40.0), (190.0, -6.4), (250.0, -6.4))))
    # Hand-wired so the ramp gets its own lane and the acceleration lane has no successor (a lane drop):
    # netconvert would otherwise join it into the highway's right lane.
    connections = (Connection("hw_in", "hw_merge", 0, 1), Connection("hw_in", "hw_merge", 1, 2),
                   Connection("ramp", "hw_merge", 0, 0),
                   Connection("hw_merge", "hw_out", 1, 0), Connection("hw_merge", "hw_out", 2, 1))
    flows = (Flow("highway", "hw_in", "hw_out", 2.0), Flow("on_ramp", "ramp", "hw_out", 6.0, begin=1.0))
    return Scenario("merge", "Highway on-ramp merge: 2-lane highway, acceleration lane hw_merge_0 ends at H2.",
                    nodes, edges, flows, connections)


def arterial() -> Scenario:
    """800 m arterial, 3 lanes each way, crossed by one-lane-each-way side streets at three signals."""
    junctions = ("J1", "J2", "J3")
    main = ("W", *junctions, "E")
    nodes = [Node("W", 0.0, 0.0), Node("E", 800.0, 0.0)]
    edges: list[Edge] = []
    for i, j in enumerate(junctions, start=1):
        x = 200.0 * i
        nodes += [Node(j, x, 0.0, "traffic_light"), Node(f"N{i}", x, 150.0), Node(f"S{i}", x, -150.0)]
        edges += [*two_way(f"N{i}", j, 1, CITY_SPEED, 1), *two_way(f"S{i}", j, 1, CITY_SPEED, 1)]
    for a, b in itertools.pairwise(main):
        edges += two_way(a, b, 3, CITY_SPEED, 3)
    # Through traffic both ways, turns off the arterial, and side-street trips that ride the arterial
    # for a block or two and turn off again (these must change lanes on the way).
    flows = (Flow("W_E", "W_J1", "J3_E", 6.0), Flow("E_W", "E_J3", "J1_W", 6.0, begin=0.5),
             Flow("W_N2", "W_J1", "J2_N2", 30.0, begin=1.0), Flow("W_S3", "W_J1", "J3_S3", 30.0, begin=2.0),
             Flow("E_S1", "E_J3", "J1_S1", 30.0, begin=1.5), Flow("E_N2", "E_J3", "J2_N2", 30.0, begin=2.5),
             Flow("N1_S3", "N1_J1", "J3_S3", 30.0), Flow("S3_N1", "S3_J3", "J1_N1", 30.0, begin=0.5),
             Flow("S2_E", "S2_J2", "J3_E", 30.0, begin=1.0), Flow("N3_W", "N3_J3", "J1_W", 30.0, begin=1.5),
             Flow("N2_S2", "N2_J2", "J2_S2", 40.0, begin=2.0), Flow("S1_N1", "S1_J1", "J1_N1", 40.0, begin=2.5))
    return Scenario("arterial", "Urban arterial W-E, 3 lanes per direction, traffic lights J1, J2, J3.",
                    tuple(nodes), tuple(edges), flows)


SCENARIOS = (intersection, merge, arterial)


def header(what: str) -> str:
    return f'<?xml version="1.0" encoding="UTF-8"?>\n<!-- {what} Written by scripts/make_sumo_networks.py. -->\n'


def shape_attr(shape: tuple[tuple[float, float], ...]) -> str:
    return f' shape="{" ".join(f"{x:.2f},{y:.2f}" for x, y in shape)}"' if shape else ""


def nodes_xml(s: Scenario) -> str:
    rows = "".join(f'    <node id="{n.id}" x="{n.x:.2f}" y="{n.y:.2f}" type="{n.type}"/>\n' for n in s.nodes)
    return f"{header(s.description)}<nodes>\n{rows}</nodes>\n"


def edges_xml(s: Scenario) -> str:
    rows = "".join(f'    <edge id="{e.id}" from="{e.src}" to="{e.dst}" numLanes="{e.lanes}" speed="{e.speed:.2f}" '
                   f'priority="{e.priority}"{shape_attr(e.shape)}/>\n' for e in s.edges)
    return f"{header(s.description)}<edges>\n{rows}</edges>\n"


def connections_xml(s: Scenario) -> str:
    rows = "".join(f'    <connection from="{c.src}" to="{c.dst}" fromLane="{c.from_lane}" toLane="{c.to_lane}"/>\n'
                   for c in s.connections)
    return f"{header(s.description)}<connections>\n{rows}</connections>\n"


def routes_xml(s: Scenario) -> str:
    rows = "".join(f'    <flow id="{f.id}" type="car" from="{f.src}" to="{f.dst}" begin="{f.begin:.1f}" '
                   f'end="{DEMAND_END}" period="{f.period:.1f}" departLane="best" departSpeed="max"/>\n'
                   for f in sorted(s.flows, key=lambda f: f.begin))  # sumo ignores flows out of begin order
    return (f"{header(s.description)}<routes>\n"
            "    <!-- sigma=0: no driver imperfection, so runs with the same seed are reproducible -->\n"
            '    <vType id="car" vClass="passenger" length="4.5" width="1.9" minGap="2.5" sigma="0"/>\n'
            f"{rows}</routes>\n")


def sumocfg_xml(s: Scenario) -> str:
    return (f"{header(s.description)}<configuration>\n"
            "    <input>\n"
            f'        <net-file value="{s.name}.net.xml"/>\n'
            f'        <route-files value="{s.name}.rou.xml"/>\n'
            "    </input>\n"
            "    <time>\n"
            '        <begin value="0"/>\n'
            f'        <end value="{DEMAND_END}"/>\n'
            '        <step-length value="0.1"/>\n'
            "    </time>\n"
            "    <processing>\n"
            '        <time-to-teleport value="-1"/>\n'
            '        <collision.action value="warn"/>\n'
            '        <collision.check-junctions value="true"/>\n'
            "    </processing>\n"
            "    <random_number>\n"
            '        <seed value="42"/>\n'
            "    </random_number>\n"
            "</configuration>\n")


def netconvert(folder: Path, name: str, with_connections: bool) -> None:
    """Build <name>.net.xml in ``folder``; file names are relative so the net's header has no local paths."""
    cmd = [os.path.join(sumo.SUMO_HOME, "bin", "netconvert"), "--node-files", f"{name}.nod.xml",
           "--edge-files", f"{name}.edg.xml", "--output-file", f"{name}.net.xml", *NETCONVERT_OPTIONS]
    if with_connections:
        cmd[5:5] = ["--connection-files", f"{name}.con.xml"]
    proc = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=60, check=False)
    # netconvert writes its warnings and errors to stderr; the bundled nets are meant to have neither.
    if proc.returncode != 0 or proc.stderr.strip():
        raise RuntimeError(f"netconvert {name}: exit status {proc.returncode}\n{proc.stderr.strip()}")


def write_scenario(s: Scenario, folder: Path) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    sources = {"nod": nodes_xml(s), "edg": edges_xml(s)}
    if s.connections:
        sources["con"] = connections_xml(s)
    for kind, text in sources.items():
        (folder / f"{s.name}.{kind}.xml").write_text(text)
    netconvert(folder, s.name, bool(s.connections))
    (folder / f"{s.name}.rou.xml").write_text(routes_xml(s))
    (folder / f"{s.name}.sumocfg").write_text(sumocfg_xml(s))
    return [folder / f"{s.name}.{kind}.xml" for kind in (*sources, "net", "rou")] + [folder / f"{s.name}.sumocfg"]


def main(folder: Path = DEFAULT_FOLDER) -> list[Path]:
    """Write every scenario into ``folder``/<name>/; returns the paths written."""
    scenarios = [make() for make in SCENARIOS]
    return [path for s in scenarios for path in write_scenario(s, Path(folder) / s.name)]


if __name__ == "__main__":
    for path in main(Path(sys.argv[1]) if len(sys.argv) > 1 else DEFAULT_FOLDER):
        print(f"{path}: {path.stat().st_size:,} bytes")
