"""The parser's large evaluation set is well formed and its scorer tells a right reading from
a wrong one (an inversion, a wrong number, a rule stored for chatter)."""

from __future__ import annotations

from typing import Any

import pytest

from bench.parser_eval import EVAL_PATH, load_meanings, score_sentence
from schemas.criteria import Containment
from schemas.memory import (
    Correction,
    CorrectionKind,
    CriterionEdit,
    DepthOffset,
    Grip,
    NewEntry,
    ParseRequest,
    Trigger,
)

pytestmark = pytest.mark.unit

KINDS = {
    "criterion",
    "speed",
    "depth_offset",
    "grip",
    "arm",
    "skip",
    "priority",
    "retry_limit",
    "settle_time",
    "segmentation_prompt",
    "nudge",
    "physical_reset",
}


def test_the_evaluation_covers_every_intent_with_held_out_meanings() -> None:
    meanings = load_meanings()
    ids = [m["id"] for m in meanings]
    assert len(ids) == len(set(ids))  # a meaning is in exactly one split
    sentences = [s for m in meanings for s in m["phrasings"]]
    assert len(sentences) >= 300
    assert all(isinstance(s, str) and s.strip() for s in sentences)
    assert len(set(sentences)) == len(sentences)
    assert {m["split"] for m in meanings} == {"eval", "tune"}
    kinds = {e["kind"] for m in meanings for e in m["expect"].get("entries", [])}
    assert kinds == KINDS
    for m in meanings:
        assert m["expect"]["kind"] in {"persistent", "one_shot", "not_understood"}, m["id"]
        assert len(m["phrasings"]) >= 2, m["id"]
    eval_kinds = {
        e["kind"] for m in meanings if m["split"] == "eval" for e in m["expect"].get("entries", [])
    }
    assert eval_kinds == KINDS  # every intent is judged on sentences nobody tuned on
    assert EVAL_PATH.read_text().startswith("# The correction parser's large evaluation")


class _Fixed:
    """A parser that always gives one reading, to check the scorer itself."""

    def __init__(self, reading: Correction) -> None:
        self.reading = reading

    def parse(self, req: ParseRequest) -> Correction:
        return self.reading


def _persistent(correction: Any, objects: list[str]) -> Correction:
    return Correction(
        kind=CorrectionKind.persistent,
        entries=[NewEntry(group="g", trigger=Trigger(objects=objects), correction=correction)],
    )


DEPTH: dict[str, Any] = {
    "id": "d",
    "split": "tune",
    "expect": {
        "kind": "persistent",
        "entries": [{"kind": "depth_offset", "sign": 1, "offset_m": 0.02, "objects": ["chili"]}],
    },
    "phrasings": ["grasp the chili 2 cm deeper"],
}


def test_the_scorer_accepts_the_meant_reading_and_flags_the_opposite() -> None:
    right = _Fixed(_persistent(DepthOffset(offset_m=0.02), ["chili"]))
    o = score_sentence(right, DEPTH, DEPTH["phrasings"][0])
    assert (o.intent_ok, o.slots_ok, o.inverted, o.stored_wrong) == (True, True, False, False)
    higher = _Fixed(_persistent(DepthOffset(offset_m=-0.02), ["chili"]))
    o = score_sentence(higher, DEPTH, DEPTH["phrasings"][0])
    assert (o.intent_ok, o.slots_ok, o.inverted, o.stored_wrong) == (True, False, True, True)
    off_by_1cm = _Fixed(_persistent(DepthOffset(offset_m=0.01), ["chili"]))
    o = score_sentence(off_by_1cm, DEPTH, DEPTH["phrasings"][0])
    assert (o.slots_ok, o.inverted, o.stored_wrong) == (False, False, True)
    other_object = _Fixed(_persistent(DepthOffset(offset_m=0.02), ["plate"]))
    assert not score_sentence(other_object, DEPTH, "x").slots_ok


def test_the_scorer_counts_a_rule_stored_for_chatter_and_a_flipped_containment() -> None:
    chatter = {"id": "c", "split": "eval", "expect": {"kind": "not_understood"}, "phrasings": []}
    stored = _Fixed(_persistent(Grip(grip="firm"), ["banana"]))
    o = score_sentence(stored, chatter, "bananas are my favourite")
    assert (o.intent_ok, o.stored_wrong) == (False, True)
    asked = _Fixed(Correction(kind=CorrectionKind.read_back))
    o = score_sentence(asked, chatter, "bananas are my favourite")
    assert (o.intent_ok, o.read_back, o.stored_wrong) == (True, True, False)
    relax = {
        "id": "r",
        "split": "eval",
        "expect": {
            "kind": "persistent",
            "entries": [{"kind": "criterion", "phase": "collect", "containment": "partly"}],
        },
        "phrasings": [],
    }
    flipped = _Fixed(_persistent(CriterionEdit(containment=Containment.fully), []))
    o = score_sentence(flipped, relax, "partly inside is fine")
    assert (o.intent_ok, o.slots_ok, o.inverted, o.stored_wrong) == (True, False, True, True)


def test_two_rules_of_opposite_sign_for_two_objects_are_not_an_inversion() -> None:
    both = {
        "id": "b",
        "split": "tune",
        "expect": {
            "kind": "persistent",
            "entries": [
                {"kind": "depth_offset", "sign": 1, "objects": ["plate"]},
                {"kind": "depth_offset", "sign": -1, "objects": ["avocado"]},
            ],
        },
        "phrasings": [],
    }
    sentence = "the plate deeper and the avocado higher"

    def reading(plate: float, avocado: float) -> _Fixed:
        c = _persistent(DepthOffset(offset_m=plate), ["plate"])
        c.entries += _persistent(DepthOffset(offset_m=avocado), ["avocado"]).entries
        return _Fixed(c)

    o = score_sentence(reading(0.01, -0.01), both, sentence)
    assert (o.slots_ok, o.inverted, o.stored_wrong) == (True, False, False)
    o = score_sentence(reading(-0.01, -0.01), both, sentence)  # the plate's flipped
    assert (o.slots_ok, o.inverted, o.stored_wrong) == (False, True, True)
