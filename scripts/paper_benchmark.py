"""The paper's benchmark table: log, SUMO's driver, constant velocity, the pre-trained planner and the planner
post-trained with VG-GRPO, one closed-loop table (scorp evaluate).

    python scripts/paper_benchmark.py [--scale small|full] [--pretrained CKPT] [--work DIR] [--train ...] [--eval ...]

Small scale (2-core CPU): the shipped small checkpoint as the pre-trained planner, 15 post-training
iterations on networks/sumo (about 10 minutes), evaluated on the bundled WOMD records (3 seeds, 8 s
episodes, about 2 minutes). Full scale (GPU machine): the paper preset pre-trained here on --pretrain-data
(WOMD shards) unless --pretrained is given, post-trained on --train, evaluated on --eval; its run time
was not measured in this project (no GPU in its sessions). The paper's own figures are not part of this
project: its table is the reference to hold ours against.
"""

from __future__ import annotations

from scorp_sumo.evaluate import experiments as ex


def main() -> None:
    args, scale, work = ex.parse(__doc__, "benchmark")
    init = ex.initial_planner(args, scale, work)
    tuned = ex.posttrained(scale, init, ex.train_scenarios(args), work / "vggrpo")
    ex.table(scale, {"log": "log", "sumo": "sumo", "cv": "cv", "pretrained": str(init), "vggrpo": str(tuned)},
             ex.eval_scenarios(args, work), work / "table")


if __name__ == "__main__":
    ex.script(main)
