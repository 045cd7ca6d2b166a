"""Oriented boxes of agents: corners from centre, heading and size."""

from __future__ import annotations

import numpy as np

# Corner order: front-left, front-right, rear-right, rear-left (counter-clockwise from the front-left
# would be FL, RL, RR, FR; this order walks the outline clockwise, which shapely accepts as well).
_CORNER_SIGNS = np.array([[1.0, 1.0], [1.0, -1.0], [-1.0, -1.0], [-1.0, 1.0]])


def box_corners(x: np.ndarray, y: np.ndarray, heading: np.ndarray, length: np.ndarray,
                width: np.ndarray) -> np.ndarray:
    """Broadcastable (...) arrays → (..., 4, 2) corners; heading in radians CCW from +x."""
    x, y, heading, length, width = np.broadcast_arrays(x, y, heading, length, width)
    c, s = np.cos(heading)[..., None], np.sin(heading)[..., None]
    dl = 0.5 * length[..., None] * _CORNER_SIGNS[:, 0]
    dw = 0.5 * width[..., None] * _CORNER_SIGNS[:, 1]
    return np.stack([x[..., None] + c * dl - s * dw, y[..., None] + s * dl + c * dw], axis=-1)
