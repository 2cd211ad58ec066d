"""The far end of the bus benchmark: a raw Zenoh queryable and a typed one in one process."""

from __future__ import annotations

from schemas import topics
from schemas.endpoints import Endpoint
from schemas.health import Ping, Pong
from services.bus import Bus, run_service

PING = Endpoint("bench", "ping", Ping, Pong)


class BenchServer:
    def __init__(self, bus: Bus) -> None:
        self.bus = bus

    async def setup(self) -> None:
        cell = self.bus.cell

        def raw(query: object) -> None:  # raw zenoh: reply inline on the Zenoh thread
            q = query  # zenoh.Query
            q.reply(q.key_expr, q.payload.to_bytes())  # type: ignore[attr-defined]
            q.drop()  # type: ignore[attr-defined]

        self._raw = self.bus.session.declare_queryable(topics.rpc(cell, "bench", "raw"), raw)
        self.bus.serve(PING, self.ping)

    async def ping(self, req: Ping) -> Pong:
        return Pong(payload=req.payload, served_by="bench")

    async def run(self) -> None:
        import asyncio

        await asyncio.Event().wait()


if __name__ == "__main__":
    raise SystemExit(run_service("bench", BenchServer))
