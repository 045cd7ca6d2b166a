"""WOMD map → SUMO network: intersections found from geometry, junction connections, signals, fidelity report."""

from converters.sumo_net.build import NetworkResult, build_network
from converters.sumo_net.config import NetworkConfig
from converters.sumo_net.signals import signal_row

__all__ = ["NetworkConfig", "NetworkResult", "build_network", "signal_row"]
