"""Which way a containment sentence points: relax (partly inside counts) or tighten (only
fully inside counts), decided from the words that carry the meaning, not from which example
phrasing the sentence happens to resemble.

The nearest-neighbour intent of a sentence like "it's NOT ok if the banana sticks out" is the
relax example it shares most words with; its polarity is the opposite. So the parser reads the
polarity here and the sentence is stored the way it was meant, or, when the words pull both
ways or neither, not stored at all (the operator is asked to say it again).

Signals, each flipped by a negation just before it ("not", "n't", "never", "no"):
- acceptance ("fine", "ok", "counts", "acceptable", "good enough", "alright", "don't mind"):
  relax; negated ("not ok", "doesn't count", "not good enough"): tighten;
- obligation of full containment ("must", "has to", "needs to", "only count", "want every",
  "whole", "completely"/"entirely"/"fully"): tighten; negated ("doesn't have to", "no need",
  "needn't", "don't require"): relax;
- strictness ("too strict", "so strict", "picky", "relax", "lenient"): relax; "stricter": tighten;
- verdict words: "pass", "success" count as acceptance; "fail", "reject", "wrong": tighten,
  negated ("don't reject it", "shouldn't make it fail"): relax; "no big deal", "who cares":
  relax; a prohibition ("may not stick out"): tighten; "only accept ... if": tighten.
"""

from __future__ import annotations

import re
from typing import Literal

__all__ = ["CONTAINMENT_WORDS", "Polarity", "containment_polarity", "mentions_containment"]

Polarity = Literal["relax", "tighten"]

# negations, fused ones typed without the apostrophe, and "stop/quit doing" (stop accepting)
_NEG = (
    r"(?:\bnot\b|n't\b|\bnever\b|\bno\b|\bnothing\b|\bnor\b|\bstop\b|\bquit\b|"
    r"\b(?:dont|doesnt|isnt|arent|cant|shouldnt|wont|didnt|neednt|mustnt)\b)"
)
_WINDOW = 4  # words before a signal in which a negation flips it

_ACCEPT = re.compile(
    r"\b(fine|ok|okay|alright|all right|acceptable|accept(?:ed|s|ing)?|counts?|good enough|"
    r"allowed|tolerable|mind|pass(?:es|ed|ing)?|success(?:ful)?|succeeds?)\b"
)
_REJECT = re.compile(r"\b(fail(?:s|ed|ing|ure)?|reject(?:s|ed|ing)?|wrong)\b")
_NO_MATTER = re.compile(r"\b(no|not a) (?:big )?(?:problem|deal|issue)\b|\bwho cares\b")
_PROHIBIT = re.compile(
    r"\b(?:may|must|should|can)(?:n't| not|nt) (?:\w+ )?(?:stick|poke|hang|be outside|overhang)"
)
_OBLIGE = re.compile(
    r"\b(must|has to|have to|needs? to|need for|required?|requires?|insist\w*|"
    r"only counts?|want every|whole object|completely|entirely|fully|all the way)\b"
)
_RELAX_STRICT = re.compile(
    r"\b(too strict|so strict|that strict|less strict|picky|lenient|relax\w*|loosen\w*|generous)\b"
)
_TIGHTEN_STRICT = re.compile(r"\b(stricter|more strict|tighten\w*|be strict)\b")

CONTAINMENT_WORDS = re.compile(
    r"\b(inside|in the (?:basket|box|container)|into the (?:basket|box)|partly|partial\w*|"
    r"part of it|sticks? out|sticking out|pokes?|poking|hang\w* over|over the (?:rim|edge)|"
    r"containment|fully in|completely in|entirely in|half in|mostly in|outside|strict|picky)\b"
)


def mentions_containment(text: str) -> bool:
    return bool(CONTAINMENT_WORDS.search(text.lower()))


def _negated(low: str, start: int) -> bool:
    """A negation among the few words before position ``start`` (or fused: "isn't", "don't")."""
    before = low[:start].split()[-_WINDOW:]
    return bool(re.search(_NEG, " ".join(before)))


def containment_polarity(text: str) -> Polarity | None:
    """``relax``, ``tighten``, or None when the words point both ways or nowhere."""
    low = " ".join(text.lower().replace("\u2019", "'").split())  # a typographic apostrophe
    votes: list[Polarity] = []
    for m in _RELAX_STRICT.finditer(low):
        votes.append("tighten" if _negated(low, m.start()) and "relax" in m.group(0) else "relax")
    for m in _TIGHTEN_STRICT.finditer(low):
        votes.append("relax" if _negated(low, m.start()) else "tighten")
    for _ in _NO_MATTER.finditer(low):
        votes.append("relax")
    for _ in _PROHIBIT.finditer(low):
        votes.append("tighten")
    for m in _REJECT.finditer(low):
        votes.append("relax" if _negated(low, m.start()) else "tighten")
    for m in _ACCEPT.finditer(low):
        neg = _negated(low, m.start())
        if m.group(0) == "mind":  # "I don't mind": acceptance; "mind the rim": nothing
            if neg:
                votes.append("relax")
            continue
        if low[: m.start()].endswith("only "):
            # "only count it when ...", "only accept ... if": a condition, i.e. an obligation
            if not m.group(0).startswith("count"):  # "only count" is voted as one below
                votes.append("tighten")
            continue
        votes.append("tighten" if neg else "relax")
    for m in _OBLIGE.finditer(low):
        if m.group(0) in ("completely", "entirely", "fully", "all the way"):
            # "no need for it to be completely inside": the obligation word decides, not these
            if _OBLIGE.search(low[: m.start()]) or _ACCEPT.search(low):
                continue
            votes.append("relax" if _negated(low, m.start()) else "tighten")
            continue
        votes.append("relax" if _negated(low, m.start()) else "tighten")
    if not votes:
        return None
    if all(v == votes[0] for v in votes):
        return votes[0]
    return None
