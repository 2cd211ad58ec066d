"""The memory service: ``memory/rpc/list`` (MemoryQuery -> MemoryList), ``memory/rpc/change``
(MemoryChange -> MemoryChanged: a new rule is folded into memory here, for every writer, and
the reply names the rules it replaced) and ``memory/rpc/undo`` (MemoryUndo -> MemoryChanged:
the latest change not yet undone, or the one named, reverted). Refusals: ``not_found`` for an
unknown entry or change (or nothing left to undo), ``conflict`` while a hand edit is broken or
for a change that cannot be undone. Hand edits are picked up by polling the file; a broken edit
is reported in ``MemoryList.error`` (and logged with its line) while the last good version
stays in force."""

from __future__ import annotations

import asyncio
import logging

from schemas import endpoints as ep
from schemas.memory import (
    ChangeRecord,
    MemoryChange,
    MemoryChanged,
    MemoryList,
    MemoryQuery,
    MemoryUndo,
)
from schemas.rpc import RejectReason
from services.bus import Bus, Rejected
from services.memory.config import MemorySettings
from services.memory.store import CorrectiveMemory, MemoryParseError, UndoConflict

__all__ = ["MemoryService"]

log = logging.getLogger("z2s.memory")


class MemoryService:
    def __init__(self, bus: Bus, settings: MemorySettings) -> None:
        self.bus = bus
        self.settings = settings
        self.memory = CorrectiveMemory(settings.file())

    async def setup(self) -> None:
        self.bus.serve(ep.MEMORY_LIST, self.list)
        self.bus.serve(ep.MEMORY_CHANGE, self.change)
        self.bus.serve(ep.MEMORY_UNDO, self.undo)

    async def run(self) -> None:
        last_error = None
        while True:
            if self.memory.reload():
                log.info("memory reloaded: %d entries", len(self.memory.entries))
            if self.memory.error != last_error and self.memory.error:
                log.error("%s", self.memory.error)
            last_error = self.memory.error
            await asyncio.sleep(self.settings.poll_s)

    async def list(self, q: MemoryQuery) -> MemoryList:
        return MemoryList(
            entries=self.memory.query(q.situation, q.include_inactive),
            path=str(self.memory.path),
            error=self.memory.error,
        )

    async def change(self, c: MemoryChange) -> MemoryChanged:
        try:
            rec = await asyncio.to_thread(
                self.memory.change, c.add, c.source_utterance, c.edits, c.delete
            )
        except KeyError as exc:
            raise Rejected(str(exc.args[0]), reason=RejectReason.not_found) from exc
        except MemoryParseError as exc:
            raise Rejected(str(exc), reason=RejectReason.conflict) from exc
        log.info("change %s: %s", rec.id, rec.text)
        return await self._changed(rec, undone=False)

    async def undo(self, u: MemoryUndo) -> MemoryChanged:
        try:
            rec = await asyncio.to_thread(self.memory.undo, u.change_id)
        except KeyError as exc:
            raise Rejected(str(exc.args[0]), reason=RejectReason.not_found) from exc
        except (MemoryParseError, UndoConflict) as exc:
            raise Rejected(str(exc), reason=RejectReason.conflict) from exc
        log.info("change %s undone: %s", rec.id, rec.text)
        return await self._changed(rec, undone=True)

    async def _changed(self, rec: ChangeRecord, undone: bool) -> MemoryChanged:
        now = await self.list(MemoryQuery(include_inactive=True))
        return MemoryChanged(**dict(now), change=rec, undone=undone, text=rec.text)
