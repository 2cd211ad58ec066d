"""The LeRobot v3.0 dataset layout: paths, keys and rates, written by the recorder's export and
read by the policy (one place, so the two never disagree).

A dataset folder holds ``meta/info.json``, ``meta/stats.json``, ``meta/tasks.parquet``, the
episodes table ``meta/episodes/chunk-XXX/file-YYY.parquet``, frames in
``data/chunk-XXX/file-YYY.parquet``, one H.264 MP4 per camera in
``videos/<video_key>/chunk-XXX/file-YYY.mp4`` and the cameras' calibration in
``meta/calibration.json`` (a sidecar: LeRobot's tools rewrite ``info.json`` without keys they do
not know).
"""

from __future__ import annotations

from pathlib import Path

from z2s.robot.model import ARM_JOINTS, ARMS, RATE_HZ

__all__ = [
    "CALIBRATION_PATH",
    "DATA_PATH",
    "EPISODES_PATH",
    "FPS",
    "INFO_PATH",
    "QUANTILES",
    "STATE_NAMES",
    "STATS_PATH",
    "TASKS_PATH",
    "VIDEO_KEY",
    "VIDEO_KEYS",
    "VIDEO_PATH",
    "VIDEO_SIZE",
    "data_file",
    "episodes_file",
    "video_file",
]

FPS = int(RATE_HZ)
VIDEO_KEYS = {c: f"observation.images.{c}" for c in ("head", "left_wrist", "right_wrist")}
VIDEO_KEY = VIDEO_KEYS["head"]  # the view the policy learns from
VIDEO_SIZE = (320, 240)  # width, height of the exported videos unless the export says otherwise
QUANTILES = (0.01, 0.10, 0.50, 0.90, 0.99)  # the quantiles LeRobot's stats carry (q01 ... q99)
STATE_NAMES = [f"{a}_{j}" for a in ARMS for j in ARM_JOINTS] + [f"{a}_gripper" for a in ARMS]

# templates as LeRobot writes them into info.json
DATA_PATH = "data/chunk-{chunk_index:03d}/file-{file_index:03d}.parquet"
VIDEO_PATH = "videos/{video_key}/chunk-{chunk_index:03d}/file-{file_index:03d}.mp4"
EPISODES_PATH = "meta/episodes/chunk-{chunk_index:03d}/file-{file_index:03d}.parquet"
INFO_PATH = "meta/info.json"
STATS_PATH = "meta/stats.json"
TASKS_PATH = "meta/tasks.parquet"
CALIBRATION_PATH = "meta/calibration.json"


def data_file(root: Path, chunk_index: int = 0, file_index: int = 0) -> Path:
    return root / DATA_PATH.format(chunk_index=chunk_index, file_index=file_index)


def video_file(
    root: Path, video_key: str = VIDEO_KEY, chunk_index: int = 0, file_index: int = 0
) -> Path:
    return root / VIDEO_PATH.format(
        video_key=video_key, chunk_index=chunk_index, file_index=file_index
    )


def episodes_file(root: Path, chunk_index: int = 0, file_index: int = 0) -> Path:
    return root / EPISODES_PATH.format(chunk_index=chunk_index, file_index=file_index)
