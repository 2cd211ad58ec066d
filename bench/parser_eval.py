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
    ArmChoice,
    Correction,
    CorrectionContext,
    CorrectionKind,
    CriterionEdit,
    DepthOffset,
    Grip,
    Nudge,
    ParseRequest,
    Priority,
    RetryLimit,
    SegmentationPrompt,
    SettleTime,
    Skip,
    Speed,
)
from schemas.sim import Arm
from z2s.taxonomy import CATEGORIES

__all__ = ["EVAL_PATH", "Outcome", "Parses", "load_meanings", "score", "score_sentence"]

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


def load_meanings(path: Path = EVAL_PATH) -> list[dict[str, Any]]:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    return list(data["meanings"])


def _context(ctx: dict[str, Any] | None) -> CorrectionContext:
    ctx = ctx or {}
    return CorrectionContext(
        phase=ctx.get("phase"),
        reasons=list(ctx.get("reasons", [])),
        objects=list(CATEGORIES),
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
            return abs(got.seconds - float(want["seconds"])) < 1e-6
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


def _intent(kind: str, entries: Sequence[str]) -> str:
    return kind if not entries else f"{kind}:{'+'.join(sorted(entries))}"


def score_sentence(parser: Parses, meaning: dict[str, Any], sentence: str) -> Outcome:
    expect = meaning["expect"]
    want_entries: list[dict[str, Any]] = list(expect.get("entries", []))
    c = parser.parse(ParseRequest(utterance=sentence, context=_context(meaning.get("context"))))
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


def score(parser: Parses, meanings: list[dict[str, Any]] | None = None) -> list[Outcome]:
    """Every sentence of every meaning."""
    return [
        score_sentence(parser, m, s)
        for m in (meanings if meanings is not None else load_meanings())
        for s in m["phrasings"]
    ]
