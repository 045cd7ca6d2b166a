"""The evaluation's tables from its episode rows: pure functions, no simulation.

A row is one episode (planner, scenario, seed) as a dict: ``planner``, ``scenario``, ``seed``, ``status``
(ok, failed, skipped), ``error``, ``cavs`` and, where ok, ``values`` and ``counts`` (`EpisodeMetrics`).
A planner's figure for one seed pools all its ok episodes of that seed (`scorp_sumo.metrics.pooled`); the
table gives mean ± std over seeds, and beside it how many episodes that took of how many were run.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from scorp_sumo.metrics import METRICS, UNITS, pooled

LOWER_IS_BETTER = {"CR", "OR", "ADE", "Kin"}


def summarise(rows: Sequence[dict[str, Any]], planners: Sequence[str], seeds: Sequence[int]) -> list[dict[str, Any]]:
    """One summary per planner, in order: per-seed pooled metrics, their mean and std over seeds (NaN seeds
    left out; std 0 for one seed), and the episode counts by status."""
    out = []
    for name in planners:
        mine = [r for r in rows if r["planner"] == name]
        per_seed = {}
        for seed in seeds:
            ok = [r["counts"] for r in mine if r["seed"] == seed and r["status"] == "ok"]
            if ok:
                per_seed[seed] = pooled(ok)
        metrics = {}
        for metric in METRICS:
            v = np.array([m[metric] for m in per_seed.values() if not math.isnan(m[metric])])
            metrics[metric] = ((float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else 0.0) if v.size
                               else (math.nan, math.nan))
        status = {s: sum(r["status"] == s for r in mine) for s in ("ok", "failed", "skipped")}
        out.append({"planner": name, "metrics": metrics, "per_seed": per_seed, "episodes": status})
    return out


def _cell(mean: float, std: float) -> str:
    return "n/a" if math.isnan(mean) else f"{mean:.2f} ± {std:.2f}"


def markdown(summary: Sequence[dict[str, Any]], heading: str, notes: Sequence[str]) -> str:
    """The paper's layout: a row per planner, CR, OR, AS, ADE, Kin as mean ± std over seeds, then the notes."""
    arrows = {m: " ↓" if m in LOWER_IS_BETTER else "" for m in METRICS}
    head = ["Planner", *(f"{m} ({UNITS[m]}){arrows[m]}" for m in METRICS), "Episodes (ok / run)"]
    lines = [heading, "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for row in summary:
        counts = row["episodes"]
        run = counts["ok"] + counts["failed"]
        cells = [row["planner"], *(_cell(*row["metrics"][m]) for m in METRICS), f"{counts['ok']} / {run}"]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "Mean ± std over seeds. Each seed's figure pools every episode of that seed: the controlled "
                  "agents (CR, OR: % of them with a collision / off-road event), their valid steps (AS, ADE) and "
                  "step pairs (Kin: % over 6 m/s² or 0.3 1/m). Failed episodes count in 'run' and not in the "
                  "figures; they are listed below."]
    if notes:
        lines += ["", "## Notes", "", *(f"- {note}" for note in notes)]
    return "\n".join(lines) + "\n"


def results_csv(rows: Sequence[dict[str, Any]]) -> str:
    """One line per episode: planner, scenario, seed, status, error, CAV count, then the metrics."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["planner", "scenario", "seed", "status", "error", "cavs", *METRICS])
    for r in rows:
        values = r.get("values") or {}
        writer.writerow([r["planner"], r["scenario"], r["seed"], r["status"], r["error"], r["cavs"],
                         *(repr(float(values[m])) if m in values else "" for m in METRICS)])
    return buffer.getvalue()
