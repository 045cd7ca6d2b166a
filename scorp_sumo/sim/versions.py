"""Which SUMO this process runs: the versions of its Python packages and of the libsumo library loaded.

pyproject pins eclipse-sumo (the binaries netconvert and sumo), sumo-data, libsumo, traci and sumolib to one
release, because PyPI's newest releases of them are not always one version; `one_sumo_version` tells an
install that does not follow the pin, and evaluation records the version beside its results.
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version

import libsumo

PACKAGES = ("eclipse-sumo", "sumo-data", "libsumo", "traci", "sumolib")


def sumo_versions() -> dict[str, str]:
    """{package: installed version ("absent" where it is not installed)}, and the loaded libsumo's own
    version under "libsumo (loaded)"."""
    out = {}
    for name in PACKAGES:
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = "absent"
    out["libsumo (loaded)"] = libsumo.getVersion()[1].removeprefix("SUMO ").strip()
    return out


def one_sumo_version() -> str:
    """The one SUMO version of this install; RuntimeError naming the packages where they differ."""
    found = sumo_versions()
    if len(set(found.values())) != 1:
        listed = ", ".join(f"{name} {v}" for name, v in found.items())
        raise RuntimeError(f"SUMO packages at different versions ({listed}): reinstall with pyproject's pins")
    return next(iter(found.values()))
