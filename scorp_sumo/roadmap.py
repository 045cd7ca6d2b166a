"""The road map the planner encodes, read from a SUMO network (internal junction lanes included) or from
the map features of a WOMD scenario.

Every lane is cut into chunks of at most M_w points spaced ``spacing`` metres apart; the outer
borders of every edge become road-edge polylines; pedestrian crossings become crosswalks. Traffic
lights become one token per controlled link: the stop point at the end of the incoming lane, the
heading of the link's junction lane, and the link's state. Built once per network; selecting the
nearest chunks for a scene is then a few vectorised numpy operations.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import sumolib

from scorp_sumo.scene_arrays import MAP_TYPES, TL_STATES

if TYPE_CHECKING:  # the simulation side does not load the WOMD decoder
    from converters.womd.types import Scenario, SignalTable

# SUMO link state characters → TL_STATES index.
_TL_CHAR = {"r": 1, "R": 1, "s": 1, "u": 2, "y": 2, "Y": 2, "g": 3, "G": 3, "o": 0, "O": 0}
# WOMD TrafficSignalLaneState → the SUMO link character of the same meaning: (ARROW_, FLASHING_)STOP red,
# (ARROW_, FLASHING_)CAUTION yellow, (ARROW_)GO green; UNKNOWN (0) has none.
_WOMD_CHAR = {1: "r", 4: "r", 7: "r", 2: "y", 5: "y", 8: "y", 3: "G", 6: "G"}
_BIKE_LANE = 3  # WOMD LaneType.BIKE_LANE
_CROSSWALK = MAP_TYPES.index("crosswalk")
_CROSSING = -1  # a SUMO crossing: one crosswalk piece, not resampled


def _resample(shapes: list[np.ndarray], spacing: float) -> list[np.ndarray]:
    """(P_i, 2) polylines → each one's points every ``spacing`` metres along it (ends kept; one point if it has no
    length). One pass over all of them: their arclengths are laid end to end, 1 m apart, for one interpolation."""
    if not shapes:
        return []
    counts = np.array([len(shape) for shape in shapes])
    first = np.concatenate([[0], np.cumsum(counts)[:-1]])  # (S,) index of each shape's first point
    pts = np.concatenate(shapes)  # (P, 2)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)  # (P - 1,)
    seg[first[1:] - 1] = 1.0  # the gap from one shape's last point to the next one's first
    s = np.concatenate([[0.0], np.cumsum(seg)])  # (P,)
    start, length = s[first], s[first + counts - 1] - s[first]  # (S,), (S,)
    inner = np.where(length > 0, np.ceil(length / spacing), 0).astype(np.int64)  # stations before the end
    per = inner + (length > 0)  # (S,) stations per shape (the end included), 1 without length
    per = np.maximum(per, 1)
    offsets = np.concatenate([[0], np.cumsum(per)[:-1]])
    k = np.arange(per.sum()) - np.repeat(offsets, per)  # station index within its shape
    owner = np.repeat(np.arange(len(shapes)), per)
    stations = start[owner] + np.minimum(k * spacing, length[owner])  # the last station of each shape: its end
    xy = np.stack([np.interp(stations, s, pts[:, 0]), np.interp(stations, s, pts[:, 1])], axis=1)
    return np.split(xy, offsets[1:])


def _chunks(points: np.ndarray, width: int) -> list[np.ndarray]:
    """Consecutive chunks of at most ``width`` points that share their end points."""
    if len(points) <= width:
        return [points]
    step = width - 1
    return [points[i:i + width] for i in range(0, len(points) - 1, step) if len(points[i:i + width]) >= 2]


def _chunked(shapes: list[tuple[np.ndarray, int]], spacing: float, width: int) -> list[tuple[np.ndarray, int]]:
    """(polyline, type) → (chunk, type) for every chunk of every resampled polyline, in order; a SUMO crossing
    (type `_CROSSING`) is one crosswalk piece as it is."""
    resampled = iter(_resample([shape for shape, kind in shapes if kind != _CROSSING], spacing))
    return [(shape, _CROSSWALK) if kind == _CROSSING else (chunk, kind) for shape, kind in shapes
            for chunk in ([shape] if kind == _CROSSING else _chunks(next(resampled), width))]


def _lane_type(lane: sumolib.net.lane.Lane) -> int:
    if lane.getEdge().getFunction() == "internal":
        return MAP_TYPES.index("lane_internal")
    allowed = lane.getPermissions()
    if "bicycle" in allowed and "passenger" not in allowed:
        return MAP_TYPES.index("lane_bike")
    return MAP_TYPES.index("lane_vehicle")


def _pack(pieces: list[tuple[np.ndarray, int]], width: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(chunk, type) pieces → points (C, W, 2) padded with each chunk's last point, valid (C, W), type (C,),
    centre (C, 2)."""
    points = np.zeros((len(pieces), width, 2))
    valid = np.zeros((len(pieces), width), bool)
    for k, (chunk, _) in enumerate(pieces):
        points[k, :len(chunk)] = chunk
        points[k, len(chunk):] = chunk[-1]
        valid[k, :len(chunk)] = True
    centre = (points * valid[..., None]).sum(1) / np.maximum(valid.sum(1, keepdims=True), 1)
    return points, valid, np.array([t for _, t in pieces], np.int64), centre


def _heading_at(shape: np.ndarray, point: np.ndarray) -> float | None:
    """Heading of the segment of polyline ``shape`` (P, 2) nearest to ``point`` (2,); None without a segment."""
    a, d = shape[:-1], np.diff(shape, axis=0)
    length2 = (d * d).sum(1)
    keep = length2 > 1e-12
    if not keep.any():
        return None
    a, d, length2 = a[keep], d[keep], length2[keep]
    t = np.clip(((point - a) * d).sum(1) / length2, 0.0, 1.0)
    nearest = int(np.argmin(np.linalg.norm(a + t[:, None] * d - point, axis=1)))
    return float(np.arctan2(d[nearest, 1], d[nearest, 0]))


def womd_tl_states(signals: SignalTable, step: int) -> dict[str, str]:
    """The logged signal states at ``step`` as `RoadMap.tl_states` takes them for a `RoadMap.from_scenario` map:
    {lane id: one SUMO link character} (red, yellow or green; lanes unreported or UNKNOWN at the step are left out)."""
    return {str(lane): _WOMD_CHAR[state]
            for lane, state in zip(signals.lane_ids.tolist(), signals.states[step].tolist(), strict=True)
            if state in _WOMD_CHAR}


def _offset(shape: np.ndarray, distance: float) -> np.ndarray:
    """Polyline shifted ``distance`` metres to its left (per-vertex averaged normals)."""
    d = np.diff(shape, axis=0)
    n = np.stack([-d[:, 1], d[:, 0]], axis=1) / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    vertex = np.concatenate([n[:1], n[:-1] + n[1:], n[-1:]])
    vertex /= np.maximum(np.linalg.norm(vertex, axis=1, keepdims=True), 1e-9)
    return shape + distance * vertex


@dataclass(frozen=True)
class RoadMap:
    """All map chunks and traffic-light links of one network or WOMD scenario, in SUMO (= WOMD) coordinates."""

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
        shapes: list[tuple[np.ndarray, int]] = []  # in network order; crossings are kept as they are
        for edge in net.getEdges(withInternal=True):
            function = edge.getFunction()
            lanes = edge.getLanes()
            for lane in lanes:
                shape = np.asarray(lane.getShape(), np.float64)[:, :2]
                if len(shape) < 2:
                    continue
                if function == "crossing":
                    shapes.append((shape, _CROSSING))
                elif function != "walkingarea" and lane.getPermissions() != {"pedestrian"}:
                    shapes.append((shape, _lane_type(lane)))
            if function in ("", "normal") and lanes:
                for lane, side in ((lanes[0], -1.0), (lanes[-1], 1.0)):
                    shape = np.asarray(lane.getShape(), np.float64)[:, :2]
                    if len(shape) >= 2:
                        shapes.append((_offset(shape, side * lane.getWidth() / 2), MAP_TYPES.index("road_edge")))
        pieces = _chunked(shapes, spacing, width)
        points, valid, kinds, centre = _pack(pieces, width)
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
        return cls(points, valid, kinds, centre, tuple(tl_ids),
                   np.array(tl_index, np.int64), np.array(tl_link, np.int64),
                   np.array(tl_pose, np.float64).reshape(-1, 3))

    @classmethod
    def from_scenario(cls, scenario: Scenario, width: int = 30, spacing: float = 1.0) -> RoadMap:
        """The road map of a WOMD scenario's own map features, in WOMD coordinates (no SUMO network needed).

        Lanes (bike lanes as lane_bike, all others as lane_vehicle), road edges and crosswalk outlines, resampled
        and chunked as `from_net` does; road lines, speed bumps, driveways and stop signs are left out, as a SUMO
        map has none. One light token per lane of the signal table that the map holds: tl_ids[k] is the lane id,
        pose the lane's first reported stop point and the heading of the lane segment nearest to it; the states
        at a step are ``tl_states(womd_tl_states(scenario.signals, step))``.
        """
        bike, vehicle = MAP_TYPES.index("lane_bike"), MAP_TYPES.index("lane_vehicle")
        shapes = [(lane.polyline[:, :2], bike if lane.type == _BIKE_LANE else vehicle)
                  for lane in scenario.lanes.values()]
        shapes += [(edge.polyline[:, :2], MAP_TYPES.index("road_edge")) for edge in scenario.road_edges.values()]
        shapes += [(np.concatenate([c.polygon, c.polygon[:1]])[:, :2], MAP_TYPES.index("crosswalk"))
                   for c in scenario.crosswalks.values()]
        pieces = _chunked([(shape, kind) for shape, kind in shapes if len(shape) >= 2], spacing, width)
        tl_ids, tl_pose = [], []
        sig = scenario.signals
        for lane_id, stop in zip(sig.lane_ids.tolist(), sig.stop_points[:, :2], strict=True):
            lane = scenario.lanes.get(lane_id)
            heading = None if lane is None else _heading_at(lane.polyline[:, :2], stop)
            if heading is not None:
                tl_ids.append(str(lane_id))
                tl_pose.append((stop[0], stop[1], heading))
        count = len(tl_ids)
        return cls(*_pack(pieces, width), tuple(tl_ids), np.arange(count, dtype=np.int64), np.zeros(count, np.int64),
                   np.array(tl_pose, np.float64).reshape(-1, 3))

    def tl_states(self, states: dict[str, str]) -> np.ndarray:
        """{tls id: SUMO state string} → (K,) TL_STATES index per controlled link (unknown if absent)."""
        out = np.zeros(len(self.tl_link), np.int64)
        for k, (t, link) in enumerate(zip(self.tl_index.tolist(), self.tl_link.tolist(), strict=True)):
            state = states.get(self.tl_ids[t], "")
            out[k] = _TL_CHAR.get(state[link], 0) if link < len(state) else 0
        return out


__all__ = ["TL_STATES", "RoadMap", "womd_tl_states"]
