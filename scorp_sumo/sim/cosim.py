"""One libsumo co-simulation: SUMO drives the background, the planner's CAVs follow planned states.

libsumo runs ONE simulation per process (a second `start` silently discards the first), so a
`CoSim` owns the process's simulation; parallel episodes go through `scorp_sumo.sim.workers`.

Time: SUMO time t holds log step round(t / dt). Every step, in order: CAVs are placed at their
planned pose for the end of the step (moveToXY: the exact position, on or off the road, SUMO's own
speed and lane-change logic off), the log's replayed agents at their logged pose, SUMO steps, and the
new state is read back with plain getters. A bundle's lights replay their logged states by themselves
(its signal program), as they do in plain sumo.

Branching (`branch`) runs each candidate in a child forked from this process (`scorp_sumo.sim.fork`),
the one way to continue a SUMO simulation exactly, whatever its randomness; this process's
simulation is never touched by it.
"""

from __future__ import annotations

import contextlib
import itertools
import math
import shutil
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import libsumo
import numpy as np
import shapely
import sumolib

from scorp_sumo.roadmap import RoadMap
from scorp_sumo.scene_arrays import AgentArrays
from scorp_sumo.sim.background import BACKGROUNDS, LogGuidance
from scorp_sumo.sim.fork import ForkError, available_cpus, fork_map
from scorp_sumo.sim.poses import from_sumo, to_sumo
from scorp_sumo.sim.replay import LogReplay
from scorp_sumo.sim.selection import CAV_SELECTIONS, choose_cavs, parse_cav_classes
from scorp_sumo.sim.source import ScenarioSource
from scorp_sumo.sim.sumo_log import SimulationError, SumoLog

# moveToXY keepRoute bits: 1 keep the route, 2 exact position (may leave the lane), 4 map onto route
# lanes only. With 2 alone, a CAV inside a junction can be mapped onto another approach's internal
# lane and get its route rewritten; 7 places CAVs exactly (a CAV far from its lanes is placed off the
# network there) while the lane they count on stays one of their route, so followers and foes see them.
_KEEP_ROUTE = 7
_VCLASS_KIND = {"pedestrian": 1, "bicycle": 2}
_PEDESTRIAN = 1
SOURCES = ("cav", "sumo", "replay")  # Snapshot.source: 0 CAV, 1 driven by SUMO (vehicle or person), 2 log replay
PERSON_PREFIX = "person:"  # SUMO's persons and vehicles have separate id spaces
_SUMO_ERRORS = (libsumo.TraCIException, libsumo.FatalTraCIError)

__all__ = ["SOURCES", "BranchResult", "CoSim", "ScenarioSource", "SimConfig", "SimulationError", "Snapshot"]


@dataclass(frozen=True)
class SimConfig:
    """How a co-simulation runs; every field is a CLI option of the commands that simulate."""

    step_length: float = field(default=0.1, metadata={"help": "simulation step (s); the planner's dt"})
    seed: int = field(default=42, metadata={"help": "SUMO random seed (reset(seed=...) overrides it)"})
    cav_selection: str = field(default="roles", metadata={
        "help": "which vehicles the planner controls: roles (SDC, tracks_to_predict, objects_of_interest), sdc, "
                "nearest (--num-cavs nearest the SDC, or the network centre), radius (within --cav-radius-m of the "
                "same), all; on a plain .sumocfg (no roles) roles and sdc mean nearest. Except for --cavs, at "
                "least one vehicle is left to SUMO"})
    num_cavs: int = field(default=4, metadata={"help": "how many CAVs --cav-selection nearest picks"})
    cav_radius_m: float = field(default=40.0, metadata={"help": "radius for --cav-selection radius"})
    cavs: str = field(default="", metadata={
        "help": "comma-separated SUMO vehicle ids to control instead of --cav-selection (those present at the start)"})
    max_cavs: int = field(default=32, metadata={"help": "at most this many CAVs (the planner's N_a)"})
    cav_classes: str = field(default="passenger", metadata={
        "help": "SUMO vehicle classes the CAVs are chosen from, comma-separated (e.g. passenger,truck,bicycle), "
                "or all; each CAV is scored off-road against the lanes of its own class. --cavs is not filtered"})
    area_radius_m: float = field(default=120.0, metadata={
        "help": "background agents within this distance of any CAV are part of the reported state"})
    start_time: float = field(default=20.0, metadata={
        "help": "plain SUMO scenarios: simulation time (s) at which CAVs are chosen and the episode starts"})
    episode_seconds: float = field(default=8.0, metadata={"help": "closed-loop episode length (s)"})
    background: str = field(default="log", metadata={
        "help": "what the routed vehicles of a converted bundle do: log (SUMO drives them along their logged "
                "speeds and lanes, reacting to the CAVs), sumo (SUMO's own drivers), replay (the log, reacting "
                "to nothing); a plain .sumocfg has no log: sumo"})
    match_threshold_m: float = field(default=100.0, metadata={
        "help": "a CAV planned farther than this from every lane has left the network: it is removed from SUMO "
                "and reported lost (closer, it is placed exactly where planned, on or off the road)"})
    branch_workers: int = field(default=0, metadata={
        "help": "branch candidates simulated at once, each in a forked copy of the simulation (0: one per CPU)"})
    log_dir: str = field(default="", metadata={"help": "folder for SUMO's episode log (default: a temp folder)"})
    polyline_points: int = field(default=30, metadata={
        "help": "points per map polyline of the road map (the planner preset's M_w)"})

    def __post_init__(self) -> None:
        if self.step_length <= 0 or self.episode_seconds <= 0:
            raise ValueError("SimConfig: step_length and episode_seconds must be > 0")
        if self.background not in BACKGROUNDS:
            raise ValueError(f"SimConfig.background must be one of {BACKGROUNDS}, got {self.background!r}")
        if self.cav_selection not in CAV_SELECTIONS:
            raise ValueError(f"SimConfig.cav_selection must be one of {CAV_SELECTIONS}, got {self.cav_selection!r}")
        parse_cav_classes(self.cav_classes)  # a clear error for an unknown class
        if self.polyline_points < 2:
            raise ValueError(f"SimConfig.polyline_points must be >= 2, got {self.polyline_points}")
        if self.max_cavs < 1 or self.num_cavs < 1 or self.cav_radius_m <= 0 or self.area_radius_m <= 0:
            raise ValueError("SimConfig: max_cavs and num_cavs >= 1, cav_radius_m and area_radius_m > 0")
        if self.start_time < 0 or self.match_threshold_m <= 0 or self.branch_workers < 0:
            raise ValueError("SimConfig: start_time >= 0, match_threshold_m > 0, branch_workers >= 0")

    @property
    def episode_steps(self) -> int:
        return round(self.episode_seconds / self.step_length)


@dataclass(frozen=True)
class Snapshot:
    """All agents in the area at one step. Rows: CAVs first (fixed order, `CoSim.cav_ids`), then the others:
    SUMO's vehicles, SUMO's persons (ids prefixed ``person:``), the log's replayed agents.

    Positions are box centres in SUMO coordinates, heading in radians CCW from +x. A CAV that has
    left the simulation keeps its row with valid False (`CoSim.lost_cavs` says why).
    """

    time: float
    ids: tuple[str, ...]
    agents: AgentArrays  # (N,) arrays; agents.controlled marks the CAV rows
    source: np.ndarray  # (N,) int8 index into SOURCES
    tls_states: dict[str, str]  # traffic light id → SUMO state string
    # SUMO's own collision list for the step that led here (a second opinion beside scorp_sumo.metrics):
    # (collider, victim, type) with SUMO's ids.
    sumo_collisions: tuple[tuple[str, str, str], ...] = ()

    @property
    def num_cavs(self) -> int:
        return int(self.agents.controlled.sum())

    def boxes(self) -> np.ndarray:
        """(N, 5) x, y, heading, length, width."""
        a = self.agents
        return np.stack([a.x, a.y, a.heading, a.length, a.width], axis=-1)


@dataclass(frozen=True)
class BranchResult:
    """What G candidate plans did over T = H + 1 states (index 0: the state branched from), the background
    reacting to each. Agent-major, as `scorp_sumo.metrics.planning_reward` takes them.

    cav (G, A, T, 4) x, y, heading, speed of the CAVs; cav_valid (G, A, T); cav_size (A, 2) length, width.
    Everyone else in the simulation (SUMO's vehicles and persons, replayed agents; not only those in the
    area), one row per agent over the whole horizon: others_ids (B,), others_kind (B,) index into
    scene.AGENT_TYPES, others_source (B,) index into SOURCES, others (G, B, T, 5) boxes x, y, heading,
    length, width, others_valid (G, B, T) (False while an agent is not in that candidate's simulation).
    lost: per candidate, the CAVs that left during it and why. sumo_collisions: per candidate and step
    1..H, SUMO's own collision list.
    """

    cav: np.ndarray
    cav_valid: np.ndarray
    cav_size: np.ndarray
    others_ids: tuple[str, ...]
    others_kind: np.ndarray
    others_source: np.ndarray
    others: np.ndarray
    others_valid: np.ndarray
    lost: tuple[dict[str, str], ...]
    sumo_collisions: tuple[tuple[tuple[tuple[str, str, str], ...], ...], ...]


@dataclass(frozen=True)
class _Raw:
    """What one getter pass read, before any conversion: ids (CAVs first, then SUMO's vehicles, then its persons),
    rows (front x, front y, SUMO angle, speed) of the live ones (their sizes are cached by id), which CAVs are
    live, the commanded CAV speeds (NaN: SUMO's), and the log step (for the replayed agents)."""

    ids: list[str]
    rows: list[tuple[float, ...]]
    live: list[bool]
    cav_speed: np.ndarray
    step: int


@dataclass(frozen=True)
class _Run:
    """The simulation at H consecutive steps, box centres. CAVs: cav (H, A, 4) x, y, heading, speed, cav_valid
    (H, A). Everyone else present (SUMO's vehicles and persons, then the replayed agents), one row per agent
    and step: rows (M, 7) x, y, heading, speed, length, width, kind, step (M,) its step, agent (M,) index into
    names, source (M,) int8 index into SOURCES."""

    cav: np.ndarray
    cav_valid: np.ndarray
    names: list[str]
    agent: np.ndarray
    step: np.ndarray
    rows: np.ndarray
    source: np.ndarray


class CoSim:
    """The closed loop over one scenario. Call `reset` before anything else; `close` when done.

    Every failure inside SUMO reaches the caller as `SimulationError` (one line: scenario, step, SUMO's
    message); SUMO's warnings go to `log_file`, the episode log.
    """

    def __init__(self, source: ScenarioSource, config: SimConfig = SimConfig()) -> None:
        self.source, self.config = source, config
        self.net = sumolib.net.readNet(str(source.net), withInternal=True)
        self.roadmap = RoadMap.from_net(self.net, width=config.polyline_points)
        (x0, y0), (x1, y1) = self.net.getBBoxXY()
        self._centre = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
        self._first_edge = next(e.getID() for e in self.net.getEdges(withInternal=False))
        # Lane centre lines, for how far a CAV is from every lane (built here, not in every forked branch).
        self._lane_lines = shapely.STRtree([shapely.LineString([p[:2] for p in lane.getShape()])
                                            for edge in self.net.getEdges(withInternal=True)
                                            for lane in edge.getLanes() if len(lane.getShape()) >= 2])
        # Without --log-dir the episode log lives in a temporary folder that `dispose` removes.
        self._temporary_log = not config.log_dir
        self._log_dir = Path(config.log_dir) if config.log_dir else Path(tempfile.mkdtemp(prefix="scorp-sumo-"))
        self._log_dir.mkdir(parents=True, exist_ok=True)
        self._log = SumoLog(self._log_dir / "sumo.log")
        self._sizes: dict[str, tuple[float, float, int]] = {}
        self._running = False
        self.cav_ids = ()
        self._cav_length = np.zeros(0)
        self._lost: dict[str, str] = {}
        self._collisions: tuple[tuple[str, str, str], ...] = ()
        self.selection_note = ""
        self.reference: tuple[np.ndarray, np.ndarray] | None = None
        self._replay = LogReplay(source.bundle)
        self._background = LogGuidance(source.bundle, self.net, config.background, config.step_length,
                                       self._replay.ids)

    # --- lifecycle ------------------------------------------------------------------------------

    @property
    def log_file(self) -> Path:
        """The episode log: everything SUMO wrote since the last `reset` (warnings, errors)."""
        return self._log.path

    def reset(self, seed: int | None = None) -> Snapshot:
        """(Re)start SUMO at the episode start, choose the CAVs, hand them to the planner."""
        self.close()
        seed = self.config.seed if seed is None else seed
        self._log.restart()
        for note in self.source.notes:
            self._log_line(note)
        cmd = self.source.sumo_command({
            "seed": str(seed), "step-length": f"{self.config.step_length}", "time-to-teleport": "-1",
            "collision.action": "warn", "collision.check-junctions": "true", "collision.mingap-factor": "0",
            "no-step-log": "true", "duration-log.disable": "true"})
        with self._sumo("SUMO could not start", (1, 2)):
            libsumo.start(cmd)
        self._running = True
        self._sizes.clear()
        self._lost, self._collisions, self.cav_ids = {}, (), ()  # cav_ids also resets the CAV arrays
        bundle = self.source.bundle
        start = bundle.begin_time if bundle else self.config.start_time
        self._background.reset()
        with self._sumo("SUMO error"):
            self._replay.start(self._first_edge)
            while libsumo.simulation.getTime() < start - 1e-6:
                self._advance()
            self.cav_ids, how = self._choose_cavs()
            if not self.cav_ids:
                raise SimulationError(f"{self.source.name}: no vehicle to control at t={self.time:.1f} s ({how})")
            self._own_cavs()
            left = sum(v not in self._cav_set and v not in self._replay.in_sumo for v in libsumo.vehicle.getIDList())
        self.selection_note = (f"{len(self.cav_ids)} CAVs at t={self.time:.1f} s, {how}: {', '.join(self.cav_ids)}; "
                               f"{left} vehicles left to SUMO")
        self._log_line(self.selection_note)
        self.reference = self._log_reference() if bundle else self._sumo_reference()
        return self.snapshot()

    @property
    def cav_ids(self) -> tuple[str, ...]:
        """The SUMO ids of the CAVs, in the order of every CAV array."""
        return self._cav_ids

    @cav_ids.setter
    def cav_ids(self, ids: tuple[str, ...]) -> None:
        self._cav_ids, self._cav_set = tuple(ids), set(ids)
        self._cav_speed = np.full(len(ids), np.nan)
        self._gone = np.zeros(len(ids), bool)  # lost CAVs, as a mask
        self._anchor = [(0.0, 0.0, -1.0)] * len(ids)  # x, y, slack: see _drop_cavs_off_the_network
        self.cav_classes: tuple[str, ...] = ()  # each CAV's SUMO vehicle class, set once they are owned

    @property
    def lost_cavs(self) -> dict[str, str]:
        """CAVs that have left the simulation → why (arrived at their route's end, or driven off the network)."""
        return dict(self._lost)

    @property
    def running(self) -> bool:
        return self._running

    def close(self) -> None:
        if self._running:
            self._running = False
            with self._log.capture((1, 2)), contextlib.suppress(*_SUMO_ERRORS):  # a broken SUMO is closed all the same
                libsumo.close()
        self._log.close()

    def dispose(self) -> None:
        """Close for good: also remove the temporary folder of the episode log (none given in SimConfig.log_dir),
        so that a long run creating many simulations leaves no files behind."""
        self.close()
        if self._temporary_log:
            shutil.rmtree(self._log_dir, ignore_errors=True)

    def __enter__(self) -> CoSim:
        return self

    def __exit__(self, *_exc) -> None:
        self.dispose()

    def _forked_error(self, err: ForkError, what: str) -> SimulationError:
        """One line for a failure in a forked copy of the simulation."""
        if err.error_type == "SimulationError":  # names the scenario, the step and SUMO's words already
            return SimulationError(f"{err.message} (in {what})")
        return SimulationError(f"{self.source.name}: {what} failed: {err.error_type}: {err.message}")

    def _require_running(self) -> None:
        if not self._running:
            raise SimulationError(f"{self.source.name}: the simulation is not running (call reset first)")

    def _log_line(self, text: str) -> None:
        with open(self.log_file, "a", encoding="utf-8") as f:
            f.write(f"scorp_sumo: {text}\n")

    def _sumo(self, what: str, fds: tuple[int, ...] = (2,)):
        """Context: SUMO's output into the episode log; a libsumo error out as a one-line SimulationError."""
        return _SumoCall(self, what, fds)

    # --- reading the state ----------------------------------------------------------------------

    @property
    def time(self) -> float:
        self._require_running()
        return libsumo.simulation.getTime()

    @property
    def step_index(self) -> int:
        """The log step the simulation is at (bundles), or steps since time 0."""
        return round(self.time / self.config.step_length)

    def _size(self, vid: str) -> tuple[float, float, int]:
        if vid not in self._sizes:
            vclass = libsumo.vehicle.getVehicleClass(vid)
            self._sizes[vid] = (libsumo.vehicle.getLength(vid), libsumo.vehicle.getWidth(vid),
                                _VCLASS_KIND.get(vclass, 0))
        return self._sizes[vid]

    def _read(self, speeds: bool = True) -> _Raw:
        """One getter pass over the whole simulation, kept cheap: this runs every step of every branch (which
        leaves out the speeds of everyone but the CAVs: BranchResult has no use for them)."""
        veh, per = libsumo.vehicle, libsumo.person
        present = veh.getIDList()
        skip = self._cav_set | self._replay.in_sumo if self._replay.in_sumo else self._cav_set
        others = [v for v in present if v not in skip]
        persons = [p for p in per.getIDList() if not per.getVehicle(p)]  # riders are inside their vehicle
        pos, ang, spd, sizes = veh.getPosition, veh.getAngle, veh.getSpeed, self._sizes
        if self._lost or len(others) + len(self._replay.in_sumo) != len(present) - len(self.cav_ids):
            here = set(present)
            live = [v in here and v not in self._lost for v in self.cav_ids]
        else:  # every CAV is there
            live = [True] * len(self.cav_ids)
        rows = [(*pos(v), ang(v), spd(v)) for v, ok in zip(self.cav_ids, live, strict=True) if ok]
        if speeds:
            rows += [(*pos(v), ang(v), spd(v)) for v in others]
            rows += [(*per.getPosition(p), per.getAngle(p), per.getSpeed(p)) for p in persons]
        else:
            rows += [(*pos(v), ang(v), 0.0) for v in others]
            rows += [(*per.getPosition(p), per.getAngle(p), 0.0) for p in persons]
        for v in others:
            if v not in sizes:
                self._size(v)
        ids = [*self.cav_ids, *others, *(PERSON_PREFIX + p for p in persons)]
        for p, key in zip(persons, ids[len(ids) - len(persons):], strict=True):
            if key not in sizes:
                sizes[key] = (per.getLength(p), per.getWidth(p), _PEDESTRIAN)
        return _Raw(ids, rows, live, self._cav_speed.copy(), self.step_index)

    def _run(self, reads: list[_Raw]) -> _Run:
        """Raw reads of consecutive steps → one `_Run`, converted in one vectorised pass: front x, y and SUMO
        angle → box centre and heading, the commanded CAV speeds, the log's replayed agents added."""
        a, h, flat = len(self.cav_ids), len(reads), itertools.chain.from_iterable
        raw = np.empty((sum(len(read.rows) for read in reads), 7))
        raw[:, :4] = np.fromiter(flat(flat(read.rows for read in reads)), np.float64).reshape(-1, 4)
        raw[:, 4:] = np.concatenate(self._sizes_of(reads))
        raw[:, 0], raw[:, 1], raw[:, 2] = from_sumo(raw[:, 0], raw[:, 1], raw[:, 2], raw[:, 4])
        live = np.array([read.live for read in reads], bool).reshape(h, a)
        n_live, n_rows = live.sum(axis=1), np.array([len(read.rows) for read in reads], np.int64)
        # Each read's rows are its live CAVs, then everyone else SUMO has.
        is_cav = np.arange(len(raw)) - np.repeat(np.cumsum(n_rows) - n_rows, n_rows) < np.repeat(n_live, n_rows)
        cav = np.zeros((h, a, 4))
        cav[live] = raw[is_cav, :4]
        speed = np.array([read.cav_speed for read in reads]).reshape(h, a)
        cav[..., 3] = np.where(live & ~np.isnan(speed), speed, cav[..., 3])  # SUMO's is stale off the network
        replays = [self._replay.rows(read.step) for read in reads]
        n_replay = np.array([len(ids) for ids, _ in replays], np.int64)
        column: dict[str, int] = {}
        agent = _indices((read.ids[a:] for read in reads), column) + _indices((ids for ids, _ in replays), column)
        agent_index = np.array(agent, np.int64)
        source = np.repeat(np.array([1, 2], np.int8), [int((n_rows - n_live).sum()), int(n_replay.sum())])
        if self._background.mode == "replay":  # the routed vehicles replay their logs: not SUMO's drivers
            source[np.array([v in self._background.ids for v in column], bool)[agent_index]] = 2
        steps = np.arange(h)
        return _Run(cav, live, list(column), agent_index,
                    np.concatenate([np.repeat(steps, n_rows - n_live), np.repeat(steps, n_replay)]),
                    np.concatenate([raw[~is_cav], *(rows for _, rows in replays)]).reshape(-1, 7), source)

    def _sizes_of(self, reads: list[_Raw]) -> list[np.ndarray]:
        """(N, 3) length, width, kind of each read's rows; a read with the same agents as the one before (most
        steps) shares its array."""
        sizes, out, last = self._sizes, [], None
        for read in reads:
            if last is None or read.ids != last.ids or read.live != last.live:
                block = np.array([sizes[v] for v in itertools.chain(itertools.compress(self.cav_ids, read.live),
                                                                     itertools.islice(read.ids, len(self.cav_ids),
                                                                                      None))],
                                 np.float64).reshape(-1, 3)
            out.append(block)
            last = read
        return out

    def _now(self) -> _Run:
        with self._sumo("SUMO error while reading the state"):
            return self._run([self._read()])

    def snapshot(self) -> Snapshot:
        """Every agent in the area: CAVs, SUMO's vehicles and persons near them, and the log's replayed agents."""
        with self._sumo("SUMO error while reading the state"):
            read = self._read()
        return self._snapshots([read], [(self.time, self._lights(), self._collisions)])[0]

    def _lights(self) -> dict[str, str]:
        return {t: libsumo.trafficlight.getRedYellowGreenState(t) for t in self.roadmap.tl_ids}

    def _snapshots(self, reads: list[_Raw], extras: list[tuple[float, dict[str, str], tuple]]) -> list[Snapshot]:
        """Snapshots of consecutive steps from their raw reads (converted together) and (time, light states,
        SUMO's collisions) of each."""
        run, n_cav = self._run(reads), len(self.cav_ids)
        order = np.argsort(run.step, kind="stable")
        bounds = np.searchsorted(run.step[order], np.arange(len(reads) + 1))
        cav_size, radius2 = self._cav_size3(), self.config.area_radius_m ** 2
        out = []
        for k, (time, tls, collisions) in enumerate(extras):
            mine = order[bounds[k]:bounds[k + 1]]
            # Keep the CAVs and whoever is within the area radius of a valid CAV.
            d = run.rows[mine, None, :2] - run.cav[k, run.cav_valid[k], None, :2].swapaxes(0, 1)  # (N - A, A_ok, 2)
            near = mine[((d ** 2).sum(axis=-1) <= radius2).any(axis=1)]
            rows = np.empty((n_cav + len(near), 7))
            rows[:n_cav, :4], rows[:n_cav, 4:], rows[n_cav:] = run.cav[k], cav_size, run.rows[near]
            valid = np.ones(len(rows), bool)
            valid[:n_cav] = run.cav_valid[k]
            source = np.zeros(len(rows), np.int8)
            source[n_cav:] = run.source[near]
            agents = AgentArrays(
                x=rows[:, 0], y=rows[:, 1], heading=rows[:, 2], speed=rows[:, 3], length=rows[:, 4],
                width=rows[:, 5], kind=rows[:, 6].astype(np.int64), controlled=np.arange(len(rows)) < n_cav,
                valid=valid)
            ids = (*self.cav_ids, *(run.names[i] for i in run.agent[near].tolist()))
            out.append(Snapshot(time, ids, agents, source, tls, collisions))
        return out

    # --- CAVs -----------------------------------------------------------------------------------

    def _choose_cavs(self) -> tuple[tuple[str, ...], str]:
        present = [v for v in libsumo.vehicle.getIDList() if v not in self._replay.in_sumo]
        xy = np.array([libsumo.vehicle.getPosition(v) for v in present]).reshape(-1, 2)
        bundle, cfg = self.source.bundle, self.config
        role_rank = None
        if bundle is not None:
            t = bundle.tracks
            role_rank = {str(t.sumo_id[i]): 0 if t.is_sdc[i] else 1 if t.to_predict[i] else 2 if t.of_interest[i]
                         else 3 for i in np.flatnonzero(t.sumo_id != "")}
        explicit = tuple(v for v in cfg.cavs.split(",") if v)
        return choose_cavs(cfg.cav_selection, present, xy, role_rank=role_rank, centre=self._centre,
                           num_cavs=cfg.num_cavs, radius_m=cfg.cav_radius_m, max_cavs=cfg.max_cavs, explicit=explicit,
                           vclasses=[libsumo.vehicle.getVehicleClass(v) for v in present],
                           allowed=parse_cav_classes(cfg.cav_classes))

    def _own_cavs(self) -> None:
        """SUMO's own speed and lane-change logic off for the CAVs; their sizes and vehicle classes."""
        for vid in self.cav_ids:
            libsumo.vehicle.setSpeedMode(vid, 0)
            libsumo.vehicle.setLaneChangeMode(vid, 0)
            self._size(vid)
        self._cav_length = np.array([self._sizes[v][0] for v in self.cav_ids])
        self.cav_classes = tuple(libsumo.vehicle.getVehicleClass(v) for v in self.cav_ids)

    def hand_back_cavs(self) -> None:
        """SUMO's own driver model drives the CAVs from now on (the `sumo` baseline of an evaluation): its speed
        and lane-change logic back on, its speed its own; step with `execute(None, steps)`. Until the next
        `reset`, which hands them to the planner again."""
        self._require_running()
        with self._sumo("SUMO error while handing the CAVs back"):
            for vid in self.cav_ids:
                if vid not in self._lost:
                    self._background.restore_driver(vid)

    def remove_cav(self, vid: str, reason: str) -> None:
        """Take CAV ``vid`` out of the simulation (invalid from the next step on; `lost_cavs` gives ``reason``):
        the log driver's CAV whose log has ended, which the log no longer places anywhere."""
        self._require_running()
        if vid in self._lost:
            return
        with self._sumo("SUMO error while removing a CAV"):
            libsumo.vehicle.remove(vid)
        self._lose(vid, reason)

    def route_polyline(self, vid: str) -> np.ndarray:
        """(P, 2) centre line of a vehicle's SUMO route from its current lane on, junction lanes included."""
        with self._sumo("SUMO error while reading a route"):
            route = libsumo.vehicle.getRoute(vid)
            lane = max(libsumo.vehicle.getLaneIndex(vid), 0)
            start = max(libsumo.vehicle.getRouteIndex(vid), 0)
        points: list[tuple[float, float]] = []
        current = route[start]
        for a, b in itertools.pairwise(route[start:]):
            cons = self.net.getEdge(a).getConnections(self.net.getEdge(b))
            if not cons:
                break
            con = next((c for c in cons if c.getFromLane().getIndex() == lane), cons[0])
            points += [p[:2] for p in con.getFromLane().getShape()]
            if con.getViaLaneID():
                points += [p[:2] for p in self.net.getLane(con.getViaLaneID()).getShape()]
            current, lane = b, con.getToLane().getIndex()
        lanes = self.net.getEdge(current).getLanes()
        points += [p[:2] for p in lanes[min(lane, len(lanes) - 1)].getShape()]
        xy = np.array(points, np.float64)
        keep = np.r_[True, np.linalg.norm(np.diff(xy, axis=0), axis=1) > 1e-6]
        return xy[keep]

    def cav_states(self) -> tuple[np.ndarray, np.ndarray]:
        """(A, 4) x, y, heading, speed of the CAVs now and their validity (A,)."""
        run = self._now()
        return run.cav[0], run.cav_valid[0]

    def _cav_size3(self) -> np.ndarray:
        """(A, 3) length, width, kind of the CAVs."""
        return np.array([self._sizes[v] for v in self.cav_ids], np.float64).reshape(-1, 3)

    # --- stepping -------------------------------------------------------------------------------

    def step(self, cav_states: np.ndarray | None = None) -> None:
        """One step: place each CAV at its pose for the end of the step, (A, 4) x, y, heading, speed (None: SUMO
        moves them), then step SUMO.

        The position is followed exactly, on the road or off it; a pose farther than ``match_threshold_m``
        from every lane removes that CAV (lost, with the reason). The speed column is what the CAV's state
        reports; followers react to the speed SUMO implies from the move.
        """
        self._require_running()
        with self._sumo("SUMO error"):
            self._advance(None if cav_states is None else np.asarray(cav_states, np.float64))

    def _advance(self, cav_states: np.ndarray | None = None) -> None:
        fronts = None
        if cav_states is not None:
            fronts = self._place_cavs(cav_states)
        else:
            self._cav_speed[:] = np.nan
        k = self.step_index + 1
        self._replay.place(k)
        self._background.guide(k, libsumo.vehicle.getIDList(), self._cav_set)
        libsumo.simulationStep()
        self._collisions = tuple((c.collider, c.victim, c.type) for c in libsumo.simulation.getCollisions())
        arrived = libsumo.simulation.getArrivedIDList()
        if arrived:
            self._replay.arrived(arrived)
            for vid in self._cav_set.intersection(arrived) - set(self._lost):
                self._lose(vid, f"arrived at the end of its route at t={self.time:.1f} s")
        if fronts is not None:
            self._drop_cavs_off_the_network(fronts)

    def _lose(self, vid: str, reason: str) -> None:
        a = self.cav_ids.index(vid)
        self._lost[vid], self._gone[a], self._cav_speed[a] = reason, True, np.nan

    def _place_cavs(self, states: np.ndarray) -> list[tuple[float, float]]:
        """moveToXY for every CAV still in; the front-bumper positions asked for."""
        fx, fy, angle = to_sumo(states[:, 0], states[:, 1], states[:, 2], self._cav_length)
        self._cav_speed = np.where(self._gone, np.nan, states[:, 3])
        move, threshold = libsumo.vehicle.moveToXY, self.config.match_threshold_m
        fronts = list(zip(fx.tolist(), fy.tolist(), strict=True))
        for vid, (x, y), h, gone in zip(self.cav_ids, fronts, angle.tolist(), self._gone.tolist(), strict=True):
            if not gone:
                move(vid, "", -1, x, y, h, _KEEP_ROUTE, threshold)
        return fronts

    def _drop_cavs_off_the_network(self, fronts: list[tuple[float, float]]) -> None:
        """A CAV planned farther than the match threshold from every lane has left the network: removed from SUMO
        and reported lost, never kept as a vehicle nobody sees. A CAV's distance to the lanes is looked up only
        once it has moved farther than its slack (threshold - distance) from where it was last looked up: until
        then a lane is surely within reach."""
        lost = self._lost
        check = [a for a, (vid, (x, y), (ax, ay, slack)) in enumerate(zip(self.cav_ids, fronts, self._anchor,
                                                                             strict=True))
                 if math.hypot(x - ax, y - ay) > slack and vid not in lost]
        if not check:
            return
        threshold = self.config.match_threshold_m
        (which, _), gap = self._lane_lines.query_nearest(shapely.points([fronts[a] for a in check]),
                                                         return_distance=True, all_matches=False)
        for a, d in zip([check[k] for k in which.tolist()], gap.tolist(), strict=True):
            if d <= threshold:  # on the road or beside it: followed exactly (the off-road penalty is for this)
                self._anchor[a] = (*fronts[a], threshold - d)
                continue
            libsumo.vehicle.remove(self.cav_ids[a])
            self._lose(self.cav_ids[a], f"left the network at t={self.time:.1f} s: planned {d:.0f} m from the "
                                        f"nearest lane (match threshold {threshold:g} m)")

    def execute(self, cav_states: np.ndarray | None, steps: int | None = None) -> list[Snapshot]:
        """Follow planned CAV states (A, T, 4) for T steps, or with None let SUMO move the CAVs for ``steps``
        steps (see `hand_back_cavs`); the snapshot after each step."""
        self._require_running()
        if cav_states is not None:
            cav_states = np.asarray(cav_states, np.float64)
            steps = cav_states.shape[1]
        elif steps is None:
            raise ValueError("execute: without planned states, say how many steps")
        reads, extras = [], []
        with self._sumo("SUMO error"):
            for t in range(steps):
                self._advance(None if cav_states is None else cav_states[:, t])
                reads.append(self._read())
                extras.append((self.time, self._lights(), self._collisions))
        return self._snapshots(reads, extras)

    def plan_from_controls(self, controls: np.ndarray) -> np.ndarray:
        """CAV controls (A, T, 2) (acceleration, yaw rate) → planned states (A, T, 4) via the dynamics."""
        import torch  # here only: a process that only simulates never loads torch (and forks faster)

        from scorp_sumo.dynamics import rollout

        state, _ = self.cav_states()
        with torch.no_grad():
            states = rollout(torch.from_numpy(state), torch.from_numpy(np.asarray(controls, np.float64)),
                             self.config.step_length)
        return states.numpy()

    # --- branching ------------------------------------------------------------------------------

    def branch(self, candidates: np.ndarray, workers: int | None = None) -> BranchResult:
        """Run each of G candidate CAV plans (G, A, H, 4) for H steps from here, the background reacting to each.

        Each candidate runs in its own exact copy of the simulation (a forked child; ``workers`` at a time,
        default ``branch_workers``), so twin candidates give identical rollouts, a second call gives the same
        result to the bit, and this simulation goes on exactly as if no branch had run.
        """
        candidates = np.asarray(candidates, np.float64)
        if candidates.ndim != 4 or candidates.shape[1] != len(self.cav_ids) or candidates.shape[3] != 4:
            raise ValueError(f"branch: candidates must be (G, A={len(self.cav_ids)}, H, 4), got {candidates.shape}")
        self._require_running()
        start = self._now()
        workers = workers or self.config.branch_workers or available_cpus()
        try:
            runs = fork_map(lambda g: self._rollout(candidates[g]), len(candidates), workers)
        except ForkError as err:
            raise self._forked_error(err, f"branch candidate {err.item}") from None
        return _branch_result(start, runs, self._cav_size3()[:, :2])

    def _rollout(self, plan: np.ndarray) -> tuple[_Run, list[tuple], dict[str, str]]:
        """In a forked child: follow one plan (A, H, 4); the states after each step."""
        self._log.detach()  # this child writes to /dev/null anyway
        reads, collisions, lost_before = [], [], set(self._lost)
        with self._sumo("SUMO error"):
            for h in range(plan.shape[1]):
                self._advance(plan[:, h])
                reads.append(self._read(speeds=False))
                collisions.append(self._collisions)
        return self._run(reads), collisions, {v: why for v, why in self._lost.items() if v not in lost_before}

    # --- references for ADE ---------------------------------------------------------------------

    def _log_reference(self) -> tuple[np.ndarray, np.ndarray]:
        """The log's CAV poses for the episode: (A, T, 3) and validity (A, T)."""
        bundle = self.source.bundle
        t, k0, steps = bundle.tracks, self.step_index, self.config.episode_steps
        out, valid = np.zeros((len(self.cav_ids), steps, 3)), np.zeros((len(self.cav_ids), steps), bool)
        for a, vid in enumerate(self.cav_ids):
            i = int(np.flatnonzero(t.sumo_id == vid)[0])
            ks = np.arange(k0 + 1, k0 + 1 + steps)
            inside = ks < bundle.num_steps
            kk = ks[inside]
            out[a, inside] = np.stack([t.x[i, kk], t.y[i, kk], t.heading[i, kk]], axis=-1)
            valid[a, inside] = t.valid[i, kk]
        return out, valid

    def _sumo_reference(self) -> tuple[np.ndarray, np.ndarray]:
        """SUMO's own continuation of the start state (SUMO drives the CAVs too), in a forked copy."""

        def continuation(_: int) -> tuple[np.ndarray, np.ndarray, str]:
            self.hand_back_cavs()
            out = np.zeros((len(self.cav_ids), self.config.episode_steps, 4))
            valid = np.zeros(out.shape[:2], bool)
            try:
                for k in range(self.config.episode_steps):
                    self.step()
                    states, valid[:, k] = self.cav_states()
                    out[:, k] = states
            except SimulationError as err:  # the reference ends there; the episode will meet the error itself
                return out[..., :3], valid, str(err)
            return out[..., :3], valid, ""

        try:
            poses, valid, failure = fork_map(continuation, 1)[0]
        except ForkError as err:
            raise self._forked_error(err, "SUMO's reference continuation") from None
        if failure:
            self._log_line(f"SUMO's reference continuation (the ADE reference) stopped early: {failure}")
        return poses, valid


class _SumoCall:
    """See `CoSim._sumo`."""

    def __init__(self, sim: CoSim, what: str, fds: tuple[int, ...]) -> None:
        self.sim, self.what, self.fds = sim, what, fds

    def __enter__(self) -> None:
        self._offset = self.sim._log.size()
        self._capture = self.sim._log.capture(self.fds)
        self._capture.__enter__()

    def __exit__(self, kind, err, tb) -> bool:
        self._capture.__exit__(kind, err, tb)
        if kind is None or not issubclass(kind, _SUMO_ERRORS):
            return False
        sim = self.sim
        reasons = [r for r in sim._log.errors_since(self._offset) if r not in str(err)]
        message = "; ".join([str(err).strip(), *reasons]) or type(err).__name__
        try:
            where = f" at step {sim.step_index} (t={sim.time:.1f} s)" if sim.running else ""
        except _SUMO_ERRORS:
            where = ""
        if isinstance(err, libsumo.FatalTraCIError) or self.what.startswith("SUMO could not start"):
            sim.close()  # nothing is left to step
        raise SimulationError(f"{sim.source.name}: {self.what}{where}: {message}") from None


def _indices(groups: Iterable[list[str]], column: dict[str, int]) -> list[int]:
    """Each group's ids → their columns (new ids get the next free one), all groups one after the other; a group
    equal to the one before (most steps have the agents of the step before) reuses its columns."""
    out: list[int] = []
    last: list[str] | None = None
    block: list[int] = []
    for ids in groups:
        if ids != last:
            block, last = [column.setdefault(v, len(column)) for v in ids], ids
        out += block
    return out


def _branch_result(start: _Run, runs: list[tuple[_Run, list[tuple], dict[str, str]]], cav_size: np.ndarray
                   ) -> BranchResult:
    """The start state and each candidate's run → one BranchResult with a fixed row per agent."""
    column: dict[str, int] = {}
    for run in (start, *(r for r, _, _ in runs)):
        for vid in run.names:
            column.setdefault(vid, len(column))
    g_count, (horizon, a_count) = len(runs), runs[0][0].cav_valid.shape
    b_count = len(column)
    others = np.zeros((g_count, b_count, horizon + 1, 5))
    others_valid = np.zeros((g_count, b_count, horizon + 1), bool)
    kinds, sources = np.zeros(b_count, np.int64), np.zeros(b_count, np.int8)
    cav = np.zeros((g_count, a_count, horizon + 1, 4))
    cav_valid = np.zeros((g_count, a_count, horizon + 1), bool)
    for g, (run, _, _) in enumerate(runs):
        for step0, part in ((0, start), (1, run)):
            cols = np.array([column[v] for v in part.names], np.int64)[part.agent]
            steps = step0 + part.step
            others[g, cols, steps] = part.rows[:, [0, 1, 2, 4, 5]]
            others_valid[g, cols, steps] = True
            kinds[cols], sources[cols] = part.rows[:, 6], part.source
        cav[g, :, 0], cav_valid[g, :, 0] = start.cav[0], start.cav_valid[0]
        cav[g, :, 1:], cav_valid[g, :, 1:] = run.cav.swapaxes(0, 1), run.cav_valid.T
    return BranchResult(cav, cav_valid, cav_size, tuple(column), kinds, sources, others, others_valid,
                        tuple(lost for _, _, lost in runs), tuple(tuple(collisions) for _, collisions, _ in runs))
