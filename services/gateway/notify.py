"""Outbound notifications: Telegram Bot API, an ntfy-style push, and a signed generic webhook.

Each configured channel gets a :class:`Outbox`: a bounded queue drained by its own task, with
retries and exponential backoff (with jitter, so many cells coming back at once do not retry in
step). A refusal that retrying cannot change (a 4xx other than 408 and 429: a wrong token, a
chat that blocked the bot) is not retried; a 429 waits what the provider asked for (Telegram's
``parameters.retry_after``, or ``Retry-After``). A Telegram notification for several chats is
never sent twice to a chat that already got it. ``post()`` never waits on the network, so a
channel that is down or slow never delays the run (the orchestrator does not even know
notifications exist: the gateway derives them from ``orchestrator/events``). When a queue is
full the oldest notification is dropped and counted.
"""

from __future__ import annotations

import asyncio
import base64
import contextlib
import json
import logging
import random
import time
from dataclasses import dataclass, field
from typing import Protocol

import httpx

from services.gateway.config import GatewaySettings
from services.gateway.signing import sign

__all__ = [
    "DeliveryError",
    "GenericWebhookNotifier",
    "Notification",
    "Notifier",
    "NtfyNotifier",
    "Outbox",
    "TelegramNotifier",
    "notifiers_from",
]

log = logging.getLogger("z2s.gateway.notify")


@dataclass
class Notification:
    kind: str  # "alert" | "run_end" | "reply"
    run_id: str
    title: str
    text: str
    reasons: list[str] = field(default_factory=list)
    image_jpeg: bytes | None = None
    link: str | None = None
    chat_id: int | None = None  # a reply to one Telegram chat; None: every configured chat
    served: set[str] = field(default_factory=set)  # "<channel>:<chat>" already delivered to

    def body(self) -> str:
        lines = [self.text, *(f"- {r}" for r in self.reasons)]
        if self.link:
            lines.append(self.link)
        return "\n".join(lines)


class Notifier(Protocol):
    name: str

    async def deliver(self, client: httpx.AsyncClient, n: Notification) -> None:
        """Send once; raise on any failure (the outbox retries)."""
        ...


MAX_RETRY_AFTER_S = 600.0  # a provider asking for a longer pause is waited this long at most


class DeliveryError(RuntimeError):
    """One failed send. ``permanent``: sending it again cannot succeed; ``retry_after_s``: the
    provider said how long to wait before the next try."""

    def __init__(
        self, message: str, *, permanent: bool = False, retry_after_s: float | None = None
    ) -> None:
        super().__init__(message)
        self.permanent = permanent
        self.retry_after_s = retry_after_s


def _retry_after(resp: httpx.Response) -> float | None:
    try:  # Telegram: {"ok": false, "error_code": 429, "parameters": {"retry_after": 5}}
        after = resp.json().get("parameters", {}).get("retry_after")
        if isinstance(after, int | float) and after >= 0:
            return float(after)
    except (ValueError, AttributeError):
        pass
    header = resp.headers.get("Retry-After", "")
    try:
        return max(0.0, float(header)) if header else None
    except ValueError:
        return None  # an HTTP date: fall back to the backoff


def _check(resp: httpx.Response) -> None:
    code = resp.status_code
    if code < 300:
        return
    raise DeliveryError(
        f"HTTP {code}: {resp.text[:200]}",
        permanent=400 <= code < 500 and code not in (408, 429),
        retry_after_s=_retry_after(resp) if code in (429, 503) else None,
    )


class TelegramNotifier:
    """``sendMessage`` for text, ``sendPhoto`` (multipart, caption) when there is an image."""

    name = "telegram"

    def __init__(self, api_base: str, bot_token: str, chats: list[int]) -> None:
        self.base = f"{api_base.rstrip('/')}/bot{bot_token}"
        self.chats = chats

    async def deliver(self, client: httpx.AsyncClient, n: Notification) -> None:
        chats = [n.chat_id] if n.chat_id is not None else self.chats
        text = f"{n.title}\n{n.body()}" if n.title else n.body()
        for chat in chats:
            if f"{self.name}:{chat}" in n.served:
                continue  # a retry: this chat has it already
            if n.image_jpeg:
                resp = await client.post(
                    f"{self.base}/sendPhoto",
                    data={"chat_id": str(chat), "caption": text[:1024]},
                    files={"photo": ("head.jpg", n.image_jpeg, "image/jpeg")},
                )
            else:
                resp = await client.post(
                    f"{self.base}/sendMessage", json={"chat_id": chat, "text": text[:4096]}
                )
            _check(resp)
            if not resp.json().get("ok", False):
                raise DeliveryError(f"telegram refused: {resp.text[:200]}", permanent=True)
            n.served.add(f"{self.name}:{chat}")


def _header(value: str) -> str:
    return value.encode("ascii", "replace").decode("ascii").replace("\n", " ")


class NtfyNotifier:
    """ntfy's publish format: the message as the body (or the image as an attachment with the
    message in a header), ``Title``/``Tags``/``Priority`` headers."""

    name = "ntfy"

    def __init__(self, url: str, token: str | None = None) -> None:
        self.url = url
        self.token = token

    async def deliver(self, client: httpx.AsyncClient, n: Notification) -> None:
        if n.chat_id is not None:
            return  # replies to one Telegram chat are not broadcast
        headers = {
            "Title": _header(n.title),
            "Tags": "warning" if n.kind == "alert" else "white_check_mark",
            "Priority": "high" if n.kind == "alert" else "default",
        }
        if n.link:
            headers["Click"] = n.link
        if self.token:
            headers["Authorization"] = f"Bearer {self.token}"
        if n.image_jpeg:
            headers |= {"Filename": "head.jpg", "Message": _header(n.body())}
            resp = await client.put(self.url, content=n.image_jpeg, headers=headers)
        else:
            resp = await client.post(self.url, content=n.body().encode(), headers=headers)
        _check(resp)


class GenericWebhookNotifier:
    """A JSON POST, signed like the inbound webhook (``X-Z2S-Timestamp``, ``X-Z2S-Signature``)
    when a secret is configured."""

    name = "webhook"

    def __init__(self, url: str, secret: str | None) -> None:
        self.url = url
        self.secret = secret

    async def deliver(self, client: httpx.AsyncClient, n: Notification) -> None:
        if n.chat_id is not None:
            return
        body = json.dumps(
            {
                "kind": n.kind,
                "run_id": n.run_id,
                "title": n.title,
                "text": n.text,
                "reasons": n.reasons,
                "link": n.link,
                "image_jpeg_b64": base64.b64encode(n.image_jpeg).decode() if n.image_jpeg else None,
            }
        ).encode()
        headers = {"Content-Type": "application/json"}
        if self.secret:
            ts = str(int(time.time()))
            headers |= {"X-Z2S-Timestamp": ts, "X-Z2S-Signature": sign(self.secret, ts, body)}
        resp = await client.post(self.url, content=body, headers=headers)
        _check(resp)


class Outbox:
    """One channel's queue and sender task: retries with backoff, never blocks ``post``."""

    def __init__(
        self,
        notifier: Notifier,
        *,
        attempts: int,
        backoff_s: float,
        timeout_s: float,
        maxsize: int,
    ) -> None:
        self.notifier = notifier
        self.attempts = attempts
        self.backoff_s = backoff_s
        self.timeout_s = timeout_s
        self.queue: asyncio.Queue[Notification] = asyncio.Queue(maxsize)
        self.sent = 0
        self.failed = 0
        self.dropped = 0
        self._task: asyncio.Task[None] | None = None

    def start(self) -> None:
        self._task = asyncio.get_running_loop().create_task(
            self._drain(), name=f"notify.{self.notifier.name}"
        )

    async def close(self) -> None:
        if self._task is not None:
            self._task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await self._task

    def post(self, n: Notification) -> None:
        if self.queue.full():
            self.queue.get_nowait()
            self.dropped += 1
            log.warning("%s: queue full, dropped the oldest notification", self.notifier.name)
        self.queue.put_nowait(n)

    async def _drain(self) -> None:
        async with httpx.AsyncClient(timeout=self.timeout_s) as client:
            while True:
                n = await self.queue.get()
                await self._send(client, n)

    async def _send(self, client: httpx.AsyncClient, n: Notification) -> None:
        delay = self.backoff_s
        for attempt in range(1, self.attempts + 1):
            try:
                await self.notifier.deliver(client, n)
            except (httpx.HTTPError, RuntimeError, ValueError) as exc:
                permanent = isinstance(exc, DeliveryError) and exc.permanent
                log.warning(
                    "%s: %s notification for %s failed (attempt %d/%d%s): %s",
                    self.notifier.name,
                    n.kind,
                    n.run_id,
                    attempt,
                    self.attempts,
                    ", not retried: the provider refused it" if permanent else "",
                    exc,
                )
                if permanent:
                    break
                if attempt < self.attempts:
                    after = exc.retry_after_s if isinstance(exc, DeliveryError) else None
                    if after is not None:
                        await asyncio.sleep(min(after, MAX_RETRY_AFTER_S))
                    else:
                        await asyncio.sleep(delay * random.uniform(0.75, 1.25))
                        delay *= 2
                continue
            self.sent += 1
            return
        self.failed += 1


def notifiers_from(settings: GatewaySettings) -> list[Notifier]:
    out: list[Notifier] = []
    if settings.telegram_bot_token is not None:
        out.append(
            TelegramNotifier(
                settings.telegram_api_base,
                settings.telegram_bot_token.get_secret_value(),
                settings.telegram_notify_chats or settings.telegram_allowed_chats,
            )
        )
    if settings.ntfy_url:
        token = settings.ntfy_token.get_secret_value() if settings.ntfy_token else None
        out.append(NtfyNotifier(settings.ntfy_url, token))
    if settings.notify_webhook_url:
        secret = settings.webhook_secret.get_secret_value() if settings.webhook_secret else None
        out.append(GenericWebhookNotifier(settings.notify_webhook_url, secret))
    return out
