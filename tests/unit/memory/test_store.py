"""Corrective Memory folds a new rule in itself, for every writer, and every change it applies
can be undone, after a restart too."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import pytest

from schemas.memory import (
    DepthOffset,
    EntryEdit,
    Grip,
    NewEntry,
    Priority,
    Trigger,
)
from services.memory.store import CorrectiveMemory, UndoConflict

pytestmark = pytest.mark.unit

GRAPE = Trigger(objects=["grape"])


def grip(how: Literal["firm", "gentle"]) -> NewEntry:
    return NewEntry(group="grasp_policies", trigger=GRAPE, correction=Grip(grip=how))


def active(mem: CorrectiveMemory) -> list[tuple[str, object]]:
    return [(e.source_utterance, e.correction) for e in mem.entries if e.active]


def test_a_contradicting_rule_replaces_the_old_one_in_the_same_write(tmp_path: Path) -> None:
    mem = CorrectiveMemory(tmp_path / "m.md")
    first = mem.change([grip("firm")], "hold the grape firmly", [], [])
    # an LLM's reading: just the new entry, no edit of the old one
    second = mem.change([grip("gentle")], "be gentle with the grape", [], [])
    assert active(mem) == [("be gentle with the grape", Grip(grip="gentle"))]
    old = first.entries[0].id
    assert second.replaced == [old]
    assert second.text == "Stored: grip gentle for the grape (replaces: grip firm for the grape)."
    assert [e.active for e in mem.entries if e.id == old] == [False]  # kept for the audit


def test_the_embedded_parsers_own_deactivation_is_a_harmless_no_op(tmp_path: Path) -> None:
    mem = CorrectiveMemory(tmp_path / "m.md")
    old = mem.change([grip("firm")], "hold the grape firmly", [], []).entries[0].id
    rec = mem.change(
        [grip("gentle")], "be gentle with the grape", [EntryEdit(id=old, active=False)], []
    )
    assert rec.replaced == [old]
    assert rec.text == "Stored: grip gentle for the grape (replaces: grip firm for the grape)."
    assert active(mem) == [("be gentle with the grape", Grip(grip="gentle"))]


def test_a_refining_rule_edits_the_old_one_in_place(tmp_path: Path) -> None:
    mem = CorrectiveMemory(tmp_path / "m.md")
    chili = Trigger(objects=["chili"])
    deeper = NewEntry(group="grasp_policies", trigger=chili, correction=DepthOffset(offset_m=0.008))
    mem.change([deeper], "8 mm deeper on the chili", [], [])
    more = deeper.model_copy(update={"correction": DepthOffset(offset_m=0.01)})
    rec = mem.change([more], "1 cm deeper on the chili", [], [])
    assert active(mem) == [("8 mm deeper on the chili", DepthOffset(offset_m=0.01))]
    assert rec.text == (
        "Changed: grasp 1.0 cm deeper for the chili (was: grasp 0.8 cm deeper for the chili)."
    )
    again = mem.change([more], "1 cm deeper on the chili", [], [])
    assert again.text == "Already stored: grasp 1.0 cm deeper for the chili."
    assert len(mem.entries) == 1


def test_rules_for_other_objects_or_slots_stand_side_by_side(tmp_path: Path) -> None:
    mem = CorrectiveMemory(tmp_path / "m.md")
    mem.change([grip("firm")], "firm on the grape", [], [])
    banana = NewEntry(
        group="grasp_policies", trigger=Trigger(objects=["banana"]), correction=Grip(grip="gentle")
    )
    last = NewEntry(group="object_priorities", trigger=GRAPE, correction=Priority(rank=99))
    rec = mem.change([banana, last], "gentle on the banana, grape last", [], [])
    assert rec.replaced == []
    assert len(active(mem)) == 3


def test_undo_reverts_exactly_the_latest_change_and_survives_a_restart(tmp_path: Path) -> None:
    mem = CorrectiveMemory(tmp_path / "m.md")
    mem.change([grip("firm")], "hold the grape firmly", [], [])
    before = mem.entries
    mem.change([grip("gentle")], "be gentle with the grape", [], [])
    restarted = CorrectiveMemory(tmp_path / "m.md")  # a memory service started again
    undone = restarted.undo()
    assert restarted.entries == before  # the gentle rule gone, the firm one active again
    assert undone.text == (
        'Undone ("be gentle with the grape"): grip gentle for the grape is no longer stored; '
        "grip firm for the grape applies again."
    )
    assert undone.undone_at is not None
    restarted.undo()  # and the one before it
    assert restarted.entries == []
    with pytest.raises(KeyError, match="nothing to undo"):
        restarted.undo()


def test_undo_puts_back_a_deleted_or_refined_entry(tmp_path: Path) -> None:
    mem = CorrectiveMemory(tmp_path / "m.md")
    e = mem.change([grip("firm")], "firm on the grape", [], []).entries[0].after
    assert e is not None
    mem.change([], "", [], [e.id])
    mem.undo()
    assert mem.entries == [e]
    mem.change([], "", [EntryEdit(id=e.id, correction=Grip(grip="gentle"))], [])
    mem.undo()
    assert mem.entries == [e]


def test_an_undo_overtaken_by_a_later_change_is_refused(tmp_path: Path) -> None:
    mem = CorrectiveMemory(tmp_path / "m.md")
    first = mem.change([grip("firm")], "firm on the grape", [], [])
    mem.change([grip("gentle")], "gentle on the grape", [], [])  # deactivates the firm one
    with pytest.raises(UndoConflict, match="undo the later change first"):
        mem.undo(first.id)
    mem.undo()
    with pytest.raises(UndoConflict, match="undone already"):
        mem.undo(mem.changes()[-1].id)
    with pytest.raises(KeyError, match="no memory change"):
        mem.undo("c-0")
