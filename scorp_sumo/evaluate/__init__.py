"""Closed-loop evaluation: planners and baselines driving the CAVs, scored with the paper's metrics."""

from scorp_sumo.evaluate.closed_loop import DRIVERS, closed_loop_config, closed_loop_episode, score_episode

__all__ = ["DRIVERS", "closed_loop_config", "closed_loop_episode", "score_episode"]
