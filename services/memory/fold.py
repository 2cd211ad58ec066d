"""Folding a new rule into Corrective Memory, for every writer (the embedded parser, an LLM,
the page): the memory service decides, inside the write that stores the rule.

A new entry is compared with the active entries of the same group and trigger that set the
same *slot* (the same kind of correction and, for a criterion edit, the same fields; for a
speed, the same container):

- none: the entry is added;
- one that says the opposite (firm vs. gentle grip, deeper vs. higher, another arm, rank or
  containment): the new entry is added and the old one deactivated (kept, with its utterance,
  for the audit trail), so the two are never active together;
- one that only refines it ("go 1 cm deeper" after "8 mm deeper"): the old entry's correction
  is edited in place and nothing is added.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from schemas.memory import (
    Adjustment,
    ArmChoice,
    CriterionEdit,
    DepthOffset,
    Grip,
    MemoryEntry,
    NewEntry,
    Priority,
    Speed,
)

__all__ = ["Folded", "contradicts", "fold", "slot"]


def slot(adj: Adjustment) -> tuple[str, ...]:
    """What a correction sets: its kind and, for a criterion edit, which fields."""
    if isinstance(adj, CriterionEdit):
        fields = ("containment", "reset_mode", "assignments", "note")
        # notes are requirements of their own: two different ones are two rules
        return (adj.kind, adj.phase, *[f for f in fields if getattr(adj, f)], adj.note or "")
    if isinstance(adj, Speed):  # one speed per container
        return (adj.kind, adj.near or "")
    return (adj.kind,)


def contradicts(old: Adjustment, new: Adjustment) -> bool:
    """Two corrections of the same slot that say opposite things (not a refinement)."""
    match old, new:
        case CriterionEdit(), CriterionEdit():
            return (old.containment, old.reset_mode) != (new.containment, new.reset_mode)
        case Grip(), Grip():
            return old.grip != new.grip
        case DepthOffset(), DepthOffset():
            return (old.offset_m > 0) != (new.offset_m > 0)
        case Priority(), Priority():
            return old.rank != new.rank
        case ArmChoice(), ArmChoice():
            return old.arm != new.arm
    return False


@dataclass
class Folded:
    """The entries after folding, and what the fold did (entry ids)."""

    entries: list[MemoryEntry]
    added: list[str] = field(default_factory=list)
    replaced: dict[str, str] = field(default_factory=dict)  # new entry id -> the id it replaced
    refined: list[str] = field(default_factory=list)


def fold(entries: list[MemoryEntry], new: NewEntry, made: MemoryEntry) -> Folded:
    """Fold ``new`` (stored as ``made``, its id and bookkeeping filled in) into ``entries``."""
    out = list(entries)
    same = next(
        (
            i
            for i, m in enumerate(out)
            if m.active
            and m.group == new.group
            and m.trigger == new.trigger
            and slot(m.correction) == slot(new.correction)
        ),
        None,
    )
    if same is None:
        return Folded([*out, made], added=[made.id])
    old = out[same]
    if contradicts(old.correction, new.correction):
        out[same] = old.model_copy(update={"active": False})
        return Folded([*out, made], added=[made.id], replaced={made.id: old.id})
    out[same] = old.model_copy(update={"correction": new.correction})
    return Folded(out, refined=[old.id])
