"""Per-episode data-quality statistics, exactly as the report's Appendix C.2 defines them.

Joint signals: the 12 arm joints (grippers excluded) at 30 Hz. Third forward difference jerk
``j = (q[t+3] - 3 q[t+2] + 3 q[t+1] - q[t]) / dt^3``; ``J_RMS`` over the 12 joints and T-3
frames; discontinuity count ``D`` = frames where some joint jumps more than 0.10 rad;
Smoothness ``S = clip(100 exp(-J_RMS / 1200) - 5 D, 0, 100)``.

Images (grayscale ``Y`` in 0..255): brightness = mean(Y); Aesthetics
``A = 100 (0.4 s + 0.3 c + 0.3 e)`` with sharpness
``s = clip(log10(1 + Var(Laplacian Y)) / 3, 0, 1)``,
Hasler-Suesstrunk colorfulness ``c = clip(C / 80, 0, 1)``, exposure
``e = exp(-((B - 128) / 64)^2) clip(1 - 4 (p_over + p_under), 0, 1)``. The appendix leaves
contrast and blur fraction open: here contrast = std(Y) and a frame is blurred when
Var(Laplacian Y) < ``BLUR_LAPLACIAN_VAR``. Image values average hierarchically: frames, then
cameras, then episodes. Dataset aggregates are the unweighted episode mean and sample std.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import cv2
import numpy as np
from pydantic import Field

from schemas.base import Wire
from schemas.sim import RATE_HZ

__all__ = [
    "BLUR_LAPLACIAN_VAR",
    "DISCONTINUITY_RAD",
    "ActionStats",
    "EpisodeStats",
    "ImageStats",
    "JointStats",
    "action_stats",
    "aggregate",
    "diversity",
    "episode_stats",
    "image_stats",
    "joint_stats",
]

DT_S = 1 / RATE_HZ
DISCONTINUITY_RAD = 0.10
BLUR_LAPLACIAN_VAR = 100.0
GRIPPER_OPEN_M = 0.015  # per-finger opening above which the gripper counts as open


class JointStats(Wire):
    rms_jerk_rad_s3: float
    discontinuities: int
    smoothness: float
    max_joint_jump_rad: float
    frames: int


class ImageStats(Wire):
    brightness: float
    aesthetics: float
    sharpness: float
    colorfulness: float
    exposure: float
    contrast: float
    laplacian_var: float
    blur_fraction: float


class ActionStats(Wire):
    mean: list[float]
    std: list[float]
    range: list[float]
    joint_path_length_rad: float
    gripper_open_events: int
    gripper_close_events: int


class EpisodeStats(Wire):
    joints: JointStats
    images: ImageStats
    per_camera: dict[str, ImageStats] = Field(default_factory=dict)
    actions: ActionStats
    duration_s: float


def joint_stats(q: np.ndarray, dt: float = DT_S) -> JointStats:
    """``q``: (T, 12) arm joint positions at 30 Hz."""
    q = np.asarray(q, dtype=float)
    T = len(q)
    if T >= 4:
        j = (q[3:] - 3 * q[2:-1] + 3 * q[1:-2] - q[:-3]) / dt**3
        rms = float(np.sqrt(np.sum(j**2) / (q.shape[1] * (T - 3))))
    else:
        rms = 0.0
    steps = np.abs(np.diff(q, axis=0)) if T >= 2 else np.zeros((0, q.shape[1]))
    d = int(np.sum(steps.max(axis=1) > DISCONTINUITY_RAD)) if len(steps) else 0
    s = float(np.clip(100 * math.exp(-rms / 1200) - 5 * d, 0, 100))
    return JointStats(
        rms_jerk_rad_s3=rms,
        discontinuities=d,
        smoothness=s,
        max_joint_jump_rad=float(steps.max()) if steps.size else 0.0,
        frames=T,
    )


def _frame(rgb: np.ndarray) -> dict[str, float]:
    y = cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2GRAY).astype(np.float64)
    b = float(y.mean())
    lap = float(cv2.Laplacian(y, cv2.CV_64F).var())
    s = float(np.clip(math.log10(1 + lap) / 3, 0, 1))
    r, g, bl = (rgb[..., i].astype(np.float64) for i in range(3))
    rg, yb = r - g, (r + g) / 2 - bl
    cf = math.sqrt(rg.std() ** 2 + yb.std() ** 2) + 0.3 * math.sqrt(rg.mean() ** 2 + yb.mean() ** 2)
    c = float(np.clip(cf / 80, 0, 1))
    p_over = float(np.mean(y >= 250))
    p_under = float(np.mean(y <= 5))
    e = math.exp(-(((b - 128) / 64) ** 2)) * float(np.clip(1 - 4 * (p_over + p_under), 0, 1))
    return {
        "brightness": b,
        "aesthetics": 100 * (0.4 * s + 0.3 * c + 0.3 * e),
        "sharpness": s,
        "colorfulness": c,
        "exposure": e,
        "contrast": float(y.std()),
        "laplacian_var": lap,
        "blur_fraction": float(lap < BLUR_LAPLACIAN_VAR),
    }


def image_stats(frames: Sequence[np.ndarray]) -> ImageStats:
    """Average of per-frame values over the sampled frames of one camera."""
    if not frames:
        return ImageStats(
            brightness=0,
            aesthetics=0,
            sharpness=0,
            colorfulness=0,
            exposure=0,
            contrast=0,
            laplacian_var=0,
            blur_fraction=1,
        )
    per = [_frame(f) for f in frames]
    return ImageStats(**{k: float(np.mean([p[k] for p in per])) for k in per[0]})


def _mean_stats(items: Sequence[ImageStats]) -> ImageStats:
    fields = list(ImageStats.model_fields)
    return ImageStats(**{k: float(np.mean([getattr(i, k) for i in items])) for k in fields})


def action_stats(q: np.ndarray, gripper: np.ndarray) -> ActionStats:
    """``q``: (T, 12) arm joints; ``gripper``: (T, 2) finger openings (m)."""
    q = np.asarray(q, dtype=float)
    g = np.asarray(gripper, dtype=float)
    opened = g > GRIPPER_OPEN_M
    changes = np.diff(opened.astype(int), axis=0) if len(g) > 1 else np.zeros((0, g.shape[1]))
    return ActionStats(
        mean=q.mean(axis=0).tolist(),
        std=q.std(axis=0).tolist(),
        range=(q.max(axis=0) - q.min(axis=0)).tolist(),
        joint_path_length_rad=float(np.abs(np.diff(q, axis=0)).sum()) if len(q) > 1 else 0.0,
        gripper_open_events=int((changes > 0).sum()),
        gripper_close_events=int((changes < 0).sum()),
    )


def episode_stats(
    q: np.ndarray,
    gripper: np.ndarray,
    frames: Mapping[str, Sequence[np.ndarray]],
    max_frames_per_camera: int = 12,
) -> EpisodeStats:
    per_camera = {}
    for cam, fs in frames.items():
        idx: np.ndarray | list[int] = (
            np.linspace(0, len(fs) - 1, min(len(fs), max_frames_per_camera)).round().astype(int)
            if fs
            else []
        )
        per_camera[cam] = image_stats([fs[i] for i in idx])
    images = _mean_stats(list(per_camera.values())) if per_camera else image_stats([])
    return EpisodeStats(
        joints=joint_stats(q),
        images=images,
        per_camera=per_camera,
        actions=action_stats(q, gripper),
        duration_s=len(q) * DT_S,
    )


def aggregate(values: Sequence[float]) -> tuple[float, float]:
    """Unweighted episode mean and sample standard deviation (N-1)."""
    x = np.asarray(values, dtype=float)
    if len(x) == 0:
        return 0.0, 0.0
    return float(x.mean()), float(x.std(ddof=1)) if len(x) > 1 else 0.0


def diversity(actions: Sequence[np.ndarray], samples: int = 50) -> float:
    """Mean pairwise distance between episodes' action sequences, each resampled to
    ``samples`` steps (RMS over steps and joints). Reported, not acted on."""
    if len(actions) < 2:
        return 0.0
    res = []
    for a in actions:
        a = np.asarray(a, dtype=float)
        t = np.linspace(0, len(a) - 1, samples)
        res.append(
            np.stack([np.interp(t, np.arange(len(a)), a[:, k]) for k in range(a.shape[1])], 1)
        )
    d = [
        float(np.sqrt(np.mean((res[i] - res[j]) ** 2)))
        for i in range(len(res))
        for j in range(i + 1, len(res))
    ]
    return float(np.mean(d))
