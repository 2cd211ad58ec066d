"""The reading policy: when a reading is acted on, asked back, or refused (the threshold's
read-back band, two readings too close to tell apart, a runner-up tried when the best reading
lacks its slots), and how a containment sentence is steered by its polarity."""

from __future__ import annotations

import re

from schemas.memory import Correction, CorrectionContext, CorrectionKind
from services.correction.lexicon import (
    CONTAINMENT_INTENTS,
    CUES,
    GRIP_SAID,
    MISTAKEN_FOR_CONTAINMENT,
    MUST,
    NOTE_STATE,
    OVERRULED,
    PARTLY_IN,
    PARTLY_OUT,
    REQUIREMENT,
    UNDO,
)
from services.correction.polarity import containment_polarity, mentions_containment

__all__ = [
    "CLOSE_CALL_MARGIN",
    "CUE_BONUS",
    "READ_BACK",
    "READ_BACK_BAND",
    "RUNNER_UP_MARGIN",
    "a_note_after_all",
    "overrules_partly_out",
    "read_back",
    "steer_containment",
    "undoes",
]


READ_BACK = "read_back"


READ_BACK_BAND = 0.04  # below the threshold by at most this much: ask, do not refuse


# the best intent ahead of the next by less than this, and the sentence reads as the next one
# too (its slots are there): two readings are close, ask. Set from
# leave-one-out classification of intents.yaml's own examples (each against the rest): below
# 0.03 lay 6 of the 22 it got wrong and 2 of the 90 it got right (below 0.05: 8 and 3).
CLOSE_CALL_MARGIN = 0.03


# the best intent's slots missing, a runner-up at most this far behind is tried instead
RUNNER_UP_MARGIN = 0.1


CUE_BONUS = 0.15


def undoes(low: str) -> bool:
    """Whether the sentence asks to go back to before; "the same spots as before" says where
    things go, not an undo."""
    m = UNDO.search(low)
    return m is not None and not (m.group(0) == "as before" and "same" in low[: m.start()])


def a_note_after_all(intent: str, utt: str) -> bool:
    """ "make sure the pepper stays upright after you drop it": a requirement on how an object
    lies, with no word of the intent it resembles (grip), is a note for the verifier."""
    low = utt.lower()
    # the grip's own words, not its troubles: "after you drop it" says nothing of the grip
    cue = GRIP_SAID if intent == "grip" else CUES.get(intent)
    return (
        intent not in ("verification_note", "chatter", "undo", *CONTAINMENT_INTENTS)
        and bool(NOTE_STATE.search(low) and REQUIREMENT.search(low))
        and not PARTLY_IN.search(low)
        and not (cue is not None and cue.search(low))
    )


def overrules_partly_out(low: str, ctx: CorrectionContext) -> bool:
    """The sentence overrules an ALERT that failed an object for being partly in."""
    return (
        ctx.phase == "collect"
        and any(PARTLY_OUT.search(r.lower()) for r in ctx.reasons)
        and bool(OVERRULED.search(low))
        and (not mentions_containment(low) or containment_polarity(low) == "relax")
        and not any(c.search(low) for k, c in CUES.items() if k not in CONTAINMENT_INTENTS)
    )


def steer_containment(intent: str, understood: bool, utt: str) -> str | None:
    """The containment intent the sentence's polarity says (see :mod:`polarity`), READ_BACK when
    it is about containment but points both ways or nowhere, None to keep the classifier's."""
    low = utt.lower()
    if "reset" in low:
        return None
    if NOTE_STATE.search(low) and not PARTLY_IN.search(low):
        # "the pepper must stand upright in the basket": a requirement on how it lies, a note
        if intent in CONTAINMENT_INTENTS:
            return "verification_note"
        if intent == "verification_note":
            return None
    pol = containment_polarity(utt)
    if intent in CONTAINMENT_INTENTS:
        if pol is None or not (
            mentions_containment(utt)
            or PARTLY_IN.search(low)
            or re.search(r"\b(?:fully|completely|entirely|wholly|all the way|whole)\b", low)
            or containment_polarity(MUST.sub(" ", low)) is not None
        ):
            # both ways, or only a "needs to" with no word of how far in ("the plate needs to
            # go in early"): ask
            return READ_BACK
        return "relax_collection" if pol == "relax" else "tighten_collection"
    mistaken = intent in MISTAKEN_FOR_CONTAINMENT or not understood
    if pol is not None and mistaken and mentions_containment(utt):
        return "relax_collection" if pol == "relax" else "tighten_collection"
    return None


def read_back(guess: Correction, conf: float, intent: str) -> Correction:
    """The reading, asked back in plain words; nothing is stored until the operator says yes."""
    rule = re.sub(r"^(Stored|This round only|Noted): ", "", guess.message)
    rule = re.sub(r" \(applies from the next round on\)\.?$|\.$", "", rule)
    return guess.model_copy(
        update={
            "kind": CorrectionKind.read_back,
            "confidence": conf,
            "intent": intent,
            "message": f"Did you mean: {rule}? Answer yes, no, or rephrase "
            "(nothing was changed yet).",
        }
    )
