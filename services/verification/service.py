"""The verification service: ``verification/rpc/verify`` (VerifyRequest -> Verdict).

Takes fresh frames from the requested cameras (produced after the request), renders the prompt
from the criterion in force (or uses the override), and asks the configured backend. A silent
camera or an unreachable backend gives UNKNOWN with ``infrastructure_error``, never a pass.
"""

from __future__ import annotations

import asyncio
import logging
import time

from schemas import endpoints as ep
from schemas.criteria import render_prompt
from schemas.sim import GroundTruth, GroundTruthRequest
from schemas.verification import Verdict, VerdictValue, VerifyRequest
from services.bus import Bus, RpcError
from services.verification.config import VerifySettings
from services.verification.judge import judge
from services.verification.verdict import parse_verdict
from services.verification.vlm import VLMClient
from z2s.imaging import ImageDecodeError, decode_image, from_b64

__all__ = ["VerificationService"]

log = logging.getLogger("z2s.verification")


class VerificationService:
    def __init__(self, bus: Bus, settings: VerifySettings) -> None:
        self.bus = bus
        self.settings = settings
        self.vlm: VLMClient | None = None
        if settings.backend == "vlm":
            assert settings.vlm_base_url is not None
            self.vlm = VLMClient(
                settings.vlm_base_url,
                settings.vlm_model,
                settings.vlm_api_key,
                settings.vlm_timeout_s,
            )

    async def setup(self) -> None:
        self.bus.serve(ep.VERIFY, self.verify)

    async def run(self) -> None:
        import asyncio

        await asyncio.Event().wait()

    async def verify(self, req: VerifyRequest) -> Verdict:
        prompt = req.prompt or render_prompt(req.criterion)
        start = time.monotonic()
        if req.images_png_b64 is not None:
            return await self._offline(req, prompt, start)
        # fresh frames from every camera at once (each capture waits for a new frame)
        captures = await asyncio.gather(
            *(self.bus.capture(ep.camera(c), req.fresh_timeout_s) for c in req.cameras),
            return_exceptions=True,
        )
        images = []
        for cam, frame in zip(req.cameras, captures, strict=True):
            if isinstance(frame, BaseException):
                if not isinstance(frame, TimeoutError):
                    raise frame
                return Verdict(
                    verdict=VerdictValue.unknown,
                    prompt=prompt,
                    justification=f"infrastructure: camera {cam!r} is silent",
                    infrastructure_error=True,
                    backend=self.settings.backend,
                )
            images.append(frame.arrays["rgb"])
        if self.vlm is not None:
            return await self.vlm.verify(prompt, images)
        try:
            truth = await self.bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())
        except RpcError as exc:
            return Verdict(
                verdict=VerdictValue.unknown,
                prompt=prompt,
                justification=f"infrastructure: scene judge has no scene: {exc}",
                infrastructure_error=True,
                backend="embedded",
            )
        return self._judge(req, truth, prompt, start)

    def _judge(self, req: VerifyRequest, truth: GroundTruth, prompt: str, start: float) -> Verdict:
        reply = judge(req.criterion, truth, req.seed)
        verdict, why = parse_verdict(reply)
        return Verdict(
            verdict=verdict,
            justification=why,
            prompt=prompt,
            raw_reply=reply,
            backend="embedded",
            latency_s=time.monotonic() - start,
        )

    async def _offline(self, req: VerifyRequest, prompt: str, start: float) -> Verdict:
        """Re-judge stored observations: the VLM sees the stored images, the scene judge the
        stored scene state."""
        assert req.images_png_b64 is not None
        if self.vlm is not None:
            images = []
            for b64 in req.images_png_b64.values():
                try:
                    images.append(decode_image(from_b64(b64)))
                except ImageDecodeError as exc:
                    log.warning("a stored image is unreadable: %s", exc)
            return await self.vlm.verify(prompt, images)
        if req.ground_truth is None:
            return Verdict(
                verdict=VerdictValue.unknown,
                prompt=prompt,
                justification="no stored scene state for the embedded judge",
                infrastructure_error=True,
                backend="embedded",
            )
        return self._judge(req, req.ground_truth, prompt, start)
