"""`scorp convert`: WOMD scenarios → scenario bundles, one process per worker or one Ray task per record.

Per scenario: decode → classify agents → SUMO network → map-match vehicles to routes → write
routes, sumocfg, logged tracks, map polylines, signal table → check the log's fidelity and run
SUMO over the bundle → report.json and bundle.json. The bundle folder appears only when complete
(temporary folder, then rename); a failing scenario leaves nothing behind and the others go on.
On Ray (``pip install 'scorp-sumo[ray]'``) the tasks write straight into the output folder, so a
cluster of several machines needs that folder, and the inputs, on a filesystem they all share.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import time
from collections.abc import Callable, Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import shapely
import sumolib

from converters.agents import AgentConfig, AgentPlan, plan_agents
from converters.bundle_format import (
    FILES,
    FORMAT_NAME,
    FORMAT_VERSION,
    MANIFEST,
    folder_name,
    is_complete,
    map_arrays,
    track_arrays,
)
from converters.errors import ConversionError, RecordError
from converters.files import write_folder, write_json
from converters.geometry.boxes import box_corners
from converters.geometry.drivable import drivable_area
from converters.geometry.road_edges import RoadEdgeIndex
from converters.ray_cluster import init_ray
from converters.routes import LaneIndex, RouteConfig, RouteError, VehicleRoute, front_of, match_vehicle, routes_xml
from converters.sumo_net import NetworkConfig, NetworkResult, build_network, signal_row
from converters.sumo_net.signals import signal_program_xml
from converters.sumo_run import SumoCheck, run_scenario, sumocfg_xml
from converters.womd.decode import read_scenario
from converters.womd.tfrecord import TFRecordFile
from converters.womd.types import ObjectType, Scenario

DT = 0.1


@dataclass(frozen=True)
class ConvertConfig:
    """Options of one conversion run (network, agents and routes have configs of their own)."""

    seed: int = field(default=42, metadata={"help": "SUMO random seed written into the .sumocfg"})
    check_seconds: float = field(default=8.0, metadata={
        "help": "run SUMO over each bundle for this long from the current time as a check (0: skip)"})
    offroad_margin_m: float = field(default=0.0, metadata={
        "help": "a box corner counts as off-road when it is more than this beyond the road edge"})

    def __post_init__(self) -> None:
        if self.check_seconds < 0 or self.offroad_margin_m < 0:
            raise ValueError("ConvertConfig: check_seconds and offroad_margin_m must be >= 0")


@dataclass(frozen=True)
class Configs:
    convert: ConvertConfig = field(default_factory=ConvertConfig)
    network: NetworkConfig = field(default_factory=NetworkConfig)
    agents: AgentConfig = field(default_factory=AgentConfig)
    routes: RouteConfig = field(default_factory=RouteConfig)


@dataclass(frozen=True)
class Outcome:
    """What happened to one record: converted, skipped (complete already), invalid (bad record) or failed."""

    source: str
    record: int
    status: str
    scenario_id: str = ""
    folder: str = ""
    message: str = ""
    seconds: dict[str, float] = field(default_factory=dict)


def log_fidelity(scenario: Scenario, plans: list[AgentPlan], net: sumolib.net.Net, margin: float) -> dict:
    """Share of moving logged vehicles' valid steps with a box corner off-road, two ways."""
    t = scenario.tracks
    moving = np.array([p.moving for p in plans], bool)
    mask = t.valid & moving[:, None]
    out: dict = {"moving_vehicles": int(moving.sum()), "moving_vehicle_steps": int(mask.sum())}
    if not mask.any():
        return out
    corners = box_corners(t.x[mask], t.y[mask], t.heading[mask], t.length[mask], t.width[mask])  # (K, 4, 2)
    edges = [e.polyline for e in scenario.road_edges.values() if len(e.polyline) >= 2]
    if edges:
        sd = RoadEdgeIndex.from_polylines(edges).signed_distance(corners)  # (K, 4)
        out["offroad_pct_vs_road_edges"] = round(100.0 * float((sd.max(axis=1) > margin).mean()), 3)
    else:
        out["offroad_pct_vs_road_edges"] = None
    area = drivable_area(net)
    inside = shapely.contains_xy(area, corners[..., 0].ravel(), corners[..., 1].ravel()).reshape(-1, 4)
    out["offroad_pct_vs_sumo_lanes"] = round(100.0 * float((~inside.all(axis=1)).mean()), 3)
    return out


def sumo_check(scenario: Scenario, plans: list[AgentPlan], routes: list[VehicleRoute], run: SumoCheck) -> dict:
    """Plain SUMO's run of the bundle against the log, counting the hard cases: every routed vehicle (inserted
    or not), every moving vehicle's logged steps from the current one on (driven by SUMO or not), vehicles
    standing while their log moves. No teleport count: the run allows none (time-to-teleport -1)."""
    t, k0 = scenario.tracks, scenario.current_time_index
    sumo_of = {r.index: r.sumo_id for r in routes}
    speed = np.hypot(t.vx, t.vy)
    last = max((k for f in run.fronts.values() for k in f), default=k0)
    steps = range(k0, min(last, t.valid.shape[1] - 1) + 1)
    logged, gaps = 0, []
    for p in plans:
        if not p.moving:
            continue
        seen = run.fronts.get(sumo_of.get(p.index, ""), {})
        for k in steps:
            if t.valid[p.index, k]:
                logged += 1
                if k in seen:
                    fx, fy = front_of(t, p.index, k)
                    gaps.append(math.hypot(seen[k][0] - fx, seen[k][1] - fy))
    stuck = []
    for r in routes:
        run_steps, longest = 0, 0
        for k in steps:
            state = run.fronts.get(r.sumo_id, {}).get(k)
            standing = state is not None and state[2] < 0.1 and t.valid[r.index, k] and speed[r.index, k] > 1.0
            run_steps = run_steps + 1 if standing else 0
            longest = max(longest, run_steps)
        if longest * DT >= 2.0:
            stuck.append({"sumo_id": r.sumo_id, "standing_s": round(longest * DT, 1)})
    gap = np.array(gaps)
    return {
        "errors": list(run.errors), "warnings": run.warnings, "collisions": run.collisions,
        "teleports": "none possible (time-to-teleport -1): stuck vehicles are counted instead",
        "routed": len(routes), "never_inserted": sorted(r.sumo_id for r in routes if r.sumo_id not in run.fronts),
        "stuck_over_2s": stuck,
        "moving_vehicle_steps": logged, "sumo_driven_pct": round(100.0 * len(gaps) / logged, 2) if logged else None,
        "displacement_m": None if not gaps else {
            "median": round(float(np.median(gap)), 3), "mean": round(float(gap.mean()), 3),
            "p90": round(float(np.percentile(gap, 90)), 3), "max": round(float(gap.max()), 3)},
    }


def _signal_arrays(scenario: Scenario, network: NetworkResult) -> dict[str, np.ndarray]:
    sig = scenario.signals
    tls_ids = sorted(network.tls_link_counts)
    rows = [network.sumo_signal_states(signal_row(sig, s)) for s in range(sig.states.shape[0])]
    states = np.array([[row.get(tls, "") for tls in tls_ids] for row in rows], dtype="U256").reshape(len(rows),
                                                                                                     len(tls_ids))
    return {"lane_ids": sig.lane_ids, "states": sig.states, "observed": sig.observed,
            "stop_points": sig.stop_points, "tls_ids": np.array(tls_ids, dtype="U64"), "tls_states": states}


def convert_scenario(scenario: Scenario, out_root: Path, configs: Configs, source: str = "", record: int = 0,
                     force: bool = False) -> Outcome:
    """Convert one decoded scenario into out_root/<safe id>/; raises ConversionError naming the scenario."""
    sid = scenario.scenario_id
    name = folder_name(sid, f"{Path(source).stem or 'scenario'}-{record}")
    final = out_root / name
    if not force and is_complete(final, sid):
        return Outcome(source, record, "skipped", sid, name, "complete bundle exists (use --force to rebuild)")
    kinds = scenario.tracks.object_type
    if not np.any(kinds == ObjectType.VEHICLE):
        raise ConversionError(f"scenario {sid}: no vehicle tracks (only {scenario.tracks.num_tracks} pedestrians, "
                              "cyclists or others): nothing for SUMO to drive")
    seconds: dict[str, float] = {}

    def fill(tmp: Path) -> None:
        t0 = time.perf_counter()
        plans = plan_agents(scenario, configs.agents)
        network = build_network(scenario, tmp / "network", configs.network)
        (tmp / "network" / network.net_path.name).rename(tmp / FILES["net"])
        seconds["network"] = time.perf_counter() - t0
        seconds["netconvert"] = network.report["seconds"].get("netconvert", 0.0)

        t0 = time.perf_counter()
        net = sumolib.net.readNet(str(tmp / FILES["net"]), withInternal=False)
        lanes = LaneIndex(net)
        routes: list[VehicleRoute] = []
        reasons: dict[int, str] = {}
        for plan in plans:
            if plan.disposition != "routed":
                continue
            try:
                routes.append(match_vehicle(scenario, plan, net, lanes, configs.routes))
            except RouteError as err:
                reasons[plan.index] = str(err)
        seconds["map_matching"] = time.perf_counter() - t0

        t0 = time.perf_counter()
        by_index = {r.index: r for r in routes}
        dispositions = [("replay" if p.index in reasons else p.disposition) for p in plans]
        roles = [p.roles for p in plans]
        # A vehicle inserted by the step that starts at t stands at its departure place at t + dt: departures
        # are one step early, so that SUMO time k * dt holds the log's step k; the start is two steps early,
        # for vehicles whose log begins inside a junction (see routes_xml).
        begin = (scenario.current_time_index - 2) * DT
        end = (scenario.num_steps - 1) * DT
        (tmp / FILES["routes"]).write_text(routes_xml(routes, DT, configs.routes))
        (tmp / FILES["sumocfg"]).write_text(sumocfg_xml(FILES["net"], FILES["routes"], begin, end, DT,
                                                        configs.convert.seed, additional=FILES["signal_program"]))
        np.savez(tmp / FILES["tracks"],
                 **track_arrays(scenario, dispositions, roles, [by_index[p.index].sumo_id if p.index in by_index
                                                                else "" for p in plans]))
        np.savez(tmp / FILES["map"], **map_arrays(scenario))
        signals = _signal_arrays(scenario, network)
        np.savez(tmp / FILES["signals"], **signals)
        agents = [_agent_entry(p, dispositions[p.index], reasons.get(p.index, p.reason), by_index.get(p.index))
                  for p in plans]
        seconds["writing"] = time.perf_counter() - t0

        t0 = time.perf_counter()
        full_net = sumolib.net.readNet(str(tmp / FILES["net"]), withInternal=True, withPrograms=True)
        (tmp / FILES["signal_program"]).write_text(signal_program_xml(
            tuple(signals["tls_ids"].tolist()), signals["tls_states"], DT, full_net))
        fidelity = log_fidelity(scenario, plans, full_net, configs.convert.offroad_margin_m)
        check = None
        if configs.convert.check_seconds > 0:
            run = run_scenario(tmp / FILES["sumocfg"], begin, configs.convert.check_seconds, DT)
            if run.errors:
                raise ConversionError(f"scenario {sid}: SUMO run of the bundle failed: {run.errors[0]}")
            check = sumo_check(scenario, plans, routes, run)
        seconds["checks"] = time.perf_counter() - t0

        report = _report(scenario, plans, dispositions, reasons, routes, network, fidelity, check, seconds, source,
                         record)
        write_json(tmp / FILES["report"], report)
        write_json(tmp / MANIFEST, {
            "format": FORMAT_NAME, "version": FORMAT_VERSION, "scenario_id": sid,
            "source": {"file": source, "record": record},
            "dt": DT, "num_steps": scenario.num_steps, "current_time_index": scenario.current_time_index,
            "sumo_begin_time": begin, "end_time": end, "net_offset": [0.0, 0.0], "files": FILES,
            "agents": agents,
            "signals": {"womd_lane_to_tls_links": {str(k): [v[0], list(v[1])]
                                                   for k, v in network.signal_links.items()}},
            "lane_to_sumo": {str(k): [list(x) for x in v] for k, v in network.lane_to_sumo.items()},
            "configs": {"convert": asdict(configs.convert), "network": asdict(configs.network),
                        "agents": asdict(configs.agents), "routes": asdict(configs.routes)},
        })

    write_folder(final, fill)
    return Outcome(source, record, "converted", sid, name, "", {k: round(v, 4) for k, v in seconds.items()})


def _agent_entry(plan: AgentPlan, disposition: str, reason: str, route: VehicleRoute | None) -> dict:
    entry = {"track_id": plan.track_id, "index": plan.index, "object_type": ObjectType(plan.object_type).name.lower()
             if plan.object_type in ObjectType._value2member_map_ else str(plan.object_type),
             "roles": list(plan.roles), "disposition": disposition, "reason": reason,
             "depart_step": plan.depart_step, "moving": plan.moving}
    if route is not None:
        entry.update(sumo_id=route.sumo_id, route=list(route.edges), logged_edges=route.logged_edges,
                     depart_step=route.depart_step,
                     depart_lane=route.depart_lane, depart_pos=round(route.depart_pos, 3),
                     depart_speed=round(route.depart_speed, 3), inside_junction=route.inside_junction)
    return entry


def _report(scenario, plans, dispositions, reasons, routes, network, fidelity, check, seconds, source, record):
    moving = [p for p in plans if p.moving]
    routed_ids = {r.index for r in routes}
    moving_routed = sum(p.index in routed_ids for p in moving)
    full = {r.index for r in routes if r.logged_edges == r.visited_edges}
    moving_full = sum(p.index in full for p in moving)
    counts: dict[str, int] = {}
    for d in dispositions:
        counts[d] = counts.get(d, 0) + 1
    return {
        "scenario_id": scenario.scenario_id, "source": source, "record": record,
        "agents": {
            "counts": counts,
            "moving_vehicles": len(moving),
            "moving_vehicles_routed": moving_routed,
            "moving_routed_pct": round(100.0 * moving_routed / len(moving), 2) if moving else None,
            # Routes that follow the whole logged path; the others follow it up to a lane change
            # SUMO has no connection for, then go on from there.
            "moving_vehicles_routed_full_path": moving_full,
            "moving_routed_full_path_pct": round(100.0 * moving_full / len(moving), 2) if moving else None,
            "routes_cut_short": [
                {"track_id": r.track_id, "follows_edges": r.logged_edges, "log_visits": r.visited_edges}
                for r in routes if r.index not in full],
            "not_routed": [{"track_id": plans[i].track_id, "reason": why} for i, why in sorted(reasons.items())],
            # Every moving vehicle (moves more than 1 m in the log, wherever) that SUMO does not drive, and why.
            "moving_not_routed": [{"track_id": p.track_id, "disposition": d, "reason": reasons.get(p.index, p.reason)}
                                  for p, d in zip(plans, dispositions, strict=True)
                                  if p.moving and p.index not in routed_ids],
            "not_simulated": [{"track_id": p.track_id, "disposition": d, "reason": p.reason}
                              for p, d in zip(plans, dispositions, strict=True) if d in ("replay", "parked", "absent")
                              and p.index not in reasons],
        },
        "sumo_check": check,
        "log_fidelity": fidelity,
        "network": network.report,
        "decode_issues": list(scenario.issues),
        "seconds": {k: round(v, 4) for k, v in seconds.items()},
    }


def jobs(paths: list[Path]) -> Iterator[tuple[str, int] | Outcome]:
    """(file, record index) per record; an Outcome for files whose framing is broken."""
    for path in paths:
        try:
            count = len(TFRecordFile(path))
        except (RecordError, OSError) as err:
            yield Outcome(str(path), -1, "invalid", message=str(err))
            continue
        for i in range(count):
            yield str(path), i


def convert_record(source: str, record: int, out_root: Path, configs: Configs, force: bool,
                   base: str | None = None) -> Outcome:
    """Worker entry point: decode one record and convert it; every failure becomes an Outcome. A relative
    ``source`` is read from folder ``base`` when given (a Ray task's working folder is not the caller's)."""
    t0 = time.perf_counter()
    try:
        scenario = read_scenario(Path(base, source) if base else source, record)
    except RecordError as err:
        return Outcome(source, record, "invalid", message=str(err))
    decode_s = time.perf_counter() - t0
    try:
        outcome = convert_scenario(scenario, out_root, configs, source, record, force)
    except ConversionError as err:
        return Outcome(source, record, "failed", scenario.scenario_id, message=str(err))
    except Exception as err:
        return Outcome(source, record, "failed", scenario.scenario_id,
                       message=f"scenario {scenario.scenario_id}: {type(err).__name__}: {err}")
    return Outcome(**{**asdict(outcome), "seconds": {"decode": round(decode_s, 4), **outcome.seconds}})


def convert_all(paths: list[Path], out_root: Path, configs: Configs, workers: int | None = 1,
                force: bool = False, use_ray: bool = False, ray_address: str | None = None) -> Iterator[Outcome]:
    """Convert every record of ``paths``; yields outcomes as they finish.

    One process per worker, or with ``use_ray`` (implied by ``ray_address``) one Ray task per record on the
    cluster at ``ray_address`` (a local one when None and RAY_ADDRESS is unset); there ``workers`` caps the
    records in flight (None: twice the cluster's CPUs). Ray tasks write their bundles straight into
    ``out_root``: on several machines it must be on a filesystem they share, as must the inputs.
    """
    out_root = Path(out_root)
    work = list(jobs(paths))
    if use_ray or ray_address is not None:
        yield from convert_on_ray(work, out_root, configs, force, init_ray(ray_address), workers)
        return
    if workers is None or workers <= 1:
        for job in work:
            yield job if isinstance(job, Outcome) else convert_record(*job, out_root, configs, force)
        return
    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = {}
        for job in work:
            if isinstance(job, Outcome):
                yield job
            else:
                futures[pool.submit(convert_record, *job, out_root, configs, force)] = job
        for future in as_completed(futures):
            source, record = futures[future]
            try:
                yield future.result()
            except Exception as err:
                yield Outcome(source, record, "failed", message=f"{source}: record {record}: worker died ({err})")


def convert_on_ray(work: list[tuple[str, int] | Outcome], out_root: Path, configs: Configs, force: bool, ray,
                   in_flight: int | None = None,
                   task: Callable[..., Outcome] = convert_record) -> Iterator[Outcome]:
    """``jobs()``'s work as one Ray task per record (``task(source, record, out_root, configs, force, base)``,
    one CPU each, not retried), at most ``in_flight`` at once (None: twice the cluster's CPUs). A task that
    dies or raises becomes a failed Outcome; closing the iterator early cancels the tasks still pending."""
    remote = ray.remote(num_cpus=1, max_retries=0)(task)
    out_root, base = out_root.resolve(), os.getcwd()
    configs_ref = ray.put(configs)
    if in_flight is None:
        in_flight = 2 * max(1, int(ray.cluster_resources().get("CPU", 1)))
    pending: dict = {}
    todo = iter(work)
    try:
        while True:
            for job in todo:
                if isinstance(job, Outcome):
                    yield job
                    continue
                pending[remote.remote(*job, out_root, configs_ref, force, base)] = job
                if len(pending) >= max(1, in_flight):
                    break
            if not pending:
                return
            (done,), _ = ray.wait(list(pending), num_returns=1)
            source, record = pending.pop(done)
            try:
                yield ray.get(done)
            except ray.exceptions.RayError as err:
                what = "raised" if isinstance(err, ray.exceptions.RayTaskError) else "died"
                yield Outcome(source, record, "failed", message=f"{source}: record {record}: Ray task {what} "
                                                                f"({_first_line(err)})")
    finally:  # a running task is interrupted, not killed, so that it removes its temporary folder
        for ref in pending:
            with contextlib.suppress(Exception):  # Ray may be shut down already
                ray.cancel(ref)


def _first_line(err: BaseException) -> str:
    cause = getattr(err, "cause", None)  # a RayTaskError wraps what the task raised, traceback and all
    if isinstance(cause, BaseException):
        err = cause
    text = next((line.strip() for line in str(err).splitlines() if line.strip()), "")
    return f"{type(err).__name__}: {text}" if text else type(err).__name__


def summary_line(outcomes: list[Outcome]) -> str:
    counts = {s: sum(o.status == s for o in outcomes) for s in ("converted", "skipped", "invalid", "failed")}
    return ", ".join(f"{n} {s}" for s, n in counts.items())


def outcome_json(outcome: Outcome) -> str:
    return json.dumps(asdict(outcome))
