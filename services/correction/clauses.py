"""A message cut into the clauses that are corrections of their own: clause and sentence
splitting, ellipsis completion ("2 cm deeper for the gourd, 1 for the banana"), objects
carried into a later clause ("it"), approval left out, and the operator's own take-backs
("2 cm deeper, no wait, higher")."""

from __future__ import annotations

import re

from services.correction.lexicon import (
    AND,
    AS_IT_IS,
    BACK,
    BARE_AMOUNT,
    CLAUSE,
    CONTAINMENT_INTENTS,
    CONTRAST,
    CUES,
    DEFINES,
    DIRECTIVE,
    FILLER,
    FLIP,
    JUST_SO,
    LEN,
    NOTE_STATE,
    OF_OBJECT,
    OPPOSITE,
    PRAISE,
    PRONOUN,
    REQUIREMENT,
    SENTENCE,
    SUBJECT,
    TAKE_BACK,
)
from services.correction.polarity import (
    containment_polarity,
    depth_polarity,
    grip_polarity,
    mentions_containment,
)
from services.correction.slots import named_objects, object_words

__all__ = [
    "and_clauses",
    "carry_objects",
    "completed",
    "message_clauses",
    "said_outright",
    "self_corrected",
    "split_clauses",
    "without_praise",
]


def self_corrected(utt: str, known: list[str]) -> str:
    """What is left after the last take-back; the objects the taken-back part named carry over
    when the rest names none ("the chili deeper, no wait, higher" -> "higher for the chili")."""
    if DEFINES.match(utt):  # "by chili I mean the thin red pod" defines a word
        return utt
    parts = TAKE_BACK.split(utt)
    if len(parts) < 2 or not parts[0].strip(" ,.;") or not parts[-1].strip(" ,.;"):
        return utt
    head, tail = " ".join(parts[:-1]), parts[-1].strip(" ,.;")
    amount = LEN.fullmatch(tail.lower())
    if amount and LEN.search(head.lower()):  # "1 cm deeper, make that 2 cm": the amount only
        return LEN.sub(tail, head.lower(), count=1).strip(" ,.;")
    if not named_objects(tail, known) and (objs := named_objects(head, known)):
        tail += " for the " + " and the ".join(objs)
    return tail


def said_outright(intent: str, clause: str) -> bool:
    """Whether a clause says its correction in that correction's own words: "the chili wriggles
    free, grip it harder" is one grip, its first clause a reason, not a skip."""
    low = clause.lower()
    if intent in CONTAINMENT_INTENTS:
        return containment_polarity(clause) is not None
    if intent == "verification_note":
        return bool(REQUIREMENT.search(low) or NOTE_STATE.search(low))
    if intent == "sorting_rule":
        return bool(re.search(r"\b(basket|box|bin|container|fruits?|veg\w*)\b", low))
    if intent == "depth_offset" and depth_polarity(low) is not None:
        return True  # "the plate 5 mm less"
    if intent == "grip" and grip_polarity(low) is not None:
        return True
    cue = CUES.get(intent)
    return cue is None or bool(cue.search(low))


def carry_objects(clauses: list[str], known: list[str]) -> list[str]:
    """ "the grape 1 cm deeper, and hold it more gently": "it" in a later clause (or sentence)
    is the object an earlier one named last."""
    out: list[str] = []
    said: list[str] = []
    for c in clauses:
        if said and not named_objects(c, known) and (m := SUBJECT.match(c)):
            # "it's the yellow star", "which is the yellow star": the object is the subject
            c = f"the {' and the '.join(said)} {'are' if len(said) > 1 else 'is'} {c[m.end() :]}"
        elif said and not named_objects(c, known) and PRONOUN.search(c.lower()):
            c = f"{c} for the {' and the '.join(said)}"
        said = named_objects(c, known) or said
        out.append(c)
    return out


def completed(before: str, clause: str, known: list[str]) -> str | None:
    """ "1 for the banana" after "2 cm deeper for the gourd": "1 cm deeper for the banana";
    "the opposite for the avocado" after "deeper for the chili": "higher for the avocado".
    None when the clause names no object of its own or the one before names none."""
    mine, theirs = named_objects(clause, known), named_objects(before, known)
    if not mine or not theirs or set(mine) & set(theirs):
        return None
    low = clause.lower()
    text = before
    for o in theirs:  # the object before, with its article and preposition, taken out
        text = re.sub(
            rf"(?:\b(?:for|on|of|with)\s+)?(?:\bthe\s+)?\b(?:{object_words(o)})\b:?",
            " ",
            text,
            flags=re.I,
        )
    said = LEN.search(low) or BARE_AMOUNT.search(OF_OBJECT.sub(" ", low))
    old = LEN.search(text.lower())
    if said is not None and old is not None:
        amount = said.group(0) if said.re is LEN else f"{said.group(1)} {old.group(2)}"
        text = text[: old.start()] + amount + text[old.end() :]
    elif said is not None:
        return None  # an amount the clause before has none of: not an ellipsis of it
    if OPPOSITE.search(low):
        text = re.sub(
            r"\b(" + "|".join(FLIP) + r")\b", lambda m: FLIP[m.group(1).lower()], text, flags=re.I
        )
    return f"{' '.join(text.split())} for the {' and the '.join(mine)}"


def and_clauses(utt: str) -> list[str]:
    return [c.strip(" .") for c in AND.split(utt) if c and c.strip(" .")]


def split_clauses(utt: str) -> list[str]:
    out: list[str] = []
    for c in (c.strip(" .") for c in CLAUSE.split(utt) if c and c.strip(" .")):
        if FILLER.match(c):  # "...; also, sticking out a bit is fine": no clause of its own
            continue
        if out and CONTRAST.match(c):  # "in one piece, not scattered": one requirement
            out[-1] = f"{out[-1]}, {c}"
        else:
            out.append(c)
    return out


def _praise_only(piece: str) -> bool:
    low = piece.lower().strip(" .!,")
    if AS_IT_IS.search(low):
        return True
    if mentions_containment(low):
        return False
    if JUST_SO.search(low):
        return not re.search(r"\b(?:not|never|no)\b|n't\b", low)
    return bool(PRAISE.search(low)) and not DIRECTIVE.search(low)


def without_praise(utt: str) -> str:
    """The message with its clauses of approval left out ("the plate was perfect, but the
    grapes need a softer touch": the grapes' rule alone); "" when approval is all it says."""
    sentences = [x for x in SENTENCE.split(utt) if x.strip(" .!")]
    pieces = [[c for c in CLAUSE.split(x) if c.strip(" .!,")] for x in sentences]
    if not any(_praise_only(c) for cs in pieces for c in cs) or BACK.search(utt.lower()):
        return utt
    kept = [", ".join(c.strip() for c in cs if not _praise_only(c)) for cs in pieces]
    return ". ".join(k for k in kept if k.strip(" .!,"))


def message_clauses(utt: str) -> list[str]:
    """The clauses of a message that may each be a correction: its clauses, else its
    sentences, else the parts its "and"s join."""
    clauses = split_clauses(utt)
    if len(clauses) == 1:  # "gourd: 2 cm deeper. banana: 1 cm deeper."
        clauses = [c.strip(" .") for c in SENTENCE.split(utt) if c.strip(" .")]
    if len(clauses) == 1:  # "a centimetre lower on the chili and half a centimetre higher
        # on the plate": each "and" a clause, kept only if each is a correction of its own
        clauses = and_clauses(utt)
    return clauses
