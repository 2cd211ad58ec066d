"""Draw the corpus's split by meaning (``python tests/data/corpus/draw_split.py``): seeded,
stratified by the expected reading's signature, 30 % of each signature with at least three
meanings held out. It was run once, on 2026-12-21, before any model saw the sentences; running
it again rewrites ``split.yaml`` and loses its record of looks."""

from __future__ import annotations

import random
from collections import defaultdict
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent
SEED = 20261221


def signatures() -> dict[str, str]:
    out: dict[str, str] = {}
    for path in sorted(ROOT.glob("*.yaml")):
        if path.name == "split.yaml" or path.name.startswith("extra_"):
            continue
        for m in yaml.safe_load(path.read_text(encoding="utf-8"))["meanings"]:
            kinds = sorted(x["kind"] for x in m["expect"].get("entries", []))
            out[m["id"]] = m["expect"]["kind"] + ":" + "+".join(kinds)
    return out


def draw() -> tuple[list[str], list[str]]:
    groups: dict[str, list[str]] = defaultdict(list)
    for meaning, sig in signatures().items():
        groups[sig].append(meaning)
    rng = random.Random(SEED)
    train: list[str] = []
    held: list[str] = []
    for sig in sorted(groups):
        ids = sorted(groups[sig])
        rng.shuffle(ids)
        k = round(len(ids) * 0.3) if len(ids) >= 3 else 0
        held += ids[:k]
        train += ids[k:]
    return sorted(train), sorted(held)


if __name__ == "__main__":
    train, held = draw()
    print(f"{len(train)} train meanings, {len(held)} eval meanings")
