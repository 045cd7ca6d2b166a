"""The paper's post-training-methods table: the same pre-trained planner post-trained online with VG-GRPO,
by SFT on demonstrations, by DPO and by offline RL (AWR) on one rollout dataset it collected, one
closed-loop table (scorp evaluate) with the pre-trained planner beside them.

    python scripts/paper_methods.py [--scale small|full] [--pretrained CKPT] [--work DIR] [--train ...] [--eval ...]

Small scale (2-core CPU), from the shipped small checkpoint on networks/sumo: VG-GRPO 15 iterations (about
10 minutes); SFT 15 epochs over 40 generated demonstration windows (about 2 minutes); the rollout dataset
(30 episodes, about 4 minutes), then DPO 15 epochs (about 4 minutes) and AWR 15 epochs (about 9 minutes);
evaluated on the bundled WOMD records. Full scale (GPU machine): --pretrained (or pre-trained here on
--pretrain-data), --train and --eval named; not timed in this project (no GPU in its sessions). The
paper's own figures are not part of this project.
"""

from __future__ import annotations

from scorp_sumo.evaluate import experiments as ex


def main() -> None:
    args, scale, work = ex.parse(__doc__, "methods")
    init = ex.initial_planner(args, scale, work)
    data = ex.train_scenarios(args)
    rows = {"pretrained": str(init)}
    for method in ("vggrpo", "sft", "dpo", "offline-rl"):
        # DPO and offline RL learn from one rollout dataset of the pre-trained planner, collected once.
        dataset = str(ex.rollouts(scale, init, data, work / "rollouts.pt")) if method in ("dpo", "offline-rl") else ""
        rows[method] = str(ex.posttrained(scale, init, data, work / method, method=method, dataset=dataset))
    ex.table(scale, rows, ex.eval_scenarios(args, work), work / "table")


if __name__ == "__main__":
    ex.script(main)
