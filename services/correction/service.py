"""The correction service: ``correction/rpc/parse`` (ParseRequest -> Correction) and
``correction/rpc/answer`` (AnswerRequest -> Answer: the operator's yes or no to a reading read
back, see ``answers``).

Whatever the backend says, numbers are checked against the workspace guards here, so an
out-of-range value from either backend is refused with a message, never clipped.
"""

from __future__ import annotations

import asyncio
import logging

from schemas import endpoints as ep
from schemas.memory import (
    Answer,
    AnswerRequest,
    Correction,
    CorrectionKind,
    DepthOffset,
    Nudge,
    ParseRequest,
)
from schemas.workspace import GUARDS
from services.bus import Bus
from services.correction.answers import read_answer
from services.correction.config import CorrectionSettings
from services.correction.llm import LLMFailed, LLMParser
from services.correction.parser import EmbeddedParser

__all__ = ["CorrectionService", "check_bounds"]

log = logging.getLogger("z2s.correction")


def check_bounds(c: Correction) -> Correction:
    limit = GUARDS.depth_offset_abs_max_m
    for adj in [e.correction for e in c.entries] + list(c.one_shot):
        if isinstance(adj, DepthOffset) and abs(adj.offset_m) > limit:
            return Correction(
                kind=CorrectionKind.not_understood,
                message=(
                    f"Refused: depth offset {adj.offset_m:.3f} m exceeds |offset| <= {limit} m."
                ),
            )
        if isinstance(adj, Nudge) and max(abs(adj.dx_m), abs(adj.dy_m)) > limit:
            return Correction(
                kind=CorrectionKind.not_understood, message=(f"Refused: a nudge beyond {limit} m.")
            )
    return c


class CorrectionService:
    def __init__(self, bus: Bus, settings: CorrectionSettings) -> None:
        self.bus = bus
        self.settings = settings
        self.llm: LLMParser | None = None
        self.embedded: EmbeddedParser | None = None
        if settings.backend == "llm":
            assert settings.llm_base_url is not None
            self.llm = LLMParser(
                settings.llm_base_url,
                settings.llm_model,
                settings.llm_api_key,
                settings.llm_timeout_s,
            )

    async def setup(self) -> None:
        # the embedded parser serves, or stands behind the LLM when it fails; load the
        # embedding model before declaring ourselves alive
        self.embedded = await asyncio.to_thread(EmbeddedParser, None, self.settings.threshold)
        self.bus.serve(ep.PARSE, self.parse)
        self.bus.serve(ep.ANSWER, self.answer)

    async def run(self) -> None:
        await asyncio.Event().wait()

    async def answer(self, req: AnswerRequest) -> Answer:
        return read_answer(req)

    async def parse(self, req: ParseRequest) -> Correction:
        assert self.embedded is not None
        if self.llm is not None:
            try:
                return check_bounds(await self.llm.parse(req))
            except LLMFailed as exc:
                log.warning("%s; the embedded parser reads the sentence", exc)
                c = await asyncio.to_thread(self.embedded.parse, req)
                note = f" ({exc}; read by the embedded parser)"
                return check_bounds(c.model_copy(update={"message": c.message + note}))
        return check_bounds(await asyncio.to_thread(self.embedded.parse, req))
