"""Appendix C.2 formulas against hand-computed values; rating rules; MCAP crash safety."""

from __future__ import annotations

import json
import math
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from mcap.exceptions import McapError

from schemas.run import Rating
from schemas.sensors import CameraIntrinsics
from services.recording.mcap_log import EpisodeLog, read_messages, recover, transform_matrix
from services.recording.quality import (
    EpisodeStats,
    action_stats,
    aggregate,
    diversity,
    episode_stats,
    image_stats,
    joint_stats,
)
from services.recording.rating import rate
from tests.conftest import REPO

pytestmark = pytest.mark.unit


def test_rms_jerk_of_a_cubic_is_its_constant_third_derivative() -> None:
    dt = 1 / 30
    t = np.arange(10) * dt
    q = np.zeros((10, 12))
    q[:, 0] = t**3  # third derivative 6 on one of 12 joints
    s = joint_stats(q)
    # J_RMS = sqrt(sum j^2 / (12 (T-3))) = sqrt(7 * 36 / (12 * 7)) = sqrt(3)
    assert s.rms_jerk_rad_s3 == pytest.approx(math.sqrt(3), rel=1e-6)
    assert s.discontinuities == 0
    assert s.smoothness == pytest.approx(100 * math.exp(-math.sqrt(3) / 1200))


def test_each_discontinuity_costs_five_points_and_score_is_clipped() -> None:
    q = np.zeros((40, 12))
    q[10:, 3] = 0.2  # one jump of 0.2 rad > 0.10
    s = joint_stats(q)
    assert s.discontinuities == 1
    assert s.max_joint_jump_rad == pytest.approx(0.2)
    expected = 100 * math.exp(-s.rms_jerk_rad_s3 / 1200) - 5
    assert s.smoothness == pytest.approx(max(0.0, expected))
    jumpy = np.zeros((40, 12))
    jumpy[::2, 0] = 0.5  # a discontinuity every frame: far below zero before the clip
    assert joint_stats(jumpy).smoothness == 0.0


def test_image_metrics_of_uniform_and_saturated_frames() -> None:
    grey = np.full((60, 80, 3), 128, np.uint8)
    s = image_stats([grey])
    assert s.brightness == pytest.approx(128)
    assert s.sharpness == 0  # log10(1 + 0) / 3
    assert s.colorfulness == 0
    assert s.exposure == pytest.approx(1.0)
    assert s.aesthetics == pytest.approx(100 * 0.3 * 1.0)
    assert s.blur_fraction == 1.0
    white = np.full((60, 80, 3), 255, np.uint8)
    w = image_stats([white])
    # e = exp(-((255-128)/64)^2) * clip(1 - 4*1, 0, 1) = 0
    assert w.exposure == 0
    red = np.zeros((60, 80, 3), np.uint8)
    red[..., 0] = 200
    r = image_stats([red])
    # rg = 200, yb = 100 everywhere: C = 0 + 0.3 * sqrt(200^2 + 100^2) = 67.08; c = C/80
    assert r.colorfulness == pytest.approx(0.3 * math.hypot(200, 100) / 80)


def test_action_stats_count_gripper_events_and_path_length() -> None:
    q = np.zeros((5, 12))
    q[:, 0] = [0, 0.1, 0.2, 0.2, 0.1]
    g = np.array([[0.035, 0.035], [0.0, 0.035], [0.0, 0.035], [0.035, 0.035], [0.035, 0.035]])
    a = action_stats(q, g)
    assert a.joint_path_length_rad == pytest.approx(0.3)
    assert a.gripper_close_events == 1
    assert a.gripper_open_events == 1
    assert a.range[0] == pytest.approx(0.2)


def test_aggregate_uses_sample_std_and_diversity_is_zero_for_copies() -> None:
    assert aggregate([1.0, 2.0, 3.0]) == (2.0, 1.0)
    seq = np.random.default_rng(0).random((20, 12))
    assert diversity([seq, seq.copy()]) == 0.0
    assert diversity([seq, seq + 1.0]) == pytest.approx(1.0)


def _moving_episode(
    rng: np.random.Generator, jerk_scale: float = 1.0, brightness: int = 120
) -> EpisodeStats:
    t = np.linspace(0, 2 * np.pi, 90)
    q = np.stack([0.5 * np.sin(t + k) for k in range(12)], 1)
    q += rng.normal(0, 0.0005 * jerk_scale, q.shape)
    img = rng.integers(0, 255, (60, 80, 3)).astype(np.uint8) // 2 + brightness // 2
    return episode_stats(q, np.full((90, 2), 0.035), {"head": [img]})


def test_rating_rules() -> None:
    rng = np.random.default_rng(1)
    dataset = [_moving_episode(rng) for _ in range(6)]
    assert rate(_moving_episode(rng), dataset)[0] is Rating.good
    static = episode_stats(
        np.zeros((90, 12)), np.zeros((90, 2)), {"head": [np.full((60, 80, 3), 120, np.uint8)]}
    )
    r, why = rate(static, dataset)
    assert r is Rating.bad
    assert "static arm" in why[0]
    dark_img = np.zeros((60, 80, 3), np.uint8)
    dark = episode_stats(
        np.stack([np.sin(np.linspace(0, 3, 90))] * 12, 1), np.zeros((90, 2)), {"head": [dark_img]}
    )
    assert rate(dark, dataset)[0] is Rating.bad
    jerky = _moving_episode(rng, jerk_scale=15)
    r, why = rate(jerky, dataset)
    assert r is Rating.marginal
    assert "RMS jerk" in why[0]
    assert rate(None)[0] is Rating.bad


def test_mcap_channels_read_back_with_their_schemas(tmp_path: Path) -> None:
    log = EpisodeLog(tmp_path / "e.mcap")
    rgb = np.random.default_rng(0).integers(0, 255, (48, 64, 3)).astype(np.uint8)
    log.write_image("/camera/head", rgb, "head", 1_000)
    T = np.eye(4)
    T[:3, :3] = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]  # 90 deg about z
    T[:3, 3] = [0.1, -0.2, 0.8]
    log.write_transform("/tf", "world", "head", T, 1_000)
    intr = CameraIntrinsics(width_px=64, height_px=48, fx_px=50, fy_px=50, cx_px=32, cy_px=24)
    log.write_calibration("/camera/head/calibration", intr, "head", 1_000)
    log.write_cloud(
        "/cloud", np.zeros((10, 3), np.float32), np.zeros((10, 3), np.uint8), "world", 1_000
    )
    log.write_log("hello", 2_000)
    log.close()
    msgs = read_messages(tmp_path / "e.mcap")
    schemas = {ch.topic: (sc.name, sc.encoding) for sc, ch, _ in msgs if sc is not None}
    tf = next(json.loads(m.data) for _, ch, m in msgs if ch.topic == "/tf")
    np.testing.assert_allclose(transform_matrix(tf), T, atol=1e-9)  # what the export reads back
    calib = next(json.loads(m.data) for _, ch, m in msgs if ch.topic.endswith("calibration"))
    assert calib["K"] == [50, 0, 32, 0, 50, 24, 0, 0, 1]  # row-major 3x3, what Foxglove reads
    assert schemas == {
        "/camera/head": ("foxglove.CompressedImage", "jsonschema"),
        "/tf": ("foxglove.FrameTransform", "jsonschema"),
        "/camera/head/calibration": ("foxglove.CameraCalibration", "jsonschema"),
        "/cloud": ("foxglove.PointCloud", "jsonschema"),
        "/log": ("foxglove.Log", "jsonschema"),
    }


WRITER = """
import sys, time, numpy as np
from pathlib import Path
from services.recording.mcap_log import EpisodeLog
log = EpisodeLog(Path(sys.argv[1]), chunk_size=64 * 1024, flush_s=0.2)
rgb = np.random.default_rng(0).integers(0, 255, (120, 160, 3)).astype(np.uint8)
i = 0
while True:
    log.write_image("/camera/head", rgb, "head", i)
    i += 1
    if i == 50:
        print("ready", flush=True)
    time.sleep(0.002)
"""


def test_killed_writer_leaves_a_readable_prefix(tmp_path: Path) -> None:
    path = tmp_path / "killed.mcap"
    proc = subprocess.Popen(
        [sys.executable, "-c", WRITER, str(path)], cwd=REPO, stdout=subprocess.PIPE, text=True
    )
    assert proc.stdout is not None
    assert proc.stdout.readline().strip() == "ready"
    time.sleep(0.6)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    proc.stdout.close()
    with pytest.raises(McapError):  # no summary, no footer: the indexed reader refuses it
        read_messages(path)
    kept = recover(path, tmp_path / "recovered.mcap")
    assert kept >= 50
    assert len(read_messages(tmp_path / "recovered.mcap")) == kept
