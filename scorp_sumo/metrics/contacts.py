"""Who a controlled agent's first counted collision is with, and how: the anatomy behind CR.

CR counts a controlled agent once, whoever it touched. To know what a planner must learn, tell apart
contacts with another controlled agent (a joint plan at odds with itself) from contacts with background
traffic, rear-ends from head-on and crossing contacts, and the agent at fault (`at_fault`, nuPlan's rule)
from the one that was hit.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from scorp_sumo.metrics.geometry import at_fault, cross_overlap, pairwise_overlap
from scorp_sumo.metrics.motion import wrap_angle


@dataclass(frozen=True)
class Contact:
    """One controlled agent's first counted collision."""

    agent: int  # row of the controlled agent
    step: int  # episode step of the contact
    with_controlled: bool  # the partner is another controlled agent (else background)
    partner: int  # its row among the controlled agents, or among the background ones
    where: str  # the partner's centre in the agent's frame: "front" (within ±45°), "rear" (beyond ±135°), "side"
    heading: str  # the partner's heading relative to the agent's: "same" (<30°), "opposite" (>150°), "crossing"
    speed: float  # the agent's speed (m/s) at the contact
    at_fault: bool  # the agent is moving and the partner is not behind it (`scorp_sumo.metrics.geometry.at_fault`)

    @property
    def kind(self) -> str:
        return f"{'CAV' if self.with_controlled else 'background'} {self.where} {self.heading}"


def first_contacts(ctrl_boxes: np.ndarray, ctrl_speed: np.ndarray, ctrl_valid: np.ndarray, bg_boxes: np.ndarray,
                   bg_valid: np.ndarray, first_collision: np.ndarray) -> list[Contact]:
    """The first counted collision of every controlled agent that has one.

    ctrl_boxes (A, S, 5), ctrl_speed (A, S), ctrl_valid (A, S), bg_boxes (B, S, 5), bg_valid (B, S) as
    `episode_metrics` takes them; first_collision (A,) its `EpisodeMetrics.first_collision` (-1: none).
    Where several agents overlap the agent at that step, the partner is one whose contact begins there (a
    pre-existing overlap forgiven by CR is not the news), the first by row.
    """
    overlap = np.concatenate([pairwise_overlap(ctrl_boxes, ctrl_valid),
                              cross_overlap(ctrl_boxes, ctrl_valid, bg_boxes, bg_valid)], axis=1)  # (A, A + B, S)
    boxes = np.concatenate([ctrl_boxes, bg_boxes])  # (A + B, S, 5)
    n, out = ctrl_boxes.shape[0], []
    for a in np.nonzero(first_collision >= 0)[0]:
        t = int(first_collision[a])
        partners = np.nonzero(overlap[a, :, t])[0]
        new = partners[~overlap[a, partners, t - 1]] if t > 0 else partners
        j = int((new if new.size else partners)[0])
        me, other = ctrl_boxes[a, t], boxes[j, t]
        bearing = abs(wrap_angle(np.arctan2(other[1] - me[1], other[0] - me[0]) - me[2]))
        turn = abs(wrap_angle(other[2] - me[2]))
        out.append(Contact(
            agent=int(a), step=t, with_controlled=j < n, partner=j if j < n else j - n,
            where="front" if bearing < np.pi / 4 else "rear" if bearing > 3 * np.pi / 4 else "side",
            heading="same" if turn < np.pi / 6 else "opposite" if turn > 5 * np.pi / 6 else "crossing",
            speed=float(ctrl_speed[a, t]), at_fault=bool(at_fault(me, ctrl_speed[a, t], other))))
    return out


def contact_table(contacts: Iterable[Contact], agents: int) -> str:
    """A text table of contacts by kind: count, share of the contacts and of the ``agents`` counted (so the
    shares of CR add up to CR), mean step and speed, and how many the agent was at fault for."""
    rows = list(contacts)
    lines = [f"{len(rows)} first contacts of {agents} controlled agents (CR {100 * len(rows) / max(agents, 1):.2f} %),"
             f" {sum(c.at_fault for c in rows)} at fault, {sum(c.with_controlled for c in rows)} with another CAV",
             f"{'kind':28s} {'n':>4s} {'% of contacts':>13s} {'% of agents':>11s} {'step':>6s} {'m/s':>6s} "
             f"{'at fault':>8s}"]
    for kind, count in Counter(c.kind for c in rows).most_common():
        group = [c for c in rows if c.kind == kind]
        lines.append(f"{kind:28s} {count:4d} {100 * count / len(rows):13.1f} {100 * count / agents:11.2f} "
                     f"{np.mean([c.step for c in group]):6.1f} {np.mean([c.speed for c in group]):6.2f} "
                     f"{sum(c.at_fault for c in group):8d}")
    return "\n".join(lines)
