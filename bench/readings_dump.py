"""Every sentence the parser is measured on, read by the embedded parser, one JSON line each:
``python -m bench.readings_dump OUT.jsonl``. Two dumps of the same sentences ``diff`` to
nothing when a change of the parser leaves its readings as they were.

Sentences: every phrasing of ``tests/data/parser_eval.yaml`` (with its meaning's context, as
:mod:`bench.parser_eval` reads it) and of ``tests/data/held_out_phrasings*.yaml`` and
``tests/data/polarity_phrasings*.yaml`` (with the context :mod:`bench.parser` reads them in).
"""

from __future__ import annotations

import json
import pickle
import sys
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from bench.parser import CTX
from bench.parser_eval import _context, load_meanings
from schemas.memory import ParseRequest
from services.correction.parser import EmbeddedParser, sentence_encoder

DATA = Path(__file__).resolve().parents[1] / "tests" / "data"


def requests() -> list[tuple[str, str, ParseRequest]]:
    """(source, label, request) for every sentence, in a fixed order."""
    out = [
        (
            f"parser_eval:{m['id']}",
            m["split"],
            ParseRequest(utterance=s, context=_context(m.get("context"))),
        )
        for m in load_meanings()
        for s in m["phrasings"]
    ]
    for pattern in ("held_out_phrasings*.yaml", "polarity_phrasings*.yaml"):
        for path in sorted(DATA.glob(pattern)):
            data: dict[str, list[str]] = yaml.safe_load(path.read_text(encoding="utf-8"))
            out += [
                (path.name, label, ParseRequest(utterance=x, context=CTX))
                for label, xs in data.items()
                for x in xs
            ]
    return out


class CachedEncoder:
    """The sentence encoder, each call's vectors kept (in ``path``, between runs) by the texts
    it was called with, so that a second dump encodes only the texts the first never saw."""

    def __init__(self, path: Path | None) -> None:
        self.path = path
        self.seen: dict[tuple[str, ...], np.ndarray] = {}
        if path is not None and path.exists():
            self.seen = pickle.loads(path.read_bytes())

    def __call__(self, texts: list[str]) -> np.ndarray:
        key = tuple(texts)
        if key not in self.seen:
            self.seen[key] = sentence_encoder()(texts)
        return self.seen[key]

    def save(self) -> None:
        if self.path is not None:
            self.path.write_bytes(pickle.dumps(self.seen))


def main(argv: list[str]) -> int:
    """``OUT.jsonl [CACHE.pkl]``: the readings, and where to keep the encoder's vectors."""
    target = Path(argv[0] if argv else "/tmp/readings.jsonl")
    encoder = CachedEncoder(Path(argv[1]) if len(argv) > 1 else None)
    parser = EmbeddedParser(encoder)
    lines = []
    for source, label, req in requests():
        reading: dict[str, Any] = parser.parse(req).model_dump(mode="json")
        row = {"source": source, "label": label, "utterance": req.utterance, "reading": reading}
        lines.append(json.dumps(row, sort_keys=True))
    target.write_text("\n".join(lines) + "\n", encoding="utf-8")
    encoder.save()
    print(f"{len(lines)} readings written to {target}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
