"""The paper's data-distribution table: VG-GRPO on the low, high and full subsets of the training scenarios
(`scorp split` with the pre-trained planner: low = where it collides or leaves the road, high = its best
scored, full = all), one closed-loop table (scorp evaluate) with the pre-trained planner beside them.

    python scripts/paper_data_ablation.py [--scale small|full] [--pretrained CKPT] [--work DIR] [--train ...]

Small scale (2-core CPU), from the shipped small checkpoint: the split of networks/sumo (about 1 minute),
then 15 VG-GRPO iterations per subset (about 10 minutes each), evaluated on the bundled WOMD records. Full
scale (GPU machine): --pretrained, --train and --eval named; not timed in this project (no GPU in its
sessions). The paper's own figures are not part of this project.
"""

from __future__ import annotations

from scorp_sumo.evaluate import experiments as ex
from scorp_sumo.evaluate.split import LISTS, SplitConfig, split
from scorp_sumo.sim.cosim import SimConfig


def main() -> None:
    args, scale, work = ex.parse(__doc__, "data")
    init = ex.initial_planner(args, scale, work)
    if not (work / "split" / "full.txt").is_file():
        split(SplitConfig(planner=str(init), data=tuple(ex.train_scenarios(args)), out=str(work / "split"),
                          seeds=scale.seeds, workers=scale.workers), SimConfig(episode_seconds=scale.episode_seconds))
    rows = {"pretrained": str(init)}
    for name in LISTS:
        listed = work / "split" / f"{name}.txt"
        if not listed.read_text().strip():
            print(f"{listed}: no scenario in the {name} subset; its row is left out")
            continue
        rows[name] = str(ex.posttrained(scale, init, [str(listed)], work / name))
    ex.table(scale, rows, ex.eval_scenarios(args, work), work / "table")


if __name__ == "__main__":
    ex.script(main)
