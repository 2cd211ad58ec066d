"""Scoring of the correction parser on ``tests/data/parser_eval.yaml``: per sentence, whether
the intent (which corrections, persistent or one-shot) and the slots came out as meant, whether
a stored rule says the opposite of the sentence (a polarity inversion), and whether anything
was stored that the sentence did not mean. See the file's header for its format."""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import yaml

from schemas.memory import (
    Adjustment,
    ArmChoice,
    Correction,
    CorrectionContext,
    CorrectionKind,
    CriterionEdit,
    DepthOffset,
    Grip,
    MemoryEntry,
    Nudge,
    ParseRequest,
    Priority,
    RetryLimit,
    SegmentationPrompt,
    SettleTime,
    Skip,
    Speed,
    Trigger,
)
from schemas.sim import Arm
from services.correction.corpus import split_of
from z2s.taxonomy import CATEGORIES

__all__ = [
    "EVAL_PATH",
    "Outcome",
    "Parses",
    "load_corpus",
    "load_meanings",
    "memory_entries",
    "score",
    "score_sentence",
]

EVAL_PATH = Path(__file__).resolve().parents[1] / "tests" / "data" / "parser_eval.yaml"
DEFAULT_RANK = 50


class Parses(Protocol):
    def parse(self, req: ParseRequest) -> Correction: ...


@dataclass(frozen=True, slots=True)
class Outcome:
    meaning: str
    split: str
    sentence: str
    expected: str  # the expected intent, e.g. "persistent:depth_offset"
    got: str
    intent_ok: bool
    slots_ok: bool
    read_back: bool  # asked back instead of acting (nothing stored)
    inverted: bool  # a rule or fix that says the opposite of the sentence
    stored_wrong: bool  # a persistent rule stored that the sentence did not mean


CORPUS_PATH = EVAL_PATH.parent / "corpus"


def load_meanings(path: Path = EVAL_PATH) -> list[dict[str, Any]]:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    return list(data["meanings"])


def load_corpus(path: Path = CORPUS_PATH) -> list[dict[str, Any]]:
    """The correction corpus's meanings, each with its split from ``split.yaml``."""
    splits = split_of(path)
    out: list[dict[str, Any]] = []
    for f in sorted(path.glob("*.yaml")):
        if f.name != "split.yaml":
            for m in yaml.safe_load(f.read_text(encoding="utf-8"))["meanings"]:
                out.append({**m, "split": splits.get(m["id"], "unsplit"), "corpus": True})
    return out


def _context(ctx: dict[str, Any] | None, scene: bool = False) -> CorrectionContext:
    """The ALERT of a meaning; the older file's ALERTs name no scene (every category is in it),
    the corpus's name the objects of the phase's tasks (``scene``)."""
    ctx = ctx or {}
    return CorrectionContext(
        phase=ctx.get("phase"),
        reasons=list(ctx.get("reasons", [])),
        objects=list(ctx.get("objects") or CATEGORIES) if scene else list(CATEGORIES),
        containers=list(ctx.get("containers", ["basket"])),
        arms={k: Arm(v) for k, v in ctx.get("arms", {}).items()},
    )


def _got(c: Correction) -> list[tuple[Any, list[str]]]:
    """What the reading acts on: (adjustment, trigger objects) per entry or one-shot fix."""
    if c.kind is CorrectionKind.persistent:
        return [(e.correction, sorted(e.trigger.objects)) for e in c.entries]
    if c.kind is CorrectionKind.one_shot:
        return [(a, sorted(getattr(a, "objects", []) or [])) for a in c.one_shot]
    return []


def _sign(v: float) -> int:
    return (v > 0) - (v < 0)


def _slots_match(want: dict[str, Any], got: Any, objects: list[str]) -> bool:
    if want["kind"] != got.kind:
        return False
    if "objects" in want and sorted(want["objects"]) != objects:
        return False
    match got:
        case CriterionEdit():
            if "phase" in want and want["phase"] != got.phase:
                return False
            if "containment" in want and (got.containment or "") != want["containment"]:
                return False
            if "reset_mode" in want and (got.reset_mode or "") != want["reset_mode"]:
                return False
            if "assignments" in want and dict(got.assignments) != want["assignments"]:
                return False
            return not want.get("note") or bool(got.note)
        case DepthOffset():
            if "sign" in want and _sign(got.offset_m) != want["sign"]:
                return False
            return "offset_m" not in want or abs(abs(got.offset_m) - want["offset_m"]) < 1e-3
        case Grip():
            return bool(got.grip == want["grip"])
        case ArmChoice():
            return bool(got.arm.value == want["arm"])
        case Skip():
            return True
        case Priority():
            order = "first" if got.rank < DEFAULT_RANK else "last"
            return bool(order == want["order"])
        case RetryLimit():
            return bool(got.limit == want["limit"])
        case SettleTime():
            return "seconds" not in want or abs(got.seconds - float(want["seconds"])) < 1e-6
        case SegmentationPrompt():
            return all(w in got.prompt.lower() for w in want.get("words", []))
        case Speed():
            if "slower" in want and (got.scale < 1.0) != want["slower"]:
                return False
            return "near" not in want or got.near == want["near"]
        case Nudge():
            for axis, v in (("dx", got.dx_m), ("dy", got.dy_m)):
                if axis in want and _sign(v) != want[axis]:
                    return False
            return True
    return True  # physical_reset: no slots


def _opposite(want: dict[str, Any], got: Any) -> bool:
    """The same kind of correction saying the opposite of what was meant."""
    if want["kind"] != got.kind:
        return False
    match got:
        case CriterionEdit():
            if "containment" in want and got.containment is not None:
                return bool(got.containment != want["containment"])
            if "reset_mode" in want and got.reset_mode is not None:
                strict = {"exact_positions"}
                return (got.reset_mode in strict) != (want["reset_mode"] in strict)
            return False
        case DepthOffset():
            return "sign" in want and _sign(got.offset_m) == -want["sign"]
        case Grip():
            return bool(got.grip != want["grip"])
        case ArmChoice():
            return bool(got.arm.value != want["arm"])
        case Priority():
            return bool(("first" if got.rank < DEFAULT_RANK else "last") != want["order"])
        case Speed():
            return "slower" in want and (got.scale < 1.0) != want["slower"]
        case Nudge():
            return any(
                axis in want and _sign(v) == -want[axis]
                for axis, v in (("dx", got.dx_m), ("dy", got.dy_m))
            )
    return False


def memory_entries(memory: list[dict[str, Any]]) -> list[MemoryEntry]:
    """The active rules a meaning lists under ``memory``, as Corrective Memory holds them."""
    return [_memory_entry(m) for m in memory]


def _memory_entry(m: dict[str, Any]) -> MemoryEntry:
    kind = m["kind"]
    adj: Adjustment
    if kind == "criterion":
        adj = CriterionEdit(
            phase=m.get("phase", "collect"),
            containment=m.get("containment"),
            reset_mode=m.get("reset_mode"),
            assignments=m.get("assignments", {}),
            note="a note" if m.get("note") else None,
        )
    else:
        make: dict[str, Any] = {
            "depth_offset": lambda: DepthOffset(
                offset_m=float(m.get("offset_m", 0.01)) * (1 if int(m.get("sign", 1)) > 0 else -1)
            ),
            "grip": lambda: Grip(grip=m["grip"]),
            "arm": lambda: ArmChoice(arm=Arm(m["arm"])),
            "skip": Skip,
            "priority": lambda: Priority(rank=0 if m.get("order") == "first" else 99),
            "retry_limit": lambda: RetryLimit(limit=int(m.get("limit", 3))),
            "settle_time": lambda: SettleTime(seconds=float(m.get("seconds", 2.0))),
            "speed": lambda: Speed(scale=0.5 if m.get("slower", True) else 1.0, near=m.get("near")),
            "segmentation_prompt": lambda: SegmentationPrompt(
                prompt=" ".join(m.get("words", ["object"]))
            ),
        }
        adj = make[kind]()
    return MemoryEntry(
        id=m["id"],
        group="",
        trigger=Trigger(objects=list(m.get("objects", []))),
        correction=adj,
        scope="",
        source_utterance=f"(rule {m['id']})",
        created="2026-01-01T00:00:00Z",
    )


def _intent(kind: str, entries: Sequence[str]) -> str:
    return kind if not entries else f"{kind}:{'+'.join(sorted(entries))}"


def score_sentence(parser: Parses, meaning: dict[str, Any], sentence: str) -> Outcome:
    expect = meaning["expect"]
    want_entries: list[dict[str, Any]] = list(expect.get("entries", []))
    memory = memory_entries(meaning.get("memory") or [])
    ctx = _context(meaning.get("context"), scene=meaning.get("corpus", False))
    req = ParseRequest(utterance=sentence, context=ctx, memory=memory)
    c = parser.parse(req)
    if expect["kind"] == "take_back":
        return _score_take_back(meaning, sentence, c)
    got = _got(c)
    expected = _intent(expect["kind"], [w["kind"] for w in want_entries])
    got_intent = _intent(c.kind.value, [g.kind for g, _ in got])
    intent_ok = got_intent == expected
    if expect["kind"] == "not_understood":  # a refusal and a read-back both store nothing
        intent_ok = c.kind in (CorrectionKind.not_understood, CorrectionKind.read_back)
    slots_ok = intent_ok and (
        not want_entries
        or (
            len(got) == len(want_entries)
            and any(
                all(_slots_match(w, g, o) for w, (g, o) in zip(want_entries, perm, strict=True))
                for perm in itertools.permutations(got)
            )
        )
    )
    # the opposite of what was meant, about the same objects ("the plate deeper and the
    # avocado higher" stores a deeper and a higher rule, neither inverted)
    inverted = any(
        _opposite(w, g) and ("objects" not in w or sorted(w["objects"]) == o)
        for w in want_entries
        for g, o in got
    )
    stored = c.kind is CorrectionKind.persistent
    return Outcome(
        meaning=meaning["id"],
        split=meaning["split"],
        sentence=sentence,
        expected=expected,
        got=got_intent,
        intent_ok=intent_ok,
        slots_ok=slots_ok,
        read_back=c.kind is CorrectionKind.read_back,
        inverted=inverted,
        stored_wrong=stored and not slots_ok,
    )


def _score_take_back(meaning: dict[str, Any], sentence: str, c: Correction) -> Outcome:
    """Taking a rule back: exactly the meant entries deactivated and nothing added; or, where
    two match, nothing changed (the reader asks)."""
    expect = meaning["expect"]
    gone = sorted(e.id for e in c.edits if e.active is False)
    changed = bool(c.entries or c.one_shot or c.edits) and c.kind in (
        CorrectionKind.persistent,
        CorrectionKind.one_shot,
    )
    if expect.get("ask"):
        ok = not changed
    else:
        ok = changed and gone == sorted(expect.get("deactivates", [])) and not c.entries
    return Outcome(
        meaning=meaning["id"],
        split=meaning.get("split", ""),
        sentence=sentence,
        expected="take_back",
        got="take_back" if c.edits else c.kind.value,
        intent_ok=ok or (bool(c.edits) and not c.entries),
        slots_ok=ok,
        read_back=c.kind is CorrectionKind.read_back,
        inverted=False,
        stored_wrong=changed and not ok,
    )


def score(parser: Parses, meanings: list[dict[str, Any]] | None = None) -> list[Outcome]:
    """Every sentence of every meaning."""
    return [
        score_sentence(parser, m, s)
        for m in (meanings if meanings is not None else load_meanings())
        for s in m["phrasings"]
    ]
