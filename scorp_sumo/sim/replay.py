"""The log's replayed agents (pedestrians, cyclists, parked and unroutable vehicles) as SUMO sees them.

They follow the log exactly, and they are in SUMO: each one is a vehicle of its own size (vehicle
class ``ignoring``, so it may stand anywhere: a sidewalk, a lane, a parking lot) placed at its logged
pose with moveToXY whenever that pose changes, at its logged speed, so that background vehicles brake
behind a pedestrian standing in their lane or a car parked half on it. One whose front is within
`LANE_REACH` of a lane's centre line counts on that lane for SUMO's drivers; farther, SUMO places it off
the network, where no driver sees it (a pedestrian on a sidewalk, a car in a parking lot). SUMO drives
none of them; they enter when their log becomes valid and leave when it ends. Being SUMO state, they
are part of every branch.
"""

from __future__ import annotations

import libsumo
import numpy as np

from scorp_sumo.bundle import Bundle
from scorp_sumo.scene_arrays import AGENT_TYPES
from scorp_sumo.sim.poses import to_sumo

_WOMD_KIND = {1: 0, 2: 1, 3: 2}  # WOMD ObjectType → AGENT_TYPES index (others: "other")
_GUI_SHAPE = {0: "passenger", 1: "pedestrian", 2: "bicycle"}
_ROUTE = "scorp_replay"
# moveToXY's lane search radius (m) for replayed agents; it also bounds the call's cost, which grows with the
# lanes in reach (on converted WOMD nets, 0.5 m points: ~25 us at 2 m, ~500 us at 100 m).
LANE_REACH = 2.0
_SAME = 1e-6  # m and rad: a pose that did not change is not sent again


class LogReplay:
    """Per log step, the replayed agents' ids and rows, and their placement in the running SUMO."""

    def __init__(self, bundle: Bundle | None) -> None:
        self.steps: dict[int, tuple[list[str], np.ndarray]] = {}
        self.in_sumo: set[str] = set()
        self._placed: dict[str, tuple[float, float, float, float]] = {}  # id → front x, y, angle, speed sent last
        self._types: dict[str, tuple[float, float, int]] = {}  # id → length, width, kind (its vType)
        if bundle is None:
            return
        t = bundle.tracks
        index = np.concatenate([t.where("replay"), t.where("parked")])
        ids = [f"log{int(t.ids[i])}" for i in index]
        kind = np.array([_WOMD_KIND.get(int(t.object_type[i]), len(AGENT_TYPES) - 1) for i in index], np.float64)
        for j, i in enumerate(index):
            k = np.flatnonzero(t.valid[i])
            if k.size:
                self._types[ids[j]] = (float(np.median(t.length[i, k])), float(np.median(t.width[i, k])), int(kind[j]))
        for k in range(bundle.num_steps):
            present = t.valid[index, k]
            i = index[present]
            rows = np.stack([t.x[i, k], t.y[i, k], t.heading[i, k], np.hypot(t.vx[i, k], t.vy[i, k]),
                             t.length[i, k], t.width[i, k], kind[present]], axis=1)
            self.steps[k] = ([ids[j] for j in np.flatnonzero(present)], rows)

    @property
    def ids(self) -> tuple[str, ...]:
        """Every replayed agent's id."""
        return tuple(self._types)

    def rows(self, k: int) -> tuple[list[str], np.ndarray]:
        """Ids and (R, 7) rows x, y, heading, speed, length, width, kind (box centres) at log step ``k``."""
        return self.steps.get(k, ([], np.zeros((0, 7))))

    def start(self, first_edge: str) -> None:
        """After SUMO (re)started: no agent in SUMO yet; their route is a single edge (moveToXY maps them anywhere)."""
        self.in_sumo, self._placed = set(), {}
        if self._types:
            libsumo.route.add(_ROUTE, [first_edge])

    def place(self, k: int) -> None:
        """Before the step that ends at log step ``k``: agents valid at ``k`` at their logged pose, the others out."""
        if not self.steps and not self.in_sumo:
            return
        ids, rows = self.rows(k)
        for vid in self.in_sumo - set(ids):
            libsumo.vehicle.remove(vid)
            self.in_sumo.discard(vid)
            self._placed.pop(vid, None)
        if not ids:
            return
        fx, fy, angle = to_sumo(rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 4])
        for vid, x, y, a, v in zip(ids, fx.tolist(), fy.tolist(), angle.tolist(), rows[:, 3].tolist(), strict=True):
            if vid not in self.in_sumo:
                self._add(vid)
            last = self._placed.get(vid)
            if last is None or abs(x - last[0]) + abs(y - last[1]) + abs(a - last[2]) > _SAME:
                libsumo.vehicle.moveToXY(vid, "", -1, x, y, a, 2, LANE_REACH)
            else:
                v = 0.0  # standing: SUMO must not move it on by its logged speed
            if last is None or v != last[3]:
                libsumo.vehicle.setSpeed(vid, v)  # what followers react to; SUMO never moves it by itself
            self._placed[vid] = (x, y, a, v)

    def arrived(self, ids: tuple[str, ...]) -> None:
        """SUMO ended some of them (one standing at the end of a dead-end lane, say): they come back next step."""
        self.in_sumo.difference_update(ids)
        for vid in ids:
            self._placed.pop(vid, None)

    def _add(self, vid: str) -> None:
        length, width, kind = self._types[vid]
        type_id = f"{_ROUTE}_{vid}"
        if type_id not in libsumo.vehicletype.getIDList():
            libsumo.vehicletype.copy("DEFAULT_VEHTYPE", type_id)
            libsumo.vehicletype.setVehicleClass(type_id, "ignoring")
            libsumo.vehicletype.setLength(type_id, max(length, 0.1))
            libsumo.vehicletype.setWidth(type_id, max(width, 0.1))
            libsumo.vehicletype.setMinGap(type_id, 0.0)
            libsumo.vehicletype.setShapeClass(type_id, _GUI_SHAPE.get(kind, "passenger"))
        libsumo.vehicle.add(vid, _ROUTE, typeID=type_id, depart="now")
        libsumo.vehicle.setSpeedMode(vid, 0)
        libsumo.vehicle.setLaneChangeMode(vid, 0)
        self.in_sumo.add(vid)
