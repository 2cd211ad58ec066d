"""The learned correction reader on the behaviours an operator notices: a negation stays in its
clause, a rule taken back is the one meant (or the reader asks), a reset ALERT's answer edits the
reset check, an allowance for one object is that object's, and looking too early is a wait, not
a slower arm. The reader under test is the shipped one: the versioned weights on the real
encoder."""

from __future__ import annotations

from typing import Any

import pytest

from bench.parser_eval import memory_entries
from schemas.criteria import Containment, ResetMode
from schemas.memory import (
    Correction,
    CorrectionContext,
    CorrectionKind,
    CriterionEdit,
    DepthOffsetOnce,
    ParseRequest,
    SegmentationPrompt,
    SettleTime,
    Skip,
    Speed,
)
from services.correction.reader import LearnedReader
from z2s.taxonomy import CATEGORIES


@pytest.fixture(scope="module")
def reader() -> LearnedReader:
    return LearnedReader()


def read(
    r: LearnedReader, text: str, memory: list[dict[str, Any]] | None = None, **ctx: Any
) -> Correction:
    context = CorrectionContext(objects=list(CATEGORIES), containers=["basket"], **ctx)
    return r.parse(
        ParseRequest(utterance=text, context=context, memory=memory_entries(memory or []))
    )


def test_a_negated_clause_is_no_request(reader: LearnedReader) -> None:
    c = read(reader, "not the pepper, skip the gourd instead")
    assert c.kind is CorrectionKind.persistent
    assert [(type(e.correction), e.trigger.objects) for e in c.entries] == [(Skip, ["gourd"])]


MEMORY: list[dict[str, Any]] = [
    {"id": "m1", "kind": "speed", "slower": True},
    {"id": "m2", "kind": "skip", "objects": ["grape"]},
    {"id": "m3", "kind": "arm", "arm": "left", "objects": ["plate"]},
    {"id": "m4", "kind": "grip", "grip": "gentle", "objects": ["banana"]},
]


@pytest.mark.parametrize(
    ("text", "gone"),
    [
        ("never mind the slow-down", "m1"),
        ("the grapes are back in play", "m2"),
        ("drop the arm rule for the plate", "m3"),
    ],
)
def test_taking_a_rule_back_deactivates_the_one_meant(
    reader: LearnedReader, text: str, gone: str
) -> None:
    c = read(reader, text, MEMORY)
    assert c.kind is CorrectionKind.persistent
    assert not c.entries, "taking back stores no new rule"
    assert [(e.id, e.active) for e in c.edits] == [(gone, False)]
    assert "Taken back" in c.message


def test_taking_back_with_two_rules_that_match_asks_which(reader: LearnedReader) -> None:
    two: list[dict[str, Any]] = [
        {"id": "m1", "kind": "grip", "grip": "gentle", "objects": ["banana"]},
        {"id": "m2", "kind": "grip", "grip": "firm", "objects": ["plate"]},
    ]
    c = read(reader, "forget the grip rule", two)
    assert c.kind is not CorrectionKind.persistent
    assert not c.edits
    assert "which" in c.message.lower()


def test_an_answer_to_a_reset_alert_edits_the_reset_check(reader: LearnedReader) -> None:
    c = read(
        reader,
        "anywhere on the table is fine",
        phase="reset",
        reasons=["the avocado is not at its starting position"],
    )
    assert c.kind is CorrectionKind.persistent
    (e,) = c.entries
    assert isinstance(e.correction, CriterionEdit)
    assert (e.correction.phase, e.correction.reset_mode) == ("reset", ResetMode.all_outside)


def test_a_single_object_outside_is_any_outside(reader: LearnedReader) -> None:
    c = read(
        reader,
        "it's enough if just one of them is out of the basket",
        phase="reset",
        reasons=["the banana is still in the basket"],
    )
    (e,) = c.entries
    assert isinstance(e.correction, CriterionEdit)
    assert e.correction.reset_mode is ResetMode.any_outside


def test_an_allowance_for_one_object_is_that_objects(reader: LearnedReader) -> None:
    c = read(reader, "the pepper hanging over the edge is ok")
    (e,) = c.entries
    assert isinstance(e.correction, CriterionEdit)
    assert e.correction.containment is Containment.partly
    assert e.trigger.objects == ["pepper"], "the other objects must still be fully inside"


def test_looking_too_early_is_a_wait_not_a_slower_arm(reader: LearnedReader) -> None:
    c = read(reader, "you look too early")
    kinds = [type(e.correction) for e in c.entries]
    assert Speed not in kinds
    assert c.kind is not CorrectionKind.persistent or kinds == [SettleTime]


async def test_the_correction_service_serves_the_learned_reader_when_chosen() -> None:
    from schemas import endpoints as ep
    from services.bus.memory import MemoryNetwork
    from services.correction.config import CorrectionSettings
    from services.correction.service import CorrectionService

    net = MemoryNetwork("learned")
    async with net.bus("correction") as bus, net.bus("orchestrator") as client:
        service = CorrectionService(bus, CorrectionSettings(backend="learned"))
        await service.setup()
        assert isinstance(service.embedded, LearnedReader)
        req = ParseRequest(
            utterance="not the pepper, skip the gourd instead",
            context=CorrectionContext(objects=list(CATEGORIES), containers=["basket"]),
        )
        c = await client.call(ep.PARSE, req)
        assert [e.trigger.objects for e in c.entries] == [["gourd"]]


def test_one_message_can_take_back_two_rules(reader: LearnedReader) -> None:
    c = read(reader, "forget the slowdown and stop skipping the grapes", MEMORY)
    assert c.kind is CorrectionKind.persistent, c.message
    assert not c.entries
    assert sorted((e.id, e.active) for e in c.edits) == [("m1", False), ("m2", False)]


def test_two_objects_described_in_one_message_get_a_prompt_each(reader: LearnedReader) -> None:
    c = read(
        reader,
        "the star fruit is the yellow star and the chili is the small red one",
        phase="collect",
        reasons=["the carambola was not found", "the chili was not found"],
    )
    assert c.kind is CorrectionKind.persistent, c.message
    prompts = {
        e.trigger.objects[0]: e.correction.prompt
        for e in c.entries
        if isinstance(e.correction, SegmentationPrompt)
    }
    assert set(prompts) == {"carambola", "chili"}
    assert "yellow" in prompts["carambola"]
    assert "red" not in prompts["carambola"]
    assert "red" in prompts["chili"]
    assert "yellow" not in prompts["chili"]


def test_a_fix_for_this_round_is_for_the_object_the_alert_is_about(
    reader: LearnedReader,
) -> None:
    c = read(
        reader,
        "just this once grab it a centimetre deeper",
        phase="collect",
        reasons=["the pepper grasp failed 3 times"],
    )
    assert c.kind is CorrectionKind.one_shot, c.message
    (fix,) = c.one_shot
    assert isinstance(fix, DepthOffsetOnce)
    assert fix.offset_m == pytest.approx(0.01)
    assert fix.objects == ["pepper"]


def test_slowing_down_everywhere_is_not_a_rule_for_one_container(reader: LearnedReader) -> None:
    c = read(reader, "slow down everywhere, not just near the basket")
    assert c.kind is CorrectionKind.persistent, c.message
    (e,) = c.entries
    assert isinstance(e.correction, Speed)
    assert e.correction.near is None
