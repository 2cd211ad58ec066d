"""The gateway's parts that need no cluster: signatures, delivery de-duplication, outboxes."""

from __future__ import annotations

import asyncio
import json
import time
from pathlib import Path

import pytest
from fastapi import FastAPI, Request
from fastapi.responses import JSONResponse

from services.gateway.notify import (
    GenericWebhookNotifier,
    Notification,
    NtfyNotifier,
    Outbox,
    TelegramNotifier,
)
from services.gateway.phone import DeliveryLog
from services.gateway.signing import sign, verify
from tests.chat_server import serve_app
from tests.conftest import free_port
from tests.phone_server import phone_server

pytestmark = pytest.mark.unit

JPEG = b"\xff\xd8\xff\xe0" + b"\x00" * 64


def test_signature_covers_timestamp_and_body() -> None:
    sig = sign("k", "1700000000", b'{"a":1}')
    assert verify("k", "1700000000", b'{"a":1}', sig)
    assert not verify("k", "1700000001", b'{"a":1}', sig)  # a replay with a fresh timestamp
    assert not verify("k", "1700000000", b'{"a":2}', sig)
    assert not verify("other", "1700000000", b'{"a":1}', sig)


async def test_delivery_is_claimed_once_even_concurrently_and_across_restarts(
    tmp_path: Path,
) -> None:
    path = tmp_path / "deliveries.jsonl"
    log = DeliveryLog(path)
    wins = await asyncio.gather(*(log.claim("telegram:7") for _ in range(20)))
    assert sum(wins) == 1
    assert await log.claim("telegram:8")
    again = DeliveryLog(path)  # the gateway restarted
    assert not await again.claim("telegram:7")
    await again.release("telegram:8")  # an application that failed can be retried
    assert await DeliveryLog(path).claim("telegram:8")


async def test_telegram_sends_photo_with_caption_and_text_without_image() -> None:
    with phone_server() as srv:
        box = Outbox(
            TelegramNotifier(f"{srv.base}/tg", "123:abc", [4242, 7]),
            attempts=1,
            backoff_s=0.01,
            timeout_s=5,
            maxsize=8,
        )
        box.start()
        box.post(Notification("alert", "r1", "ALERT", "collect failed", ["too far"], JPEG))
        box.post(Notification("reply", "r1", "", "Understood: stored", chat_id=4242))
        for _ in range(100):
            if box.sent == 2:
                break
            await asyncio.sleep(0.05)
        await box.close()
    assert box.sent == 2
    assert len(srv.photos) == 2  # both configured chats got the alert photo
    assert b'name="chat_id"\r\n\r\n4242' in srv.photos[0]
    assert b"too far" in srv.photos[0]
    assert JPEG in srv.photos[0]
    assert srv.messages == [{"bot": "bot123:abc", "chat_id": 4242, "text": "Understood: stored"}]


async def test_outbox_retries_with_backoff_until_the_endpoint_recovers() -> None:
    calls: list[tuple[float, dict[str, str], bytes]] = []
    app = FastAPI()

    @app.post("/hook")
    async def hook(request: Request) -> JSONResponse:
        calls.append((time.monotonic(), dict(request.headers), await request.body()))
        return JSONResponse({}, status_code=503 if len(calls) < 3 else 200)

    with serve_app(app) as port:
        box = Outbox(
            GenericWebhookNotifier(f"http://127.0.0.1:{port}/hook", "hook-secret"),
            attempts=5,
            backoff_s=0.1,
            timeout_s=5,
            maxsize=8,
        )
        box.start()
        box.post(Notification("run_end", "r1", "done", "3/3 episodes"))
        for _ in range(100):
            if box.sent:
                break
            await asyncio.sleep(0.05)
        await box.close()
    assert box.sent == 1
    assert len(calls) == 3
    assert calls[2][0] - calls[1][0] > calls[1][0] - calls[0][0]  # the wait doubled
    headers, body = calls[2][1], calls[2][2]
    assert verify("hook-secret", headers["x-z2s-timestamp"], body, headers["x-z2s-signature"])
    assert json.loads(body)["run_id"] == "r1"


async def test_a_notifier_that_is_down_never_blocks_post_and_gives_up() -> None:
    dead = f"http://127.0.0.1:{free_port()}/alerts"  # nothing listens
    box = Outbox(NtfyNotifier(dead), attempts=2, backoff_s=0.05, timeout_s=1, maxsize=2)
    box.start()
    for i in range(5):  # no await in between: post() returns without touching the network
        box.post(Notification("alert", f"r{i}", "ALERT", "reset failed"))
    assert (box.sent, box.failed) == (0, 0)
    assert box.dropped == 3  # the bounded queue kept the newest
    for _ in range(200):
        if box.failed == 2:
            break
        await asyncio.sleep(0.05)
    await box.close()
    assert (box.sent, box.failed) == (0, 2)


async def _until(box: Outbox, done: int, timeout_s: float = 10.0) -> None:
    for _ in range(int(timeout_s / 0.05)):
        if box.sent + box.failed >= done:
            return
        await asyncio.sleep(0.05)


async def test_a_refusal_retrying_cannot_change_is_not_retried() -> None:
    """A 403 (the bot was blocked, a wrong token): one try, counted failed, no hammering."""
    calls: list[float] = []
    app = FastAPI()

    @app.post("/tg/{bot}/sendMessage")
    async def send(bot: str) -> JSONResponse:
        calls.append(time.monotonic())
        body = {"ok": False, "error_code": 403, "description": "bot was blocked by the user"}
        return JSONResponse(body, status_code=403)

    with serve_app(app) as port:
        box = Outbox(
            TelegramNotifier(f"http://127.0.0.1:{port}/tg", "1:x", [5]),
            attempts=5,
            backoff_s=0.05,
            timeout_s=5,
            maxsize=8,
        )
        box.start()
        box.post(Notification("alert", "r1", "ALERT", "reset failed"))
        await _until(box, 1)
        await asyncio.sleep(0.3)  # time for retries, had there been any
        await box.close()
    assert (box.sent, box.failed) == (0, 1)
    assert len(calls) == 1


async def test_a_rate_limited_chat_is_retried_when_telegram_says_and_no_chat_gets_it_twice() -> (
    None
):
    """Two chats; Telegram answers 429 retry_after=1 for the second once: the retry waits the
    second it was told (not the 50 ms backoff) and goes to that chat alone."""
    got: list[tuple[int, float]] = []
    limited = {7: 1}
    app = FastAPI()

    @app.post("/tg/{bot}/sendMessage")
    async def send(bot: str, request: Request) -> JSONResponse:
        chat = int(json.loads(await request.body())["chat_id"])
        if limited.get(chat, 0):
            limited[chat] -= 1
            body = {"ok": False, "error_code": 429, "parameters": {"retry_after": 1}}
            return JSONResponse(body, status_code=429)
        got.append((chat, time.monotonic()))
        return JSONResponse({"ok": True, "result": {"message_id": len(got)}})

    with serve_app(app) as port:
        box = Outbox(
            TelegramNotifier(f"http://127.0.0.1:{port}/tg", "1:x", [5, 7]),
            attempts=3,
            backoff_s=0.05,
            timeout_s=5,
            maxsize=8,
        )
        box.start()
        t0 = time.monotonic()
        box.post(Notification("alert", "r1", "ALERT", "collect failed"))
        await _until(box, 1)
        await box.close()
    assert (box.sent, box.failed) == (1, 0)
    assert [c for c, _ in got] == [5, 7]
    assert got[1][1] - t0 >= 0.95  # it waited what Telegram asked


def test_a_gateway_reachable_from_the_network_refuses_the_published_token_and_no_token() -> None:
    from pydantic import SecretStr, ValidationError

    from services.gateway.config import DEV_TOKEN, GatewaySettings

    assert GatewaySettings(host="127.0.0.1").token_values() == [DEV_TOKEN]  # a laptop: fine
    for host in ("0.0.0.0", "192.168.1.20", "cell.lab.example"):
        with pytest.raises(ValidationError, match="published"):
            GatewaySettings(host=host)
        with pytest.raises(ValidationError, match="none is set"):
            GatewaySettings(host=host, tokens=[])
        own = GatewaySettings(host=host, tokens=[SecretStr("a-long-secret-of-this-cell")])
        assert own.token_values() == ["a-long-secret-of-this-cell"]


async def test_a_chat_completion_with_null_content_is_no_reply() -> None:
    from z2s.chat import ChatClient, ChatError

    app = FastAPI()

    @app.post("/v1/chat/completions")
    async def complete() -> JSONResponse:
        message = {"role": "assistant", "content": None, "refusal": "I can't help with that"}
        return JSONResponse({"choices": [{"index": 0, "message": message}]})

    with serve_app(app) as port:
        client = ChatClient(f"http://127.0.0.1:{port}/v1", "m")
        with pytest.raises(ChatError, match="no text"):
            await client.complete([{"role": "user", "content": "hi"}])
        await client.aclose()
