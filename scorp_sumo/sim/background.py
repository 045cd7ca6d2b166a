"""What the routed background vehicles of a converted bundle do: follow their log until disturbed, or not.

Modes (`SimConfig.background`):

- ``log``: SUMO drives every routed vehicle (car following, junctions, reactions to the CAVs and to
  everyone else stay SUMO's), but each step its speed command is where the log has it next: the speed
  that closes the gap to its logged position, never more than its logged speed, on its logged lane
  where SUMO has that lane. Undisturbed, a run tracks the log; when a CAV brakes in front of one, SUMO's
  safe speed makes it brake; when a CAV leaves a gap, nothing pulls it past its logged speed. At
  junctions, logged agents ignore each other (the log settled who went first), not the CAVs; a light
  turning red stops them where there is room to stop, not by braking hard. A vehicle whose log has
  ended is left to SUMO's driver.
- ``sumo``: SUMO's own drivers from the logged start.
- ``replay``: every routed vehicle replays its log exactly and reacts to nothing (the non-reactive
  baseline of log-replay simulators); it leaves when its log does.

A vehicle SUMO inserts where the log does not have it (one whose log begins inside a junction, where
SUMO cannot insert, departs at the end of its approach lane) is moved to its logged pose first.
"""

from __future__ import annotations

import libsumo
import numpy as np
import shapely
import sumolib

from scorp_sumo.bundle import Bundle
from scorp_sumo.sim.poses import to_sumo

BACKGROUNDS = ("log", "sumo", "replay")
# speedMode bits: 1 safe speed, 8 right of way at junctions (red lights included, where there is room to
# stop); not 16, braking hard at a light turning red: the log shows what the driver did there. No
# acceleration or deceleration limits, so that the speed command (the log's) applies at once and safety can
# brake as hard as it must.
_LOG_SPEED_MODE = 1 | 8
# laneChangeMode: strategic changes (to stay on the route), and the logged lane asked by TraCI when safe.
_LOG_LANE_MODE = 0b10_0000_0001
_DEFAULT_SPEED_MODE, _DEFAULT_LANE_MODE = 31, 1621
_PLACED_M = 0.3  # an inserted vehicle farther than this from its logged pose is moved there
_LANE_REACH_M = 2.0  # a logged position counts on a lane whose centre line is this close
_NO_LIMIT = 10.0  # speed factor of a log-guided vehicle
# Car following of a log-guided vehicle: short headways and strong acceleration and braking, as in logs.
_LOG_TAU_S, _LOG_ACCEL, _LOG_DECEL = 0.5, 10.0, 7.5
_NEAR_JUNCTION_M = 5.0  # a replayed agent logged this close to a junction's shape can meet vehicles crossing it
_SMOOTH_STEPS = 5  # logged positions jitter by decimetres a step: the speed cap is their 0.5 s mean rate


class LogGuidance:
    """The routed vehicles' logs, and what the chosen mode does with them each step."""

    def __init__(self, bundle: Bundle | None, net: sumolib.net.Net, mode: str, dt: float,
                 replayed: tuple[str, ...] = ()) -> None:
        self.mode = mode if bundle is not None else "sumo"
        self.dt = dt
        self.ids: dict[str, int] = {}
        if bundle is None or self.mode == "sumo":
            return
        t = bundle.tracks
        rows = np.flatnonzero(t.sumo_id != "")
        self.ids = {str(t.sumo_id[i]): j for j, i in enumerate(rows)}
        self.num_steps = bundle.num_steps
        self.valid = t.valid[rows]  # (R, S)
        # The last logged step of each: a gap in a log (a few invalid steps) is bridged, its end is not.
        self.last = np.where(self.valid.any(axis=1), self.valid.shape[1] - 1 - np.argmax(self.valid[:, ::-1], 1), -1)
        heading = t.heading[rows].astype(np.float64)
        self.unit = np.stack([np.cos(heading), np.sin(heading)], axis=-1)  # (R, S, 2)
        fx, fy, self.angle = to_sumo(t.x[rows], t.y[rows], heading, t.length[rows])
        self.front = np.stack([fx, fy], axis=-1)  # (R, S, 2)
        self.speed = _smoothed_speed(self.front, self.valid, dt, np.hypot(t.vx[rows], t.vy[rows]).astype(np.float64))
        self.lane_edge, self.lane_index = _logged_lanes(net, self.front, self.unit, self.valid)
        # At junctions the log settled who went first among the logged agents (the replayed ones too: a
        # pedestrian SUMO counts on a junction lane would block every crossing lane); the CAVs are not ignored.
        # SUMO reads the list at every foe check, so each vehicle lists only the agents its junctions can meet.
        self._ignore = _junction_foes(bundle, net, rows, replayed)
        self.reset()

    def reset(self) -> None:
        """A new episode: no vehicle configured yet."""
        self._seen: set[str] = set()
        self._released: set[str] = set()
        self._factor: dict[str, float] = {}

    def guide(self, k: int, present: tuple[str, ...], skip: set[str]) -> None:
        """Before the step that ends at log step ``k``: commands for the routed vehicles in SUMO (not ``skip``)."""
        if self.mode == "sumo" or not self.ids:
            return
        veh = libsumo.vehicle
        after_log = k >= self.num_steps
        for vid in present:
            j = self.ids.get(vid)
            if j is None or vid in skip or vid in self._released:
                continue
            if after_log or k > self.last[j]:
                self._release(vid)
                continue
            if not self.valid[j, k]:
                continue  # inside a gap of its log: the last command holds
            if vid not in self._seen:
                self._first_sight(vid, j, k)
                continue
            if self.mode == "replay":
                self._place(vid, j, k)
                continue
            x, y = veh.getPosition(vid)
            ahead = (self.front[j, k, 0] - x) * self.unit[j, k, 0] + (self.front[j, k, 1] - y) * self.unit[j, k, 1]
            veh.setSpeed(vid, min(self.speed[j, k], max(ahead / self.dt, 0.0)))
            edge = self.lane_edge[j][k]
            if edge and veh.getRoadID(vid) == edge and veh.getLaneIndex(vid) != self.lane_index[j, k]:
                veh.changeLane(vid, int(self.lane_index[j, k]), 1.0)

    def _first_sight(self, vid: str, j: int, k: int) -> None:
        veh = libsumo.vehicle
        self._seen.add(vid)
        if self.mode == "replay":
            veh.setSpeedMode(vid, 0)
            veh.setLaneChangeMode(vid, 0)
            self._place(vid, j, k)
            return
        veh.setSpeedMode(vid, _LOG_SPEED_MODE)
        veh.setLaneChangeMode(vid, _LOG_LANE_MODE)
        veh.setParameter(vid, "junctionModel.ignoreIDs", self._ignore.get(vid, ""))
        # The log is its speed profile: SUMO's speed limits (curve speeds on junction lanes) must not cap it.
        # Its car following must let it keep to the log: the log's headways (tau), accelerations and braking.
        veh.setTau(vid, _LOG_TAU_S)
        veh.setAccel(vid, _LOG_ACCEL)
        veh.setDecel(vid, _LOG_DECEL)
        self._factor[vid] = veh.getSpeedFactor(vid)
        veh.setSpeedFactor(vid, _NO_LIMIT)
        x, y = veh.getPosition(vid)
        if not self.valid[j, k - 1] or np.hypot(self.front[j, k - 1, 0] - x, self.front[j, k - 1, 1] - y) > _PLACED_M:
            self._place(vid, j, k)  # inserted elsewhere (its log begins in a junction): to its logged pose first
        veh.setSpeed(vid, self.speed[j, k])

    def _place(self, vid: str, j: int, k: int) -> None:
        libsumo.vehicle.moveToXY(vid, "", -1, float(self.front[j, k, 0]), float(self.front[j, k, 1]),
                                 float(self.angle[j, k]), 7, _LANE_REACH_M)
        libsumo.vehicle.setSpeed(vid, self.speed[j, k])

    def _release(self, vid: str) -> None:
        self._released.add(vid)
        if self.mode == "replay":
            libsumo.vehicle.remove(vid)
            return
        if vid in self._seen:
            self.restore_driver(vid)

    def restore_driver(self, vid: str) -> None:
        """SUMO's own driver for ``vid`` from here on: its speed, speed factor, car-following parameters and
        speed and lane-change modes as before any guidance (a vehicle's log ended, or a CAV handed back)."""
        veh, vtype = libsumo.vehicle, libsumo.vehicletype
        kind = veh.getTypeID(vid)
        veh.setSpeed(vid, -1)
        if vid in self._factor:
            veh.setSpeedFactor(vid, self._factor[vid])
        veh.setTau(vid, vtype.getTau(kind))
        veh.setAccel(vid, vtype.getAccel(kind))
        veh.setDecel(vid, vtype.getDecel(kind))
        veh.setSpeedMode(vid, _DEFAULT_SPEED_MODE)
        veh.setLaneChangeMode(vid, _DEFAULT_LANE_MODE)


def _junction_foes(bundle: Bundle, net: sumolib.net.Net, routed_rows: np.ndarray, replayed: tuple[str, ...]
                   ) -> dict[str, str]:
    """Per routed vehicle, the space-separated ids of the other logged agents that can meet it at a junction: the
    routed ones whose route shares one of its route's nodes, the replayed ones logged near one of them."""
    t = bundle.tracks
    nodes: dict[str, set[str]] = {}
    for vehicle, route in sumolib.xml.parse_fast_nested(str(bundle.routes), "vehicle", ["id"], "route", ["edges"]):
        edges = [net.getEdge(e) for e in route.edges.split() if net.hasEdge(e)]
        nodes[vehicle.id] = {n.getID() for e in edges for n in (e.getFromNode(), e.getToNode())}
    junctions = [node for node in net.getNodes() if node.getType() != "dead_end"]
    if replayed and junctions:
        areas = [shapely.Polygon(node.getShape()) if len(node.getShape()) >= 3 else shapely.Point(node.getCoord())
                 for node in junctions]
        tree = shapely.STRtree([shapely.buffer(a, _NEAR_JUNCTION_M) for a in areas])
        by_id = {f"log{int(t.ids[i])}": i for i in range(len(t.ids))}
        for vid in replayed:
            i = by_id[vid]
            points = shapely.points(np.stack([t.x[i], t.y[i]], axis=-1)[t.valid[i]])
            nodes[vid] = {junctions[n].getID() for n in np.unique(tree.query(points)[1])}
    routed = [str(t.sumo_id[i]) for i in routed_rows]
    return {vid: " ".join(other for other in (*routed, *replayed)
                          if other != vid and nodes.get(other, set()) & nodes.get(vid, set()))
            for vid in routed}


def _smoothed_speed(front: np.ndarray, valid: np.ndarray, dt: float, fallback: np.ndarray) -> np.ndarray:
    """(R, S) speed along the logged front positions (R, S, 2), averaged over `_SMOOTH_STEPS` centred steps
    where the log is valid; ``fallback`` (R, S) where it has no consecutive valid steps."""
    step = np.zeros(valid.shape)
    both = valid[:, 1:] & valid[:, :-1]
    step[:, 1:] = np.where(both, np.hypot(*np.moveaxis(np.diff(front, axis=1), -1, 0)) / dt, 0.0)
    counted = np.zeros(valid.shape)
    counted[:, 1:] = both
    kernel = np.ones(_SMOOTH_STEPS)

    def window(a: np.ndarray) -> np.ndarray:
        return np.apply_along_axis(lambda row: np.convolve(row, kernel, mode="same"), 1, a)

    total, n = window(step), window(counted)
    return np.where(n > 0, total / np.maximum(n, 1), fallback)


def _logged_lanes(net: sumolib.net.Net, front: np.ndarray, unit: np.ndarray, valid: np.ndarray
                  ) -> tuple[list[list[str]], np.ndarray]:
    """The normal lane each logged front position (R, S, 2) lies on (within `_LANE_REACH_M` of its centre line,
    running the vehicle's way): per vehicle and step the edge id ('' for none) and the lane index."""
    lanes = [lane for edge in net.getEdges(withInternal=False) for lane in edge.getLanes()
             if lane.allows("passenger") and len(lane.getShape()) >= 2]
    r, s = valid.shape
    edges = [[""] * s for _ in range(r)]
    index = np.full((r, s), -1, np.int64)
    if not lanes:
        return edges, index
    lines = [shapely.LineString([p[:2] for p in lane.getShape()]) for lane in lanes]
    tree = shapely.STRtree(lines)
    rows, cols = np.nonzero(valid)
    points = shapely.points(front[rows, cols])
    (which, lane_of), _ = tree.query_nearest(points, max_distance=_LANE_REACH_M, return_distance=True,
                                             all_matches=False)
    line = np.array(lines, dtype=object)[lane_of]
    at = shapely.line_locate_point(line, points[which])
    a, b = shapely.line_interpolate_point(line, at - 0.5), shapely.line_interpolate_point(line, at + 0.5)
    direction = shapely.get_coordinates(b) - shapely.get_coordinates(a)  # (M, 2)
    agrees = (direction * unit[rows[which], cols[which]]).sum(axis=1) > 0.7 * np.hypot(*direction.T)
    for w, lane_id, ok in zip(which.tolist(), lane_of.tolist(), agrees.tolist(), strict=True):
        if ok:
            edges[rows[w]][cols[w]] = lanes[lane_id].getEdge().getID()
            index[rows[w], cols[w]] = lanes[lane_id].getIndex()
    return edges, index
