"""The paper's experiments as pipelines of the commands: pre-train, post-train, evaluate (scripts/paper_*.py).

Two scales. ``small`` runs on a 2-core CPU: the small preset, post-training on the bundled plain SUMO
scenarios (networks/sumo) and evaluation on the bundled synthetic WOMD records converted to bundles: different
networks, so nothing evaluated was trained on. ``full`` is the paper's setting for a GPU machine: the paper
preset, pre-trained on the WOMD shards the user names, evaluated on the scenarios the user names (keep them
apart by network). Every stage writes under WORK/ (a folder of the script's own: one holding anything else is
refused) and is reused when its output exists, so a run that stops continues where it stopped.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from converters.convert import Configs, convert_all
from converters.files import MARKER, OutputError, claim_folder, replace_file, write_json
from scorp_sumo.evaluate.run import EvaluateConfig, ResumeError, prepare, run
from scorp_sumo.planner.checkpoint import CheckpointError
from scorp_sumo.sim.cosim import SimConfig

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "networks" / "checkpoints" / "small.pt"
SYNTHETIC = "synthetic"  # --pretrain-data: pre-train on synthetic scenes, as the small scale does


@dataclass(frozen=True)
class Scale:
    """How big an experiment is; `SCALES` holds the two, and the scripts' options override single fields."""

    name: str
    preset: str
    pretrain_steps: int  # optimiser steps of each pre-training run
    pretrain_data: str  # WOMD shards or bundles to imitate, or SYNTHETIC; "": none named (refused where it pre-trains)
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
    "small": Scale("small", "small", pretrain_steps=2000, pretrain_data=SYNTHETIC, iterations=15, episodes=2,
                   candidates=10, seeds=3, episode_seconds=8.0, workers=1),
    # The paper's planner and post-training settings; pre-training steps: warm-up plus three decay periods of
    # 3000 (the rate is then 2e-4 x 0.02^3: nothing is left to learn), iterations and workers our choice; the WOMD
    # shards to pre-train on are the user's to name.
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
    parser.add_argument("--pretrain-data", default=None,
                        help=f"what pre-training imitates: WOMD shards or bundles (scorp pretrain --data), or "
                             f"{SYNTHETIC} (the small scale's default); the full scale pre-trains on what it names")
    parser.add_argument("--episode-seconds", type=float, default=None, help="override Scale.episode_seconds")


def parse(doc: str, name: str, pretrained: bool = True,
          more: Callable[[argparse.ArgumentParser], None] | None = None) -> tuple[argparse.Namespace, Scale, Path]:
    """A paper script's command line: the scale options (and --pretrained for a script that post-trains one, and
    ``more``); returns the options, the scale and the work folder (--work, default runs/paper-NAME-SCALE), claimed
    for the script (WORK/config.json). A bad option is a one-line error (exit 1) before anything is written."""
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_scale_arguments(parser)
    if pretrained:
        parser.add_argument("--pretrained", type=Path, default=None,
                            help="the pre-trained checkpoint (default: small scale the shipped one; full: pre-train)")
    if more is not None:
        more(parser)
    args = parser.parse_args()
    try:
        scale = scale_from_args(args)
    except ValueError as err:
        raise SystemExit(str(err)) from None
    start = getattr(args, "pretrained", None)
    if start is not None and not start.is_file():
        raise SystemExit(f"{start}: no such checkpoint (--pretrained)")
    if scale.name != "small" and not args.eval:
        raise SystemExit(f"--scale {scale.name}: name the evaluation scenarios with --eval")
    if scale.name != "small" and pretrained and not args.train:
        raise SystemExit(f"--scale {scale.name}: name the post-training scenarios with --train")
    if not scale.pretrain_data and start is None:
        instead = ", or start from a checkpoint with --pretrained" if pretrained else ""
        raise SystemExit(f"--scale {scale.name} pre-trains the {scale.preset} preset on the WOMD shards that "
                         f"--pretrain-data names{instead} (--pretrain-data {SYNTHETIC}: on synthetic scenes)")
    work = args.work or ROOT / "runs" / f"paper-{name}-{scale.name}"
    tool = f"scripts/{parser.prog}"
    claim_folder(work, tool)  # `script`: a refusal is its one line
    write_json(work / MARKER, {"tool": tool, "scale": dataclasses.asdict(scale), "arguments": sys.argv[1:]})
    return args, scale, work


def script(main: Callable[[], None]) -> None:
    """Run a paper script's ``main``: a work folder, checkpoint or output it cannot use is a one-line error
    (exit 1), not a traceback."""
    try:
        main()
    except (OutputError, CheckpointError) as err:
        raise SystemExit(f"error: {err}") from None


def scale_from_args(args: argparse.Namespace) -> Scale:
    overrides = {f.name: getattr(args, f.name) for f in dataclasses.fields(Scale)
                 if f.name not in ("name", "preset") and getattr(args, f.name, None) is not None}
    return dataclasses.replace(SCALES[args.scale], **overrides)


def train_scenarios(args: argparse.Namespace) -> list[str]:
    """--train, or at the small scale (`parse` refuses the others without it) the bundled plain SUMO scenarios."""
    if args.train:
        return list(args.train)
    return [str(p) for p in sorted((ROOT / "networks" / "sumo").glob("*/*.sumocfg"))]


def eval_scenarios(args: argparse.Namespace, work: Path) -> list[str]:
    """--eval, or at the small scale (`parse` refuses the others without it) the bundled WOMD records, converted into
    WORK/eval-bundles."""
    if args.eval:
        return list(args.eval)
    outcomes = convert_all(sorted((ROOT / "networks" / "womd").glob("*.tfrecord")), work / "eval-bundles", Configs())
    folders = sorted({o.folder for o in outcomes if o.status in ("converted", "skipped")})
    if not folders:
        raise SystemExit(f"no bundled WOMD record converted: {'; '.join(o.message for o in outcomes)}")
    return [str(work / "eval-bundles" / f) for f in folders]


def pretrained(scale: Scale, out: Path, adaln: bool = True, seed: int = 0) -> Path:
    """A planner pre-trained by `scorp pretrain` at this scale (OUT/last.pt), continued where a run stopped."""
    from scorp_sumo.train.pretrain import TrainConfig, train

    last = out / "last.pt"
    data = "" if scale.pretrain_data == SYNTHETIC else scale.pretrain_data  # scorp pretrain's "": synthetic scenes
    config = TrainConfig(preset=scale.preset, adaln=adaln, steps=scale.pretrain_steps, data=data,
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


def named_checkpoint(links: Path, name: str, spec: str) -> Path:
    """LINKS/NAME.pt, which names a table row NAME (scorp evaluate names a row by its file): checkpoint ``spec``
    itself where it is that file (a --pretrained kept there), else a link to ``spec`` made there or re-pointed
    (every link there is this module's). A file there that is not ``spec`` is the user's: `OutputError`, never
    replaced nor removed."""
    link = links / f"{name}.pt"
    if link.exists() and not link.is_symlink():
        if Path(spec).exists() and link.samefile(spec):
            return link
        raise OutputError(f"{link}: a file this script did not write names row {name} (not {spec}); move it")
    target = Path(spec).resolve()
    replace_file(link, lambda tmp: tmp.symlink_to(target))  # a reader never finds the name missing
    return link


def table(scale: Scale, planners: dict[str, str], scenarios: list[str], out: Path,
          progress: bool = False) -> dict[str, Any]:
    """`scorp evaluate` of the rows ``planners`` (row name → baseline name or checkpoint) on ``scenarios``, with
    the calibration rows; checkpoint rows are named by OUT/../checkpoints/NAME.pt (`named_checkpoint`). The
    episodes OUT already holds for the same checkpoints and settings are reused (`scorp evaluate --resume`)."""
    links = out.parent / "checkpoints"
    links.mkdir(parents=True, exist_ok=True)
    specs = [spec if spec in ("log", "sumo", "cv") else str(named_checkpoint(links, name, spec))
             for name, spec in planners.items()]
    config = EvaluateConfig(planner=tuple(specs), scenarios=tuple(scenarios), out=str(out), seeds=scale.seeds,
                            workers=scale.workers, resume=True)  # a stopped table continues; a finished one is read
    sim = SimConfig(episode_seconds=scale.episode_seconds)
    try:
        plan = prepare(config, sim)
    except ResumeError:  # a table of other settings (the scale's options changed): made afresh
        plan = prepare(dataclasses.replace(config, resume=False), sim)
    results = run(plan, progress=progress)
    print((out / "table.md").read_text(), end="")
    return results
