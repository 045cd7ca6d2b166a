"""Where a planner's collisions come from: every controlled agent's first counted collision in closed loop,
by partner (another CAV or background traffic), where the partner is (front / rear / side), their headings
(same / opposite / crossing), and whether the agent was at fault (nuPlan's rule).

    python scripts/collision_anatomy.py --planner networks/checkpoints/small.pt --scenarios DIR_OR_LIST...
        [--driver planner|cv|log|sumo] [--seed 0]

Episodes as `scorp evaluate` drives them (8 s, the CAVs by role, replanning every second); episode i gets
seed SEED * 1000 + i. The shares of the agents add up to the CR of the episodes pooled.
"""

from __future__ import annotations

import argparse

import torch

from scorp_sumo.evaluate import DRIVERS
from scorp_sumo.evaluate.closed_loop import EpisodeTrace, closed_loop_config, drive_episode
from scorp_sumo.evaluate.scenarios import resolve_scenarios
from scorp_sumo.metrics.contacts import contact_table, first_contacts
from scorp_sumo.planner import Planner
from scorp_sumo.planner.checkpoint import CheckpointError
from scorp_sumo.sim.cosim import CoSim, ScenarioSource
from scorp_sumo.sim.env import stack_snapshots


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--planner", required=True, help="checkpoint (its N_a and T_a also set the episode)")
    parser.add_argument("--scenarios", nargs="+", required=True, help="as `scorp evaluate --scenarios`")
    parser.add_argument("--driver", choices=DRIVERS, default="planner", help="who drives the CAVs")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    try:
        planner = Planner.from_checkpoint(args.planner)
        scenarios = resolve_scenarios(args.scenarios)
    except (CheckpointError, OSError) as err:
        raise SystemExit(f"collision_anatomy: {err}") from None
    config, contacts, agents, failed = closed_loop_config(planner), [], 0, 0
    for i, scenario in enumerate(scenarios):
        trace = EpisodeTrace()
        try:
            with CoSim(ScenarioSource.open(scenario), config) as sim:
                metrics = drive_episode(sim, args.driver, planner, args.seed * 1000 + i, trace=trace)
        except Exception as err:  # a scenario that fails is named and counted, the others go on
            reason = str(err).splitlines()[0] if str(err) else type(err).__name__
            print(f"not scored: {reason}" if str(scenario) in reason else f"{scenario}: not scored: {reason}")
            failed += 1
            continue
        ctrl, speed, valid, bg, bg_valid, _ = stack_snapshots(trace.snapshots)
        contacts += first_contacts(ctrl, speed, valid, bg, bg_valid, metrics.first_collision)
        agents += int(metrics.counted.sum())
    if failed == len(scenarios):
        raise SystemExit(f"collision_anatomy: none of the {failed} scenarios could be scored")
    print(f"{args.driver} {args.planner}, seed {args.seed}, {len(scenarios) - failed} episodes"
          + (f" ({failed} not scored)" if failed else "") + ":")
    print(contact_table(contacts, agents))


if __name__ == "__main__":
    main()
