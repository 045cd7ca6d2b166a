"""The paper's variance-gate ablation: the same pre-trained planner post-trained with VG-GRPO under several gate
settings (std1, std2), plain GRPO (no gate) among them, one closed-loop table (scorp evaluate).

    python scripts/paper_gate_ablation.py [--scale small|full] [--gates none 0.03,0.06 ...] [--pretrained CKPT]

Small scale (2-core CPU): the shipped small checkpoint, 15 iterations per gate on networks/sumo (about 10
minutes each), evaluated on the bundled WOMD records. Full scale (GPU machine): --pretrained (or pre-trained
here on --pretrain-data), post-trained on --train, evaluated on --eval; its run time was not measured in this
project (no GPU in its sessions). The paper's own figures are not part of this project.
"""

from __future__ import annotations

import argparse

from scorp_sumo.evaluate import experiments as ex


def _gates(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--gates", nargs="+", default=["none", "0.03,0.06", "0.00,0.06", "0.03,0.09"],
                        help="gate settings, a table row each (none: plain GRPO)")


def main() -> None:
    args, scale, work = ex.parse(__doc__, "gates", more=_gates)
    init = ex.initial_planner(args, scale, work)
    rows = {"pretrained": str(init)}
    for gate in args.gates:
        name = "gate-" + gate.replace(",", "-")
        rows[name] = str(ex.posttrained(scale, init, ex.train_scenarios(args), work / name, gate=gate))
    ex.table(scale, rows, ex.eval_scenarios(args, work), work / "table")


if __name__ == "__main__":
    ex.script(main)
