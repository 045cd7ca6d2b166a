"""Waymo Open Motion Dataset Scenario records, read and written without TensorFlow."""

from converters.womd.decode import decode_scenario, encode_scenario, iter_scenarios, read_scenario, scan_scenarios
from converters.womd.tfrecord import TFRecordFile, write_tfrecord
from converters.womd.types import LaneType, ObjectType, RoadEdgeType, RoadLineType, Scenario, SignalState

__all__ = [
    "LaneType", "ObjectType", "RoadEdgeType", "RoadLineType", "Scenario", "SignalState", "TFRecordFile",
    "decode_scenario", "encode_scenario", "iter_scenarios", "read_scenario", "scan_scenarios", "write_tfrecord",
]
