"""Readings folded together: one sorting rule of several clauses, and what a reading would do
(to compare two). Folding a new rule into memory (refine in place, replace the contradicted
one) is the memory service's, for every writer (``services/memory/fold.py``)."""

from __future__ import annotations

from schemas.memory import (
    Correction,
    CriterionEdit,
    NewEntry,
)

__all__ = ["effect", "one_sorting"]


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
