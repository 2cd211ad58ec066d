"""The perception service: captures RGB-D frames and answers ``perceive``.

``perception/rpc/perceive`` (PerceiveRequest) replies with a binary frame: the full scene cloud
in the world frame, per-point colors and pixel indices, and the best detection's mask. A fresh
request subscribes to the requested camera (the head by default, a wrist for a closer look) on
demand, so a camera renders only while someone looks, and takes a frame produced after the
request; a camera that stays silent produces an error naming the camera, never a stale frame.
Each camera keeps its own last capture (lazy mode reuses the head's after a wrist look).
"""

from __future__ import annotations

import asyncio
import logging
import time

import numpy as np

from schemas import endpoints as ep
from schemas.manipulation import PerceiveRequest, PerceptionMeta
from schemas.sensors import CAMERAS, CameraFrameMeta, CameraName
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
        # the embedded backend reads the sim's object ids, rendered per camera
        self.embedded = {cam: VocabularySegmenter() for cam in CAMERAS}
        self.http: Segmenter | None = None
        if settings.backend == "http":
            assert settings.http_url is not None
            self.http = HttpSegmenter(
                settings.http_url, settings.http_timeout_s, settings.http_api_key
            )
        self._captured: dict[str, Frame[CameraFrameMeta]] = {}

    async def setup(self) -> None:
        self.bus.serve(ep.PERCEIVE, self.perceive)

    async def run(self) -> None:
        await asyncio.Event().wait()

    async def _fresh_frame(self, camera: str, timeout_s: float) -> Frame[CameraFrameMeta]:
        """The camera's next RGB-D frame. A frame published while an arm moves may carry no
        depth (the sim leaves it out then); the next one taken still does."""
        deadline = time.monotonic() + timeout_s
        frame = None
        while frame is None or "depth_m" not in frame.arrays:
            left = deadline - time.monotonic()
            if left <= 0 and frame is not None:
                raise Rejected(f"camera {camera!r} sends no depth image: it cannot be planned on")
            try:
                frame = await self.bus.capture(ep.camera(camera), max(left, 0.0))
            except TimeoutError:
                raise Rejected(
                    f"camera {camera!r} published no frame for {timeout_s:.1f} s"
                ) from None
        return frame

    async def perceive(self, req: PerceiveRequest) -> Frame[PerceptionMeta]:
        cam = req.camera
        if req.fresh or cam not in self._captured:
            frame = await self._fresh_frame(cam, req.timeout_s)
            self._captured[cam] = frame
            if self.http is None:
                await self._refresh_embedded(cam)
        frame = self._captured[cam]
        rgb, depth = frame.arrays["rgb"], frame.arrays["depth_m"]
        segmenter = self.http if self.http is not None else self.embedded[cam]
        try:
            segments = await segmenter.segment(rgb, req.text_prompt)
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
            cam,
        )

    async def _refresh_embedded(self, camera: CameraName) -> None:
        try:
            seg = await self.bus.call_frame(ep.SIM_SEGMENT, SegmentationRequest(camera=camera))
        except RpcError as exc:
            raise Rejected(f"embedded segmentation needs the sim's object ids: {exc}") from exc
        self.embedded[camera].update(
            seg.arrays["segmentation"], seg.meta.labels, seg.meta.vocabulary
        )
