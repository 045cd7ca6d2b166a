"""Frames of closed-loop episodes, side by side, drawn with matplotlib's Agg backend (no display needed).

One panel per episode (a planner, a seed) of the same scenario, all on the same view: roads (`MapLayer`),
every agent as its box coloured by who drives it (CAV, SUMO, log replay), 1 s history traces, each CAV's
current plan (the whole horizon dotted, the part executed before the next decision solid), signal states at
their stop lines, the time and running metrics (CAVs collided, off the road, their mean speed so far).
"""

from __future__ import annotations

from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")  # before pyplot: pictures on machines without a display

import matplotlib.pyplot as plt
import numpy as np
import shapely
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.patches import Patch, PathPatch
from matplotlib.path import Path as MplPath

from scorp_sumo.evaluate.closed_loop import EpisodeTrace
from scorp_sumo.metrics import EpisodeMetrics
from scorp_sumo.render.map_layer import MapLayer
from scorp_sumo.sim.cosim import SOURCES

# Colours by Snapshot.source (CAV, SUMO, replay), and of the map; tests look for AGENT_COLOURS' pixels.
AGENT_COLOURS = {"cav": "#ff7f0e", "sumo": "#1f77b4", "replay": "#9467bd"}
OFFROAD, ROAD, SIDEWALK, CROSSING = "#efe8d8", "#bfbfbf", "#ddd3bd", "#e9e9e9"
CENTRE_LINE, ROAD_EDGE = "#ffffff", "#3a3a3a"
SIGNAL_COLOURS = {"G": "#2ca02c", "g": "#2ca02c", "y": "#ffe000", "Y": "#ffe000", "r": "#d00000", "R": "#d00000",
                  "s": "#d00000", "u": "#ffe000", "o": "#7f7f7f", "O": "#7f7f7f"}
HISTORY_STEPS = 10  # 1 s at 0.1 s steps
MIN_BOX_M = 1.0  # pedestrians drawn at least this big, so that they show at the scale of a junction
_TITLE_PX, _LEGEND_PX = 46, 26


@dataclass(frozen=True)
class Panel:
    """One episode to show: its title (planner, seed), what `drive_episode` traced, and its metrics (None for
    an episode still running)."""

    title: str
    trace: EpisodeTrace
    metrics: EpisodeMetrics | None


def _polygon_path(geometry: shapely.Geometry) -> MplPath | None:
    """A (multi)polygon as one matplotlib path, holes included (even-odd filling)."""
    polygons = [g for g in getattr(geometry, "geoms", [geometry]) if isinstance(g, shapely.Polygon) and not g.is_empty]
    if not polygons:
        return None
    vertices, codes = [], []
    for polygon in polygons:
        for ring in (polygon.exterior, *polygon.interiors):
            xy = np.asarray(ring.coords)[:, :2]
            vertices.append(xy)
            codes.append([MplPath.MOVETO, *[MplPath.LINETO] * (len(xy) - 2), MplPath.CLOSEPOLY])
    return MplPath(np.concatenate(vertices), np.concatenate(codes))


def box_corners(boxes: np.ndarray) -> np.ndarray:
    """(N, 5) x, y, heading, length, width → (N, 4, 2) corners."""
    c, s = np.cos(boxes[:, 2]), np.sin(boxes[:, 2])
    half_l, half_w = boxes[:, 3] / 2, boxes[:, 4] / 2
    along = np.stack([c, s], -1)  # (N, 2)
    across = np.stack([-s, c], -1)  # (N, 2)
    signs = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]])  # (4, 2)
    return (boxes[:, None, :2] + signs[None, :, :1] * (half_l[:, None, None] * along[:, None])
            + signs[None, :, 1:] * (half_w[:, None, None] * across[:, None]))  # (N, 4, 2)


class _Tracks:
    """A panel's agents over its episode: positions (M, S, 2), NaN where an agent is absent or invalid."""

    def __init__(self, trace: EpisodeTrace) -> None:
        column: dict[str, int] = {}
        for snap in trace.snapshots:
            for vid in snap.ids:
                column.setdefault(vid, len(column))
        self.xy = np.full((len(column), len(trace.snapshots), 2), np.nan)
        for k, snap in enumerate(trace.snapshots):
            rows = [column[v] for v in snap.ids]
            ok = snap.agents.valid
            xy = np.stack([snap.agents.x, snap.agents.y], -1)
            self.xy[np.asarray(rows)[ok], k] = xy[ok]
        self.column = column


def view_extent(panels: list[Panel], margin_m: float) -> tuple[float, float, float, float]:
    """A square (x0, x1, y0, y1) around every CAV position of every panel (all agents where no CAV is valid)."""
    points = []
    for panel in panels:
        for snap in panel.trace.snapshots:
            a = snap.agents
            ok = a.valid & a.controlled
            points.append(np.stack([a.x[ok], a.y[ok]], -1))
    xy = np.concatenate(points) if points else np.zeros((0, 2))
    if not len(xy):
        xy = np.concatenate([np.stack([s.agents.x, s.agents.y], -1) for p in panels for s in p.trace.snapshots])
    if not len(xy):
        raise ValueError("nothing to show: no agent in any snapshot")
    lo, hi = xy.min(0) - margin_m, xy.max(0) + margin_m
    centre, half = (lo + hi) / 2, float((hi - lo).max()) / 2
    return centre[0] - half, centre[0] + half, centre[1] - half, centre[1] + half


class Renderer:
    """Draws frame k of every panel into one RGB image; `to_pixel` says where a point lands in it."""

    def __init__(self, layer: MapLayer, panels: list[Panel], dt: float, panel_px: int = 480,
                 margin_m: float = 25.0) -> None:
        if not panels:
            raise ValueError("Renderer: no panel to draw")
        self.panels, self.dt, self.layer = panels, dt, layer
        self.tracks = [_Tracks(p.trace) for p in panels]
        self.num_frames = max(len(p.trace.snapshots) for p in panels)
        n = len(panels)
        width, height = n * panel_px, panel_px + _TITLE_PX + _LEGEND_PX
        self.fig = plt.figure(figsize=(width / 100, height / 100), dpi=100, facecolor="white")
        x0, x1, y0, y1 = view_extent(panels, margin_m)
        self.axes = []
        for i in range(n):
            ax = self.fig.add_axes((i / n, _LEGEND_PX / height, 1 / n, panel_px / height))
            ax.set_xlim(x0, x1)
            ax.set_ylim(y0, y1)
            ax.set_aspect("equal", adjustable="box")
            ax.set_axis_off()
            self._draw_map(ax)
            self.axes.append(ax)
        handles = [Patch(color=AGENT_COLOURS[s], label={"cav": "CAV", "sumo": "SUMO-driven", "replay": "log replay"}[s])
                   for s in SOURCES]
        self.fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False, fontsize=9)
        self._dynamic: list = []

    def _draw_map(self, ax: plt.Axes) -> None:
        ax.add_patch(plt.Rectangle((-1e7, -1e7), 2e7, 2e7, color=OFFROAD, zorder=0))
        for geometry, colour, z in ((self.layer.sidewalks, SIDEWALK, 1), (self.layer.road, ROAD, 2),
                                    (self.layer.crossings, CROSSING, 3)):
            path = _polygon_path(geometry)
            if path is not None:
                ax.add_patch(PathPatch(path, facecolor=colour, edgecolor="none", zorder=z,
                                       hatch="////" if colour == CROSSING else None))
        ax.add_collection(LineCollection(self.layer.centre_lines, colors=CENTRE_LINE, linewidths=0.6,
                                         linestyles=(0, (4, 4)), zorder=4))
        ax.add_collection(LineCollection(self.layer.road_edges, colors=ROAD_EDGE, linewidths=1.0, zorder=4))

    def to_pixel(self, panel: int, xy: np.ndarray) -> np.ndarray:
        """(N, 2) SUMO coordinates → (N, 2) integer (column, row) in the frame image of panel ``panel``."""
        display = self.axes[panel].transData.transform(np.asarray(xy, float))
        height = self.fig.bbox.height
        return np.stack([display[:, 0], height - display[:, 1]], -1).astype(int)

    def _add(self, ax: plt.Axes, artist):
        self._dynamic.append(artist)
        return ax.add_artist(artist) if not isinstance(artist, PolyCollection | LineCollection) else \
            ax.add_collection(artist)

    def _draw_panel(self, i: int, k: int) -> None:
        panel, ax, tracks = self.panels[i], self.axes[i], self.tracks[i]
        snaps = panel.trace.snapshots
        k = min(k, len(snaps) - 1)
        snap = snaps[k]
        a = snap.agents
        segments = [(seg.segment, SIGNAL_COLOURS.get(snap.tls_states.get(seg.tls, "")[seg.link:seg.link + 1]))
                    for seg in self.layer.stop_lines if seg.link < len(snap.tls_states.get(seg.tls, ""))]
        if segments:
            self._add(ax, LineCollection([s for s, _ in segments], colors=[c or "#7f7f7f" for _, c in segments],
                                         linewidths=3.0, zorder=5))
        history = [tracks.xy[tracks.column[vid], max(0, k - HISTORY_STEPS):k + 1] for vid in snap.ids]
        history = [h[~np.isnan(h[:, 0])] for h in history]
        colours = [AGENT_COLOURS[SOURCES[s]] for s in snap.source]
        lines = [(h, c) for h, c in zip(history, colours, strict=True) if len(h) >= 2]
        if lines:
            self._add(ax, LineCollection([h for h, _ in lines], colors=[c for _, c in lines], linewidths=1.2,
                                         alpha=0.55, zorder=6))
        made = [step for step in panel.trace.plans if step <= k]
        if made:
            start = max(made)
            later = [step for step in panel.trace.plans if step > start]
            executed = (min(later) if later else len(snaps) - 1) - start
            plan = panel.trace.plans[start]  # (A, T, 4)
            cavs = np.flatnonzero(a.controlled & a.valid)
            here = np.stack([a.x, a.y], -1)
            whole = [np.vstack([here[c], plan[c, :, :2]]) for c in cavs if c < len(plan)]
            done = [w[: executed + 1] for w in whole]
            colour = AGENT_COLOURS["cav"]
            self._add(ax, LineCollection(whole, colors=colour, linewidths=1.0, linestyles=(0, (1, 2)), zorder=7))
            self._add(ax, LineCollection(done, colors=colour, linewidths=2.0, zorder=7))
        ok = a.valid
        if ok.any():
            boxes = snap.boxes()[ok]
            boxes[:, 3:5] = np.maximum(boxes[:, 3:5], MIN_BOX_M)
            corners = box_corners(boxes)
            faces = [c for c, keep in zip(colours, ok, strict=True) if keep]
            self._add(ax, PolyCollection(corners, facecolors=faces, edgecolors="black", linewidths=0.4, zorder=8,
                                         antialiased=True))
        self._dynamic.append(ax.text(0.5, 1.0 + 30 / ax.bbox.height, panel.title, transform=ax.transAxes,
                                     ha="center", va="center", fontsize=10, fontweight="bold"))
        self._dynamic.append(ax.text(0.5, 1.0 + 12 / ax.bbox.height, self._running(i, k), transform=ax.transAxes,
                                     ha="center", va="center", fontsize=8.5))

    def _running(self, i: int, k: int) -> str:
        """'t 3.4 s · collided 0/2 · off road 1/2 · AS 8.1 m/s' up to frame k."""
        panel = self.panels[i]
        speeds = [s.agents.speed[s.agents.controlled & s.agents.valid] for s in panel.trace.snapshots[:k + 1]]
        speed = np.concatenate(speeds) if speeds else np.zeros(0)
        mean = f"AS {np.abs(speed).mean():.1f} m/s" if speed.size else "AS –"
        m = panel.metrics
        if m is None:  # a live episode (the RL envs' render): no metrics yet
            return f"t {k * self.dt:.1f} s · {mean}"
        n = int(m.counted.sum())
        collided = int(((m.first_collision >= 0) & (m.first_collision <= k) & m.counted).sum())
        offroad = int(((m.first_offroad >= 0) & (m.first_offroad <= k) & m.counted).sum())
        return f"t {k * self.dt:.1f} s · collided {collided}/{n} · off road {offroad}/{n} · {mean}"

    def frame(self, k: int) -> np.ndarray:
        """Frame k (snapshot index; a panel whose episode ended shows its last) → (H, W, 3) uint8."""
        for artist in self._dynamic:
            artist.remove()
        self._dynamic = []
        for i in range(len(self.panels)):
            self._draw_panel(i, k)
        self.fig.canvas.draw()
        return np.asarray(self.fig.canvas.buffer_rgba())[..., :3].copy()

    def close(self) -> None:
        plt.close(self.fig)
