"""Public entry point: a WOMD scenario's map → a SUMO network (.net.xml) with mappings and a report."""

from __future__ import annotations

import json
import re
import shutil
import tempfile
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from converters.errors import ConversionError
from converters.sumo_net.config import NetworkConfig
from converters.sumo_net.fidelity import (
    built_connections,
    gap_figures,
    lane_shapes,
    length_figures,
    read_net,
    reverse_gaps,
    shape_gaps,
    topology_figures,
)
from converters.sumo_net.netconvert import load_in_sumo, run_netconvert
from converters.sumo_net.plain_xml import write_plain_xml
from converters.sumo_net.signals import signal_links, tls_programs, tls_states
from converters.sumo_net.topology import NetPlan, plan_network
from converters.womd.types import Scenario, SignalState


@dataclass(frozen=True)
class NetworkResult:
    """A built network and how it maps onto the WOMD map.

    lane_to_sumo: WOMD lane id → its SUMO (edge id, lane index) in driving order (several where the lane
    was split at neighbour-range ends; internal ':'-edges for lanes inside junctions). sumo_to_lane: the
    reverse, (edge id, lane index) → WOMD lane id. signal_links: signalised WOMD lane → (tls id, link
    indices it controls). tls_link_counts / tls_major_links: per tls, its number of links and the links
    that are priority green somewhere in its static program (see `sumo_signal_states`).
    """

    net_path: Path
    lane_to_sumo: dict[int, tuple[tuple[str, int], ...]]
    sumo_to_lane: dict[tuple[str, int], int]
    signal_links: dict[int, tuple[str, tuple[int, ...]]]
    tls_link_counts: dict[str, int]
    tls_major_links: dict[str, frozenset[int]]
    report: dict

    def sumo_signal_states(self, row: Mapping[int, SignalState], unknown: str = "g") -> dict[str, str]:
        """WOMD signal row (lane id → state at one step) → {tls id: state string for setRedYellowGreenState}."""
        return tls_states(row, self.signal_links, self.tls_link_counts, self.tls_major_links, unknown)


DEFAULT_CONFIG = NetworkConfig()  # frozen: one shared default is safe


def _safe_name(scenario_id: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]", "_", scenario_id) or "scenario"


def build_network(scenario: Scenario, out_dir: Path, config: NetworkConfig = DEFAULT_CONFIG) -> NetworkResult:
    """Build out_dir/<scenario id>.net.xml (plus plain XML, logs and report.json) from the scenario's lanes.

    Atomic: everything is built in a temporary folder beside out_dir and renamed into place; on failure
    nothing is left. Raises ConversionError (one line naming the scenario) for maps without usable lanes
    and netconvert failures.
    """
    out_dir = Path(out_dir)
    sid = scenario.scenario_id or "<no id>"
    if not scenario.lanes:
        raise ConversionError(f"scenario {sid}: map has no lanes")
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.", dir=out_dir.parent))
    try:
        result = _build(scenario, sid, work, out_dir, config)
        _replace_dir(work, out_dir)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    return result


def _replace_dir(src: Path, dst: Path) -> None:
    """Rename src onto dst, moving an existing dst aside first so a reader never sees a half folder."""
    old = None
    if dst.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{dst.name}.old.", dir=dst.parent))
        dst.rename(old / dst.name)
    src.rename(dst)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def _build(scenario: Scenario, sid: str, work: Path, out_dir: Path, config: NetworkConfig) -> NetworkResult:
    seconds: dict[str, float] = {}
    t0 = time.perf_counter()
    plan = plan_network(scenario, config)
    if not plan.edges:
        reasons = sorted(set(plan.dropped_lanes.values()))[:3]
        raise ConversionError(f"scenario {sid}: no usable lanes ({len(plan.dropped_lanes)} dropped: "
                              f"{'; '.join(reasons)})")
    name = _safe_name(sid)
    plain = write_plain_xml(plan, work, name)
    seconds["plan_and_xml"] = time.perf_counter() - t0
    net_path = work / f"{name}.net.xml"
    conv = run_netconvert(plain, net_path, sid, config.netconvert_options, config.netconvert_timeout_s)
    seconds["netconvert"] = conv.seconds

    t0 = time.perf_counter()
    net = read_net(net_path)
    built = built_connections(plan, net)
    carriers = lane_shapes(plan, net, built)
    gaps = shape_gaps(plan, net, carriers, built)
    links = signal_links(plan.signal_lanes, built)
    sizes, major = tls_programs(net)
    seconds["read_back_and_measure"] = time.perf_counter() - t0

    load = load_in_sumo(net_path, sid) if config.check_load else None
    if load is not None:
        seconds["sumo_load"] = load.seconds
        if load.errors:
            raise ConversionError(f"scenario {sid}: SUMO could not load the network: {load.errors[0]}")

    lane_to_sumo = {lid: tuple(_split_lane_id(x) for x in lanes) for lid, lanes in sorted(carriers.items())}
    sumo_to_lane: dict[tuple[str, int], int] = {}
    for lid, places in lane_to_sumo.items():
        for place in places:
            sumo_to_lane.setdefault(place, lid)
    report = _report(plan, net, built, carriers, gaps, links, conv.warnings, load, seconds)
    final_net = out_dir / net_path.name
    (work / "report.json").write_text(json.dumps(report, indent=1))
    return NetworkResult(final_net, lane_to_sumo, sumo_to_lane, links, sizes, major, report)


def _split_lane_id(lane_id: str) -> tuple[str, int]:
    edge, _, index = lane_id.rpartition("_")
    return edge, int(index)


def _report(plan: NetPlan, net, built, carriers, gaps, links, netconvert_warnings, load, seconds) -> dict:
    lanes_in = len(plan.graph.polylines) + len(plan.graph.dropped_lanes)
    tls_lanes_unmapped = sorted(set(plan.signal_lanes) - set(links))
    return {
        "scenario_id": plan.scenario_id,
        "womd_lanes": lanes_in,
        "dropped_lanes": {str(k): v for k, v in sorted(plan.dropped_lanes.items())},
        "dropped_lanes_pct": round(100.0 * len(plan.dropped_lanes) / lanes_in, 3) if lanes_in else 0.0,
        "dropped_links": [{"lane": a, "exit": b, "reason": why} for a, b, why in plan.dropped_links],
        **topology_figures(plan, net, carriers),
        **gap_figures(gaps, len(set(plan.graph.polylines) - set(plan.dropped_lanes)),
                      reverse_gaps(plan, net, carriers)),
        **length_figures(plan, net, carriers),
        "intersection_lanes": len(plan.intersection_lanes),
        "crossings_outside_junctions": plan.crossings_outside_junctions,
        "neighbour_sets_left_as_one_lane_edges": plan.ungrouped_neighbour_sets,
        "counts": {
            "junctions": sum(1 for n in plan.nodes if n.junction_lanes),
            "nodes": len(net.getNodes()),
            "edges": len(net.getEdges(withInternal=False)),
            "lanes": sum(len(e.getLanes()) for e in net.getEdges(withInternal=False)),
            "multi_lane_edges": sum(1 for e in net.getEdges(withInternal=False) if len(e.getLanes()) > 1),
            "connections_planned": len(plan.connections),
            "connections_built": len(built),
            "tls": len(net.getTrafficLights()),
        },
        "signal_lanes": len(plan.signal_lanes),
        "signal_lanes_without_links": tls_lanes_unmapped,
        "warnings": {"netconvert": len(netconvert_warnings), "sumo_load": len(load.warnings) if load else None},
        "netconvert_warning_samples": list(netconvert_warnings[:10]),
        "sumo_load_errors": len(load.errors) if load else None,
        "seconds": {k: round(v, 4) for k, v in seconds.items()},
    }
