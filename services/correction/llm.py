"""Any OpenAI-compatible LLM as the correction parser, with the ``Correction`` JSON schema as
its response format. The reply is validated by pydantic; an invalid one is re-asked once with
the validation error, then refused ("not understood"); a timeout or HTTP error is refused.
Refused corrections store nothing.
"""

from __future__ import annotations

import json

from pydantic import ValidationError

from schemas.memory import Correction, CorrectionKind, ParseRequest
from z2s.chat import ChatClient, ChatError, ChatTimeout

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
        self.chat = ChatClient(base_url, model, api_key, timeout_s)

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
        fmt = ChatClient.json_schema_format("Correction", Correction.model_json_schema())
        for attempt in range(2):
            try:
                text = await self.chat.complete(messages, response_format=fmt)
            except ChatTimeout:
                return _refused("the language model timed out; nothing was changed")
            except ChatError as exc:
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
        await self.chat.aclose()


def _refused(message: str) -> Correction:
    return Correction(kind=CorrectionKind.not_understood, message=message)
