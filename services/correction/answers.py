"""The operator's answer to a yes/no question the cell asked (a reading read back: "Did you
mean: the pepper last? Answer yes, no, or rephrase"): yes, no, or neither (a new sentence,
for the parser).

The words are exact, so they are a table, not a model: an answer opens with a yes or a no word
("yes", "yep, that", "no", "nope", "not that"); a no declines whatever follows it (the
operator then says it again in other words). A yes that goes on with a change ("yes but only
the banana") is a new sentence, for the parser. An answer that repeats the reading asked back
("the pepper last") is a yes.
"""

from __future__ import annotations

import re

from schemas.memory import Answer, AnswerKind, AnswerRequest

__all__ = ["NO_WORDS", "YES_WORDS", "read_answer"]

YES_WORDS = (
    "yes", "yeah", "yep", "yup", "y", "ya", "correct", "right", "exactly", "that's right",
    "thats right", "sure", "ok", "okay", "indeed", "affirmative", "that's it", "thats it",
    "that one", "yes please", "please do", "do it", "go ahead",
)  # fmt: skip
NO_WORDS = (
    "no", "nope", "nah", "n", "wrong", "not that", "not really", "negative", "that's wrong",
    "thats wrong", "don't", "dont", "do not", "no thanks", "not at all",
)  # fmt: skip
# words after a yes that change what was asked back: the sentence is a correction of its own
_AMENDS = re.compile(r"\b(but|except|only|instead|rather)\b")
_WORDS = re.compile(r"[a-z']+")


def _opening(text: str, words: tuple[str, ...]) -> str | None:
    """The longest of ``words`` the text opens with, as whole words."""
    for w in sorted(words, key=len, reverse=True):
        if re.match(rf"{re.escape(w)}(?![a-z'])", text):
            return w
    return None


def _words(text: str) -> list[str]:
    return _WORDS.findall(text.lower())


def read_answer(req: AnswerRequest) -> Answer:
    text = " ".join(_words(req.utterance))
    if not text:
        return Answer(kind=AnswerKind.other)
    if _opening(text, NO_WORDS) is not None:
        return Answer(kind=AnswerKind.no)
    yes = _opening(text, YES_WORDS)
    if yes is not None:
        rest = text[len(yes) :].strip()
        return Answer(kind=AnswerKind.other if _AMENDS.search(rest) else AnswerKind.yes)
    asked = re.sub(r"^did you mean ", "", " ".join(_words(req.question)))
    asked = asked.split(" answer yes")[0]
    if asked and text == asked:  # the reading said back: "the pepper last"
        return Answer(kind=AnswerKind.yes)
    return Answer(kind=AnswerKind.other)
