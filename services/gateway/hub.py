"""The gateway's view of ``orchestrator/events``: fan-out to live streams, the latest ALERT
image per run, and the notifications derived from alerts and run ends."""

from __future__ import annotations

import asyncio
import base64
import contextlib
import logging
from collections.abc import AsyncIterator

from schemas.run import RunEvent
from services.gateway.notify import Notification, Outbox

__all__ = ["EventHub"]

log = logging.getLogger("z2s.gateway.hub")


class EventHub:
    def __init__(self, outboxes: list[Outbox], public_url: str | None = None) -> None:
        self.outboxes = outboxes
        self.public_url = public_url
        self._streams: set[asyncio.Queue[RunEvent]] = set()
        self.alert_images: dict[str, bytes] = {}  # run_id -> JPEG of the latest ALERT

    @contextlib.asynccontextmanager
    async def stream(self, maxsize: int = 256) -> AsyncIterator[asyncio.Queue[RunEvent]]:
        """A queue receiving every event from now on; a slow reader loses the oldest."""
        q: asyncio.Queue[RunEvent] = asyncio.Queue(maxsize)
        self._streams.add(q)
        try:
            yield q
        finally:
            self._streams.discard(q)

    def notify(self, n: Notification) -> None:
        for box in self.outboxes:
            box.post(n)

    def _link(self, run_id: str) -> str | None:
        return f"{self.public_url.rstrip('/')}/#run={run_id}" if self.public_url else None

    async def on_event(self, ev: RunEvent) -> None:
        image = None
        if ev.kind == "alert":
            b64 = ev.data.get("image_jpeg_b64") or ""
            if b64:
                image = base64.b64decode(b64)
                self.alert_images[ev.run_id] = image
            # streams get the event without the (large) image; the page fetches alert.jpg
            ev = ev.model_copy(
                update={"data": {k: v for k, v in ev.data.items() if k != "image_jpeg_b64"}}
            )
        for q in list(self._streams):
            if q.full():
                q.get_nowait()
            q.put_nowait(ev)
        if ev.kind == "alert":
            alert = ev.data.get("alert", {})
            self.notify(
                Notification(
                    kind="alert",
                    run_id=ev.run_id,
                    title=f"Zero2Skill ALERT: {alert.get('phase', '?')} phase needs you",
                    text=f"run {ev.run_id}, episode {int(alert.get('episode_index', 0)) + 1}: "
                    f"failed {alert.get('attempts', '?')} times. Reply with what to change.",
                    reasons=list(alert.get("reasons", [])),
                    image_jpeg=image,
                    link=self._link(ev.run_id),
                )
            )
        elif ev.kind == "summary" or (ev.kind == "state" and ev.state.value == "ABORTED"):
            s = ev.data.get("summary", {})
            text = (
                f"{s.get('successful_episodes', 0)}/{s.get('attempted_episodes', 0)} episodes "
                f"succeeded, {s.get('alerts', 0)} alerts, TpHM {float(s.get('tphm', 0)):.2f}"
                if s
                else ev.text
            )
            self.notify(
                Notification(
                    kind="run_end",
                    run_id=ev.run_id,
                    title=f"Zero2Skill run {ev.state.value}",
                    text=f"run {ev.run_id}: {text}",
                    link=self._link(ev.run_id),
                )
            )
