"""Collectors: who produces a run's episodes.

The verified loop (``zero2skill``; ``policy`` runs the collection phase through the policy
service) is the orchestrator's own. Any other way of collecting (an experiment's baseline, a
lab's own routine) is an :class:`EpisodeCollector` registered by import path in
``Z2S_ORCHESTRATOR_COLLECTORS`` (``["package.module:NAME", ...]``) and named by a run's
``collector``. The orchestrator hands it one episode at a time, with a
:class:`CollectorContext` to command the arms, journal and publish through; it never sees a
collector's internals.
"""

from __future__ import annotations

import importlib
from typing import Any, Protocol, runtime_checkable

from schemas.journal import JournalEntry
from schemas.manipulation import PickPlaceTask
from schemas.run import EpisodeResult, PhaseKind
from schemas.verification import Verdict
from services.bus import Bus
from services.orchestrator.outcome import CommandOutcome
from z2s.journal import RunRecord

__all__ = [
    "CollectorContext",
    "CollectorError",
    "CommandOutcome",
    "EpisodeCollector",
    "load_collectors",
]


class CollectorError(ValueError):
    """A collector import path that does not name an :class:`EpisodeCollector`."""


class CollectorContext(Protocol):
    """What the orchestrator lends a collector for one episode."""

    bus: Bus
    rec: RunRecord

    def log(self, entry: JournalEntry) -> JournalEntry:
        """Journal one entry (the run's state changes only through here)."""

    def emit(self, kind: str, text: str = "", **data: Any) -> None:
        """Publish a run event."""

    def at(self, phase: PhaseKind, attempt: int) -> None:
        """Say where the run is (for its public status)."""

    async def command(self, tasks: list[PickPlaceTask]) -> CommandOutcome:
        """Run the tasks on the motion service and let the scene settle."""

    def episode_result(
        self, k: int, attempt: int, out: CommandOutcome, verdict: Verdict, started_ns: int
    ) -> EpisodeResult:
        """The labelled episode of one collection attempt."""

    async def restore_by_hand(self) -> None:
        """A person puts the objects back where the plan found them."""


@runtime_checkable
class EpisodeCollector(Protocol):
    """Collects one episode ``k`` of a run, journaling every attempt's verdict (an episode
    counts once a ``verdict`` entry for ``("collect", k)`` is passed or ``collected``)."""

    name: str

    async def episode(self, ctx: CollectorContext, k: int) -> None: ...


def load_collectors(paths: list[str]) -> dict[str, EpisodeCollector]:
    """Import each ``module:attribute``; the attribute is a collector or a class making one."""
    out: dict[str, EpisodeCollector] = {}
    for path in paths:
        module, _, attr = path.partition(":")
        if not module or not attr:
            raise CollectorError(f"collector {path!r} must be 'package.module:NAME'")
        try:
            obj = getattr(importlib.import_module(module), attr)
        except (ImportError, AttributeError) as exc:
            raise CollectorError(f"collector {path!r} cannot be imported: {exc}") from exc
        collector = obj() if isinstance(obj, type) else obj
        if not isinstance(collector, EpisodeCollector):
            raise CollectorError(f"collector {path!r} has no 'name' and 'episode(ctx, k)'")
        out[collector.name] = collector
    return out
