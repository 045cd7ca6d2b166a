"""The paper's experiments as pipelines of the commands: pre-train, post-train, evaluate (scripts/paper_*.py).

Two scales. ``small`` runs on a 2-core CPU: the small preset, post-training on the bundled plain SUMO
scenarios (networks/sumo) and evaluation on the bundled synthetic WOMD records converted to bundles: different
networks, so nothing evaluated was trained on. ``full`` is the paper's setting for a GPU machine: the paper
preset, pre-trained on the WOMD shards the user names, evaluated on the scenarios the user names (keep them
apart by network). Every stage writes under WORK/ and is reused when its output exists, so a run that stops
continues where it stopped.
"""

from __future__ import annotations

import argparse
import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from converters.convert import Configs, convert_all
from scorp_sumo.evaluate.run import EvaluateConfig, evaluate
from scorp_sumo.sim.cosim import SimConfig

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "networks" / "checkpoints" / "small.pt"


@dataclass(frozen=True)
class Scale:
    """How big an experiment is; `SCALES` holds the two, and the scripts' options override single fields."""

    name: str
    preset: str
    pretrain_steps: int  # optimiser steps of each pre-training run
    pretrain_data: str  # WOMD shards or bundles to imitate; "" synthetic scenes
    iterations: int  # post-training iterations
    episodes: int  # post-training episodes per iteration
    candidates: int  # G
    seeds: int  # evaluation seeds per scenario
    episode_seconds: float
    workers: int

    def __post_init__(self) -> None:
        if min(self.pretrain_steps, self.iterations, self.episodes, self.seeds, self.workers) < 1 or \
                self.candidates < 2 or self.episode_seconds <= 0:
            raise ValueError(f"Scale {self.name}: steps, iterations, episodes, seeds, workers >= 1, candidates >= 2, "
                             "episode_seconds > 0")


SCALES = {
    # Minutes on 2 CPU cores per stage (pre-training ~0.25 s a step, post-training ~10 min per 15 iterations).
    "small": Scale("small", "small", pretrain_steps=2000, pretrain_data="", iterations=15, episodes=2, candidates=10,
                   seeds=3, episode_seconds=8.0, workers=1),
    # The paper's planner and post-training settings; pre-training steps: warm-up plus three decay periods of
    # 3000 (the rate is then 2e-4 x 0.02^3: nothing is left to learn), iterations and workers our choice.
    "full": Scale("full", "paper", pretrain_steps=12_000, pretrain_data="", iterations=200, episodes=16,
                  candidates=10, seeds=3, episode_seconds=8.0, workers=8),
}


def add_scale_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scale", choices=SCALES, default="small")
    parser.add_argument("--work", type=Path, default=None, help="folder of every stage (default runs/paper-SCRIPT)")
    parser.add_argument("--train", nargs="+", default=None,
                        help="post-training scenarios (default, small: networks/sumo)")
    parser.add_argument("--eval", nargs="+", default=None,
                        help="evaluation scenarios (default, small: the bundled WOMD records, converted)")
    for name in ("pretrain_steps", "iterations", "episodes", "candidates", "seeds", "workers"):
        parser.add_argument(f"--{name.replace('_', '-')}", type=int, default=None, help=f"override Scale.{name}")
    parser.add_argument("--pretrain-data", default=None, help="override Scale.pretrain_data")
    parser.add_argument("--episode-seconds", type=float, default=None, help="override Scale.episode_seconds")


def parse(doc: str, name: str, pretrained: bool = True,
          more: Callable[[argparse.ArgumentParser], None] | None = None) -> tuple[argparse.Namespace, Scale, Path]:
    """A paper script's command line: the scale options (and --pretrained, and ``more``); returns the options,
    the scale and the work folder (--work, default runs/paper-NAME-SCALE)."""
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_scale_arguments(parser)
    if pretrained:
        parser.add_argument("--pretrained", type=Path, default=None,
                            help="the pre-trained checkpoint (default: small scale the shipped one; full: pre-train)")
    if more is not None:
        more(parser)
    args = parser.parse_args()
    scale = scale_from_args(args)
    return args, scale, args.work or ROOT / "runs" / f"paper-{name}-{scale.name}"


def scale_from_args(args: argparse.Namespace) -> Scale:
    overrides = {f.name: getattr(args, f.name) for f in dataclasses.fields(Scale)
                 if f.name not in ("name", "preset") and getattr(args, f.name, None) is not None}
    return dataclasses.replace(SCALES[args.scale], **overrides)


def train_scenarios(args: argparse.Namespace) -> list[str]:
    if args.train:
        return list(args.train)
    if args.scale != "small":
        raise SystemExit("--scale full: name the post-training scenarios with --train")
    return [str(p) for p in sorted((ROOT / "networks" / "sumo").glob("*/*.sumocfg"))]


def eval_scenarios(args: argparse.Namespace, work: Path) -> list[str]:
    """The evaluation scenarios; at the small scale the bundled WOMD records, converted into WORK/eval-bundles."""
    if args.eval:
        return list(args.eval)
    if args.scale != "small":
        raise SystemExit("--scale full: name the evaluation scenarios with --eval")
    outcomes = convert_all(sorted((ROOT / "networks" / "womd").glob("*.tfrecord")), work / "eval-bundles", Configs())
    folders = sorted({o.folder for o in outcomes if o.status in ("converted", "skipped")})
    if not folders:
        raise SystemExit(f"no bundled WOMD record converted: {'; '.join(o.message for o in outcomes)}")
    return [str(work / "eval-bundles" / f) for f in folders]


def pretrained(scale: Scale, out: Path, adaln: bool = True, seed: int = 0) -> Path:
    """A planner pre-trained by `scorp pretrain` at this scale (OUT/last.pt), continued where a run stopped."""
    from scorp_sumo.train.pretrain import TrainConfig, train

    last = out / "last.pt"
    config = TrainConfig(preset=scale.preset, adaln=adaln, steps=scale.pretrain_steps, data=scale.pretrain_data,
                         seed=seed, out=str(out), resume=str(last) if last.is_file() else None,
                         synthetic_batches=scale.pretrain_steps, normalizer_batches=min(20, scale.pretrain_steps))
    return train(config).checkpoint


def initial_planner(args: argparse.Namespace, scale: Scale, work: Path) -> Path:
    """What post-training starts from: --pretrained, else the shipped checkpoint (small) or a pre-training run."""
    if args.pretrained:
        return args.pretrained
    return SHIPPED if scale.name == "small" else pretrained(scale, work / "pretrain")


def _posttrain_config(scale: Scale, init: Path, data: list[str], out: Path, **fields: Any) -> Any:
    from scorp_sumo.posttrain.run import PostTrainConfig

    return PostTrainConfig(init=str(init), data=tuple(data), out=str(out), iterations=scale.iterations,
                           episodes=scale.episodes, episode_seconds=scale.episode_seconds, candidates=scale.candidates,
                           workers=scale.workers, collect_episodes=scale.episodes * scale.iterations, **fields)


def posttrained(scale: Scale, init: Path, data: list[str], out: Path, gate: str = "0.03,0.06", seed: int = 0,
                method: str = "vggrpo", dataset: str = "", quiet: bool = True) -> Path:
    """``init`` post-trained by `scorp train --method` at this scale (OUT/last.pt), resumed where it stopped."""
    from scorp_sumo.posttrain.methods import post_train

    post_train(_posttrain_config(scale, init, data, out, method=method, dataset=dataset, gate=gate, seed=seed,
                                 resume=(out / "last.pt").is_file()), quiet=quiet)
    return out / "last.pt"


def rollouts(scale: Scale, init: Path, data: list[str], path: Path, seed: int = 0) -> Path:
    """The rollout dataset of ``init`` on ``data`` (`scorp collect`: as many episodes as VG-GRPO runs at this
    scale), collected unless ``path`` holds it."""
    from scorp_sumo.posttrain.methods import collect

    return path if path.is_file() else collect(_posttrain_config(scale, init, data, path.parent, seed=seed), path)


def table(scale: Scale, planners: dict[str, str], scenarios: list[str], out: Path,
          progress: bool = False) -> dict[str, Any]:
    """`scorp evaluate` of the rows ``planners`` (row name → baseline name or checkpoint) on ``scenarios``;
    checkpoint rows are named by linking each checkpoint as OUT/../checkpoints/NAME.pt."""
    links = out.parent / "checkpoints"
    links.mkdir(parents=True, exist_ok=True)
    specs = []
    for name, spec in planners.items():
        if spec in ("log", "sumo", "cv"):
            specs.append(spec)
            continue
        link = links / f"{name}.pt"
        link.unlink(missing_ok=True)
        link.symlink_to(Path(spec).resolve())
        specs.append(str(link))
    config = EvaluateConfig(planner=tuple(specs), scenarios=tuple(scenarios), out=str(out), seeds=scale.seeds,
                            workers=scale.workers)
    results = evaluate(config, SimConfig(episode_seconds=scale.episode_seconds), progress=progress)
    print((out / "table.md").read_text(), end="")
    return results
