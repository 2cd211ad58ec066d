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

from services.correction.lexicon import (
    ACCEPT,
    CONTACT,
    CONTAINMENT_WORDS,
    DEPTH_DEEPER,
    DEPTH_HIGHER,
    DEPTH_TOO_DEEP,
    DEPTH_TOO_HIGH,
    DEPTH_WORDS,
    DISMISSED_AFTER,
    DISMISSED_BEFORE,
    DISPUTED,
    EASY_VERBS,
    EVEN_IF,
    EXACT,
    FASTER,
    GRIP_AMOUNT,
    GRIP_FIRM,
    GRIP_GENTLE,
    GRIP_HARM_FIRM,
    GRIP_HARM_GENTLE,
    GRIP_LESS,
    GRIP_MORE,
    GRIP_SQUEEZE,
    GRIP_TROUBLE,
    GRIP_WORDS,
    IS_IN,
    IS_OUT,
    LOOSE,
    NEED_NOT,
    NEG,
    NO_MATTER,
    OBLIGE,
    PARTIAL_STATE,
    PERMIT,
    PHRASAL_UP,
    PROHIBIT,
    REJECT,
    RELAX_STRICT,
    SLOWER,
    SPEED_WORDS,
    TIGHTEN_STRICT,
    TOO,
    TOO_FAST,
    TOO_LAX,
    WRONG_TO_FAIL,
)

__all__ = [
    "CONTAINMENT_WORDS",
    "DEPTH_WORDS",
    "GRIP_TROUBLE",
    "GRIP_WORDS",
    "SPEED_WORDS",
    "Polarity",
    "containment_polarity",
    "depth_polarity",
    "grip_polarity",
    "mentions_containment",
    "reset_polarity",
    "speed_polarity",
]

Polarity = Literal["relax", "tighten"]


_WINDOW = 4  # words before a signal in which a negation flips it


def mentions_containment(text: str) -> bool:
    return bool(CONTAINMENT_WORDS.search(text.lower()))


def _clause_before(low: str, start: int) -> str:
    return re.split(r"[,;.!?]|\bbut\b", low[:start])[-1]


def _negated(low: str, start: int) -> bool:
    """A negation among the few words before position ``start`` (or fused: "isn't", "don't"),
    within its clause: "no partial credit, fully in or fail" does not negate "fully"."""
    before = " ".join(_clause_before(low, start).split()[-_WINDOW:])
    for m in re.finditer(NEG, before):
        if m.group(0) in ("stop", "quit"):  # "stop going deeper", not "stop a bit higher"
            after = (before[m.end() :] + " " + low[start:]).split()[:2]
            if not any(w.endswith("ing") for w in after):
                continue
        return True
    return False


def containment_polarity(text: str) -> Polarity | None:
    """``relax``, ``tighten``, or None when the words point both ways or nowhere."""
    low = " ".join(text.lower().replace("\u2019", "'").split())  # a typographic apostrophe
    votes: list[Polarity] = []
    disputed = [m.span(m.lastindex or 1) for m in DISPUTED.finditer(low)]
    for m in DISPUTED.finditer(low):  # "you passed it, but it was hanging out": the verdict
        verdict = m.group(m.lastindex or 1)
        votes.append("relax" if verdict.startswith(("fail", "reject")) else "tighten")

    def said(m: re.Match[str]) -> bool:  # a verdict word not disputed in the same sentence
        return m.span() not in disputed

    for m in RELAX_STRICT.finditer(low):
        votes.append("tighten" if _negated(low, m.start()) and "relax" in m.group(0) else "relax")
    for m in TIGHTEN_STRICT.finditer(low):
        votes.append("relax" if _negated(low, m.start()) else "tighten")
    votes += ["tighten" for _ in TOO_LAX.finditer(low)]
    if WRONG_TO_FAIL.search(low):  # "failing it for sticking out is wrong"
        return "relax"
    for _ in NO_MATTER.finditer(low):
        votes.append("relax")
    for m in EVEN_IF.finditer(low):  # "call it inside even with the end poking out"
        votes.append("tighten" if _negated(low, m.start()) else "relax")
    for _ in PROHIBIT.finditer(low):
        votes.append("tighten")
    for m in CONTACT.finditer(low):  # touching the inside of it is enough: partly in counts
        votes.append("tighten" if _negated(low, m.start()) else "relax")
    for m in PERMIT.finditer(low):
        if not _negated(low, m.start()):
            votes.append("relax")
    for m in filter(said, REJECT.finditer(low)):
        votes.append("relax" if _negated(low, m.start()) else "tighten")
    for m in filter(said, ACCEPT.finditer(low)):
        neg = _negated(low, m.start())
        if re.match(r" as (?:a )?(?:fail|failure|reject)", low[m.end() :]):
            continue  # "count it as a failure": the verdict word decides, voted above
        if re.search(r"\bwhat\s+$", low[: m.start()]):
            continue  # "be stricter about what counts as in": the rule's subject, no permission
        if m.group(0) == "mind":  # "I don't mind": acceptance; "mind the rim": nothing
            if neg:
                votes.append("relax")
            continue
        if low[: m.start()].endswith("to ") and OBLIGE.search(low[: m.start()]):
            continue  # "it has to be all the way in to pass": the purpose, not a permission
        if re.search(
            r"\bonly\b(?! (?:a|the|one|its?|some|slightly|partly|partially|half\w*|mostly|just|"
            r"barely|somewhat)\b)(?:\s+\S+){0,8}\s*$",
            _clause_before(low, m.start()),
        ):
            # "only count it when ...", "only accept ... if", "only objects entirely within
            # the basket are a success": a condition, i.e. an obligation ("only a bit is out,
            # that's fine" is a small amount)
            if not m.group(0).startswith("count"):  # "only count" is voted as one below
                votes.append("tighten")
            continue
        votes.append("tighten" if neg else "relax")
    for m in OBLIGE.finditer(low):
        if m.group(0) in ("completely", "entirely", "fully", "wholly", "perfectly", "all the way"):
            # "no need for it to be completely inside": the obligation word decides, not these
            if OBLIGE.search(low[: m.start()]) or ACCEPT.search(low):
                continue
            if _negated(low, m.start()) and REJECT.search(_clause_before(low, m.start())):
                continue  # "fail anything that is not completely in": what fails, voted above
            votes.append("relax" if _negated(low, m.start()) else "tighten")
            continue
        if re.search(r"\b(?:only|just|merely)\s+$", low[: m.start()]):
            votes.append("relax")  # "it only has to be resting in the basket": the least asked
            continue
        votes.append("relax" if _negated(low, m.start()) else "tighten")
    if not votes and PARTIAL_STATE.search(low):  # no other word says which way
        for m in IS_IN.finditer(low):  # "resting on the rim is not in the basket"
            votes.append("tighten" if m.group(1) or m.group(2) else "relax")
        votes += ["tighten" for _ in IS_OUT.finditer(low)]
    if not votes:
        return None
    if all(v == votes[0] for v in votes):
        return votes[0]
    return None


# ------------------------------------------------------------------ grip and depth polarity
# A directive says which way to go and is flipped by a negation before it ("don't squeeze so
# hard": gentler); a complaint about what the robot did says the opposite of its word ("too
# loose": firmer, "too deep": higher); a harm the operator wants avoided points one way
# whatever the negation ("don't crush it", "it keeps slipping").
GripPolarity = Literal["firm", "gentle"]


DepthPolarity = Literal["deeper", "higher"]


def _norm(text: str) -> str:
    return " ".join(text.lower().replace("\u2019", "'").split())


def grip_polarity(text: str, bare_verbs: bool = True) -> GripPolarity | None:
    """``firm``, ``gentle``, or None when the words point both ways or nowhere; with
    ``bare_verbs`` False a squeeze verb that no word says how of ("you keep pinching air") is
    no vote."""
    low = _norm(text)
    votes: list[GripPolarity] = []
    # "you're not squeezing it enough": a complaint that there is too little, not a negation
    short = bool(re.search(NEG + r".*\benough\b", low))
    for m in GRIP_FIRM.finditer(low):
        if low[: m.start()].endswith("less "):
            if not GRIP_GENTLE.match(low, m.start() - 5):
                votes.append("gentle")  # "less firm"; "less hard" is voted as gentle below
            continue
        if low[m.end() :].startswith(" enough"):
            votes.append("firm")  # "not held tight enough": a complaint, firmer
        elif re.search(TOO + r"$", low[: m.start()]):
            votes.append("gentle")  # "too hard", "so tight"
        else:
            votes.append("gentle" if _negated(low, m.start()) and not short else "firm")
    for m in GRIP_GENTLE.finditer(low):
        if low[: m.start()].endswith("less ") and not m.group(0).startswith("less"):
            votes.append("firm")  # "less gentle"
        elif low[: m.start()].endswith("more ") and m.group(0).startswith("loose"):
            votes.append("gentle")  # "held more loosely": a directive, not a complaint
        elif low[m.end() :].startswith(" enough"):
            votes.append("gentle")  # "not gentle enough"
        elif m.group(0).startswith(EASY_VERBS):
            votes.append("firm" if _negated(low, m.start()) else "gentle")  # "so take it easy"
        elif re.search(TOO + r"$", low[: m.start()]) or m.group(0) == "loose":
            votes.append("firm")  # "too gentle", "the grip is loose"; "looser" is a directive
        else:
            votes.append("firm" if _negated(low, m.start()) else "gentle")
    for m in GRIP_AMOUNT.finditer(low):  # "squeeze the grapes less", "grip it more"
        votes.append("gentle" if m.group(1) == "less" else "firm")
    votes += ["firm" for _ in GRIP_MORE.finditer(low)]
    votes += ["gentle" for _ in GRIP_LESS.finditer(low)]
    votes += ["firm" for _ in GRIP_HARM_FIRM.finditer(low)]
    votes += ["gentle" for _ in GRIP_HARM_GENTLE.finditer(low)]
    if not votes and bare_verbs:  # "don't squeeze it", "squeeze it": when no adverb says how
        for m in GRIP_SQUEEZE.finditer(low):
            votes.append("gentle" if _negated(low, m.start()) and not short else "firm")
    if not votes or any(v != votes[0] for v in votes):
        return None
    return votes[0]


def depth_polarity(text: str) -> DepthPolarity | None:
    """``deeper`` (further along the approach), ``higher``, or None when unclear."""
    low = PHRASAL_UP.sub(" ", _norm(text))  # "picks it up": no direction
    low = re.sub(r"\bend(?:s|ed|ing)? up\b(?!\s+(?:\w+\s+)?above)", " ", low)  # "end up": nor
    low = GRIP_LESS.sub(" ", GRIP_MORE.sub(" ", low))  # "lower the grip force": no depth
    low = re.sub(r"\b(high|far) up\b", r"\1", low)  # "too high up": one complaint
    low = re.sub(r"\bclamp\w* down\b", " ", low)  # "clamp down on it": a grip, no depth
    votes: list[DepthPolarity] = []
    too = [m.span() for p in (DEPTH_TOO_DEEP, DEPTH_TOO_HIGH) for m in p.finditer(low)]
    votes += ["higher" for _ in DEPTH_TOO_DEEP.finditer(low)]
    votes += ["deeper" for _ in DEPTH_TOO_HIGH.finditer(low)]

    def free(m: re.Match[str]) -> bool:  # not the direction word of a complaint ("too much down")
        return not any(a <= m.start() < b for a, b in too)

    for m in filter(free, DEPTH_DEEPER.finditer(low)):
        votes.append("higher" if _negated(low, m.start()) else "deeper")
    for m in filter(free, DEPTH_HIGHER.finditer(low)):
        votes.append("deeper" if _negated(low, m.start()) else "higher")
    if not votes:
        if re.search(r"\bless\b", low):
            votes.append("higher")  # "1 cm less", "a bit less this time"
        elif m2 := re.search(r"\bdeep\b", low):
            votes.append("higher" if _negated(low, m2.start()) else "deeper")
    if not votes or any(v != votes[0] for v in votes):
        return None
    return votes[0]


# ------------------------------------------------------------------ reset criterion
ResetPolarity = Literal["exact", "loose"]


def reset_polarity(text: str) -> ResetPolarity | None:
    """``exact`` (every object back where it started), ``loose`` (out of the container is
    enough), or None when the words say neither or both."""
    low = _norm(text)
    votes: list[ResetPolarity] = ["loose" for _ in LOOSE.finditer(low)]
    for m in EXACT.finditer(low):
        after = " ".join(low[m.end() :].split()[:_WINDOW])
        dismissed = re.search(r"matter|not (?:needed|necessary|required|important)", after)
        waived = NEED_NOT.search(low[: m.start()])  # "does not need to restore the exact ..."
        votes.append("loose" if _negated(low, m.start()) or dismissed or waived else "exact")
    if not votes or any(v != votes[0] for v in votes):
        return None
    return votes[0]


# ------------------------------------------------------------------ speed near containers
SpeedPolarity = Literal["slower", "normal"]


def speed_polarity(text: str) -> SpeedPolarity | None:
    """``slower`` (below normal speed near objects and walls), ``normal`` (back to normal
    speed), or None when the words point both ways or nowhere."""
    low = _norm(text)
    votes: list[SpeedPolarity] = ["slower" for _ in TOO_FAST.finditer(low)]
    too = [m.span() for m in TOO_FAST.finditer(low)]
    for m in SLOWER.finditer(low):
        if any(a <= m.start() < b for a, b in too):
            continue
        dismissed = DISMISSED_BEFORE.search(low[: m.start()]) or DISMISSED_AFTER.search(
            low[m.end() :]
        )
        votes.append("normal" if dismissed or _negated(low, m.start()) else "slower")
    for m in FASTER.finditer(low):
        votes.append("slower" if _negated(low, m.start()) else "normal")
    if not votes or any(v != votes[0] for v in votes):
        return None
    return votes[0]
