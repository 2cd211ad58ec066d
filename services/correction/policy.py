"""The reading policy: when a reading is acted on, asked back, or refused (the threshold's
read-back band, two readings too close to tell apart, a runner-up tried when the best reading
lacks its slots), and how a containment sentence is steered by its polarity."""

from __future__ import annotations

import re

from schemas.memory import (
    Correction,
    CorrectionContext,
    CorrectionKind,
    CriterionEdit,
    ParseRequest,
)
from services.correction.intents import NOT_UNDERSTOOD, Guessed, Refused, build
from services.correction.lexicon import (
    BY_HAND,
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
    SORTING_CUE,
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
    "read",
    "read_back",
    "reads_as",
    "runner_up",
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


NOT_A_CORRECTION = (
    "Nothing was changed: that did not read as a correction. Please rephrase it as what the "
    "robot should do differently, e.g. 'grasp the plate 1 cm deeper'."
)
WHICH_WAY = (
    "Nothing was changed. Did you mean that an object partly inside counts as inside, or that "
    "only objects entirely inside count? Please say which."
)


def read(
    ranked: list[tuple[str, float]], utt: str, req: ParseRequest, threshold: float
) -> Correction:
    """The reading of one clause whose intents are ``ranked`` (best first): acted on, asked
    back, or not understood."""
    intent, conf = ranked[0]
    other, other_conf = ranked[1] if len(ranked) > 1 else ("", -1.0)
    if overrules_partly_out(utt.lower(), req.context):  # "that counts", to "partly out"
        out = _rule("relax_collection", utt, req)
        out.confidence, out.intent = max(conf, threshold), "relax_collection"
        return out
    close_call = conf - other_conf < CLOSE_CALL_MARGIN
    if undoes(utt.lower()):  # "like before", "undo": whatever the phrasing resembles
        intent, conf, close_call = "undo", max(conf, threshold), False
    elif BY_HAND.search(utt.lower()):  # "I've reset the objects myself": done by a person
        intent, conf, close_call = "physical_reset", max(conf, threshold), False
    if intent == "chatter" and (conf >= threshold or not mentions_containment(utt)):
        return _nothing(conf, intent, NOT_A_CORRECTION)
    steered = steer_containment(intent, conf >= threshold, utt)
    if steered is READ_BACK:
        return _which_way(ranked, intent, conf, utt, req, threshold)
    if steered is None and a_note_after_all(intent, utt):
        steered = "verification_note"
    if steered is not None:
        intent, conf = steered, max(conf, threshold)
    if (asked := _in_band(intent, conf, utt, req, threshold)) is not None:
        return asked
    if conf < threshold:
        return _nothing(conf, intent, NOT_UNDERSTOOD)
    acted = _acted_on(ranked, intent, conf, steered is None, utt, req, threshold)
    if isinstance(acted, Correction):
        return acted
    intent, out, still_close = acted
    close_call = close_call and still_close
    if (
        close_call
        and steered is None
        and out.kind is not CorrectionKind.not_understood
        and reads_as(other, intent, utt, req)
    ):
        return read_back(out, conf, intent)  # two readings this close: ask which
    return out


def _nothing(conf: float, intent: str, message: str) -> Correction:
    return Correction(
        kind=CorrectionKind.not_understood, confidence=conf, intent=intent, message=message
    )


def _rule(intent: str, utt: str, req: ParseRequest) -> Correction:
    """A reading that always has its slots (a containment rule)."""
    out = build(intent, utt, req)
    assert isinstance(out, Correction)
    return out


def _which_way(
    ranked: list[tuple[str, float]],
    intent: str,
    conf: float,
    utt: str,
    req: ParseRequest,
    threshold: float,
) -> Correction:
    """A containment sentence that points both ways or nowhere: asked which way, unless it has
    no word of how far in and another reading close behind has its words ("don't pick the
    banana until the basket is nearly full")."""
    if not mentions_containment(utt) and not PARTLY_IN.search(utt.lower()):
        alt = runner_up(ranked, True, utt, req, threshold)
        if alt is not None:
            alt_intent, out = alt
            if isinstance(out, Guessed):  # its object came from the ALERT: asked back
                return read_back(out.correction, conf, alt_intent)
            if alt_intent not in ("verification_note", "sorting_rule", *CONTAINMENT_INTENTS):
                out.confidence, out.intent = conf, alt_intent
                return out
    return _nothing(conf, intent, WHICH_WAY)


def _in_band(
    intent: str, conf: float, utt: str, req: ParseRequest, threshold: float
) -> Correction | None:
    """Close to understood, with the intent's words: the best reading read back instead of
    guessing; None when the sentence is not in the band or the reading lacks its slots."""
    cue = CUES.get(intent)
    if not (
        threshold - READ_BACK_BAND <= conf < threshold
        and cue is not None
        and cue.search(utt.lower())
    ):
        return None
    built = build(intent, utt, req)
    if isinstance(built, Refused):
        return None
    guess = built.correction if isinstance(built, Guessed) else built
    if guess.kind is not CorrectionKind.not_understood:
        return read_back(guess, conf, intent)
    return None


def _acted_on(
    ranked: list[tuple[str, float]],
    intent: str,
    conf: float,
    free: bool,
    utt: str,
    req: ParseRequest,
    threshold: float,
) -> Correction | tuple[str, Correction, bool]:
    """The understood reading: a final answer (refused, or its object guessed and asked back),
    or (intent, correction, whether another reading may still be as close)."""
    built = build(intent, utt, req)
    still_close = True
    if isinstance(built, Refused):
        # the best reading lacks its slots ("tighter grasp" has no depth direction): a
        # runner-up close behind whose cue words are there and whose slots are found
        alt = runner_up(ranked, free, utt, req, threshold)
        if alt is None:
            return _nothing(conf, intent, built.message)
        if isinstance(alt[1], Guessed):  # asked back as the best reading
            return read_back(alt[1].correction, conf, intent)
        intent, built = alt[0], alt[1]
        still_close = False  # the best reading was refused: no two readings remain
    if isinstance(built, Guessed):  # the object came from the ALERT, not the sentence: ask
        return read_back(built.correction, conf, intent)
    out = built
    first = out.entries[0].correction if out.entries else None
    if isinstance(first, CriterionEdit) and first.note:
        intent = "verification_note"
    out.confidence, out.intent = conf, intent
    if intent == "verification_note" and NOTE_STATE.search(utt.lower()):
        still_close = False  # how an object must lie: a note, whatever else it resembles
    return intent, out, still_close


def runner_up(
    ranked: list[tuple[str, float]], free: bool, utt: str, req: ParseRequest, threshold: float
) -> tuple[str, Correction | Guessed] | None:
    """The next intent within ``RUNNER_UP_MARGIN`` of the best that the sentence's cue words
    point at and whose slots it fills (or whose object it guesses: the search ends there);
    None when there is none (or the containment steering chose the intent)."""
    if not free:
        return None
    best = ranked[0][1]
    low = utt.lower()
    for alt, score in ranked[1:]:
        if best - score > RUNNER_UP_MARGIN or score < threshold:
            break
        if alt in CONTAINMENT_INTENTS:  # containment goes by its polarity words
            pol = containment_polarity(utt)
            if pol is None or not mentions_containment(utt) or "reset" in low:
                continue
            way = "relax_collection" if pol == "relax" else "tighten_collection"
            return way, _rule(way, utt, req)
        cue = SORTING_CUE if alt == "sorting_rule" else CUES.get(alt)
        if alt in ("chatter", "undo") or cue is None or not cue.search(low):
            continue
        built = build(alt, utt, req)
        if not isinstance(built, Refused):
            return alt, built
    return None


def reads_as(intent: str, best: str, utt: str, req: ParseRequest) -> bool:
    """Whether the sentence makes a correction read as ``intent`` too (its slots found, or its
    object taken from the ALERT), as well as it reads as ``best``."""
    if intent in ("", "chatter"):
        return False
    low = utt.lower()
    mine, theirs = CUES.get(best), CUES.get(intent)
    if (theirs is not None and not theirs.search(low)) or (
        theirs is None and mine is not None and mine.search(low)
    ):
        # the sentence has none of the other reading's words ("gourd -> veg basket" says
        # nothing of how far in), or only the best one's ("so high" is a depth word)
        return False
    built = build(intent, utt, req)
    if isinstance(built, Guessed):
        return True
    if isinstance(built, Refused):
        return False
    first = built.entries[0].correction if built.entries else None
    if isinstance(first, CriterionEdit) and first.note and intent != "verification_note":
        return False  # the sentence reads as a note, not as this intent
    return built.kind is not CorrectionKind.not_understood
