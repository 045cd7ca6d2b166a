"""`scorp render`: closed-loop episodes of one scenario as a picture or an animation, one panel per planner
and seed, side by side on the same view (diverse outcomes of repeated inference; pre-trained against
post-trained; a planner against SUMO's driver)."""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass, field
from pathlib import Path

from scorp_sumo.config import add_config_arguments, config_from_args
from scorp_sumo.evaluate.closed_loop import EpisodeTrace, drive_episode
from scorp_sumo.evaluate.run import BASELINES, load_checkpoints, row_names, shared_sim_config
from scorp_sumo.planner.checkpoint import CheckpointError
from scorp_sumo.render.frames import Panel, Renderer
from scorp_sumo.render.map_layer import MapLayer
from scorp_sumo.render.video import check_output, write_frames
from scorp_sumo.sim.cosim import CoSim, ScenarioSource, SimConfig, SimulationError


@dataclass(frozen=True)
class RenderConfig:
    planner: tuple[str, ...] = field(default=("networks/checkpoints/small.pt",), metadata={
        "help": "a panel each: log, sumo, cv or a planner checkpoint"})
    out: str = field(default="runs/render.gif", metadata={"help": "the picture: .png (one frame), .gif or .mp4"})
    seeds: int = field(default=1, metadata={"help": "seeds per planner, a panel each (repeated inference)"})
    first_seed: int = field(default=0, metadata={"help": "the seeds are first_seed .. first_seed + seeds - 1"})
    replan_every: int = field(default=10, metadata={"help": "T_a: steps executed between decisions"})
    at: float = field(default=-1.0, metadata={"help": ".png: the time (s) shown; negative: the episode's end"})
    every: int = field(default=1, metadata={"help": "animations: draw every n-th step"})
    fps: float = field(default=10.0, metadata={"help": "animations: frames per second (10 at --every 1: real time)"})
    panel_px: int = field(default=480, metadata={"help": "width and height of each panel in pixels"})
    margin_m: float = field(default=25.0, metadata={"help": "view: metres around the CAVs' paths"})

    def __post_init__(self) -> None:
        if not self.planner:
            raise ValueError("RenderConfig: --planner names no planner")
        if min(self.seeds, self.replan_every, self.every) < 1 or self.first_seed < 0:
            raise ValueError("RenderConfig: seeds, replan_every and every >= 1, first_seed >= 0")
        if self.fps <= 0 or self.panel_px < 64 or self.margin_m < 0:
            raise ValueError("RenderConfig: fps > 0, panel_px >= 64, margin_m >= 0")
        if len(self.planner) * self.seeds > 8:
            raise ValueError("RenderConfig: at most 8 panels (planners × seeds)")


def trace_episodes(scenario: str | Path, config: RenderConfig, sim_config: SimConfig) -> tuple[MapLayer, list[Panel]]:
    """Every (planner, seed) episode of ``scenario`` with what it traced, and the scenario's map layer."""
    checkpoints = load_checkpoints(config.planner, config.replan_every)
    sim_config = shared_sim_config(sim_config, list(checkpoints.values()))
    names = row_names(config.planner)
    panels = []
    with CoSim(ScenarioSource.open(scenario), sim_config) as sim:
        if "log" in config.planner and sim.source.bundle is None:
            raise ValueError(f"{scenario}: a plain .sumocfg has no log to replay (planner log)")
        layer = MapLayer.build(sim.net, sim.source.bundle)
        for spec, name in zip(config.planner, names, strict=True):
            driver, planner = (spec, None) if spec in BASELINES else ("planner", checkpoints[spec])
            for seed in range(config.first_seed, config.first_seed + config.seeds):
                trace = EpisodeTrace()
                metrics = drive_episode(sim, driver, planner, seed, config.replan_every, trace)
                panels.append(Panel(name if config.seeds == 1 else f"{name} · seed {seed}", trace, metrics))
    return layer, panels


def render(scenario: str | Path, config: RenderConfig, sim_config: SimConfig = SimConfig(),
           progress: bool = True) -> Path:
    """Run the episodes and write ``config.out``; returns its path."""
    from tqdm import tqdm

    out = Path(config.out)
    check_output(out)
    layer, panels = trace_episodes(scenario, config, sim_config)
    renderer = Renderer(layer, panels, sim_config.step_length, config.panel_px, config.margin_m)
    try:
        if out.suffix.lower() == ".png":
            last = renderer.num_frames - 1
            steps = [last if config.at < 0 else min(last, round(config.at / sim_config.step_length))]
        else:
            steps = list(range(0, renderer.num_frames, config.every))
        bar = tqdm(steps, desc="frames", unit="frame", file=sys.stderr, disable=not progress or None)
        write_frames(out, (renderer.frame(k) for k in bar), config.fps)
    finally:
        renderer.close()
    return out


def _cmd_render(args: argparse.Namespace) -> int:
    config, sim = config_from_args(RenderConfig, args), config_from_args(SimConfig, args)
    try:
        out = render(args.scenario, config, sim)
    except (ValueError, CheckpointError, SimulationError) as err:
        print(f"scorp render: error: {err}", file=sys.stderr)
        return 1
    print(f"wrote {out}")
    return 0


def add_render_parser(sub: argparse._SubParsersAction, text: str) -> None:
    p = sub.add_parser("render", help=text,
                       description="Closed-loop episodes of one scenario (a bundle folder or .sumocfg) drawn side by "
                                   "side: roads, every agent's box (CAVs highlighted, the background by who drives "
                                   "it), 1 s history, the CAVs' plans, signal states, time and running metrics.")
    p.add_argument("scenario", help="a scenario bundle folder or a .sumocfg")
    add_config_arguments(p, RenderConfig)
    add_config_arguments(p, SimConfig)
    p.set_defaults(func=_cmd_render)
