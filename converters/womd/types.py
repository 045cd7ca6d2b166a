"""Typed, numpy-backed view of one WOMD Scenario.

Everything here is plain data: arrays keep WOMD's own units and frame (metres, radians
counter-clockwise from +x, 10 Hz steps). Map features are keyed by their WOMD feature id.
The map feature types are slotted: the decoder sets their slots directly, thousands per scenario. Lane
neighbours and boundary segments, the most numerous, are named tuples, which the decoder builds in C.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import IntEnum
from typing import NamedTuple

import numpy as np


class ObjectType(IntEnum):
    UNSET = 0
    VEHICLE = 1
    PEDESTRIAN = 2
    CYCLIST = 3
    OTHER = 4


class LaneType(IntEnum):
    UNDEFINED = 0
    FREEWAY = 1
    SURFACE_STREET = 2
    BIKE_LANE = 3


class RoadLineType(IntEnum):
    UNKNOWN = 0
    BROKEN_SINGLE_WHITE = 1
    SOLID_SINGLE_WHITE = 2
    SOLID_DOUBLE_WHITE = 3
    BROKEN_SINGLE_YELLOW = 4
    BROKEN_DOUBLE_YELLOW = 5
    SOLID_SINGLE_YELLOW = 6
    SOLID_DOUBLE_YELLOW = 7
    PASSING_DOUBLE_YELLOW = 8


class RoadEdgeType(IntEnum):
    UNKNOWN = 0
    BOUNDARY = 1
    MEDIAN = 2


class SignalState(IntEnum):
    UNKNOWN = 0
    ARROW_STOP = 1
    ARROW_CAUTION = 2
    ARROW_GO = 3
    STOP = 4
    CAUTION = 5
    GO = 6
    FLASHING_STOP = 7
    FLASHING_CAUTION = 8


@dataclass(frozen=True)
class Tracks:
    """All objects of a scenario; every per-step array has shape (num_tracks, num_steps)."""

    ids: np.ndarray  # (N,) int64
    object_type: np.ndarray  # (N,) int8, ObjectType values
    x: np.ndarray  # (N, S) float64
    y: np.ndarray  # (N, S) float64
    z: np.ndarray  # (N, S) float64
    length: np.ndarray  # (N, S) float32
    width: np.ndarray  # (N, S) float32
    height: np.ndarray  # (N, S) float32
    heading: np.ndarray  # (N, S) float32, radians CCW from +x
    vx: np.ndarray  # (N, S) float32
    vy: np.ndarray  # (N, S) float32
    valid: np.ndarray  # (N, S) bool

    @property
    def num_tracks(self) -> int:
        return int(self.ids.shape[0])

    @property
    def num_steps(self) -> int:
        return int(self.valid.shape[1]) if self.valid.ndim == 2 else 0

    def index_of(self, track_id: int) -> int:
        hits = np.flatnonzero(self.ids == track_id)
        if hits.size == 0:
            raise KeyError(f"no track with id {track_id}")
        return int(hits[0])


class BoundarySegment(NamedTuple):
    lane_start_index: int
    lane_end_index: int
    boundary_feature_id: int
    boundary_type: int  # RoadLineType


class LaneNeighbor(NamedTuple):
    feature_id: int
    self_start_index: int
    self_end_index: int
    neighbor_start_index: int
    neighbor_end_index: int
    boundaries: tuple[BoundarySegment, ...] = ()


@dataclass(frozen=True, slots=True)
class Lane:
    id: int
    polyline: np.ndarray  # (P, 3) float64
    type: int  # LaneType
    speed_limit_mph: float
    interpolating: bool
    entry_lanes: tuple[int, ...] = ()
    exit_lanes: tuple[int, ...] = ()
    left_neighbors: tuple[LaneNeighbor, ...] = ()
    right_neighbors: tuple[LaneNeighbor, ...] = ()
    left_boundaries: tuple[BoundarySegment, ...] = ()
    right_boundaries: tuple[BoundarySegment, ...] = ()


@dataclass(frozen=True, slots=True)
class RoadLine:
    id: int
    type: int  # RoadLineType
    polyline: np.ndarray  # (P, 3) float64


@dataclass(frozen=True, slots=True)
class RoadEdge:
    id: int
    type: int  # RoadEdgeType
    polyline: np.ndarray  # (P, 3) float64


@dataclass(frozen=True)
class StopSign:
    id: int
    lanes: tuple[int, ...]
    position: np.ndarray  # (3,) float64


@dataclass(frozen=True, slots=True)
class PolygonFeature:
    """A crosswalk, speed bump or driveway."""

    id: int
    polygon: np.ndarray  # (P, 3) float64


@dataclass(frozen=True)
class SignalTable:
    """Per-step traffic signal states of every lane that any step reports.

    states[s, j] is the SignalState of lane lane_ids[j] at step s (UNKNOWN where that step does
    not report the lane, which `observed` tells apart from a reported UNKNOWN).
    """

    lane_ids: np.ndarray  # (L,) int64
    states: np.ndarray  # (S, L) int8
    observed: np.ndarray  # (S, L) bool
    stop_points: np.ndarray  # (L, 3) float64, first reported stop point per lane

    @property
    def num_lanes(self) -> int:
        return int(self.lane_ids.shape[0])


@dataclass(frozen=True)
class RequiredPrediction:
    track_index: int
    difficulty: int


@dataclass(frozen=True)
class Scenario:
    """One decoded WOMD scenario. `issues` lists non-fatal problems found while decoding."""

    scenario_id: str
    timestamps_seconds: np.ndarray  # (S,) float64
    current_time_index: int
    sdc_track_index: int
    tracks: Tracks
    lanes: dict[int, Lane]
    road_lines: dict[int, RoadLine]
    road_edges: dict[int, RoadEdge]
    stop_signs: dict[int, StopSign]
    crosswalks: dict[int, PolygonFeature]
    speed_bumps: dict[int, PolygonFeature]
    driveways: dict[int, PolygonFeature]
    signals: SignalTable
    objects_of_interest: tuple[int, ...] = ()
    tracks_to_predict: tuple[RequiredPrediction, ...] = ()
    # Order of map features in the record (kind, id): keeps encode(decode(x)) byte-exact.
    feature_order: tuple[tuple[str, int], ...] = ()
    issues: tuple[str, ...] = field(default=(), compare=False)

    @property
    def num_steps(self) -> int:
        return int(self.timestamps_seconds.shape[0])
