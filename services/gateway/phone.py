"""The phone channel, inbound: Telegram Bot API updates and a signed generic JSON webhook.

Both end in :meth:`Operator.handle`: a sentence answering an ALERT becomes the run's feedback
(through the orchestrator, which sends it to the correction service), and the operator is told
what was understood and stored (with the rule it replaces), or asked to rephrase. The one word
"undo" (or ``/undo``), at any time, reverts the latest Corrective Memory change and says what
was undone. Slash commands: ``/status``, ``/confirm``, ``/pause``, ``/resume``, ``/abort``,
``/undo``.

Checks, in order, each refusing before anything changes:

- Telegram: ``X-Telegram-Bot-Api-Secret-Token`` must equal the configured secret (401), the body
  must be an Update (422), the chat must be allowed (403). A repeated ``update_id`` is answered
  200 ``duplicate`` (Telegram redelivers until it gets a 2xx) and applied no second time.
- Generic: ``X-Z2S-Timestamp`` within the replay window and ``X-Z2S-Signature`` the HMAC of
  timestamp + raw body (401), a valid body (422), an allowed sender (403), a ``delivery_id``
  not seen before (409).

Delivery ids are claimed before they are applied (so two concurrent copies apply once) and
kept on disk (so a gateway restart does not apply a redelivery); a delivery whose application
failed for an infrastructure reason (503) is released, so the sender's retry can apply it.
"""

from __future__ import annotations

import asyncio
import json
import logging
import time
from pathlib import Path

from fastapi import HTTPException
from pydantic import BaseModel, ConfigDict, Field

from schemas.base import Wire
from schemas.run import Feedback, PlanConfirm, RunAbort, RunPhase, RunPublic
from services.gateway.cluster import ClusterClient

__all__ = [
    "DeliveryLog",
    "Operator",
    "OperatorReply",
    "TelegramUpdate",
    "WebhookMessage",
]

log = logging.getLogger("z2s.gateway.phone")


class _TgChat(BaseModel):
    model_config = ConfigDict(extra="ignore")
    id: int


class _TgUser(BaseModel):
    model_config = ConfigDict(extra="ignore")
    id: int


class _TgMessage(BaseModel):
    model_config = ConfigDict(extra="ignore", populate_by_name=True)
    message_id: int
    date: int
    chat: _TgChat
    from_: _TgUser | None = Field(default=None, alias="from")
    text: str | None = None


class TelegramUpdate(BaseModel):
    """The part of Telegram's Update object the gateway reads (other fields are ignored)."""

    model_config = ConfigDict(extra="ignore")
    update_id: int
    message: _TgMessage | None = None
    edited_message: _TgMessage | None = None


class WebhookMessage(Wire):
    """The generic webhook's body."""

    delivery_id: str = Field(min_length=1, max_length=200)
    sender: str = Field(min_length=1, max_length=200)
    text: str = Field(min_length=1, max_length=2000)
    run_id: str | None = None  # None: the cell's current run


class OperatorReply(Wire):
    status: str  # "applied" | "duplicate" | "ignored"
    reply: str = ""  # what the operator is told
    run: RunPublic | None = None


class DeliveryLog:
    """Delivery ids already applied, per source, persisted as JSON lines."""

    def __init__(self, path: Path, keep_s: float = 7 * 24 * 3600) -> None:
        self.path = path
        self.keep_s = keep_s
        self._lock = asyncio.Lock()
        self._seen: dict[str, float] = {}
        path.parent.mkdir(parents=True, exist_ok=True)
        if path.exists():
            for line in path.read_text(encoding="utf-8").splitlines():
                try:
                    e = json.loads(line)
                    self._seen[e["key"]] = float(e["t"])
                except (ValueError, KeyError):
                    continue
            self._prune()

    def _prune(self) -> None:
        cutoff = time.time() - self.keep_s
        self._seen = {k: t for k, t in self._seen.items() if t >= cutoff}
        tmp = self.path.with_suffix(".tmp")
        tmp.write_text(
            "".join(json.dumps({"key": k, "t": t}) + "\n" for k, t in self._seen.items())
        )
        tmp.replace(self.path)

    async def claim(self, key: str) -> bool:
        """True the first time ``key`` is claimed (and records it); False for a repeat."""
        async with self._lock:
            if key in self._seen:
                return False
            t = time.time()
            self._seen[key] = t
            with self.path.open("a", encoding="utf-8") as f:
                f.write(json.dumps({"key": key, "t": t}) + "\n")
            return True

    async def release(self, key: str) -> None:
        async with self._lock:
            self._seen.pop(key, None)
            self._prune()


HELP = (
    "Commands: /status, /confirm, /pause, /resume, /abort, /undo; or answer an ALERT in a "
    'sentence ("undo" reverts the latest stored change).'
)


def _describe(run: RunPublic) -> str:
    s = run.summary
    text = (
        f"run {run.run_id}: {run.state.value}{' (paused)' if run.paused else ''}, "
        f"{run.episodes_done}/{run.target_episodes} episodes, {s.alerts} alerts"
    )
    if run.alert is not None:
        text += f"; ALERT in {run.alert.phase.value}: " + " | ".join(run.alert.reasons)
    return text


class Operator:
    """Turns one operator message into at most one command."""

    def __init__(self, cluster: ClusterClient) -> None:
        self.cluster = cluster

    async def handle(self, text: str, run_id: str | None = None) -> tuple[str, RunPublic]:
        text = text.strip()
        run = await self.cluster.status(run_id)
        command = text.split()[0].lower().split("@")[0] if text.startswith("/") else ""
        if command in ("/status", "/start", "/help"):
            return f"{_describe(run)}\n{HELP}", run
        if command == "/pause":
            run = await self.cluster.pause(run.run_id)
            return f"paused: {_describe(run)}", run
        if command == "/resume":
            run = await self.cluster.resume(run.run_id)
            return f"resumed: {_describe(run)}", run
        if command == "/abort":
            run = await self.cluster.abort(RunAbort(run_id=run.run_id, reason="aborted by phone"))
            return f"aborted: {_describe(run)}", run
        if command == "/confirm" or (
            run.state is RunPhase.await_confirm and text.lower() in ("yes", "ok", "confirm")
        ):
            run = await self.cluster.confirm(PlanConfirm(run_id=run.run_id))
            return f"plan confirmed: {_describe(run)}", run
        if command and command != "/undo":
            return f"unknown command {command}. {HELP}", run
        try:  # the orchestrator says which replies its state takes ("undo": any)
            said = "undo" if command == "/undo" else text
            run = await self.cluster.feedback(Feedback(run_id=run.run_id, utterance=said))
        except HTTPException as exc:
            if exc.status_code != 409:
                raise
            return (
                f"no ALERT is waiting, nothing was changed ({_describe(run)}). {HELP}",
                run,
            )
        if run.undo:
            return run.message, run  # "Undone: ..." or "Nothing was undone: ..."
        if run.read_back is not None:
            return run.read_back, run  # "Did you mean: ...? Answer yes, no, or rephrase"
        if run.state is RunPhase.await_feedback:
            return f"Not understood, nothing was changed: {run.message} Please rephrase.", run
        return f"Understood: {run.message}", run

    async def deliver(
        self, deliveries: DeliveryLog, key: str, text: str, run_id: str | None = None
    ) -> OperatorReply:
        """Apply one delivery exactly once (see the module docstring)."""
        if not await deliveries.claim(key):
            return OperatorReply(status="duplicate", reply="already applied")
        try:
            reply, run = await self.handle(text, run_id)
        except HTTPException as exc:
            if exc.status_code >= 500:
                await deliveries.release(key)
                raise
            return OperatorReply(status="applied", reply=f"refused: {exc.detail}")
        log.info("operator message %s applied to %s", key, run.run_id)
        return OperatorReply(status="applied", reply=reply, run=run)
