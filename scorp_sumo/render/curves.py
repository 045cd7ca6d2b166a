"""`scorp plot`: a training run's curves from its log.csv, one panel per quantity, several runs overlaid.

Post-training (`scorp train`, every method): reward (mean ± std over the candidates), KL to the reference,
gradient norm (before clipping), the fractions of what the gate dropped, kept raw and normalised (groups, or
CAV rows under --credit agent), the reward terms, clipped fraction and policy loss; pre-training (`scorp
pretrain`): loss, learning rate, gradient norm. A panel shows the columns the logs have.
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import MaxNLocator

from converters.files import claim_folder, replace_file

# (title, columns, y scale); the gate columns are counts (of groups or of CAV rows: log.csv's gate_unit), drawn as
# fractions of their sum, which compares runs of either unit.
PANELS = (
    ("reward R_ENV", ("reward_mean",), "linear"),
    ("KL to the reference (k3)", ("kl",), "linear"),
    ("gradient norm (before clipping)", ("grad_norm",), "log"),
    ("gate: fraction dropped / raw / normalised", ("gate_dropped", "gate_raw", "gate_normalised"), "linear"),
    ("reward terms", ("collision_rate", "offroad_rate", "progress"), "linear"),
    ("clipped fraction", ("clip_fraction",), "linear"),
    ("policy loss", ("policy_loss",), "linear"),
    ("DPO margin / accuracy", ("margin", "accuracy"), "linear"),
    ("loss", ("loss",), "log"),
    ("learning rate", ("lr",), "log"),
)
_GATE = ("gate_dropped", "gate_raw", "gate_normalised")


def read_log(run: str | Path) -> tuple[Path, dict[str, np.ndarray]]:
    """RUN (a folder holding log.csv, or the file) → (the file, column → float array; NaN where not a number)."""
    path = Path(run)
    path = path / "log.csv" if path.is_dir() else path
    if not path.is_file():
        raise ValueError(f"{path}: no training log (a run folder of scorp train / scorp pretrain holds log.csv)")
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: the training log has no rows yet")

    def number(text: str | None) -> float:
        try:
            return float(text) if text not in (None, "") else math.nan
        except ValueError:
            return math.nan

    columns = {name: np.array([number(row.get(name)) for row in rows]) for name in rows[0]}
    x = next((name for name in ("iteration", "step") if name in columns), None)
    if x is None:
        raise ValueError(f"{path}: the training log has neither an iteration nor a step column")
    columns["x"] = columns[x]
    return path, columns


def _finite(values: np.ndarray) -> bool:
    return bool(np.isfinite(values).any())


def plot_runs(runs: list[str | Path], out: str | Path, labels: list[str] | None = None) -> tuple[Path, list[str]]:
    """Draw the curves of ``runs`` into the PNG ``out``; returns its path and the panel titles drawn."""
    logs = [read_log(run) for run in runs]
    out = Path(out)
    if not out.parent.is_dir():  # made before drawing; a file where a folder must be: one line
        claim_folder(out.parent, "scorp plot")
    labels = labels or [str(p.parent.name if p.name == "log.csv" else p.stem) for p, _ in logs]
    panels = [(t, cols, scale) for t, cols, scale in PANELS
              if any(c in log and _finite(log[c]) for _, log in logs for c in cols)]
    if not panels:
        raise ValueError(f"{logs[0][0]}: the log has none of the columns scorp plot draws")
    n = len(panels)
    cols = min(3, n)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.2 * rows), squeeze=False)
    step_name = "iteration" if "iteration" in logs[0][1] else "step"
    for ax, (title, names, scale) in zip(axes.flat, panels, strict=False):
        for (_, log), label, colour in zip(logs, labels, plt.rcParams["axes.prop_cycle"].by_key()["color"] * 4,
                                           strict=False):
            x = log["x"]
            total = sum(np.nan_to_num(log[c]) for c in _GATE if c in log) if names == _GATE else None
            for j, name in enumerate(names):
                if name not in log or not _finite(log[name]):
                    continue
                y = log[name] / np.where(total > 0, total, np.nan) if total is not None else log[name]
                text = name if len(names) > 1 else label
                if len(names) > 1 and len(logs) > 1:
                    text = f"{label}: {name}"
                ax.plot(x, y, color=colour if len(names) == 1 else None, linestyle=("-", "--", ":")[j % 3],
                        marker="." if len(x) < 40 else None, label=text)
                if name == "reward_mean" and "reward_std" in log:
                    ax.fill_between(x, y - log["reward_std"], y + log["reward_std"], color=colour, alpha=0.15)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel(step_name)
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        if scale == "log" and all(np.nanmin(log[c]) > 0 for _, log in logs for c in names
                                  if c in log and _finite(log[c])):
            ax.set_yscale("log")
        ax.grid(alpha=0.3)
        if len(names) > 1 or len(logs) > 1:
            ax.legend(fontsize=7)
    for ax in list(axes.flat)[n:]:
        ax.set_axis_off()
    fig.tight_layout()
    try:
        replace_file(out, lambda tmp: fig.savefig(tmp, dpi=100, format="png"))
    finally:
        plt.close(fig)
    return out, [t for t, _, _ in panels]


def _cmd_plot(args: argparse.Namespace) -> int:
    out = args.out
    if out is None and Path(args.runs[0]).is_dir():
        out = Path(args.runs[0]) / "curves.png"
    if out is None:
        print("scorp plot: error: --out is needed when RUN is a file", file=sys.stderr)
        return 1
    try:
        path, titles = plot_runs(args.runs, out, args.label)
    except ValueError as err:
        print(f"scorp plot: error: {err}", file=sys.stderr)
        return 1
    print(f"wrote {path} ({', '.join(titles)})")
    return 0


def add_plot_parser(sub: argparse._SubParsersAction, text: str) -> None:
    p = sub.add_parser("plot", help=text, description=__doc__.split("\n\n")[1] if __doc__ else None)
    p.add_argument("runs", nargs="+", help="run folders (holding log.csv) or log files; several are overlaid")
    p.add_argument("--out", type=Path, default=None, help="the PNG (default: RUN/curves.png of the first run)")
    p.add_argument("--label", action="append", default=None, help="a legend label per run (repeat)")
    p.set_defaults(func=_cmd_plot)
