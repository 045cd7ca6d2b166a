"""The scene's vocabulary (agent, light and polyline types as the planner embeds them) and the agents at one
moment as plain arrays: what the simulation side needs of the scene, without torch, so that a process that
only simulates stays small (and forks its simulation cheaply)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Agent types (agent_type) and traffic-light states (tl_state) as the planner embeds them.
AGENT_TYPES = ("vehicle", "pedestrian", "cyclist", "other")
TL_STATES = ("unknown", "red", "yellow", "green")
# Polyline types (map_type): lanes by what uses them, then lines, edges and areas.
MAP_TYPES = (
    "lane_vehicle", "lane_internal", "lane_bike",
    "line_broken_white", "line_solid_white", "line_double_white", "line_broken_yellow", "line_solid_yellow",
    "line_double_yellow", "line_unknown", "road_edge", "crosswalk", "speed_bump", "driveway",
)


@dataclass(frozen=True)
class AgentArrays:
    """The agents at one moment, in SUMO coordinates (box centres); every array is (N,)."""

    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray  # radians CCW from +x
    speed: np.ndarray
    length: np.ndarray
    width: np.ndarray
    kind: np.ndarray  # index into AGENT_TYPES
    controlled: np.ndarray  # bool
    valid: np.ndarray  # bool

    @property
    def pose(self) -> np.ndarray:
        return np.stack([self.x, self.y, self.heading], axis=-1)

    @property
    def state(self) -> np.ndarray:
        """(N, 4) x, y, heading, speed: the state the planner's dynamics and `CoSim.execute` work in."""
        return np.stack([self.x, self.y, self.heading, self.speed], axis=-1)
