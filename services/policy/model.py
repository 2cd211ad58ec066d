"""A small visuomotor keyframe policy, trained by behaviour cloning on an exported training set.

Input: the head camera image (96x72 RGB plus two coordinate channels) with the arms at home,
through three convolutions and a spatial-softmax keypoint layer.
Output: which arm moves, and five joint-space keyframes of its next pick-and-place (pre-grasp,
grasp, lift, end of transport, release), each six joint angles. The executor closes the gripper
at the grasp keyframe and opens it at the release keyframe.

Training samples come from the LeRobot export (``services.recording.consolidate``): per
episode, the 30 Hz joint states and the head video; each task of an episode is one sample,
found from the gripper's close/open events and the arm's stationary points between phases.
Trains on the CPU in about a minute for a few hundred samples.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pyarrow.parquet as pq
import torch
from torch import nn

from services.recording.consolidate import VIDEO_KEY

__all__ = [
    "ARMS",
    "KEYFRAMES",
    "KeyframePolicy",
    "Samples",
    "extract_samples",
    "load_policy",
    "preprocess",
    "save_policy",
    "train",
]

KEYFRAMES = ("pregrasp", "grasp", "lift", "transport", "release")
IMAGE_W, IMAGE_H = 96, 72
OPEN_M = 0.035
CLOSING_M = 0.033  # an opening below this after being open: the gripper is closing
STILL_RAD = 0.002  # per-frame joint motion below this: the arm is between phases
MIN_PHASE_FRAMES = 6
MIN_PHASE_RAD = 0.03
ARMS = ("left", "right")


@dataclass
class Samples:
    images: np.ndarray  # (N, H, W, 3) uint8, RGB
    arm: np.ndarray  # (N,) 0 left, 1 right
    keyframes: np.ndarray  # (N, 5, 6) joint angles of the moving arm
    episodes: np.ndarray  # (N,) episode index in the dataset

    def __len__(self) -> int:
        return len(self.arm)


def preprocess(rgb: np.ndarray) -> np.ndarray:
    return cv2.resize(rgb, (IMAGE_W, IMAGE_H), interpolation=cv2.INTER_AREA)


def _segments(moving: np.ndarray) -> list[tuple[int, int]]:
    """Maximal runs of True as (first, last) frame indices."""
    out, start = [], None
    for i, m in enumerate(moving):
        if m and start is None:
            start = i
        elif not m and start is not None:
            out.append((start, i - 1))
            start = None
    if start is not None:
        out.append((start, len(moving) - 1))
    return out


def episode_tasks(states: np.ndarray) -> list[tuple[int, int, np.ndarray]]:
    """Each pick-and-place in one episode: (arm, frame of its start, (5, 6) keyframes)."""
    tasks: list[tuple[int, int, np.ndarray]] = []
    for a in range(2):
        q = states[:, 6 * a : 6 * a + 6]
        g = states[:, 12 + a]
        speed = np.r_[np.linalg.norm(np.diff(q, axis=0), axis=1), 0.0]
        # phases: runs of motion long and large enough to be a move (the arm twitches while
        # the gripper closes on an object; that is not a phase)
        segs = [
            (s0, s1)
            for s0, s1 in _segments(speed > STILL_RAD)
            if s1 - s0 >= MIN_PHASE_FRAMES and np.abs(q[s1] - q[s0]).max() > MIN_PHASE_RAD
        ]
        i = 1
        while i < len(g):
            if g[i] < CLOSING_M <= g[i - 1]:
                close = i
                opened = next((j for j in range(close, len(g)) if g[j] >= OPEN_M - 0.001), None)
                if opened is None:
                    break
                before = [s for s in segs if s[1] <= close]
                after = [s for s in segs if s[0] >= close and s[1] < opened]
                if len(before) >= 2 and len(after) >= 2:
                    approach, to_pregrasp = before[-1], before[-2]
                    kf = np.stack(
                        [
                            q[approach[0]],
                            q[close],
                            q[after[0][1]],
                            q[after[1][1]],
                            q[opened - 1],
                        ]
                    )
                    tasks.append((a, to_pregrasp[0], kf))
                i = opened + 1
            else:
                i += 1
    tasks.sort(key=lambda t: t[1])
    return tasks


def extract_samples(dataset: Path) -> Samples:
    """Every task of every episode in a LeRobot export, with the head image at its start."""
    table = pq.read_table(dataset / "data" / "chunk-000" / "file-000.parquet")
    states_all = np.asarray(table.column("observation.state").to_pylist(), np.float32)
    ep_index = np.asarray(table.column("episode_index").to_pylist())
    frames: list[np.ndarray] = []
    video = dataset / "videos" / VIDEO_KEY / "chunk-000" / "file-000.mp4"
    cap = cv2.VideoCapture(str(video))
    while True:
        ok, bgr = cap.read()
        if not ok:
            break
        frames.append(preprocess(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)))
    cap.release()
    images, arms, kfs, eps = [], [], [], []
    for e in np.unique(ep_index):
        rows = np.flatnonzero(ep_index == e)
        states = states_all[rows]
        for arm, start, kf in episode_tasks(states):
            frame = min(int(rows[0]) + start, len(frames) - 1)
            images.append(frames[frame])
            arms.append(arm)
            kfs.append(kf)
            eps.append(int(e))
    if not images:
        return Samples(
            np.zeros((0, IMAGE_H, IMAGE_W, 3), np.uint8),
            np.zeros(0, np.int64),
            np.zeros((0, 5, 6), np.float32),
            np.zeros(0, np.int64),
        )
    return Samples(
        np.stack(images), np.asarray(arms), np.stack(kfs).astype(np.float32), np.asarray(eps)
    )


class SpatialSoftmax(nn.Module):
    """Each feature map's expected image position (x, y in [-1, 1]): where things are, the
    keypoint bottleneck of visuomotor policies, data-efficient for localisation."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        n, c, h, w = x.shape
        p = torch.softmax(x.reshape(n, c, h * w), dim=-1).reshape(n, c, h, w)
        ys = torch.linspace(-1, 1, h, device=x.device)
        xs = torch.linspace(-1, 1, w, device=x.device)
        ex = (p.sum(2) * xs).sum(-1)
        ey = (p.sum(3) * ys).sum(-1)
        return torch.cat([ex, ey], dim=1)


class KeyframePolicy(nn.Module):
    def __init__(self, channels: int = 32) -> None:
        super().__init__()
        self.conv = nn.Sequential(
            nn.Conv2d(5, channels, 5, stride=2, padding=2),
            nn.ReLU(),
            nn.Conv2d(channels, channels, 3, padding=1),
            nn.ReLU(),
            nn.Conv2d(channels, channels, 3, padding=1),
        )
        self.keypoints = SpatialSoftmax()
        self.head = nn.Sequential(nn.Linear(3 * channels, 256), nn.ReLU())
        self.arm = nn.Linear(256, 2)
        self.keyframes = nn.Linear(256, 2 * len(KEYFRAMES) * 6)  # one head per arm
        ys, xs = torch.meshgrid(
            torch.linspace(-1, 1, IMAGE_H), torch.linspace(-1, 1, IMAGE_W), indexing="ij"
        )
        self.register_buffer("coords", torch.stack([xs, ys])[None])
        self.register_buffer("q_mean", torch.zeros(6))
        self.register_buffer("q_std", torch.ones(6))

    def forward(self, images: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        x = images.float().permute(0, 3, 1, 2) / 255.0
        x = torch.cat([x, self.coords.expand(len(x), -1, -1, -1)], dim=1)
        f = self.conv(x)
        h = self.head(torch.cat([self.keypoints(f), f.mean(dim=(2, 3))], dim=1))
        kf = self.keyframes(h).view(len(x), 2, len(KEYFRAMES), 6)
        return self.arm(h), kf

    @torch.no_grad()
    def predict(self, rgb: np.ndarray) -> tuple[int, np.ndarray]:
        """(arm index, (5, 6) keyframes in radians) for one head image."""
        self.eval()
        logits, kf = self(torch.from_numpy(preprocess(rgb))[None])
        arm = int(logits.argmax(1)[0])
        q = kf[0, arm] * self.q_std + self.q_mean
        return arm, q.numpy().astype(np.float64)


def train(
    samples: Samples,
    *,
    iterations: int = 600,
    batch: int = 32,
    lr: float = 1e-3,
    seed: int = 0,
    init: KeyframePolicy | None = None,
) -> tuple[KeyframePolicy, dict[str, Any]]:
    """Behaviour cloning: cross-entropy on the arm, MSE on the moving arm's keyframes."""
    if len(samples) == 0:
        raise ValueError("no training samples: the training set has no complete pick-and-place")
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    model = KeyframePolicy()
    if init is not None:
        model.load_state_dict(init.state_dict())
    flat = samples.keyframes.reshape(-1, 6)
    if init is None:
        model.q_mean.copy_(torch.from_numpy(flat.mean(0)))
        model.q_std.copy_(torch.from_numpy(flat.std(0) + 1e-3))
    images = torch.from_numpy(samples.images)
    arms = torch.from_numpy(samples.arm).long()
    target = (torch.from_numpy(samples.keyframes) - model.q_mean) / model.q_std
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    losses = []
    model.train()
    for _ in range(iterations):
        idx = torch.from_numpy(rng.integers(0, len(samples), size=min(batch, len(samples))))
        img = images[idx].float()
        img = img * (0.9 + 0.2 * torch.rand(len(idx), 1, 1, 1))  # brightness jitter
        logits, kf = model(img.clamp(0, 255))
        chosen = kf[torch.arange(len(idx)), arms[idx]]
        loss = nn.functional.cross_entropy(logits, arms[idx]) + nn.functional.mse_loss(
            chosen, target[idx]
        )
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(float(loss.detach()))
    info = {
        "samples": len(samples),
        "episodes": len(set(samples.episodes.tolist())),
        "iterations": iterations,
        "loss_first": float(np.mean(losses[:20])),
        "loss_last": float(np.mean(losses[-20:])),
    }
    return model, info


def save_policy(model: KeyframePolicy, path: Path, info: dict[str, Any]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save(model.state_dict(), path)
    path.with_suffix(".json").write_text(json.dumps(info, indent=2))


def load_policy(path: Path) -> KeyframePolicy:
    model = KeyframePolicy()
    model.load_state_dict(torch.load(path, map_location="cpu", weights_only=True))
    model.eval()
    return model
