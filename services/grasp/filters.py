"""The report's grasp filter chain, in its order (Appendix A, grasp planning):

1. mask projection: keep grasps whose TCP projects into the segmentation foreground;
2. non-maximum suppression and score sort;
3. camera-up canonicalization: resolve the 180 deg parallel-jaw ambiguity by flipping about the
   approach axis so the wrist camera axis (TCP x) points more upward in the arm base;
4. approach re-ranking: prefer oblique approaches from an elevated reference above the arm base
   toward the contact, blended with the sampler's score.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from schemas.sensors import CameraIntrinsics
from services.grasp.sampler import GraspCandidates
from z2s.robot.camera import project

__all__ = ["approach_rerank", "canonicalize_camera_up", "mask_projection", "nms"]


def mask_projection(
    c: GraspCandidates,
    mask: np.ndarray,
    intr: CameraIntrinsics,
    T_world_cam: np.ndarray,
    dilate_px: int = 3,
) -> GraspCandidates:
    if len(c) == 0:
        return c
    uv = project(c.positions, intr, T_world_cam)
    h, w = mask.shape
    keep = np.zeros(len(c), dtype=bool)
    for i, (u, v) in enumerate(uv):
        if not np.isfinite(u) or not np.isfinite(v):
            continue
        ui, vi = round(u), round(v)
        u0, u1 = max(0, ui - dilate_px), min(w, ui + dilate_px + 1)
        v0, v1 = max(0, vi - dilate_px), min(h, vi + dilate_px + 1)
        keep[i] = u0 < u1 and v0 < v1 and bool(mask[v0:v1, u0:u1].any())
    return c.take(np.nonzero(keep)[0])


def nms(
    c: GraspCandidates, dist_m: float = 0.015, angle_rad: float = np.radians(30)
) -> GraspCandidates:
    """Best first; drop a grasp within ``dist_m`` and ``angle_rad`` of a better one."""
    order = np.argsort(-c.scores, kind="stable")
    kept: list[int] = []
    cos_thr = np.cos(angle_rad)
    for i in order:
        close = False
        for j in kept:
            if np.linalg.norm(c.positions[i] - c.positions[j]) < dist_m:
                approach_cos = float(c.rotations[i][:, 2] @ c.rotations[j][:, 2])
                closing_cos = abs(float(c.rotations[i][:, 1] @ c.rotations[j][:, 1]))
                if approach_cos > cos_thr and closing_cos > cos_thr:
                    close = True
                    break
        if not close:
            kept.append(int(i))
    return c.take(np.asarray(kept, dtype=int))


def canonicalize_camera_up(c: GraspCandidates, T_world_base: np.ndarray) -> GraspCandidates:
    """Flip by 180 deg about approach where the TCP x axis (wrist camera) points down in base."""
    if len(c) == 0:
        return c
    up_base = T_world_base[:3, 2]
    x_up = np.einsum("nj,j->n", c.rotations[:, :, 0], up_base)
    flip = x_up < 0
    R = c.rotations.copy()
    R[flip, :, 0] *= -1
    R[flip, :, 1] *= -1
    return replace(c, rotations=R)


def approach_rerank(
    c: GraspCandidates,
    T_world_base: np.ndarray,
    reference_height_m: float = 0.40,
    blend: float = 0.5,
) -> GraspCandidates:
    """Blend the score with alignment to the ray from an elevated point above the base."""
    if len(c) == 0:
        return c
    ref = T_world_base[:3, 3] + T_world_base[:3, 2] * reference_height_m
    desired = c.positions - ref
    desired /= np.linalg.norm(desired, axis=1, keepdims=True)
    align = np.einsum("nj,nj->n", c.rotations[:, :, 2], desired)
    score = (1 - blend) * c.scores + blend * (align + 1) / 2
    order = np.argsort(-score, kind="stable")
    return replace(c, scores=score).take(order)
