"""The correction corpus can measure generalisation: enough sentences over every intent, every
meaning in exactly one split, and a scorer that tells a rule taken back right from wrong."""

from __future__ import annotations

from collections import Counter

import pytest

from bench.parser_eval import load_corpus, score_sentence
from schemas.memory import Correction, CorrectionKind, EntryEdit, ParseRequest
from services.correction.acts import ACTS
from services.correction.corpus import load_examples

pytestmark = pytest.mark.unit


def test_the_corpus_has_3000_sentences_over_every_act_in_both_splits() -> None:
    everything = load_examples()
    examples = [e for e in everything if e.source != "old"]
    assert len(examples) >= 3000
    assert {e.split for e in examples} == {"train", "eval"}, "every meaning has a split"
    # held out: the corpus's eval meanings and the older file's (which alone hold a tightened
    # containment, an exact reset and a nudge to the right)
    held = {"train": ("train",), "eval": ("eval", "old_eval")}
    for split, names in held.items():
        acts = Counter(a for e in everything if e.split in names for a in e.acts)
        missing = {a for a in ACTS if not acts[a]} - {"reset_note"}
        assert not missing, f"{split} lacks {missing}"
    nothing = [e for e in examples if e.split == "eval" and not e.acts]
    assert len(nothing) >= 50, "praise, questions and impossible requests are measured too"


def test_the_split_is_by_meaning() -> None:
    meanings = load_corpus()
    split_of: dict[str, set[str]] = {}
    for m in meanings:
        split_of.setdefault(m["id"], set()).add(m["split"])
    assert all(len(s) == 1 for s in split_of.values())
    texts: dict[str, set[str]] = {}
    for m in meanings:
        for p in m["phrasings"]:
            texts.setdefault(p.lower().strip(), set()).add(m["split"])
    # the same words may answer two ALERTs, but never as phrasings of one meaning in both splits
    assert sum(len(s) > 1 for s in texts.values()) < 0.01 * len(texts)


class Fixed:
    def __init__(self, c: Correction) -> None:
        self.c = c

    def parse(self, req: ParseRequest) -> Correction:
        return self.c


TAKE_BACK = {
    "id": "t",
    "split": "eval",
    "memory": [
        {"id": "m1", "kind": "speed", "slower": True},
        {"id": "m2", "kind": "skip", "objects": ["grape"]},
    ],
    "expect": {"kind": "take_back", "deactivates": ["m2"]},
    "phrasings": ["the grapes are back in play"],
}


def test_taking_back_the_wrong_rule_is_a_wrong_change() -> None:
    right = Correction(kind=CorrectionKind.persistent, edits=[EntryEdit(id="m2", active=False)])
    wrong = Correction(kind=CorrectionKind.persistent, edits=[EntryEdit(id="m1", active=False)])
    asked = Correction(kind=CorrectionKind.not_understood, message="which rule?")
    assert score_sentence(Fixed(right), TAKE_BACK, "x").slots_ok
    bad = score_sentence(Fixed(wrong), TAKE_BACK, "x")
    assert not bad.slots_ok
    assert bad.stored_wrong
    unsure = score_sentence(Fixed(asked), TAKE_BACK, "x")
    assert not unsure.slots_ok
    assert not unsure.stored_wrong
