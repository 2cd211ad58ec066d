"""A second opinion on a reading's direction: the rule parser's polarity words.

The learned reader decides; where the hand-written polarity readers (``polarity``, and the
arm a sentence names with its negation, ``slots.said_arm``) say the opposite of an act it
made, the two disagree and the reading is read back instead of stored. They never make an
act, only stop one: a disagreement costs the operator a "yes", a wrong rule costs a run."""

from __future__ import annotations

from collections.abc import Callable

from services.correction.polarity import (
    containment_polarity,
    depth_polarity,
    grip_polarity,
    reset_polarity,
    speed_polarity,
)
from services.correction.slots import said_arm

__all__ = ["contradicted"]

# act -> (the polarity reader, the words it says for that act)
_SAYS: dict[str, tuple[Callable[[str], str | None], str]] = {
    "crit_partly": (containment_polarity, "relax"),
    "crit_fully": (containment_polarity, "tighten"),
    "grip_firm": (grip_polarity, "firm"),
    "grip_gentle": (grip_polarity, "gentle"),
    "depth_deeper": (depth_polarity, "deeper"),
    "depth_higher": (depth_polarity, "higher"),
    "reset_exact_positions": (reset_polarity, "exact"),
    "reset_all_outside": (reset_polarity, "loose"),
    "speed_slower": (speed_polarity, "slower"),
    "speed_normal": (speed_polarity, "normal"),
    "arm_left": (lambda t: a.value if (a := said_arm(t)) else None, "left"),
    "arm_right": (lambda t: a.value if (a := said_arm(t)) else None, "right"),
}


def contradicted(acts: list[str], text: str) -> list[str]:
    """The acts whose direction the polarity words of ``text`` contradict. A sentence making two
    acts of one setting (a gentler grip for one object, a firmer for another) is not checked:
    its words point both ways by design."""
    low = text.lower()
    out: list[str] = []
    for act in acts:
        if act not in _SAYS:
            continue
        rivals = [a for a in acts if a != act and a in _SAYS and _SAYS[a][0] is _SAYS[act][0]]
        read, says = _SAYS[act]
        said = read(low)
        if not rivals and said is not None and said != says:
            out.append(act)
    return out
