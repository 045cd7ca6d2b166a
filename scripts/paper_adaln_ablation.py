"""The paper's AdaLN-Zero ablation: the planner pre-trained with and without AdaLN-Zero conditioning (same
data, steps and seed), one closed-loop table (scorp evaluate), constant velocity beside them.

    python scripts/paper_adaln_ablation.py [--scale small|full] [--pretrain-steps N] [--work DIR] [--eval ...]

Small scale (2-core CPU): two pre-training runs of the small preset on synthetic scenes (2000 steps, about 8
minutes each), evaluated on the bundled WOMD records. Full scale (GPU machine): the paper preset on
--pretrain-data (WOMD shards), evaluated on --eval; its run time was not measured in this project (no GPU in
its sessions). The paper's own figures are not part of this project.
"""

from __future__ import annotations

from scorp_sumo.evaluate import experiments as ex


def main() -> None:
    args, scale, work = ex.parse(__doc__, "adaln", pretrained=False)
    rows = {"cv": "cv"}
    for name, adaln in (("adaln-zero", True), ("no-adaln", False)):
        rows[name] = str(ex.pretrained(scale, work / name, adaln=adaln))
    ex.table(scale, rows, ex.eval_scenarios(args, work), work / "table")


if __name__ == "__main__":
    ex.script(main)
