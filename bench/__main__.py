"""``python -m bench``: run every benchmark and print its tables."""

from __future__ import annotations

import asyncio
import sys

from bench import (
    bus,
    cameras,
    chaos,
    manipulation,
    orchestrator,
    parser,
    recording,
    reliability,
)

NAMES = (
    "bus",
    "cameras",
    "manipulation",
    "reliability",
    "parser",
    "recording",
    "orchestrator",
    "chaos",
    "speed",
)


def main() -> int:
    which = {a for a in sys.argv[1:] if a in NAMES}
    rest = [a for a in sys.argv[1:] if a not in NAMES]  # options and their values
    if not which or "bus" in which:
        asyncio.run(bus.main())
    if not which or "manipulation" in which:
        asyncio.run(manipulation.main())
    if not which or "reliability" in which:
        reliability.main(rest)
    if not which or "parser" in which:
        parser.main()
    if not which or "recording" in which:
        recording.main()
    if not which or "cameras" in which:
        cameras.main()
    if not which or "orchestrator" in which:
        asyncio.run(orchestrator.main())
    if "speed" in which:  # two cells one after the other: asked for by name only
        asyncio.run(orchestrator.speed())
    if "chaos" in which:  # minutes per process: asked for by name only
        chaos.main(rest)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
