"""Load a scenario bundle (written by `scorp convert`) into one typed object.

    bundle = load_bundle("runs/bundles/637f20cafde22ff8")
    bundle.tracks.x[bundle.tracks.is_sdc]     # (1, S) logged SDC positions, SUMO coordinates
    bundle.sumocfg                            # open it with plain sumo / sumo-gui

Files (see converters.bundle_format.FILES): bundle.json (manifest: ids, timing, agents, signal
links), network.net.xml, routes.rou.xml, scenario.sumocfg, tracks.npz, map.npz, signals.npz,
report.json. Any missing or malformed part raises BundleError naming the file.
"""

from __future__ import annotations

import json
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from converters.bundle_format import DISPOSITIONS, FILES, FORMAT_NAME, FORMAT_VERSION, MANIFEST, MAP_KINDS


class BundleError(ValueError):
    """A bundle that cannot be loaded; str() is one line naming the file."""


@dataclass(frozen=True)
class LoggedTracks:
    """Every logged agent; per-step arrays are (N, S), positions of box centres in SUMO coordinates."""

    ids: np.ndarray  # (N,) int64 WOMD track ids
    object_type: np.ndarray  # (N,) int8 WOMD ObjectType
    x: np.ndarray  # (N, S) float64
    y: np.ndarray  # (N, S) float64
    z: np.ndarray  # (N, S) float64
    heading: np.ndarray  # (N, S) float32, radians CCW from +x
    vx: np.ndarray  # (N, S) float32
    vy: np.ndarray  # (N, S) float32
    length: np.ndarray  # (N, S) float32
    width: np.ndarray  # (N, S) float32
    height: np.ndarray  # (N, S) float32
    valid: np.ndarray  # (N, S) bool
    disposition: np.ndarray  # (N,) int8 index into DISPOSITIONS
    is_sdc: np.ndarray  # (N,) bool
    to_predict: np.ndarray  # (N,) bool
    of_interest: np.ndarray  # (N,) bool
    sumo_id: np.ndarray  # (N,) str, '' unless routed
    timestamps: np.ndarray  # (S,) float64 seconds

    def where(self, disposition: str) -> np.ndarray:
        """Indices of the tracks with that disposition (routed, parked, replay, absent)."""
        return np.flatnonzero(self.disposition == DISPOSITIONS.index(disposition))


@dataclass(frozen=True)
class MapPolylines:
    """Map features as flat polylines: points[offsets[k]:offsets[k+1]] belongs to feature k."""

    kind: np.ndarray  # (F,) int8 index into MAP_KINDS
    feature_id: np.ndarray  # (F,) int64 WOMD feature id
    type: np.ndarray  # (F,) int8 WOMD subtype (LaneType, RoadLineType, RoadEdgeType; 0 otherwise)
    speed_limit_mph: np.ndarray  # (F,) float32, lanes only
    offsets: np.ndarray  # (F + 1,) int64
    points: np.ndarray  # (P, 3) float64

    def polylines(self, kind: str) -> list[np.ndarray]:
        """All polylines of one kind ('lane', 'road_edge', ...), each (P_k, 3)."""
        k = MAP_KINDS.index(kind)
        return [self.points[self.offsets[i]:self.offsets[i + 1]] for i in np.flatnonzero(self.kind == k)]


@dataclass(frozen=True)
class Signals:
    """Logged signal states per step, per WOMD lane, and the SUMO traffic-light states they set."""

    lane_ids: np.ndarray  # (L,) int64 WOMD lanes with a signal
    states: np.ndarray  # (S, L) int8 WOMD SignalState
    observed: np.ndarray  # (S, L) bool
    stop_points: np.ndarray  # (L, 3) float64
    tls_ids: tuple[str, ...]  # SUMO traffic lights driven by the log
    tls_states: np.ndarray  # (S, T) str: setRedYellowGreenState string per step and traffic light


@dataclass(frozen=True)
class Bundle:
    path: Path
    scenario_id: str
    dt: float
    num_steps: int
    current_time_index: int
    net: Path
    routes: Path
    sumocfg: Path
    tracks: LoggedTracks
    map: MapPolylines
    signals: Signals
    agents: tuple[dict, ...]  # per track: id, roles, disposition, reason, sumo id, route
    manifest: dict
    report: dict

    @property
    def begin_time(self) -> float:
        """SUMO time of the current step: SUMO time t holds log step t / dt."""
        return self.current_time_index * self.dt

    @property
    def sumo_begin_time(self) -> float:
        """Where the .sumocfg starts: before the current step (see converters.convert)."""
        return float(self.manifest["sumo_begin_time"])


def _npz(path: Path, fields: tuple[str, ...]) -> dict[str, np.ndarray]:
    try:
        with np.load(path, allow_pickle=False) as data:
            missing = [f for f in fields if f not in data.files]
            if missing:
                raise BundleError(f"{path}: missing arrays {', '.join(missing)}")
            return {f: data[f] for f in fields}
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as err:
        if isinstance(err, BundleError):
            raise
        raise BundleError(f"{path}: not a readable .npz file ({err})") from None


def _json(path: Path) -> dict:
    try:
        return json.loads(path.read_text())
    except OSError as err:
        raise BundleError(f"{path}: cannot read ({err.strerror or err})") from None
    except ValueError as err:
        raise BundleError(f"{path}: not valid JSON ({err})") from None


def load_bundle(path: str | Path) -> Bundle:
    """Read and check a bundle folder; raises BundleError (one line, naming the file) when it is not one."""
    root = Path(path)
    if not root.is_dir():
        raise BundleError(f"{root}: not a scenario bundle folder")
    manifest = _json(root / MANIFEST)
    if manifest.get("format") != FORMAT_NAME:
        raise BundleError(f"{root / MANIFEST}: not a scenario bundle manifest")
    if manifest.get("version") != FORMAT_VERSION:
        raise BundleError(f"{root / MANIFEST}: bundle format version {manifest.get('version')}, this scorp_sumo "
                          f"reads version {FORMAT_VERSION}: convert the scenario again")
    for key, name in FILES.items():
        if not (root / name).is_file():
            raise BundleError(f"{root / name}: missing ({key} file of the bundle)")
    tracks = LoggedTracks(**_npz(root / FILES["tracks"], tuple(LoggedTracks.__dataclass_fields__)))
    map_ = MapPolylines(**_npz(root / FILES["map"], tuple(MapPolylines.__dataclass_fields__)))
    sig = _npz(root / FILES["signals"], ("lane_ids", "states", "observed", "stop_points", "tls_ids", "tls_states"))
    signals = Signals(sig["lane_ids"], sig["states"], sig["observed"], sig["stop_points"],
                      tuple(sig["tls_ids"].tolist()), sig["tls_states"])
    num_steps = int(manifest["num_steps"])
    if tracks.valid.shape[1] != num_steps:
        raise BundleError(f"{root / FILES['tracks']}: {tracks.valid.shape[1]} steps, manifest says {num_steps}")
    return Bundle(
        path=root, scenario_id=manifest["scenario_id"], dt=float(manifest["dt"]), num_steps=num_steps,
        current_time_index=int(manifest["current_time_index"]),
        net=root / FILES["net"], routes=root / FILES["routes"], sumocfg=root / FILES["sumocfg"],
        tracks=tracks, map=map_, signals=signals, agents=tuple(manifest["agents"]), manifest=manifest,
        report=_json(root / FILES["report"]),
    )
