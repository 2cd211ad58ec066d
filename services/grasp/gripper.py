"""The gripper's geometry in the TCP frame, read from the arm model (no second copy).

TCP frame: z = approach (flange to fingertips), y = closing axis (the jaws move along +-y),
x = y x z (the wrist camera's side). Boxes are (centre_z, half_x, half_y, half_z) in metres.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

from z2s.robot.model import GRIPPER_MAX_M, TCP_OFFSET_M, arm_model

__all__ = ["GripperGeometry", "gripper_geometry"]


@dataclass(frozen=True, slots=True)
class GripperGeometry:
    open_half_m: float  # inner half-gap of fully open jaws
    pad_half_x_m: float
    pad_thickness_m: float
    pad_z_m: tuple[float, float]  # pad extent along approach, TCP at 0
    palm_half_x_m: float
    palm_half_y_m: float
    palm_z_m: tuple[float, float]
    tcp_offset_m: float  # flange -> TCP along approach


@cache
def gripper_geometry() -> GripperGeometry:
    m = arm_model()
    pad = m.geom("pad_left")
    palm = m.geom("palm")
    pad_body_z = float(m.body("finger_left").pos[2])
    pad_z = pad_body_z + float(pad.pos[2]) - TCP_OFFSET_M
    palm_z = float(palm.pos[2]) - TCP_OFFSET_M
    return GripperGeometry(
        open_half_m=GRIPPER_MAX_M,
        pad_half_x_m=float(pad.size[0]),
        pad_thickness_m=2 * float(pad.size[1]),
        pad_z_m=(pad_z - float(pad.size[2]), pad_z + float(pad.size[2])),
        palm_half_x_m=float(palm.size[0]),
        palm_half_y_m=float(palm.size[1]),
        palm_z_m=(palm_z - float(palm.size[2]), palm_z + float(palm.size[2])),
        tcp_offset_m=TCP_OFFSET_M,
    )
