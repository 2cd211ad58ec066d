"""The acts the learned reader predicts: one name per kind of correction and its direction.

An act is what one clause of an operator sentence asks for ("grip_gentle", "reset_any_outside",
"take_back"), without its slots. The reader's sentence head says which acts a sentence makes,
its token head says which object each mention is the target of; numbers, names and containers
are filled in by the extractors. This table is the one place that maps an act to the memory
group and the adjustment it becomes, and a stored adjustment back to its act.
"""

from __future__ import annotations

from dataclasses import dataclass

from schemas.criteria import Containment, ResetMode
from schemas.memory import (
    Adjustment,
    ArmChoice,
    CriterionEdit,
    DepthOffset,
    Grip,
    Priority,
    RetryLimit,
    SegmentationPrompt,
    SettleTime,
    Skip,
    Speed,
)

__all__ = [
    "ACTS",
    "EXCLUSIVE",
    "NO_ACT",
    "Act",
    "act_of",
    "act_of_entry",
]


@dataclass(frozen=True, slots=True)
class Act:
    name: str
    kind: str  # the adjustment's kind (``Grip.kind``, ``"nudge"``, ...)
    group: str  # the Corrective Memory group a persistent rule of it goes to
    takes_objects: bool  # a rule about objects: it needs a target (named, or from the ALERT)
    cell_wide: bool = False  # may hold for every object (containment, resets, waits)


_ROWS = (
    Act("crit_partly", "criterion", "verification_prompts", False, True),
    Act("crit_fully", "criterion", "verification_prompts", False, True),
    Act("reset_exact_positions", "criterion", "verification_prompts", False, True),
    Act("reset_all_outside", "criterion", "verification_prompts", False, True),
    Act("reset_any_outside", "criterion", "verification_prompts", False, True),
    Act("sorting", "criterion", "verification_prompts", True),
    Act("note", "criterion", "verification_prompts", False, True),
    Act("reset_note", "criterion", "verification_prompts", False, True),
    Act("depth_deeper", "depth_offset", "grasp_policies", True),
    Act("depth_higher", "depth_offset", "grasp_policies", True),
    Act("grip_firm", "grip", "grasp_policies", True, True),
    Act("grip_gentle", "grip", "grasp_policies", True, True),
    Act("arm_left", "arm", "arm_selection", True),
    Act("arm_right", "arm", "arm_selection", True),
    Act("arm_other", "arm", "arm_selection", True),
    Act("skip", "skip", "object_priorities", True),
    Act("prio_first", "priority", "object_priorities", True),
    Act("prio_last", "priority", "object_priorities", True),
    Act("retry_limit", "retry_limit", "retry_limits", False, True),
    Act("settle_time", "settle_time", "verification_timing", False, True),
    Act("speed_slower", "speed", "motion", False, True),
    Act("speed_normal", "speed", "motion", False, True),
    Act("seg_prompt", "segmentation_prompt", "segmentation_prompts", True),
    Act("nudge_left", "nudge", "", True),
    Act("nudge_right", "nudge", "", True),
    Act("nudge_away", "nudge", "", True),
    Act("nudge_toward", "nudge", "", True),
    Act("physical_reset", "physical_reset", "", False, True),
    Act("take_back", "take_back", "", False, True),
)
ACTS: dict[str, Act] = {a.name: a for a in _ROWS}
NO_ACT = "O"  # a mention that is the target of no act ("not the pepper", a reason's object)
# acts that say opposite things of one setting: one sentence makes one of them per object
EXCLUSIVE = (
    frozenset({"crit_partly", "crit_fully"}),
    frozenset({"note", "reset_note"}),
    frozenset({"reset_exact_positions", "reset_all_outside", "reset_any_outside"}),
    frozenset({"depth_deeper", "depth_higher"}),
    frozenset({"grip_firm", "grip_gentle"}),
    frozenset({"arm_left", "arm_right", "arm_other"}),
    frozenset({"speed_slower", "speed_normal"}),
    frozenset({"prio_first", "prio_last"}),
    frozenset({"nudge_left", "nudge_right"}),
    frozenset({"nudge_away", "nudge_toward"}),
)
_NUDGES = {("dy", 1): "nudge_left", ("dy", -1): "nudge_right"}
_NUDGES |= {("dx", 1): "nudge_away", ("dx", -1): "nudge_toward"}


def act_of_entry(entry: dict[str, object]) -> str:
    """The act of an expected entry as the corpus writes it (``{kind: grip, grip: gentle}``);
    ``arm_other`` is decided by the caller, who knows the sentence and the ALERT."""
    kind = entry["kind"]
    if kind == "criterion":
        if entry.get("assignments"):
            return "sorting"
        if entry.get("note"):
            return "reset_note" if entry.get("phase") == "reset" else "note"
        if entry.get("reset_mode"):
            return f"reset_{entry['reset_mode']}"
        return f"crit_{entry.get('containment', 'partly')}"
    if kind == "depth_offset":
        return "depth_deeper" if int(str(entry.get("sign", 1))) > 0 else "depth_higher"
    if kind == "speed":
        return "speed_slower" if entry.get("slower", True) else "speed_normal"
    if kind == "nudge":
        for axis in ("dx", "dy"):
            if entry.get(axis):
                return _NUDGES[(axis, int(str(entry[axis])))]
        return "nudge_left"
    simple = {
        "grip": lambda: f"grip_{entry['grip']}",
        "arm": lambda: f"arm_{entry['arm']}",
        "priority": lambda: f"prio_{entry['order']}",
        "segmentation_prompt": lambda: "seg_prompt",
    }
    return simple[str(kind)]() if kind in simple else str(kind)


def act_of(adj: Adjustment) -> str:
    """The act a stored adjustment is (what "take back the ..." must match)."""
    match adj:
        case CriterionEdit(assignments=a) if a:
            return "sorting"
        case CriterionEdit(note=n, phase=p) if n:
            return "reset_note" if p == "reset" else "note"
        case CriterionEdit(reset_mode=m) if m is not None:
            return f"reset_{ResetMode(m).value}"
        case CriterionEdit(containment=c):
            return f"crit_{Containment(c or Containment.partly).value}"
        case DepthOffset(offset_m=o):
            return "depth_deeper" if o > 0 else "depth_higher"
        case Grip(grip=g):
            return f"grip_{g}"
        case ArmChoice(arm=a):
            return f"arm_{a.value}"
        case Priority(rank=r):
            return "prio_first" if r < 50 else "prio_last"
        case Speed(scale=s):
            return "speed_slower" if s < 1.0 else "speed_normal"
        case SegmentationPrompt():
            return "seg_prompt"
        case Skip():
            return "skip"
        case RetryLimit():
            return "retry_limit"
        case SettleTime():
            return "settle_time"
    raise ValueError(f"no act for {adj!r}")
