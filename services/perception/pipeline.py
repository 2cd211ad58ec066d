"""One perception answer from one RGB-D frame: the best segment's mask plus the scene cloud."""

from __future__ import annotations

import numpy as np

from schemas.manipulation import Detection, PerceptionMeta
from schemas.sensors import CameraIntrinsics, CameraName
from services.bus.codec import Frame
from services.perception.segmentation import Segment
from z2s.robot.camera import backproject
from z2s.robot.model import WRIST_SELF_DEPTH_M

__all__ = ["perception_frame"]


def perception_frame(
    prompt: str,
    rgb: np.ndarray,
    depth_m: np.ndarray,
    intrinsics: CameraIntrinsics,
    T_world_cam: np.ndarray,
    segments: list[Segment],
    min_score: float,
    stamp_ns: int = 0,
    seq: int = 0,
    camera: CameraName = "head",
) -> Frame[PerceptionMeta]:
    kept = [s for s in segments if s.score >= min_score]
    # a wrist camera sees its own open jaws: nothing that near is scene
    near = WRIST_SELF_DEPTH_M if camera != "head" else 0.0
    cloud = backproject(rgb, depth_m, intrinsics, T_world_cam, near)
    mask = kept[0].mask if kept else np.zeros(depth_m.shape, dtype=bool)
    detection = None
    if kept:
        best = kept[0]
        detection = Detection(
            label=best.label, score=best.score, bbox_px=best.bbox, mask_pixels=int(mask.sum())
        )
    meta = PerceptionMeta(
        text_prompt=prompt,
        detection=detection,
        intrinsics=intrinsics,
        T_world_cam=np.asarray(T_world_cam).tolist(),
        capture_stamp_ns=stamp_ns,
        capture_seq=seq,
        camera=camera,
    )
    arrays = {
        "points_m": cloud.points_m,
        "colors": cloud.colors,
        "pixel": cloud.pixel,
        "mask": mask,
    }
    return Frame(meta, arrays)
