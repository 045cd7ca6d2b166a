"""Training of the planner: imitation pre-training (online post-training comes later)."""

from scorp_sumo.train.pretrain import TrainConfig, TrainingError, TrainResult, add_pretrain_parser, train
from scorp_sumo.train.synthetic import SyntheticSceneDataset

__all__ = ["SyntheticSceneDataset", "TrainConfig", "TrainResult", "TrainingError", "add_pretrain_parser", "train"]
