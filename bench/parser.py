"""Correction parser: intent accuracy on the held-out phrasing files and parse latency."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import yaml

from bench.harness import REPO, print_table
from schemas.memory import CorrectionContext, CorrectionKind, ParseRequest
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


if __name__ == "__main__":
    main()
