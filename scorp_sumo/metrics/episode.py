"""Closed-loop metrics of a finished episode (CR, OR, AS, ADE, Kin) and their aggregation over episodes/seeds.

Exact definitions and edge cases: docs/metrics.md. Episode arrays run over the S recorded steps,
index 0 being the episode start.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from scorp_sumo.metrics.geometry import AgentRoads, OffroadMap, cross_overlap, pairwise_overlap
from scorp_sumo.metrics.motion import KinematicsConfig, infeasible_steps

METRICS = ("CR", "OR", "AS", "ADE", "Kin")
# Beside the paper's per-agent CR and OR, the share of agent-steps in collision / off the road: an episode flag
# says that an agent met the event once, the step rate how much of its drive the event took.
STEP_RATES = ("CR_step", "OR_step")
UNITS = {"CR": "%", "OR": "%", "AS": "m/s", "ADE": "m", "Kin": "%", "CR_step": "%", "OR_step": "%"}
_PERCENT = {name for name, unit in UNITS.items() if unit == "%"}


@dataclass(frozen=True)
class EpisodeMetrics:
    values: dict[str, float]  # METRICS and STEP_RATES → value (NaN where no agent/step qualifies)
    counts: dict[str, tuple[float, int]]  # METRICS and STEP_RATES → (numerator, denominator): see `pooled`
    first_collision: np.ndarray  # (A,) first counted collision step, -1 if none
    first_offroad: np.ndarray  # (A,) first counted off-road step, -1 if none
    counted: np.ndarray  # (A,) bool: controlled agents with at least one valid step


def _new_events(event: np.ndarray, calm: np.ndarray) -> np.ndarray:
    """(..., S) event flags, (..., S) flags of steps that end a grace period → events outside the grace period.

    An event present at step 0 is pre-existing and ignored until the first calm step (valid, no event).
    """
    grace = np.cumsum(calm, axis=-1) == 0
    return event & ~(grace & event[..., :1])


def _first(flags: np.ndarray) -> np.ndarray:
    """(A, S) bool → (A,) index of the first True, -1 if none."""
    return np.where(flags.any(axis=-1), flags.argmax(axis=-1), -1)


def _percent(numerator: float, denominator: float) -> float:
    return 100.0 * numerator / denominator if denominator else math.nan


def episode_metrics(ctrl_boxes: np.ndarray, ctrl_speed: np.ndarray, ctrl_valid: np.ndarray, bg_boxes: np.ndarray,
                    bg_valid: np.ndarray, road: OffroadMap | AgentRoads | None, ref_xy: np.ndarray,
                    ref_valid: np.ndarray, kin: KinematicsConfig | None = None) -> EpisodeMetrics:
    """Metrics of one closed-loop episode.

    ctrl_boxes (A, S, 5) [x, y, heading, length, width], ctrl_speed (A, S), ctrl_valid (A, S) of the
    controlled agents; bg_boxes (B, S, 5), bg_valid (B, S) of every other agent (B may be 0);
    road: None gives OR = NaN; ref_xy (A, S, 2), ref_valid (A, S): reference box centres for ADE
    (the log, or SUMO's own continuation). Default kinematic limits where kin is None.
    """
    kin = kin or KinematicsConfig()
    ctrl_valid, bg_valid, ref_valid = (np.asarray(v, bool) for v in (ctrl_valid, bg_valid, ref_valid))
    a = ctrl_valid.shape[0]
    counted = ctrl_valid.any(axis=-1)
    n = int(counted.sum())
    # Collisions, pair by pair so that a contact present at the start is forgiven only for that pair.
    pairs = [(pairwise_overlap(ctrl_boxes, ctrl_valid), ctrl_valid[:, None] & ctrl_valid[None])]
    if bg_boxes.shape[0]:
        pairs.append((cross_overlap(ctrl_boxes, ctrl_valid, bg_boxes, bg_valid), ctrl_valid[:, None] & bg_valid[None]))
    collision = np.zeros(ctrl_valid.shape, bool)  # (A, S)
    for overlap, both in pairs:  # (A, K, S)
        collision |= _new_events(overlap, both & ~overlap).any(axis=1)
    first_collision = _first(collision)
    if road is not None:
        off = road.boxes_offroad(ctrl_boxes, ctrl_valid)  # (A, S)
        off = _new_events(off, ctrl_valid & ~off)
        first_offroad, or_ = _first(off), _percent(off.any(axis=-1).sum(), n)
    else:
        first_offroad, or_ = np.full(a, -1), math.nan
    speed = np.abs(ctrl_speed[ctrl_valid])
    both = ctrl_valid & ref_valid
    err = np.hypot(*(ctrl_boxes[..., :2] - ref_xy)[both].T)
    states = np.concatenate([ctrl_boxes[..., :3], ctrl_speed[..., None]], axis=-1)  # (A, S, 4)
    bad = infeasible_steps(states, ctrl_valid, kin)  # (A, S-1)
    steps = int((ctrl_valid[:, 1:] & ctrl_valid[:, :-1]).sum())
    counts = {
        "CR": (float(collision.any(axis=-1).sum()), n),
        "OR": (float(off.any(axis=-1).sum()), n) if road is not None else (math.nan, 0),
        "AS": (float(speed.sum()), int(speed.size)), "ADE": (float(err.sum()), int(err.size)),
        "Kin": (float(bad.sum()), steps),
        # Steps of the counted events themselves (pre-existing contact / off-road forgiven as for CR and OR)
        # over every valid controlled agent-step.
        "CR_step": (float(collision.sum()), int(speed.size)),
        "OR_step": (float(off.sum()), int(speed.size)) if road is not None else (math.nan, 0),
    }
    values = {
        "CR": _percent(*counts["CR"]), "OR": or_,
        "AS": float(speed.mean()) if speed.size else math.nan, "ADE": float(err.mean()) if err.size else math.nan,
        "Kin": _percent(*counts["Kin"]), "CR_step": _percent(*counts["CR_step"]),
        "OR_step": _percent(*counts["OR_step"]),
    }
    return EpisodeMetrics(values, counts, first_collision, first_offroad, counted)


def pooled(counts: Iterable[dict[str, tuple[float, int]]]) -> dict[str, float]:
    """METRICS and STEP_RATES over several episodes taken as one: the agents (CR, OR), steps (AS, ADE, CR_step,
    OR_step) and step pairs (Kin) of all of them in one numerator and denominator, so an episode with more CAVs
    weighs more (a mean of per-episode percentages would not count agents). NaN where nothing qualifies."""
    rows = list(counts)
    out = {}
    for name in (*METRICS, *STEP_RATES):
        num = sum(row[name][0] for row in rows if row[name][1])
        den = sum(row[name][1] for row in rows)
        out[name] = (100.0 if name in _PERCENT else 1.0) * num / den if den else math.nan
    return out


def aggregate(episodes: Iterable[dict[str, float]]) -> dict[str, tuple[float, float]]:
    """Per metric (mean, sample std) over episodes/seeds, NaN values left out; std is 0 for one value."""
    rows = list(episodes)
    out = {}
    for name in dict.fromkeys(k for row in rows for k in row):
        v = np.array([row[name] for row in rows if name in row and not math.isnan(row[name])])
        out[name] = (float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else 0.0) if v.size else (math.nan, math.nan)
    return out


def format_aggregate(agg: dict[str, tuple[float, float]], digits: int = 2) -> str:
    """One line: 'CR 12.50 ± 3.10 % | OR ... | AS ... m/s | ...'."""
    return " | ".join(f"{k} {m:.{digits}f} ± {s:.{digits}f} {UNITS.get(k, '')}".rstrip() for k, (m, s) in agg.items())
