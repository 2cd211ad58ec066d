"""The keyframe policy: keyframes found in a recorded trajectory, behaviour cloning learns where
to grasp, keyframe poses become joint targets."""

from __future__ import annotations

import numpy as np
import pytest

from services.policy.model import (
    IMAGE_H,
    IMAGE_W,
    Calibration,
    Samples,
    canonical_grasps,
    descends,
    episode_tasks,
    keyframe_joints,
    train,
)
from z2s.robot.ik import ArmIK
from z2s.robot.model import JAW_FLIP
from z2s.robot.phases import min_jerk

pytestmark = pytest.mark.unit

HOME = np.zeros(6)


def synthetic_episode(
    targets: list[np.ndarray],
    opening: float = 0.035,
    frames: int = 30,
    via: np.ndarray | None = None,
) -> np.ndarray:
    """A left-arm pick-and-place recorded at 30 Hz: home -> pregrasp -> grasp, close, lift,
    transport, lower, open, retract, home; the right arm idle. (T, 14) like the export.
    ``opening``: the jaws pre-shaped to the object on the way to the pre-grasp and opened
    only that far at the release (fully open again at home); ``frames`` per move (a person
    teleoperating moves slower than the cell's chain); ``via``: a pose the arm stops at on its
    way to the pre-grasp."""
    pre, grasp, lift, transport, release = targets
    rows: list[np.ndarray] = []
    q, g = HOME, 0.035

    def move(to: np.ndarray, grip: float) -> None:
        nonlocal q, g
        n = frames
        for k, p in enumerate(min_jerk(q, to, n / 30)):
            gk = g + (grip - g) * min(1.0, (k + 1) / 4)  # the fingers follow in a few frames
            rows.append(np.r_[p, np.zeros(6), gk, 0.035])
        for _ in range(5):  # settle: the arm holds still between phases
            rows.append(np.r_[to, np.zeros(6), grip, 0.035])
        q, g = to, grip

    def hold(grip: float, n: int = 15) -> None:
        nonlocal g
        for i in range(n):
            gi = g + (grip - g) * (i + 1) / n
            twitch = 0.004 * (i % 2)  # the arm jolts while the fingers close on the object
            rows.append(np.r_[q + twitch, np.zeros(6), gi, 0.035])
        g = grip

    for _ in range(10):  # at rest at home when the episode begins
        rows.append(np.r_[HOME, np.zeros(6), g, 0.035])
    if via is not None:
        move(via, opening)
    move(pre, opening)
    move(grasp, opening)
    hold(0.012)
    move(lift, 0.012)
    move(transport, 0.012)
    move(release, 0.012)
    hold(opening)
    move(transport, opening)
    move(HOME, 0.035)
    return np.asarray(rows, np.float32)


@pytest.mark.parametrize("opening", [0.035, 0.022], ids=["fully open", "pre-shaped"])
def test_keyframes_are_found_from_the_gripper_and_the_stops(opening: float) -> None:
    rng = np.random.default_rng(0)
    targets = [rng.uniform(-1, 1, 6) for _ in range(5)]
    tasks = episode_tasks(synthetic_episode(targets, opening))
    assert len(tasks) == 1
    arm, start, kf = tasks[0]
    assert arm == 0
    assert 8 <= start <= 10  # the frame the arm left home
    np.testing.assert_allclose(kf, np.stack(targets), atol=0.05)


def test_keyframes_are_found_in_a_person_paced_demonstration() -> None:
    """At a person's pace the arm stands nearly still for the first frames of each move, so
    the jaws pre-shaping there look like a grasp; the real grasp is still the one found."""
    rng = np.random.default_rng(2)
    targets = [rng.uniform(-1, 1, 6) for _ in range(5)]
    tasks = episode_tasks(synthetic_episode(targets, opening=0.022, frames=200))
    assert len(tasks) == 1
    _, _, kf = tasks[0]
    np.testing.assert_allclose(kf, np.stack(targets), atol=0.05)


def test_a_pick_is_seen_from_where_the_arm_rested_before_it() -> None:
    """The policy is asked with the arms at home, so each sample's view is the one before the
    arm left home, even when its way to the pre-grasp stops half-way."""
    rng = np.random.default_rng(3)
    targets = [rng.uniform(-1, 1, 6) for _ in range(5)]
    episode = synthetic_episode(targets, via=(HOME + targets[0]) / 2)
    tasks = episode_tasks(episode)
    assert len(tasks) == 1
    _, start, kf = tasks[0]
    assert start < 10 + 15  # in the first half of the move to the stop
    np.testing.assert_allclose(episode[start, :6], HOME, atol=0.05)
    np.testing.assert_allclose(kf, np.stack(targets), atol=0.05)


def test_a_closing_that_is_not_a_pick_is_not_learned_from() -> None:
    """A pick goes down to the grasp and up for the lift. Jaws closing on a slipping object
    with the arm in the air, or a lift that pauses a centimetre up, are not picks to imitate."""
    ik = ArmIK()
    home = np.array([0.0, 0.6, -0.9, 0.0, 0.75, 0.0])
    pick = ik.fk(home)
    poses = np.stack([pick] * 5)
    heights = {
        "pick": (0.10, 0.03, 0.22),
        "slip in the air": (0.48, 0.53, 0.29),
        "lift paused": (0.11, 0.03, 0.035),
    }
    batch = np.stack([poses] * len(heights))
    for i, (pre, grasp, lift) in enumerate(heights.values()):
        batch[i, :3, 2, 3] = (pre, grasp, lift)
    assert descends(batch).tolist() == [True, False, False]


def _camera_over(points: np.ndarray) -> Calibration:
    """A camera 0.8 m above the points' centre looking straight down (OpenCV axes)."""
    T = np.eye(4)
    T[:3, :3] = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    T[:3, 3] = [*points[:, :2].mean(0), 0.8]
    K = np.array([[120.0, 0, IMAGE_W / 2], [0, 120.0, IMAGE_H / 2], [0, 0, 1]])
    bases = {"left": np.eye(4), "right": np.eye(4)}
    bases["right"][1, 3] = -0.05
    return Calibration(K, T, bases)


def _down_grasp(x: float, y: float, z: float, closing_yaw: float) -> np.ndarray:
    """A grasp pose straight down with the jaws closing along ``closing_yaw`` (arm base)."""
    closing = np.array([np.cos(closing_yaw), np.sin(closing_yaw), 0.0])
    down = np.array([0.0, 0.0, -1.0])
    T = np.eye(4)
    T[:3, :3] = np.stack([np.cross(closing, down), closing, down], axis=1)
    T[:3, 3] = (x, y, z)
    return T


def _bar_demonstrations(
    n: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``n`` grasps across a bar lying at a random yaw, each demonstrated with the wrist
    turned one way round or the other at random (parallel jaws cannot tell): (joint
    keyframes (n, 5, 6), grasp points (n, 3), the bar's across direction (n,), whether the
    wrist was turned the other way (n,))."""
    ik = ArmIK()
    kfs, points, across, turned = [], [], [], []
    for _ in range(n):
        q = np.array([rng.uniform(-0.3, 0.3), rng.uniform(0.6, 0.8), -0.8, 0.0, 0.6, 0.0])
        # -1.57 +- 0.45 rad or the same +pi: both within the wrist's +-2.09 rad
        q[5] = -np.pi / 2 + rng.uniform(-0.45, 0.45)
        grasp = ik.fk(q)
        flip = bool(rng.integers(0, 2))
        if flip:
            q[5] += np.pi
        chain = np.stack([q] * 5)
        chain[:, 1] += np.array([-0.1, 0.0, -0.15, -0.2, -0.1])  # above, at, up, away, down
        chain[3:, 0] += 0.4
        kfs.append(chain)
        points.append(grasp[:3, 3])
        across.append(float(np.arctan2(grasp[1, 1], grasp[0, 1])))
        turned.append(flip)
    return (
        np.asarray(kfs, np.float32),
        np.asarray(points),
        np.asarray(across),
        np.asarray(turned),
    )


def _bar_image(calib: Calibration, point: np.ndarray, across: float) -> np.ndarray:
    """A white bar 7 cm long and 1.4 cm wide, its long side at right angles to ``across``."""
    image = np.full((IMAGE_H, IMAGE_W, 3), 60, np.uint8)
    along = np.array([-np.sin(across), np.cos(across), 0.0])
    side = np.array([np.cos(across), np.sin(across), 0.0])
    for s in np.linspace(-0.035, 0.035, 36):
        for t in np.linspace(-0.007, 0.007, 8):
            u, v = np.round(calib.project((point + s * along + t * side)[None])[0]).astype(int)
            image[v, u] = 255
    return image


def _yaw_off(closing: np.ndarray, across: float) -> float:
    """Degrees between a closing axis and a direction, modulo 180 (the jaws are symmetric)."""
    d = abs(closing[0] * np.cos(across) + closing[1] * np.sin(across)) / np.hypot(*closing[:2])
    return float(np.degrees(np.arccos(np.clip(d, 0.0, 1.0))))


def test_grasps_180_degrees_apart_become_one_label() -> None:
    """The same grasp demonstrated one way round or the other is learned as one."""
    turned = np.stack([_down_grasp(0.3, 0.0, 0.05, 0.4)] * 5)
    other = np.stack([_down_grasp(0.3, 0.0, 0.05, 0.4 + np.pi)] * 5)
    out = canonical_grasps(np.stack([turned, other]), yaw_ref=0.4)
    np.testing.assert_allclose(out[1, :2], out[0, :2], atol=1e-9)
    np.testing.assert_allclose(out[1, 2:], other[2:], atol=1e-9)  # the carry is left as shown


@pytest.mark.timeout(600)  # 250 training steps: minutes when other work shares the cores
def test_behaviour_cloning_grasps_the_object_across_however_the_jaws_were_shown() -> None:
    """Demonstrations grasp a white bar wherever it lies, the jaws closing across it, half of
    them with the wrist turned 180 deg (the planner's tie-break, whichever way the wrist
    reached). On images it has not seen, the policy's grasp lands on the bar and closes across
    it, not along the average of the two ways round."""
    rng = np.random.default_rng(4)
    n, held_out = 56, 8
    kfs, points, across, turned = _bar_demonstrations(n, rng)
    assert 0.3 < turned.mean() < 0.7
    calib = _camera_over(points)
    uv = calib.project(points)
    assert (uv > 6).all()
    assert (uv[:, 0] < IMAGE_W - 6).all()
    assert (uv[:, 1] < IMAGE_H - 6).all()
    images = np.stack([_bar_image(calib, p, a) for p, a in zip(points, across, strict=True)])
    train_set = Samples(
        images[:-held_out],
        np.zeros(n - held_out, np.int64),
        kfs[:-held_out],
        np.arange(n - held_out),
        calib,
    )
    model, info = train(train_set, iterations=250, seed=0)
    assert info["loss_last"] < info["loss_first"]
    errors, off = [], []
    for i in range(n - held_out, n):
        arm, T = model.predict(images[i], calib)
        assert arm == 0
        assert T.shape == (5, 4, 4)
        errors.append(np.linalg.norm(T[1, :2, 3] - points[i, :2]))
        off.append(_yaw_off(T[1, :3, 1], across[i]))
    assert np.median(errors) < 0.02, errors
    assert np.median(off) < 15.0, off


def test_keyframe_poses_become_joint_targets_the_arm_reaches() -> None:
    ik = ArmIK()
    q_demo = np.array([[0.1, 0.7, -0.8, 0.0, 0.6, 0.1]] * 5) + np.linspace(0, 0.2, 5)[:, None]
    T = np.stack([ik.fk(q) for q in q_demo])
    q, problems = keyframe_joints(ik, T, np.zeros(6))
    assert problems == []
    for qk, Tk in zip(q, T, strict=True):
        np.testing.assert_allclose(ik.fk(qk)[:3, 3], Tk[:3, 3], atol=2e-3)


def test_a_grasp_the_wrist_cannot_turn_to_is_reached_the_other_way_round() -> None:
    """A predicted grasp past the wrist's limit is the same grasp turned 180 deg about the
    approach: the joint targets reach it that way round, as posed, not position-first."""
    ik = ArmIK()
    for wrist in np.radians([-40.0, -15.0, 10.0, 35.0]):
        q_demo = np.array([[0.1, 0.7, -0.8, 0.0, 0.6, wrist]] * 5)
        q_demo[:, 1] += np.array([-0.1, 0.0, -0.15, -0.2, -0.1])  # above, at, up, away, down
        q_demo[3:, 0] += 0.4
        chain = np.stack([ik.fk(q) for q in q_demo])
        chain[:2] = chain[:2] @ JAW_FLIP  # the wrist would have to turn past its limit for these
        q, problems = keyframe_joints(ik, chain, np.zeros(6))
        assert problems == []
        for k in (0, 1):
            got = ik.fk(q[k])
            np.testing.assert_allclose(got[:3, 3], chain[k, :3, 3], atol=2e-3)
            assert float(got[:3, 2] @ chain[k, :3, 2]) > np.cos(np.radians(2.0))  # approach
            assert abs(float(got[:3, 1] @ chain[k, :3, 1])) > np.cos(np.radians(2.0))
