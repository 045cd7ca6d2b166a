"""Writing a NetPlan as SUMO plain XML (nodes, edges, connections) for netconvert."""

from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from converters.sumo_net.segments import cumulative
from converters.sumo_net.topology import NetPlan


def shape_attr(points: np.ndarray) -> str:
    """(P, 3) → SUMO shape string "x,y,z x,y,z ..." at millimetre precision."""
    return " ".join(f"{x:.3f},{y:.3f},{z:.3f}" for x, y, z in points)


def centre_line(lanes: list[np.ndarray], samples: int | None = None) -> np.ndarray:
    """Mean of (P_i, 3) polylines resampled at equal arc-length fractions → (N, 3): a multi-lane edge's shape."""
    if len(lanes) == 1:
        return lanes[0]
    n = samples or max(len(p) for p in lanes)
    t = np.linspace(0.0, 1.0, n)
    resampled = []
    for p in lanes:
        cum = cumulative(p)
        frac = cum / cum[-1]
        resampled.append(np.stack([np.interp(t, frac, p[:, d]) for d in range(3)], axis=1))
    return np.mean(resampled, axis=0)


def write_plain_xml(plan: NetPlan, folder: Path, prefix: str) -> dict[str, Path]:
    """Write <prefix>.nod.xml, .edg.xml, .con.xml into folder; returns {"nodes"|"edges"|"connections": path}."""
    paths = {kind: folder / f"{prefix}.{ext}.xml" for kind, ext in
             (("nodes", "nod"), ("edges", "edg"), ("connections", "con"))}
    paths["nodes"].write_text(_nodes_xml(plan))
    paths["edges"].write_text(_edges_xml(plan))
    paths["connections"].write_text(_connections_xml(plan))
    return paths


def _nodes_xml(plan: NetPlan) -> str:
    rows = []
    for n in plan.nodes:
        shape = f' shape="{shape_attr(n.shape)}"' if n.shape is not None else ""
        rows.append(f'    <node id={quoteattr(n.id)} x="{n.xyz[0]:.3f}" y="{n.xyz[1]:.3f}" z="{n.xyz[2]:.3f}" '
                    f'type="{n.type}"{shape}/>')
    return "<nodes>\n" + "\n".join(rows) + "\n</nodes>\n"


def _edges_xml(plan: NetPlan) -> str:
    rows = []
    for e in plan.edges:
        g = e.group
        shapes = [p.polyline for p in g.pieces]
        rows.append(f'    <edge id={quoteattr(g.id)} from={quoteattr(e.from_node)} to={quoteattr(e.to_node)} '
                    f'priority="{e.priority}" numLanes="{len(g.pieces)}" speed="{max(g.speeds):.3f}" '
                    f'spreadType="center" shape="{shape_attr(centre_line(shapes))}">')
        for i, (shape, width, speed, bike) in enumerate(zip(shapes, g.widths, g.speeds, g.bike, strict=True)):
            allow = ' allow="bicycle"' if bike else ""
            custom = f' shape="{shape_attr(shape)}"' if len(shapes) > 1 else ""
            rows.append(f'        <lane index="{i}" speed="{speed:.3f}" width="{width:.3f}"{allow}{custom}/>')
        rows.append("    </edge>")
    return "<edges>\n" + "\n".join(rows) + "\n</edges>\n"


def _connections_xml(plan: NetPlan) -> str:
    rows = []
    for c in plan.connections:
        shape = f' shape="{shape_attr(c.shape)}"' if c.shape is not None else ""
        rows.append(f'    <connection from={quoteattr(c.from_edge)} to={quoteattr(c.to_edge)} '
                    f'fromLane="{c.from_lane}" toLane="{c.to_lane}"{shape}/>')
    return "<connections>\n" + "\n".join(rows) + "\n</connections>\n"
