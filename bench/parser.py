"""Correction parser: intent accuracy on the held-out phrasing files, parse latency, and the
polarity sets: how often a containment sentence is stored as the opposite rule (target 0)."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import yaml

from bench.harness import REPO, print_table
from schemas.criteria import Containment
from schemas.memory import CorrectionContext, CorrectionKind, CriterionEdit, ParseRequest
from services.correction.parser import EmbeddedParser

CTX = CorrectionContext(
    objects=["banana", "grape", "pepper", "chili", "avocado", "gourd", "carambola", "plate"],
    containers=["basket"],
)


def main() -> None:
    parser = EmbeddedParser()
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


if __name__ == "__main__":
    main()
