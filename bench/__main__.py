"""``python -m bench [NAME [options]]``: run one benchmark by name, or with no name the default
set (every one below not marked "by name only"), and print its tables.

``python -m bench --help`` lists the benchmarks and ``python -m bench NAME --help`` shows one's
options; neither runs anything. A benchmark with options of its own parses them itself (its
module's ``main(argv)``), so its ``--help`` is its own; the others take none. Modules are
imported only when their benchmark runs (or shows its options): some import the whole sim.
"""

from __future__ import annotations

import argparse
import asyncio
import importlib
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

__all__ = ["BENCHES", "Bench", "main", "parser"]


@dataclass(frozen=True, slots=True)
class Bench:
    name: str
    help: str
    module: str  # under bench/
    call: str = "main"  # the module's entry: a function or a coroutine function
    own_options: bool = False  # its entry takes argv and parses its own options
    by_name_only: bool = False  # left out of the default set (minutes, or two cells)

    def run(self, argv: Sequence[str]) -> None:
        entry: Callable[..., Any] = getattr(
            importlib.import_module(f"bench.{self.module}"), self.call
        )
        out = entry(list(argv)) if self.own_options else entry()
        if asyncio.iscoroutine(out):
            asyncio.run(out)


BENCHES = (
    Bench("bus", "the typed bus vs raw Zenoh: RPC round trips, pub/sub, camera frames", "bus"),
    Bench(
        "manipulation",
        "IK, grasp planning per object, rendering, sim real-time factor, a pick-and-place",
        "manipulation",
    ),
    Bench(
        "reliability",
        "seeded single-attempt pick-and-place, resets and a soak in the sim",
        "reliability",
        own_options=True,
    ),
    Bench(
        "parser",
        "the correction readers: held-out phrasings, polarity sets, the large evaluation",
        "parser",
    ),
    Bench(
        "recording",
        "MCAP recording throughput and CPU per second of motion, episode statistics",
        "recording",
    ),
    Bench("cameras", "the sim's camera tick while an arm moves", "cameras"),
    Bench(
        "orchestrator",
        "a K=20 run on the embedded backends: wall time, the loop's own overhead",
        "orchestrator",
    ),
    Bench(
        "session",
        "one verified session over REST on the whole cell: wall and CPU per episode, by stage",
        "session",
        own_options=True,
        by_name_only=True,
    ),
    Bench(
        "speed",
        "the loop's wall time with depth in the motion frames and without (two cells)",
        "orchestrator",
        call="speed",
        by_name_only=True,
    ),
    Bench(
        "chaos",
        "each process of the cell SIGKILLed mid-collection in turn (minutes per process)",
        "chaos",
        own_options=True,
        by_name_only=True,
    ),
)


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m bench",
        description="Run one benchmark and print its tables; with no name, the default set"
        f" ({', '.join(b.name for b in BENCHES if not b.by_name_only)}).",
    )
    sub = p.add_subparsers(dest="name", metavar="NAME", title="benchmarks")
    for b in BENCHES:
        label = b.help + (" (by name only)" if b.by_name_only else "")
        # one with options of its own gets them (and --help) passed on untouched
        sub.add_parser(b.name, help=label, description=label, add_help=not b.own_options)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    p = parser()
    args, rest = p.parse_known_args(sys.argv[1:] if argv is None else list(argv))
    by_name = {b.name: b for b in BENCHES}
    if args.name is None:
        if rest:
            p.error(f"unrecognized arguments: {' '.join(rest)} (options follow a NAME)")
        for b in BENCHES:
            if not b.by_name_only:
                b.run([])
        return 0
    chosen = by_name[args.name]
    if rest and not chosen.own_options:
        p.error(f"{chosen.name} takes no options: {' '.join(rest)}")
    chosen.run(rest)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
