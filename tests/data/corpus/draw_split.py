"""Draw the corpus's split by meaning, stratified by the expected reading's signature."""
import random, yaml
from pathlib import Path
from collections import defaultdict
root = Path("tests/data/corpus")
sig = {}
for p in sorted(root.glob("*.yaml")):
    if p.name == "split.yaml": continue
    for m in yaml.safe_load(p.read_text())["meanings"]:
        e = m["expect"]
        kinds = sorted(x["kind"] for x in e.get("entries", []))
        sig[m["id"]] = e["kind"] + ":" + "+".join(kinds)
groups = defaultdict(list)
for i, s in sig.items(): groups[s].append(i)
rng = random.Random(20261221)
train, ev = [], []
for s in sorted(groups):
    ids = sorted(groups[s]); rng.shuffle(ids)
    k = round(len(ids) * 0.3) if len(ids) >= 3 else 0
    ev += ids[:k]; train += ids[k:]
print(len(train), len(ev))
header = """# The corpus's split, by meaning: a meaning's phrasings are all in one split. Drawn on
# 2026-12-21 after the sentences were written and before any model or rule saw them: seeded
# (random.Random(20261221)), stratified by the expected reading's signature (kind and entry
# kinds), 30 % of each signature with at least 3 meanings held out as `eval`.
# The `eval` meanings are read only to report figures. Every look at them is recorded under
# `looks` (who, when, what was seen, what was changed because of it).
"""
body = {"looks": [], "splits": {"train": sorted(train), "eval": sorted(ev)}}
(root / "split.yaml").write_text(header + yaml.safe_dump(body, sort_keys=False, width=100))
