"""A live run in this process, and the run events it publishes.

:class:`LiveRun` is a run's record and journal plus the channels operators answer through
(plan confirmation, pause, feedback); its :meth:`LiveRun.log` is the one way the adapter
changes the run's state: journal a typed entry, then fold it in (:func:`z2s.journal.apply`).
"""

from __future__ import annotations

import asyncio
import logging
from typing import Any

from schemas.journal import JournalEntry
from schemas.run import EventData, Feedback, PhaseKind, RunEvent
from services.bus import Publisher
from z2s.journal import Journal, JournalWriteError, RunRecord, apply

__all__ = ["LiveRun", "RunEvents"]

log = logging.getLogger("z2s.orchestrator")


class LiveRun:
    """A live run: its record, journal, and the channels operators answer through."""

    def __init__(self, rec: RunRecord, journal: Journal) -> None:
        self.rec = rec
        self.journal = journal
        self.confirmed = asyncio.Event()
        self.unpaused = asyncio.Event()
        if not rec.paused:
            self.unpaused.set()
        self.feedback: asyncio.Queue[Feedback] = asyncio.Queue()
        self.task: asyncio.Task[None] | None = None
        self.notified = 0  # raised_ns of the ALERT this process has notified
        self.blocked: str | None = None  # what the run waits for that only a person fixes
        self.attempt = 0
        self.phase: PhaseKind | None = None

    def log(self, entry: JournalEntry) -> JournalEntry:
        """Journal ``entry`` (it counts once on disk), then fold it into the record."""
        self.journal.append(entry)
        apply(self.rec, entry)
        return entry

    def hold(self, entry: JournalEntry) -> None:
        """Journal ``entry`` where the disk still takes it; where it does not (the very
        problem the entry reports), fold it into the record of this process only."""
        try:
            self.log(entry)
        except JournalWriteError as exc:
            log.error("run %s: %s (kept in memory)", self.rec.run_id, exc)
            apply(self.rec, entry)


class RunEvents:
    """Publishes ``orchestrator/events``: a kind, a line of text, and the kind's data."""

    def __init__(self, publisher: Publisher[RunEvent]) -> None:
        self.publisher = publisher

    def emit(self, rec: RunRecord, kind: str, text: str = "", **data: Any) -> None:
        self.publisher.put(
            RunEvent(
                header=self.publisher.header(run_id=rec.run_id),
                run_id=rec.run_id,
                kind=kind,
                state=rec.state,
                text=text,
                data=EventData.model_validate(data),
            )
        )
