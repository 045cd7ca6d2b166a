"""Who is who in a logged scenario: roles, and how each track enters the SUMO scenario.

Pure functions over `Tracks`: no SUMO here. A track becomes
- ``routed``: a vehicle that stays near the lanes (moving, or queued); map-matched to a SUMO route;
- ``parked``: a vehicle off the lanes that moves less than `min_displacement_m`; replayed in place;
- ``replay``: pedestrians, cyclists, other objects, and vehicles off the mapped lanes; replayed from the log;
- ``absent``: no valid state at or after the current time (nothing to simulate).
Map matching can still demote a ``routed`` candidate to ``replay`` with a reason.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import shapely

from converters.womd.types import ObjectType, Scenario

MOVING_M = 1.0  # a vehicle that moves more than this in its log is "moving", whatever else it does
ROLE_SDC = "sdc"
ROLE_PREDICT = "tracks_to_predict"
ROLE_INTEREST = "objects_of_interest"


@dataclass(frozen=True)
class AgentConfig:
    min_displacement_m: float = field(default=2.0, metadata={
        "help": "vehicles that move less than this over the log are parked (replayed, not routed)"})
    min_valid_steps: int = field(default=10, metadata={"help": "fewer valid steps than this: replayed, not routed"})
    lane_distance_m: float = field(default=2.0, metadata={
        "help": "a vehicle is on the lanes at a step when its centre is this close to a lane centreline"})
    on_lane_fraction: float = field(default=0.5, metadata={
        "help": "share of a vehicle's valid steps that must be on the lanes for it to be routed"})

    def __post_init__(self) -> None:
        if self.min_displacement_m < 0 or self.lane_distance_m <= 0:
            raise ValueError("AgentConfig: min_displacement_m must be >= 0 and lane_distance_m > 0")
        if self.min_valid_steps < 2:
            raise ValueError(f"AgentConfig.min_valid_steps must be >= 2, got {self.min_valid_steps}")
        if not 0.0 <= self.on_lane_fraction <= 1.0:
            raise ValueError(f"AgentConfig.on_lane_fraction must be in [0, 1], got {self.on_lane_fraction}")


@dataclass(frozen=True)
class AgentPlan:
    """How one track enters the SUMO scenario (before map matching)."""

    index: int
    track_id: int
    object_type: int
    roles: tuple[str, ...]
    disposition: str  # routed | parked | replay | absent
    reason: str
    depart_step: int  # first valid step at or after the current time; -1 when absent
    moving: bool  # a vehicle that moves more than MOVING_M in its log, wherever it drives (route coverage)


def roles_of(scenario: Scenario) -> list[tuple[str, ...]]:
    """Per track: which of SDC / tracks_to_predict / objects_of_interest it is."""
    predict = {p.track_index for p in scenario.tracks_to_predict}
    interest = set(scenario.objects_of_interest)
    out = []
    for i, track_id in enumerate(scenario.tracks.ids.tolist()):
        roles = []
        if i == scenario.sdc_track_index:
            roles.append(ROLE_SDC)
        if i in predict:
            roles.append(ROLE_PREDICT)
        if track_id in interest:
            roles.append(ROLE_INTEREST)
        out.append(tuple(roles))
    return out


def lane_distances(scenario: Scenario) -> np.ndarray:
    """(N, S) distance of each track centre to the nearest lane centreline (inf where invalid)."""
    t = scenario.tracks
    lines = [lane.polyline[:, :2] for lane in scenario.lanes.values() if len(lane.polyline) >= 2]
    out = np.full(t.valid.shape, np.inf)
    if not lines or not t.valid.any():
        return out
    tree = shapely.STRtree([shapely.LineString(line) for line in lines])
    points = shapely.points(t.x[t.valid], t.y[t.valid])
    _, dist = tree.query_nearest(points, return_distance=True, all_matches=False)
    out[t.valid] = dist
    return out


def plan_agents(scenario: Scenario, config: AgentConfig = AgentConfig()) -> list[AgentPlan]:
    """Classify every track; the reasons are the ones written to the bundle's report."""
    t = scenario.tracks
    near = lane_distances(scenario) <= config.lane_distance_m
    roles = roles_of(scenario)
    cti = scenario.current_time_index
    plans = []
    for i in range(t.num_tracks):
        valid = t.valid[i]
        steps = np.flatnonzero(valid)
        later = steps[steps >= cti]
        kind = int(t.object_type[i])
        displacement = float(np.hypot(np.ptp(t.x[i, steps]), np.ptp(t.y[i, steps]))) if steps.size else 0.0
        on_lanes = float(near[i, steps].mean()) if steps.size else 0.0
        is_vehicle = kind == ObjectType.VEHICLE
        moving = bool(is_vehicle and steps.size and np.hypot(t.x[i, steps] - t.x[i, steps[0]],
                                                              t.y[i, steps] - t.y[i, steps[0]]).max() > MOVING_M)
        if later.size == 0:
            disposition, reason = "absent", "no valid state at or after the current time"
        elif not is_vehicle:
            name = ObjectType(kind).name.lower() if kind in ObjectType._value2member_map_ else f"type {kind}"
            disposition, reason = "replay", f"{name}: replayed from the log"
        elif steps.size < config.min_valid_steps:
            disposition, reason = "replay", f"only {steps.size} valid steps"
        elif on_lanes < config.on_lane_fraction:
            off = f"off the mapped lanes for {100 * (1 - on_lanes):.0f} % of its steps"
            if displacement <= config.min_displacement_m:
                disposition, reason = "parked", f"{off}, moves {displacement:.1f} m: parked, replayed in place"
            else:
                disposition, reason = "replay", off
        else:
            # Vehicles standing on a lane (queued at a light) are routed too: SUMO drives them on.
            disposition, reason = "routed", ""
        plans.append(AgentPlan(i, int(t.ids[i]), kind, roles[i], disposition, reason,
                               int(later[0]) if later.size else -1, bool(moving)))
    return plans
