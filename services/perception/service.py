"""The perception service: buffers the newest head RGB-D frame and answers ``perceive``.

``perception/rpc/perceive`` (PerceiveRequest) replies with a binary frame: the full scene cloud
in the world frame, per-point colors and pixel indices, and the best detection's mask. A fresh
request waits for a frame rendered after the request arrived; a camera that stays silent
produces an error naming the camera, never a stale frame.
"""

from __future__ import annotations

import asyncio
import logging

import numpy as np

from schemas import topics
from schemas.manipulation import PerceiveRequest, PerceptionMeta
from schemas.sensors import CameraFrameMeta
from schemas.sim import SegmentationMeta, SegmentationRequest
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
        self._latest: Frame[CameraFrameMeta] | None = None
        self._captured: Frame[CameraFrameMeta] | None = None
        self._new_frame = asyncio.Event()

    async def setup(self) -> None:
        cell = self.bus.cell
        self.frames = self.bus.subscribe_frames(topics.camera(cell, "head"), CameraFrameMeta)
        self.bus.serve(topics.rpc(cell, "perception", "perceive"), PerceiveRequest, self.perceive)

    async def run(self) -> None:
        async for frame in self.frames:
            self._latest = frame
            self._new_frame.set()

    async def _fresh_frame(self, timeout_s: float) -> Frame[CameraFrameMeta]:
        seen = self._latest.meta.header.seq if self._latest else -1
        loop = asyncio.get_running_loop()
        deadline = loop.time() + timeout_s
        # two frames after the request: the first may have been rendered before it arrived
        while self._latest is None or self._latest.meta.header.seq < seen + 2:
            self._new_frame.clear()
            remaining = deadline - loop.time()
            if remaining <= 0:
                raise Rejected(f"camera 'head' published no frame for {timeout_s:.1f} s")
            try:
                await asyncio.wait_for(self._new_frame.wait(), remaining)
            except TimeoutError:
                continue
        return self._latest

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
            seg = await self.bus.call_frame(
                topics.rpc(self.bus.cell, "sim", "segment"), SegmentationRequest(), SegmentationMeta
            )
        except RpcError as exc:
            raise Rejected(f"embedded segmentation needs the sim's object ids: {exc}") from exc
        self.embedded.update(seg.arrays["segmentation"], seg.meta.labels, seg.meta.vocabulary)
