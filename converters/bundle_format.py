"""The scenario bundle on disk: the contract between `converters` and `scorp_sumo`.

One folder per scenario (see FILES). Arrays are stored as .npz (numpy, no pickles); everything
else is JSON or SUMO XML. Coordinates are SUMO network coordinates, which equal WOMD's because
the network is built without offset normalisation (``net_offset`` records it all the same).
Bump FORMAT_VERSION on any incompatible change; loaders refuse other versions.
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

import numpy as np

from converters.womd.types import Scenario

FORMAT_NAME = "scorp-scenario-bundle"
FORMAT_VERSION = 2
MANIFEST = "bundle.json"
FILES = {
    "net": "network.net.xml",
    "routes": "routes.rou.xml",
    "sumocfg": "scenario.sumocfg",
    "tracks": "tracks.npz",
    "map": "map.npz",
    "signals": "signals.npz",
    "signal_program": "signals.add.xml",
    "report": "report.json",
}
# Map polyline kinds in map.npz; `type` holds the WOMD subtype (LaneType, RoadLineType, RoadEdgeType).
MAP_KINDS = ("lane", "road_line", "road_edge", "crosswalk", "speed_bump", "driveway", "stop_sign")
DISPOSITIONS = ("routed", "parked", "replay", "absent")

_SAFE = re.compile(r"[^A-Za-z0-9._-]+")


def folder_name(scenario_id: str, fallback: str) -> str:
    """A scenario id made safe as one folder name: no separators, no leading dots, bounded length. An id that
    had to change gets a hash of itself appended, so that ids sanitising alike ('a/b', 'a_b') stay apart."""
    name = _SAFE.sub("_", scenario_id).strip("._")[:120]
    if name == scenario_id:
        return name
    digest = hashlib.sha1(scenario_id.encode("utf-8", "surrogatepass")).hexdigest()[:10]
    return f"{name or fallback}-{digest}"


def map_arrays(scenario: Scenario) -> dict[str, np.ndarray]:
    """All map polylines flattened: points[offsets[k]:offsets[k+1]] is feature k."""
    items: list[tuple[int, int, int, np.ndarray, float]] = []
    for lane in scenario.lanes.values():
        items.append((0, lane.id, lane.type, lane.polyline, lane.speed_limit_mph))
    for kind, table in ((1, scenario.road_lines), (2, scenario.road_edges)):
        items += [(kind, f.id, f.type, f.polyline, 0.0) for f in table.values()]
    for kind, table in ((3, scenario.crosswalks), (4, scenario.speed_bumps), (5, scenario.driveways)):
        items += [(kind, f.id, 0, f.polygon, 0.0) for f in table.values()]
    items += [(6, f.id, 0, f.position.reshape(1, 3), 0.0) for f in scenario.stop_signs.values()]
    counts = [len(p) for *_, p, _ in items]
    return {
        "kind": np.array([k for k, *_ in items], np.int8),
        "feature_id": np.array([fid for _, fid, *_ in items], np.int64),
        "type": np.array([t for _, _, t, *_ in items], np.int8),
        "speed_limit_mph": np.array([v for *_, v in items], np.float32),
        "offsets": np.concatenate([[0], np.cumsum(counts)]).astype(np.int64),
        "points": (np.concatenate([p for *_, p, _ in items]) if items else np.zeros((0, 3))).astype(np.float64),
    }


def track_arrays(scenario: Scenario, dispositions: list[str], roles: list[tuple[str, ...]],
                 sumo_ids: list[str]) -> dict[str, np.ndarray]:
    """Every logged track, with its disposition, roles and SUMO vehicle id ('' if not routed)."""
    t = scenario.tracks
    return {
        "ids": t.ids, "object_type": t.object_type,
        "x": t.x, "y": t.y, "z": t.z, "heading": t.heading, "vx": t.vx, "vy": t.vy,
        "length": t.length, "width": t.width, "height": t.height, "valid": t.valid,
        "disposition": np.array([DISPOSITIONS.index(d) for d in dispositions], np.int8),
        "is_sdc": np.array(["sdc" in r for r in roles]),
        "to_predict": np.array(["tracks_to_predict" in r for r in roles]),
        "of_interest": np.array(["objects_of_interest" in r for r in roles]),
        "sumo_id": np.array(sumo_ids, dtype="U64"),
        "timestamps": scenario.timestamps_seconds,
    }


def is_complete(folder: Path, scenario_id: str) -> bool:
    """A finished bundle of this format version of that scenario (folders only appear complete, by rename)."""
    try:
        manifest = json.loads((folder / MANIFEST).read_text())
    except (OSError, ValueError):
        return False
    return (manifest.get("format") == FORMAT_NAME and manifest.get("version") == FORMAT_VERSION
            and manifest.get("scenario_id") == scenario_id)
