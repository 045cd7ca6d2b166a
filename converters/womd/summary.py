"""Readable one-scenario summaries, as `scorp inspect` prints them."""

from __future__ import annotations

from collections import Counter

import numpy as np

from converters.womd.types import LaneType, ObjectType, Scenario, SignalState


def _counts(values, enum) -> str:
    counts = Counter(int(v) for v in values)
    known = enum._value2member_map_
    parts = [f"{known[k].name.lower() if k in known else k} {n}" for k, n in sorted(counts.items())]
    return ", ".join(parts) if parts else "none"


def summarize(scenario: Scenario, max_issues: int = 5) -> str:
    """A few lines: time span, tracks by type and role, map features by kind, signals, issues."""
    s = scenario
    ts = s.timestamps_seconds
    span = f"{ts[0]:.2f}-{ts[-1]:.2f} s" if ts.size else "no timestamps"
    cti = s.current_time_index
    now = f" ({ts[cti]:.2f} s)" if cti < ts.size else ""
    t = s.tracks
    lane_types = _counts((lane.type for lane in s.lanes.values()), LaneType)
    sig = s.signals
    reported = sig.states[sig.observed]
    signal_line = (f"signals: {sig.num_lanes} lanes, {int(sig.observed.any(axis=1).sum())} steps with states "
                   f"({_counts(reported, SignalState)})" if sig.num_lanes else "signals: none")
    lines = [
        f"scenario {s.scenario_id}",
        f"  time: {s.num_steps} steps, {span}, current index {cti}{now}",
        f"  tracks: {t.num_tracks} ({_counts(t.object_type, ObjectType)}); sdc index {s.sdc_track_index}, "
        f"{len(s.tracks_to_predict)} to predict, {len(s.objects_of_interest)} of interest; "
        f"{int(t.valid.sum())} valid states",
        f"  map: {len(s.lanes)} lanes ({lane_types}), {len(s.road_lines)} road lines, {len(s.road_edges)} road edges, "
        f"{len(s.stop_signs)} stop signs, {len(s.crosswalks)} crosswalks, {len(s.speed_bumps)} speed bumps, "
        f"{len(s.driveways)} driveways; {sum(len(lane.polyline) for lane in s.lanes.values())} lane points",
        f"  {signal_line}",
    ]
    if s.lanes:
        pts = np.concatenate([lane.polyline for lane in s.lanes.values() if len(lane.polyline)])
        lo, hi = pts[:, :2].min(axis=0), pts[:, :2].max(axis=0)
        lines.append(f"  extent: x {lo[0]:.1f}..{hi[0]:.1f}, y {lo[1]:.1f}..{hi[1]:.1f} m")
    if s.issues:
        lines.append(f"  issues: {len(s.issues)}")
        shown = s.issues if max_issues < 0 else s.issues[:max_issues]
        lines += [f"    {msg.split(': ', 2)[-1]}" for msg in shown]
        if len(shown) < len(s.issues):
            lines.append(f"    ... {len(s.issues) - len(shown)} more (--all-issues)")
    return "\n".join(lines)
