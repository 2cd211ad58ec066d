"""Any OpenAI-compatible VLM endpoint as the verifier (chat completions, images as base64).

Infrastructure faults are data, not exceptions: a timeout, a dropped connection, an HTTP error
or a reply without choices yields UNKNOWN with ``infrastructure_error`` set.
"""

from __future__ import annotations

import base64
import time

import cv2
import httpx
import numpy as np

from schemas.verification import Verdict, VerdictValue
from services.verification.verdict import PREAMBLE, parse_verdict

__all__ = ["VLMClient", "encode_jpeg"]


def encode_jpeg(rgb: np.ndarray, quality: int = 85) -> str:
    ok, buf = cv2.imencode(".jpg", rgb[:, :, ::-1], [cv2.IMWRITE_JPEG_QUALITY, quality])
    if not ok:
        raise ValueError("JPEG encoding failed")
    return base64.b64encode(buf.tobytes()).decode()


class VLMClient:
    def __init__(
        self, base_url: str, model: str, api_key: str | None = None, timeout_s: float = 30.0
    ) -> None:
        headers = {"Authorization": f"Bearer {api_key}"} if api_key else {}
        self.url = base_url.rstrip("/") + "/chat/completions"
        self.model = model
        self._client = httpx.AsyncClient(timeout=timeout_s, headers=headers)

    def request_body(self, prompt: str, images: list[np.ndarray]) -> dict[str, object]:
        content: list[dict[str, object]] = [{"type": "text", "text": prompt}]
        for img in images:
            content.append(
                {
                    "type": "image_url",
                    "image_url": {"url": f"data:image/jpeg;base64,{encode_jpeg(img)}"},
                }
            )
        return {
            "model": self.model,
            "messages": [
                {"role": "system", "content": PREAMBLE},
                {"role": "user", "content": content},
            ],
            "max_tokens": 120,
            "temperature": 0,
        }

    async def verify(self, prompt: str, images: list[np.ndarray]) -> Verdict:
        start = time.monotonic()

        def unknown(reason: str) -> Verdict:
            return Verdict(
                verdict=VerdictValue.unknown,
                justification=reason,
                prompt=prompt,
                infrastructure_error=True,
                backend="vlm",
                latency_s=time.monotonic() - start,
            )

        try:
            resp = await self._client.post(self.url, json=self.request_body(prompt, images))
        except httpx.TimeoutException:
            return unknown(f"infrastructure: the VLM call timed out ({self.url})")
        except httpx.HTTPError as exc:
            return unknown(f"infrastructure: {type(exc).__name__}: {exc}")
        if resp.status_code != 200:
            return unknown(f"infrastructure: HTTP {resp.status_code} from {self.url}")
        try:
            text = str(resp.json()["choices"][0]["message"]["content"])
        except (ValueError, KeyError, IndexError, TypeError):
            return unknown("infrastructure: the reply is not a chat completion")
        verdict, why = parse_verdict(text)
        return Verdict(
            verdict=verdict,
            justification=why,
            prompt=prompt,
            raw_reply=text,
            backend="vlm",
            latency_s=time.monotonic() - start,
        )

    async def aclose(self) -> None:
        await self._client.aclose()
