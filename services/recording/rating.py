"""Recording-quality rating: good / marginal / bad, independent of task success.

Absolute rules mark an episode bad: unreadable or too short, a static arm (the dead-topic
failure: the recorder ran, the robot never moved), a dark camera, too many discontinuities.
Dataset-relative rules mark it marginal: RMS jerk or a camera's sharpness an outlier against
the dataset median.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from schemas.run import Rating
from schemas.sim import RATE_HZ
from services.recording.quality import EpisodeStats

__all__ = ["RatingRules", "rate"]


class RatingRules:
    min_frames = int(RATE_HZ)  # 1 s of joint states
    static_range_rad = 0.02  # no joint moved further than this
    dark_brightness = 20.0
    max_discontinuities = 5
    jerk_outlier_ratio = 3.0  # x dataset median
    sharpness_outlier_ratio = 0.33  # Laplacian variance below this x dataset median
    min_dataset = 5  # relative rules need this many episodes


def rate(
    s: EpisodeStats | None, dataset: Sequence[EpisodeStats] = (), r: RatingRules | None = None
) -> tuple[Rating, list[str]]:
    r = r or RatingRules()
    if s is None:
        return Rating.bad, ["recording unreadable"]
    bad = []
    if s.joints.frames < r.min_frames:
        bad.append(f"too short ({s.joints.frames} frames < {r.min_frames})")
    if s.actions.range and max(s.actions.range) < r.static_range_rad:
        bad.append(
            "static arm: no joint moved more than "
            f"{r.static_range_rad} rad (recorder ran, robot did not move)"
        )
    for cam, img in s.per_camera.items():
        if img.brightness < r.dark_brightness:
            bad.append(f"camera {cam} is dark (brightness {img.brightness:.0f})")
    if s.joints.discontinuities > r.max_discontinuities:
        bad.append(f"{s.joints.discontinuities} joint discontinuities > {r.max_discontinuities}")
    if bad:
        return Rating.bad, bad
    marginal = []
    if len(dataset) >= r.min_dataset:
        jerk_med = float(np.median([d.joints.rms_jerk_rad_s3 for d in dataset]))
        if jerk_med > 0 and s.joints.rms_jerk_rad_s3 > r.jerk_outlier_ratio * jerk_med:
            marginal.append(
                f"RMS jerk {s.joints.rms_jerk_rad_s3:.0f} > "
                f"{r.jerk_outlier_ratio}x dataset median {jerk_med:.0f}"
            )
        for cam, img in s.per_camera.items():
            vals = [d.per_camera[cam].laplacian_var for d in dataset if cam in d.per_camera]
            med = float(np.median(vals)) if vals else 0.0
            if med > 0 and img.laplacian_var < r.sharpness_outlier_ratio * med:
                marginal.append(
                    f"camera {cam} sharpness {img.laplacian_var:.0f} < "
                    f"{r.sharpness_outlier_ratio}x dataset median {med:.0f}"
                )
    if marginal:
        return Rating.marginal, marginal
    return Rating.good, []
