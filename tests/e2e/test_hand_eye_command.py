"""The hand-eye calibration command on the simulated cell: the sim clamps the ChArUco board in the
left gripper, the arm is put where the head camera sees it, and ``python -m hardware.hand_eye``
drives the arm through its poses over the bus and recovers the head camera's pose within 5 mm
and 0.5 degree of the sim's own (``-k hand_eye``)."""

from __future__ import annotations

import json
import subprocess
import sys

import cv2
import numpy as np
import pytest

from schemas import endpoints as ep
from schemas.sensors import CameraFrameMeta
from schemas.sim import Arm, JointTrajectory, SceneInfoRequest, SceneReset
from services.bus import Bus, BusSettings, Frame
from tests.conftest import REPO
from z2s.robot.ik import ArmIK, IKMode
from z2s.robot.model import HOME_RAD, RATE_HZ

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(600)]

HAND_EYE = [sys.executable, "-m", "hardware.hand_eye"]


async def test_hand_eye_command_recovers_the_sims_head_camera(
    sim: subprocess.Popen[bytes], bus_env: dict[str, str], bus_settings: BusSettings
) -> None:
    async with Bus(bus_settings, "test", declare_alive=False) as bus:
        watcher = bus.watch_alive()
        assert not await watcher.wait_for({"sim"}, 60.0)
        watcher.close()
        await bus.call(ep.SIM_RESET, SceneReset(objects=[], calibration_board=Arm.left))
        info = await bus.call(ep.SIM_SCENE_INFO, SceneInfoRequest())
        T_world_base = np.asarray(next(a for a in info.arms if a.arm is Arm.left).T_world_base)
        frame: Frame[CameraFrameMeta] = await bus.capture(ep.camera("head"), 10.0)
        truth = np.asarray(frame.meta.T_world_cam)
        # the board held up in front of the head camera, facing it (what a person sets up)
        pos = np.array([0.32, 0.10, 0.30])
        z = (pos - truth[:3, 3]) / np.linalg.norm(pos - truth[:3, 3])
        x = np.array([0.0, 1.0, 0.0]) - z * z[1]
        x /= np.linalg.norm(x)
        T = np.eye(4)
        T[:3, :3] = np.c_[x, np.cross(z, x), z]
        T[:3, 3] = pos
        ik = ArmIK()
        q = ik.solve(
            np.linalg.inv(T_world_base) @ T, np.asarray(HOME_RAD), mode=IKMode.position_first
        )
        assert q.ok, q.describe()
        n = round(3 * RATE_HZ)
        await bus.call(
            ep.SIM_EXECUTE,
            JointTrajectory(
                arm=Arm.left,
                positions_rad=np.linspace(HOME_RAD, q.q, n).tolist(),
                gripper_m=[0.0] * n,
                phase="set-up",
            ),
        )
    out = subprocess.run(
        [*HAND_EYE, "--camera", "head", "--arm", "left", "--poses", "20", "--dry-run"],
        env=bus_env,
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=500,
    )
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
    found = np.asarray(json.loads(out.stdout.strip().splitlines()[-1])["extrinsics"])
    dt = float(np.linalg.norm(found[:3, 3] - truth[:3, 3]))
    dR = float(np.degrees(np.linalg.norm(cv2.Rodrigues(found[:3, :3].T @ truth[:3, :3])[0])))
    assert dt < 0.005, f"{dt * 1000:.1f} mm off\n{out.stdout}"
    assert dR < 0.5, f"{dR:.2f} deg off\n{out.stdout}"
