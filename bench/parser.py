"""Correction parser: intent accuracy on the held-out phrasing files, parse latency, the
polarity sets (how often a containment sentence is stored as the opposite rule, target 0), and
the large evaluation of operator sentences (intent, slots, inversions, wrong rules stored)."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import yaml

from bench.harness import REPO, print_table
from bench.parser_eval import Outcome, Parses, load_corpus, load_meanings, score
from schemas.criteria import Containment
from schemas.memory import CorrectionContext, CorrectionKind, CriterionEdit, ParseRequest
from services.correction.parser import EmbeddedParser
from services.correction.reader import LearnedReader

CTX = CorrectionContext(
    objects=["banana", "grape", "pepper", "chili", "avocado", "gourd", "carambola", "plate"],
    containers=["basket"],
)


def _row(name: str, split: str, part: list[Outcome]) -> list[object]:
    n = len(part) or 1
    wrong = sum(o.stored_wrong for o in part)
    return [
        name,
        split,
        len(part),
        len({o.meaning for o in part}),
        f"{sum(o.intent_ok for o in part) / n:.1%}",
        f"{sum(o.slots_ok for o in part) / n:.1%}",
        sum(o.read_back for o in part),
        sum(o.inverted for o in part),
        f"{wrong} ({wrong / n:.1%})",
    ]


def corpus_tables(readers: dict[str, Parses]) -> None:
    """The meaning-disjoint evaluation: the corpus's eval meanings (never trained or tuned on)
    and the older file's eval meanings, for the learned reader and the rule parser alike."""
    corpus = [m for m in load_corpus() if m["split"] == "eval"]
    old = [m for m in load_meanings() if m["split"] == "eval"]
    rows = []
    kinds: dict[str, dict[str, list[bool]]] = {}
    for name, reader in readers.items():
        for split, meanings in (("corpus eval", corpus), ("parser_eval eval", old)):
            outcomes = score(reader, meanings)
            rows.append(_row(name, split, outcomes))
            if split == "corpus eval":
                for o in outcomes:
                    kinds.setdefault(o.expected, {}).setdefault(name, []).append(o.slots_ok)
    print_table(
        "Operator sentences of meanings never trained or tuned on (tests/data/corpus, split by"
        " meaning; tests/data/parser_eval.yaml's eval split)",
        [
            "reader",
            "split",
            "sentences",
            "meanings",
            "intent",
            "intent + slots (target >= 90 %)",
            "read back",
            "inversions (target 0)",
            "wrong rule stored (target <= 1 %)",
        ],
        rows,
    )
    print_table(
        "Corpus eval split by expected reading (intent + slots)",
        ["expected", *readers],
        [
            [k, *(f"{sum(v.get(r, []))}/{len(v.get(r, []))}" for r in readers)]
            for k, v in sorted(kinds.items())
        ],
    )


def main() -> None:
    parser = EmbeddedParser()
    corpus_tables({"learned reader": LearnedReader(), "rule parser (baseline)": parser})
    rows = []
    for name in ("held_out_phrasings.yaml", "held_out_phrasings_v2.yaml"):
        data = yaml.safe_load(Path(REPO, "tests", "data", name).read_text())
        ok = n = 0
        times = []
        for intent, xs in data.items():
            for x in xs:
                t = time.perf_counter()
                c = parser.parse(ParseRequest(utterance=x, context=CTX))
                times.append(time.perf_counter() - t)
                got = "not_understood" if c.kind is CorrectionKind.not_understood else c.intent
                ok += got == intent
                n += 1
        rows.append([name, f"{ok}/{n}", ok / n, float(np.median(times) * 1e3)])
    print_table(
        "Correction parser (embedded): intent accuracy on held-out phrasings",
        ["file", "correct", "accuracy", "median parse (ms)"],
        rows,
    )
    want_of = {"relax": Containment.partly, "tighten": Containment.fully, "unsure": None}
    rows = []
    for name in (
        "polarity_phrasings.yaml",
        "polarity_phrasings_v2.yaml",
        "polarity_phrasings_v3.yaml",
    ):
        data = yaml.safe_load(Path(REPO, "tests", "data", name).read_text())
        right = inverted = stored_wrong = n = 0
        for label, xs in data.items():
            for x in xs:
                c = parser.parse(ParseRequest(utterance=x, context=CTX))
                stored: Containment | None = next(
                    (
                        e.correction.containment
                        for e in c.entries
                        if isinstance(e.correction, CriterionEdit) and e.correction.containment
                    ),
                    None,
                )
                want = want_of[label]
                n += 1
                right += stored == want
                inverted += want is not None and stored is not None and stored != want
                stored_wrong += bool(c.entries) and stored != want
        rows.append([name, f"{right}/{n}", inverted, stored_wrong])
    print_table(
        "Containment polarity (relax / tighten / unsure; polarity_phrasings_v3 is held out)",
        ["file", "stored as meant", "inversions (target 0)", "stored a wrong rule (target 0)"],
        rows,
    )

    outcomes = score(parser)
    rows = []
    for split in ("eval", "tune"):
        part = [o for o in outcomes if o.split == split]
        n = len(part)
        rows.append(
            [
                split,
                n,
                len({o.meaning for o in part}),
                f"{sum(o.intent_ok for o in part) / n:.1%}",
                f"{sum(o.slots_ok for o in part) / n:.1%}",
                sum(o.read_back for o in part),
                sum(o.inverted for o in part),
                sum(o.stored_wrong for o in part),
            ]
        )
    print_table(
        "Operator sentences (tests/data/parser_eval.yaml; the eval split's meanings are never"
        " used to change the parser)",
        [
            "split",
            "sentences",
            "meanings",
            "intent",
            "intent + slots (target >= 95 %)",
            "read back",
            "polarity inversions (target 0)",
            "wrong rule stored (target 0)",
        ],
        rows,
    )
    by_intent: dict[str, list[bool]] = {}
    for o in outcomes:
        if o.split == "eval":
            by_intent.setdefault(o.expected, []).append(o.slots_ok)
    print_table(
        "Eval split by expected intent (intent + slots)",
        ["expected", "correct"],
        [[k, f"{sum(v)}/{len(v)}"] for k, v in sorted(by_intent.items())],
    )


if __name__ == "__main__":
    main()
