"""``z2s``: the one command a user types (installed by ``pip install -e .``; ``make`` wraps it).

    z2s up [--demo]                 the whole cell (deploy/cell.yaml); --demo also starts a run
    z2s run --episodes 5 --yes      start a run from the terminal and follow it
    z2s status [RUN_ID]             a run's state; z2s confirm RUN_ID; z2s feedback RUN_ID "..."
    z2s rejudge var/runs/<run>      re-judge a run's episodes under its current criterion
    z2s export var/runs/<run> --out var/datasets/<name>    the LeRobot training set
    z2s report var/runs/<run>       the HTML report of runs
    z2s secure --router tls/10.0.0.5:7447    a multi-host cell's certificates and access control
    z2s conform                     check the cell's driver (sim or hardware) against the contract

Each subcommand is the ``main`` of the module that owns it; ``z2s <cmd> --help`` says more.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable

__all__ = ["COMMANDS", "main"]

# subcommand -> (module whose main() runs it, arguments put in front, one line of help)
COMMANDS: dict[str, tuple[str, list[str], str]] = {
    "up": ("services.launch", [], "start the whole cell; --demo also runs a demo collection"),
    "run": ("services.orchestrator.cli", ["run"], "start a collection run and follow it"),
    "status": ("services.orchestrator.cli", ["status"], "print a run's state"),
    "confirm": ("services.orchestrator.cli", ["confirm"], "confirm a run's plan"),
    "feedback": ("services.orchestrator.cli", ["feedback"], "answer a run's ALERT"),
    "rejudge": ("services.recording.rejudge", [], "re-judge recorded episodes offline"),
    "export": ("services.recording.consolidate", [], "consolidate runs into a training set"),
    "report": ("services.recording.report", [], "write the HTML report of runs"),
    "secure": ("services.bus.secure", [], "make a secure cell's CA, certificates, Zenoh configs"),
    "conform": (
        "services.driver_contract",
        [],
        "check the running cell driver against the contract",
    ),
}


def _usage() -> str:
    lines = ["usage: z2s <command> [args]", "", "commands:"]
    lines += [f"  {name:<9} {text}" for name, (_m, _a, text) in COMMANDS.items()]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if not args or args[0] in ("-h", "--help"):
        print(_usage())
        return 0 if args else 2
    if args[0] not in COMMANDS:
        print(f"z2s: unknown command {args[0]!r}\n\n{_usage()}", file=sys.stderr)
        return 2
    module, prefix, _ = COMMANDS[args[0]]
    entry: Callable[[list[str]], int] = importlib.import_module(module).main
    return int(entry([*prefix, *args[1:]]) or 0)


if __name__ == "__main__":
    raise SystemExit(main())
