"""The keyframe policy: keyframes found in a recorded trajectory, behaviour cloning learns."""

from __future__ import annotations

import numpy as np
import pytest

from services.motion.phases import min_jerk
from services.policy.model import Samples, episode_tasks, train

pytestmark = pytest.mark.unit

HOME = np.zeros(6)


def synthetic_episode(targets: list[np.ndarray]) -> np.ndarray:
    """A left-arm pick-and-place recorded at 30 Hz: home -> pregrasp -> grasp, close, lift,
    transport, lower, open, retract, home; the right arm idle. (T, 14) like the export."""
    pre, grasp, lift, transport, release = targets
    rows: list[np.ndarray] = []
    q, g = HOME, 0.035

    def move(to: np.ndarray, grip: float, n: int = 30) -> None:
        nonlocal q, g
        for p in min_jerk(q, to, n / 30):
            rows.append(np.r_[p, np.zeros(6), grip, 0.035])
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

    move(pre, 0.035)
    move(grasp, 0.035)
    hold(0.02)
    move(lift, 0.02)
    move(transport, 0.02)
    move(release, 0.02)
    hold(0.035)
    move(transport, 0.035)
    move(HOME, 0.035)
    return np.asarray(rows, np.float32)


def test_keyframes_are_found_from_the_gripper_and_the_stops() -> None:
    rng = np.random.default_rng(0)
    targets = [rng.uniform(-1, 1, 6) for _ in range(5)]
    tasks = episode_tasks(synthetic_episode(targets))
    assert len(tasks) == 1
    arm, start, kf = tasks[0]
    assert arm == 0
    assert start <= 2
    np.testing.assert_allclose(kf, np.stack(targets), atol=0.05)


def test_behaviour_cloning_fits_image_dependent_keyframes() -> None:
    rng = np.random.default_rng(1)
    n = 48
    images = np.zeros((n, 72, 96, 3), np.uint8)
    kfs = np.zeros((n, 5, 6), np.float32)
    arms = np.zeros(n, np.int64)
    for i in range(n):
        x = int(rng.integers(10, 86))
        images[i, 30:42, x - 6 : x + 6] = 255  # an object whose place decides the grasp
        kfs[i] = (x - 48) / 48.0
        arms[i] = int(x > 48)
    samples = Samples(images, arms, kfs, np.arange(n))
    model, info = train(samples, iterations=120, seed=0)
    assert info["loss_last"] < 0.5 * info["loss_first"]
    arm, q = model.predict(images[0])
    assert q.shape == (5, 6)
    assert arm in (0, 1)
