"""The gateway service: REST + SSE + phone webhooks + operator page over the bus.

One process: a uvicorn server (bound to ``Z2S_GATEWAY_HOST``, 127.0.0.1 by default) whose
handlers call the cluster's services over Zenoh, a subscriber on ``orchestrator/events`` that
feeds live streams and notifications, and one outbox task per configured notifier.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import socket
from collections.abc import Generator

import numpy as np
import uvicorn

from schemas import endpoints as ep
from services.bus import Bus
from services.gateway.cluster import ClusterClient
from services.gateway.config import GatewaySettings
from services.gateway.hub import EventHub
from services.gateway.notify import Outbox, notifiers_from
from services.gateway.phone import DeliveryLog
from services.gateway.rest import create_app
from z2s.imaging import encode_jpeg

__all__ = ["GatewayService"]

log = logging.getLogger("z2s.gateway")

STOP_GRACE_S = 2  # s


class _Server(uvicorn.Server):
    """uvicorn without its own signal handlers: the service lifecycle owns SIGINT/SIGTERM."""

    @contextlib.contextmanager
    def capture_signals(self) -> Generator[None, None, None]:
        yield


class GatewayService:
    def __init__(self, bus: Bus, settings: GatewaySettings) -> None:
        self.bus = bus
        self.settings = settings
        self.port = settings.port

    async def head_jpeg(self) -> bytes | None:
        try:
            frame = await self.bus.capture(ep.camera("head"), ep.CAMERA_WAIT_S)
        except TimeoutError:
            return None
        return encode_jpeg(np.asarray(frame.arrays["rgb"]), quality=70)

    async def setup(self) -> None:
        s = self.settings
        self.outboxes = [
            Outbox(
                n,
                attempts=s.notify_attempts,
                backoff_s=s.notify_backoff_s,
                timeout_s=s.notify_timeout_s,
                maxsize=s.notify_queue,
            )
            for n in notifiers_from(s)
        ]
        self.hub = EventHub(self.outboxes, s.public_url)
        self.events = self.bus.subscribe(ep.RUN_EVENTS, maxsize=512)
        self.cluster = ClusterClient(self.bus, s.rpc_timeout_s)
        deliveries = DeliveryLog(s.data_dir / "gateway" / "deliveries.jsonl")
        self.app = create_app(s, self.cluster, self.hub, deliveries, self.head_jpeg)
        # bind now, so the port is known (and taken) before the service says it is alive
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.sock.bind((s.host, s.port))
        self.port = self.sock.getsockname()[1]
        self.server = _Server(
            uvicorn.Config(
                self.app,
                log_level="warning",
                access_log=False,
                lifespan="off",
                # open event streams never end by themselves: on shutdown they are cut after
                # this grace, well inside the process manager's
                timeout_graceful_shutdown=STOP_GRACE_S,
            )
        )
        log.info(
            "gateway on http://%s:%d (operator page: /, API docs: /docs); notifiers: %s",
            s.host,
            self.port,
            [o.notifier.name for o in self.outboxes] or "none",
        )

    async def run(self) -> None:
        for box in self.outboxes:
            box.start()
        serve = asyncio.create_task(self.server.serve(sockets=[self.sock]), name="gateway.http")
        try:
            await self.events.run(self.hub.on_event)
        finally:
            self.server.should_exit = True
            with contextlib.suppress(asyncio.CancelledError):
                await serve
            for box in self.outboxes:
                await box.close()
