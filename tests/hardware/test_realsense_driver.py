"""The RealSense driver on ``pyrealsense2`` replaying files recorded through the SDK's own
software device: colour and aligned depth in metres, intrinsics from the device or a file, a
camera that cannot start or shows only black reported, never an empty stream."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from hardware.errors import CameraError
from hardware.realsense import RealSenseDriver, record_playback
from schemas.bindings import RealSenseCamera
from schemas.sensors import CameraIntrinsics

pytestmark = [pytest.mark.hardware, pytest.mark.timeout(60)]

K = CameraIntrinsics(width_px=80, height_px=60, fx_px=70.0, fy_px=71.0, cx_px=39.5, cy_px=30.5)


def _record(path: Path, black: bool = False, depth: bool = True) -> Path:
    yy, xx = np.mgrid[0:60, 0:80]
    rgb = [
        np.zeros((60, 80, 3), np.uint8)
        if black
        else np.stack([xx, yy, xx * 0 + i], -1).astype(np.uint8)
        for i in range(8)
    ]
    dep = [np.where(xx < 40, 0.75, 1.25).astype(np.float32) for _ in range(8)]
    return record_playback(path, rgb, dep if depth else None, K, fps=30.0)


def _binding(playback: Path, **kw: object) -> RealSenseCamera:
    return RealSenseCamera.model_validate(
        {
            "driver": "realsense",
            "serial": "123456789",
            "width_px": 80,
            "height_px": 60,
            "fps": 30,
            "depth": True,
            "playback": str(playback),
            **kw,
        }
    )


def test_realsense_serves_colour_and_depth_in_metres(tmp_path: Path) -> None:
    cam = RealSenseDriver("head", _binding(_record(tmp_path / "head")))
    cam.start()
    try:
        r = cam.latest()
        assert r is not None
        assert r.rgb.shape == (60, 80, 3)
        assert r.rgb.dtype == np.uint8
        assert r.depth_m is not None
        assert r.depth_m.dtype == np.float32
        near, far = r.depth_m[:, 5:30], r.depth_m[:, 50:75]
        assert (near > 0).mean() > 0.8  # alignment leaves holes only at the edges
        assert np.median(near[near > 0]) == pytest.approx(0.75, abs=0.002)  # metres, not mm
        assert np.median(far[far > 0]) == pytest.approx(1.25, abs=0.002)
        k = cam.intrinsics()  # from the device
        assert (k.fx_px, k.fy_px, k.cx_px, k.cy_px) == pytest.approx((70.0, 71.0, 39.5, 30.5))
        assert not cam.stalled()
    finally:
        cam.stop()


def test_realsense_intrinsics_from_a_calibration_file(tmp_path: Path) -> None:
    f = tmp_path / "k.yaml"
    f.write_text(yaml.safe_dump(K.model_copy(update={"fx_px": 72.5}).model_dump()))
    cam = RealSenseDriver("head", _binding(_record(tmp_path / "head"), intrinsics=str(f)))
    cam.start()
    try:
        assert cam.intrinsics().fx_px == 72.5
    finally:
        cam.stop()


def test_realsense_that_is_not_there_says_what_to_check(tmp_path: Path) -> None:
    cam = RealSenseDriver("left_wrist", _binding(tmp_path / "unplugged.db3"))
    with pytest.raises(CameraError, match=r"left_wrist.*no frame.*is it connected"):
        cam.start(timeout_s=2.0)


def test_realsense_that_shows_only_black_is_not_started(tmp_path: Path) -> None:
    cam = RealSenseDriver("head", _binding(_record(tmp_path / "black", black=True)))
    with pytest.raises(CameraError, match="black"):
        cam.start(timeout_s=3.0)
    cam.stop()
