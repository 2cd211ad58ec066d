"""The export read by LeRobot itself (``pytest -k 'lerobot and conformance'``): two recorded
episodes (one success, one failure, an idle second in each) exported, loaded with
``LeRobotDataset``, iterated through a DataLoader with all three views decoded, the task read as
the instruction's text and the stats with their quantiles; then LeRobot's own tools merge it
with a second export and delete an episode, and its dataset viewer (``lerobot-dataset-viz``)
saves the first episode as a Rerun recording, read back with Rerun's own reader.

Which LeRobot: 0.4.4, which reads the same v3.0 layout, installed ``--no-deps`` into a Python 3.11
virtualenv beside this project's packages, with torch 2.14.1 and torchvision 0.29.1 (LeRobot
imports torchvision, which does not import beside the project's CPU torch) and torchcodec 0.17
on the system's FFmpeg libraries to decode (0.4.4's own backend calls a torchvision reader that
0.29 no longer has); on this machine kind the torch pair lies on disk, so ``make test`` makes it
in about three minutes and keeps it (``~/.cache/zero2skill/lerobot-0.4.4``). LeRobot 0.6.1
needs Python 3.12 and its own CUDA torch (a 5.4 GB download that took 67 minutes here):
``make lerobot-check`` makes that virtualenv too, and the same test then also runs on it.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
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

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(3600)]

CACHE = Path(os.environ.get("Z2S_LEROBOT_CACHE", Path.home() / ".cache" / "zero2skill"))
INSTRUCTION = "put the banana in the basket"
CAMERAS = ("head", "left_wrist", "right_wrist")
# LeRobot 0.4.4 beside the project's packages: what its dataset code imports, nothing more
LEROBOT_044 = ["datasets>=4,<5", "pillow>=10,<13", "accelerate>=1,<2"]
# and what its dataset viewer (lerobot-dataset-viz) imports: Rerun within 0.4.4's own range
VIZ_044 = ["rerun-sdk>=0.24,<0.27", "tqdm>=4,<5"]
# torchvision 0.29 has no VideoReader, which LeRobot 0.4.4's pyav backend calls: it decodes
# with torchcodec, on the system's FFmpeg libraries (make test-packages installs them)
TORCH_044 = ["torch==2.14.1", "torchvision==0.29.1", "torchcodec==0.17.0"]
BACKEND = {"0.4.4": "torchcodec", "0.6.1": "pyav"}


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


def _see_project(venv: Path) -> None:
    """The project's packages, found after the virtualenv's own: this checkout's, whichever
    clone made the kept virtualenv."""
    site = Path(sysconfig.get_paths(vars={"base": str(venv)})["purelib"])
    (site / "zero2skill-project.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")


def _make_044(venv: Path) -> None:
    py = str(venv / "bin" / "python")
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    pip = [py, "-m", "pip", "install", "-q"]
    subprocess.run([*pip, "--no-deps", "lerobot==0.4.4"], check=True, timeout=600)
    subprocess.run([*pip, *TORCH_044, *LEROBOT_044, *VIZ_044], check=True, timeout=2400)


def _make_061(venv: Path) -> None:
    base = _python312()
    if base is None:
        pytest.skip("LeRobot 0.6 needs Python >= 3.12, and none is installed")
    subprocess.run([str(base), "-m", "venv", str(venv)], check=True)
    pip = [str(venv / "bin" / "python"), "-m", "pip", "install", "-q"]
    subprocess.run([*pip, "lerobot[dataset]==0.6.1"], check=True, timeout=5400)


def _reader(version: str) -> Path:
    """The virtualenv's python for this LeRobot version, made once and kept."""
    venv = CACHE / f"lerobot-{version}"
    # the marker names what was installed: a virtualenv kept from other requirements is remade
    wanted = " ".join(
        [version, *TORCH_044, *LEROBOT_044, *VIZ_044] if version == "0.4.4" else [version]
    )
    marker = venv / ".installed"
    if not marker.exists() or marker.read_text() != wanted:
        if version == "0.6.1" and os.environ.get("Z2S_LEROBOT_INSTALL") != "1":
            pytest.skip(f"LeRobot 0.6.1's virtualenv is not made ({venv}): make lerobot-check")
        shutil.rmtree(venv, ignore_errors=True)
        (_make_044 if version == "0.4.4" else _make_061)(venv)
        marker.write_text(wanted)
    if version == "0.4.4":
        _see_project(venv)
    return venv / "bin" / "python"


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


def _export(tmp_path: Path, name: str) -> Path:
    kept = []
    for i, success in enumerate((True, False)):
        folder = tmp_path / name / "runs" / "run" / "episodes" / f"run-e{i:03d}-a1"
        folder.mkdir(parents=True)
        kept.append((folder, _episode(folder, i, success, 10**12 * (i + 1))))
    sel = Selection(kept=kept, rejected={}, stale=[], instructions={"run": INSTRUCTION})
    root = tmp_path / name / "dataset"
    write_dataset(sel, root, size=(64, 48), include_failures=True)
    return root


@pytest.mark.parametrize("version", ["0.4.4", "0.6.1"])
def test_lerobot_conformance_reads_merges_and_edits_the_export(
    version: str, tmp_path: Path
) -> None:
    python = _reader(version)
    first, second = _export(tmp_path, "a"), _export(tmp_path, "b")
    out = subprocess.run(
        [str(python), str(REPO / "tests" / "lerobot_reader.py"), str(first), str(second)],
        capture_output=True,
        text=True,
        timeout=900,
        env={
            **os.environ,
            "HF_HUB_OFFLINE": "1",
            "HF_DATASETS_OFFLINE": "1",
            "Z2S_LEROBOT_VIDEO_BACKEND": BACKEND[version],
        },
    )
    assert out.returncode == 0, out.stderr[-4000:]
    seen = json.loads(out.stdout.strip().splitlines()[-1])
    assert seen["lerobot"] == version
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
    assert seen["merged"] == [4, 4 * 76]
    assert seen["merged_last_task"] == INSTRUCTION
    assert seen["after_delete"] == 1
    # LeRobot's own viewer (lerobot-dataset-viz) shows the episode: every view, each joint and
    # the success flag, frame by frame, in the Rerun recording it saves
    viewer = seen["viewer"]
    if version == "0.4.4":  # the 0.6.1 virtualenv is made without the viewer's extra
        assert viewer is not None
    if viewer is not None:
        assert viewer["images"] == [f"/observation.images.{c}" for c in CAMERAS]
        assert viewer["state_dims"] == len(STATE_NAMES)
        assert viewer["head_frames"] == 76
        assert viewer["last_success"] == [1.0]
