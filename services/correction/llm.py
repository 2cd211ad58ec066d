"""Any OpenAI-compatible LLM as the correction parser, with the ``Correction`` JSON schema as
its response format. The reply is validated by pydantic; an invalid one is re-asked once with
the validation error, then refused ("not understood"); a timeout or HTTP error is refused.
Refused corrections store nothing.
"""

from __future__ import annotations

import json

import httpx
from pydantic import ValidationError

from schemas.memory import Correction, CorrectionKind, ParseRequest

__all__ = ["SYSTEM_PROMPT", "LLMParser"]

SYSTEM_PROMPT = (
    "You turn a robot operator's sentence into a structured correction for a data-collection "
    "robot. Decide whether it should persist (stored as Corrective Memory entries with a "
    "trigger, a correction and a scope, applied on every later round) or apply once "
    "(one_shot), or whether you did not understand it (not_understood, with a message asking "
    "to rephrase). Lengths are in metres. Reply with JSON only, matching the schema."
)


class LLMParser:
    def __init__(
        self, base_url: str, model: str, api_key: str | None = None, timeout_s: float = 30.0
    ) -> None:
        headers = {"Authorization": f"Bearer {api_key}"} if api_key else {}
        self.url = base_url.rstrip("/") + "/chat/completions"
        self.model = model
        self._client = httpx.AsyncClient(timeout=timeout_s, headers=headers)

    async def parse(self, req: ParseRequest) -> Correction:
        messages: list[dict[str, str]] = [
            {"role": "system", "content": SYSTEM_PROMPT},
            {
                "role": "user",
                "content": json.dumps(
                    {
                        "utterance": req.utterance,
                        "state": req.context.model_dump(mode="json"),
                        "memory": [e.model_dump(mode="json") for e in req.memory],
                    }
                ),
            },
        ]
        for attempt in range(2):
            try:
                resp = await self._client.post(
                    self.url,
                    json={
                        "model": self.model,
                        "messages": messages,
                        "temperature": 0,
                        "response_format": {
                            "type": "json_schema",
                            "json_schema": {
                                "name": "Correction",
                                "schema": Correction.model_json_schema(),
                                "strict": False,
                            },
                        },
                    },
                )
                resp.raise_for_status()
                text = str(resp.json()["choices"][0]["message"]["content"])
            except httpx.TimeoutException:
                return _refused("the language model timed out; nothing was changed")
            except (httpx.HTTPError, KeyError, IndexError, ValueError, TypeError) as exc:
                return _refused(f"the language model failed ({exc}); nothing was changed")
            try:
                return Correction.model_validate_json(text)
            except ValidationError as exc:
                if attempt == 0:
                    messages += [
                        {"role": "assistant", "content": text},
                        {
                            "role": "user",
                            "content": "That reply does not match the schema: "
                            f"{exc.errors()[0]['msg']} at {exc.errors()[0]['loc']}. Reply again.",
                        },
                    ]
        return _refused("I could not turn that into a correction; please rephrase.")

    async def aclose(self) -> None:
        await self._client.aclose()


def _refused(message: str) -> Correction:
    return Correction(kind=CorrectionKind.not_understood, message=message)
