"""`scorp demo`: the toolkit's whole job on the bundled data, in minutes on a laptop CPU.

1. convert the bundled WOMD-format records into SUMO scenario bundles (`scorp convert`);
2. post-train the shipped checkpoint with VG-GRPO in the SUMO closed loop on the bundled plain SUMO
   scenarios (`scorp train`): other networks than the evaluation's, so nothing evaluated was trained on;
3. evaluate pre-trained against post-trained and the sumo and cv baselines on the converted bundles
   (`scorp evaluate`);
4. draw pre-trained against post-trained on the first converted scenario as a GIF (`scorp render`) and the
   post-training curves (`scorp plot`).
Every stage writes under --out; a second run reuses the bundles and continues the post-training run.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from converters.files import OutputError
from scorp_sumo.config import add_config_arguments, config_from_args

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class DemoConfig:
    out: str = field(default="runs/demo", metadata={"help": "folder of every stage and output"})
    records: tuple[str, ...] = field(default=(), metadata={
        "help": "WOMD TFRecords to convert and evaluate on (default: the bundled networks/womd/*.tfrecord)"})
    train: tuple[str, ...] = field(default=(), metadata={
        "help": "post-training scenarios (default: the bundled networks/sumo/*/*.sumocfg)"})
    init: str = field(default="networks/checkpoints/small.pt", metadata={"help": "the pre-trained checkpoint"})
    iterations: int = field(default=4, metadata={"help": "VG-GRPO iterations"})
    episodes: int = field(default=2, metadata={"help": "closed-loop episodes per iteration"})
    candidates: int = field(default=10, metadata={"help": "G, candidates per outer step"})
    seeds: int = field(default=2, metadata={"help": "evaluation seeds per scenario"})
    every: int = field(default=2, metadata={"help": "GIF: draw every n-th step"})
    workers: int = field(default=1, metadata={"help": "worker processes of post-training and evaluation"})

    def __post_init__(self) -> None:
        if min(self.iterations, self.episodes, self.seeds, self.every, self.workers) < 1 or self.candidates < 2:
            raise ValueError("DemoConfig: iterations, episodes, seeds, every, workers >= 1, candidates >= 2")


def _stage(number: int, text: str) -> None:
    print(f"[{number}/4] {text}", file=sys.stderr, flush=True)


def run_demo(config: DemoConfig) -> dict[str, Path]:
    """Run every stage; returns the outputs by name (table, results, gif, curves, checkpoint)."""
    from converters.convert import Configs, convert_all
    from scorp_sumo.evaluate.experiments import SCALES, posttrained, table
    from scorp_sumo.render.curves import plot_runs
    from scorp_sumo.render.run import RenderConfig, render

    out = Path(config.out)
    records = [Path(r) for r in config.records] or sorted((ROOT / "networks" / "womd").glob("*.tfrecord"))
    train = list(config.train) or [str(p) for p in sorted((ROOT / "networks" / "sumo").glob("*/*.sumocfg"))]
    init = Path(config.init) if Path(config.init).is_absolute() or Path(config.init).is_file() else ROOT / config.init
    if not records or not train:
        raise ValueError(f"nothing to {'convert' if not records else 'post-train on'}: name --records / --train")
    scale = dataclasses.replace(SCALES["small"], iterations=config.iterations, episodes=config.episodes,
                                candidates=config.candidates, seeds=config.seeds, workers=config.workers)

    _stage(1, f"converting {len(records)} WOMD-format record(s) into SUMO scenario bundles -> {out / 'bundles'}")
    outcomes = list(convert_all(records, out / "bundles", Configs()))
    bad = [o for o in outcomes if o.status not in ("converted", "skipped")]
    if bad:
        raise ValueError(f"conversion failed: {bad[0].message}")
    bundles = sorted({str(out / "bundles" / o.folder) for o in outcomes})

    _stage(2, f"VG-GRPO from {init.name}: {config.iterations} iteration(s) x {config.episodes} episode(s), "
              f"G = {config.candidates}, on {len(train)} SUMO scenario(s) -> {out / 'posttrain'}")
    checkpoint = posttrained(scale, init, train, out / "posttrain", quiet=False)

    _stage(3, f"closed-loop evaluation on the {len(bundles)} converted bundle(s), {config.seeds} seed(s) -> "
              f"{out / 'evaluate'}")
    table(scale, {"pretrained": str(init), "posttrained": str(checkpoint), "sumo": "sumo", "cv": "cv"}, bundles,
          out / "evaluate", progress=True)

    _stage(4, f"drawing {Path(bundles[0]).name} and the training curves")
    links = out / "checkpoints"  # named by `table`, so the panels carry the rows' names
    gif = render(bundles[0], RenderConfig(planner=(str(links / "pretrained.pt"), str(links / "posttrained.pt"), "sumo"),
                                          out=str(out / "demo.gif"), every=config.every, fps=10 / config.every))
    curves, _ = plot_runs([out / "posttrain"], out / "curves.png")
    return {"table": out / "evaluate" / "table.md", "results": out / "evaluate" / "results.csv", "gif": gif,
            "curves": curves, "checkpoint": checkpoint}


def _cmd_demo(args: argparse.Namespace) -> int:
    config = config_from_args(DemoConfig, args)
    tick = time.perf_counter()
    try:
        outputs = run_demo(config)
    except (ValueError, RuntimeError, OutputError) as err:
        print(f"scorp demo: error: {err}", file=sys.stderr)
        return 1
    print(f"\nscorp demo done in {time.perf_counter() - tick:.0f} s:")
    for name, path in outputs.items():
        print(f"  {name:<10} {path}")
    return 0


def add_demo_parser(sub: argparse._SubParsersAction, text: str) -> None:
    p = sub.add_parser("demo", help=text, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_config_arguments(p, DemoConfig)
    p.set_defaults(func=_cmd_demo)
