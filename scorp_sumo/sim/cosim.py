"""One libsumo co-simulation: SUMO drives the background, the planner's CAVs follow planned states.

libsumo runs ONE simulation per process (a second `start` silently discards the first), so a
`CoSim` owns the process's simulation; parallel work goes through `scorp_sumo.sim.workers`.

Time: SUMO time t holds log step round(t / dt). Every step, in order: CAVs are placed at their
planned pose for the end of the step (moveToXY, exact position kept on route lanes, SUMO's own speed
and lane-change logic off), logged signal states are applied while the log lasts, SUMO steps, and
the new state is read back with plain getters.
"""

from __future__ import annotations

import itertools
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import libsumo
import numpy as np
import sumolib
import torch

from scorp_sumo.bundle import Bundle, load_bundle
from scorp_sumo.dynamics import rollout
from scorp_sumo.roadmap import RoadMap
from scorp_sumo.scene import AGENT_TYPES, AgentArrays
from scorp_sumo.sim.poses import from_sumo, to_sumo

# moveToXY keepRoute bits: 1 keep the route, 2 exact position (may leave the lane), 4 map onto route
# lanes only. With 2 alone, a CAV inside a junction can be mapped onto another approach's internal
# lane and get its route rewritten (edge/lane hints did not prevent it there); 7 places CAVs exactly
# while the lane they count on stays one of their route, so followers and foes keep seeing them.
_KEEP_ROUTE = 7
_VCLASS_KIND = {"pedestrian": 1, "bicycle": 2}
_WOMD_KIND = {1: 0, 2: 1, 3: 2}  # WOMD ObjectType → AGENT_TYPES index (others: "other")
CAV_SELECTIONS = ("roles", "sdc", "radius", "all")


class SimulationError(RuntimeError):
    """SUMO failed mid-episode; the message is one line naming the scenario and the SUMO error."""


@dataclass(frozen=True)
class SimConfig:
    """How a co-simulation runs; every field is a CLI option of the commands that simulate."""

    step_length: float = field(default=0.1, metadata={"help": "simulation step (s); the planner's dt"})
    seed: int = field(default=42, metadata={"help": "SUMO random seed (reset(seed=...) overrides it)"})
    cav_selection: str = field(default="roles", metadata={
        "help": "which vehicles the planner controls: roles (SDC, tracks_to_predict, objects_of_interest), "
                "sdc, radius (all within --cav-radius-m of the SDC or scene centre), all"})
    cav_radius_m: float = field(default=40.0, metadata={"help": "radius for --cav-selection radius"})
    cavs: str = field(default="", metadata={
        "help": "comma-separated SUMO vehicle ids to control instead of --cav-selection (those present at the start)"})
    max_cavs: int = field(default=32, metadata={"help": "at most this many CAVs (the planner's N_a)"})
    area_radius_m: float = field(default=120.0, metadata={
        "help": "background agents within this distance of any CAV are part of the reported state"})
    start_time: float = field(default=20.0, metadata={
        "help": "plain SUMO scenarios: simulation time (s) at which CAVs are chosen and the episode starts"})
    episode_seconds: float = field(default=8.0, metadata={"help": "closed-loop episode length (s)"})
    match_threshold_m: float = field(default=100.0, metadata={
        "help": "moveToXY: a CAV farther than this from every lane leaves the network (and is lost)"})
    log_dir: str = field(default="", metadata={"help": "folder for SUMO's message logs (default: a temp folder)"})
    polyline_points: int = field(default=30, metadata={
        "help": "points per map polyline of the road map (the planner preset's M_w)"})

    def __post_init__(self) -> None:
        if self.step_length <= 0 or self.episode_seconds <= 0:
            raise ValueError("SimConfig: step_length and episode_seconds must be > 0")
        if self.cav_selection not in CAV_SELECTIONS:
            raise ValueError(f"SimConfig.cav_selection must be one of {CAV_SELECTIONS}, got {self.cav_selection!r}")
        if self.polyline_points < 2:
            raise ValueError(f"SimConfig.polyline_points must be >= 2, got {self.polyline_points}")
        if self.max_cavs < 1 or self.cav_radius_m <= 0 or self.area_radius_m <= 0 or self.start_time < 0:
            raise ValueError("SimConfig: max_cavs >= 1, cav_radius_m and area_radius_m > 0, start_time >= 0")

    @property
    def episode_steps(self) -> int:
        return round(self.episode_seconds / self.step_length)


@dataclass(frozen=True)
class Snapshot:
    """All agents in the area at one step. Rows: CAVs first (fixed order, `cav_ids`), then the others.

    Positions are box centres in SUMO coordinates, heading in radians CCW from +x. A CAV that has
    left the simulation keeps its row with valid False.
    """

    time: float
    ids: tuple[str, ...]
    agents: AgentArrays  # (N,) arrays; agents.controlled marks the CAV rows
    source: np.ndarray  # (N,) int8: 0 CAV, 1 SUMO background vehicle, 2 replayed from the log
    tls_states: dict[str, str]  # traffic light id → SUMO state string

    @property
    def num_cavs(self) -> int:
        return int(self.agents.controlled.sum())

    def boxes(self) -> np.ndarray:
        """(N, 5) x, y, heading, length, width."""
        a = self.agents
        return np.stack([a.x, a.y, a.heading, a.length, a.width], axis=-1)


@dataclass(frozen=True)
class BranchResult:
    """What G candidate chunks did over the horizon H, the background reacting to each.

    cav: (G, H, A, 4) x, y, heading, speed of the CAVs; cav_valid (G, H, A). Everyone else in the
    simulation (every SUMO vehicle and replayed agent, not only those in the area), padded to the largest
    count: others (G, H, B, 5) boxes x, y, heading, length, width; others_kind (G, H, B); others_valid
    (G, H, B). cav_size (A, 2): length, width.
    """

    cav: np.ndarray
    cav_valid: np.ndarray
    cav_size: np.ndarray
    others: np.ndarray
    others_kind: np.ndarray
    others_valid: np.ndarray


class ScenarioSource:
    """Where an episode comes from: a converted bundle (logs, roles, signals) or a plain .sumocfg."""

    def __init__(self, sumocfg: Path, net: Path, bundle: Bundle | None = None) -> None:
        self.sumocfg, self.net, self.bundle = Path(sumocfg), Path(net), bundle
        self.name = bundle.scenario_id if bundle else self.sumocfg.stem
        # What `open` takes to make the same source again (in a worker process, say).
        self.path = bundle.path if bundle else self.sumocfg

    @classmethod
    def from_bundle(cls, path: str | Path | Bundle) -> ScenarioSource:
        bundle = path if isinstance(path, Bundle) else load_bundle(path)
        return cls(bundle.sumocfg, bundle.net, bundle)

    @classmethod
    def from_sumocfg(cls, path: str | Path) -> ScenarioSource:
        """A user's own SUMO scenario; the net is read from the .sumocfg."""
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such .sumocfg")
        nets = list(sumolib.xml.parse(str(path), "net-file"))
        if not nets:
            raise ValueError(f"{path}: the .sumocfg names no net-file")
        return cls(path, path.parent / nets[0].value)

    @classmethod
    def open(cls, path: str | Path) -> ScenarioSource:
        """A bundle folder or a .sumocfg file."""
        path = Path(path)
        return cls.from_sumocfg(path) if path.suffix == ".sumocfg" else cls.from_bundle(path)


class CoSim:
    """The closed loop over one scenario. Call `reset` before anything else; `close` when done."""

    def __init__(self, source: ScenarioSource, config: SimConfig = SimConfig()) -> None:
        self.source, self.config = source, config
        self.net = sumolib.net.readNet(str(source.net), withInternal=True)
        self.roadmap = RoadMap.from_net(self.net, width=config.polyline_points)
        self._log_dir = Path(config.log_dir) if config.log_dir else Path(tempfile.mkdtemp(prefix="scorp-sumo-"))
        self._log_dir.mkdir(parents=True, exist_ok=True)
        self._state_file = str(self._log_dir / f"branch-{os.getpid()}.xml")
        self._sizes: dict[str, tuple[float, float, int]] = {}
        self._running = False
        self._cav_ids: tuple[str, ...] = ()
        self._cav_set: set[str] = set()
        self._cav_length = np.zeros(0)
        self._saved_lost: set[str] = set()
        self._cav_lost: set[str] = set()
        self.reference: tuple[np.ndarray, np.ndarray] | None = None
        self._replay_steps = _replay_table(source.bundle)

    # --- lifecycle ------------------------------------------------------------------------------

    @property
    def log_file(self) -> Path:
        return self._log_dir / "sumo-messages.log"

    def reset(self, seed: int | None = None) -> Snapshot:
        """(Re)start SUMO at the episode start, choose the CAVs, hand them to the planner."""
        self.close()
        seed = self.config.seed if seed is None else seed
        cmd = ["sumo", "-c", str(self.source.sumocfg), "--seed", str(seed),
               "--step-length", f"{self.config.step_length}", "--time-to-teleport", "-1",
               "--collision.action", "warn", "--collision.check-junctions", "true",
               "--collision.mingap-factor", "0", "--save-state.precision", "6",
               "--message-log", str(self.log_file), "--error-log", str(self._log_dir / "sumo-errors.log"),
               "--no-step-log", "true", "--duration-log.disable", "true", "--no-warnings", "true"]
        try:
            libsumo.start(cmd)
        except libsumo.TraCIException as err:
            raise SimulationError(f"{self.source.name}: SUMO could not start ({err}); see {self.log_file}") from None
        self._running = True
        self._sizes.clear()
        self._cav_lost = set()
        bundle = self.source.bundle
        start = bundle.begin_time if bundle else self.config.start_time
        while libsumo.simulation.getTime() < start - 1e-6:
            self._guard(libsumo.simulationStep)
        self._apply_log()
        self.cav_ids = self._choose_cavs()
        if not self.cav_ids:
            raise SimulationError(f"{self.source.name}: no vehicle to control at t={libsumo.simulation.getTime():.1f}")
        self._own_cavs()
        self.reference = self._log_reference() if bundle else self._sumo_reference()
        return self.snapshot()

    @property
    def cav_ids(self) -> tuple[str, ...]:
        """The SUMO ids of the CAVs, in the order of every CAV array."""
        return self._cav_ids

    @cav_ids.setter
    def cav_ids(self, ids: tuple[str, ...]) -> None:
        self._cav_ids, self._cav_set = tuple(ids), set(ids)

    @property
    def lost_cavs(self) -> frozenset[str]:
        """CAVs that have left the simulation (arrived, or dropped off the network)."""
        return frozenset(self._cav_lost)

    @property
    def running(self) -> bool:
        return self._running

    def close(self) -> None:
        if self._running:
            libsumo.close()
            self._running = False

    def __enter__(self) -> CoSim:
        return self

    def __exit__(self, *_exc) -> None:
        self.close()

    # --- reading the state ----------------------------------------------------------------------

    @property
    def time(self) -> float:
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

    def _read(self) -> tuple[list[str], np.ndarray, np.ndarray]:
        """One getter pass: ids (CAVs first, kept when lost), (N, 7) raw rows front x, front y, SUMO angle,
        speed, length, width, kind, and validity (N,)."""
        present = libsumo.vehicle.getIDList()
        cavs = self._cav_set
        ids = [*self.cav_ids, *(v for v in present if v not in cavs)]
        position, angle, speed = libsumo.vehicle.getPosition, libsumo.vehicle.getAngle, libsumo.vehicle.getSpeed
        if not self._cav_lost and len(ids) == len(present):  # every CAV is there: no masking needed
            sizes = self._sizes
            for v in ids:
                if v not in sizes:
                    self._size(v)
            raw = np.array([(*position(v), angle(v), speed(v), *sizes[v]) for v in ids], np.float64).reshape(-1, 7)
            return ids, raw, np.ones(len(ids), bool)
        gone = self._cav_lost | (cavs - set(present))
        live = [v not in gone for v in ids]
        raw = np.array([(*position(v), angle(v), speed(v), *self._size(v)) if ok
                        else (0.0, 0.0, 0.0, 0.0, *self._sizes.get(v, (4.5, 1.9, 0)))
                        for v, ok in zip(ids, live, strict=True)], np.float64).reshape(-1, 7)
        return ids, raw, np.array(live, bool)

    def snapshot(self) -> Snapshot:
        """Every agent in the area: CAVs, SUMO vehicles near them, and the log's replayed agents."""
        ids, raw, valid = self._read()
        x, y, heading = from_sumo(raw[:, 0], raw[:, 1], raw[:, 2], raw[:, 4])
        n_cav, n_sumo = len(self.cav_ids), len(ids) - len(self.cav_ids)
        replay_ids, replay = self._replay()
        if replay_ids:
            ids += replay_ids
            x, y = np.concatenate([x, replay[:, 0]]), np.concatenate([y, replay[:, 1]])
            heading, raw = np.concatenate([heading, replay[:, 2]]), np.concatenate([raw, replay])
            valid = np.concatenate([valid, np.ones(len(replay_ids), bool)])
        source = np.repeat(np.array([0, 1, 2], np.int8), [n_cav, n_sumo, len(replay_ids)])
        # Keep the CAVs and whoever is within the area radius of a valid CAV.
        cav_ok = valid[:n_cav]
        cx, cy = (x[:n_cav], y[:n_cav]) if cav_ok.all() else (x[:n_cav][cav_ok], y[:n_cav][cav_ok])
        dx, dy = x[n_cav:, None] - cx, y[n_cav:, None] - cy  # (N - A, A_valid)
        near = (dx * dx + dy * dy <= self.config.area_radius_m ** 2).any(axis=1)
        if not near.all():
            rows = np.concatenate([np.arange(n_cav), n_cav + np.flatnonzero(near)])
            ids = [ids[i] for i in rows.tolist()]
            x, y, heading, raw, valid, source = x[rows], y[rows], heading[rows], raw[rows], valid[rows], source[rows]
        agents = AgentArrays(
            x=x, y=y, heading=heading, speed=raw[:, 3], length=raw[:, 4], width=raw[:, 5],
            kind=raw[:, 6].astype(np.int64), controlled=np.arange(len(ids)) < n_cav, valid=valid)
        tls = {t: libsumo.trafficlight.getRedYellowGreenState(t) for t in self.roadmap.tl_ids}
        return Snapshot(self.time, tuple(ids), agents, source, tls)

    def _vehicle_pose(self, vid: str) -> tuple[float, float, float]:
        """Box centre and heading of one SUMO vehicle."""
        fx, fy = libsumo.vehicle.getPosition(vid)
        x, y, h = from_sumo(fx, fy, libsumo.vehicle.getAngle(vid), self._size(vid)[0])
        return float(x), float(y), float(h)

    def _replay(self) -> tuple[list[str], np.ndarray]:
        """Agents the log replays at this step (pedestrians, cyclists, parked and unroutable vehicles):
        their ids and (R, 7) rows x, y, heading, speed, length, width, kind."""
        return self._replay_steps.get(self.step_index, ([], np.zeros((0, 7))))

    # --- CAVs -----------------------------------------------------------------------------------

    def _choose_cavs(self) -> tuple[str, ...]:
        present = libsumo.vehicle.getIDList()
        cfg, bundle = self.config, self.source.bundle
        if cfg.cavs:
            chosen = [v for v in cfg.cavs.split(",") if v in present]
        elif bundle is not None:
            ids = bundle.tracks.sumo_id
            role_rank = {}
            for i in np.flatnonzero(ids != ""):
                t = bundle.tracks
                rank = 0 if t.is_sdc[i] else 1 if t.to_predict[i] else 2 if t.of_interest[i] else 3
                role_rank[str(ids[i])] = rank
            sdc = [v for v, r in role_rank.items() if r == 0 and v in present]
            if cfg.cav_selection == "sdc":
                chosen = sdc
            elif cfg.cav_selection == "roles":
                chosen = sorted((v for v in present if role_rank.get(v, 3) < 3), key=lambda v: (role_rank[v], v))
            else:
                chosen = self._by_distance(present, sdc[0] if sdc else None)
        else:
            chosen = self._by_distance(present, None)
        return tuple(chosen[: cfg.max_cavs])

    def _by_distance(self, present: tuple[str, ...], centre_vid: str | None) -> list[str]:
        """'all' or 'radius' selection: vehicles ordered by distance to the SDC (or the scene centre)."""
        if not present:
            return []
        xy = np.array([libsumo.vehicle.getPosition(v) for v in present])
        centre = np.array(libsumo.vehicle.getPosition(centre_vid)) if centre_vid else xy.mean(axis=0)
        d = np.linalg.norm(xy - centre, axis=1)
        order = [present[i] for i in np.argsort(d, kind="stable")]
        if self.config.cav_selection == "radius":
            order = [v for v, dist in zip(order, np.sort(d), strict=True) if dist <= self.config.cav_radius_m]
        return order

    def _own_cavs(self) -> None:
        """SUMO's own speed and lane-change logic off for the CAVs (also after every loadState)."""
        for vid in self.cav_ids:
            if vid not in self._cav_lost:
                libsumo.vehicle.setSpeedMode(vid, 0)
                libsumo.vehicle.setLaneChangeMode(vid, 0)
                self._size(vid)
        self._cav_length = np.array([self._sizes.get(v, (4.5,))[0] for v in self.cav_ids])

    def route_polyline(self, vid: str) -> np.ndarray:
        """(P, 2) centre line of a vehicle's SUMO route from its current lane on, junction lanes included."""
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
        _, raw, valid = self._read()  # the CAV rows come first; the area filter is not needed here
        n = len(self.cav_ids)
        x, y, heading = from_sumo(raw[:n, 0], raw[:n, 1], raw[:n, 2], raw[:n, 4])
        return np.stack([x, y, heading, raw[:n, 3]], axis=1), valid[:n]

    # --- stepping -------------------------------------------------------------------------------

    def step(self, cav_states: np.ndarray | None = None) -> None:
        """One step: place each valid CAV at its pose for the end of the step, (A, 4), then step SUMO.

        The speed column is not sent: after moveToXY SUMO reports the implied speed (distance / dt),
        which is what followers react to.
        """
        if cav_states is not None:
            states = np.asarray(cav_states, np.float64)
            fx, fy, angle = to_sumo(states[:, 0], states[:, 1], states[:, 2], self._cav_length)
            threshold = self.config.match_threshold_m
            for vid, x, y, a in zip(self.cav_ids, fx.tolist(), fy.tolist(), angle.tolist(), strict=True):
                if vid not in self._cav_lost:
                    libsumo.vehicle.moveToXY(vid, "", -1, x, y, a, _KEEP_ROUTE, threshold)
        self._guard(libsumo.simulationStep)
        self._apply_log()
        arrived = libsumo.simulation.getArrivedIDList()
        if arrived:
            self._cav_lost |= set(arrived) & set(self.cav_ids)

    def execute(self, cav_states: np.ndarray) -> list[Snapshot]:
        """Follow planned CAV states (A, T, 4) for T steps; the snapshot after each step."""
        out = []
        for t in range(cav_states.shape[1]):
            self.step(cav_states[:, t])
            out.append(self.snapshot())
        return out

    def plan_from_controls(self, controls: np.ndarray) -> np.ndarray:
        """CAV controls (A, T, 2) (acceleration, yaw rate) → planned states (A, T, 4) via the dynamics."""
        state, _ = self.cav_states()
        with torch.no_grad():
            states = rollout(torch.from_numpy(state), torch.from_numpy(np.asarray(controls, np.float64)),
                             self.config.step_length)
        return states.numpy()

    def _apply_log(self) -> None:
        """Logged signal states while the log lasts; SUMO's own programs after it."""
        bundle = self.source.bundle
        if bundle is None or not bundle.signals.tls_ids:
            return
        k = self.step_index
        if k < bundle.num_steps:
            for j, tls in enumerate(bundle.signals.tls_ids):
                state = str(bundle.signals.tls_states[k, j])
                if state:
                    libsumo.trafficlight.setRedYellowGreenState(tls, state)
        elif k == bundle.num_steps:
            for tls in bundle.signals.tls_ids:
                libsumo.trafficlight.setProgram(tls, "0")

    def _guard(self, fn):
        try:
            return fn()
        except libsumo.TraCIException as err:
            raise SimulationError(f"{self.source.name}: SUMO error at t={self.time:.1f}: {err}") from None

    # --- branching ------------------------------------------------------------------------------

    def branch(self, candidates: np.ndarray) -> BranchResult:
        """Run each of G candidate CAV plans (G, A, H, 4) for H steps from here, then come back exactly.

        Background vehicles react to each candidate. speed/lane-change modes are not part of SUMO's saved
        state, so they are re-applied after every load.
        """
        state = self.save_state()
        try:
            return self.branch_from(state, candidates)
        finally:
            self._load(state, self._saved_lost)

    def save_state(self) -> str:
        """Save the simulation state to this CoSim's state file; its path, which another process started
        with the same scenario can load (see `branch_from` and `scorp_sumo.sim.workers.parallel_branch`)."""
        self._guard(lambda: libsumo.simulation.saveState(self._state_file))
        self._saved_lost = set(self._cav_lost)
        return self._state_file

    def branch_from(self, state_file: str, candidates: np.ndarray, cav_ids: tuple[str, ...] | None = None,
                    lost: set[str] | None = None) -> BranchResult:
        """Rollouts of G candidates (G, A, H, 4), each from the saved state ``state_file``.

        ``cav_ids`` / ``lost``: the CAVs of the process that saved the state (default: this one's).
        Leaves the simulation wherever the last candidate ended.
        """
        if cav_ids is not None:
            self.cav_ids = tuple(cav_ids)
        lost = self._saved_lost if lost is None else set(lost)
        g_count, a_count = candidates.shape[:2]
        if a_count != len(self.cav_ids):
            raise ValueError(f"branch: candidates plan {a_count} CAVs, the episode has {len(self.cav_ids)}")
        steps: list[list[tuple[np.ndarray, np.ndarray, int]]] = []
        for g in range(g_count):
            # Every candidate starts from the loaded state (saved with 6 decimals), the first one
            # too, so that the same candidate gives bit-identical rollouts whatever its index.
            self._load(state_file, lost)
            row = []
            for h in range(candidates.shape[2]):
                self.step(candidates[g, :, h])
                _, raw, valid = self._read()
                _, replay = self._replay()
                row.append((np.concatenate([raw, replay]), np.concatenate([valid, np.ones(len(replay), bool)]),
                            len(raw)))
            steps.append(row)
        return _stack_branches(steps, a_count)

    def _load(self, state_file: str, lost: set[str]) -> None:
        self._guard(lambda: libsumo.simulation.loadState(state_file))
        self._cav_lost = set(lost)
        self._own_cavs()
        self._apply_log()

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
        """SUMO's own continuation of the start state (no CAV control), then back to the start."""
        steps = self.config.episode_steps
        state = self.save_state()
        out, valid = np.zeros((len(self.cav_ids), steps, 3)), np.zeros((len(self.cav_ids), steps), bool)
        for vid in self.cav_ids:  # SUMO drives them in the reference
            libsumo.vehicle.setSpeedMode(vid, 31)
            libsumo.vehicle.setLaneChangeMode(vid, 1621)
        for k in range(steps):
            self._guard(libsumo.simulationStep)
            present = set(libsumo.vehicle.getIDList())
            for a, vid in enumerate(self.cav_ids):
                if vid in present:
                    out[a, k] = self._vehicle_pose(vid)[:3]
                    valid[a, k] = True
        self._load(state, self._saved_lost)
        return out, valid


def _replay_table(bundle: Bundle | None) -> dict[int, tuple[list[str], np.ndarray]]:
    """Per log step, the replayed agents' ids and (R, 7) rows x, y, heading, speed, length, width, kind
    (built once: the log does not change)."""
    if bundle is None:
        return {}
    t = bundle.tracks
    index = np.concatenate([t.where("replay"), t.where("parked")])
    ids = [f"log{int(t.ids[i])}" for i in index]
    kind = np.array([_WOMD_KIND.get(int(t.object_type[i]), len(AGENT_TYPES) - 1) for i in index], np.float64)
    table = {}
    for k in range(bundle.num_steps):
        present = t.valid[index, k]
        i = index[present]
        rows = np.stack([t.x[i, k], t.y[i, k], t.heading[i, k], np.hypot(t.vx[i, k], t.vy[i, k]),
                         t.length[i, k], t.width[i, k], kind[present]], axis=1)
        table[k] = ([ids[j] for j in np.flatnonzero(present)], rows)
    return table


def _stack_branches(steps: list[list[tuple[np.ndarray, np.ndarray, int]]], a_count: int) -> BranchResult:
    """Per candidate and step: (N, 7) raw rows, validity (N,), and how many leading rows are SUMO vehicles
    (front bumper and SUMO angle; the replayed agents after them are centred already) → one padded
    BranchResult, poses converted in one vectorised pass."""
    g_count, horizon = len(steps), len(steps[0])
    n_max = max(raw.shape[0] for row in steps for raw, _, _ in row)
    raw = np.zeros((g_count, horizon, n_max, 7))
    valid = np.zeros((g_count, horizon, n_max), bool)
    sumo = np.zeros((g_count, horizon, n_max), bool)  # rows whose pose is SUMO's front bumper and angle
    for g, row in enumerate(steps):
        for h, (r, v, n_sumo) in enumerate(row):
            raw[g, h, : len(r)], valid[g, h, : len(v)], sumo[g, h, :n_sumo] = r, v, True
    x, y, heading = from_sumo(raw[..., 0], raw[..., 1], raw[..., 2], raw[..., 4])
    x, y, heading = (np.where(sumo, a, b) for a, b in ((x, raw[..., 0]), (y, raw[..., 1]), (heading, raw[..., 2])))
    boxes = np.stack([x, y, heading, raw[..., 4], raw[..., 5]], axis=-1)  # (G, H, N, 5)
    cav = np.concatenate([boxes[:, :, :a_count, :3], raw[:, :, :a_count, 3:4]], axis=-1)
    return BranchResult(cav, valid[:, :, :a_count], raw[0, 0, :a_count, 4:6].copy(), boxes[:, :, a_count:],
                        raw[:, :, a_count:, 6].astype(np.int64), valid[:, :, a_count:])
