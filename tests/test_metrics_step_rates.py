"""Per-step collision and off-road rates beside CR and OR: counted by the same rules, over valid agent-steps."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from test_metrics import constant_tracks

from scorp_sumo.metrics import OffroadMap, episode_metrics, pooled


def test_step_rates_count_the_event_steps_of_the_episode_flags() -> None:
    road = OffroadMap.build(shapely.box(-10, -20, 200, 20))
    s = 50
    boxes, speed = constant_tracks([0, 0, 0, 100], [-15, 0, 10, 0], [0, 0, 0, 0], [10, 10, 10, 5], s)
    boxes[0, :, 1] -= np.maximum(np.arange(s) - 19, 0) * 0.5  # agent 0 drifts out at step 28 and stays out
    boxes[2, 25:, 1] = 2.0  # agent 2 sits on agent 1 from step 25 to the end
    boxes[2, 25:, 0] = boxes[1, 25:, 0]
    valid = np.ones((4, s), bool)
    valid[3, 40:] = False  # agent 3 leaves: 10 agent-steps fewer in the denominator
    m = episode_metrics(boxes, speed, valid, np.zeros((0, s, 5)), np.zeros((0, s), bool), road, boxes[..., :2], valid)
    assert m.values["CR"] == 50.0 and m.values["OR"] == 25.0  # the episode flags, as before
    assert m.counts["CR_step"] == (2.0 * 25, 4 * s - 10)  # agents 1 and 2, steps 25 .. 49
    assert m.counts["OR_step"] == (22.0, 4 * s - 10)  # agent 0, steps 28 .. 49
    assert m.values["CR_step"] == pytest.approx(100 * 50 / 190) and m.values["OR_step"] == pytest.approx(100 * 22 / 190)


def test_step_rates_forgive_what_the_episode_flags_forgive() -> None:
    road = OffroadMap.build(shapely.box(-10, -5, 200, 5))
    s = 20
    boxes, speed = constant_tracks([0, 3, 50, 100], [0, 0, 0, 0], [0, 0, 0, 0], [5, 5, 5, 5], s)
    boxes[3, :5, 1] = 4.5  # agent 3 starts half off the road (forgiven), back at step 5, off again at step 12 only
    boxes[3, 12, 1] = 4.5
    valid = np.ones((4, s), bool)
    valid[2, 10:] = False
    valid[1, 5:8] = False
    bg, _ = constant_tracks([50.5], [0.0], [0.0], [5.0], s)  # on agent 2 from step 0 (forgiven), apart from 6,
    bg[0, 6:, 0] += 10.0
    bg[0, 8:9, 0] = boxes[2, 8:9, 0]  # in contact again at step 8 only
    m = episode_metrics(boxes, speed, valid, bg, np.ones((1, s), bool), road, boxes[..., :2], valid)
    # Agents 0 and 1 overlap from step 0 and never separate while both valid: none of those steps counts.
    steps = 4 * s - 10 - 3
    assert m.counts["CR_step"] == (1.0, steps) and m.counts["OR_step"] == (1.0, steps)
    assert m.values["CR"] == 25.0 and m.values["OR"] == 25.0
    no_road = episode_metrics(boxes, speed, valid, bg, np.ones((1, s), bool), None, boxes[..., :2], valid)
    assert math.isnan(no_road.values["OR_step"]) and no_road.counts["OR_step"][1] == 0
    # Pooled like the other step metrics: every episode's agent-steps in one numerator and denominator.
    both = pooled([m.counts, no_road.counts])
    assert both["CR_step"] == pytest.approx(100 * 2 / (2 * steps)) and both["OR_step"] == pytest.approx(100 / steps)
