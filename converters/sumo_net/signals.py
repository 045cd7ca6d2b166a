"""WOMD traffic signals → SUMO traffic-light links and per-step SUMO state strings.

A WOMD signal sits on a lane inside the intersection (stop point at its start); that lane becomes
junction connections, each with a link index of the junction's traffic light (one tlLogic per
junction, tl id = junction id). The bundle's `signal_program_xml` replays the logged states in plain
SUMO; past the log each light goes on with netconvert's static program.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import sumolib

from converters.sumo_net.fidelity import BuiltConnection
from converters.womd.types import SignalState, SignalTable

# SUMO link states: r red, y yellow, G priority green, g green that yields, s stop then go, o off (yield).
_CHAR = {
    SignalState.ARROW_STOP: "r", SignalState.STOP: "r",
    SignalState.ARROW_CAUTION: "y", SignalState.CAUTION: "y",
    SignalState.ARROW_GO: "G", SignalState.GO: "g",
    SignalState.FLASHING_STOP: "s", SignalState.FLASHING_CAUTION: "o",
}
# Where several WOMD lanes share one SUMO link, the most restrictive state wins.
_RANK = {"r": 0, "s": 1, "y": 2, "o": 3, "g": 4, "G": 5}


def signal_links(signal_lanes: frozenset[int], built: list[BuiltConnection]) -> dict[int, tuple[str, tuple[int, ...]]]:
    """Signalised WOMD lane → (tls id, the link indices it controls); lanes controlling nothing are left out.

    A lane controls the links of the connections running through it, or, for a signal on an approach
    lane, the traffic-light links leaving it.
    """
    found: dict[int, dict[str, set[int]]] = {}
    for b in built:
        if not b.tls:
            continue
        lanes = set(b.spec.via) | {b.spec.links[0][0]} if b.spec.links else set(b.spec.via)
        for lid in lanes & signal_lanes:
            found.setdefault(lid, {}).setdefault(b.tls, set()).add(b.link_index)
    out = {}
    for lid, by_tls in found.items():
        tls = max(by_tls, key=lambda t: len(by_tls[t]))  # a lane inside one junction: one tls
        out[lid] = (tls, tuple(sorted(by_tls[tls])))
    return dict(sorted(out.items()))


def tls_programs(net: sumolib.net.Net) -> tuple[dict[str, int], dict[str, frozenset[int]]]:
    """tls id → number of links, and → links that are priority green ('G') in some phase of its program."""
    sizes, major = {}, {}
    for tls in net.getTrafficLights():
        programs = list(tls.getPrograms().values())
        states = [ph.state for prog in programs for ph in prog.getPhases()]
        sizes[tls.getID()] = max((len(s) for s in states), default=0)
        major[tls.getID()] = frozenset(i for s in states for i, ch in enumerate(s) if ch == "G")
    return sizes, major


def signal_row(table: SignalTable, step: int) -> dict[int, SignalState]:
    """The reported state of each WOMD lane at one step (lanes the step does not report left out)."""
    seen = np.flatnonzero(table.observed[step])
    return {int(table.lane_ids[j]): SignalState(int(table.states[step, j])) for j in seen}


def tls_states(row: Mapping[int, SignalState], links: Mapping[int, tuple[str, tuple[int, ...]]],
               sizes: Mapping[str, int], major: Mapping[str, frozenset[int]], unknown: str = "g") -> dict[str, str]:
    """WOMD signal row (lane → state at one step) → SUMO state string per tls, for setRedYellowGreenState.

    Links no WOMD lane reports (unsignalised turns, UNKNOWN states) get `unknown` ('g': go, yielding).
    A circular GO is 'G' on links the tls program ever treats as priority, else 'g' (permitted turns yield).
    """
    states = {tls: [unknown] * n for tls, n in sizes.items()}
    chosen: dict[tuple[str, int], str] = {}
    for lid, state in row.items():
        if lid not in links or state not in _CHAR:
            continue
        tls, indices = links[lid]
        for i in indices:
            ch = _CHAR[state]
            if ch == "g" and i in major.get(tls, ()):
                ch = "G"
            key = (tls, i)
            if key not in chosen or _RANK[ch] < _RANK[chosen[key]]:
                chosen[key] = ch
    for (tls, i), ch in chosen.items():
        states[tls][i] = ch
    return {tls: "".join(s) for tls, s in states.items()}


def _similarity(a: str, b: str) -> int:
    """Links on which two SUMO state strings agree about stop, caution or go."""
    kind = {"r": 0, "s": 0, "y": 1, "u": 1, "g": 2, "G": 2, "o": 2, "O": 2}
    return sum(kind.get(x, 3) == kind.get(y, 3) for x, y in zip(a, b, strict=False))


def signal_program_xml(tls_ids: tuple[str, ...], states: np.ndarray, dt: float, net: sumolib.net.Net,
                       after_seconds: float = 3600.0) -> str:
    """An additional file whose programs replay the logged SUMO states, so that plain sumo shows them too.

    states (S, T): the state string of each traffic light at log step k (SUMO time k * dt; '' where the log
    has none: the state before it holds). After the log, each light goes on with its static program (read
    from ``net``, loaded with withPrograms=True) from the phase most like its last logged state, for
    ``after_seconds``: one program per light, so that it is active from the start and SUMO's insertion
    checks see every state it will show. Offset -dt: SUMO shows a phase one step after it begins.
    """
    programs = {tls.getID(): next(iter(tls.getPrograms().values()), None) for tls in net.getTrafficLights()}
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<additional>"]
    for j, tls in enumerate(tls_ids):
        column = [str(s) for s in states[:, j]]
        first = next((s for s in column if s), "")
        if not first:
            continue
        phases: list[list] = []  # [state, duration] runs
        for s in column:
            s = s or (phases[-1][0] if phases else first)
            if phases and phases[-1][0] == s:
                phases[-1][1] += dt
            else:
                phases.append([s, dt])
        static = programs.get(tls)
        cycle = [(ph.state, float(ph.duration)) for ph in static.getPhases()] if static else []
        if cycle and sum(d for _, d in cycle) > 0:
            start = max(range(len(cycle)), key=lambda i: (_similarity(cycle[i][0], phases[-1][0]), -i))
            cycle = cycle[start:] + cycle[:start]
            repeats = int(np.ceil(after_seconds / sum(d for _, d in cycle)))
            phases += [list(ph) for _ in range(repeats) for ph in cycle]
        else:
            phases[-1][1] += after_seconds
        lines.append(f'    <tlLogic id="{tls}" programID="scorp_log" offset="{-dt:.2f}" type="static">')
        lines += [f'        <phase duration="{d:.2f}" state="{s}"/>' for s, d in phases]
        lines.append("    </tlLogic>")
    lines.append("</additional>")
    return "\n".join(lines) + "\n"
