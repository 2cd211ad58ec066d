"""Readings folded together and into memory: one sorting rule of several clauses, what a
reading would do (to compare two), and a new entry that refines or contradicts an active one
(:func:`as_edits`)."""

from __future__ import annotations

from schemas.memory import (
    ArmChoice,
    Correction,
    CriterionEdit,
    DepthOffset,
    EntryEdit,
    Grip,
    MemoryEntry,
    NewEntry,
    Priority,
    Speed,
)

__all__ = [
    "as_edits",
    "contradicts",
    "effect",
    "one_sorting",
]


def one_sorting(entries: list[NewEntry]) -> list[NewEntry]:
    """ "the gourd with the vegetables, the banana with the fruit": one sorting rule."""
    sorts = [
        e for e in entries if isinstance(e.correction, CriterionEdit) and e.correction.assignments
    ]
    if len(sorts) < 2:
        return entries
    merged: dict[str, str] = {}
    for e in sorts:
        assert isinstance(e.correction, CriterionEdit)
        merged |= e.correction.assignments
    head = sorts[0]
    one = head.model_copy(
        update={"correction": head.correction.model_copy(update={"assignments": merged})}
    )
    return [one if e is head else e for e in entries if e is head or all(e is not x for x in sorts)]


def effect(c: Correction) -> tuple[object, ...]:
    """What a reading would do, for comparing two readings."""
    return (
        c.kind,
        tuple(e.model_dump_json(include={"trigger", "correction"}) for e in c.entries),
        tuple(a.model_dump_json() for a in c.one_shot),
    )


def _slot(adj: object) -> tuple[str, ...]:
    """What a correction sets: its kind and, for a criterion edit, which field."""
    kind = str(getattr(adj, "kind", ""))
    if isinstance(adj, CriterionEdit):
        fields = ("containment", "reset_mode", "assignments", "note")
        # notes are requirements of their own: two different ones are two rules
        return (kind, adj.phase, *[f for f in fields if getattr(adj, f)], adj.note or "")
    if isinstance(adj, Speed):  # one speed per container
        return (kind, adj.near or "")
    return (kind,)


def contradicts(old: object, new: object) -> bool:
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


def as_edits(c: Correction, memory: list[MemoryEntry]) -> Correction:
    """Fold a new entry into memory: one that refines an active entry of the same group,
    trigger and slot edits it in place ("go 1 cm deeper" after "8 mm deeper"); one that
    contradicts it replaces it: the old entry is deactivated (kept, with its utterance, for the
    audit trail) and the new one stored, so the two are never active together."""
    keep, edits, replaced = [], list(c.edits), []
    for new in c.entries:
        same = next(
            (
                m
                for m in memory
                if m.active
                and m.group == new.group
                and m.trigger == new.trigger
                and _slot(m.correction) == _slot(new.correction)
            ),
            None,
        )
        if same is None:
            keep.append(new)
        elif contradicts(same.correction, new.correction):
            edits.append(EntryEdit(id=same.id, active=False))
            keep.append(new)
            replaced.append(same.source_utterance)
        else:
            edits.append(EntryEdit(id=same.id, correction=new.correction))
    message = c.message
    if replaced:
        old = "; ".join(f'"{u}"' for u in replaced)
        message += f" It replaces the earlier rule {old}, now inactive."
    return c.model_copy(update={"entries": keep, "edits": edits, "message": message})
