"""The labelled operator sentences the reader learns from and is measured on.

Two sources, one format (``tests/data/corpus/README.md``): the correction corpus
(``tests/data/corpus/*.yaml``, split by meaning in ``split.yaml``) and the older evaluation file
``tests/data/parser_eval.yaml`` (its ``tune`` meanings train, its ``eval`` meanings are the rule
parser's held-out split). From an expected reading this module derives the labels the network
learns: the acts a sentence makes, whether it is for this round only, and each object mention's
act.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from services.correction.acts import NO_ACT, act_of_entry
from services.correction.mentions import object_mentions

__all__ = ["CORPUS", "OLD_EVAL", "Example", "load_examples", "split_of"]

ROOT = Path(__file__).resolve().parents[2]
CORPUS = ROOT / "tests" / "data" / "corpus"
OLD_EVAL = ROOT / "tests" / "data" / "parser_eval.yaml"


@dataclass(frozen=True, slots=True)
class Example:
    meaning: str
    source: str  # the file's stem
    split: str  # train | eval | old_eval
    text: str
    context: dict[str, Any]
    memory: list[dict[str, Any]]
    expect: dict[str, Any]
    acts: frozenset[str] = field(default_factory=frozenset)
    once: bool = False
    tags: tuple[tuple[int, int, str], ...] = ()  # (start, end, act or NO_ACT) per mention


def _said_arm(text: str, arm: str) -> bool:
    return re.search(rf"\b{arm}\b", text.lower()) is not None


def _entry_act(entry: dict[str, Any], text: str, context: dict[str, Any]) -> str:
    act = act_of_entry(entry)
    if act in ("arm_left", "arm_right"):
        arm = act.removeprefix("arm_")
        used = {context.get("arms", {}).get(o) for o in entry.get("objects", [])}
        other = "left" if arm == "right" else "right"
        if other in used and not _said_arm(text, arm):
            return "arm_other"  # "let the other arm take it"
    return act


def _entry_acts(entry: dict[str, Any], text: str, context: dict[str, Any]) -> list[str]:
    """A nudge both sideways and away is two acts of one fix."""
    if entry["kind"] == "nudge" and entry.get("dx") and entry.get("dy"):
        return [act_of_entry({**entry, "dy": 0}), act_of_entry({**entry, "dx": 0})]
    return [_entry_act(entry, text, context)]


def _labels(
    text: str, context: dict[str, Any], memory: list[dict[str, Any]], expect: dict[str, Any]
) -> tuple[frozenset[str], bool, tuple[tuple[int, int, str], ...]]:
    entries: list[dict[str, Any]] = list(expect.get("entries", []))
    acts: set[str] = set()
    if expect["kind"] == "take_back":
        acts.add("take_back")
        gone = set(expect.get("deactivates", []))
        entries = [m for m in memory if m.get("id") in gone]
    target: dict[str, str] = {}
    for e in entries:
        for act in _entry_acts(e, text, context):
            acts.add(act)
            for o in e.get("objects", []):
                target.setdefault(o, act)
    tags = tuple((m.start, m.end, target.get(m.name, NO_ACT)) for m in object_mentions(text))
    return frozenset(acts), expect["kind"] == "one_shot", tags


def _examples(meanings: list[dict[str, Any]], source: str, splits: dict[str, str]) -> list[Example]:
    out: list[Example] = []
    for m in meanings:
        split = splits.get(m["id"], m.get("split", "unsplit"))
        split = (
            {"tune": "train", "eval": "old_eval"}.get(split, split) if source == "old" else split
        )
        ctx, memory, expect = m.get("context") or {}, m.get("memory") or [], m["expect"]
        for text in m["phrasings"]:
            acts, once, tags = _labels(str(text), ctx, memory, expect)
            out.append(
                Example(m["id"], source, split, str(text), ctx, memory, expect, acts, once, tags)
            )
    return out


def split_of(corpus: Path = CORPUS) -> dict[str, str]:
    """Each meaning's split, from ``split.yaml`` (a meaning it lacks is in no split)."""
    path = corpus / "split.yaml"
    data = yaml.safe_load(path.read_text(encoding="utf-8")) if path.exists() else None
    return {i: name for name, ids in ((data or {}).get("splits") or {}).items() for i in ids}


def load_examples(corpus: Path = CORPUS, old: Path | None = OLD_EVAL) -> list[Example]:
    """Every sentence of the corpus (with its split) and of the older evaluation file."""
    splits = split_of(corpus)
    out: list[Example] = []
    for path in sorted(corpus.glob("*.yaml")):
        if path.name == "split.yaml":
            continue
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        out += _examples(list(data["meanings"]), path.stem, splits)
    if old is not None:
        out += _examples(list(yaml.safe_load(old.read_text("utf-8"))["meanings"]), "old", {})
    return out
