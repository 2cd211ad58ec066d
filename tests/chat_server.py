"""A real local HTTP server speaking the OpenAI chat-completions wire format, standing in for a
remote VLM or LLM. Its behaviour is chosen by the first path segment of the base URL:

    /yes /no       a reply starting with that verdict
    /garbage       a reply with no verdict
    /slow          answers after 10 s (for timeouts)
    /error         HTTP 500
    /script        replies popped from ``ChatServer.script`` (for LLM tests), then "{}"

Every request body is kept in ``ChatServer.requests`` so tests can check the wire format.
"""

from __future__ import annotations

import asyncio
import socket
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import uvicorn
from fastapi import FastAPI, Request
from fastapi.responses import JSONResponse


class ChatServer:
    def __init__(self) -> None:
        self.requests: list[dict[str, Any]] = []
        self.script: list[str] = []
        self.app = FastAPI()
        self.app.post("/{mode}/v1/chat/completions")(self._chat)
        self.port = 0

    async def _chat(self, mode: str, request: Request) -> JSONResponse:
        body = await request.json()
        self.requests.append(body)
        match mode:
            case "yes":
                text = "YES. Every object is where the criterion wants it."
            case "no":
                text = "NO. The banana is still on the table."
            case "garbage":
                text = "I am not sure what you are asking about these images."
            case "slow":
                await asyncio.sleep(10)
                text = "YES. Too late."
            case "error":
                return JSONResponse({"error": "overloaded"}, status_code=500)
            case "script":
                text = self.script.pop(0) if self.script else "{}"
            case _:
                return JSONResponse({"error": f"unknown mode {mode}"}, status_code=404)
        return JSONResponse(
            {
                "id": "chatcmpl-test",
                "object": "chat.completion",
                "created": int(time.time()),
                "model": body.get("model", "test"),
                "choices": [
                    {
                        "index": 0,
                        "finish_reason": "stop",
                        "message": {"role": "assistant", "content": text},
                    }
                ],
            }
        )

    def url(self, mode: str) -> str:
        return f"http://127.0.0.1:{self.port}/{mode}/v1"


@contextmanager
def serve_app(app: FastAPI) -> Iterator[int]:
    """Serve ``app`` with uvicorn on a free loopback port in a thread; yields the port."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = int(s.getsockname()[1])
    server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 10
    while not server.started and time.monotonic() < deadline:
        time.sleep(0.02)
    try:
        yield port
    finally:
        server.should_exit = True
        thread.join(timeout=10)


@contextmanager
def chat_server() -> Iterator[ChatServer]:
    srv = ChatServer()
    with serve_app(srv.app) as port:
        srv.port = port
        yield srv
