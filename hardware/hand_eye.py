"""Hand-eye calibration from a ChArUco board held by the gripper (OpenCV ``aruco`` and
``calibrateHandEye``); writes the extrinsics into the bindings file.

The board (:mod:`z2s.charuco`: 5 x 7 squares of 30 mm, 22 mm markers, ``DICT_5X5_100``; print it
with ``--print-board board.png`` at 100 % scale) is clamped in the gripper at an unknown but
rigid offset. At each of a set of arm poses the camera sees it: its pose in the camera
(:func:`board_pose`: corners found by ``CharucoDetector``, pose by ``solvePnP``) and the TCP's
pose in the arm base (the arm model's forward kinematics of the measured joints) make one
sample. Two set-ups:

- **eye-to-hand** (the head camera, fixed): the solver gets base->TCP (inverted gripper poses)
  and board->camera; it returns camera->base, and the cell's ``T_world_cam`` is
  ``T_world_base @ T_base_cam``;
- **eye-in-hand** (a wrist camera; the board lies still on the table): gripper->base and
  board->camera give camera->gripper, the binding's ``T_tcp_cam``.

``python -m hardware.hand_eye --camera head --arm left`` runs it on a live cell (the arm moves
through :func:`calibration_joints`, slowly; keep the workspace clear), prints the residuals and
writes ``extrinsics`` of the camera in the bindings file (the previous file kept as ``.bak``).
``tests/unit/hardware/test_hand_eye.py`` verifies it in the simulator: the board rendered on the sim
gripper, the recovered extrinsics within 5 mm and 0.5 degree of the sim's own.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import shutil
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import yaml
from scipy.optimize import least_squares

from schemas.bindings import load_bindings
from schemas.sensors import CameraIntrinsics
from z2s.charuco import BOARD, BOARD_SIZE_M, board_image
from z2s.robot.model import joint_limits

__all__ = [
    "BoardView",
    "Calibration",
    "board_view",
    "calibration_joints",
    "main",
    "solve_eye_in_hand",
    "solve_eye_to_hand",
    "write_extrinsics",
]

MIN_CORNERS = 8  # fewer seen corners: the pose is not trusted


def _K(k: CameraIntrinsics) -> np.ndarray:
    return np.array([[k.fx_px, 0, k.cx_px], [0, k.fy_px, k.cy_px], [0, 0, 1]], dtype=float)


def _T(R: np.ndarray, t: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = np.ravel(t)
    return T


@dataclass(frozen=True, slots=True)
class BoardView:
    """The board as one image shows it."""

    T_cam_board: np.ndarray  # solvePnP's pose (OpenCV camera frame)
    object_m: np.ndarray  # (N, 3) the seen corners on the board
    image_px: np.ndarray  # (N, 2) where the image shows them


def board_view(rgb: np.ndarray, k: CameraIntrinsics) -> BoardView | None:
    """The board's corners and pose in one image; None when too little of it is seen."""
    grey = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY) if rgb.ndim == 3 else rgb
    corners, ids, _, _ = cv2.aruco.CharucoDetector(BOARD).detectBoard(grey)
    if ids is None or len(ids) < MIN_CORNERS:
        return None
    # a ChArUco board's corners come as one (N, 1, 2) array, not the stubs' list of markers
    obj, img = BOARD.matchImagePoints(corners, ids)  # type: ignore[call-overload]
    ok, rvec, tvec = cv2.solvePnP(obj, img, _K(k), None, flags=cv2.SOLVEPNP_ITERATIVE)
    if not ok:
        return None
    T = _T(cv2.Rodrigues(rvec)[0], tvec)
    return BoardView(T, obj.reshape(-1, 3).astype(float), img.reshape(-1, 2).astype(float))


def _split(Ts: list[np.ndarray]) -> tuple[list[np.ndarray], list[np.ndarray]]:
    return [T[:3, :3] for T in Ts], [T[:3, 3].reshape(3, 1) for T in Ts]


@dataclass(frozen=True, slots=True)
class Calibration:
    T: np.ndarray  # the solved transform: T_base_cam (eye-to-hand) or T_tcp_cam (eye-in-hand)
    samples: int
    reprojection_px: float  # RMS of the board's corners reprojected through the solution


def _pack(T: np.ndarray) -> np.ndarray:
    return np.concatenate([np.ravel(cv2.Rodrigues(T[:3, :3])[0]), T[:3, 3]])


def _unpack(x: np.ndarray) -> np.ndarray:
    return _T(cv2.Rodrigues(x[:3].reshape(3, 1))[0], x[3:6])


def _refine(
    X: np.ndarray, Y: np.ndarray, H: list[np.ndarray], views: list[BoardView], K: np.ndarray
) -> tuple[np.ndarray, float]:
    """Bundle adjustment of the chain T_cam_board_i = X^-1 H_i Y on the corners' reprojection
    (the closed-form solver's answer is the start): returns X and the RMS error in pixels."""

    def residuals(x: np.ndarray) -> np.ndarray:
        Xi, Yt = np.linalg.inv(_unpack(x[:6])), _unpack(x[6:])
        out = []
        for Hi, v in zip(H, views, strict=True):
            T = Xi @ Hi @ Yt
            img, _ = cv2.projectPoints(v.object_m, T[:3, :3], T[:3, 3], K, None)
            out.append((img.reshape(-1, 2) - v.image_px).ravel())
        return np.concatenate(out)

    fit = least_squares(residuals, np.r_[_pack(X), _pack(Y)], loss="huber", f_scale=1.0)
    return _unpack(fit.x[:6]), float(np.sqrt(np.mean(fit.fun**2)))


def _solve(
    H: list[np.ndarray],
    views: list[BoardView],
    k: CameraIntrinsics,
    R_g: list[np.ndarray],
    t_g: list[np.ndarray],
) -> Calibration:
    if len(H) != len(views) or len(views) < 5:
        raise ValueError(f"need at least 5 paired samples, got {len(views)}")
    R_t, t_t = _split([v.T_cam_board for v in views])
    R, t = cv2.calibrateHandEye(R_g, t_g, R_t, t_t, method=cv2.CALIB_HAND_EYE_PARK)
    X = _T(R, t)
    Y = np.linalg.inv(H[0]) @ X @ views[0].T_cam_board  # the board in the moving/still frame
    X, rms = _refine(X, Y, H, views, _K(k))
    return Calibration(X, len(views), rms)


def solve_eye_to_hand(
    T_base_tcp: list[np.ndarray], views: list[BoardView], k: CameraIntrinsics
) -> Calibration:
    """A fixed camera, the board in the gripper: T_base_cam."""
    R_g, t_g = _split([np.linalg.inv(T) for T in T_base_tcp])  # base -> gripper
    return _solve(list(T_base_tcp), views, k, R_g, t_g)


def solve_eye_in_hand(
    T_base_tcp: list[np.ndarray], views: list[BoardView], k: CameraIntrinsics
) -> Calibration:
    """A camera on the gripper, the board still on the table: T_tcp_cam."""
    R_g, t_g = _split(T_base_tcp)
    return _solve([np.linalg.inv(T) for T in T_base_tcp], views, k, R_g, t_g)


def calibration_joints(q_nominal: np.ndarray, n: int = 15, seed: int = 0) -> list[np.ndarray]:
    """Joint configurations around ``q_nominal`` (the board facing the camera): the wrist turned
    up to 0.4 rad per joint, the shoulder and elbow up to 0.12, so the board's rotations are
    diverse (the solver needs it) and every pose is reachable (no IK to fail)."""
    rng = np.random.default_rng(seed)
    span = np.array([0.12, 0.12, 0.12, 0.4, 0.4, 0.4])
    limits = joint_limits()
    return [
        np.clip(q_nominal + rng.uniform(-span, span), limits[:, 0], limits[:, 1]) for _ in range(n)
    ]


def write_extrinsics(bindings: Path, camera: str, T: np.ndarray) -> None:
    """Put ``extrinsics`` of ``camera`` into the bindings file (validated; ``.bak`` kept)."""
    doc = yaml.safe_load(bindings.read_text())
    doc["cameras"][camera]["extrinsics"] = np.round(T, 6).tolist()
    shutil.copy2(bindings, bindings.with_suffix(bindings.suffix + ".bak"))
    new = bindings.with_suffix(bindings.suffix + ".new")
    new.write_text(yaml.safe_dump(doc, sort_keys=False, default_flow_style=None))
    load_bindings(new)  # refuse to write a file that does not validate
    new.replace(bindings)


async def _collect(
    camera: str, arm: str, n: int
) -> tuple[list[np.ndarray], list[BoardView], CameraIntrinsics]:
    """Drive the arm through the calibration joints on the live cell (from where it stands, 3 s
    a move); pair the forward kinematics of the measured joints with each frame's board view."""
    from schemas import endpoints as ep
    from schemas.sensors import CameraFrameMeta, JointState
    from schemas.sim import Arm, JointTrajectory
    from services.bus import Bus, BusSettings, Frame
    from services.bus.lifecycle import load_settings
    from z2s.robot.ik import ArmIK
    from z2s.robot.model import ARM_JOINTS, RATE_HZ

    ik = ArmIK()
    tcp: list[np.ndarray] = []
    views: list[BoardView] = []
    intrinsics: CameraIntrinsics | None = None
    async with Bus(load_settings(BusSettings), "hand_eye", declare_alive=False) as bus:
        async with bus.subscribe(ep.JOINT_STATES, maxsize=4) as sub:
            js: JointState = await sub.next(10.0)
        q = np.asarray([js.position_rad[js.names.index(f"{arm}_{j}")] for j in ARM_JOINTS])
        start = q.copy()
        for i, target in enumerate([*calibration_joints(start, n), start]):
            steps = round(3.0 * RATE_HZ)
            out = await bus.call(
                ep.SIM_EXECUTE,
                JointTrajectory(
                    arm=Arm(arm),
                    positions_rad=np.linspace(q, target, steps).tolist(),
                    gripper_m=[0.0] * steps,  # the board stays clamped
                    phase="hand_eye",
                    settle_s=0.5,
                ),
            )
            q = np.asarray(out.final_rad)
            if i == n:
                break  # back where it started
            frame: Frame[CameraFrameMeta] = await bus.capture(ep.camera(camera), 5.0)
            view = board_view(np.asarray(frame.arrays["rgb"]), frame.meta.intrinsics)
            if view is None:
                print(f"pose {i + 1}/{n}: board not seen, skipped")
                continue
            tcp.append(ik.fk(q))
            views.append(view)
            intrinsics = frame.meta.intrinsics
    if intrinsics is None:
        raise SystemExit(f"the {camera} camera never saw the board: is it in the gripper?")
    return tcp, views, intrinsics


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m hardware.hand_eye",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--camera", choices=["head", "left_wrist", "right_wrist"], default="head")
    p.add_argument("--arm", choices=["left", "right"], default="left", help="holds the board")
    p.add_argument("--poses", type=int, default=20)
    p.add_argument("--bindings", type=Path, default=None, help="default: Z2S_BINDINGS")
    p.add_argument("--print-board", type=Path, default=None, help="write the board image, exit")
    p.add_argument(
        "--dry-run", action="store_true", help="print the extrinsics as JSON, write nothing"
    )
    args = p.parse_args(argv)
    if args.print_board is not None:
        cv2.imwrite(str(args.print_board), board_image())
        print(f"wrote {args.print_board}: print it {BOARD_SIZE_M[0] * 100:.0f} cm wide")
        return 0
    import os

    from hardware.cell_driver import Layout
    from schemas.sim import Arm

    bindings = args.bindings or Path(os.environ.get("Z2S_BINDINGS", ""))
    if not args.dry_run and not bindings.is_file():
        p.error("name the bindings file to write: --bindings FILE or Z2S_BINDINGS")
    tcp, views, k = asyncio.run(_collect(args.camera, args.arm, args.poses))
    if args.camera == "head":
        cal = solve_eye_to_hand(tcp, views, k)
        scene = os.environ.get("Z2S_HW_SCENE", "basket")
        T = Layout(scene).T_world_base[Arm(args.arm)] @ cal.T
    else:
        cal = solve_eye_in_hand(tcp, views, k)
        T = cal.T
    print(f"{cal.samples} poses; corners reprojected within {cal.reprojection_px:.2f} px RMS")
    if args.dry_run:
        print(json.dumps({"camera": args.camera, "extrinsics": np.round(T, 6).tolist()}))
        return 0
    write_extrinsics(bindings, args.camera, T)
    print(f"wrote cameras.{args.camera}.extrinsics into {bindings} (the old file: .bak)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
