"""The operator's yes or no to a reading read back, as the correction service reads it."""

from __future__ import annotations

import pytest

from schemas.memory import AnswerKind, AnswerRequest
from services.correction.answers import read_answer

pytestmark = pytest.mark.unit

ASKED = "Did you mean: the pepper last? Answer yes, no, or rephrase (nothing was changed yet)."


@pytest.mark.parametrize(
    ("said", "kind"),
    [
        ("yes", AnswerKind.yes),
        ("Yep, that's it", AnswerKind.yes),
        ("that's right", AnswerKind.yes),
        ("the pepper last", AnswerKind.yes),  # the reading said back
        ("no", AnswerKind.no),
        ("Nope.", AnswerKind.no),
        ("not that", AnswerKind.no),
        ("yes but only for the banana", AnswerKind.other),  # a change of its own
        ("put the pepper first", AnswerKind.other),
        ("yesterday it worked", AnswerKind.other),  # a whole word, not a prefix
        ("nothing works", AnswerKind.other),
    ],
    ids=lambda v: str(v).replace(" ", "_"),
)
def test_an_answer_to_a_read_back(said: str, kind: AnswerKind) -> None:
    assert read_answer(AnswerRequest(utterance=said, question=ASKED)).kind is kind
