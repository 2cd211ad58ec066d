"""Hand-eye calibration verified in the simulator: the ChArUco board rendered on the sim
gripper (eye-to-hand, the head camera) or lying on the table (eye-in-hand, a wrist camera) at
the calibration poses; the recovered extrinsics within 5 mm and 0.5 degree of the sim's own."""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path

import cv2
import mujoco
import numpy as np
import pytest

from hardware.hand_eye import (
    BoardView,
    board_view,
    calibration_joints,
    solve_eye_in_hand,
    solve_eye_to_hand,
    write_extrinsics,
)
from schemas.bindings import BINDINGS_FILE, Bindings, load_bindings
from schemas.sensors import CameraIntrinsics
from sim.model import scene_spec
from z2s.charuco import BOARD_SIZE_M, MOUNT_POS_M, MOUNT_QUAT, board_png
from z2s.robot.ik import ArmIK, IKMode
from z2s.robot.model import ARM_JOINTS, HOME_RAD, T_TCP_WRIST_CAM

pytestmark = [pytest.mark.unit, pytest.mark.timeout(180)]

TOL_M, TOL_DEG = 0.005, 0.5
W, H = 1280, 960


def _pose(d: mujoco.MjData, kind: str, name: str) -> np.ndarray:
    x = getattr(d, kind)(name)
    T = np.eye(4)
    T[:3, :3] = x.xmat.reshape(3, 3)
    T[:3, 3] = x.xpos
    return T


class BoardScene:
    """The basket scene with the board on the left gripper (beside the fingers, facing back
    along the approach) or on the table, rendered kinematically at given joints."""

    def __init__(self, tmp: Path, on_gripper: bool) -> None:
        png = board_png()
        spec = scene_spec("basket")
        spec.visual.global_.offwidth, spec.visual.global_.offheight = W, H
        spec.add_texture(name="charuco", type=mujoco.mjtTexture.mjTEXTURE_2D, file=str(png))
        mat = spec.add_material(name="charuco")
        mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "charuco"
        half = [BOARD_SIZE_M[0] / 2, BOARD_SIZE_M[1] / 2, 0.002]
        geom = {"material": "charuco", "contype": 0, "conaffinity": 0, "size": half}
        box = mujoco.mjtGeom.mjGEOM_BOX
        if on_gripper:
            spec.body("left_link6").add_geom(
                name="charuco", type=box, pos=list(MOUNT_POS_M), quat=list(MOUNT_QUAT), **geom
            )
        else:
            spec.worldbody.add_geom(name="charuco", type=box, pos=[0.28, 0.25, 0.16], **geom)
        self.m = spec.compile()
        self.d = mujoco.MjData(self.m)
        mujoco.mj_forward(self.m, self.d)
        self.adr = [self.m.jnt_qposadr[self.m.joint(f"left_{j}").id] for j in ARM_JOINTS]
        self.renderer = mujoco.Renderer(self.m, H, W)

    def close(self) -> None:
        self.renderer.close()

    def intrinsics(self, camera: str) -> CameraIntrinsics:
        fovy = np.radians(self.m.cam_fovy[self.m.camera(camera).id])
        f = (H / 2) / np.tan(fovy / 2)
        return CameraIntrinsics(width_px=W, height_px=H, fx_px=f, fy_px=f, cx_px=W / 2, cy_px=H / 2)

    def T_world_cam(self, camera: str) -> np.ndarray:
        T = _pose(self.d, "camera", camera)
        T[:3, :3] = T[:3, :3] @ np.diag([1.0, -1.0, -1.0])  # MuJoCo -> OpenCV
        return T

    def view(self, q: np.ndarray, camera: str) -> BoardView | None:
        self.d.qpos[self.adr] = q
        mujoco.mj_forward(self.m, self.d)
        self.renderer.update_scene(self.d, camera=camera)
        return board_view(self.renderer.render(), self.intrinsics(camera))


@pytest.fixture
def tmp(tmp_path: Path) -> Path:
    return tmp_path


def _errors(T: np.ndarray, truth: np.ndarray) -> tuple[float, float]:
    dt = float(np.linalg.norm(T[:3, 3] - truth[:3, 3]))
    dR = np.degrees(np.linalg.norm(cv2.Rodrigues(T[:3, :3].T @ truth[:3, :3])[0]))
    return dt, float(dR)


def _nominal(ik: ArmIK, T_world_base: np.ndarray, pos: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Joints that put the TCP at ``pos`` (world) with its approach along ``z``."""
    x = np.array([0.0, 1.0, 0.0])
    x -= z * (x @ z)
    x /= np.linalg.norm(x)
    T = np.eye(4)
    T[:3, :3] = np.c_[x, np.cross(z, x), z]
    T[:3, 3] = pos
    sol = ik.solve(
        np.linalg.inv(T_world_base) @ T, np.asarray(HOME_RAD), mode=IKMode.position_first
    )
    assert sol.ok, sol.describe()
    return sol.q


def _samples(
    s: BoardScene, ik: ArmIK, joints: list[np.ndarray], camera: str
) -> tuple[list[np.ndarray], list[BoardView]]:
    """The calibration's samples: FK of each pose where the camera sees the board."""
    tcp, views = [], []
    for q in joints:
        v = s.view(q, camera)
        if v is not None:
            tcp.append(ik.fk(q))
            views.append(v)
    assert len(views) >= 12, f"{camera} saw the board in {len(views)} of {len(joints)} poses"
    return tcp, views


@pytest.fixture
def gripper_board(tmp: Path) -> Iterator[BoardScene]:
    s = BoardScene(tmp, on_gripper=True)
    yield s
    s.close()


@pytest.fixture
def table_board(tmp: Path) -> Iterator[BoardScene]:
    s = BoardScene(tmp, on_gripper=False)
    yield s
    s.close()


def test_hand_eye_recovers_the_head_cameras_extrinsics(gripper_board: BoardScene) -> None:
    s, ik = gripper_board, ArmIK()
    T_world_base = _pose(s.d, "body", "left_base_link")
    truth = s.T_world_cam("head")
    pos = np.array([0.32, 0.10, 0.30])
    z = pos - truth[:3, 3]  # the gripper points away from the camera: the board faces it
    q0 = _nominal(ik, T_world_base, pos, z / np.linalg.norm(z))
    tcp, views = _samples(s, ik, calibration_joints(q0, 20), "head")
    cal = solve_eye_to_hand(tcp, views, s.intrinsics("head"))
    dt, dR = _errors(T_world_base @ cal.T, truth)
    assert dt < TOL_M, f"{dt * 1000:.1f} mm off"
    assert dR < TOL_DEG, f"{dR:.2f} deg off"
    assert cal.reprojection_px < 1.0


def test_hand_eye_recovers_the_wrist_cameras_extrinsics(table_board: BoardScene) -> None:
    s, ik = table_board, ArmIK()
    T_world_base = _pose(s.d, "body", "left_base_link")
    board = _pose(s.d, "geom", "charuco")[:3, 3]
    # the wrist camera above the board, looking down at it
    q0 = _nominal(ik, T_world_base, board + np.array([-0.02, 0.0, 0.24]), np.array([0, 0, -1.0]))
    tcp, views = _samples(s, ik, calibration_joints(q0, 20, seed=1), "left_wrist")
    cal = solve_eye_in_hand(tcp, views, s.intrinsics("left_wrist"))
    dt, dR = _errors(cal.T, T_TCP_WRIST_CAM)
    assert dt < TOL_M, f"{dt * 1000:.1f} mm off"
    assert dR < TOL_DEG, f"{dR:.2f} deg off"


def test_hand_eye_writes_the_extrinsics_into_the_bindings_file(tmp: Path) -> None:
    path = tmp / "cell.yaml"
    shutil.copy(BINDINGS_FILE.with_name("piper-realsense.yaml"), path)
    T = np.eye(4)
    T[:3, 3] = [0.1, -0.2, 0.9]
    write_extrinsics(path, "left_wrist", T)

    def wrist(b: Bindings) -> np.ndarray:
        return np.asarray(getattr(b.cameras["left_wrist"], "extrinsics", None), dtype=float)

    assert np.allclose(wrist(load_bindings(path)), T)
    assert path.with_suffix(".yaml.bak").is_file()
    with pytest.raises(ValueError, match="rotation"):
        write_extrinsics(path, "left_wrist", np.diag([1.0, 1.0, -1.0, 1.0]))
    assert np.allclose(wrist(load_bindings(path)), T)  # the refused one did not land
