"""The client for OpenAI-compatible chat-completions endpoints, shared by the VLM verifier, the
LLM correction parser and the LLM planner (not a service: no process of its own).

Errors::

    ChatError            the endpoint did not produce a reply's text
    └── ChatTimeout      it did not answer within the timeout
"""

from __future__ import annotations

from typing import Any

import httpx

__all__ = ["ChatClient", "ChatError", "ChatTimeout"]


class ChatError(Exception):
    pass


class ChatTimeout(ChatError):
    pass


class ChatClient:
    def __init__(
        self, base_url: str, model: str, api_key: str | None = None, timeout_s: float = 30.0
    ) -> None:
        headers = {"Authorization": f"Bearer {api_key}"} if api_key else {}
        self.url = base_url.rstrip("/") + "/chat/completions"
        self.model = model
        self._client = httpx.AsyncClient(timeout=timeout_s, headers=headers)

    @staticmethod
    def json_schema_format(name: str, schema: dict[str, Any]) -> dict[str, Any]:
        return {
            "type": "json_schema",
            "json_schema": {"name": name, "schema": schema, "strict": False},
        }

    async def complete(self, messages: list[dict[str, Any]], **options: Any) -> str:
        """The first choice's text; ``options`` go into the request body (max_tokens, ...)."""
        body = {"model": self.model, "messages": messages, "temperature": 0, **options}
        try:
            resp = await self._client.post(self.url, json=body)
        except httpx.TimeoutException as exc:
            raise ChatTimeout(f"{self.url} timed out") from exc
        except httpx.HTTPError as exc:
            raise ChatError(f"{type(exc).__name__}: {exc}") from exc
        if resp.status_code != 200:
            raise ChatError(f"HTTP {resp.status_code} from {self.url}")
        try:
            content = resp.json()["choices"][0]["message"]["content"]
        except (ValueError, KeyError, IndexError, TypeError) as exc:
            raise ChatError("the reply is not a chat completion") from exc
        if not isinstance(content, str) or not content.strip():
            # a null content (a refusal, a tool call, a length stop) is no reply at all
            raise ChatError("the chat completion carries no text")
        return content

    async def aclose(self) -> None:
        await self._client.aclose()
