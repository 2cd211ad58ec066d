"""The LeRobot v3.0 dataset layout: paths, keys and rates, written by the recorder's export and
read by the policy (one place, so the two never disagree).

A dataset folder holds ``meta/info.json``, ``meta/stats.json``, ``meta/tasks.parquet``, the
episodes table ``meta/episodes/chunk-XXX/file-YYY.parquet``, frames in
``data/chunk-XXX/file-YYY.parquet`` and one MP4 per camera in
``videos/<video_key>/chunk-XXX/file-YYY.mp4``.
"""

from __future__ import annotations

from pathlib import Path

from z2s.robot.model import ARM_JOINTS, ARMS, RATE_HZ

__all__ = [
    "DATA_PATH",
    "EPISODES_PATH",
    "FPS",
    "INFO_PATH",
    "STATE_NAMES",
    "STATS_PATH",
    "TASKS_PATH",
    "VIDEO_KEY",
    "VIDEO_PATH",
    "VIDEO_SIZE",
    "data_file",
    "episodes_file",
    "video_file",
]

FPS = int(RATE_HZ)
VIDEO_KEY = "observation.images.head"
VIDEO_SIZE = (320, 240)  # width, height of the exported head video
STATE_NAMES = [f"{a}_{j}" for a in ARMS for j in ARM_JOINTS] + [f"{a}_gripper" for a in ARMS]

# templates as LeRobot writes them into info.json
DATA_PATH = "data/chunk-{chunk_index:03d}/file-{file_index:03d}.parquet"
VIDEO_PATH = "videos/{video_key}/chunk-{chunk_index:03d}/file-{file_index:03d}.mp4"
EPISODES_PATH = "meta/episodes/chunk-{chunk_index:03d}/file-{file_index:03d}.parquet"
INFO_PATH = "meta/info.json"
STATS_PATH = "meta/stats.json"
TASKS_PATH = "meta/tasks.parquet"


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
