"""Amounts said in a sentence: a length, a count of attempts, seconds, a share of speed.

Exact readings of numbers and units, the part of a correction regular expressions are right
for; the number words and unit patterns are the rule parser's own (one home for each)."""

from __future__ import annotations

import re

from services.correction.parser import _COUNT, _NUM, _SECONDS, _number, _speed_scale
from services.correction.parser import extract_length_m as length_m

__all__ = ["count_of", "length_m", "seconds_of", "speed_scale"]

_ORDINALS = ["first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth"]
_AFTER_NTH = re.compile(
    r"\b(?:after|on|at) the (" + "|".join(_ORDINALS) + r") (?:failure|fail|miss|failed|try|"
    r"attempt|go|time|strike)"
)
_NTH_GO = re.compile(r"\b(" + "|".join(_ORDINALS[1:]) + r") (?:attempt|try|go|shot|chance)\b")
_NO_RETRY = re.compile(r"\b(?:no|without|zero) retr\w*|\b(?:don'?t|do not|never) retry\b")
_SET_TO = re.compile(
    r"\b(?:allow|give it|make it|set it to|up to|max(?:imum)?|limit(?: of| to)?|budget of)\s+"
    + _NUM
    + r"\b(?!\s*(?:cm|mm|s\b|sec\w*|centimet\w*|millimet\w*|%))"
)


def count_of(low: str) -> int | None:
    """How many attempts a retry budget says ("try 5 times", "alert me after the first
    failure" is 1, "no retries" is 1); None when it says no number."""
    if m := _COUNT.search(low) or _SET_TO.search(low):
        return int(_number(m.group(1)))
    if m := _AFTER_NTH.search(low):
        return _ORDINALS.index(m.group(1)) + 1
    if m := _NTH_GO.search(low):
        return _ORDINALS.index(m.group(1)) + 1
    if _NO_RETRY.search(low):
        return 1
    for word, n in (("twice", 2), ("thrice", 3), ("once", 1)):
        if re.search(rf"\b{word}\b", low):
            return n
    return None


def seconds_of(low: str) -> float | None:
    m = _SECONDS.search(low) or re.search(r"\bcount to " + _NUM + r"\b", low)
    return _number(m.group(1)) if m else None


def speed_scale(low: str) -> float | None:
    return _speed_scale(low)
