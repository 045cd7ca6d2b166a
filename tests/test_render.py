"""Pictures: what `scorp render` draws is where the scene is (checked pixel by pixel), and `scorp plot` draws a
run's curves."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import shapely
from PIL import Image

from scorp_sumo.cli import main
from scorp_sumo.render.curves import plot_runs
from scorp_sumo.render.frames import AGENT_COLOURS, OFFROAD, ROAD, Renderer, box_corners
from scorp_sumo.render.run import RenderConfig, trace_episodes
from scorp_sumo.sim.cosim import SOURCES, SimConfig

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.usefixtures("one_thread")


def _rgb(colour: str) -> np.ndarray:
    return np.array([int(colour[i:i + 2], 16) for i in (1, 3, 5)])


def _near(pixels: np.ndarray, colour: str, tolerance: float = 12.0) -> np.ndarray:
    return np.linalg.norm(pixels.astype(float) - _rgb(colour), axis=-1) < tolerance


def _rendered(scenario: Path | str, planners: tuple[str, ...], seconds: float = 2.0):
    layer, panels = trace_episodes(scenario, RenderConfig(planner=planners), SimConfig(episode_seconds=seconds))
    return layer, panels, Renderer(layer, panels, 0.1, panel_px=400)


def _check_frame(layer, panels, renderer: Renderer, k: int) -> None:
    image = renderer.frame(k)
    assert image.shape == (renderer.fig.bbox.height, renderer.fig.bbox.width, 3)
    x0, x1 = renderer.axes[0].get_xlim()
    y0, y1 = renderer.axes[0].get_ylim()
    view = shapely.box(x0 + 2, y0 + 2, x1 - 2, y1 - 2)
    pixels_per_m = float(np.diff(renderer.to_pixel(0, np.array([[x0, y0], [x0 + 100, y0]]))[:, 0])[0]) / 100
    for i, panel in enumerate(panels):
        snap = panel.trace.snapshots[min(k, len(panel.trace.snapshots) - 1)]
        boxes = snap.boxes()
        footprints = [shapely.Polygon(c) for c in box_corners(boxes)]
        for j in np.flatnonzero(snap.agents.valid):
            centre = shapely.Point(boxes[j, :2])
            # An agent's own centre pixel shows its source's colour, unless another box covers it.
            others = [f for m, f in enumerate(footprints) if m != j and snap.agents.valid[m] and f.distance(centre) < 1]
            if not view.contains(centre) or others or min(boxes[j, 3:5]) * pixels_per_m < 4:
                continue
            col, row = renderer.to_pixel(i, boxes[j:j + 1, :2])[0]
            assert _near(image[row, col], AGENT_COLOURS[SOURCES[snap.source[j]]]), (panel.title, snap.ids[j])
        # Lane centre lines away from every agent show road (or the dashed centre line itself).
        agents = shapely.MultiPoint(boxes[snap.agents.valid, :2]).buffer(6.0)
        plans = [p[..., :2].reshape(-1, 2) for s, p in panel.trace.plans.items() if s <= k]
        busy = shapely.union_all([agents, *(shapely.MultiPoint(p).buffer(2.0) for p in plans),
                                  layer.crossings.buffer(1.0), *(shapely.LineString(s.segment).buffer(2.0)
                                                                 for s in layer.stop_lines)])
        points = np.concatenate([line[:: max(1, len(line) // 8)] for line in layer.centre_lines])
        free = np.array([p for p in points if view.contains(shapely.Point(p)) and not busy.contains(shapely.Point(p))])
        assert len(free) >= 10
        pixels = image[tuple(renderer.to_pixel(i, free)[:, ::-1].T)]
        # Road grey, the white dashes, or their blend: neutral grey no darker than the road.
        on_lane = (np.ptp(pixels.astype(int), axis=-1) < 12) & (pixels.mean(-1) >= _rgb(ROAD).mean() - 12)
        assert on_lane.mean() > 0.9, on_lane.mean()
        # Far from the road: the off-road colour.
        axis_x, axis_y = np.linspace(x0 + 3, x1 - 3, 25), np.linspace(y0 + 3, y1 - 3, 25)
        grid = np.stack(np.meshgrid(axis_x, axis_y), -1).reshape(-1, 2)
        away = layer.road.buffer(4.0).union(layer.sidewalks.buffer(4.0)).union(layer.crossings.buffer(4.0))
        off = np.array([p for p in grid if not away.contains(shapely.Point(p))])
        if len(off):
            pixels = image[tuple(renderer.to_pixel(i, off)[:, ::-1].T)]
            assert _near(pixels, OFFROAD, 8).mean() > 0.97


def test_frames_show_each_agent_in_its_colour_where_it_is_and_lanes_where_they_are(four_way_bundle: Path) -> None:
    layer, panels, renderer = _rendered(four_way_bundle, ("cv", "sumo"))
    try:
        assert [p.title for p in panels] == ["cv", "sumo"] and renderer.num_frames == 21
        for k in (0, 12, 20):
            _check_frame(layer, panels, renderer, k)
        # The CAVs are drawn: at least one CAV pixel per valid CAV in the first panel.
        image = renderer.frame(20)
        cav = _near(image, AGENT_COLOURS["cav"])
        assert cav.sum() >= 20 * panels[0].trace.snapshots[-1].num_cavs
    finally:
        renderer.close()


def test_plain_sumo_scenario_with_persons_and_lights_renders(tmp_path: Path) -> None:
    scenario = ROOT / "networks/sumo/random_mixed/random_mixed.sumocfg"
    layer, panels, renderer = _rendered(scenario, ("sumo",), seconds=1.0)
    try:
        _check_frame(layer, panels, renderer, 10)
    finally:
        renderer.close()
    out = tmp_path / "one.png"
    assert main(["render", str(ROOT / "networks/sumo/grid_actuated/grid_actuated.sumocfg"), "--planner", "cv",
                 "--out", str(out), "--episode-seconds", "1", "--panel-px", "200"]) == 0
    image = np.asarray(Image.open(out).convert("RGB"))
    assert image.shape[1] == 200 and _near(image, AGENT_COLOURS["cav"]).any()
    assert not list(tmp_path.glob(".*tmp*"))


def test_gif_has_a_frame_per_drawn_step_and_panels_side_by_side(four_way_bundle: Path, tmp_path: Path) -> None:
    out = tmp_path / "two.gif"
    assert main(["render", str(four_way_bundle), "--planner", "cv", "--seeds", "2", "--out", str(out),
                 "--episode-seconds", "1", "--every", "2", "--panel-px", "160"]) == 0
    gif = Image.open(out)
    assert gif.n_frames == 6 and gif.size[0] == 320  # steps 0, 2, ..., 10; two seeds, a panel each
    assert main(["render", str(four_way_bundle), "--planner", "cv", "--out", str(tmp_path / "x.webm")]) == 1
    assert main(["render", str(four_way_bundle), "--planner", str(tmp_path / "none.pt"),
                 "--out", str(tmp_path / "y.gif")]) == 1
    assert not (tmp_path / "y.gif").exists()


def test_mp4_when_ffmpeg_is_there(four_way_bundle: Path, tmp_path: Path) -> None:
    pytest.importorskip("imageio_ffmpeg")
    out = tmp_path / "a.mp4"
    assert main(["render", str(four_way_bundle), "--planner", "cv", "--out", str(out), "--episode-seconds", "0.5",
                 "--panel-px", "128"]) == 0
    assert out.stat().st_size > 1000 and out.read_bytes()[4:8] == b"ftyp"


def _log(path: Path, columns: tuple[str, ...], rows: list[dict[str, float]]) -> Path:
    path.mkdir(parents=True, exist_ok=True)
    with (path / "log.csv").open("w", newline="") as f:
        writer = csv.DictWriter(f, columns)
        writer.writeheader()
        writer.writerows(rows)
    return path


def test_plot_draws_the_panels_the_log_has(tmp_path: Path) -> None:
    from scorp_sumo.posttrain.run import COLUMNS

    rng = np.random.default_rng(0)
    rows = [{"iteration": i + 1, "reward_mean": 0.1 * i, "reward_std": 0.05, "kl": 1e-3 * i, "grad_norm": 1 + i,
             "gate_dropped": 4, "gate_raw": 8 - i, "gate_normalised": 4 + i, "collision_rate": rng.random(),
             "offroad_rate": rng.random(), "progress": rng.random(), "clip_fraction": 0.1, "policy_loss": -0.01,
             "alarm": ""} for i in range(6)]
    run = _log(tmp_path / "run", COLUMNS, rows)
    out, titles = plot_runs([run], tmp_path / "curves.png")
    assert titles[:4] == ["reward R_ENV", "KL to the reference (k3)", "gradient norm (before clipping)",
                          "gate: fraction dropped / raw / normalised"]
    assert "loss" not in titles and "DPO margin / accuracy" not in titles  # columns this log does not have
    image = np.asarray(Image.open(out).convert("RGB"))
    assert _near(image, "#1f77b4", 40).sum() > 200  # the curves are drawn (matplotlib's first colour)
    pre = _log(tmp_path / "pre", ("step", "loss", "lr", "grad_norm", "samples_per_s"),
               [{"step": 10 * i, "loss": 1 / (i + 1), "lr": 2e-4, "grad_norm": 2.0, "samples_per_s": 50}
                for i in range(5)])
    assert main(["plot", str(pre)]) == 0 and (pre / "curves.png").is_file()
    assert main(["plot", str(tmp_path / "missing")]) == 1
    (tmp_path / "empty").mkdir()
    (tmp_path / "empty" / "log.csv").write_text("iteration,kl\n")
    assert main(["plot", str(tmp_path / "empty")]) == 1


def test_demo_writes_its_table_gif_and_curves(tmp_path: Path) -> None:
    from scorp_sumo.demo import DemoConfig, run_demo
    from scorp_sumo.evaluate.run import CALIBRATION

    config = DemoConfig(out=str(tmp_path / "demo"), records=(str(ROOT / "networks/womd/t_junction.tfrecord"),),
                        train=(str(ROOT / "networks/sumo/merge/merge.sumocfg"),), iterations=1, episodes=1,
                        candidates=2, seeds=1, every=8)
    outputs = run_demo(config)
    table = outputs["table"].read_text()
    rows = [line.split("|")[1].strip() for line in table.splitlines() if line.startswith("| ") and "---" not in line]
    named = ["pretrained", "posttrained", "sumo", "cv"]  # after the header row and the calibration rows evaluate adds
    assert rows[1:] == [c for c in CALIBRATION if c not in named] + named
    assert "1 / 1" in table
    gif = Image.open(outputs["gif"])
    assert gif.n_frames == 11 and gif.size[0] == 3 * RenderConfig().panel_px  # steps 0, 8, ..., 80; three panels
    assert outputs["checkpoint"].is_file() and np.asarray(Image.open(outputs["curves"])).std() > 10
