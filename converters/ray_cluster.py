"""Connecting to Ray (an optional extra), shared by `scorp convert --ray` and the co-simulation's Ray worker pool."""

from __future__ import annotations

from converters.errors import ConversionError


def init_ray(address: str | None = None, num_cpus: int | None = None, runtime_env: dict | None = None):
    """Ray, connected to the cluster at ``address``, or to a local one it starts (on the loopback interface,
    ``num_cpus`` CPUs, every CPU when None) unless Ray is running already; Ray is imported only here."""
    try:
        import ray
    except ImportError:
        raise ConversionError("Ray is not installed: pip install 'scorp-sumo[ray]'") from None
    if not ray.is_initialized():
        options: dict = {"address": address, "log_to_driver": False, "runtime_env": runtime_env}
        if address is None:  # a local cluster stays on the loopback interface
            options.update(include_dashboard=False, _node_ip_address="127.0.0.1", num_cpus=num_cpus)
        ray.init(**options)
    return ray
