"""The road map the planner encodes, read from a SUMO network (internal junction lanes included).

Every lane is cut into chunks of at most M_w points spaced ``spacing`` metres apart; the outer
borders of every edge become road-edge polylines; pedestrian crossings become crosswalks. Traffic
lights become one token per controlled link: the stop point at the end of the incoming lane, the
heading of the link's junction lane, and the link's state. Built once per network; selecting the
nearest chunks for a scene is then a few vectorised numpy operations.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sumolib

from scorp_sumo.scene_arrays import MAP_TYPES, TL_STATES

# SUMO link state characters → TL_STATES index.
_TL_CHAR = {"r": 1, "R": 1, "s": 1, "u": 2, "y": 2, "Y": 2, "g": 3, "G": 3, "o": 0, "O": 0}


def _resample(shape: np.ndarray, spacing: float) -> np.ndarray:
    """(P, 2) polyline → points every ``spacing`` metres along it (ends kept)."""
    seg = np.linalg.norm(np.diff(shape, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] <= 0:
        return shape[:1]
    stations = np.append(np.arange(0.0, s[-1], spacing), s[-1])
    return np.stack([np.interp(stations, s, shape[:, 0]), np.interp(stations, s, shape[:, 1])], axis=1)


def _chunks(points: np.ndarray, width: int) -> list[np.ndarray]:
    """Consecutive chunks of at most ``width`` points that share their end points."""
    if len(points) <= width:
        return [points]
    step = width - 1
    return [points[i:i + width] for i in range(0, len(points) - 1, step) if len(points[i:i + width]) >= 2]


def _lane_type(lane: sumolib.net.lane.Lane) -> int:
    if lane.getEdge().getFunction() == "internal":
        return MAP_TYPES.index("lane_internal")
    allowed = lane.getPermissions()
    if "bicycle" in allowed and "passenger" not in allowed:
        return MAP_TYPES.index("lane_bike")
    return MAP_TYPES.index("lane_vehicle")


def _offset(shape: np.ndarray, distance: float) -> np.ndarray:
    """Polyline shifted ``distance`` metres to its left (per-vertex averaged normals)."""
    d = np.diff(shape, axis=0)
    n = np.stack([-d[:, 1], d[:, 0]], axis=1) / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    vertex = np.concatenate([n[:1], n[:-1] + n[1:], n[-1:]])
    vertex /= np.maximum(np.linalg.norm(vertex, axis=1, keepdims=True), 1e-9)
    return shape + distance * vertex


@dataclass(frozen=True)
class RoadMap:
    """All map chunks and traffic-light links of one network, in SUMO coordinates."""

    points: np.ndarray  # (C, W, 2) chunk points, padded with the last point
    valid: np.ndarray  # (C, W) bool
    type: np.ndarray  # (C,) int, index into MAP_TYPES
    centre: np.ndarray  # (C, 2) mean of each chunk's valid points (for nearest selection)
    tl_ids: tuple[str, ...]  # traffic lights, in the order of tl_index
    tl_index: np.ndarray  # (K,) int: which traffic light each link belongs to
    tl_link: np.ndarray  # (K,) int: link index within its traffic light's state string
    tl_pose: np.ndarray  # (K, 3) stop point and heading of each controlled link

    @classmethod
    def from_net(cls, net: sumolib.net.Net | str | Path, width: int = 30, spacing: float = 1.0) -> RoadMap:
        if not isinstance(net, sumolib.net.Net):
            net = sumolib.net.readNet(str(net), withInternal=True, withPedestrianConnections=True)
        pieces: list[tuple[np.ndarray, int]] = []
        for edge in net.getEdges(withInternal=True):
            function = edge.getFunction()
            lanes = edge.getLanes()
            for lane in lanes:
                shape = np.asarray(lane.getShape(), np.float64)[:, :2]
                if len(shape) < 2:
                    continue
                if function == "crossing":
                    pieces.append((shape, MAP_TYPES.index("crosswalk")))
                    continue
                if function == "walkingarea" or lane.getPermissions() == {"pedestrian"}:
                    continue
                pieces += [(c, _lane_type(lane)) for c in _chunks(_resample(shape, spacing), width)]
            if function in ("", "normal") and lanes:
                right, left = lanes[0], lanes[-1]
                for lane, side in ((right, -1.0), (left, 1.0)):
                    shape = np.asarray(lane.getShape(), np.float64)[:, :2]
                    if len(shape) >= 2:
                        border = _offset(shape, side * lane.getWidth() / 2)
                        pieces += [(c, MAP_TYPES.index("road_edge"))
                                   for c in _chunks(_resample(border, spacing), width)]
        count = len(pieces)
        points = np.zeros((count, width, 2))
        valid = np.zeros((count, width), bool)
        for k, (chunk, _) in enumerate(pieces):
            n = len(chunk)
            points[k, :n] = chunk
            points[k, n:] = chunk[-1]
            valid[k, :n] = True
        centre = (points * valid[..., None]).sum(1) / np.maximum(valid.sum(1, keepdims=True), 1)
        tl_ids, tl_index, tl_link, tl_pose = [], [], [], []
        for t, tls in enumerate(net.getTrafficLights()):
            tl_ids.append(tls.getID())
            for incoming, _outgoing, link in tls.getConnections():
                stop = np.asarray(incoming.getShape()[-1][:2], np.float64)
                prev = np.asarray(incoming.getShape()[-2][:2], np.float64)
                heading = float(np.arctan2(*(stop - prev)[::-1]))
                tl_index.append(t)
                tl_link.append(link)
                tl_pose.append((stop[0], stop[1], heading))
        return cls(points, valid, np.array([t for _, t in pieces], np.int64), centre, tuple(tl_ids),
                   np.array(tl_index, np.int64), np.array(tl_link, np.int64),
                   np.array(tl_pose, np.float64).reshape(-1, 3))

    def tl_states(self, states: dict[str, str]) -> np.ndarray:
        """{tls id: SUMO state string} → (K,) TL_STATES index per controlled link (unknown if absent)."""
        out = np.zeros(len(self.tl_link), np.int64)
        for k, (t, link) in enumerate(zip(self.tl_index.tolist(), self.tl_link.tolist(), strict=True)):
            state = states.get(self.tl_ids[t], "")
            out[k] = _TL_CHAR.get(state[link], 0) if link < len(state) else 0
        return out


__all__ = ["TL_STATES", "RoadMap"]
