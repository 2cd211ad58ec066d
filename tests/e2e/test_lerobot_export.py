"""The export read by LeRobot itself: LeRobot 0.6 (Python >= 3.12, its own torch) in a separate
virtualenv that the test makes once and keeps (``~/.cache/zero2skill/lerobot-0.6.1``), loading
an export of two recorded episodes (one success, one failure, an idle stretch in each) with
``LeRobotDataset``, iterating a DataLoader, decoding all three views at their
timestamps, reading the tasks as text and the stats with quantiles, and running LeRobot's own
episode-deletion tool on the set (``-k lerobot``).

Making the virtualenv downloads LeRobot's CUDA build of torch (about 4 GB): ``make
lerobot-check`` makes it and runs this test; ``make test`` runs it whenever the virtualenv is
there and otherwise says how to make it (``Z2S_LEROBOT_INSTALL=1`` lets the test make it)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from schemas.criteria import CollectionCriterion
from schemas.run import EpisodeResult, ExecutionLabel, OutcomeLabel
from schemas.sensors import CameraIntrinsics
from schemas.verification import Verdict, VerdictValue
from services.recording.consolidate import Selection, write_dataset
from services.recording.mcap_log import EpisodeLog
from tests.conftest import REPO
from z2s.dataset import STATE_NAMES

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(3000)]

LEROBOT = "lerobot[dataset]==0.6.1"
VENV = Path(os.environ.get("Z2S_LEROBOT_VENV", Path.home() / ".cache/zero2skill/lerobot-0.6.1"))
INSTRUCTION = "put the banana in the basket"
CAMERAS = ("head", "left_wrist", "right_wrist")


def _python312() -> Path | None:
    for name in ("python3.12", "python3.13"):
        if found := shutil.which(name):
            probe = subprocess.run([found, "--version"], capture_output=True, text=True)
            if probe.returncode == 0:
                return Path(found)
    for root in sorted(Path.home().glob(".pyenv/versions/3.1[23]*"), reverse=True):
        if (root / "bin" / "python").exists():
            return root / "bin" / "python"
    return None


@pytest.fixture(scope="module")
def lerobot_python() -> Path:
    py = VENV / "bin" / "python"
    ready = VENV / ".installed"
    if not ready.exists():
        if os.environ.get("Z2S_LEROBOT_INSTALL") != "1":
            pytest.skip(f"LeRobot's virtualenv is not made ({VENV}): make lerobot-check")
        base = _python312()
        if base is None:
            pytest.skip("LeRobot 0.6 needs Python >= 3.12, and none is installed")
        shutil.rmtree(VENV, ignore_errors=True)
        subprocess.run([str(base), "-m", "venv", str(VENV)], check=True)
        subprocess.run([str(py), "-m", "pip", "install", "-q", LEROBOT], check=True, timeout=2400)
        ready.write_text(LEROBOT)
    return py


def _episode(folder: Path, index: int, success: bool, t0_ns: int) -> EpisodeResult:
    """An episode folder as the recorder writes one: 45 joint states at 34 ms with an idle
    second after the 20th, the three cameras every third state, calibrations, the arm bases."""
    log = EpisodeLog(folder / "episode.mcap")
    for arm, y in (("left", 0.3), ("right", -0.3)):
        T = np.eye(4)
        T[1, 3] = y
        log.write_transform("/tf", "world", f"{arm}_base", T, t0_ns)
    k = CameraIntrinsics(width_px=64, height_px=48, fx_px=60, fy_px=60, cx_px=32, cy_px=24)
    t = t0_ns
    for i in range(45):
        t += 34_000_000 + (1_000_000_000 if i == 20 else 0)
        if i % 3 == 0:
            for c, cam in enumerate(CAMERAS):
                if i == 0:
                    log.write_calibration(f"/camera/{cam}/calibration", k, cam, t)
                    log.write_transform("/tf", "world", cam, np.eye(4), t)
                rgb = np.full((48, 64, 3), (5 * i, 100 + 50 * index, 40 * c), np.uint8)
                log.write_image(f"/camera/{cam}", rgb, cam, t)
        log.write_joint_states("/joint_states", STATE_NAMES, [0.01 * i] * len(STATE_NAMES), t)
    log.close()
    criterion = CollectionCriterion(objects=["banana"], container="basket")
    result = EpisodeResult(
        episode_id=f"run-e{index:03d}-a1",
        run_id="run",
        episode_index=index,
        attempt=1,
        execution_label=ExecutionLabel.completed,
        outcome_label=OutcomeLabel.success if success else OutcomeLabel.failure,
        verdict=Verdict(
            verdict=VerdictValue.yes if success else VerdictValue.no, justification="", prompt=""
        ),
        criterion=criterion,
        started_ns=t0_ns,
        ended_ns=t,
    )
    (folder / "result.json").write_text(result.model_dump_json())
    return result


def test_lerobot_reads_the_export_as_its_own(lerobot_python: Path, tmp_path: Path) -> None:
    kept = []
    for i, success in enumerate((True, False)):
        folder = tmp_path / "runs" / "run" / "episodes" / f"run-e{i:03d}-a1"
        folder.mkdir(parents=True)
        kept.append((folder, _episode(folder, i, success, 10**12 * (i + 1))))
    sel = Selection(kept=kept, rejected={}, stale=[], instructions={"run": INSTRUCTION})
    root = tmp_path / "dataset"
    write_dataset(sel, root, size=(64, 48), include_failures=True)
    out = subprocess.run(
        [str(lerobot_python), str(REPO / "tests" / "lerobot_reader.py"), str(root)],
        capture_output=True,
        text=True,
        timeout=600,
        env={**os.environ, "HF_HUB_OFFLINE": "1", "HF_DATASETS_OFFLINE": "1"},
    )
    assert out.returncode == 0, out.stderr[-4000:]
    seen = json.loads(out.stdout.strip().splitlines()[-1])
    assert seen["num_episodes"] == 2
    assert seen["num_frames"] == 2 * 76  # 2.496 s each at 30 Hz, the idle second kept
    assert seen["camera_keys"] == [f"observation.images.{c}" for c in CAMERAS]
    assert {"q01", "q10", "q50", "q90", "q99", "mean", "std", "min", "max"} <= set(
        seen["stats_keys"]
    )
    assert seen["image_stats_shape"] == [3, 1, 1]
    assert seen["tasks"] == [INSTRUCTION]  # the instruction, not its index
    assert seen["task_types"] == ["str"]
    assert seen["frame_shapes"]["observation.images.head"] == [16, 3, 48, 64]
    assert seen["next_success"] == 1  # the successful episode's last frame
    # frames decoded at their times: the first frame's colour, and the last one's (episode 1,
    # camera frame 42: 5 * 42 red, 150 green) after an idle second
    assert seen["first_pixel"] == pytest.approx([0, 100, 0], abs=6)
    assert seen["last_pixel"] == pytest.approx([210, 150, 0], abs=6)
    assert seen["timestamps"][1] == pytest.approx(75 / 30, abs=1e-4)
    assert seen["after_delete"] == 1
