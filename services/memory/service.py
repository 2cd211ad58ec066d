"""The memory service: ``memory/rpc/list`` (MemoryQuery -> MemoryList) and
``memory/rpc/change`` (MemoryChange -> MemoryList). Hand edits are picked up by polling the
file; a broken edit is reported in ``MemoryList.error`` (and logged with its line) while the
last good version stays in force."""

from __future__ import annotations

import asyncio
import logging

from schemas import endpoints as ep
from schemas.memory import MemoryChange, MemoryList, MemoryQuery
from schemas.rpc import RejectReason
from services.bus import Bus, Rejected
from services.memory.config import MemorySettings
from services.memory.store import CorrectiveMemory, MemoryParseError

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

    async def change(self, c: MemoryChange) -> MemoryList:
        try:
            await asyncio.to_thread(
                self.memory.change, c.add, c.source_utterance, c.edits, c.delete
            )
        except KeyError as exc:
            raise Rejected(str(exc.args[0]), reason=RejectReason.not_found) from exc
        except MemoryParseError as exc:
            raise Rejected(str(exc), reason=RejectReason.conflict) from exc
        return await self.list(MemoryQuery(include_inactive=True))
