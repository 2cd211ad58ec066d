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
    descends,
    episode_tasks,
    keyframe_joints,
    train,
)
from z2s.robot.ik import ArmIK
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


@pytest.mark.timeout(360)  # 250 training steps: minutes when other work shares the cores
def test_behaviour_cloning_finds_the_object_the_demonstrations_grasped() -> None:
    """Demonstrations grasp a white block wherever it lies; on images it has not seen, the
    policy's grasp point lands on the block."""
    rng = np.random.default_rng(1)
    ik = ArmIK()
    n, held_out = 56, 8
    home = np.array([0.0, 0.6, -0.9, 0.0, 0.75, 0.0])
    kfs = np.stack([home + rng.uniform(-0.25, 0.25, (5, 6)) for _ in range(n)]).astype(np.float32)
    arms = np.zeros(n, np.int64)
    grasp = np.stack([ik.fk(k[1])[:3, 3] for k in kfs])
    calib = _camera_over(grasp)
    uv = calib.project(grasp)
    assert (uv[:, 0] > 4).all()
    assert (uv[:, 0] < IMAGE_W - 4).all()
    assert (uv[:, 1] > 4).all()
    assert (uv[:, 1] < IMAGE_H - 4).all()
    images = np.full((n, IMAGE_H, IMAGE_W, 3), 60, np.uint8)
    for i, (u, v) in enumerate(np.round(uv).astype(int)):
        images[i, v - 3 : v + 4, u - 3 : u + 4] = 255
    train_set = Samples(
        images[:-held_out], arms[:-held_out], kfs[:-held_out], np.arange(n - held_out), calib
    )
    model, info = train(train_set, iterations=250, seed=0)
    assert info["loss_last"] < info["loss_first"]
    errors = []
    for i in range(n - held_out, n):
        arm, T = model.predict(images[i], calib)
        assert arm == 0
        assert T.shape == (5, 4, 4)
        errors.append(np.linalg.norm(T[1, :2, 3] - grasp[i, :2]))
    assert np.median(errors) < 0.02, errors


def test_keyframe_poses_become_joint_targets_the_arm_reaches() -> None:
    ik = ArmIK()
    q_demo = np.array([[0.1, 0.7, -0.8, 0.0, 0.6, 0.1]] * 5) + np.linspace(0, 0.2, 5)[:, None]
    T = np.stack([ik.fk(q) for q in q_demo])
    q, problems = keyframe_joints(ik, T, np.zeros(6))
    assert problems == []
    for qk, Tk in zip(q, T, strict=True):
        np.testing.assert_allclose(ik.fk(qk)[:3, 3], Tk[:3, 3], atol=2e-3)
