"""Any OpenAI-compatible LLM as the correction parser, with the ``Correction`` JSON schema as
its response format, and the ALERT's context and the current memory in the request. The reply
is validated by pydantic; an invalid one is re-asked once with the validation error. A reply
with a number beyond its bound (a depth offset past the workspace guard) is refused at once,
not re-asked: asked again, a model would clip it. A reply that is still invalid, a timeout or an
HTTP error raises :class:`LLMFailed`: the correction service then reads the sentence with the
embedded parser, never with a guess.
"""

from __future__ import annotations

import json
from typing import Any

from pydantic import ValidationError

from schemas.memory import Correction, ParseRequest
from services.correction.bounds import refusal
from z2s.chat import ChatClient, ChatError, ChatTimeout

__all__ = ["SYSTEM_PROMPT", "LLMFailed", "LLMParser"]


class LLMFailed(Exception):
    """The language model gave no usable reading (timeout, HTTP error, invalid twice)."""


SYSTEM_PROMPT = (
    "You turn a robot operator's sentence into a structured correction for a data-collection "
    "robot. Decide whether it should persist (stored as Corrective Memory entries with a "
    "trigger, a correction and a scope, applied on every later round) or apply once "
    "(one_shot), or whether you did not understand it (not_understood, with a message asking "
    "to rephrase). If you are unsure what the operator meant, answer read_back with your best "
    "reading: it is asked back before anything changes. Never store a rule that says the "
    "opposite of the sentence. 'state' is the ALERT being answered (its phase, reasons, "
    "objects, containers and the arm each object's task used): resolve 'it', 'that one' and "
    "'the other arm' from it. 'memory' holds the rules in force; a new rule that contradicts "
    "or refines one of them needs only be given as a new entry: the memory folds it in. A "
    "containment rule for some objects only names them in its trigger's objects. Lengths are "
    "in metres; give every number as the operator said it, never clipped to a limit (one "
    "beyond its limit is refused). Reply with JSON only, matching the schema."
)


_BOUNDS = frozenset({"minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"})


def _unbounded(schema: dict[str, Any]) -> dict[str, Any]:
    """The response schema without numeric bounds: a server that constrains decoding to the
    schema would otherwise clip "8 cm deeper" to the guard; the reply is validated (and such a
    number refused) against the full schema."""

    def strip(node: Any) -> Any:
        if isinstance(node, dict):
            number = node.get("type") in ("number", "integer")
            return {k: strip(v) for k, v in node.items() if not (number and k in _BOUNDS)}
        if isinstance(node, list):
            return [strip(v) for v in node]
        return node

    out: dict[str, Any] = strip(schema)
    return out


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
        fmt = ChatClient.json_schema_format(
            "Correction", _unbounded(Correction.model_json_schema())
        )
        for attempt in range(2):
            try:
                text = await self.chat.complete(messages, response_format=fmt)
            except ChatTimeout:
                raise LLMFailed("the language model timed out") from None
            except ChatError as exc:
                raise LLMFailed(f"the language model failed ({exc})") from exc
            try:
                return Correction.model_validate_json(text)
            except ValidationError as exc:
                refused = refusal(exc)
                if refused is not None:
                    return refused
                if attempt == 0:
                    messages += [
                        {"role": "assistant", "content": text},
                        {
                            "role": "user",
                            "content": "That reply does not match the schema: "
                            f"{exc.errors()[0]['msg']} at {exc.errors()[0]['loc']}. Reply again.",
                        },
                    ]
        raise LLMFailed("the language model's reply did not match the schema twice")

    async def aclose(self) -> None:
        await self.chat.aclose()
