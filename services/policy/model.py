"""A small visuomotor keyframe policy, trained by behaviour cloning on an exported training set.

Input: the head camera image with the arms at home (160x120 RGB, the training set's per-pixel
mean subtracted, plus two coordinate channels).
Output: which arm moves, and the five keyframes of its next pick-and-place (pre-grasp, grasp,
lift, end of transport, release) as gripper poses; IK (the motion service's, on the same arm
model) turns them into joint targets, each solved from the previous one. The executor closes
the gripper at the grasp keyframe and opens it at the release keyframe.

The network is fully convolutional, in the manner of Transporter networks' pick module: a
per-pixel "grasp here" heatmap (cross-entropy against the pixel the demonstration grasped at),
and per-pixel regressions read at the chosen pixel: the grasp's height and orientation, and
the other keyframes (pre-grasp and lift relative to the grasp point, transport and release in
the world). Translation equivariance is what makes a few dozen demonstrations enough to find
an object anywhere on the table; regressing keyframes from a global image code is not (it
memorised its training scenes and missed the object elsewhere).

The grasp pixel becomes a 3-D point through the head camera's calibration, which the training
set carries (``meta/calibration.json``, from the episode logs) and the live camera frame
carries at deployment.

Training samples come from the LeRobot export (``services.recording.consolidate``): per
episode, the 30 Hz joint states and the head video; each task of an episode is one sample,
found from the gripper's close/open events and the arm's stationary points between phases.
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

from z2s.dataset import CALIBRATION_PATH, data_file, video_file
from z2s.robot.camera import project_K
from z2s.robot.ik import ArmIK, IKMode
from z2s.robot.model import ARMS, GRIPPER_MAX_M, JAW_FLIP
from z2s.robot.phases import PhaseName

__all__ = [
    "KEYFRAMES",
    "Calibration",
    "KeyframePolicy",
    "Samples",
    "descends",
    "episode_tasks",
    "extract_samples",
    "keyframe_joints",
    "load_policy",
    "preprocess",
    "save_policy",
    "train",
]

# the policy predicts the targets that end these phases of the chain
KEYFRAMES = (
    PhaseName.pre_grasp,
    PhaseName.approach,
    PhaseName.lift,
    PhaseName.transport,
    PhaseName.lower,
)
RELATIVE = (True, False, True, False, False)  # keyframe positions relative to the grasp point
IMAGE_W, IMAGE_H = 160, 120
STRIDE = 2  # heatmap pixels per image pixel
OPEN_M = GRIPPER_MAX_M
CLOSING_STEP_M = 3e-4  # the opening shrinking faster than this per frame: the jaws are closing
HELD_M = 0.005  # an opening above this before closing: the jaws were open around something
HOLD_FRAMES = 8  # the arm stands still at least this long after the jaws start closing on it
STILL_RAD = 0.002  # per-frame joint motion below this: the arm is between phases
MIN_PHASE_FRAMES = 6
CHAIN_SPEED_RAD = 0.028  # the cell's chain: median per-frame joint motion while moving
MIN_PACE = 0.2
MIN_PHASE_RAD = 0.03
REST_RAD = 0.05  # within this of the episode's first pose, an arm is at rest (home)
DESCENT_M = 0.01  # a grasp lies at least this far below its pre-grasp and its lift
POSE_DIM = 9  # position + 6-D rotation (the first two columns of the rotation matrix)
DENSE = len(KEYFRAMES) * POSE_DIM
LABEL_SIGMA_PX = 1.0  # the grasp-pixel target is a Gaussian this wide (heatmap pixels)


@dataclass(frozen=True)
class Calibration:
    """The head camera (OpenCV pinhole, intrinsics at the policy's image size) and the arm
    bases, all in the world frame."""

    K: np.ndarray
    T_world_cam: np.ndarray
    T_world_base: dict[str, np.ndarray]

    @classmethod
    def from_dataset(cls, calib: dict[str, Any]) -> Calibration:
        """From a training set's ``meta/calibration.json`` (the head's intrinsics at its video
        size)."""
        head = calib["head"]
        return cls.scaled(
            np.asarray(head["K"], float),
            (int(head["width"]), int(head["height"])),
            np.asarray(head["T_world_cam"], float),
            {a: np.asarray(T, float) for a, T in calib["T_world_base"].items()},
        )

    @classmethod
    def scaled(
        cls,
        K: np.ndarray,
        size: tuple[int, int],
        T_world_cam: np.ndarray,
        T_world_base: dict[str, np.ndarray],
    ) -> Calibration:
        s = np.diag([IMAGE_W / size[0], IMAGE_H / size[1], 1.0])
        return cls(s @ K, T_world_cam, T_world_base)

    def project(self, p_world: np.ndarray) -> np.ndarray:
        """(N, 3) world points -> (N, 2) pixel coordinates at the policy's image size."""
        return project_K(p_world, self.K, self.T_world_cam)

    def ray_at_height(self, uv: np.ndarray, z_world: float) -> np.ndarray:
        """The world point at height ``z_world`` seen at pixel ``uv``."""
        d_cam = np.linalg.inv(self.K) @ np.array([uv[0], uv[1], 1.0])
        R, o = self.T_world_cam[:3, :3], self.T_world_cam[:3, 3]
        d = R @ d_cam
        t = (z_world - o[2]) / d[2]
        return np.asarray(o + t * d)


@dataclass
class Samples:
    images: np.ndarray  # (N, H, W, 3) uint8, RGB, at the policy's image size
    arm: np.ndarray  # (N,) 0 left, 1 right
    keyframes: np.ndarray  # (N, 5, 6) joint angles of the moving arm
    episodes: np.ndarray  # (N,) episode index in the dataset
    calibration: Calibration
    dropped: int = 0  # pick-and-places found but not kept (``descends``)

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


def _left_rest(q: np.ndarray, before: int) -> int:
    """The last frame up to ``before`` with the arm still at the pose it rested in when the
    episode began (home): the view the policy gets when it is asked for this pick. The move to
    the pre-grasp can read as two phases (a min-jerk move stands nearly still where it starts
    and ends), and its second half starts with the arm already over the object, in view."""
    at_rest = np.flatnonzero(np.abs(q[: before + 1] - q[0]).max(axis=1) < REST_RAD)
    return int(at_rest[-1]) if len(at_rest) else before


def episode_tasks(states: np.ndarray) -> list[tuple[int, int, np.ndarray]]:
    """Each pick-and-place in one episode: (arm, the frame it left its rest pose for it,
    (5, 6) keyframes)."""
    tasks: list[tuple[int, int, np.ndarray]] = []
    for a in range(2):
        q = states[:, 6 * a : 6 * a + 6]
        g = states[:, 12 + a]
        speed = np.r_[np.linalg.norm(np.diff(q, axis=0), axis=1), 0.0]
        # the episode's pace against the cell's own chain (a person teleoperating moves
        # slower): "still" and "long enough" scale with it
        moving_speeds = speed[speed > STILL_RAD]
        pace = (
            float(np.clip(np.median(moving_speeds) / CHAIN_SPEED_RAD, MIN_PACE, 1.0))
            if len(moving_speeds)
            else 1.0
        )
        # phases: runs of motion long and large enough to be a move (the arm twitches while
        # the gripper closes on an object; that is not a phase)
        segs = [
            (s0, s1)
            for s0, s1 in _segments(speed > STILL_RAD * pace)
            if s1 - s0 >= MIN_PHASE_FRAMES / pace and np.abs(q[s1] - q[s0]).max() > MIN_PHASE_RAD
        ]
        starts = np.array([s0 for s0, _ in segs] + [len(g) + HOLD_FRAMES])
        moving = np.zeros(len(g), dtype=bool)
        for s0, s1 in segs:
            moving[s0 : s1 + 1] = True
        i = 1
        while i < len(g):
            # the grasp: the jaws closing while the arm stands still and stays still for the
            # close (they also narrow as the arm sets off for the pre-grasp, pre-shaped to the
            # object, and close for a slide, with the arm in motion)
            still_after = int(starts[starts >= i].min()) - i > HOLD_FRAMES
            closing = g[i - 1] - g[i] > CLOSING_STEP_M and g[i - 1] > HELD_M
            if closing and not moving[i] and still_after:
                close = i
                was = g[close - 1]
                shut = next((j for j in range(close, len(g)) if g[j] < was - 0.002), None)
                opened = (
                    None
                    if shut is None
                    else next((j for j in range(shut, len(g)) if g[j] >= was - 0.001), None)
                )
                if opened is None:
                    # the jaws narrowed and never opened that wide again: not a grasp and
                    # release (they pre-shaped to the object at the start of a slow,
                    # person-paced move, which stands nearly still for its first frames)
                    i = close + 1
                    continue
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
                    tasks.append((a, _left_rest(q, to_pregrasp[0]), kf))
                    i = opened + 1
                else:
                    # no approach before it: the jaws pre-shaping before the arm set off
                    i = close + 1
            else:
                i += 1
    tasks.sort(key=lambda t: t[1])
    return tasks


def extract_samples(dataset: Path) -> Samples:
    """Every task of every episode in a LeRobot export, with the head image at its start."""
    path = dataset / CALIBRATION_PATH
    calib = json.loads(path.read_text()) if path.is_file() else {}
    if "head" not in calib:
        raise ValueError(
            f"{dataset} carries no head camera calibration ({CALIBRATION_PATH}): re-export it"
            " from episode logs that record /camera/head/calibration and the arm base frames"
            " on /tf"
        )
    calibration = Calibration.from_dataset(calib)
    table = pq.read_table(data_file(dataset))
    states_all = np.asarray(table.column("observation.state").to_pylist(), np.float32)
    ep_index = np.asarray(table.column("episode_index").to_pylist())
    frames: list[np.ndarray] = []
    video = video_file(dataset)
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
    if images:
        found = Samples(
            np.stack(images),
            np.asarray(arms),
            np.stack(kfs).astype(np.float32),
            np.asarray(eps),
            calibration,
        )
        keep = descends(world_keyframes(ArmIK(), found))
        return Samples(
            found.images[keep],
            found.arm[keep],
            found.keyframes[keep],
            found.episodes[keep],
            calibration,
            dropped=int(np.sum(~keep)),
        )
    return Samples(
        np.zeros((0, IMAGE_H, IMAGE_W, 3), np.uint8),
        np.zeros(0, np.int64),
        np.zeros((0, 5, 6), np.float32),
        np.zeros(0, np.int64),
        calibration,
    )


def _rot6(R: np.ndarray) -> np.ndarray:
    return np.concatenate([R[:, 0], R[:, 1]])


def _from_rot6(v: np.ndarray) -> np.ndarray:
    a = v[:3] / max(float(np.linalg.norm(v[:3])), 1e-9)
    b = v[3:] - a * float(a @ v[3:])
    b /= max(float(np.linalg.norm(b)), 1e-9)
    return np.stack([a, b, np.cross(a, b)], axis=1)


def descends(poses: np.ndarray) -> np.ndarray:
    """(N, 5, 4, 4) world keyframes -> (N,) which are a pick the keyframes describe: the
    gripper goes down from the pre-grasp to close and rises again for the lift. The joints
    alone can segment a pick wrongly: an object slipping mid-move lets the jaws close further
    with the arm up in the air (a "grasp" 0.5 m above the table), a lift that pauses ends its
    phase 1 cm up. One such sample is enough to skew the standardised height every other
    grasp is regressed to."""
    z = poses[:, :, 2, 3]
    return np.asarray((z[:, 1] < z[:, 0] - DESCENT_M) & (z[:, 1] < z[:, 2] - DESCENT_M))


def world_keyframes(ik: ArmIK, samples: Samples) -> np.ndarray:
    """(N, 5, 4, 4) world poses of every sample's keyframes (FK on the arm model)."""
    out = np.zeros((len(samples), len(KEYFRAMES), 4, 4))
    for i, (a, kfs) in enumerate(zip(samples.arm, samples.keyframes, strict=True)):
        base = samples.calibration.T_world_base[ARMS[int(a)]]
        for k, q in enumerate(kfs):
            out[i, k] = base @ ik.fk(q)
    return out


def _closing_yaw(poses: np.ndarray) -> np.ndarray:
    """(N, 5, 4, 4) -> (N,) the world yaw of the grasp keyframe's closing axis (TCP y)."""
    return np.asarray(np.arctan2(poses[:, 1, 1, 1], poses[:, 1, 0, 1]))


def symmetry_axis(poses: np.ndarray) -> float:
    """The closing-axis yaw the demonstrations' grasps lie around, each taken modulo 180 deg
    (half the circular mean of twice their yaws)."""
    twice = 2.0 * _closing_yaw(poses)
    return float(0.5 * np.arctan2(np.sin(twice).mean(), np.cos(twice).mean()))


def canonical_grasps(poses: np.ndarray, yaw_ref: float) -> np.ndarray:
    """The keyframes with each pre-grasp and grasp turned 180 deg about the approach where the
    grasp's closing axis points more than 90 deg from ``yaw_ref``. A demonstration's sign is
    arbitrary (a planner's tie-break, whichever the wrist reached); regressed as given, two
    grasps 180 deg apart on the same object average to one closing along it."""
    out = poses.copy()
    off = np.angle(np.exp(1j * (_closing_yaw(poses) - yaw_ref)))
    turn = np.abs(off) > np.pi / 2
    out[turn, :2] = out[turn, :2] @ JAW_FLIP
    return out


def dense_targets(poses: np.ndarray) -> np.ndarray:
    """(N, 5, 4, 4) world keyframe poses -> (N, 45) what the per-pixel heads regress."""
    out = np.zeros((len(poses), len(KEYFRAMES), POSE_DIM), np.float32)
    for i, T in enumerate(poses):
        grasp = T[1, :3, 3]
        for k in range(len(KEYFRAMES)):
            p = T[k, :3, 3] - grasp if RELATIVE[k] else T[k, :3, 3]
            if k == 1:
                p = np.array([0.0, 0.0, grasp[2]])  # the pixel gives x, y; the head the height
            out[i, k, :3] = p
            out[i, k, 3:] = _rot6(T[k, :3, :3])
    return out.reshape(len(poses), DENSE)


def poses_from_dense(dense: np.ndarray, grasp_xy_world: np.ndarray) -> np.ndarray:
    """(45,) regressions at the chosen pixel + the pixel's world x, y -> (5, 4, 4) poses."""
    d = dense.reshape(len(KEYFRAMES), POSE_DIM)
    grasp = np.array([grasp_xy_world[0], grasp_xy_world[1], d[1, 2]])
    out = np.tile(np.eye(4), (len(KEYFRAMES), 1, 1))
    for k in range(len(KEYFRAMES)):
        out[k, :3, :3] = _from_rot6(d[k, 3:])
        out[k, :3, 3] = grasp if k == 1 else (d[k, :3] + grasp if RELATIVE[k] else d[k, :3])
    return out


# pre-grasp and grasp keep the demonstrated orientation; the carry phases put position first,
# as the scripted chain does (a table-height arm cannot hold the gripper straight down everywhere)
IK_MODES = (IKMode.pose,) * 2 + (IKMode.position_first,) * 3


def keyframe_joints(
    ik: ArmIK, T_base: np.ndarray, home: np.ndarray
) -> tuple[np.ndarray, list[str]]:
    """(5, 4, 4) gripper poses in the arm's base frame -> (5, 6) joint targets, each solved
    from the previous one; a pose the arm cannot reach exactly is reached position-first.
    Returns the keyframes it could not reach too. Where the pre-grasp or the grasp cannot be
    reached as predicted, the same grasp turned 180 deg about its approach is tried (the
    wrist's joint limits allow one of the two)."""
    q, problems, held = _keyframe_chain(ik, T_base, home)
    if not held:
        turned = T_base.copy()
        turned[:2] = turned[:2] @ JAW_FLIP
        q2, problems2, held2 = _keyframe_chain(ik, turned, home)
        if held2 and len(problems2) <= len(problems):
            return q2, problems2
    return q, problems


def _keyframe_chain(
    ik: ArmIK, T_base: np.ndarray, home: np.ndarray
) -> tuple[np.ndarray, list[str], bool]:
    """The joint targets, the keyframes not reached, and whether the pre-grasp and the grasp
    were reached as posed (not position-first)."""
    q = np.asarray(home, dtype=float)
    out, problems, held = [], [], True
    for k, (T, mode) in enumerate(zip(T_base, IK_MODES, strict=True)):
        res = ik.solve(T, q, mode=mode)
        if not res.ok and mode is IKMode.pose:
            held = False
            res = ik.solve(T, q, mode=IKMode.position_first)
        if not res.ok:
            problems.append(f"{KEYFRAMES[k]} unreachable ({res.describe()})")
        q = res.q
        out.append(q)
    return np.stack(out), problems, held


def _block(c_in: int, c_out: int, dilation: int = 1) -> nn.Sequential:
    return nn.Sequential(
        nn.Conv2d(c_in, c_out, 3, padding=dilation, dilation=dilation),
        nn.GroupNorm(8, c_out),
        nn.ReLU(),
    )


class KeyframePolicy(nn.Module):
    coords: torch.Tensor
    yaw_ref: torch.Tensor
    pixel_mean: torch.Tensor
    dense_mean: torch.Tensor
    dense_std: torch.Tensor

    def __init__(self, channels: int = 32) -> None:
        super().__init__()
        c = channels
        self.encoder = nn.Sequential(
            nn.Conv2d(5, c, 5, stride=STRIDE, padding=2),
            nn.GroupNorm(8, c),
            nn.ReLU(),
            _block(c, c),
            _block(c, c, 2),
            _block(c, c, 4),
            _block(c, c, 8),
        )
        self.heat = nn.Conv2d(c, 1, 1)
        self.dense = nn.Conv2d(c, DENSE, 1)
        self.arm = nn.Sequential(nn.Linear(2 * c, 64), nn.ReLU(), nn.Linear(64, 2))
        ys, xs = torch.meshgrid(
            torch.linspace(-1, 1, IMAGE_H), torch.linspace(-1, 1, IMAGE_W), indexing="ij"
        )
        self.register_buffer("coords", torch.stack([xs, ys])[None])
        self.register_buffer("yaw_ref", torch.zeros(()))  # canonical_grasps' reference (rad)
        self.register_buffer("pixel_mean", torch.full((IMAGE_H, IMAGE_W, 3), 127.0))
        self.register_buffer("dense_mean", torch.zeros(DENSE))
        self.register_buffer("dense_std", torch.ones(DENSE))

    def forward(self, images: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(arm logits (N, 2), heatmap logits (N, h, w), standardised dense (N, 45, h, w))."""
        x = (images.float() - self.pixel_mean).permute(0, 3, 1, 2) / 64.0
        x = torch.cat([x, self.coords.expand(len(x), -1, -1, -1)], dim=1)
        f = self.encoder(x)
        pooled = torch.cat([f.mean(dim=(2, 3)), f.amax(dim=(2, 3))], dim=1)
        return self.arm(pooled), self.heat(f)[:, 0], self.dense(f)

    @torch.no_grad()
    def predict(self, rgb: np.ndarray, calib: Calibration) -> tuple[int, np.ndarray]:
        """(arm index, (5, 4, 4) keyframe poses in that arm's base frame) for one head image
        (any size: it is resized to the policy's; ``calib`` is at the policy's size)."""
        self.eval()
        logits, heat, dense = self(torch.from_numpy(preprocess(rgb))[None])
        arm = int(logits.argmax(1)[0])
        h, w = heat.shape[1:]
        flat = int(heat[0].flatten().argmax())
        r, c = divmod(flat, w)
        # sub-pixel: the heatmap's softmax-weighted centre in a 5x5 window around its peak
        r0, r1, c0, c1 = max(r - 2, 0), min(r + 3, h), max(c - 2, 0), min(c + 3, w)
        win = torch.softmax(heat[0, r0:r1, c0:c1].flatten(), 0).reshape(r1 - r0, c1 - c0)
        rr = float((win.sum(1) * torch.arange(r0, r1)).sum())
        cc = float((win.sum(0) * torch.arange(c0, c1)).sum())
        d = dense[0, :, r, c] * self.dense_std + self.dense_mean
        uv = np.array([(cc + 0.5) * STRIDE - 0.5, (rr + 0.5) * STRIDE - 0.5])
        z = float(d.reshape(len(KEYFRAMES), POSE_DIM)[1, 2])  # the grasp keyframe's height
        xy = calib.ray_at_height(uv, z)[:2]
        world = poses_from_dense(d.numpy().astype(np.float64), xy)
        base = np.linalg.inv(calib.T_world_base[ARMS[arm]])
        return arm, np.einsum("ij,kjl->kil", base, world)


def train(
    samples: Samples,
    *,
    iterations: int = 600,
    batch: int = 16,
    lr: float = 2e-3,
    seed: int = 0,
    init: KeyframePolicy | None = None,
) -> tuple[KeyframePolicy, dict[str, Any]]:
    """Behaviour cloning: cross-entropy on the arm and on the grasp pixel, MSE on the
    per-pixel regressions at the demonstrated grasp pixel (standardised)."""
    if len(samples) == 0:
        raise ValueError("no training samples: the training set has no complete pick-and-place")
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    model = KeyframePolicy()
    if init is not None:
        model.load_state_dict(init.state_dict())
    poses = world_keyframes(ArmIK(), samples)
    if init is None:
        model.yaw_ref.fill_(symmetry_axis(poses))
    poses = canonical_grasps(poses, float(model.yaw_ref))
    dense = torch.from_numpy(dense_targets(poses))
    if init is None:
        model.pixel_mean.copy_(torch.from_numpy(samples.images.astype(np.float32).mean(0)))
        model.dense_mean.copy_(dense.mean(0))
        model.dense_std.copy_(dense.std(0, unbiased=False) + 1e-2)
    target = (dense - model.dense_mean) / model.dense_std
    h, w = IMAGE_H // STRIDE, IMAGE_W // STRIDE
    uv = samples.calibration.project(poses[:, 1, :3, 3])
    rc = np.stack([(uv[:, 1] + 0.5) / STRIDE - 0.5, (uv[:, 0] + 0.5) / STRIDE - 0.5], 1)
    outside = int(np.sum((rc[:, 0] < 0) | (rc[:, 0] > h - 1) | (rc[:, 1] < 0) | (rc[:, 1] > w - 1)))
    rc = np.clip(rc, 0, [h - 1, w - 1])
    gy, gx = np.mgrid[0:h, 0:w]
    label = np.exp(
        -((gy[None] - rc[:, 0, None, None]) ** 2 + (gx[None] - rc[:, 1, None, None]) ** 2)
        / (2 * LABEL_SIGMA_PX**2)
    )
    label = torch.from_numpy((label / label.sum(axis=(1, 2), keepdims=True)).astype(np.float32))
    pix = torch.from_numpy(np.round(rc).astype(np.int64))
    images = torch.from_numpy(samples.images)
    arms = torch.from_numpy(samples.arm).long()
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, iterations)
    losses = []
    model.train()
    for _ in range(iterations):
        idx = torch.from_numpy(rng.integers(0, len(samples), size=min(batch, len(samples))))
        img = images[idx].float()
        img = img * (0.9 + 0.2 * torch.rand(len(idx), 1, 1, 1))  # brightness jitter
        logits, heat, dense_out = model(img.clamp(0, 255))
        n = len(idx)
        heat_loss = -(label[idx] * torch.log_softmax(heat.reshape(n, -1), 1).reshape(n, h, w))
        at = dense_out[torch.arange(n), :, pix[idx, 0], pix[idx, 1]]
        loss = (
            nn.functional.cross_entropy(logits, arms[idx])
            + heat_loss.sum(dim=(1, 2)).mean()
            + nn.functional.mse_loss(at, target[idx])
        )
        opt.zero_grad()
        loss.backward()
        opt.step()
        sched.step()
        losses.append(float(loss.detach()))
    info = {
        "samples": len(samples),
        "samples_dropped": samples.dropped,
        "episodes": len(set(samples.episodes.tolist())),
        "iterations": iterations,
        "grasp_pixels_outside_image": outside,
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
    state = torch.load(path, map_location="cpu", weights_only=True)
    state.setdefault("yaw_ref", torch.zeros(()))  # a policy saved before grasps were canonical
    model.load_state_dict(state)
    model.eval()
    return model
