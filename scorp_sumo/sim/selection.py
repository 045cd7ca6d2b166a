"""Which vehicles the planner controls (the CAVs), chosen once at the episode start.

A converted bundle has roles (the SDC, tracks_to_predict, objects_of_interest); a plain .sumocfg has
none, so there the default is the vehicles nearest the network centre. Only vehicles of the allowed
SUMO vehicle classes are candidates (by default passenger cars: a plain .sumocfg's bicycles and long
trucks are no planner's vehicles; a bundle's vehicles are all passenger class). Every selection but an
explicit id list leaves at least one present vehicle to SUMO, so that something reacts to the CAVs.
"""

from __future__ import annotations

from collections import Counter

import numpy as np
from sumolib.net.lane import SUMO_VEHICLE_CLASSES

CAV_SELECTIONS = ("roles", "sdc", "nearest", "radius", "all")
ALL_CLASSES = "all"


def parse_cav_classes(spec: str) -> frozenset[str] | None:
    """``--cav-classes`` (comma-separated SUMO vehicle classes, or ``all``) → the classes, None for all."""
    if spec.strip() == ALL_CLASSES:
        return None
    classes = frozenset(c.strip() for c in spec.split(",") if c.strip())
    unknown = sorted(classes - SUMO_VEHICLE_CLASSES)
    if not classes or unknown:
        raise ValueError(f"cav_classes: {', '.join(unknown) or 'none given'} is no SUMO vehicle class "
                         f"(give e.g. passenger,truck or {ALL_CLASSES})")
    return classes


def choose_cavs(selection: str, present: list[str], xy: np.ndarray, *, role_rank: dict[str, int] | None,
                centre: np.ndarray, num_cavs: int, radius_m: float, max_cavs: int, explicit: tuple[str, ...] = (),
                vclasses: list[str] | None = None, allowed: frozenset[str] | None = None
                ) -> tuple[tuple[str, ...], str]:
    """The CAV ids, in order, and a sentence saying how they were chosen.

    present: the vehicles SUMO has now; xy (N, 2) their positions; role_rank: bundle roles (0 SDC,
    1 tracks_to_predict, 2 objects_of_interest), None for a plain .sumocfg; centre: what 'nearest' and
    'radius' measure from when there is no SDC (the network centre); vclasses (N,): their SUMO vehicle
    classes, and allowed: those that may be chosen (None: every class; an explicit list is never filtered).
    """
    if explicit:
        chosen = [v for v in explicit if v in present][:max_cavs]
        missing = [v for v in explicit if v not in present]
        how = "listed by --cavs" + (f"; not present at the start: {', '.join(missing)}" if missing else "")
        return tuple(chosen), how
    sdc = [v for v in present if role_rank and role_rank.get(v) == 0]  # the origin, whatever its class
    origin = xy[present.index(sdc[0])] if sdc else centre
    where = "the SDC" if sdc else "the network centre"
    keep = np.ones(len(present), bool) if allowed is None else np.array([c in allowed for c in vclasses], bool)
    candidates, at = [v for v, k in zip(present, keep, strict=True) if k], xy[keep]
    if role_rank is None and selection in ("roles", "sdc"):
        how = f"a plain .sumocfg has no roles, so the {num_cavs} nearest the network centre"
        selection = "nearest"
    elif selection == "roles":
        chosen = sorted((v for v in candidates if role_rank.get(v, 3) < 3), key=lambda v: (role_rank[v], v))
        how = "the SDC, tracks_to_predict and objects_of_interest"
    elif selection == "sdc":
        chosen, how = [v for v in sdc if v in candidates], "the SDC"
    else:
        how = ""
    if selection in ("nearest", "radius", "all"):
        d = np.hypot(*(at - origin).T) if len(candidates) else np.zeros(0)
        order = np.argsort(d, kind="stable")
        if selection == "radius":
            order = order[d[order] <= radius_m]
            how = how or f"every vehicle within {radius_m:g} m of {where}"
        elif selection == "nearest":
            order = order[:num_cavs]
            how = how or f"the {num_cavs} nearest {where}"
        else:
            how = "every vehicle present"
        chosen = [candidates[i] for i in order]
        if len(present) > 1:
            chosen = chosen[: len(present) - 1]  # leave SUMO at least one vehicle to react
    if allowed is not None:
        left = Counter(c for c, k in zip(vclasses, keep, strict=True) if not k)
        how += f", of the {'/'.join(sorted(allowed))} vehicles only" + (
            f" (not candidates: {', '.join(f'{n} {c}' for c, n in sorted(left.items()))})" if left else "")
    return tuple(chosen[:max_cavs]), how
