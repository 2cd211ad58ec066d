"""Recording benchmark (in-process, synthetic sensor data at the cell's real sizes):
MCAP recording throughput for three 640x480 camera streams + joint states, the CPU it costs
per second of recorded motion, and the Appendix C.2 statistics time per episode.
(Export time per episode is measured on a real run in the orchestrator benchmark.)
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import numpy as np

from bench.harness import print_table
from schemas.base import Header
from schemas.sensors import CameraFrameMeta, CameraIntrinsics, JointState
from services.bus.api import Frame
from services.recording.api import EpisodeRecorder, episode_stats

CAMERAS = ("head", "left_wrist", "right_wrist")


def main(seconds_of_motion: float = 10.0, camera_hz: float = 10.0) -> None:
    rng = np.random.default_rng(0)
    # a textured image (JPEG cost depends on content): smooth gradient plus noise
    base = np.linspace(0, 255, 640, dtype=np.float32)[None, :, None]
    img = np.clip(base + rng.normal(0, 20, (480, 640, 3)), 0, 255).astype(np.uint8)
    intr = CameraIntrinsics(width_px=640, height_px=480, fx_px=415, fy_px=415, cx_px=320, cy_px=240)
    names = [f"{a}_joint{i}" for a in ("left", "right") for i in range(1, 7)] + [
        "left_gripper",
        "right_gripper",
    ]
    n_joint = int(seconds_of_motion * 30)
    with tempfile.TemporaryDirectory() as tmp:
        rec = EpisodeRecorder(Path(tmp) / "ep", "bench", list(CAMERAS))
        cpu0, t0 = time.process_time(), time.perf_counter()
        frames = 0
        for i in range(n_joint):
            stamp = int(i / 30 * 1e9)
            rec.joint_state(
                JointState(
                    header=Header(cell="b", source="sim", seq=i, stamp_ns=stamp),
                    names=names,
                    position_rad=list(np.sin(i / 30 + np.arange(14))),
                    moving=True,
                )
            )
            if i % int(30 / camera_hz) == 0:
                for cam in CAMERAS:
                    meta = CameraFrameMeta(
                        header=Header(cell="b", source="sim", seq=i, stamp_ns=stamp),
                        camera=cam,
                        intrinsics=intr,
                        T_world_cam=np.eye(4).tolist(),
                    )
                    rec.camera_frame(Frame(meta, {"rgb": img}))
                    frames += 1
        rec.log.close()
        wall, cpu = time.perf_counter() - t0, time.process_time() - cpu0
        size_mb = (Path(tmp) / "ep" / "episode.mcap").stat().st_size / 1e6
    q = np.sin(np.linspace(0, 6, n_joint)[:, None] + np.arange(12)[None, :])
    g = np.full((n_joint, 2), 0.02)
    samples = {c: [img[::2, ::2]] * 12 for c in CAMERAS}
    t = time.perf_counter()
    episode_stats(q, g, samples)
    stats_s = time.perf_counter() - t
    raw_mb = frames * img.nbytes / 1e6
    print_table(
        f"Recording: {seconds_of_motion:.0f} s of motion, 3 x 640x480 at {camera_hz:.0f} Hz"
        " + joints at 30 Hz",
        ["measure", "value"],
        [
            ["camera frames recorded", frames],
            ["frames/s sustained by the recorder", frames / wall],
            ["raw image MB/s in", raw_mb / wall],
            ["MCAP MB/s written (JPEG, zstd chunks)", size_mb / wall],
            ["MCAP size per second of motion (MB)", size_mb / seconds_of_motion],
            ["recorder CPU s per second of motion", cpu / seconds_of_motion],
            ["real-time headroom (motion s / wall s)", seconds_of_motion / wall],
            ["statistics per episode (ms)", stats_s * 1e3],
        ],
    )


if __name__ == "__main__":
    main()
