"""Train the learned reader: ``python -m services.correction.train``.

Reads the corpus (``tests/data/corpus``, its ``train`` meanings) and the ``tune`` meanings of
``tests/data/parser_eval.yaml``, encodes every sentence once with the frozen encoder, fits the
joint head (seeded, a few minutes on two cores) and writes ``weights/reader.pt`` with its card
``weights/reader_card.json`` (data, split, metrics, date). The evaluation meanings are never
trained on; the card's metrics on them are for the record only.
"""

from __future__ import annotations

import argparse
import datetime as dt
import hashlib
import random
import time
from collections.abc import Sequence
from typing import Any

import numpy as np
import torch
from torch import nn

from services.correction.acts import ACTS, NO_ACT
from services.correction.corpus import ROOT, Example, load_examples
from services.correction.model import (
    Encoded,
    ReaderNet,
    model_text,
    pad,
    save_reader,
    token_encoder,
    token_indices,
)

__all__ = ["encode_examples", "fit", "main"]

LR_TUNED, LR_HEADS = 1.5e-4, 3e-3  # the copied encoder layers move slowly, the new heads fast
BATCH = 16
ACT_NAMES = list(ACTS)
TAG_NAMES = [NO_ACT, *ACTS]


CACHE = ROOT / "var" / "cache" / "reader_states_l4"


def encode_examples(examples: Sequence[Example]) -> list[Encoded]:
    """The encoder's token states of each example, kept on disk by text (the encoder is frozen,
    so a sentence is encoded once across trainings)."""
    texts = [model_text(e.text, e.context)[0] for e in examples]
    CACHE.mkdir(parents=True, exist_ok=True)
    key = {t: hashlib.sha256(t.encode()).hexdigest()[:20] for t in texts}
    todo = sorted({t for t in texts if not (CACHE / f"{key[t]}.npz").exists()})
    for t, enc in zip(todo, token_encoder().encode(todo), strict=True):
        np.savez(CACHE / f"{key[t]}.npz", s=enc.states.astype(np.float16), o=np.array(enc.offsets))
    out: list[Encoded] = []
    for t in texts:
        with np.load(CACHE / f"{key[t]}.npz") as z:
            offs = [(int(a), int(b)) for a, b in z["o"]]
            out.append(Encoded(z["s"].astype(np.float32), offs))
    return out


def _targets(
    examples: Sequence[Example], encoded: Sequence[Encoded]
) -> tuple[torch.Tensor, torch.Tensor, list[list[int]]]:
    acts = torch.zeros(len(examples), len(ACT_NAMES))
    once = torch.zeros(len(examples))
    tags: list[list[int]] = []
    for i, (ex, enc) in enumerate(zip(examples, encoded, strict=True)):
        for a in ex.acts:
            acts[i, ACT_NAMES.index(a)] = 1.0
        once[i] = float(ex.once)
        shift = model_text(ex.text, ex.context)[1]
        row = [-100] * len(enc.offsets)
        for start, end, tag in ex.tags:
            for t in token_indices(enc.offsets, start + shift, end + shift):
                row[t] = TAG_NAMES.index(tag)
        tags.append(row)
    return acts, once, tags


def fit(
    examples: Sequence[Example],
    encoded: Sequence[Encoded],
    seed: int = 0,
    epochs: int = 14,
) -> ReaderNet:
    """The joint head trained on these sentences (seeded: the same data gives the same net)."""
    random.seed(seed)
    np.random.seed(seed)
    torch.set_num_threads(1)  # a small net: one thread is faster than two fighting
    torch.manual_seed(seed)
    net = ReaderNet(len(ACT_NAMES), len(TAG_NAMES))
    net.start_from_encoder(token_encoder())
    with torch.no_grad():  # most acts are absent from most sentences: start from that prior
        net.acts.bias.fill_(-3.0)
        net.once.bias.fill_(-2.0)
    acts, once, tags = _targets(examples, encoded)
    tuned = list(net.layers.parameters())
    heads = [p for n, p in net.named_parameters() if not n.startswith("layers.")]
    groups = [{"params": tuned, "lr": LR_TUNED}, {"params": heads, "lr": LR_HEADS}]
    opt = torch.optim.AdamW(groups, weight_decay=1e-2)
    steps = epochs * ((len(examples) + BATCH - 1) // BATCH)
    sched = torch.optim.lr_scheduler.OneCycleLR(
        opt, max_lr=[LR_TUNED, LR_HEADS], total_steps=steps, pct_start=0.1
    )
    bce, ce = nn.BCEWithLogitsLoss(), nn.CrossEntropyLoss(ignore_index=-100)
    order = list(range(len(examples)))
    net.train()
    for _ in range(epochs):
        random.shuffle(order)
        for b in range(0, len(order), BATCH):
            idx = order[b : b + BATCH]
            states, mask = pad([encoded[i].states for i in idx])
            tag_t = torch.full(mask.shape, -100, dtype=torch.long)
            for r, i in enumerate(idx):
                tag_t[r, : len(tags[i])] = torch.tensor(tags[i])
            a, o, t = net(states, mask)
            loss = bce(a, acts[idx]) + 0.5 * bce(o, once[idx])
            if (tag_t != -100).any():
                loss = loss + ce(t.reshape(-1, t.shape[-1]), tag_t.reshape(-1))
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
    return net.eval()


@torch.inference_mode()
def act_accuracy(net: ReaderNet, examples: Sequence[Example], encoded: Sequence[Encoded]) -> float:
    """The share of sentences whose predicted act set is exactly the labelled one."""
    if not examples:
        return float("nan")
    hits = 0
    for ex, enc in zip(examples, encoded, strict=True):
        states, mask = pad([enc.states])
        logits = net(states, mask)[0][0]
        got = {ACT_NAMES[i] for i, p in enumerate(torch.sigmoid(logits).tolist()) if p >= 0.5}
        hits += got == set(ex.acts)
    return hits / len(examples)


def _digest(examples: Sequence[Example]) -> str:
    h = hashlib.sha256()
    for e in examples:
        h.update(f"{e.meaning}\t{e.text}\n".encode())
    return h.hexdigest()[:16]


def main(argv: Sequence[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--epochs", type=int, default=14)
    ap.add_argument(
        "--report-held-out",
        action="store_true",
        help="also score the held-out meanings for the card (a look: record it in split.yaml)",
    )
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    examples = load_examples()
    train = [e for e in examples if e.split == "train"]
    held = {s: [e for e in examples if e.split == s] for s in ("eval", "old_eval")}
    encoded = encode_examples(train)
    net = fit(train, encoded, seed=args.seed, epochs=args.epochs)
    metrics: dict[str, Any] = {"train_act_set_accuracy": act_accuracy(net, train, encoded)}
    for name, exs in held.items() if args.report_held_out else ():
        metrics[f"{name}_act_set_accuracy"] = act_accuracy(net, exs, encode_examples(exs))
    card = {
        "model": "joint act + mention-tag head (JointBERT / DIET recipe) on all-MiniLM-L6-v2: its "
        "first four layers frozen, its last two fine-tuned, fp16",
        "date": dt.datetime.now(dt.UTC).strftime("%Y-%m-%d"),
        "command": "python -m services.correction.train " + f"--seed {args.seed} "
        f"--epochs {args.epochs}",
        "data": {
            "train_sentences": len(train),
            "train_meanings": len({e.meaning for e in train}),
            "train_digest": _digest(train),
            "sources": sorted({e.source for e in train}),
            "held_out": {k: len(v) for k, v in held.items()},
        },
        "split": "tests/data/corpus/split.yaml (by meaning) and parser_eval.yaml's tune/eval",
        "acts": ACT_NAMES,
        "metrics": metrics,
        "train_seconds": round(time.perf_counter() - t0, 1),
    }
    save_reader(net, ACT_NAMES, TAG_NAMES, card)
    print(card)


if __name__ == "__main__":
    main()
