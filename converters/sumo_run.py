"""Running the `sumo` binary of the eclipse-sumo package on a converted scenario, as a check."""

from __future__ import annotations

import os
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import sumo


def sumo_binary(name: str = "sumo") -> str:
    """Path of a SUMO tool (sumo, netconvert, duarouter) from the eclipse-sumo package."""
    return os.path.join(sumo.SUMO_HOME, "bin", name)


@dataclass(frozen=True)
class SumoCheck:
    """What a plain SUMO run of a scenario showed; ``fronts``: vehicle id → {step: (front x, front y, speed)}."""

    errors: tuple[str, ...]
    warnings: int
    collisions: int
    fronts: dict[str, dict[int, tuple[float, float, float]]]


def run_scenario(sumocfg: Path, begin: float, duration: float, dt: float, timeout_s: float = 120.0) -> SumoCheck:
    """Run ``sumocfg`` as it is (the settings the co-simulation starts from: no teleports, collisions
    warned) from ``begin`` for ``duration`` seconds; every vehicle's front position and speed per step."""
    with tempfile.TemporaryDirectory(prefix="scorp-sumo-check-") as tmp:
        tmp = Path(tmp)
        cmd = [sumo_binary(), "-c", str(sumocfg), "--begin", f"{begin:.2f}", "--end", f"{begin + duration:.2f}",
               "--no-step-log", "true", "--error-log", str(tmp / "errors.log"),
               "--fcd-output", str(tmp / "fcd.xml"), "--statistic-output", str(tmp / "stats.xml")]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s, check=False)
        log = (tmp / "errors.log").read_text() if (tmp / "errors.log").exists() else proc.stderr
        errors = tuple(line for line in log.splitlines() if line.startswith("Error"))
        if proc.returncode != 0 and not errors:
            errors = (f"sumo exited with code {proc.returncode}: {(proc.stderr or proc.stdout).strip()[:300]}",)
        fronts: dict[str, dict[int, tuple[float, float, float]]] = {}
        if (tmp / "fcd.xml").exists():
            for step in ET.parse(tmp / "fcd.xml").getroot().iter("timestep"):
                k = round(float(step.get("time")) / dt)
                for v in step.iter("vehicle"):
                    fronts.setdefault(v.get("id"), {})[k] = (float(v.get("x")), float(v.get("y")),
                                                             float(v.get("speed")))
        stats = ET.parse(tmp / "stats.xml").getroot() if (tmp / "stats.xml").exists() else None
    return SumoCheck(errors=errors, warnings=sum(line.startswith("Warning") for line in log.splitlines()),
                     collisions=_stat(stats, "safety", "collisions"), fronts=fronts)


def _stat(stats: ET.Element | None, tag: str, attribute: str) -> int:
    node = stats.find(tag) if stats is not None else None
    return int(node.get(attribute, 0)) if node is not None else 0


def sumocfg_xml(net: str, routes: str, begin: float, end: float, step: float, seed: int, load_state: str = "",
                state_offset: float = 0.0, comment: str = "", additional: str = "") -> str:
    """A .sumocfg that plain sumo / sumo-gui open: research defaults (no teleports, collision warnings).

    ``load_state``: a saved SUMO state to start from, its times shifted by ``state_offset`` seconds;
    ``additional``: additional files (the logged signal programs, say).
    """
    state = (f'        <load-state value="{load_state}"/>\n'
             f'        <load-state.offset value="{state_offset:.2f}"/>\n') if load_state else ""
    state += f'        <additional-files value="{additional}"/>\n' if additional else ""
    note = f"    <!-- {comment} -->\n" if comment else ""
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" \
xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">
    <input>
        <net-file value="{net}"/>
        <route-files value="{routes}"/>
{state}    </input>
    <time>
        <begin value="{begin:.2f}"/>
        <end value="{end:.2f}"/>
        <step-length value="{step:.2f}"/>
    </time>
    <processing>
        <time-to-teleport value="-1"/>
        <collision.action value="warn"/>
        <collision.check-junctions value="true"/>
        <collision.mingap-factor value="0"/>
    </processing>
    <random_number>
        <seed value="{seed}"/>
    </random_number>
{note}</configuration>
"""
