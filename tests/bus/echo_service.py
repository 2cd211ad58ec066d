"""A small service process for the bus tests: answers ``echo/rpc/ping`` and republishes every
``Text`` from ``echo/in`` on ``echo/out``. Runs through the same lifecycle as every service."""

from __future__ import annotations

import asyncio

from schemas import topics
from schemas.health import Ping, Pong, Text
from services.bus import Bus, Rejected, run_service


class EchoService:
    def __init__(self, bus: Bus) -> None:
        self.bus = bus

    async def ping(self, req: Ping) -> Pong:
        if req.payload == "raise":
            raise ValueError("asked to fail")
        if req.payload == "reject":
            raise Rejected("refused on purpose")
        await asyncio.sleep(req.delay_s)
        return Pong(payload=req.payload, served_by=self.bus.service)

    async def setup(self) -> None:
        cell = self.bus.cell
        self.bus.serve(topics.rpc(cell, "echo", "ping"), Ping, self.ping)
        self.out = self.bus.publisher(topics.topic(cell, "echo", "out"), Text)
        self.inbox = self.bus.subscribe(topics.topic(cell, "echo", "in"), Text)

    async def run(self) -> None:
        async for msg in self.inbox:
            self.out.put(Text(header=self.out.header(), text=msg.text.upper()))


if __name__ == "__main__":
    raise SystemExit(run_service("echo", EchoService))
