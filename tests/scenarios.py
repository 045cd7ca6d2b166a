"""Small hand-built scenarios for tests (no files needed)."""

from __future__ import annotations

import numpy as np

from converters.womd.types import Lane, ObjectType, Scenario, SignalTable, Tracks


def tiny_scenario(num_steps: int = 91) -> Scenario:
    """Two chained lanes and one vehicle driving along them at 10 m/s."""
    xs = np.arange(0.0, 50.5, 0.5)
    first = np.stack([xs, np.zeros_like(xs), np.zeros_like(xs)], axis=1)
    second = first + [50.0, 0.0, 0.0]
    lanes = {
        1: Lane(1, first, 2, 25.0, False, exit_lanes=(2,)),
        2: Lane(2, second, 2, 25.0, False, entry_lanes=(1,)),
    }
    t = np.arange(num_steps) * 0.1
    ones = np.ones((1, num_steps))
    tracks = Tracks(
        ids=np.array([7]), object_type=np.array([ObjectType.VEHICLE], np.int8),
        x=(10.0 * t)[None], y=0.0 * ones, z=0.0 * ones,
        length=(4.5 * ones).astype(np.float32), width=(1.9 * ones).astype(np.float32),
        height=(1.6 * ones).astype(np.float32), heading=(0 * ones).astype(np.float32),
        vx=(10 * ones).astype(np.float32), vy=(0 * ones).astype(np.float32), valid=ones > 0,
    )
    signals = SignalTable(np.zeros(0, np.int64), np.zeros((num_steps, 0), np.int8),
                          np.zeros((num_steps, 0), bool), np.zeros((0, 3)))
    return Scenario("tiny", t, 10, 0, tracks, lanes, {}, {}, {}, {}, {}, {}, signals)
