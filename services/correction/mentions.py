"""Where a sentence names an object or a container: exact names, the taxonomy's words for them,
and a typing slip of one (``"avacado"``, ``"bananna"``). Names are what regular expressions are
right for; whether a named object is the target of a request is the learned reader's call."""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass
from functools import cache

from z2s.taxonomy import TAXONOMY

__all__ = ["Mention", "containers_named", "object_mentions"]


@dataclass(frozen=True, slots=True)
class Mention:
    name: str  # the object category, or the container
    start: int  # character span in the sentence
    end: int


@cache
def _words() -> dict[str, str]:
    """Every word or phrase for an object -> its category, with plurals."""
    out: dict[str, str] = {}
    for name, c in TAXONOMY.items():
        for w in (name, *c.phrases, *c.aliases):
            w = w.lower()
            out[w] = name
            if not w.endswith("s"):
                out[w + "s"] = name
                out[w + "es"] = name
    return out


@cache
def _pattern() -> re.Pattern[str]:
    phrases = sorted(_words(), key=len, reverse=True)  # "chili pepper" before "pepper"
    return re.compile(r"(?<![a-z])(" + "|".join(re.escape(p) for p in phrases) + r")(?![a-z])")


# words a slip of an object's name must not be read as ("grip" is no "grape", "plat" may be)
_NOT_SLIPS = frozenset(
    {
        "grip",
        "gripe",
        "grasp",
        "grab",
        "great",
        "gripper",
        "paper",
        "proper",
        "pepper",
        "place",
        "please",
        "plane",
        "plan",
        "later",
        "slate",
        "state",
        "water",
        "banner",
        "better",
        "letter",
        "other",
        "wrapper",
        "paste",
        "grade",
        "drape",
        "shape",
        "chill",
        "child",
        "again",
        "avoid",
        "bunch",
        "dish",
        "dishes",
        "plates",
        "stare",
        "start",
        "stars",
        "cards",
        "guard",
        "board",
        "gourmet",
        "round",
        "ground",
        "around",
        "found",
        "sound",
        "bound",
        "hold",
        "cold",
        "told",
    }
)


def _slip(word: str) -> str | None:
    """The category a misspelt word means, when it is one or two edits from a name."""
    if len(word) < 4 or word in _NOT_SLIPS:
        return None
    singles = [w for w in _words() if " " not in w and len(w) >= 4]
    close = difflib.get_close_matches(word, singles, n=1, cutoff=0.8)
    return _words()[close[0]] if close else None


def object_mentions(text: str) -> list[Mention]:
    """The objects named, in order, each with its span ("chili pepper" is one chili)."""
    low = text.lower().replace("\u2019", "'").replace("-", " ")
    found = [Mention(_words()[m.group(1)], m.start(), m.end()) for m in _pattern().finditer(low)]
    taken = [(m.start, m.end) for m in found]
    for m in re.finditer(r"[a-z]+", low):
        if any(s <= m.start() < e for s, e in taken):
            continue
        if (name := _slip(m.group(0))) is not None:
            found.append(Mention(name, m.start(), m.end()))
    return sorted(found, key=lambda m: m.start)


_CONTAINER_WORDS = (
    ("fruit_basket", r"fruits?(?: basket| bin| box| one| side)?"),
    ("vegetable_basket", r"(?:vegetables?|veg|veggies?|veggie)(?: basket| bin| box| one| side)?"),
    ("basket", r"baskets?|bin|box|container"),
)


def containers_named(text: str, known: list[str]) -> list[str]:
    """The containers of ``known`` a sentence names, in order; "the fruit basket" is the
    fruit basket only where the scene has one."""
    low = text.lower()
    at: dict[str, int] = {}
    for name, words in _CONTAINER_WORDS:
        if name not in known:
            continue
        if (m := re.search(rf"\b(?:{words})\b", low)) is not None:
            at[name] = m.start()
    return sorted(at, key=lambda n: at[n])
