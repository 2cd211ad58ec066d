"""The arm: its description file and the facts every consumer reads from it (one source).

``ARM_XML`` is the arm that the simulator attaches twice into every scene and that Pinocchio
loads for IK. Constants here are read off the model file, never re-typed; ``RATE_HZ`` is the one
trajectory and joint-state rate of the cell (the phase chain samples at it, the sim publishes at
it, the recorder and the dataset export use it).
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import mujoco
import numpy as np

from schemas.sim import RATE_HZ  # joint targets, joint states and recorded frames

__all__ = [
    "ARMS",
    "ARM_JOINTS",
    "ARM_XML",
    "FINGERTIP_M",
    "GRIPPER_MAX_M",
    "HOME_RAD",
    "JAW_FLIP",
    "RATE_HZ",
    "TCP_OFFSET_M",
    "T_TCP_WRIST_CAM",
    "WRIST_SELF_DEPTH_M",
    "arm_model",
    "inside_limits",
    "joint_limits",
]

ARM_XML = Path(__file__).resolve().parent / "assets" / "piper_arm.xml"
ARMS = ("left", "right")
ARM_JOINTS = tuple(f"joint{i}" for i in range(1, 7))
HOME_RAD = (0.0, 0.25, -0.9, 0.0, 0.75, 0.0)  # where each arm starts and returns to


@cache
def arm_model() -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_path(str(ARM_XML))


def _tcp_offset() -> float:
    m = arm_model()
    return float(m.site("tcp").pos[2])


def _gripper_max() -> float:
    m = arm_model()
    return float(m.jnt_range[m.joint("finger_left").id][1])


def _fingertip() -> float:
    m = arm_model()
    pad = m.geom("pad_left")
    return float(m.body("finger_left").pos[2] + pad.pos[2] + pad.size[2]) - _tcp_offset()


TCP_OFFSET_M = _tcp_offset()  # flange -> TCP along the flange z axis
FINGERTIP_M = _fingertip()  # how far the pads' tips reach past the TCP along the approach
GRIPPER_MAX_M = _gripper_max()  # per-finger opening at full stroke
# a TCP pose turned 180 deg about its approach (z): the parallel jaws close on the same grasp
JAW_FLIP = np.diag([-1.0, -1.0, 1.0, 1.0])


def joint_limits() -> np.ndarray:
    """(6, 2) lower/upper limits of the arm joints, from the arm file."""
    m = arm_model()
    return np.array([m.jnt_range[m.joint(j).id] for j in ARM_JOINTS])


def inside_limits(q_rad: np.ndarray) -> np.ndarray:
    """Where an arm stands, put inside its joint limits: where a trajectory starts from. An arm
    sent to a limit under load can settle a few mrad past it, and a trajectory whose first point
    lies there is refused by the motion guard, so the arm could not be moved off the limit."""
    lim = joint_limits()
    out: np.ndarray = np.clip(np.asarray(q_rad, dtype=float), lim[:, 0], lim[:, 1])
    return out


def _T_tcp_wrist_cam() -> np.ndarray:
    m = arm_model()
    cam, tcp = m.camera("wrist"), m.site("tcp")
    assert m.cam_bodyid[cam.id] == m.site_bodyid[tcp.id], "wrist camera and TCP share link6"
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, cam.quat)
    T_body_cam = np.eye(4)
    T_body_cam[:3, :3] = R.reshape(3, 3) @ np.diag([1.0, -1.0, -1.0])  # MuJoCo -> OpenCV
    T_body_cam[:3, 3] = cam.pos
    mujoco.mju_quat2Mat(R, tcp.quat)
    T_body_tcp = np.eye(4)
    T_body_tcp[:3, :3] = R.reshape(3, 3)
    T_body_tcp[:3, 3] = tcp.pos
    return np.linalg.inv(T_body_tcp) @ T_body_cam


def _wrist_self_depth() -> float:
    """The farthest depth at which the wrist camera can see its own jaws (fully open)."""
    m = arm_model()
    T = np.linalg.inv(_T_tcp_wrist_cam())  # TCP frame -> camera frame
    pad = m.geom("pad_left")
    half = np.asarray(pad.size)
    centre = np.asarray(m.body("finger_left").pos) + np.asarray(pad.pos)
    corners = []
    for side in (1.0, -1.0):  # the two jaws mirror about the approach axis
        for dx in (-1, 1):
            for dy in (-1, 1):
                for dz in (-1, 1):
                    c = centre + half * (dx, dy, dz) + (0.0, _gripper_max(), 0.0)
                    corners.append((c[0], side * c[1], c[2] - _tcp_offset(), 1.0))
    depth = (np.asarray(corners) @ T.T)[:, 2]
    return float(depth.max())


# the wrist camera in the TCP frame (OpenCV convention: z along the optical axis)
T_TCP_WRIST_CAM = _T_tcp_wrist_cam()
WRIST_SELF_DEPTH_M = _wrist_self_depth() + 0.01  # nearer than this, a wrist sees its own jaws
