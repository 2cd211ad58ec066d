"""The perception service: captures head RGB-D frames and answers ``perceive``.

``perception/rpc/perceive`` (PerceiveRequest) replies with a binary frame: the full scene cloud
in the world frame, per-point colors and pixel indices, and the best detection's mask. A fresh
request subscribes to the head camera on demand (so the camera renders only while someone
looks) and takes a frame produced after the request; a camera that stays silent produces an
error naming the camera, never a stale frame.
"""

from __future__ import annotations

import asyncio
import logging

import numpy as np

from schemas import endpoints as ep
from schemas.manipulation import PerceiveRequest, PerceptionMeta
from schemas.sensors import CameraFrameMeta
from schemas.sim import SegmentationRequest
from services.bus import Bus, Frame, Rejected, RpcError
from services.perception.config import PerceptionSettings
from services.perception.pipeline import perception_frame
from services.perception.segmentation import (
    HttpSegmenter,
    SegmentationError,
    Segmenter,
    VocabularySegmenter,
)

__all__ = ["PerceptionService"]

log = logging.getLogger("z2s.perception")


class PerceptionService:
    def __init__(self, bus: Bus, settings: PerceptionSettings) -> None:
        self.bus = bus
        self.settings = settings
        self.embedded = VocabularySegmenter()
        self.segmenter: Segmenter
        match settings.backend:
            case "embedded":
                self.segmenter = self.embedded
            case "http":
                assert settings.http_url is not None
                self.segmenter = HttpSegmenter(
                    settings.http_url, settings.http_timeout_s, settings.http_api_key
                )
        self._captured: Frame[CameraFrameMeta] | None = None

    async def setup(self) -> None:
        self.bus.serve(ep.PERCEIVE, self.perceive)

    async def run(self) -> None:
        await asyncio.Event().wait()

    async def _fresh_frame(self, timeout_s: float) -> Frame[CameraFrameMeta]:
        try:
            return await self.bus.capture(ep.camera("head"), timeout_s)
        except TimeoutError:
            raise Rejected(f"camera 'head' published no frame for {timeout_s:.1f} s") from None

    async def perceive(self, req: PerceiveRequest) -> Frame[PerceptionMeta]:
        if req.fresh or self._captured is None:
            frame = await self._fresh_frame(req.timeout_s)
            self._captured = frame
            if self.segmenter is self.embedded:
                await self._refresh_embedded()
        frame = self._captured
        rgb, depth = frame.arrays["rgb"], frame.arrays["depth_m"]
        try:
            segments = await self.segmenter.segment(rgb, req.text_prompt)
        except SegmentationError as exc:
            raise Rejected(str(exc)) from exc
        meta = frame.meta
        return perception_frame(
            req.text_prompt,
            rgb,
            depth,
            meta.intrinsics,
            np.asarray(meta.T_world_cam),
            segments,
            self.settings.min_score,
            meta.header.stamp_ns,
            meta.header.seq,
        )

    async def _refresh_embedded(self) -> None:
        try:
            seg = await self.bus.call_frame(ep.SIM_SEGMENT, SegmentationRequest())
        except RpcError as exc:
            raise Rejected(f"embedded segmentation needs the sim's object ids: {exc}") from exc
        self.embedded.update(seg.arrays["segmentation"], seg.meta.labels, seg.meta.vocabulary)
