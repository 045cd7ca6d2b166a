"""The paper's AdaLN-Zero ablation: the planner pre-trained with and without AdaLN-Zero conditioning (same
data, steps and seed), one closed-loop table (scorp evaluate), constant velocity beside them.

    python scripts/paper_adaln_ablation.py [--scale small|full] [--pretrain-steps N] [--work DIR] [--eval ...]

Small scale (2-core CPU): two pre-training runs of the small preset on synthetic scenes (2000 steps, about 8
minutes each), evaluated on the bundled WOMD records. Full scale (GPU machine): the paper preset on
--pretrain-data (WOMD shards), evaluated on --eval; its run time was not measured in this project (no GPU in
its sessions). The paper's own figures are not part of this project.
"""

from __future__ import annotations

import argparse

from scorp_sumo.evaluate.experiments import (
    ROOT,
    add_scale_arguments,
    eval_scenarios,
    pretrained,
    scale_from_args,
    table,
)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_scale_arguments(parser)
    args = parser.parse_args()
    scale = scale_from_args(args)
    work = args.work or ROOT / "runs" / f"paper-adaln-{scale.name}"
    rows = {"cv": "cv"}
    for name, adaln in (("adaln-zero", True), ("no-adaln", False)):
        rows[name] = str(pretrained(scale, work / name, adaln=adaln))
    table(scale, rows, eval_scenarios(args, work), work / "table")


if __name__ == "__main__":
    main()
