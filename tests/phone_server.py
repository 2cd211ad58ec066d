"""Real local HTTP stand-ins for the outbound notification endpoints: Telegram's Bot API
(``/tg/bot<token>/sendMessage`` and ``sendPhoto``) and a generic webhook receiver (``/hook``).

Everything received is recorded; ``hold_photos`` makes sendPhoto hang until released, as a slow
or stuck provider would."""

from __future__ import annotations

import asyncio
import json
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

from fastapi import FastAPI, Request
from fastapi.responses import JSONResponse

from tests.chat_server import serve_app

__all__ = ["PhoneServer", "phone_server"]


@dataclass
class PhoneServer:
    messages: list[dict[str, Any]] = field(default_factory=list)  # sendMessage bodies
    photos: list[bytes] = field(default_factory=list)  # raw multipart bodies of sendPhoto
    hooks: list[tuple[dict[str, str], bytes]] = field(default_factory=list)
    hold_photos: threading.Event = field(default_factory=threading.Event)  # set: hang
    photos_pending: int = 0
    port: int = 0

    def __post_init__(self) -> None:
        self.app = FastAPI()
        self._release = threading.Event()

        @self.app.post("/tg/{bot}/sendMessage")
        async def send_message(bot: str, request: Request) -> JSONResponse:
            self.messages.append({"bot": bot, **json.loads(await request.body())})
            return JSONResponse({"ok": True, "result": {"message_id": len(self.messages)}})

        @self.app.post("/tg/{bot}/sendPhoto")
        async def send_photo(bot: str, request: Request) -> JSONResponse:
            self.photos.append(await request.body())
            if self.hold_photos.is_set():
                self.photos_pending += 1
                try:
                    for _ in range(600):
                        if self._release.is_set():
                            break
                        await asyncio.sleep(0.1)
                finally:
                    self.photos_pending -= 1
            return JSONResponse({"ok": True, "result": {"message_id": len(self.photos)}})

        @self.app.post("/hook")
        async def hook(request: Request) -> JSONResponse:
            self.hooks.append((dict(request.headers), await request.body()))
            return JSONResponse({"ok": True})

    def release(self) -> None:
        self.hold_photos.clear()
        self._release.set()

    @property
    def base(self) -> str:
        return f"http://127.0.0.1:{self.port}"


@contextmanager
def phone_server() -> Iterator[PhoneServer]:
    srv = PhoneServer()
    with serve_app(srv.app) as port:
        srv.port = port
        yield srv
