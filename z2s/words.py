"""Corrective Memory entries and changes in plain words, for the operator's reply (the memory
service's, and a reader's read-back):
``grip gentle for the grape``, ``Stored: grip gentle for the grape (replaces: grip firm for the
grape)``, ``Undone: ...``."""

from __future__ import annotations

from schemas.memory import (
    Adjustment,
    ArmChoice,
    ChangeRecord,
    CriterionEdit,
    DepthOffset,
    Grip,
    MemoryEntry,
    Priority,
    RetryLimit,
    SegmentationPrompt,
    SettleTime,
    Skip,
    Speed,
    Trigger,
)

__all__ = ["describe", "describe_change", "describe_rule", "describe_undo"]

DEFAULT_RANK = 50  # a task with no priority rule (schemas.memory.Priority)


def _correction(c: Adjustment) -> str:
    match c:
        case CriterionEdit():
            parts = []
            if c.containment is not None:
                parts.append(
                    "an object counts as inside if any part of it is inside"
                    if c.containment == "partly"
                    else "an object counts as inside only if it is fully inside"
                )
            if c.reset_mode is not None:
                parts.append(f"the reset check wants {c.reset_mode.value.replace('_', ' ')}")
            parts += [f"the {o} goes in the {where}" for o, where in c.assignments.items()]
            if c.note:
                parts.append(f"the {c.phase} check also requires: {c.note}")
            return "; ".join(parts) or f"the {c.phase} check as planned"
        case SegmentationPrompt():
            return f"look for {c.prompt!r}"
        case DepthOffset():
            way = "deeper" if c.offset_m >= 0 else "higher"
            return f"grasp {abs(c.offset_m) * 100:.1f} cm {way}"
        case Grip():
            return f"grip {c.grip}"
        case ArmChoice():
            return f"use the {c.arm.value} arm"
        case Skip():
            return "skip"
        case Priority():
            if c.rank == DEFAULT_RANK:
                return "usual order"
            return f"{'last' if c.rank > DEFAULT_RANK else 'first'} (rank {c.rank})"
        case RetryLimit():
            return f"at most {c.limit} attempts per phase"
        case SettleTime():
            return f"wait {c.seconds:g} s before checking"
        case Speed():
            near = f" near the {c.near}" if c.near else ""
            return f"move at {c.scale * 100:.0f} % speed{near}"
    raise AssertionError(f"no words for {c!r}")


def _trigger(t: Trigger) -> str:
    out = []
    things = [f"the {o}" for o in t.objects] + [f"{a} objects" for a in t.attributes]
    if things:
        out.append("for " + (" and ".join(things) if len(things) < 3 else ", ".join(things)))
    if t.near:
        out.append(f"near the {t.near}")
    if t.arm is not None:
        out.append(f"with the {t.arm.value} arm")
    if t.phase:
        out.append(f"in the {t.phase} phase")
    if t.scene:
        out.append(f"in the {t.scene} scene")
    return " ".join(out)


def describe_rule(correction: Adjustment, trigger: Trigger) -> str:
    """A rule in words, stored or not yet: what it does, then when."""
    t = trigger
    if isinstance(correction, CriterionEdit) and t.phase == correction.phase:
        t = t.model_copy(update={"phase": None})  # a criterion of that phase says so
    return f"{_correction(correction)} {_trigger(t)}".strip()


def describe(e: MemoryEntry) -> str:
    """One rule in words: what it does, then when (``grip gentle for the grape``)."""
    return describe_rule(e.correction, e.trigger)


def describe_change(rec: ChangeRecord, replaces: dict[str, str]) -> str:
    """What one change did: each new rule with the rule it replaces (``replaces`` maps a new
    entry's id to the id it replaced), each refined, (de)activated, edited or deleted one."""
    parts: list[str] = []
    for ch in rec.entries:
        before, after = ch.before, ch.after
        if before is None and after is not None:
            old = [c.before for c in rec.entries if c.id == replaces.get(ch.id) and c.before]
            text = f"Stored: {describe(after)}"
            if old:
                text += " (replaces: " + "; ".join(describe(o) for o in old) + ")"
            parts.append(text)
        elif after is None and before is not None:
            parts.append(f"Deleted: {describe(before)}")
        elif before is not None and after is not None:
            if ch.id in replaces.values():
                continue  # told with the rule that replaces it
            if (before.correction, before.trigger) != (after.correction, after.trigger):
                parts.append(f"Changed: {describe(after)} (was: {describe(before)})")
            elif before.active != after.active:
                word = "Active again" if after.active else "Deactivated"
                parts.append(f"{word}: {describe(after)}")
    return "; ".join(parts) + "." if parts else "Nothing changed."


def describe_undo(rec: ChangeRecord) -> str:
    """What reverting ``rec`` did, entry by entry."""
    parts: list[str] = []
    for ch in sorted(rec.entries, key=lambda c: c.before is not None):  # the new rules first
        before, after = ch.before, ch.after
        if before is None and after is not None:
            parts.append(f"{describe(after)} is no longer stored")
        elif after is None and before is not None:
            parts.append(f"{describe(before)} is back")
        elif before is not None and after is not None:
            if (before.correction, before.trigger) != (after.correction, after.trigger):
                parts.append(f"{describe(before)} again (not {describe(after)})")
            elif before.active and not after.active:
                parts.append(f"{describe(before)} applies again")
            elif after.active and not before.active:
                parts.append(f"{describe(before)} is inactive again")
    said = f' ("{rec.source_utterance}")' if rec.source_utterance else ""
    return f"Undone{said}: " + "; ".join(parts) + "." if parts else "Undone: nothing to revert."
