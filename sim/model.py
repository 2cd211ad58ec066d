"""Where the models live and the facts every consumer reads from them (one source of truth).

``ARM_XML`` is the arm that MuJoCo attaches twice into every scene and that Pinocchio loads for
IK. Constants here are read off the model files, never re-typed.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import mujoco
import numpy as np

__all__ = [
    "ARMS",
    "ARM_JOINTS",
    "ARM_XML",
    "ASSETS",
    "CATEGORIES",
    "GRIPPER_MAX_M",
    "TCP_OFFSET_M",
    "arm_model",
    "scene_path",
    "scenes",
]

ASSETS = Path(__file__).resolve().parent / "assets"
ARM_XML = ASSETS / "piper_arm.xml"
ARMS = ("left", "right")
ARM_JOINTS = tuple(f"joint{i}" for i in range(1, 7))
CATEGORIES = ("banana", "grape", "pepper", "chili", "avocado", "gourd", "carambola", "plate")


@cache
def arm_model() -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_path(str(ARM_XML))


def _tcp_offset() -> float:
    m = arm_model()
    return float(m.site("tcp").pos[2])


def _gripper_max() -> float:
    m = arm_model()
    return float(m.jnt_range[m.joint("finger_left").id][1])


TCP_OFFSET_M = _tcp_offset()  # flange -> TCP along the flange z axis
GRIPPER_MAX_M = _gripper_max()  # per-finger opening at full stroke


def scene_path(scene: str) -> Path:
    path = ASSETS / f"scene_{scene}.xml"
    if not path.is_file():
        known = ", ".join(scenes())
        raise ValueError(f"unknown scene {scene!r}; known scenes: {known}")
    return path


def scenes() -> list[str]:
    return sorted(p.stem.removeprefix("scene_") for p in ASSETS.glob("scene_*.xml"))


def joint_limits() -> np.ndarray:
    """(6, 2) lower/upper limits of the arm joints, from the arm file."""
    m = arm_model()
    return np.array([m.jnt_range[m.joint(j).id] for j in ARM_JOINTS])
