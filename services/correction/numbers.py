"""Amounts said in a sentence, for the learned reader: a length, a count of attempts, seconds,
a share of speed. The readings of numbers and units are the slot extractors' (``slots``), the
one home of each pattern; this module only gives them the reader's shape."""

from __future__ import annotations

from services.correction.slots import attempts, extract_length_m, seconds
from services.correction.slots import speed_scale as _scale

__all__ = ["count_of", "length_m", "seconds_of", "speed_scale"]


def length_m(low: str) -> float | None:
    return extract_length_m(low)


def count_of(low: str) -> int | None:
    """How many attempts a retry budget says ("alert me after the first failure" is 1)."""
    n = attempts(low)
    return None if n is None else int(n)


def seconds_of(low: str) -> float | None:
    return seconds(low)


def speed_scale(low: str) -> float | None:
    """The share of normal speed said, for a sentence the reader already knows is slower."""
    return _scale(low, "slower")
