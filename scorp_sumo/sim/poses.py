"""The one place that converts between planner poses and SUMO's.

Planner / WOMD pose: box centre (x, y), heading in radians counter-clockwise from +x.
SUMO pose: front-bumper centre (x, y), angle in navigational degrees (0 = north, clockwise).
All functions broadcast over numpy arrays.
"""

from __future__ import annotations

import numpy as np


def heading_to_sumo_angle(heading: np.ndarray) -> np.ndarray:
    """Radians CCW from +x → SUMO degrees clockwise from north, in [0, 360)."""
    return np.mod(90.0 - np.degrees(heading), 360.0)


def sumo_angle_to_heading(angle: np.ndarray) -> np.ndarray:
    """SUMO degrees clockwise from north → radians CCW from +x, in (-pi, pi]."""
    h = np.radians(90.0 - np.asarray(angle, np.float64))
    return np.arctan2(np.sin(h), np.cos(h))


def centre_to_front(x: np.ndarray, y: np.ndarray, heading: np.ndarray, length: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Box centre → front-bumper centre (what SUMO positions)."""
    half = 0.5 * np.asarray(length)
    return x + half * np.cos(heading), y + half * np.sin(heading)


def front_to_centre(x: np.ndarray, y: np.ndarray, heading: np.ndarray, length: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Front-bumper centre → box centre."""
    half = 0.5 * np.asarray(length)
    return x - half * np.cos(heading), y - half * np.sin(heading)


def to_sumo(x: np.ndarray, y: np.ndarray, heading: np.ndarray, length: np.ndarray
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Planner pose → (front x, front y, SUMO angle)."""
    fx, fy = centre_to_front(x, y, heading, length)
    return fx, fy, heading_to_sumo_angle(heading)


def from_sumo(fx: np.ndarray, fy: np.ndarray, angle: np.ndarray, length: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(front x, front y, SUMO angle) → planner pose (centre x, centre y, heading)."""
    h = np.radians(90.0 - np.asarray(angle, np.float64))
    c, s = np.cos(h), np.sin(h)  # once for both the heading and the centre (this runs every step)
    half = 0.5 * np.asarray(length)
    return np.asarray(fx, np.float64) - half * c, np.asarray(fy, np.float64) - half * s, np.arctan2(s, c)
