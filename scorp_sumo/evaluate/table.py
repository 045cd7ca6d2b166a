"""The evaluation's tables from its episode rows: pure functions, no simulation.

A row is one episode (planner, scenario, seed) as a dict: ``planner``, ``scenario``, ``seed``, ``status``
(ok, failed, skipped), ``error``, ``cavs`` and, where ok, ``values`` and ``counts`` (`EpisodeMetrics`).
An episode (scenario, seed) is compared where every row that ran it finished it ok: one row's failure takes
that episode out of every row, so that all rows are figures of the same episodes (`compare`). The log row has
no episode on a plain .sumocfg (skipped): it is compared on the bundles' episodes only. A planner's figure for
one seed pools its compared episodes of that seed (`scorp_sumo.metrics.pooled`); the table gives mean ± std
over seeds, and beside it how many episodes that took, how many finished and how many were run.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from scorp_sumo.metrics import UNITS, pooled

# The table's columns: the paper's metrics, each per-episode rate beside its per-step rate.
COLUMNS = ("CR", "CR_step", "OR", "OR_step", "AS", "ADE", "Kin")
LOWER_IS_BETTER = {"CR", "CR_step", "OR", "OR_step", "ADE", "Kin"}
LABELS = {"CR_step": "CR/step", "OR_step": "OR/step"}

Episode = tuple[str, int]  # (scenario, seed)


def compare(rows: Sequence[dict[str, Any]]) -> tuple[list[Episode], dict[Episode, list[str]]]:
    """The episodes every row that ran them finished ok (sorted), and the others with the rows that failed each."""
    failed: dict[Episode, list[str]] = {}
    for r in rows:
        if r["status"] != "skipped":
            failed.setdefault((r["scenario"], r["seed"]), [])
            if r["status"] != "ok":
                failed[r["scenario"], r["seed"]].append(r["planner"])
    return sorted(e for e, names in failed.items() if not names), {e: n for e, n in sorted(failed.items()) if n}


def summarise(rows: Sequence[dict[str, Any]], planners: Sequence[str], seeds: Sequence[int]) -> list[dict[str, Any]]:
    """One summary per planner, in order: per-seed pooled metrics over the compared episodes (`compare`), their
    mean and std over seeds (NaN seeds left out; std 0 for one seed), how many episodes they pool
    (``compared``) and the row's episode counts by status."""
    common = set(compare(rows)[0])
    out = []
    for name in planners:
        mine = [r for r in rows if r["planner"] == name]
        used = [r for r in mine if (r["scenario"], r["seed"]) in common and r["status"] == "ok"]
        per_seed = {}
        for seed in seeds:
            counts = [r["counts"] for r in used if r["seed"] == seed]
            if counts:
                per_seed[seed] = pooled(counts)
        metrics = {}
        for metric in COLUMNS:
            v = np.array([m[metric] for m in per_seed.values() if not math.isnan(m[metric])])
            metrics[metric] = ((float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else 0.0) if v.size
                               else (math.nan, math.nan))
        status = {s: sum(r["status"] == s for r in mine) for s in ("ok", "failed", "skipped")}
        out.append({"planner": name, "metrics": metrics, "per_seed": per_seed, "compared": len(used),
                    "episodes": status})
    return out


def comparison_notes(rows: Sequence[dict[str, Any]]) -> list[str]:
    """The table's account of its episodes: how many are compared, and each one left out with who failed it."""
    common, left_out = compare(rows)
    lines = [f"Compared on the {len(common)} episode(s) (scenario × seed) that every row finished; "
             f"{len(left_out)} left out of every row because a row failed them."]
    if any(r["status"] == "skipped" for r in rows):
        lines.append("log: compared on the converted bundles' episodes only (a plain .sumocfg has no log).")
    lines += [f"left out: {scenario} (seed {seed}): failed by {', '.join(names)}"
              for (scenario, seed), names in left_out.items()]
    return lines


def _cell(mean: float, std: float) -> str:
    return "n/a" if math.isnan(mean) else f"{mean:.2f} ± {std:.2f}"


def markdown(summary: Sequence[dict[str, Any]], heading: str, notes: Sequence[str]) -> str:
    """The paper's layout: a row per planner, the metrics (`COLUMNS`) as mean ± std over seeds, the episode
    counts, then the notes."""
    arrows = {m: " ↓" if m in LOWER_IS_BETTER else "" for m in COLUMNS}
    head = ["Planner", *(f"{LABELS.get(m, m)} ({UNITS[m]}){arrows[m]}" for m in COLUMNS),
            "Episodes compared", "Episodes ok / run"]
    lines = [heading, "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for row in summary:
        counts = row["episodes"]
        cells = [row["planner"], *(_cell(*row["metrics"][m]) for m in COLUMNS), str(row["compared"]),
                 f"{counts['ok']} / {counts['ok'] + counts['failed']}"]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "Mean ± std over seeds. Each seed's figure pools that seed's compared episodes: the controlled "
                  "agents (CR, OR: % of them with a collision / off-road event), their valid steps (AS, ADE; "
                  "CR/step, OR/step: % of them in a counted collision / off the road) and step pairs (Kin: % over "
                  "6 m/s² or 0.3 1/m). log (the CAVs replay their log) and sumo (SUMO's driver model drives them) "
                  "are the floors a planner is judged against."]
    if notes:
        lines += ["", "## Notes", "", *(f"- {note}" for note in notes)]
    return "\n".join(lines) + "\n"


def results_csv(rows: Sequence[dict[str, Any]]) -> str:
    """One line per episode: planner, scenario, seed, status, whether the table compares it, error, CAV count,
    then the metrics (`COLUMNS`)."""
    common = set(compare(rows)[0])
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["planner", "scenario", "seed", "status", "compared", "error", "cavs", *COLUMNS])
    for r in rows:
        values = r.get("values") or {}
        compared = r["status"] == "ok" and (r["scenario"], r["seed"]) in common
        writer.writerow([r["planner"], r["scenario"], r["seed"], r["status"], compared, r["error"], r["cavs"],
                         *(repr(float(values[m])) if m in values else "" for m in COLUMNS)])
    return buffer.getvalue()
