"""The intents' corrections: one fill function per intent (the rows of :data:`FILL`), each
reading its slots from the sentence and returning the correction, or :class:`Refused` with the
question to ask when a slot is missing or out of bounds, or :class:`Guessed` when the object
came from the ALERT instead of the sentence (to be asked back)."""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from schemas.criteria import Containment, ResetMode
from schemas.memory import (
    ArmChoice,
    ArmChoiceOnce,
    Correction,
    CorrectionContext,
    CorrectionKind,
    CriterionEdit,
    DepthOffset,
    DepthOffsetOnce,
    EntryEdit,
    Grip,
    NewEntry,
    Nudge,
    ParseRequest,
    PhysicalIntervention,
    Priority,
    RetryLimit,
    SegmentationPrompt,
    SettleTime,
    Skip,
    Speed,
    Trigger,
)
from schemas.retry import RETRY_LIMIT_MAX, RETRY_LIMIT_MIN
from schemas.workspace import GUARDS
from services.correction.lexicon import (
    ADMIRED,
    COMPARED,
    CONTAINER_NAMES,
    CUES,
    DEPTH_PLACE,
    EMPTIED,
    EVERYTHING,
    EXACT_WORDS,
    GROUPS,
    KIND_WORDS,
    LOOKS_ONLY,
    NOT_YET,
    NOTE_STATE,
    NUDGE_X,
    NUDGE_Y,
    OF_A_KIND,
    OF_AN_OBJECT,
    ONE_OUT,
    ONE_SHOT,
    RANKS,
    REQUIREMENT,
    SEGMENT_PHRASE,
    THE_REST,
    UNSEEN,
    VISUAL,
)
from services.correction.polarity import (
    depth_polarity,
    grip_polarity,
    reset_polarity,
    speed_polarity,
)
from services.correction.slots import (
    alert_objects,
    attempts,
    bare_name,
    container_negated,
    extract_length_m,
    last_rule,
    named_attributes,
    named_objects,
    names_container,
    other_arm,
    referred,
    said_arm,
    seconds,
    speed_scale,
    there,
)
from z2s.taxonomy import ATTRIBUTES, OBJECT_ATTRIBUTES, sorting_basket

__all__ = [
    "FILL",
    "NOT_UNDERSTOOD",
    "Built",
    "Guessed",
    "Refused",
    "Said",
    "build",
    "note",
    "slots_of",
]

NOT_UNDERSTOOD = "I did not understand that; please rephrase the correction."


@dataclass(frozen=True, slots=True)
class Refused:
    """No correction: what to ask the operator instead."""

    message: str


@dataclass(frozen=True, slots=True)
class Guessed:
    """A reading whose object the sentence did not name: the ALERT's, to be asked back."""

    correction: Correction


Built = Correction | Refused | Guessed


@dataclass(frozen=True, slots=True)
class Said:
    """What every intent reads from the sentence before its own slots."""

    utt: str
    req: ParseRequest
    low: str
    objs: list[str]  # the objects named, or the ALERT's that "it" points at
    alert: list[str]  # the one object the ALERT is about, or none
    one_shot: bool  # "this time": a fix for this round only
    group: str  # the memory group of the intent

    @property
    def ctx(self) -> CorrectionContext:
        return self.req.context


def slots_of(intent: str, utt: str, req: ParseRequest) -> Said:
    """The slots every intent reads, of the sentence ``utt`` read as ``intent``."""
    low = utt.lower()
    ctx = req.context
    objs = named_objects(utt, ctx.objects) or referred(low, ctx)
    # "hold the grapes the way you hold the plate but softer", "a lighter touch than the
    # gourd": the object compared with is not the one the rule is for
    compared = {o for m in COMPARED.finditer(low) for o in named_objects(m.group(1), objs)}
    objs = [o for o in objs if o not in compared] or objs
    # the one object the ALERT is about: what a sentence naming none means ("grip harder"
    # in answer to "the banana slipped out")
    named = alert_objects(ctx)
    alert = named if len(named) == 1 else []
    one_shot = bool(ONE_SHOT.search(low))
    return Said(utt, req, low, objs, alert, one_shot, GROUPS.get(intent, ""))


def build(intent: str, utt: str, req: ParseRequest) -> Built:
    """The correction ``intent`` makes of the sentence."""
    fill = FILL.get(intent)
    if fill is None:
        return Refused(NOT_UNDERSTOOD)
    return fill(slots_of(intent, utt, req))


def persistent(s: Said, trigger: Trigger, adj: object, scope: str, what: str) -> Correction:
    entry = NewEntry(group=s.group, trigger=trigger, correction=adj, scope=scope)
    return Correction(
        kind=CorrectionKind.persistent,
        entries=[entry],
        message=f"Stored: {what} (applies from the next round on).",
    )


def note(utt: str, req: ParseRequest) -> Correction | Refused:
    """A requirement outside the structured fields, appended in the operator's words to the
    verification prompt of the phase it concerns; refused when it states no requirement."""
    low = utt.lower()
    if not (REQUIREMENT.search(low) or NOTE_STATE.search(low)):
        return Refused(NOT_UNDERSTOOD)
    phase = "reset" if "reset" in low else req.context.phase or "collect"
    words = re.sub(r"^(also|and|please|oh)\s+", "", utt.strip().rstrip(".!"), flags=re.I)
    words = words[0].upper() + words[1:]
    entry = NewEntry(
        group="verification_prompts",
        trigger=Trigger(phase=phase),
        correction=CriterionEdit(phase=phase, note=words),
        scope=f"{phase} verification",
    )
    return Correction(
        kind=CorrectionKind.persistent,
        entries=[entry],
        message=f"Stored: the {phase} check also requires: {words} (from the next round on).",
    )


def _relax_collection(s: Said) -> Built:
    return persistent(
        s,
        Trigger(phase="collect"),
        CriterionEdit(phase="collect", containment=Containment.partly),
        "collection verification",
        "an object counts as inside if any part of it is inside",
    )


def _tighten_collection(s: Said) -> Built:
    return persistent(
        s,
        Trigger(phase="collect"),
        CriterionEdit(phase="collect", containment=Containment.fully),
        "collection verification",
        "objects must be entirely inside",
    )


def _relax_reset(s: Said) -> Built:
    utt, req, low = s.utt, s.req, s.low
    if reset_polarity(low) is None and NOTE_STATE.search(low) and REQUIREMENT.search(low):
        # "after the reset the chili should be lying flat": how the objects lie, no
        # word of where they go back to: a note for the reset check
        return note(utt, req)
    way = reset_polarity(low)
    if ONE_OUT.search(low):
        mode = ResetMode.any_outside
    elif way == "exact":
        mode = ResetMode.exact_positions
    elif way == "loose" or (not EXACT_WORDS.search(low) and EMPTIED.search(low)):
        mode = ResetMode.all_outside
    else:
        return Refused(
            "Nothing was changed. Should the reset put every object back exactly "
            "where it started, or is anywhere outside the container enough?"
        )
    what = {
        ResetMode.exact_positions: "every object back where it started",
        ResetMode.all_outside: "every object out of the container, anywhere",
        ResetMode.any_outside: "at least one object out of the container",
    }[mode]
    return persistent(
        s,
        Trigger(phase="reset"),
        CriterionEdit(phase="reset", reset_mode=mode),
        "reset verification",
        f"a reset succeeds with {what}",
    )


def _sorting_rule(s: Said) -> Built:
    low, ctx, objs = s.low, s.ctx, s.objs
    said = [c for c in ctx.containers if names_container(low, c)]
    # "the fruit basket, not the vegetable one": the one not negated
    meant = [c for c in said if not container_negated(low, c)]
    others = [c for c in ctx.containers if c not in said]
    if said and not meant and len(others) != 1:
        return Refused("Which container should it go into instead? Please name it.")
    # "the chili doesn't go with the fruit": the one container left
    containers = meant or (others if said else [])
    scene = ctx.objects or list(OBJECT_ATTRIBUTES)
    # the kinds the sentence names, the containers' own names left out ("anything
    # that is a vegetable goes to the vegetable basket")
    kinds = KIND_WORDS.findall(CONTAINER_NAMES.sub(" ", low))
    named_kinds = {"vegetable" if k.startswith("veg") else "fruit" for k in kinds}
    if not objs and named_kinds == {"fruit", "vegetable"}:
        assign = {o: sorting_basket(o) for o in scene}
    elif not objs and len(named_kinds) == 1 and len(containers) == 1:
        (kind,) = named_kinds
        assign = {o: containers[0] for o in scene if kind in OBJECT_ATTRIBUTES.get(o, ())}
    elif objs and containers:
        assign = dict.fromkeys(objs, containers[0])
    elif objs and all(sorting_basket(o) in ctx.containers for o in objs):
        # "the carambola is in the wrong basket": the basket of its kind
        assign = {o: sorting_basket(o) for o in objs}
    else:
        assign = {}
    if not assign:
        return Refused("Which object goes into which container? Please name both.")
    return persistent(
        s,
        Trigger(phase="collect"),
        CriterionEdit(phase="collect", assignments=assign),
        "collection verification",
        f"sorting: {assign}",
    )


def _segmentation_prompt(s: Said) -> Built:
    low, ctx, objs, alert = s.low, s.ctx, s.objs, s.alert
    objs = objs or alert  # "it's the yellow one", answering an ALERT about it
    said = [
        found.group(1).strip()
        for pattern in SEGMENT_PHRASE
        for found in re.finditer(pattern, low.rstrip(" .!"))
    ]
    # the first that describes a look and is not just an object's own name
    phrase = next(
        (d for d in said if VISUAL.search(d) and bare_name(d) not in OBJECT_ATTRIBUTES),
        "",
    )
    if not objs or not said:
        return Refused(
            "Which object, and how should I describe it? e.g. "
            "'the carambola is the yellow star fruit'."
        )
    if not phrase:  # "bananas are my favourite": no description
        return Refused(
            "Nothing was changed. To help find an object, describe how it looks, "
            "e.g. 'the carambola is the yellow star fruit'."
        )
    if ADMIRED.search(phrase) and not any(UNSEEN.search(r.lower()) for r in ctx.reasons):
        # "the plate is a nice shade of white": a remark, not help to find it
        return Refused(
            "Nothing was changed: that did not read as a correction. To help find "
            "an object, say how to tell it apart, e.g. 'the plate is the flat white "
            "disc'."
        )
    if LOOKS_ONLY.match(phrase):  # "green and bumpy": looks of the object named
        phrase = f"{phrase} {objs[0]}"
    return persistent(
        s,
        Trigger(objects=[objs[0]]),
        SegmentationPrompt(prompt=phrase),
        "segmentation prompt",
        f"segment the {objs[0]} as '{phrase}'",
    )


def _depth_offset(s: Said) -> Built:
    low, ctx, objs, alert, one_shot = s.low, s.ctx, s.objs, s.alert, s.one_shot
    depth_way = depth_polarity(low)
    if depth_way is None:
        return Refused(
            "Nothing was changed. Should the grasp go deeper or higher, and by "
            "how much? e.g. 'grasp the plate 1 cm deeper'."
        )
    d = extract_length_m(low) or 0.01
    d = d if depth_way == "deeper" else -d
    if abs(d) > GUARDS.depth_offset_abs_max_m:
        return Refused(
            f"Refused: a depth offset of {d * 100:.1f} cm exceeds the "
            f"workspace guard |offset| <= {GUARDS.depth_offset_abs_max_m * 100:.0f} cm."
        )
    attrs = named_attributes(low)
    if not objs and not attrs:
        objs = [o for o in ctx.objects if any(o in r for r in ctx.reasons)] or alert
    adj = DepthOffset(offset_m=d)
    if not one_shot and not objs and not attrs and OF_AN_OBJECT.search(low):
        # "go lower on it" with no one object the ALERT is about: which one?
        return Refused(
            f"Nothing was changed. Which object should the grasp go {depth_way} on? Please name it."
        )
    if one_shot or (not objs and not attrs):
        return Correction(
            kind=CorrectionKind.one_shot,
            one_shot=[DepthOffsetOnce(offset_m=d, objects=objs)],
            message=f"This round only: grasp {abs(d) * 100:.1f} cm "
            f"{'deeper' if d > 0 else 'higher'}.",
        )
    return persistent(
        s,
        Trigger(objects=objs, attributes=attrs),
        adj,
        "grasp phase",
        f"grasp {abs(d) * 100:.1f} cm {depth_way} for {objs or attrs}",
    )


def _verification_note(s: Said) -> Built:
    utt, req = s.utt, s.req
    return note(utt, req)


def _grip(s: Said) -> Built:
    utt, req, low, objs, alert = s.utt, s.req, s.low, s.objs, s.alert
    if not CUES["grip"].search(low) and grip_polarity(low) is None:
        # no word about the grip: a requirement on the result, not a grasp setting
        return note(utt, req)
    if grip_polarity(low, bare_verbs=False) is None and depth_polarity(low):
        # "you keep pinching air above the grape": where the fingers close, no strength
        return build("depth_offset", utt, req)
    how = grip_polarity(low)
    if how is None:
        return Refused(
            "Nothing was changed. Should the grasp be firmer or gentler, and on which object?"
        )
    attrs = [a for a in named_attributes(low) if a in ("soft", "deformable")] or []
    if not objs and not attrs:  # "grip the long ones harder": objects of a kind
        attrs = sorted({m.group(1) for m in OF_A_KIND.finditer(low)} & ATTRIBUTES)
    every = not objs and not attrs and bool(EVERYTHING.search(low))
    # no object said, none in the ALERT: soft ones for a gentler grip, every one
    # for a firmer (soft objects want no firmer grasp); a guess, asked back
    guessed = not objs and not attrs and not alert and not every
    if not objs and not attrs and not every:
        objs = alert
        attrs = [] if alert or how == "firm" else ["soft"]
    whom = objs or attrs or "every object"
    out = persistent(
        s,
        Trigger(objects=objs, attributes=attrs),
        Grip(grip=how),
        "grasp phase",
        f"{'gentler' if how == 'gentle' else 'firmer'} grasp for {whom}",
    )
    if guessed:
        return Guessed(out)
    return out


def _arm_selection(s: Said) -> Built:
    low, ctx, objs, alert, one_shot = s.low, s.ctx, s.objs, s.alert, s.one_shot
    named_arm = said_arm(low)
    arm = named_arm or other_arm(low, objs, ctx)
    if named_arm is None and arm is not None and not objs:
        # "use the other arm": other than the one the ALERT's object was tried with,
        # so that object is the one meant
        objs = alert
    if arm is None:
        return Refused("Which arm, left or right?")
    near = next(
        (c for c in [*ctx.containers, "basket", "box"] if f"near the {c.replace('_', ' ')}" in low),
        None,
    ) or there(low, ctx)
    if not objs and near is None:
        objs = alert
    if not objs and near is None:
        return Refused("For which objects should that arm be used?")
    if one_shot:
        return Correction(
            kind=CorrectionKind.one_shot,
            one_shot=[ArmChoiceOnce(arm=arm, objects=objs)],
            message=f"This round only: the {arm.value} arm.",
        )
    return persistent(
        s,
        Trigger(objects=objs, near=near),
        ArmChoice(arm=arm),
        "arm selection",
        f"the {arm.value} arm for {objs or 'objects near the ' + str(near)}",
    )


def _skip_object(s: Said) -> Built:
    low, objs, alert = s.low, s.objs, s.alert
    if not objs and not alert:
        return Refused("Which object should I skip?")
    if NOT_YET.search(low):
        return Refused("Should that object be picked last, or not at all?")
    return persistent(
        s,
        Trigger(objects=objs or alert),
        Skip(),
        "collection and reset",
        f"skip the {', '.join(objs or alert)}",
    )


def _priority(s: Said) -> Built:
    utt, low, ctx, objs, alert = s.utt, s.low, s.ctx, s.objs, s.alert
    if not objs and not alert:
        return Refused("Which object, and first or last?")
    if len(objs) > 1 and (order := re.search(r"\b(before|ahead of|after)\b", low)):
        # "do the banana before the grape": the one named before the word
        objs = named_objects(utt[: order.start()], ctx.objects) or objs
    rest = re.search(THE_REST + r"\s+(?:\w+\s+)?(before|ahead of|after)\b", low)
    if rest:  # "everything else before the plate": the plate last
        rank: int | None = 0 if rest.group(1) == "after" else 99
    else:
        rank = next((r for words, r in RANKS if words.search(low)), None)
    if rank is None:
        return Refused("Should that object be picked first or last?")
    return persistent(
        s,
        Trigger(objects=objs or alert),
        Priority(rank=rank),
        "task order",
        f"the {', '.join(objs or alert)} {'last' if rank else 'first'}",
    )


def _retry_limit(s: Said) -> Built:
    n = attempts(s.low)
    if n is None:
        return Refused("How many attempts per phase?")
    if not RETRY_LIMIT_MIN <= int(n) <= RETRY_LIMIT_MAX:
        return Refused(
            f"Refused: {int(n)} attempts is outside {RETRY_LIMIT_MIN}..{RETRY_LIMIT_MAX}."
        )
    return persistent(
        s, Trigger(), RetryLimit(limit=int(n)), "every phase", f"retry limit {int(n)}"
    )


def _nudge(s: Said) -> Built:
    low, objs = s.low, s.objs
    low = DEPTH_PLACE.sub(" ", low)  # "nearer the bottom of it": a depth, no shift
    d = extract_length_m(low) or 0.01
    if d > GUARDS.depth_offset_abs_max_m:
        return Refused(
            f"Refused: a nudge of {d * 100:.0f} cm exceeds "
            f"{GUARDS.depth_offset_abs_max_m * 100:.0f} cm."
        )
    dx = next((sign * d for words, sign in NUDGE_X if words.search(low)), 0.0)
    dy = next((sign * d for words, sign in NUDGE_Y if words.search(low)), 0.0)
    if dx == 0 and dy == 0:
        return Refused("Which way should I nudge it: left, right, forward or back?")
    return Correction(
        kind=CorrectionKind.one_shot,
        one_shot=[Nudge(dx_m=dx, dy_m=dy, objects=objs)],
        message=f"This round only: nudge by ({dx * 100:+.0f}, {dy * 100:+.0f}) cm.",
    )


def _settle_time(s: Said) -> Built:
    low, ctx = s.low, s.ctx
    secs = seconds(low)
    if secs is None:
        return Refused("How many seconds should the scene settle before the check?")
    if not 0 <= secs <= 10:
        return Refused(f"Refused: {secs:g} s of settling is outside 0..10 s.")
    phase = "reset" if "reset" in low else ctx.phase or "collect"
    return persistent(
        s,
        Trigger(phase=phase),
        SettleTime(seconds=secs),
        f"{phase} verification",
        f"wait {secs:g} s after the motion before the {phase} check",
    )


def _speed(s: Said) -> Built:
    low, ctx = s.low, s.ctx
    scale = speed_scale(low, speed_polarity(low))
    if scale is None:
        return Refused("Nothing was changed. Slower or faster, and how much?")
    if scale == 1.0 and re.search(
        r"\b(?:double|twice|triple|faster than (?:normal|usual)|max(?:imum)? speed)\b",
        low,
    ):
        return Refused(
            "Refused: the arm moves at its normal speed at most; near containers "
            "it can go slower, or back to normal. Nothing was changed."
        )
    near = next((c for c in ctx.containers if names_container(low, c)), None) or there(low, ctx)
    if near is None and re.search(r"\b(basket|box|container|bin)\b", low):
        near = ctx.containers[0] if len(ctx.containers) == 1 else None
    where = f"near the {near.replace('_', ' ')}" if near else "near objects"
    return persistent(
        s,
        Trigger(),
        Speed(scale=scale, near=near),
        "motion",
        f"move at {scale:.0%} speed {where}",
    )


def _undo(s: Said) -> Built:
    req, objs = s.req, s.objs
    last = last_rule(req.memory, objs)
    if last is None:
        return Refused("Nothing was changed: there is no stored rule to undo.")
    return Correction(
        kind=CorrectionKind.persistent,
        edits=[EntryEdit(id=last.id, active=False)],
        message=f'Undone: the rule "{last.source_utterance}" is now inactive; '
        "the cell behaves as before it.",
    )


def _physical_reset(s: Said) -> Built:
    return Correction(
        kind=CorrectionKind.one_shot,
        one_shot=[PhysicalIntervention()],
        message="Noted: you reset the scene by hand; resuming.",
    )


# what each intent fills in: one function per row, each reading its slots from the sentence
FILL: dict[str, Callable[[Said], Built]] = {
    "relax_collection": _relax_collection,
    "tighten_collection": _tighten_collection,
    "relax_reset": _relax_reset,
    "sorting_rule": _sorting_rule,
    "segmentation_prompt": _segmentation_prompt,
    "depth_offset": _depth_offset,
    "verification_note": _verification_note,
    "grip": _grip,
    "arm_selection": _arm_selection,
    "skip_object": _skip_object,
    "priority": _priority,
    "retry_limit": _retry_limit,
    "nudge": _nudge,
    "settle_time": _settle_time,
    "speed": _speed,
    "undo": _undo,
    "physical_reset": _physical_reset,
}
