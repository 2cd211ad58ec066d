"""Any OpenAI-compatible VLM endpoint as the verifier (chat completions, images as base64).

Infrastructure faults are data, not exceptions: a timeout, a dropped connection, an HTTP error
or a reply without choices yields UNKNOWN with ``infrastructure_error`` set.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from schemas.verification import Verdict, VerdictValue
from services.verification.verdict import PREAMBLE, parse_verdict
from z2s.chat import ChatClient, ChatError, ChatTimeout
from z2s.imaging import encode_jpeg, to_b64

__all__ = ["VLMClient"]


class VLMClient:
    def __init__(
        self, base_url: str, model: str, api_key: str | None = None, timeout_s: float = 30.0
    ) -> None:
        self.chat = ChatClient(base_url, model, api_key, timeout_s)

    @staticmethod
    def messages(prompt: str, images: list[np.ndarray]) -> list[dict[str, Any]]:
        content: list[dict[str, object]] = [{"type": "text", "text": prompt}]
        for img in images:
            content.append(
                {
                    "type": "image_url",
                    "image_url": {"url": f"data:image/jpeg;base64,{to_b64(encode_jpeg(img))}"},
                }
            )
        return [{"role": "system", "content": PREAMBLE}, {"role": "user", "content": content}]

    async def verify(self, prompt: str, images: list[np.ndarray]) -> Verdict:
        start = time.monotonic()
        try:
            text = await self.chat.complete(self.messages(prompt, images), max_tokens=120)
        except ChatTimeout:
            reason = f"infrastructure: the VLM call timed out ({self.chat.url})"
        except ChatError as exc:
            reason = f"infrastructure: {exc}"
        else:
            verdict, why = parse_verdict(text)
            return Verdict(
                verdict=verdict,
                justification=why,
                prompt=prompt,
                raw_reply=text,
                backend="vlm",
                latency_s=time.monotonic() - start,
            )
        return Verdict(
            verdict=VerdictValue.unknown,
            justification=reason,
            prompt=prompt,
            infrastructure_error=True,
            backend="vlm",
            latency_s=time.monotonic() - start,
        )

    async def aclose(self) -> None:
        await self.chat.aclose()
