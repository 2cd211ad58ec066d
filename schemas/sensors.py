"""Sensor messages: joint states and camera frames.

Camera frames travel as a binary payload (see ``services.bus.codec``): a JSON header holding a
:class:`CameraFrameMeta` plus raw arrays. Nothing on the hot path is base64 in JSON.

Frames: ``T_a_b`` is the 4x4 homogeneous transform taking points in frame ``b`` to frame ``a``,
row-major. Camera frames use the OpenCV convention (x right, y down, z forward).
"""

from __future__ import annotations

from typing import Literal, get_args

from pydantic import Field

from schemas.base import Message, Wire

__all__ = ["CAMERAS", "CameraFrameMeta", "CameraIntrinsics", "CameraName", "JointState"]

# the cell's cameras: the head, and one on each arm's wrist (named after its arm); all RGB-D
CameraName = Literal["head", "left_wrist", "right_wrist"]
CAMERAS: tuple[str, ...] = get_args(CameraName)


class JointState(Message):
    """Joint positions of every arm joint and gripper, stamped in sim or hardware time.

    ``names[i]`` labels ``position_rad[i]``; gripper joints report finger opening in metres under
    ``position_rad`` for uniformity and carry the suffix ``_gripper``.
    """

    names: list[str]
    position_rad: list[float]
    velocity_rad_s: list[float] = Field(default_factory=list)
    moving: bool = False


class CameraIntrinsics(Wire):
    width_px: int = Field(gt=0)
    height_px: int = Field(gt=0)
    fx_px: float = Field(gt=0)
    fy_px: float = Field(gt=0)
    cx_px: float
    cy_px: float

    def matrix(self) -> list[list[float]]:
        """The 3x3 pinhole camera matrix K."""
        return [[self.fx_px, 0.0, self.cx_px], [0.0, self.fy_px, self.cy_px], [0.0, 0.0, 1.0]]


class CameraFrameMeta(Message):
    """Metadata of one camera frame; the arrays ride beside it in the binary payload.

    Arrays: ``rgb`` uint8 (H, W, 3); optional ``depth_m`` float32 (H, W) in metres along the
    optical axis, 0 where invalid; optional ``segmentation`` int32 (H, W) object ids (sim only).
    ``T_world_cam`` places the camera in the world frame.
    """

    camera: str
    intrinsics: CameraIntrinsics
    T_world_cam: list[list[float]]
