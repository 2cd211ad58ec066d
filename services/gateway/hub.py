"""The gateway's view of ``orchestrator/events``: fan-out to live streams, the latest ALERT
image per run, and the notifications derived from alerts and run ends."""

from __future__ import annotations

import asyncio
import contextlib
import logging
from collections.abc import AsyncIterator

from schemas.run import RunEvent
from services.gateway.notify import Notification, Outbox
from z2s.imaging import from_b64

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
            if ev.data.image_jpeg_b64:
                image = from_b64(ev.data.image_jpeg_b64)
                self.alert_images[ev.run_id] = image
            # streams get the event without the (large) image; the page fetches alert.jpg
            ev = ev.model_copy(update={"data": ev.data.model_copy(update={"image_jpeg_b64": None})})
        for q in list(self._streams):
            if q.full():
                q.get_nowait()
            q.put_nowait(ev)
        if ev.kind == "alert" and ev.data.alert is not None:
            alert = ev.data.alert
            if alert.infrastructure:  # the cell needs a hand, not a sentence
                title = "Zero2Skill ALERT: the cell needs you"
                text = f"run {ev.run_id} waits: fix this and it goes on by itself."
            else:
                title = f"Zero2Skill ALERT: {alert.phase.value} phase needs you"
                text = (
                    f"run {ev.run_id}, episode {alert.episode_index + 1}: "
                    f"failed {alert.attempts} times. Reply with what to change."
                )
            self.notify(
                Notification(
                    kind="alert",
                    run_id=ev.run_id,
                    title=title,
                    text=text,
                    reasons=list(alert.reasons),
                    image_jpeg=image,
                    link=self._link(ev.run_id),
                )
            )
        elif ev.kind == "summary" or (ev.kind == "state" and ev.state.value == "ABORTED"):
            s = ev.data.summary
            text = (
                f"{s.successful_episodes}/{s.attempted_episodes} episodes "
                f"succeeded, {s.alerts} alerts, TpHM {s.tphm:.2f}"
                if s is not None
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
