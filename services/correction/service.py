"""The correction service: ``correction/rpc/parse`` (ParseRequest -> Correction) and
``correction/rpc/answer`` (AnswerRequest -> Answer: the operator's yes or no to a reading read
back, see ``answers``).

Whatever the backend says, its numbers are held to their schema's bounds (the workspace guards
among them, :mod:`schemas.memory`): a reading with a value beyond one, from either backend, is
refused with a message (:mod:`services.correction.bounds`), never clipped, and never a crash.
"""

from __future__ import annotations

import asyncio
import logging

from pydantic import ValidationError

from schemas import endpoints as ep
from schemas.memory import Answer, AnswerRequest, Correction, ParseRequest
from services.bus import Bus
from services.correction.answers import read_answer
from services.correction.bounds import check_bounds, refusal
from services.correction.config import CorrectionSettings
from services.correction.llm import LLMFailed, LLMParser
from services.correction.parser import EmbeddedParser
from services.correction.reader import LearnedReader

__all__ = ["CorrectionService"]

log = logging.getLogger("z2s.correction")


class CorrectionService:
    def __init__(self, bus: Bus, settings: CorrectionSettings) -> None:
        self.bus = bus
        self.settings = settings
        self.llm: LLMParser | None = None
        self.embedded: EmbeddedParser | LearnedReader | None = None
        if settings.backend == "llm":
            assert settings.llm_base_url is not None
            self.llm = LLMParser(
                settings.llm_base_url,
                settings.llm_model,
                settings.llm_api_key,
                settings.llm_timeout_s,
            )

    async def setup(self) -> None:
        # the embedded reader serves, or stands behind the LLM when it fails; load its model
        # before declaring ourselves alive
        if self.settings.backend == "learned":
            self.embedded = await asyncio.to_thread(LearnedReader)
        else:
            self.embedded = await asyncio.to_thread(EmbeddedParser, None, self.settings.threshold)
        self.bus.serve(ep.PARSE, self.parse)
        self.bus.serve(ep.ANSWER, self.answer)

    async def run(self) -> None:
        await asyncio.Event().wait()

    async def answer(self, req: AnswerRequest) -> Answer:
        return read_answer(req)

    async def parse(self, req: ParseRequest) -> Correction:
        if self.llm is not None:
            try:
                return check_bounds(await self.llm.parse(req))
            except LLMFailed as exc:
                log.warning("%s; the embedded parser reads the sentence", exc)
                c = await self._embedded(req)
                note = f" ({exc}; read by the embedded parser)"
                return check_bounds(c.model_copy(update={"message": c.message + note}))
        return check_bounds(await self._embedded(req))

    async def _embedded(self, req: ParseRequest) -> Correction:
        assert self.embedded is not None
        try:
            return await asyncio.to_thread(self.embedded.parse, req)
        except ValidationError as exc:  # a number it read beyond its bound: refused, not a crash
            refused = refusal(exc)
            if refused is None:
                raise
            return refused
