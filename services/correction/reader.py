"""The learned reader: an operator sentence -> a Correction, with the decisions learned.

Which acts a sentence makes, whether it is for this round only, and which named object each act
is about come from the trained network (``model.py``); numbers, units, names and containers from
the extractors; the ALERT being answered says what "it" is. A reading the network is unsure of
is read back, never stored (``ReadingPolicy``), and a rule taken back is found among the active
entries by the act it is and the objects it names; when two match, the reader asks which.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from schemas.criteria import Containment, ResetMode
from schemas.memory import (
    Adjustment,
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
    MemoryEntry,
    NewEntry,
    Nudge,
    OneShot,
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
from schemas.sim import Arm
from services.correction.acts import ACTS, EXCLUSIVE, NO_ACT, act_of
from services.correction.crosscheck import contradicted
from services.correction.mentions import Mention, containers_named, object_mentions
from services.correction.model import (
    Reader,
    TokenEncoder,
    load_reader,
    model_text,
    token_encoder,
)
from services.correction.slots import attempts, extract_length_m, seconds, speed_scale
from z2s.taxonomy import sorting_basket
from z2s.words import describe_rule

__all__ = ["LearnedReader", "ReadingPolicy"]

PRONOUN = re.compile(r"\b(it|its|it's|that one|this one|them|they|those|these|that|this)\b")
# a question asks about the cell; a suggestion put as one ("why not go deeper?") does not
QUESTION = re.compile(
    r"^\s*(?:what|what's|whats|how|when|where|which|who|is there|are there|do you|does|did|"
    r"are you|is it|why(?! not| don'?t))\b"
)
EVERY = re.compile(r"\b(everything|every\w*|all|anything|any object|each|whatever)\b")
EVERYWHERE = re.compile(
    r"\b(?:everywhere|whole (?:way|motion|move|time|run)|all the time|general\w*|overall|"
    r"not (?:just|only) (?:near|at|by|around|close to|next to))\b"
)
ONCE_KINDS = {"depth_offset", "arm", "nudge", "physical_reset"}
DEFAULT_DEPTH_M = 0.01
DEFAULT_NUDGE_M = 0.01
DEFAULT_SETTLE_S = 2.0
RANK = {"prio_first": 0, "prio_last": 99}


@dataclass(frozen=True, slots=True)
class ReadingPolicy:
    """When a reading is acted on. An act is made at ``accept`` or above; of acts that say
    opposite things, the likelier is made unless each has objects of its own ("go easy on the
    avocado and grip the pepper harder"). The reading is read back, not acted on, when an act
    made is below ``sure`` or one not made is above ``doubt``."""

    accept: float = 0.5
    doubt: float = 0.3
    sure: float = 0.7

    def acts(self, probs: dict[str, float], targets: dict[str, list[str]]) -> list[str]:
        made = {a for a, p in probs.items() if p >= self.accept}
        for group in EXCLUSIVE:
            rivals = sorted(made & group, key=lambda a: -probs[a])
            own = [set(targets.get(a, [])) for a in rivals]
            apart = all(o for o in own) and sum(map(len, own)) == len(set().union(*own))
            if len(rivals) > 1 and not apart:
                made -= set(rivals[1:])
        return sorted(made, key=_order)

    def unsure(self, probs: dict[str, float], made: list[str]) -> bool:
        return any((p < self.sure) if a in made else (p > self.doubt) for a, p in probs.items())


class _Ask(Exception):
    pass


@dataclass(slots=True)
class _Sentence:
    text: str
    ctx: CorrectionContext
    memory: list[MemoryEntry]
    mentions: list[Mention]
    targets: dict[str, list[str]]  # act -> the objects tagged as its targets


class LearnedReader:
    """Reads a sentence with the trained network; the ``Parses`` protocol of the bench."""

    def __init__(
        self,
        reader: Reader | None = None,
        encoder: TokenEncoder | None = None,
        policy: ReadingPolicy | None = None,
    ) -> None:
        self.reader = reader or load_reader()
        self.encoder = encoder or token_encoder()
        self.policy = policy or ReadingPolicy()

    def parse(self, req: ParseRequest) -> Correction:
        text = req.utterance.strip()
        ctx = req.context
        shown, shift = model_text(text, {"phase": ctx.phase})
        enc = self.encoder.encode([shown])[0]
        mentions = object_mentions(text)
        r = self.reader.read(enc, [(m.start + shift, m.end + shift) for m in mentions])
        targets: dict[str, list[str]] = {}
        for m, tags in zip(mentions, r.tags, strict=True):
            best = max(tags, key=lambda t: tags[t])
            if best != NO_ACT and m.name not in targets.get(best, []):
                targets.setdefault(best, []).append(m.name)
        acts = self.policy.acts(r.acts, targets)
        s = _Sentence(text, ctx, list(req.memory), mentions, targets)
        try:
            c = self._correction(s, acts, r.once >= self.policy.accept)
        except _Ask as q:
            return Correction(kind=CorrectionKind.not_understood, message=str(q), intent="ask")
        confidence = min([r.acts[a] for a in acts] or [1 - max(r.acts.values())])
        c = c.model_copy(update={"confidence": confidence, "intent": "+".join(acts)})
        acting = c.kind in (CorrectionKind.persistent, CorrectionKind.one_shot)
        if acting and (
            self.policy.unsure(r.acts, acts)
            or any(a not in acts for a in targets)  # the heads disagree on what it asks
            or _unbound(acts, targets)
            or (QUESTION.match(text.lower()) and not c.edits)  # "how long is the pause?"
            or _already(c, s.memory)
            or (contradicted(acts, text) and not c.edits)  # the polarity words disagree
        ):
            return _read_back(c)
        return c

    def _correction(self, s: _Sentence, acts: list[str], once: bool) -> Correction:
        if "take_back" in acts:
            return _take_back(s, [a for a in acts if a != "take_back"])
        if not acts:
            return Correction(
                kind=CorrectionKind.not_understood,
                message="Nothing was changed: that did not read as a correction. "
                "Please say what the cell should do differently.",
            )
        entries: list[NewEntry] = []
        fixes: list[OneShot] = []
        nudges = [a for a in acts if ACTS[a].kind == "nudge"]
        for act in acts:
            if act in nudges[1:]:
                continue
            if act in nudges:
                fixes.append(_nudge(s, nudges))
            elif act == "physical_reset":
                fixes.append(PhysicalIntervention())
            elif once and ACTS[act].kind in ONCE_KINDS:
                fixes.append(_once(s, act))
            elif once:
                raise _Ask(
                    "Nothing was changed: that can only be kept as a rule from now on, not for "
                    "this round alone. Say it again without 'this time' to store it."
                )
            elif act == "seg_prompt" and len(s.targets.get(act, [])) > 1:
                entries += _prompt_entries(s)
            else:
                entries.append(_entry(s, act))
        if entries and fixes:
            raise _Ask("Nothing was changed: please send the rule and the one-off fix apart.")
        if fixes:
            return Correction(
                kind=CorrectionKind.one_shot,
                one_shot=fixes,
                message="This round only: " + "; ".join(_said(f) for f in fixes) + ".",
            )
        return Correction(
            kind=CorrectionKind.persistent,
            entries=entries,
            message="Stored: "
            + "; ".join(_said(e.correction, e.trigger) for e in entries)
            + " (applies from the next round on).",
        )


def _order(act: str) -> int:
    return list(ACTS).index(act)


def _about(ctx: CorrectionContext) -> list[str]:
    """The objects the ALERT is about: those its reasons name, else the phase's tasks."""
    named = [o for o in ctx.objects if any(o in r.lower() for r in ctx.reasons)]
    return named or list(ctx.objects)


def _objects_of(s: _Sentence, act: str) -> list[str]:
    """The objects an act is about: those tagged for it; else, for a sentence that says "it"
    (or an object rule that names none), the one object of the ALERT; else every object."""
    if tagged := s.targets.get(act):
        return tagged
    if act in ("note", "reset_note"):  # a requirement is about the objects it names
        return sorted({m.name for m in s.mentions})
    low = s.text.lower()
    spec = ACTS[act]
    if spec.cell_wide and EVERY.search(low):
        return []
    if PRONOUN.search(low) or spec.takes_objects:
        about = _about(s.ctx)
        if len(about) == 1:
            return about
        said_it = PRONOUN.search(low) is not None and len(about) > 1
        if spec.takes_objects and (said_it or not spec.cell_wide):
            raise _Ask(f"Nothing was changed: which object is that about? ({_what(act)})")
    return []


def _entry(s: _Sentence, act: str) -> NewEntry:
    objs = _objects_of(s, act)
    adj, trigger = _adjustment(s, act, objs)
    return NewEntry(group=ACTS[act].group, trigger=trigger, correction=adj, scope=_what(act))


def _adjustment(s: _Sentence, act: str, objs: list[str]) -> tuple[Adjustment, Trigger]:
    low = s.text.lower()
    on = Trigger(objects=objs)
    if act in ("crit_partly", "crit_fully"):
        c = Containment.partly if act == "crit_partly" else Containment.fully
        return CriterionEdit(phase="collect", containment=c), Trigger(objects=objs, phase="collect")
    if act.startswith("reset_") and act != "reset_note":
        mode = ResetMode(act.removeprefix("reset_"))
        return CriterionEdit(phase="reset", reset_mode=mode), Trigger(phase="reset")
    if act in ("note", "reset_note"):
        phase = "reset" if act == "reset_note" else "collect"
        return CriterionEdit(phase=phase, note=s.text), Trigger(objects=objs, phase=phase)
    if act == "sorting":
        return _sorting(s, objs), Trigger(phase="collect")
    if act.startswith("depth_"):
        d = extract_length_m(low) or DEFAULT_DEPTH_M
        return DepthOffset(offset_m=d if act == "depth_deeper" else -d), on
    if act.startswith("grip_"):
        return Grip(grip="firm" if act == "grip_firm" else "gentle"), on
    if act.startswith("arm_"):
        return ArmChoice(arm=_arm(s, act, objs)), on
    if act == "skip":
        return Skip(), on
    if act in RANK:
        return Priority(rank=RANK[act]), on
    if act == "retry_limit":
        n = None if (said := attempts(low)) is None else int(said)
        if n is None or not 1 <= n <= 20:
            raise _Ask("Nothing was changed: how many attempts per phase (1 to 20)?")
        return RetryLimit(limit=n), Trigger()
    if act == "settle_time":
        secs = seconds(low)
        secs = DEFAULT_SETTLE_S if secs is None else secs
        if not 0 <= secs <= 10:
            raise _Ask(f"Refused: {secs:g} s of settling is outside 0..10 s. Nothing changed.")
        return SettleTime(seconds=secs), Trigger(phase=s.ctx.phase or None)
    if act.startswith("speed_"):
        scale = (speed_scale(low, "slower") or 0.5) if act == "speed_slower" else 1.0
        near = next(iter(containers_named(low, s.ctx.containers or ["basket"])), None)
        if EVERYWHERE.search(low):  # "slow down everywhere, not just near the basket"
            near = None
        return Speed(scale=min(scale, 1.0), near=near), Trigger()
    if act == "seg_prompt":
        if not objs:
            raise _Ask("Nothing was changed: which object does that describe?")
        return SegmentationPrompt(prompt=_prompt(s.text, objs[0])), Trigger(objects=objs[:1])
    raise _Ask(f"Nothing was changed: I cannot store {act!r} as a rule.")


def _sorting(s: _Sentence, objs: list[str]) -> CriterionEdit:
    said = containers_named(s.text, s.ctx.containers)
    if not objs:
        raise _Ask("Nothing was changed: which object goes into which container?")
    container = said[0] if said else None
    assign = {o: container or sorting_basket(o) for o in objs}
    return CriterionEdit(phase="collect", assignments=assign)


def _arm(s: _Sentence, act: str, objs: list[str]) -> Arm:
    if act == "arm_left":
        return Arm.left
    if act == "arm_right":
        return Arm.right
    used = {s.ctx.arms[o] for o in objs if o in s.ctx.arms}
    if len(used) != 1:
        raise _Ask("Nothing was changed: which arm, left or right?")
    return Arm.right if used.pop() is Arm.left else Arm.left


def _once(s: _Sentence, act: str) -> OneShot:
    objs = _objects_of(s, act)
    adj, _ = _adjustment(s, act, objs)
    if isinstance(adj, DepthOffset):
        return DepthOffsetOnce(offset_m=adj.offset_m, objects=objs)
    assert isinstance(adj, ArmChoice)
    return ArmChoiceOnce(arm=adj.arm, objects=objs)


def _nudge(s: _Sentence, acts: list[str]) -> Nudge:
    d = extract_length_m(s.text.lower()) or DEFAULT_NUDGE_M
    dx = d if "nudge_away" in acts else -d if "nudge_toward" in acts else 0.0
    dy = d if "nudge_left" in acts else -d if "nudge_right" in acts else 0.0
    objs = sorted({o for a in acts for o in s.targets.get(a, [])}) or _about_one(s.ctx)
    return Nudge(dx_m=dx, dy_m=dy, objects=objs)


def _about_one(ctx: CorrectionContext) -> list[str]:
    about = _about(ctx)
    return about if len(about) == 1 else []


_FILLER = re.compile(
    r"\b(it'?s|it is|that'?s|that is|this is|is|are|looks? like|called|the one|one|just|"
    r"please|pls|the|a|an|its|thing|object|you|missed|find|look for|try)\b"
)


def _prompt(text: str, obj: str) -> str:
    """The description to segment by: the sentence without its filler words."""
    words = _FILLER.sub(" ", re.sub(r"[^a-z\- ]", " ", text.lower()))
    phrase = " ".join(words.split())
    return phrase if obj.split("_")[0] in phrase else f"{phrase} {obj}".strip()


CLAUSE_BREAK = re.compile(r"[.;,]\s|\s(?:and|&|\+)\s|\s-\s")


def _prompt_entries(s: _Sentence) -> list[NewEntry]:
    """One description per object ("the star fruit is the yellow star and the chili is the
    small red one"): each object's prompt is the part of the sentence that names it alone."""
    out: list[NewEntry] = []
    parts = CLAUSE_BREAK.split(s.text)
    for obj in s.targets["seg_prompt"]:
        mine = [p for p in parts if {m.name for m in object_mentions(p)} == {obj}]
        if len(mine) != 1:
            raise _Ask(f"Nothing was changed: which words describe the {obj}?")
        prompt = SegmentationPrompt(prompt=_prompt(mine[0], obj))
        trigger = Trigger(objects=[obj])
        out.append(NewEntry(group="segmentation_prompts", trigger=trigger, correction=prompt))
    return out


def _take_back(s: _Sentence, acts: list[str]) -> Correction:
    """The active rules a sentence takes back: one per kind of rule it names ("forget the
    slowdown at the basket and stop skipping the grapes" takes back two), or the one active rule
    that matches what it names; it asks where one kind matches two rules."""
    active = [e for e in s.memory if e.active]
    named = {o for objs in s.targets.values() for o in objs} | {m.name for m in s.mentions}
    if not named and PRONOUN.search(s.text.lower()):  # "cancel the depth change for it"
        named = set(_about_one(s.ctx))
    kinds = list(dict.fromkeys(ACTS[a].kind for a in acts))
    pools = [[e for e in active if e.correction.kind == k] for k in kinds] if kinds else [active]
    gone: list[MemoryEntry] = []
    for pool in pools:
        candidates = _narrowed(pool, acts, named)
        if len(candidates) != 1:
            listed = "; ".join(_said(e.correction, e.trigger) for e in candidates)
            raise _Ask(
                "Nothing was changed: which rule should I take back? "
                + (f"These match: {listed}." if candidates else "No active rule matches that.")
            )
        gone += [e for e in candidates if e not in gone]
    said = "; ".join(f'{_said(e.correction, e.trigger)} ("{e.source_utterance}")' for e in gone)
    return Correction(
        kind=CorrectionKind.persistent,
        edits=[EntryEdit(id=e.id, active=False) for e in gone],
        message=f"Taken back: {said}; no longer applied.",
    )


def _narrowed(pool: list[MemoryEntry], acts: list[str], named: set[str]) -> list[MemoryEntry]:
    """Of the active rules of one kind, those meant: the kind's direction breaks a tie ("drop
    the deeper grasp" where a deeper and a higher rule are active), then the objects named."""
    same_way = [e for e in pool if act_of(e.correction) in acts]
    if len(pool) > 1 and len(same_way) == 1:
        return same_way
    if named and len(pool) > 1:
        return [e for e in pool if named & set(e.trigger.objects)] or pool
    return pool


def _unbound(acts: list[str], targets: dict[str, list[str]]) -> bool:
    """Whether a reading of several requests leaves one about objects with none while another
    has several ("hold the banana tighter and use the left arm for the plate" read as the left
    arm for both and a firm grip for every object): which object goes with which is unsure."""
    if len(acts) < 2:
        return False
    bare = any(ACTS[a].takes_objects and not targets.get(a) for a in acts)
    return bare and any(len(set(objs)) > 1 for objs in targets.values())


def _already(c: Correction, memory: list[MemoryEntry]) -> bool:
    """Whether every rule of a reading is one already in force (more likely a rule taken back,
    or a mis-reading, than a new one)."""
    if not c.entries:
        return False

    def key(adj: Adjustment, objs: list[str]) -> tuple[str, tuple[str, ...]]:
        return adj.model_dump_json(), tuple(sorted(objs))

    active = {key(e.correction, e.trigger.objects) for e in memory if e.active}
    return all(key(e.correction, e.trigger.objects) in active for e in c.entries)


def _read_back(c: Correction) -> Correction:
    said = c.message.removeprefix("Stored: ").removeprefix("This round only: ")
    if said.startswith("Taken back: "):  # 'Taken back: the left arm for the plate ("...") ...'
        gone = said.removeprefix("Taken back: ").removesuffix("; no longer applied.")
        said = "take back " + " and ".join(
            re.sub(r' \("[^"]*"\)$', "", g) for g in gone.split("; ")
        )
    return c.model_copy(
        update={
            "kind": CorrectionKind.read_back,
            "message": f"Did you mean: {said.rstrip('.')}? Answer yes, no, or rephrase.",
        }
    )


def _what(act: str) -> str:
    return act.replace("_", " ")


def _said(adj: Adjustment | OneShot, trigger: Trigger | None = None) -> str:
    """A change in plain words, with the objects it is for (a rule in the memory's words)."""
    match adj:
        case Nudge(dx_m=dx, dy_m=dy, objects=objs):
            whom = " and the ".join(objs) or "every object"
            return f"shift the grasp of the {whom} by ({dx * 100:+.0f}, {dy * 100:+.0f}) cm"
        case PhysicalIntervention():
            return "you reset the scene by hand; resuming"
        case DepthOffsetOnce(objects=objs) | ArmChoiceOnce(objects=objs):
            return describe_rule(adj, Trigger(objects=objs))
    return describe_rule(adj, trigger or Trigger())
