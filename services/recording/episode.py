"""One episode's recording: MCAP while the arm moves, then final observations, statistics,
rating, review video, and last of all ``result.json`` (atomically, after the MCAP is closed).

Episode folder ``runs/<run>/episodes/<episode_id>/``::

    episode.mcap          joint states and camera streams while the arm moved (Foxglove)
    final/<camera>.png    the last observation of each camera, kept for offline re-judging
    final/ground_truth.json   the sim's scene state at the verdict (sim only)
    review.mp4            head + wrist views side by side
    stats.json            Appendix C.2 statistics
    result.json           labels, verdict, criterion, rules applied, rating
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from schemas.run import EpisodeResult
from schemas.sensors import CameraFrameMeta, JointState
from services.bus.codec import Frame
from services.recording.mcap_log import EpisodeLog
from services.recording.quality import EpisodeStats, episode_stats
from services.recording.rating import rate

__all__ = ["EpisodeRecorder", "load_stats", "write_atomic"]

STATS_EVERY = 3  # compute image statistics on every third recorded frame per camera
VIDEO_SIZE = (320, 240)


def write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(path)


def load_stats(folder: Path) -> EpisodeStats | None:
    p = folder / "stats.json"
    return EpisodeStats.model_validate_json(p.read_text()) if p.exists() else None


class EpisodeRecorder:
    def __init__(self, folder: Path, episode_id: str, cameras: list[str]) -> None:
        self.folder = folder
        self.episode_id = episode_id
        folder.mkdir(parents=True, exist_ok=True)
        self.log = EpisodeLog(folder / "episode.mcap")
        self.q: list[list[float]] = []
        self.gripper: list[list[float]] = []
        self.samples: dict[str, list[np.ndarray]] = {c: [] for c in cameras}
        self._count: dict[str, int] = dict.fromkeys(cameras, 0)
        self.last: dict[str, np.ndarray] = {}
        self._video: cv2.VideoWriter | None = None
        self._tiles: dict[str, np.ndarray] = {}
        self.moving = False
        self._bases: dict[str, np.ndarray] = {}

    def joint_state(self, js: JointState) -> None:
        self.moving = js.moving
        if not js.moving:
            return
        if self._bases:  # on the cell's clock, with the first motion
            for name, T in self._bases.items():
                self.log.write_transform("/tf", "world", f"{name}_base", T, js.header.stamp_ns)
            self._bases = {}
        self.log.write_joint_states("/joint_states", js.names, js.position_rad, js.header.stamp_ns)
        arm = [
            p for n, p in zip(js.names, js.position_rad, strict=True) if not n.endswith("_gripper")
        ]
        grip = [p for n, p in zip(js.names, js.position_rad, strict=True) if n.endswith("_gripper")]
        self.q.append(arm)
        self.gripper.append(grip)

    def arm_bases(self, bases: dict[str, np.ndarray]) -> None:
        """Where each arm's base sits in the world (``<arm>_base`` frames on ``/tf``), written
        with the first joint state so that every message of the file is on the cell's clock
        (sim time in sim), not the clock of whoever announced the episode."""
        self._bases = dict(bases)

    def camera_frame(self, frame: Frame[CameraFrameMeta]) -> None:
        if not self.moving:
            return  # the report records only while the arm is in motion
        cam = frame.meta.camera
        rgb = np.asarray(frame.arrays["rgb"])
        stamp = frame.meta.header.stamp_ns
        self.log.write_image(f"/camera/{cam}", rgb, cam, stamp)
        if self._count.get(cam, 0) == 0:
            self.log.write_transform("/tf", "world", cam, np.asarray(frame.meta.T_world_cam), stamp)
            self.log.write_calibration(
                f"/camera/{cam}/calibration", frame.meta.intrinsics, cam, stamp
            )
        self._count[cam] = self._count.get(cam, 0) + 1
        if self._count[cam] % STATS_EVERY == 1:
            small = cv2.resize(
                rgb, (rgb.shape[1] // 2, rgb.shape[0] // 2), interpolation=cv2.INTER_AREA
            )
            self.samples.setdefault(cam, []).append(small)
        self._video_frame(cam, rgb)

    def _video_frame(self, cam: str, rgb: np.ndarray) -> None:
        self._tiles[cam] = cv2.resize(rgb, VIDEO_SIZE, interpolation=cv2.INTER_AREA)
        if cam != "head":
            return
        blank = np.zeros((VIDEO_SIZE[1], VIDEO_SIZE[0], 3), np.uint8)
        mosaic = np.concatenate(
            [self._tiles.get(c, blank) for c in ("head", "left_wrist", "right_wrist")], 1
        )
        if self._video is None:
            fourcc = cv2.VideoWriter.fourcc(*"mp4v")
            self._video = cv2.VideoWriter(
                str(self.folder / "review.mp4"), fourcc, 10.0, (mosaic.shape[1], mosaic.shape[0])
            )
        self._video.write(cv2.cvtColor(mosaic, cv2.COLOR_RGB2BGR))

    def final_observation(self, cam: str, rgb: np.ndarray) -> None:
        (self.folder / "final").mkdir(exist_ok=True)
        self.last[cam] = rgb
        cv2.imwrite(str(self.folder / "final" / f"{cam}.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))

    def ground_truth(self, truth: dict[str, Any]) -> None:
        (self.folder / "final").mkdir(exist_ok=True)
        write_atomic(self.folder / "final" / "ground_truth.json", json.dumps(truth, indent=1))

    def finish(self, result: EpisodeResult, dataset: list[EpisodeStats]) -> EpisodeResult:
        """Close the MCAP, then statistics, rating and ``result.json``."""
        self.log.close()
        if self._video is not None:
            self._video.release()
        q = np.asarray(self.q) if self.q else np.zeros((0, 12))
        g = np.asarray(self.gripper) if self.gripper else np.zeros((0, 2))
        # the sampled frames of each camera; the final observation when none was recorded
        frames = {c: f for c, f in self.samples.items() if f} or {
            c: [f] for c, f in self.last.items()
        }
        stats = episode_stats(q, g, frames, max_frames_per_camera=10**6) if len(q) else None
        if stats is not None:
            write_atomic(self.folder / "stats.json", stats.model_dump_json(indent=1))
        rating, reasons = rate(stats, dataset)
        final = result.model_copy(update={"rating": rating, "rating_reasons": reasons})
        write_atomic(self.folder / "result.json", final.model_dump_json(indent=2))
        return final
