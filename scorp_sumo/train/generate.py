"""`scorp generate`: demonstrations from plain SUMO scenarios, recorded as scenario bundles.

SUMO drives a .sumocfg (the bundled `networks/sumo/*/*.sumocfg` or any other) with varied demand
(SUMO's ``--scale`` on the flows) and seeds. After a warm-up, windows of 9.1 s (11 steps of past
incl. the current one, 80 future steps, 0.1 s) of every vehicle are cut from the run and written
as bundles in the format of `scorp convert` (loadable with `scorp_sumo.bundle.load_bundle`).

Replay: a generated bundle holds SUMO's saved state at the window's current step (``state.xml``,
flows and light states removed, its times shifted by ``load-state.offset`` so that SUMO time k * dt
holds window step k), a routes file with the vehicles that enter later, each departing one step
before its first recorded step at its recorded lane, position and speed, and a signal program that
replays the recorded light states. `CoSim.reset()` on a generated bundle therefore finds every
vehicle exactly where the recording has it at the current step (junction interiors included).
"""

from __future__ import annotations

import argparse
import re
import shutil
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np
import sumolib

from converters.bundle_format import (
    DISPOSITIONS,
    FILES,
    FORMAT_NAME,
    FORMAT_VERSION,
    MANIFEST,
    MAP_KINDS,
)
from converters.files import MARKER, claim_folder, write_folder, write_json
from converters.sumo_net.signals import signal_program_xml
from converters.sumo_run import sumocfg_xml
from scorp_sumo.config import add_config_arguments, config_from_args
from scorp_sumo.sim.cosim import SimConfig
from scorp_sumo.sim.selection import parse_cav_classes

STATE_FILE = "state.xml"
TOOL = "scorp generate"  # the name in OUT/config.json: only scorp generate adds bundles there
_VEHICLE = 1  # WOMD ObjectType.VEHICLE
# Flows are removed (the recorded vehicles are all there is), and so are the lights' states: the bundle's
# signal program replays the recorded ones.
_DROPPED_STATE = re.compile(r"\s*<(?:flowState|tlLogic)\b[^>]*/>")
_ROUTE_DEF = re.compile(r'<route id="([^"]+)"')
_VEHICLE_ROUTE = re.compile(r'<vehicle\b[^>]*?\sroute="([^"]+)"')


@dataclass(frozen=True)
class GenerateConfig:
    """How demonstrations are generated; every field is a `scorp generate` option."""

    windows: int = field(default=100, metadata={"help": "windows (bundles) to write in total"})
    windows_per_run: int = field(default=10, metadata={"help": "windows cut from one SUMO run"})
    seed: int = field(default=0, metadata={"help": "seed of the first run (run r uses seed + r)"})
    scales: tuple[float, ...] = field(default=(0.6, 1.0, 1.5), metadata={
        "help": "demand factors (SUMO --scale), cycled over runs after each pass over the scenarios"})
    warmup_s: float = field(default=40.0, metadata={"help": "simulated seconds before the first window"})
    stride_s: float = field(default=6.0, metadata={"help": "seconds between the starts of consecutive windows"})
    past_steps: int = field(default=11, metadata={"help": "steps of past per window, the current one included"})
    future_steps: int = field(default=80, metadata={"help": "future steps per window"})
    dt: float = field(default=0.1, metadata={"help": "step length (s)"})
    num_predict: int = field(default=3, metadata={"help": "tracks_to_predict besides the SDC (nearest to it)"})
    role_classes: str = field(default=SimConfig.cav_classes, metadata={
        "help": "SUMO vehicle classes the SDC and tracks_to_predict are chosen from, comma-separated, or all: by "
                "default the co-simulation's default CAV classes, so that evaluating a window controls its roles"})
    workers: int = field(default=1, metadata={"help": "SUMO runs in parallel (one process each)"})

    def __post_init__(self) -> None:
        for name in ("windows", "windows_per_run", "past_steps", "future_steps", "workers"):
            if getattr(self, name) < 1:
                raise ValueError(f"GenerateConfig.{name} must be >= 1, got {getattr(self, name)}")
        if not self.scales or min(self.scales) <= 0:
            raise ValueError("GenerateConfig.scales must be positive")
        if self.warmup_s < 0 or self.stride_s <= 0 or self.dt <= 0 or self.num_predict < 0:
            raise ValueError("GenerateConfig: warmup_s >= 0, stride_s > 0, dt > 0, num_predict >= 0")
        parse_cav_classes(self.role_classes)  # a clear error for an unknown class

    @property
    def window_steps(self) -> int:
        return self.past_steps + self.future_steps


@dataclass(frozen=True)
class RunJob:
    """One SUMO run: its scenario, seed, demand factor and the windows it writes."""

    index: int
    sumocfg: str
    seed: int
    scale: float
    windows: int


def plan_runs(scenarios: list[Path], config: GenerateConfig) -> list[RunJob]:
    """Runs cycling over scenarios, then scales, with seeds seed, seed + 1, ...; windows split evenly."""
    jobs, left, r = [], config.windows, 0
    while left > 0:
        n = min(config.windows_per_run, left)
        scale = config.scales[(r // len(scenarios)) % len(config.scales)]
        jobs.append(RunJob(r, str(scenarios[r % len(scenarios)]), config.seed + r, float(scale), n))
        left -= n
        r += 1
    return jobs


def bundle_name(job: RunJob, window: int) -> str:
    return f"{Path(job.sumocfg).stem}-s{job.seed}-x{job.scale:g}-w{window:03d}"


@dataclass
class _Track:
    """What was recorded of one vehicle: per recorded step, and how it entered."""

    sumo_id: str
    first: int  # recorded step of its first appearance
    length: float
    width: float
    height: float
    speed_factor: float
    vclass: str  # its SUMO vehicle class
    lane_index: int  # at its first appearance
    lane_pos: float
    route: tuple[str, ...]  # remaining route edges at its first appearance
    rows: dict[int, tuple[float, float, float, float]] = field(default_factory=dict)  # step → x, y, heading, speed


def _net_file(sumocfg: Path) -> Path:
    import sumolib

    nets = list(sumolib.xml.parse(str(sumocfg), "net-file"))
    if not nets:
        raise ValueError(f"{sumocfg}: the .sumocfg names no net-file")
    return sumocfg.parent / nets[0].value


def run_job(job: RunJob, out_root: str, config: GenerateConfig) -> list[str]:
    """Run SUMO once and write ``job.windows`` bundles; returns their folder names (worker entry point)."""
    import libsumo

    from scorp_sumo.sim.poses import from_sumo

    sumocfg = Path(job.sumocfg)
    dt, total = config.dt, config.window_steps
    starts = [config.warmup_s + w * config.stride_s for w in range(job.windows)]  # window start times (s)
    first_step = round(starts[0] / dt)
    last_step = round(starts[-1] / dt) + total - 1
    current = {round(t / dt) + config.past_steps - 1: w for w, t in enumerate(starts)}  # absolute step → window
    tmp = Path(tempfile.mkdtemp(prefix="scorp-generate-"))
    tracks: dict[str, _Track] = {}
    signals: dict[int, dict[str, str]] = {}
    routes: dict[int, dict[str, tuple[str, ...]]] = {}  # window → route id → edges, as saved with its state
    try:
        libsumo.start(["sumo", "-c", str(sumocfg), "--seed", str(job.seed), "--scale", f"{job.scale}",
                       "--step-length", f"{dt}", "--begin", "0", "--end", f"{(last_step + 1) * dt:.2f}",
                       "--time-to-teleport", "-1", "--no-step-log", "true", "--no-warnings", "true",
                       "--duration-log.disable", "true", "--save-state.rng", "true",
                       "--save-state.precision", "6"])
        tls_ids = libsumo.trafficlight.getIDList()
        while (step := round(libsumo.simulation.getTime() / dt)) <= last_step:
            if step >= first_step:
                _record(libsumo, from_sumo, tracks, step)
                signals[step] = {t: libsumo.trafficlight.getRedYellowGreenState(t) for t in tls_ids}
            if step in current:
                libsumo.simulation.saveState(str(tmp / f"state-{current[step]}.xml"))
                routes[current[step]] = {libsumo.vehicle.getRouteID(v): tuple(libsumo.vehicle.getRoute(v))
                                         for v in (*libsumo.vehicle.getIDList(),
                                                   *libsumo.simulation.getPendingVehicles())}
            libsumo.simulationStep()
        libsumo.close()
        net = _net_file(sumocfg)
        lanes = _lane_polylines(net)
        names = []
        for w, t0 in enumerate(starts):
            name = bundle_name(job, w)
            window = _Window(job, w, round(t0 / dt), config, tracks, signals, tuple(tls_ids))
            if window.sdc < 0:
                continue  # nobody stays through the window
            state = complete_routes(tmp / f"state-{w}.xml", routes[w])
            write_folder(Path(out_root) / name,
                             lambda folder, window=window, state=state: window.write(folder, net, lanes, state))
            names.append(name)
        return names
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def complete_routes(state: Path, routes: dict[str, tuple[str, ...]]) -> str:
    """The saved state's text with the route definitions SUMO left out, flows and light states removed.

    With ``--scale`` > 1 a copy of a vehicle ("21.1") shares its original's route ("!21"); once the original
    has arrived SUMO (1.28) saves the copy but not the route, and loading the state then fails ("The route
    '!21' for vehicle '21.1' is not known"). ``routes`` (route id → edges of the vehicles at the save) fills
    them in; a route neither saved nor known raises ValueError naming the file."""
    text = _DROPPED_STATE.sub("", state.read_text())
    missing = sorted(set(_VEHICLE_ROUTE.findall(text)) - set(_ROUTE_DEF.findall(text)))
    unknown = [r for r in missing if r not in routes]
    if unknown:
        raise ValueError(f"{state}: the saved state refers to routes {unknown} that neither it nor SUMO defines")
    at = text.find("<route ") if "<route " in text else text.find("<vehicle ")
    added = "".join(f'<route id={quoteattr(r)} state="0" edges={quoteattr(" ".join(routes[r]))}/>\n    '
                    for r in missing)
    return text[:at] + added + text[at:]


def _record(libsumo, from_sumo, tracks: dict[str, _Track], step: int) -> None:
    for vid in libsumo.vehicle.getIDList():
        track = tracks.get(vid)
        if track is None:
            vtype = libsumo.vehicle.getTypeID(vid)
            route = libsumo.vehicle.getRoute(vid)
            track = tracks[vid] = _Track(
                vid, step, libsumo.vehicle.getLength(vid), libsumo.vehicle.getWidth(vid),
                libsumo.vehicletype.getHeight(vtype), libsumo.vehicle.getSpeedFactor(vid),
                libsumo.vehicle.getVehicleClass(vid), libsumo.vehicle.getLaneIndex(vid),
                libsumo.vehicle.getLanePosition(vid),
                tuple(route[libsumo.vehicle.getRouteIndex(vid):]))
        fx, fy = libsumo.vehicle.getPosition(vid)
        x, y, h = from_sumo(fx, fy, libsumo.vehicle.getAngle(vid), track.length)
        track.rows[step] = (float(x), float(y), float(h), libsumo.vehicle.getSpeed(vid))


def _lane_polylines(net: Path) -> list[tuple[int, np.ndarray, float]]:
    """(index, points (P, 3), speed limit m/s) of every normal vehicle lane of the network."""
    import sumolib

    out = []
    for edge in sumolib.net.readNet(str(net), withInternal=False).getEdges():
        for lane in edge.getLanes():
            if lane.allows("passenger"):
                shape = np.asarray(lane.getShape(True), np.float64)
                shape = np.c_[shape, np.zeros(len(shape))] if shape.shape[1] == 2 else shape
                out.append((len(out), shape, lane.getSpeed()))
    return out


class _Window:
    """One recorded window: tracks (N, S) in window steps 0..S-1, current step past_steps - 1."""

    def __init__(self, job: RunJob, window: int, start: int, config: GenerateConfig, tracks: dict[str, _Track],
                 signals: dict[int, dict[str, str]], tls_ids: tuple[str, ...]) -> None:
        self.job, self.window, self.start, self.config, self.tls_ids = job, window, start, config, tls_ids
        s, k = config.window_steps, config.past_steps - 1
        self.current = k
        steps = range(start, start + s)
        self.tracks = [t for t in tracks.values() if any(a in t.rows for a in steps)]
        n = len(self.tracks)
        self.state = np.zeros((n, s, 4))
        self.valid = np.zeros((n, s), bool)
        for i, t in enumerate(self.tracks):
            for j, a in enumerate(steps):
                if a in t.rows:
                    self.state[i, j], self.valid[i, j] = t.rows[a], True
        self.signals = np.array([[signals[a].get(tl, "") for tl in tls_ids] for a in steps], dtype="U256"
                                ).reshape(s, len(tls_ids))
        self.first = np.array([t.first - start for t in self.tracks], np.int64)  # may be < 0
        # Roles: the SDC stays throughout (moving preferred, picked by the seed); tracks_to_predict: the
        # SDC and the nearest other vehicles that stay throughout; all of them of the role classes.
        rng = np.random.default_rng([job.seed, window])
        allowed = parse_cav_classes(config.role_classes)
        eligible = np.array([allowed is None or t.vclass in allowed for t in self.tracks], bool).reshape(n)
        stays = np.flatnonzero(self.valid.all(axis=1) & eligible)
        moving = stays[np.hypot(*(self.state[stays, -1, :2] - self.state[stays, k, :2]).T) > 5.0]
        pool = moving if moving.size else stays
        self.sdc = int(rng.choice(pool)) if pool.size else -1
        self.predict = np.zeros(n, bool)
        if self.sdc >= 0:
            d = np.hypot(*(self.state[stays, k, :2] - self.state[self.sdc, k, :2]).T)
            near = stays[np.argsort(d, kind="stable")]
            self.predict[near[: config.num_predict + 1]] = True

    @property
    def time_offset(self) -> float:
        """SUMO time of window step k minus the recording's SUMO time of that step."""
        return -self.start * self.config.dt

    def write(self, folder: Path, net: Path, lanes: list[tuple[int, np.ndarray, float]], state: str) -> None:
        """Write the bundle into ``folder``; ``state``: the text of its state.xml (`complete_routes`)."""
        cfg, job, n = self.config, self.job, len(self.tracks)
        dt, s, k = cfg.dt, cfg.window_steps, self.current
        shutil.copyfile(net, folder / FILES["net"])
        (folder / STATE_FILE).write_text(state)
        (folder / FILES["signal_program"]).write_text(signal_program_xml(
            self.tls_ids, self.signals, dt, sumolib.net.readNet(str(net), withPrograms=True)))
        later = [i for i in range(n) if self.first[i] > k]
        (folder / FILES["routes"]).write_text(self._routes_xml(later))
        # Starts at the current step from the saved state (times shifted by the recording's offset).
        (folder / FILES["sumocfg"]).write_text(sumocfg_xml(
            FILES["net"], FILES["routes"], k * dt, (s - 1) * dt, dt, job.seed, load_state=STATE_FILE,
            state_offset=self.time_offset, additional=FILES["signal_program"],
            comment=f"demand factor of the recorded run: {job.scale:g} (the saved state holds its vehicles)"))
        sdc = np.arange(n) == self.sdc
        heading = self.state[..., 2]
        speed = self.state[..., 3]
        lengths = np.array([t.length for t in self.tracks], np.float32)
        widths = np.array([t.width for t in self.tracks], np.float32)
        heights = np.array([t.height for t in self.tracks], np.float32)
        np.savez(folder / FILES["tracks"],
                 ids=np.arange(n, dtype=np.int64), object_type=np.full(n, _VEHICLE, np.int8),
                 x=self.state[..., 0], y=self.state[..., 1], z=np.zeros((n, s)),
                 heading=heading.astype(np.float32), vx=(speed * np.cos(heading)).astype(np.float32),
                 vy=(speed * np.sin(heading)).astype(np.float32),
                 length=np.repeat(lengths[:, None], s, 1), width=np.repeat(widths[:, None], s, 1),
                 height=np.repeat(heights[:, None], s, 1), valid=self.valid,
                 disposition=np.full(n, DISPOSITIONS.index("routed"), np.int8), is_sdc=sdc,
                 to_predict=self.predict, of_interest=np.zeros(n, bool),
                 sumo_id=np.array([t.sumo_id for t in self.tracks], dtype="U64"),
                 timestamps=np.arange(s) * dt)
        np.savez(folder / FILES["map"],
                 kind=np.full(len(lanes), MAP_KINDS.index("lane"), np.int8),
                 feature_id=np.array([i for i, _, _ in lanes], np.int64),
                 type=np.full(len(lanes), 2, np.int8),  # WOMD LaneType SURFACE_STREET
                 speed_limit_mph=np.array([v / 0.44704 for *_, v in lanes], np.float32),
                 offsets=np.concatenate([[0], np.cumsum([len(p) for _, p, _ in lanes])]).astype(np.int64),
                 points=np.concatenate([p for _, p, _ in lanes]) if lanes else np.zeros((0, 3)))
        np.savez(folder / FILES["signals"], lane_ids=np.zeros(0, np.int64), states=np.zeros((s, 0), np.int8),
                 observed=np.zeros((s, 0), bool), stop_points=np.zeros((0, 3)),
                 tls_ids=np.array(self.tls_ids, dtype="U64"), tls_states=self.signals)
        moved = [bool(np.ptp(self.state[i, self.valid[i], :2], axis=0).max() > 1.0) if self.valid[i].any()
                 else False for i in range(n)]
        agents = [{"track_id": i, "index": i, "object_type": "vehicle",
                   "roles": [r for r, on in (("sdc", sdc[i]), ("tracks_to_predict", self.predict[i])) if on],
                   "disposition": "routed", "reason": "", "depart_step": int(max(self.first[i], 0)),
                   "moving": moved[i], "sumo_id": t.sumo_id, "route": list(t.route)}
                  for i, t in enumerate(self.tracks)]
        source = {"file": job.sumocfg, "window": self.window, "seed": job.seed, "scale": job.scale,
                  "start_time": self.start * dt}
        name = bundle_name(job, self.window)  # ``folder`` is the temporary name it is written under
        write_json(folder / FILES["report"], {
            "scenario_id": name, "source": source, "generated": True,
            "vehicles": n, "present_at_current": int(self.valid[:, k].sum()), "entering_later": len(later),
            "replay": f"{STATE_FILE} (SUMO state at the current step, flows removed) + {FILES['routes']}"})
        write_json(folder / MANIFEST, {
            "format": FORMAT_NAME, "version": FORMAT_VERSION, "scenario_id": name,
            "source": source, "dt": dt, "num_steps": s, "current_time_index": k,
            "sumo_begin_time": k * dt, "end_time": (s - 1) * dt, "net_offset": [0.0, 0.0],
            "files": {**FILES, "state": STATE_FILE}, "agents": agents, "signals": {}, "lane_to_sumo": {},
            "configs": {"generate": asdict(cfg)}})

    def _routes_xml(self, later: list[int]) -> str:
        """Vehicles that enter after the current step: one step early, where and how fast they entered, whatever
        stands near (insertionChecks none), as in converted bundles."""
        dt = self.config.dt
        lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>"]
        for i in later:
            t = self.tracks[i]
            lines.append(f'    <vType id={quoteattr(t.sumo_id + "_type")} vClass="passenger" length="{t.length:.2f}" '
                         f'width="{t.width:.2f}" minGap="2.5" sigma="0" speedFactor="{t.speed_factor:.4f}" '
                         'speedDev="0"/>')
        for i in sorted(later, key=lambda i: (self.first[i], self.tracks[i].sumo_id)):
            t = self.tracks[i]
            speed = t.rows[t.first][3]
            lines.append(f'    <vehicle id={quoteattr(t.sumo_id)} type={quoteattr(t.sumo_id + "_type")} '
                         f'depart="{(self.first[i] - 1) * dt:.2f}" departLane="{t.lane_index}" '
                         f'departPos="{t.lane_pos:.3f}" departSpeed="{speed:.3f}" insertionChecks="none">')
            lines.append(f'        <route edges="{" ".join(t.route)}"/>')
            lines.append("    </vehicle>")
        lines.append("</routes>")
        return "\n".join(lines) + "\n"


def generate(scenarios: list[Path], out: Path, config: GenerateConfig, progress: bool = True) -> list[str]:
    """Write ``config.windows`` bundles (fewer where a window has no vehicle staying throughout) under ``out``,
    a folder of scorp generate's (`claim_folder`: one holding anything else is refused, before SUMO runs)."""
    from tqdm import tqdm

    missing = [p for p in scenarios if not p.is_file()]
    if missing:
        raise FileNotFoundError(f"{missing[0]}: no such .sumocfg")
    jobs = plan_runs(scenarios, config)
    out = claim_folder(out, TOOL)
    write_json(out / MARKER, {"tool": TOOL, "config": asdict(config)})
    names: list[str] = []
    with tqdm(total=sum(j.windows for j in jobs), unit="window", desc="generate", disable=not progress or None,
              file=sys.stderr) as bar:
        if config.workers <= 1:
            for job in jobs:
                names += run_job(job, str(out), config)
                bar.update(job.windows)
        else:
            with ProcessPoolExecutor(max_workers=config.workers) as pool:
                futures = {pool.submit(run_job, job, str(out), config): job for job in jobs}
                for future in as_completed(futures):
                    names += future.result()
                    bar.update(futures[future].windows)
    return sorted(names)


def _cmd_generate(args: argparse.Namespace) -> int:
    config = config_from_args(GenerateConfig, args)
    names = generate([Path(p) for p in args.scenarios], args.out, config)
    skipped = sum(j.windows for j in plan_runs([Path(p) for p in args.scenarios], config)) - len(names)
    extra = f" ({skipped} windows without a vehicle staying throughout skipped)" if skipped else ""
    print(f"{len(names)} bundles{extra} -> {args.out}")
    return 0 if names else 1


def add_generate_parser(sub: argparse._SubParsersAction, text: str) -> None:
    p = sub.add_parser("generate", help=text,
                       description="Let SUMO drive .sumocfg scenarios with varied demand (--scales) and seeds and "
                                   "record 9.1 s windows of all vehicles as scenario bundles under --out (the "
                                   "format of `scorp convert`; CoSim replays them from the current step).")
    p.add_argument("scenarios", nargs="+", help=".sumocfg files, e.g. networks/sumo/*/*.sumocfg")
    p.add_argument("--out", type=Path, required=True,
                   help="folder that receives one bundle folder per window: a new or empty one, or one scorp "
                        "generate wrote")
    add_config_arguments(p, GenerateConfig)
    p.set_defaults(func=_cmd_generate)


__all__ = ["GenerateConfig", "RunJob", "add_generate_parser", "generate", "plan_runs", "run_job"]
