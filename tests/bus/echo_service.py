"""A small service process for the bus tests: answers ``echo/rpc/ping`` and republishes every
``Text`` from ``echo/in`` on ``echo/out``. Runs through the same lifecycle as every service."""

from __future__ import annotations

import asyncio

from schemas.endpoints import Endpoint, Topic
from schemas.health import Ping, Pong, Text
from services.bus import Bus, Rejected, run_service

PING = Endpoint("echo", "ping", Ping, Pong)
ECHO_IN = Topic("echo", "in", Text)
ECHO_OUT = Topic("echo", "out", Text)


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
        self.bus.serve(PING, self.ping)
        self.out = self.bus.publisher(ECHO_OUT)
        self.inbox = self.bus.subscribe(ECHO_IN)

    async def run(self) -> None:
        async for msg in self.inbox:
            self.out.put(Text(header=self.out.header(), text=msg.text.upper()))


if __name__ == "__main__":
    raise SystemExit(run_service("echo", EchoService))
