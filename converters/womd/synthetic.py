"""Small synthetic WOMD Scenario records: valid, realistic scenes for tests and SUMO conversion.

Real WOMD cannot be redistributed, so the project bundles these instead. Three layouts
(`SYNTHETIC_LAYOUTS`): a signalised four-way intersection, a highway with an on-ramp merge and a
stop-controlled T-junction. Each map is built in a local frame (metres, junction centre or highway
start at the origin), then rotated and shifted to a WOMD-like offset. Tracks come from a small
car-following simulation (IDM) along lane centrelines that obeys the signals and the stop sign.
Everything is deterministic from the parameters, seed included.

Conventions copied from real records: lane points ~0.5 m apart, z = 0; lanes inside junctions are
separate lanes that start exactly where the lane before them ends and end where the next starts
(`interpolating` is never set); signals are reported on the junction lanes, stop point at their
start; road edges keep the paved area on their left; lane boundaries name the road edge (type
UNKNOWN) on the kerb side; invalid track states are all zeros.
Feature ids: lanes 1.., road lines 201.., road edges 301.., stop signs 401.., crosswalks 501...
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from converters.womd.decode import encode_scenario
from converters.womd.tfrecord import write_tfrecord
from converters.womd.types import (
    BoundarySegment,
    Lane,
    LaneNeighbor,
    LaneType,
    ObjectType,
    PolygonFeature,
    RequiredPrediction,
    RoadEdge,
    RoadEdgeType,
    RoadLine,
    RoadLineType,
    Scenario,
    SignalState,
    SignalTable,
    StopSign,
    Tracks,
)

NUM_STEPS = 91  # 9.1 s at 10 Hz, like WOMD motion scenarios
CURRENT_TIME_INDEX = 10
DT = 0.1
SPACING = 0.5  # WOMD point spacing of lanes, lines and edges (m)
MPH = 0.44704  # m/s per mph

_DENSE = 0.05  # analytic curves are sampled this finely, then resampled to SPACING
_LEFT_TURN_RADIUS = 20.0  # four-way left turns; right turns follow the kerb, concentric with it
_EXTENSION = 300.0  # paths run straight on past the map so agents can enter and leave it
_ID_BASE = {"lane": 1, "road_line": 201, "road_edge": 301, "stop_sign": 401, "crosswalk": 501}
_KERB = 0  # boundary type WOMD gives a lane's road-edge boundary (the edge has no RoadLineType)

# Driver model (IDM) and the rules it follows.
_A_MAX = 1.8  # comfortable acceleration (m/s²)
_B_COMF = 2.0  # comfortable deceleration (m/s²)
_B_MAX = 7.0  # hardest braking the model may use (m/s²)
_HEADWAY = 1.2  # desired time gap (s)
_MIN_GAP = 2.0  # bumper-to-bumper gap when queued (m)
_STOP_LINE_GAP = 0.5  # front bumper stops this far before a stop line (m)
_B_STOP = 2.0  # drivers brake for a stop line once stopping there needs this deceleration (m/s²)
_A_LAT = 2.5  # lateral acceleration drivers accept in curves (m/s²)
_B_PLAN = 1.5  # deceleration drivers plan with before a curve (m/s²)
_B_YELLOW = 3.0  # a driver stops on yellow when this deceleration suffices
_LOOKAHEAD = 80.0  # how far along its path an agent looks for leaders (m)
_STOP_SIGN_WAIT = 1.0  # full stop held at a stop sign before going (s)
_GAP_ACCEPT = 4.5  # time gap to priority traffic a driver needs to leave a stop sign (s)

_RED = (SignalState.STOP, SignalState.ARROW_STOP, SignalState.FLASHING_STOP)
_YELLOW = (SignalState.CAUTION, SignalState.ARROW_CAUTION)


# ---------------------------------------------------------------------------------------------
# Geometry (local frame, (P, 2) arrays)


def _unit(angle: float) -> np.ndarray:
    return np.array([np.cos(angle), np.sin(angle)])


def _wrap(angle: np.ndarray | float) -> np.ndarray | float:
    return (angle + np.pi) % (2 * np.pi) - np.pi


def _arclength(points: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])


def _resample(points: np.ndarray, spacing: float = SPACING) -> np.ndarray:
    """Evenly spaced points about ``spacing`` apart along a polyline; both ends kept bit-exact."""
    points = np.asarray(points, np.float64)
    keep = np.concatenate([[True], np.linalg.norm(np.diff(points, axis=0), axis=1) > 1e-9])
    points = points[keep]
    s = _arclength(points)
    t = np.linspace(0.0, s[-1], max(1, round(s[-1] / spacing)) + 1)
    out = np.stack([np.interp(t, s, points[:, 0]), np.interp(t, s, points[:, 1])], axis=1)
    out[0], out[-1] = points[0], points[-1]
    return out


def _line(p0: np.ndarray, p1: np.ndarray) -> np.ndarray:
    return _resample(np.array([p0, p1], np.float64))


def _turn(p0: np.ndarray, h0: float, p1: np.ndarray, h1: float, radius: float | None = None) -> np.ndarray:
    """Tangent-continuous straight + circular arc + straight path from p0 (heading h0) to p1 (heading h1).

    Without ``radius`` the arc is the widest the two tangent lines allow, so one straight is empty:
    how lanes turn across a junction. Kerbs pass a kerb radius and keep both straights.
    """
    turn = float(_wrap(h1 - h0))
    if abs(turn) < 1e-9:
        return _line(p0, p1)
    d0, d1 = _unit(h0), _unit(h1)
    a, b = np.linalg.solve(np.column_stack([d0, d1]), np.asarray(p1) - np.asarray(p0))  # corner = p0 + a*d0
    half = np.tan(abs(turn) / 2)
    tangent = min(a, b) if radius is None else radius * half
    if not 0 < tangent <= min(a, b) + 1e-9:
        raise ValueError(f"no arc of radius {radius} fits this corner")
    r, side = tangent / half, np.sign(turn)
    start = np.asarray(p0) + (a - tangent) * d0
    centre = start + r * side * _unit(h0 + np.pi / 2)
    phi = h0 - side * np.pi / 2 + np.linspace(0.0, turn, int(np.ceil(r * abs(turn) / _DENSE)) + 1)
    arc = centre + r * np.stack([np.cos(phi), np.sin(phi)], axis=1)
    return _resample(np.vstack([p0, arc, p1]))


def _vertex_headings(points: np.ndarray) -> np.ndarray:
    """Unwrapped heading at every vertex: the mean of its two segments' headings."""
    d = np.diff(points, axis=0)
    seg = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
    return np.concatenate([[seg[0]], (seg[:-1] + seg[1:]) / 2, [seg[-1]]])


def _offset(points: np.ndarray, d: float) -> np.ndarray:
    """The polyline shifted ``d`` to its left (negative: to its right)."""
    h = _vertex_headings(points)
    return points + d * np.stack([-np.sin(h), np.cos(h)], axis=1)


def _nearest_index(points: np.ndarray, p: np.ndarray) -> int:
    return int(np.argmin(np.linalg.norm(points - p, axis=1)))


def _arm_xy(angle: float, d: float, t: float) -> np.ndarray:
    """Point ``d`` from a junction's centre along the arm at ``angle``, ``t`` right of traffic entering on it."""
    u = _unit(angle)
    return d * u + t * np.array([-u[1], u[0]])


@dataclass(frozen=True)
class _Frame:
    """Local frame → world: rotate by ``yaw`` then shift to ``origin``.

    World values are rounded (0.1 mm, 1e-5 rad) so the bytes do not depend on last-bit differences
    of trigonometric functions between machines.
    """

    origin: tuple[float, float]
    yaw: float

    def rotate(self, v: np.ndarray) -> np.ndarray:
        c, s = np.cos(self.yaw), np.sin(self.yaw)
        return np.stack([c * v[..., 0] - s * v[..., 1], s * v[..., 0] + c * v[..., 1]], axis=-1)

    def points(self, local: np.ndarray) -> np.ndarray:
        """(P, 2) local → (P, 3) world with z = 0."""
        xy = np.round(self.rotate(np.asarray(local, np.float64)) + np.asarray(self.origin), 4)
        return np.concatenate([xy, np.zeros(xy.shape[:-1] + (1,))], axis=-1)


# ---------------------------------------------------------------------------------------------
# Map features


class _MapBuilder:
    """Collects map features; lanes are kept by name too, and in local coordinates for routing."""

    def __init__(self, frame: _Frame) -> None:
        self.frame = frame
        self.lanes: dict[int, Lane] = {}
        self.road_lines: dict[int, RoadLine] = {}
        self.road_edges: dict[int, RoadEdge] = {}
        self.stop_signs: dict[int, StopSign] = {}
        self.crosswalks: dict[int, PolygonFeature] = {}
        self.local: dict[int, np.ndarray] = {}  # lane id -> (P, 2) local polyline
        self.ids: dict[tuple, int] = {}  # lane name -> id

    def _next_id(self, kind: str, table: dict) -> int:
        return _ID_BASE[kind] + len(table)

    def lane(self, name: tuple, points: np.ndarray, lane_type: LaneType, speed_mph: float) -> int:
        lid = self._next_id("lane", self.lanes)
        self.lanes[lid] = Lane(lid, self.frame.points(points), int(lane_type), float(speed_mph), False)
        self.local[lid] = points
        self.ids[name] = lid
        return lid

    def road_line(self, points: np.ndarray, line_type: RoadLineType) -> int:
        fid = self._next_id("road_line", self.road_lines)
        self.road_lines[fid] = RoadLine(fid, int(line_type), self.frame.points(points))
        return fid

    def road_edge(self, points: np.ndarray) -> int:
        fid = self._next_id("road_edge", self.road_edges)
        self.road_edges[fid] = RoadEdge(fid, int(RoadEdgeType.BOUNDARY), self.frame.points(points))
        return fid

    def stop_sign(self, lanes: Sequence[int], position: np.ndarray) -> int:
        fid = self._next_id("stop_sign", self.stop_signs)
        self.stop_signs[fid] = StopSign(fid, tuple(lanes), self.frame.points(position[None])[0])
        return fid

    def crosswalk(self, polygon: np.ndarray) -> int:
        fid = self._next_id("crosswalk", self.crosswalks)
        self.crosswalks[fid] = PolygonFeature(fid, self.frame.points(polygon))
        return fid

    def last_index(self, lid: int) -> int:
        return len(self.local[lid]) - 1

    def connect(self, a: int, b: int) -> None:
        """Lane ``b`` continues lane ``a``: their ends must meet exactly."""
        if not np.array_equal(self.lanes[a].polyline[-1], self.lanes[b].polyline[0]):
            raise ValueError(f"lane {a} does not end where lane {b} starts")
        self.lanes[a] = replace(self.lanes[a], exit_lanes=(*self.lanes[a].exit_lanes, b))
        self.lanes[b] = replace(self.lanes[b], entry_lanes=(*self.lanes[b].entry_lanes, a))

    def bound(self, lid: int, side: str, *segments: BoundarySegment) -> None:
        key = f"{side}_boundaries"
        self.lanes[lid] = replace(self.lanes[lid], **{key: getattr(self.lanes[lid], key) + segments})

    def neighbours(self, left: int, right: int, left_span: tuple[int, int], right_span: tuple[int, int],
                   left_bounds: tuple[BoundarySegment, ...], right_bounds: tuple[BoundarySegment, ...]) -> None:
        """``left`` lies left of ``right`` over the index spans; bounds are in each lane's own indices."""
        self.lanes[left] = replace(self.lanes[left], right_neighbors=(
            *self.lanes[left].right_neighbors, LaneNeighbor(right, *left_span, *right_span, left_bounds)))
        self.lanes[right] = replace(self.lanes[right], left_neighbors=(
            *self.lanes[right].left_neighbors, LaneNeighbor(left, *right_span, *left_span, right_bounds)))

    def full_neighbours(self, left: int, right: int, line: BoundarySegment) -> None:
        """Parallel lanes of equal point count, separated by one road line along their whole length."""
        n = self.last_index(left)
        self.neighbours(left, right, (0, n), (0, n), (line,), (line,))

    def feature_order(self) -> tuple[tuple[str, int], ...]:
        tables = (("lane", self.lanes), ("road_line", self.road_lines), ("road_edge", self.road_edges),
                  ("stop_sign", self.stop_signs), ("crosswalk", self.crosswalks))
        return tuple((kind, fid) for kind, table in tables for fid in table)


def _segment(builder: _MapBuilder, lid: int, feature: int, kind: int, start: int = 0, end: int | None = None
             ) -> BoundarySegment:
    return BoundarySegment(start, builder.last_index(lid) if end is None else end, feature, int(kind))


# ---------------------------------------------------------------------------------------------
# Traffic signals


@dataclass(frozen=True)
class _Phase:
    axis: str  # "EW" or "NS": the two opposite approaches that move together
    movement: str  # "left" (protected, arrows) or "thru" (through and right turns)
    green: float


# Protected leading lefts, then through; 3 s yellow and 1 s all-red after every phase.
_PHASES = (_Phase("EW", "left", 6.0), _Phase("EW", "thru", 20.0), _Phase("NS", "left", 6.0), _Phase("NS", "thru", 20.0))
_PHASE_YELLOW, _PHASE_ALL_RED = 3.0, 1.0
# Cycle time at the first step: 2.5 s before east-west through turns yellow, so the log shows
# green → yellow → red there and red → green arrows for the north-south lefts.
_SIGNAL_OFFSET = 27.5


def _signal_state(axis: str, movement: str, t: float) -> SignalState:
    cycle = sum(p.green + _PHASE_YELLOW + _PHASE_ALL_RED for p in _PHASES)
    c, start = (t + _SIGNAL_OFFSET) % cycle, 0.0
    for p in _PHASES:
        if (p.axis, p.movement) == (axis, movement):
            if start <= c < start + p.green:
                return SignalState.ARROW_GO if movement == "left" else SignalState.GO
            if start + p.green <= c < start + p.green + _PHASE_YELLOW:
                return SignalState.ARROW_CAUTION if movement == "left" else SignalState.CAUTION
        start += p.green + _PHASE_YELLOW + _PHASE_ALL_RED
    return SignalState.ARROW_STOP if movement == "left" else SignalState.STOP


# ---------------------------------------------------------------------------------------------
# Agents and the driver model


@dataclass(frozen=True)
class _Stop:
    s: float  # path arc length of the stop line
    signal: int = -1  # column of the signal table; -1: a stop sign


@dataclass(frozen=True)
class _Agent:
    object_type: ObjectType
    path: np.ndarray  # (P, 2) local, extended straight past the map at both ends
    s: np.ndarray  # (P,) arc length of the path points
    headings: np.ndarray  # (P,) unwrapped vertex headings
    v_wish: np.ndarray  # (P,) speed the driver aims for at each point (limits, curves ahead)
    in_map: tuple[float, float]  # arc-length span on the map: the track is valid there
    size: tuple[float, float, float]  # length, width, height
    s0: float  # centre at the first step
    v0: float
    stops: tuple[_Stop, ...] = ()
    reactive: bool = True  # False: constant speed (pedestrians, parked cars)
    always_valid: bool = False


@dataclass(frozen=True)
class _Route:
    """A path on the map: points, per-point speed limit (m/s) and where each lane starts along it."""

    points: np.ndarray
    limits: np.ndarray
    lane_starts: dict[int, float]


def _route(builder: _MapBuilder, lane_ids: Sequence[int]) -> _Route:
    parts, limits, starts, s = [], [], {}, 0.0
    for k, lid in enumerate(lane_ids):
        pts = builder.local[lid] if k == 0 else builder.local[lid][1:]
        starts[lid] = s
        s += float(_arclength(builder.local[lid])[-1])
        parts.append(pts)
        limits.append(np.full(len(pts), builder.lanes[lid].speed_limit_mph * MPH))
    return _Route(np.vstack(parts), np.concatenate(limits), starts)


def _extend(points: np.ndarray) -> tuple[np.ndarray, int]:
    """Path with straight runs of _EXTENSION before and after; also returns the count of points added before."""
    n = round(_EXTENSION / SPACING)
    d0 = points[1] - points[0]
    d1 = points[-1] - points[-2]
    k = np.arange(1, n + 1)[:, None] * SPACING
    before = points[0] - k[::-1] * d0 / np.linalg.norm(d0)
    after = points[-1] + k * d1 / np.linalg.norm(d1)
    return np.vstack([before, points, after]), n


def _wish_speeds(path: np.ndarray, s: np.ndarray, limits: np.ndarray) -> np.ndarray:
    """Speed limit, capped in curves (lateral acceleration) and ahead of them (planned braking)."""
    h = _vertex_headings(path)
    ds = np.maximum(np.diff(s), 1e-9)
    curvature = np.abs(np.diff(h)) / ds
    curvature = np.maximum(np.concatenate([[0.0], curvature]), np.concatenate([curvature, [0.0]]))
    v = np.minimum(limits, np.sqrt(_A_LAT / np.maximum(curvature, 1e-6)))
    for k in range(len(v) - 2, -1, -1):
        v[k] = min(v[k], np.sqrt(v[k + 1] ** 2 + 2 * _B_PLAN * ds[k]))
    return v


def _agent(object_type: ObjectType, route: _Route, size: tuple[float, float, float], s0: float, v0: float,
           *, wish: float = 1.0, stops: tuple[_Stop, ...] = (), reactive: bool = True,
           always_valid: bool = False) -> _Agent:
    """An agent on ``route``; ``s0`` and stop positions are arc lengths along the route's map part.

    ``wish`` scales the speed limits to the driver's taste.
    """
    path, n = _extend(route.points)
    s = _arclength(path)
    limits = wish * np.concatenate([np.full(n, route.limits[0]), route.limits, np.full(n, route.limits[-1])])
    start = s[n]
    return _Agent(
        object_type=object_type, path=path, s=s, headings=_vertex_headings(path),
        v_wish=_wish_speeds(path, s, limits), in_map=(start, s[n + len(route.points) - 1]), size=size,
        s0=start + s0, v0=v0, stops=tuple(replace(st, s=start + st.s) for st in stops), reactive=reactive,
        always_valid=always_valid,
    )


def _pose(agent: _Agent, s: float) -> tuple[np.ndarray, float]:
    x = np.interp(s, agent.s, agent.path[:, 0])
    y = np.interp(s, agent.s, agent.path[:, 1])
    return np.array([x, y]), float(np.interp(s, agent.s, agent.headings))


def _idm(v: float, v_free: float, gap: float | None = None, v_lead: float = 0.0, min_gap: float = _MIN_GAP) -> float:
    """Intelligent Driver Model acceleration, free road when ``gap`` is None."""
    accel = 1.0 - (v / max(v_free, 0.1)) ** 4
    if gap is not None:
        s_star = min_gap + max(0.0, v * _HEADWAY + v * (v - v_lead) / (2 * np.sqrt(_A_MAX * _B_COMF)))
        accel -= (s_star / max(gap, 0.1)) ** 2
    return _A_MAX * accel


def _stop_accel(v: float, gap: float) -> float | None:
    """Constant deceleration that stops the front bumper ``gap`` ahead; None while it is not yet needed.

    IDM would creep up to the line for seconds; drivers brake steadily, then stand.
    """
    if v < 1.0 and gap < 2.0:  # the last metres: come to a standstill and stay
        return -min(v / DT, _B_STOP)
    need = v * v / (2 * max(gap, 0.05))
    return -need if need >= _B_STOP else None


def _leader(i: int, agents: Sequence[_Agent], s: np.ndarray, v: np.ndarray, pos: np.ndarray,
            heading: np.ndarray) -> tuple[float, float] | None:
    """(bumper gap, speed along my path) of the nearest agent ahead whose body overlaps my path."""
    me = agents[i]
    lo, hi = np.searchsorted(me.s, [s[i], s[i] + _LOOKAHEAD])
    ahead = me.path[lo:hi + 1]
    best = None
    for j, other in enumerate(agents):
        if j == i or np.linalg.norm(pos[j] - pos[i]) > _LOOKAHEAD + 10:
            continue
        dist = np.linalg.norm(ahead - pos[j], axis=1)
        k = int(np.argmin(dist))
        if dist[k] > (me.size[1] + other.size[1]) / 2 + 0.5 or me.s[lo + k] <= s[i]:
            continue
        gap = me.s[lo + k] - s[i] - (me.size[0] + other.size[0]) / 2
        along = max(0.0, v[j] * np.cos(heading[j] - me.headings[lo + k]))
        if best is None or gap < best[0]:
            best = (gap, along)
    return best


def _rivals(agents: Sequence[_Agent], box: tuple[float, float, float, float] | None
            ) -> list[dict[int, tuple[float, float]]]:
    """For each agent at a stop sign, the agents with priority whose path crosses or joins its own in
    the junction box (x0, y0, x1, y1), with the arc-length span of their path inside the box."""
    if box is None:
        return [{} for _ in agents]
    controlled = [any(st.signal < 0 for st in a.stops) for a in agents]
    masks = [(a.path[:, 0] >= box[0]) & (a.path[:, 0] <= box[2]) & (a.path[:, 1] >= box[1]) & (a.path[:, 1] <= box[3])
             for a in agents]
    out = []
    for i, a in enumerate(agents):
        rivals = {}
        for j, b in enumerate(agents):
            if not controlled[i] or controlled[j] or not b.reactive or not masks[i].any() or not masks[j].any():
                continue
            mine, theirs = a.path[masks[i]], b.path[masks[j]]
            closest = np.linalg.norm(mine[:, None] - theirs[None], axis=2).min()
            if closest < (a.size[1] + b.size[1]) / 2 + 1.0:
                inside = np.flatnonzero(masks[j])
                rivals[j] = (float(b.s[inside[0]]), float(b.s[inside[-1]]))
        out.append(rivals)
    return out


def _gap_free(rivals: dict[int, tuple[float, float]], agents: Sequence[_Agent], s: np.ndarray, v: np.ndarray) -> bool:
    """No rival is in the junction box or due there within _GAP_ACCEPT seconds."""
    for j, (enter, leave) in rivals.items():
        half = agents[j].size[0] / 2
        if s[j] - half > leave:
            continue
        if s[j] + half >= enter or (enter - s[j] - half) / max(v[j], 0.1) < _GAP_ACCEPT:
            return False
    return True


def _simulate(agents: Sequence[_Agent], signals: np.ndarray,
              box: tuple[float, float, float, float] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Arc length and speed (N, NUM_STEPS) of every agent; signals is (NUM_STEPS, L) SignalState."""
    n = len(agents)
    s = np.array([a.s0 for a in agents], np.float64)
    v = np.array([a.v0 for a in agents], np.float64)
    s_out, v_out = np.zeros((n, NUM_STEPS)), np.zeros((n, NUM_STEPS))
    rivals = _rivals(agents, box)
    yellow_go: dict[tuple[int, int], bool] = {}  # (agent, stop) -> decision taken at yellow onset
    stopped = np.zeros(n)  # time spent standing at a stop sign
    released: set[tuple[int, int]] = set()
    for step in range(NUM_STEPS):
        s_out[:, step], v_out[:, step] = s, v
        poses = [_pose(a, si) for a, si in zip(agents, s, strict=True)]
        pos = np.array([p for p, _ in poses])
        heading = np.array([h for _, h in poses])
        accel = np.zeros(n)
        for i, a in enumerate(agents):
            if not a.reactive:
                continue
            v_free = float(np.interp(s[i], a.s, a.v_wish))
            candidates = [_idm(v[i], v_free)]
            lead = _leader(i, agents, s, v, pos, heading)
            if lead is not None:
                candidates.append(_idm(v[i], v_free, *lead))
            front = s[i] + a.size[0] / 2
            for k, stop in enumerate(a.stops):
                gap = stop.s - front
                if gap < -0.2:
                    continue  # passed
                if stop.signal >= 0:
                    state = signals[step, stop.signal]
                    if state in _YELLOW and (i, k) not in yellow_go:
                        yellow_go[i, k] = gap < v[i] ** 2 / (2 * _B_YELLOW)
                    halt = (state in _RED or state in _YELLOW) and not yellow_go.get((i, k), False)
                else:
                    if gap < 3.0 and v[i] < 0.3:
                        stopped[i] += DT
                    if stopped[i] >= _STOP_SIGN_WAIT and _gap_free(rivals[i], agents, s, v):
                        released.add((i, k))
                    halt = (i, k) not in released
                brake = _stop_accel(v[i], gap - _STOP_LINE_GAP) if halt else None
                if brake is not None:
                    candidates.append(brake)
                break  # only the next stop line matters
            accel[i] = np.clip(min(candidates), -_B_MAX, _A_MAX)
        v_next = np.maximum(0.0, v + accel * DT)
        s = s + (v + v_next) / 2 * DT
        v = v_next
    return s_out, v_out


def _tracks(agents: Sequence[_Agent], s: np.ndarray, v: np.ndarray, frame: _Frame, first_id: int) -> Tracks:
    """WOMD tracks from simulated arc lengths/speeds; invalid states are all zeros, like WOMD."""
    n = len(agents)
    xy = np.zeros((n, NUM_STEPS, 2))
    heading = np.zeros((n, NUM_STEPS))
    valid = np.zeros((n, NUM_STEPS), bool)
    for i, a in enumerate(agents):
        xy[i, :, 0] = np.interp(s[i], a.s, a.path[:, 0])
        xy[i, :, 1] = np.interp(s[i], a.s, a.path[:, 1])
        heading[i] = np.interp(s[i], a.s, a.headings)
        valid[i] = a.always_valid | ((s[i] >= a.in_map[0]) & (s[i] <= a.in_map[1]))
    world = frame.points(xy)
    heading = np.round(_wrap(heading + frame.yaw), 5)
    vx, vy = np.round(v * np.cos(heading), 4), np.round(v * np.sin(heading), 4)
    size = np.array([a.size for a in agents])[:, None, :].repeat(NUM_STEPS, axis=1)

    def masked(values: np.ndarray, dtype: type) -> np.ndarray:
        return np.where(valid, values, 0).astype(dtype)

    return Tracks(
        ids=np.arange(first_id, first_id + n, dtype=np.int64),
        object_type=np.array([int(a.object_type) for a in agents], np.int8),
        x=masked(world[..., 0], np.float64), y=masked(world[..., 1], np.float64), z=masked(world[..., 2], np.float64),
        length=masked(size[..., 0], np.float32), width=masked(size[..., 1], np.float32),
        height=masked(size[..., 2], np.float32), heading=masked(heading, np.float32),
        vx=masked(vx, np.float32), vy=masked(vy, np.float32), valid=valid,
    )


def _vehicle_size(rng: np.random.Generator) -> tuple[float, float, float]:
    return (round(float(rng.uniform(4.2, 5.1)), 2), round(float(rng.uniform(1.8, 2.05)), 2),
            round(float(rng.uniform(1.45, 1.8)), 2))


def _scenario(name: str, seed: int, builder: _MapBuilder, agents: Sequence[_Agent], s: np.ndarray, v: np.ndarray,
              signals: SignalTable, predict: Sequence[tuple[int, int]], interest: Sequence[int]) -> Scenario:
    """Assemble the record; the SDC is agent 0, ``predict`` is (agent, difficulty), ``interest`` agents."""
    first_id = 100
    return Scenario(
        scenario_id=f"synthetic-{name}-{seed}",
        timestamps_seconds=np.arange(NUM_STEPS) / 10.0,
        current_time_index=CURRENT_TIME_INDEX,
        sdc_track_index=0,
        tracks=_tracks(agents, s, v, builder.frame, first_id),
        lanes=builder.lanes, road_lines=builder.road_lines, road_edges=builder.road_edges,
        stop_signs=builder.stop_signs, crosswalks=builder.crosswalks, speed_bumps={}, driveways={},
        signals=signals,
        objects_of_interest=tuple(first_id + i for i in interest),
        tracks_to_predict=tuple(RequiredPrediction(i, d) for i, d in predict),
        feature_order=builder.feature_order(),
    )


def _no_signals() -> SignalTable:
    return SignalTable(np.zeros(0, np.int64), np.zeros((NUM_STEPS, 0), np.int8), np.zeros((NUM_STEPS, 0), bool),
                       np.zeros((0, 3)))


def _check(condition: bool, message: str) -> None:
    if not condition:
        raise ValueError(message)


def _check_common(seed: int, lane_width: float, speed_limit_mph: float, num_vehicles: int, most: int,
                  least: int) -> None:
    _check(seed >= 0, f"seed must be >= 0, got {seed}")
    _check(2.8 <= lane_width <= 4.5, f"lane_width must be 2.8..4.5 m, got {lane_width}")
    _check(15 <= speed_limit_mph <= 80, f"speed_limit_mph must be 15..80, got {speed_limit_mph}")
    _check(least <= num_vehicles <= most, f"num_vehicles must be {least}..{most}, got {num_vehicles}")


# ---------------------------------------------------------------------------------------------
# Junctions built from arms (four-way, T)

_ARM_ANGLES = (0.0, np.pi / 2, np.pi, 3 * np.pi / 2)  # east, north, west, south
_EAST, _NORTH, _WEST, _SOUTH = range(4)


def _kerb_edges(builder: _MapBuilder, arms: Sequence[int], reach: float, half_width: float, radius: float
                ) -> dict[tuple[int, str], int]:
    """One road edge per corner, from each arm's inbound kerb to the next arm clockwise from it.

    Returns (arm, "in"/"out") -> edge id: the kerb on the inbound (right) and outbound side of each arm.
    """
    edges = {}
    for a in arms:
        b = next((a + k) % 4 for k in (1, 2, 3) if (a + k) % 4 in arms)
        start = _arm_xy(_ARM_ANGLES[a], reach, half_width)
        end = _arm_xy(_ARM_ANGLES[b], reach, -half_width)
        eid = builder.road_edge(_turn(start, _ARM_ANGLES[a] + np.pi, end, _ARM_ANGLES[b], radius))
        edges[a, "in"] = edges[b, "out"] = eid
    return edges


def _arm_line(builder: _MapBuilder, a: int, t: float, d0: float, d1: float, kind: RoadLineType) -> int:
    ang = _ARM_ANGLES[a]
    return builder.road_line(_line(_arm_xy(ang, d1, t), _arm_xy(ang, d0, t)), kind)


def _turn_kind(a: int, b: int) -> str:
    """Movement from arm a into arm b, for traffic entering on a."""
    return {2: "thru", 3: "left", 1: "right"}[(b - a) % 4]


def _junction_lane(builder: _MapBuilder, name: tuple, src: int, dst: int, speed_mph: float,
                   radius: float | None = None) -> int:
    """A lane across the junction from the end of lane ``src`` to the start of lane ``dst`` (see `_turn`)."""
    p0, p1 = builder.local[src], builder.local[dst]
    h0 = float(_vertex_headings(p0)[-1])
    h1 = float(_vertex_headings(p1)[0])
    lid = builder.lane(name, _turn(p0[-1], h0, p1[0], h1, radius), LaneType.SURFACE_STREET, speed_mph)
    builder.connect(src, lid)
    builder.connect(lid, dst)
    return lid


# ---------------------------------------------------------------------------------------------
# Four-way signalised intersection


@dataclass(frozen=True)
class FourWayParams:
    """A signalised four-way intersection of two-way roads.

    Every approach has a protected left-turn bay next to the centre line and ``through_lanes``
    through lanes (the rightmost also turns right); the receiving side has as many lanes beyond a
    painted median as wide as the opposite bay, so through lanes line up across the junction.
    """

    seed: int = 0
    lane_width: float = 3.5
    through_lanes: int = 2
    approach_length: float = 100.0  # approach and exit lane length (m)
    speed_limit_mph: float = 35.0
    kerb_radius: float = 9.0
    num_vehicles: int = 13
    origin: tuple[float, float] = (1520.0, -240.0)
    yaw_deg: float = 0.0

    def __post_init__(self) -> None:
        _check_common(self.seed, self.lane_width, self.speed_limit_mph, self.num_vehicles, 13, 7)
        _check(1 <= self.through_lanes <= 3, f"through_lanes must be 1..3, got {self.through_lanes}")
        _check(80 <= self.approach_length <= 200, f"approach_length must be 80..200 m, got {self.approach_length}")
        _check(6 <= self.kerb_radius <= 15, f"kerb_radius must be 6..15 m, got {self.kerb_radius}")
        _check(25 <= self.speed_limit_mph <= 50, f"a signalised street needs 25..50 mph, got {self.speed_limit_mph}")


def build_four_way(params: FourWayParams | None = None) -> Scenario:
    """Four-way scene: the log opens 2.5 s before east-west turns yellow. The SDC (west) and a car
    from the east stop for it, another from the east goes on yellow, the north-south left turners
    leave on their green arrows, queues wait at red, a pedestrian crosses the north arm."""
    p = params or FourWayParams()
    rng = np.random.default_rng(p.seed)
    w, n, length, mph = p.lane_width, p.through_lanes, p.approach_length, p.speed_limit_mph
    half = (n + 1) * w  # kerb offset: bay + through lanes on one side, median + exit lanes on the other
    kerb_end = half + p.kerb_radius  # where the kerb arc meets the straight arm
    crossing = (kerb_end + 0.5, kerb_end + 4.0)  # crosswalk band
    stop = kerb_end + 5.5  # stop line: junction lanes start and end this far from the centre
    reach = stop + length
    m = _MapBuilder(_Frame(p.origin, np.radians(p.yaw_deg)))

    for a in range(4):
        ang = _ARM_ANGLES[a]
        for k in range(n + 1):  # inbound, k = 0 the left-turn bay
            m.lane(("in", a, k), _line(_arm_xy(ang, reach, (k + .5) * w), _arm_xy(ang, stop, (k + .5) * w)),
                   LaneType.SURFACE_STREET, mph)
        for j in range(n):  # outbound, j = 0 next to the median
            m.lane(("out", a, j), _line(_arm_xy(ang, stop, -(j + 1.5) * w), _arm_xy(ang, reach, -(j + 1.5) * w)),
                   LaneType.SURFACE_STREET, mph)
    edges = _kerb_edges(m, range(4), reach, half, p.kerb_radius)
    for a in range(4):
        # Lines by offset in lane widths right of inbound traffic: centre 0, median edge -1.
        kinds = {0: RoadLineType.SOLID_DOUBLE_YELLOW, -1: RoadLineType.SOLID_SINGLE_YELLOW}
        kinds.update({q: RoadLineType.BROKEN_SINGLE_WHITE for q in [*range(1, n + 1), *range(-n, -1)]})
        lines = {q: (_arm_line(m, a, q * w, stop, reach, kind), kind) for q, kind in kinds.items()}
        lines[n + 1] = (edges[a, "in"], _KERB)
        lines[-(n + 1)] = (edges[a, "out"], _KERB)
        for k in range(n + 1):
            lid = m.ids["in", a, k]
            m.bound(lid, "left", _segment(m, lid, *lines[k]))
            m.bound(lid, "right", _segment(m, lid, *lines[k + 1]))
            if k < n:
                m.full_neighbours(lid, m.ids["in", a, k + 1], _segment(m, lid, *lines[k + 1]))
        for j in range(n):
            lid = m.ids["out", a, j]
            m.bound(lid, "left", _segment(m, lid, *lines[-(j + 1)]))
            m.bound(lid, "right", _segment(m, lid, *lines[-(j + 2)]))
            if j < n - 1:
                m.full_neighbours(lid, m.ids["out", a, j + 1], _segment(m, lid, *lines[-(j + 2)]))

    signal_lanes: list[tuple[int, str, str]] = []  # (lane, axis, movement)
    for a in range(4):
        axis = "EW" if a in (_EAST, _WEST) else "NS"
        for b in range(4):
            if b == a:
                continue
            kind = _turn_kind(a, b)
            pairs = {"thru": [(j + 1, j) for j in range(n)], "left": [(0, 0)], "right": [(n, n - 1)]}[kind]
            left_radius = min(_LEFT_TURN_RADIUS, stop + w / 2)  # tight junctions: the widest arc that fits
            radius = {"thru": None, "left": left_radius, "right": p.kerb_radius + w / 2}[kind]
            for k, j in pairs:
                lid = _junction_lane(m, (kind, a, k), m.ids["in", a, k], m.ids["out", b, j], mph, radius)
                signal_lanes.append((lid, axis, "left" if kind == "left" else "thru"))
    for a in range(4):
        ang = _ARM_ANGLES[a]
        m.crosswalk(np.array([_arm_xy(ang, crossing[0], -half), _arm_xy(ang, crossing[1], -half),
                              _arm_xy(ang, crossing[1], half), _arm_xy(ang, crossing[0], half)]))

    times = np.arange(NUM_STEPS) * DT
    states = np.array([[_signal_state(axis, mv, t) for _, axis, mv in signal_lanes] for t in times], np.int8)
    column = {lid: c for c, (lid, _, _) in enumerate(signal_lanes)}
    signals = SignalTable(
        lane_ids=np.array([lid for lid, _, _ in signal_lanes], np.int64), states=states,
        observed=np.ones(states.shape, bool), stop_points=np.array([m.lanes[lid].polyline[0] for lid in column]),
    )

    last = n - 1
    # (arm, movement, inbound lane, front bumper distance before the stop line or None to queue there, speed).
    # The log opens 2.5 s before east-west turns yellow: the SDC (west, first row) stops for it.
    plans = [
        (_WEST, "thru", 1, 75.0, 12.5),
        (_NORTH, "left", 0, None, 0.0),
        (_SOUTH, "left", 0, None, 0.0),
        (_EAST, "thru", 1 + last, 38.0, 12.5),  # close enough at yellow onset to go on
        (_EAST, "thru", 1, 75.0, 12.5),  # stops at red
        (_SOUTH, "thru", 1, None, 0.0),
        (_SOUTH, "thru", 1, length + 15.0, 12.0),  # enters the map mid-log, joins the queue
        (_WEST, "right", n, 12.0, 7.0),
        (_EAST, "thru", 1, -25.0, 12.5),  # already crossing at the first step, leaves the map
        (_SOUTH, "left", 0, None, 0.0),
        (_NORTH, "thru", 1 + last, None, 0.0),
        (_NORTH, "thru", 1, None, 0.0),
        (_SOUTH, "thru", 1 + last, None, 0.0),
    ][:p.num_vehicles]
    queue_front: dict[tuple[int, int], float] = {}  # (arm, lane) -> where the next queued front bumper goes
    agents = []
    for arm, kind, k, dist, speed in plans:
        src = m.ids["in", arm, k]
        target = {"thru": (arm + 2) % 4, "left": (arm + 3) % 4, "right": (arm + 1) % 4}[kind]
        j = {"thru": k - 1, "left": 0, "right": n - 1}[kind]
        cross = m.ids[kind, arm, k]
        route = _route(m, [src, cross, m.ids["out", target, j]])
        size = _vehicle_size(rng)
        stop_s = route.lane_starts[cross]
        if dist is None:
            dist = queue_front.get((arm, k), _STOP_LINE_GAP) + float(rng.uniform(0.0, 0.2))
            queue_front[arm, k] = dist + size[0] + _MIN_GAP
        else:
            dist += float(rng.uniform(-2.0, 2.0))
            speed += float(rng.uniform(-0.5, 0.5))
        agents.append(_agent(ObjectType.VEHICLE, route, size, stop_s - dist - size[0] / 2, speed,
                             wish=float(rng.uniform(0.95, 1.08)), stops=(_Stop(stop_s, column[cross]),)))
    # A pedestrian crossing the north arm from west to east with the east-west phase, past the
    # middle by the time the north-south lefts start.
    walk = (crossing[0] + crossing[1]) / 2
    walk_line = _line(_arm_xy(_ARM_ANGLES[_NORTH], walk, half + 2.0), _arm_xy(_ARM_ANGLES[_NORTH], walk, -half - 2.0))
    agents.append(_agent(ObjectType.PEDESTRIAN, _Route(walk_line, np.ones(len(walk_line)), {}), (0.9, 0.8, 1.75),
                         2.0 + 0.45 * half + float(rng.uniform(0.0, 1.0)), float(rng.uniform(1.25, 1.45)),
                         reactive=False, always_valid=True))

    s, v = _simulate(agents, states)
    predict = [(0, 1), (1, 1), (2, 2), (3, 2)]
    return _scenario("four_way", p.seed, m, agents, s, v, signals, predict, interest=(1, 2))


# ---------------------------------------------------------------------------------------------
# T-junction with a stop sign


@dataclass(frozen=True)
class TJunctionParams:
    """A T-junction: a two-lane major road east-west with parking shoulders, a minor road from the
    south stopping at a stop sign; unsignalised."""

    seed: int = 0
    lane_width: float = 3.5
    shoulder_width: float = 2.5
    approach_length: float = 100.0
    kerb_radius: float = 8.0
    speed_limit_mph: float = 30.0
    minor_speed_limit_mph: float = 25.0
    num_vehicles: int = 7
    origin: tuple[float, float] = (1180.0, 410.0)
    yaw_deg: float = 30.0

    def __post_init__(self) -> None:
        _check_common(self.seed, self.lane_width, self.speed_limit_mph, self.num_vehicles, 7, 4)
        _check(1.5 <= self.shoulder_width <= 3.5, f"shoulder_width must be 1.5..3.5 m, got {self.shoulder_width}")
        _check(80 <= self.approach_length <= 200, f"approach_length must be 80..200 m, got {self.approach_length}")
        _check(6 <= self.kerb_radius <= 15, f"kerb_radius must be 6..15 m, got {self.kerb_radius}")
        _check(15 <= self.minor_speed_limit_mph <= self.speed_limit_mph,
               f"minor_speed_limit_mph must be 15..speed_limit_mph, got {self.minor_speed_limit_mph}")


def build_t_junction(params: TJunctionParams | None = None) -> Scenario:
    """T-junction scene: the SDC stops at the sign, waits for a gap and turns left; a second car
    queues behind it; major-road traffic both ways, a cyclist and a parked car."""
    p = params or TJunctionParams()
    rng = np.random.default_rng(p.seed)
    w, length = p.lane_width, p.approach_length
    half = w + p.shoulder_width
    stop = half + p.kerb_radius + 1.0
    reach = stop + length
    arms = (_EAST, _WEST, _SOUTH)
    m = _MapBuilder(_Frame(p.origin, np.radians(p.yaw_deg)))
    speed = {_EAST: p.speed_limit_mph, _WEST: p.speed_limit_mph, _SOUTH: p.minor_speed_limit_mph}
    for a in arms:
        ang = _ARM_ANGLES[a]
        m.lane(("in", a), _line(_arm_xy(ang, reach, w / 2), _arm_xy(ang, stop, w / 2)), LaneType.SURFACE_STREET,
               speed[a])
        m.lane(("out", a), _line(_arm_xy(ang, stop, -w / 2), _arm_xy(ang, reach, -w / 2)), LaneType.SURFACE_STREET,
               speed[a])
    _kerb_edges(m, arms, reach, half, p.kerb_radius)  # beyond the parking shoulders, whose lines bound the lanes
    for a in arms:
        centre = _arm_line(m, a, 0.0, stop, reach, RoadLineType.SOLID_DOUBLE_YELLOW)
        for side, t in (("in", w), ("out", -w)):
            lid = m.ids[side, a]
            shoulder = _arm_line(m, a, t, stop, reach, RoadLineType.SOLID_SINGLE_WHITE)
            m.bound(lid, "left", _segment(m, lid, centre, RoadLineType.SOLID_DOUBLE_YELLOW))
            m.bound(lid, "right", _segment(m, lid, shoulder, RoadLineType.SOLID_SINGLE_WHITE))
    for a in arms:
        for b in arms:
            if b != a:
                kind = _turn_kind(a, b)
                radius = p.kerb_radius + half - w / 2 if kind == "right" else None
                _junction_lane(m, (kind, a), m.ids["in", a], m.ids["out", b], speed[a], radius)
    minor = [m.ids[_turn_kind(_SOUTH, b), _SOUTH] for b in (_WEST, _EAST)]
    m.stop_sign(minor, _arm_xy(_ARM_ANGLES[_SOUTH], stop, half + 0.5))

    def vehicle(arm: int, to: int, dist: float, speed_now: float) -> _Agent:
        cross = m.ids[_turn_kind(arm, to), arm]
        route = _route(m, [m.ids["in", arm], cross, m.ids["out", to]])
        size = _vehicle_size(rng)
        stop_s = route.lane_starts[cross]
        dist += float(rng.uniform(-1.5, 1.5))
        stops = (_Stop(stop_s),) if arm == _SOUTH else ()
        return _agent(ObjectType.VEHICLE, route, size, stop_s - dist - size[0] / 2,
                      speed_now + float(rng.uniform(-0.4, 0.4)), wish=float(rng.uniform(0.95, 1.08)), stops=stops)

    agents = [
        vehicle(_SOUTH, _WEST, 22.0, 7.0),  # SDC: stops at the sign, waits for a gap, turns left
        vehicle(_EAST, _WEST, 8.0, 12.0),
        vehicle(_WEST, _EAST, 8.0, 11.0),
        vehicle(_EAST, _WEST, length + 70.0, 13.0),  # enters the map mid-log
        vehicle(_WEST, _SOUTH, 30.0, 8.0),  # turns right into the minor road, no conflict with the SDC
        vehicle(_SOUTH, _EAST, 38.0, 7.0),  # queues behind the SDC, then turns right
        vehicle(_WEST, _EAST, length + 60.0, 13.0),
    ][:p.num_vehicles]
    # A cyclist keeping to the right of the westbound lane, and a car parked in the north shoulder.
    bike = _route(m, [m.ids["in", _EAST], m.ids["thru", _EAST], m.ids["out", _WEST]])
    bike = replace(bike, points=_offset(bike.points, -0.9))
    agents.append(_agent(ObjectType.CYCLIST, bike, (1.8, 0.8, 1.7), length - 75.0 + float(rng.uniform(-3.0, 3.0)),
                         5.0 + float(rng.uniform(-0.5, 0.5)), wish=0.4))
    park_at = float(rng.uniform(35.0, 55.0))
    parked = _line(_arm_xy(_ARM_ANGLES[_WEST], park_at - 5.0, -(w + p.shoulder_width / 2)),
                   _arm_xy(_ARM_ANGLES[_WEST], park_at + 5.0, -(w + p.shoulder_width / 2)))
    agents.append(_agent(ObjectType.VEHICLE, _Route(parked, np.zeros(len(parked)), {}), _vehicle_size(rng), 5.0, 0.0,
                         reactive=False))
    box = (-stop, -stop, stop, half)  # junction area in the local frame (x0, y0, x1, y1)
    s, v = _simulate(agents, np.zeros((NUM_STEPS, 0), np.int8), box)
    return _scenario("t_junction", p.seed, m, agents, s, v, _no_signals(), [(0, 1), (2, 1), (1, 2)],
                     interest=(0, 3))


# ---------------------------------------------------------------------------------------------
# Highway with an on-ramp


@dataclass(frozen=True)
class HighwayMergeParams:
    """A one-way freeway with ``lanes`` lanes and an on-ramp from the right whose lane runs on as an
    acceleration lane and tapers into the rightmost lane, where the mainline lanes are split."""

    seed: int = 0
    lanes: int = 3
    lane_width: float = 3.6
    length: float = 400.0  # mainline length (m); the merge ends 250 m from the start
    speed_limit_mph: float = 65.0
    ramp_speed_limit_mph: float = 55.0
    num_vehicles: int = 9
    origin: tuple[float, float] = (1850.0, -120.0)
    yaw_deg: float = -20.0

    def __post_init__(self) -> None:
        _check_common(self.seed, self.lane_width, self.speed_limit_mph, self.num_vehicles, 9, 4)
        _check(2 <= self.lanes <= 3, f"lanes must be 2..3, got {self.lanes}")
        _check(350 <= self.length <= 800, f"length must be 350..800 m, got {self.length}")
        _check(45 <= self.speed_limit_mph <= 80, f"a freeway needs 45..80 mph, got {self.speed_limit_mph}")
        _check(25 <= self.ramp_speed_limit_mph <= self.speed_limit_mph,
               f"ramp_speed_limit_mph must be 25..speed_limit_mph, got {self.ramp_speed_limit_mph}")


_GORE_X, _TAPER_X, _MERGE_X = 120.0, 190.0, 250.0  # ramp parallel from the gore, taper, merge end
_RAMP_ANGLE, _RAMP_RADIUS, _RAMP_STRAIGHT = np.radians(8.0), 300.0, 80.0


def _ramp_centreline(w: float) -> tuple[np.ndarray, np.ndarray]:
    """Ramp lane (entry curve, acceleration lane, taper into lane 0) and its entry part up to the gore."""
    tangent = _RAMP_RADIUS * np.tan(_RAMP_ANGLE / 2)
    corner = np.array([_GORE_X - tangent, -w])
    start = corner - (tangent + _RAMP_STRAIGHT) * _unit(_RAMP_ANGLE)
    entry = _turn(start, _RAMP_ANGLE, np.array([_GORE_X, -w]), 0.0, _RAMP_RADIUS)
    x = np.linspace(_TAPER_X, _MERGE_X, round((_MERGE_X - _TAPER_X) / _DENSE) + 1)
    taper = np.stack([x, -w + w * (1 - np.cos(np.pi * (x - _TAPER_X) / (_MERGE_X - _TAPER_X))) / 2], axis=1)
    taper[-1] = (_MERGE_X, 0.0)
    return _resample(np.vstack([entry, taper])), entry


def build_highway_merge(params: HighwayMergeParams | None = None) -> Scenario:
    """Highway scene: a car changes from lane 0 to lane 1 ahead of the SDC, a ramp car merges into
    the gap it leaves, other cars enter and leave the map."""
    p = params or HighwayMergeParams()
    rng = np.random.default_rng(p.seed)
    w, n, length = p.lane_width, p.lanes, p.length
    m = _MapBuilder(_Frame(p.origin, np.radians(p.yaw_deg)))
    for k in range(n):  # lane 0 rightmost; lanes split where the ramp lane ends
        m.lane(("up", k), _line((0.0, k * w), (_MERGE_X, k * w)), LaneType.FREEWAY, p.speed_limit_mph)
        m.lane(("down", k), _line((_MERGE_X, k * w), (length, k * w)), LaneType.FREEWAY, p.speed_limit_mph)
        m.connect(m.ids["up", k], m.ids["down", k])
    ramp_points, entry = _ramp_centreline(w)
    ramp = m.lane(("ramp",), ramp_points, LaneType.FREEWAY, p.ramp_speed_limit_mph)
    m.connect(ramp, m.ids["down", 0])

    left_edge = m.road_edge(_line((length, (n - 0.5) * w + 1.0), (0.0, (n - 0.5) * w + 1.0)))
    gore = np.vstack([_line((0.0, -w / 2), (_GORE_X, -w / 2)), _offset(entry, w / 2)[::-1]])
    gore_edge = m.road_edge(_resample(gore))
    outer_edge = m.road_edge(_resample(np.vstack([_offset(ramp_points, -w / 2), [(length, -w / 2)]])))
    separators = [m.road_line(_line((0.0, (k + .5) * w), (length, (k + .5) * w)), RoadLineType.BROKEN_SINGLE_WHITE)
                  for k in range(n - 1)]
    accel_line = m.road_line(_line((_GORE_X, -w / 2), (_TAPER_X, -w / 2)), RoadLineType.BROKEN_SINGLE_WHITE)

    broken = RoadLineType.BROKEN_SINGLE_WHITE
    for part in ("up", "down"):
        for k in range(n):
            lid = m.ids[part, k]
            left = (separators[k], broken) if k < n - 1 else (left_edge, _KERB)
            m.bound(lid, "left", _segment(m, lid, *left))
            if k > 0:
                m.bound(lid, "right", _segment(m, lid, separators[k - 1], broken))
                m.full_neighbours(m.ids[part, k], m.ids[part, k - 1], _segment(m, lid, separators[k - 1], broken))
    up0, down0 = m.ids["up", 0], m.ids["down", 0]
    i_gore, i_taper = (_nearest_index(m.local[up0], np.array([x, 0.0])) for x in (_GORE_X, _TAPER_X))
    r_gore, r_taper = (_nearest_index(ramp_points, np.array([x, -w])) for x in (_GORE_X, _TAPER_X))
    m.bound(up0, "right", _segment(m, up0, gore_edge, _KERB, 0, i_gore),
            _segment(m, up0, accel_line, broken, i_gore, i_taper))
    m.bound(down0, "right", _segment(m, down0, outer_edge, _KERB))
    m.bound(ramp, "left", _segment(m, ramp, gore_edge, _KERB, 0, r_gore),
            _segment(m, ramp, accel_line, broken, r_gore, r_taper))
    m.bound(ramp, "right", _segment(m, ramp, outer_edge, _KERB))
    # Lane 0 and the ramp are neighbours from the gore to the merge: a dashed line, then the taper.
    m.neighbours(up0, ramp, (i_gore, m.last_index(up0)), (r_gore, m.last_index(ramp)),
                 (_segment(m, up0, accel_line, broken, i_gore, i_taper), _segment(m, up0, 0, 0, i_taper)),
                 (_segment(m, ramp, accel_line, broken, r_gore, r_taper), _segment(m, ramp, 0, 0, r_taper)))

    mainline = [_route(m, [m.ids["up", k], m.ids["down", k]]) for k in range(n)]

    def vehicle(route: _Route, s0: float, speed: float) -> _Agent:
        return _agent(ObjectType.VEHICLE, route, _vehicle_size(rng), s0 + float(rng.uniform(-2.0, 2.0)),
                      speed + float(rng.uniform(-0.4, 0.4)), wish=float(rng.uniform(0.88, 0.97)))

    # A courtesy lane change from lane 0 to lane 1 ahead of the ramp, which frees the gap the ramp
    # vehicle merges into.
    change_at = 105.0 + float(rng.uniform(0.0, 10.0))
    x = np.linspace(0.0, length, round(length / _DENSE) + 1)
    blend = np.clip((x - change_at) / 90.0, 0.0, 1.0)
    change = _resample(np.stack([x, w * (1 - np.cos(np.pi * blend)) / 2], axis=1))
    change_route = _Route(change, np.full(len(change), p.speed_limit_mph * MPH), {})
    top = n - 1
    agents = [
        vehicle(mainline[1], 35.0, 25.5),  # SDC, lane 1: the lane change happens ahead of it
        vehicle(change_route, 75.0, 24.5),
        vehicle(_route(m, [ramp, down0]), 92.0, 20.0),
        vehicle(mainline[0], -25.0, 25.5),  # enters the map mid-log
        vehicle(mainline[0], 150.0, 25.0),
        vehicle(mainline[1], 170.0, 26.5),  # leaves the map at the end
        vehicle(mainline[top], 100.0, 27.5),
        vehicle(mainline[top], -10.0, 27.5),
        vehicle(mainline[1], -40.0, 25.5),
    ][:p.num_vehicles]
    s, v = _simulate(agents, np.zeros((NUM_STEPS, 0), np.int8))
    return _scenario("highway_merge", p.seed, m, agents, s, v, _no_signals(), [(0, 1), (1, 2), (2, 2)],
                     interest=(1, 2))


# ---------------------------------------------------------------------------------------------
# Registry and writing

_PARAMS: dict[str, type] = {"four_way": FourWayParams, "highway_merge": HighwayMergeParams,
                            "t_junction": TJunctionParams}
SYNTHETIC_LAYOUTS: dict[str, Callable[..., Scenario]] = {
    "four_way": build_four_way, "highway_merge": build_highway_merge, "t_junction": build_t_junction,
}


def build_synthetic(layout_name: str, **params) -> Scenario:
    """The scenario of a layout, with parameters as keywords of that layout's params class."""
    if layout_name not in SYNTHETIC_LAYOUTS:
        raise KeyError(f"unknown synthetic layout {layout_name!r}; known: {', '.join(SYNTHETIC_LAYOUTS)}")
    return SYNTHETIC_LAYOUTS[layout_name](_PARAMS[layout_name](**params))


def write_synthetic(layout_name: str, path: str | os.PathLike[str], **params) -> Scenario:
    """Write one synthetic scenario as a one-record TFRecord file; returns it."""
    scenario = build_synthetic(layout_name, **params)
    write_tfrecord(path, [encode_scenario(scenario)])
    return scenario


BUNDLED_FILES = ("four_way", "highway_merge", "t_junction")  # one record each, plus mixed.tfrecord with all


def write_bundled(folder: str | os.PathLike[str]) -> list[str]:
    """Write the bundled files (default parameters) into ``folder``; returns their paths."""
    os.makedirs(folder, exist_ok=True)
    records = {name: encode_scenario(build_synthetic(name)) for name in BUNDLED_FILES}
    paths = []
    for name, data in [*((n, [r]) for n, r in records.items()), ("mixed", list(records.values()))]:
        path = os.path.join(folder, f"{name}.tfrecord")
        write_tfrecord(path, data)
        paths.append(path)
    return paths
