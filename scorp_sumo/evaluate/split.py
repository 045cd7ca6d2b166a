"""`scorp split`: the paper's data-distribution subsets, from closed-loop scores of one planner.

Every scenario is scored by `scorp evaluate` with the planner (all seeds); then
- low: the scenarios where it collided or left the road in any episode (CR or OR above 0);
- high: the top ``high_fraction`` of all scenarios by score, taken from the clean ones only;
- full: every scenario that was scored.
The score of a scenario is the mean over its episodes of (100 − CR − OR), the share of CAVs that stayed clean,
then its mean speed AS (progress) to order the clean ones. A scenario whose episodes failed is in no list and
marked failed in scores.csv. The lists hold one scenario per line (absolute paths): `scorp train --data` and
`scorp evaluate --scenarios` take them.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import io
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from converters.files import MARKER, check_folder, write_json, write_text
from scorp_sumo.config import add_config_arguments, config_from_args
from scorp_sumo.evaluate.run import EvaluateConfig, prepare, run
from scorp_sumo.planner import CheckpointError
from scorp_sumo.sim.cosim import SimConfig

LISTS = ("low", "high", "full")
TOOL = "scorp split"  # the name in OUT/config.json: only scorp split writes there


@dataclass(frozen=True)
class SplitConfig:
    planner: str = field(default="networks/checkpoints/small.pt", metadata={"help": "the checkpoint that scores"})
    data: tuple[str, ...] = field(default=(), metadata={
        "help": "scenarios: bundle folders, folders of them / of .sumocfg files, .sumocfg files, list files"})
    out: str = field(default="runs/split", metadata={
        "help": "folder of low.txt, high.txt, full.txt, scores.csv (and config.json, evaluation/): a new or empty "
                "one, or one scorp split wrote"})
    seeds: int = field(default=1, metadata={"help": "closed-loop episodes (seeds) per scenario"})
    high_fraction: float = field(default=0.5, metadata={
        "help": "high: this share of all scenarios, the best scored among the clean ones"})
    workers: int = field(default=1, metadata={"help": "worker processes (one SUMO each)"})

    def __post_init__(self) -> None:
        if not 0 < self.high_fraction <= 1 or self.seeds < 1 or self.workers < 1:
            raise ValueError("SplitConfig: 0 < high_fraction <= 1, seeds and workers >= 1")


def scenario_scores(episodes: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per scenario (in first-seen order): mean CR, OR, AS, ADE over its ok episodes, ``clean`` (mean of
    100 − CR − OR) and ``failed`` (no episode ok)."""
    by: dict[str, list[dict[str, Any]]] = {}
    for row in episodes:
        by.setdefault(row["scenario"], []).append(row)
    out = []
    for scenario, rows in by.items():
        ok = [r["values"] for r in rows if r["status"] == "ok"]
        mean = {m: float(np.nanmean([v[m] for v in ok])) if ok and not all(math.isnan(v[m]) for v in ok)
                else math.nan for m in ("CR", "OR", "AS", "ADE")}
        clean = float(np.mean([100.0 - v["CR"] - (0.0 if math.isnan(v["OR"]) else v["OR"]) for v in ok])) if ok \
            else math.nan
        out.append({"scenario": scenario, "episodes": len(ok), "failed": not ok, **mean, "clean": clean})
    return out


def split_lists(scores: list[dict[str, Any]], high_fraction: float) -> dict[str, list[str]]:
    """low / high / full scenario lists from `scenario_scores` (pure: the test checks membership with it)."""
    scored = [s for s in scores if not s["failed"]]
    low = [s["scenario"] for s in scored if s["clean"] < 100.0]
    ranked = sorted((s for s in scored if s["clean"] >= 100.0),
                    key=lambda s: (-(0.0 if math.isnan(s["AS"]) else s["AS"]), s["scenario"]))
    count = math.ceil(high_fraction * len(scored))
    return {"low": low, "high": [s["scenario"] for s in ranked[:count]], "full": [s["scenario"] for s in scored]}


def split(config: SplitConfig, sim: SimConfig = SimConfig()) -> dict[str, list[str]]:
    """Score ``config.data`` (into OUT/evaluation) and write the lists and scores.csv into OUT, a folder of scorp
    split's (`check_folder`: one holding anything else is refused before anything is loaded; a bad input leaves
    nothing)."""
    out = check_folder(config.out, TOOL)
    # Every input checked here; the planner alone (no calibration rows): the lists are its scores.
    plan = prepare(EvaluateConfig(planner=(config.planner,), scenarios=config.data, out=str(out / "evaluation"),
                                  seeds=config.seeds, workers=config.workers, calibration=False), sim)
    write_json(out / MARKER, {"tool": TOOL, "config": dataclasses.asdict(config)})  # OUT made by prepare's claim
    results = run(plan)
    scores = scenario_scores(results["episodes"])
    lists = split_lists(scores, config.high_fraction)

    texts = {f"{name}.txt": "".join(f"{Path(p).resolve()}\n" for p in lists[name]) for name in LISTS}
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["scenario", "episodes", "failed", "CR", "OR", "AS", "ADE", "clean", *LISTS])
    for s in scores:
        writer.writerow([s["scenario"], s["episodes"], s["failed"], *(repr(s[m]) for m in ("CR", "OR", "AS", "ADE",
                                                                                          "clean")),
                         *(s["scenario"] in lists[name] for name in LISTS)])
    texts["scores.csv"] = buffer.getvalue()
    for name, text in texts.items():  # each file whole or not at all
        write_text(out / name, text)
    return lists


def _cmd_split(args: argparse.Namespace) -> int:
    config, sim = config_from_args(SplitConfig, args), config_from_args(SimConfig, args)
    try:
        lists = split(config, sim)
    except (ValueError, CheckpointError) as err:
        print(f"scorp split: error: {err}", file=sys.stderr)
        return 1
    print(", ".join(f"{name} {len(lists[name])}" for name in LISTS) + f" scenarios -> {config.out}")
    return 0


def add_split_parser(sub: argparse._SubParsersAction, text: str) -> None:
    p = sub.add_parser("split", help=text, description=__doc__.split("\n\n")[0] + " " + " ".join(
        __doc__.split("\n\n")[1].split()))
    add_config_arguments(p, SplitConfig)
    add_config_arguments(p, SimConfig)
    p.set_defaults(func=_cmd_split)


__all__ = ["LISTS", "SplitConfig", "scenario_scores", "split", "split_lists"]
