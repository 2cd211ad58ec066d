"""The hardware bindings file: which driver serves each arm and camera of the cell, and how.

One YAML file (``deploy/bindings/sim.yaml`` by default, ``Z2S_BINDINGS`` names another)
retargets the cell: the simulated cell and a real one differ only in this file. Per arm: the
driver (``sim``, ``piper`` on a CAN interface, or a user's ``plugin`` by import path). Per
camera of :data:`schemas.sensors.CAMERAS`: the driver (``sim``, ``realsense`` by serial number,
or a ``plugin``), its resolution and rate, whether it serves depth, where its intrinsics come
from (the device, or a file), and for a real camera its hand-eye extrinsics (the head's
``T_world_cam``; a wrist camera's ``T_tcp_cam``, written by the calibration command). Errors
name the file and the field (:class:`BindingsError`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from schemas.base import Wire, load_yaml_model
from schemas.sensors import CAMERAS, CameraName
from schemas.sim import Arm
from schemas.workspace import WorkspaceGuards

__all__ = [
    "BINDINGS_FILE",
    "ArmBinding",
    "Bindings",
    "BindingsError",
    "CameraBinding",
    "PiperArm",
    "PluginArm",
    "PluginCamera",
    "RealSenseCamera",
    "SimArm",
    "SimCamera",
    "load_bindings",
]

BINDINGS_FILE = Path(__file__).resolve().parents[1] / "deploy" / "bindings" / "sim.yaml"

Matrix4 = list[list[float]]


def _rigid(v: Matrix4 | None) -> Matrix4 | None:
    if v is None:
        return v
    m = np.asarray(v, dtype=float)
    if m.shape != (4, 4) or not np.allclose(m[3], [0, 0, 0, 1]):
        raise ValueError("must be a 4x4 homogeneous transform (last row 0 0 0 1)")
    R = m[:3, :3]
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-4) or np.linalg.det(R) <= 0:
        raise ValueError("its rotation part is not a rotation (orthonormal, det +1)")
    return v


class BindingsError(ValueError):
    """A bindings file that does not parse or validate; the message names the file and field."""


# --- arms -------------------------------------------------------------------------------------
class SimArm(Wire):
    driver: Literal["sim"] = "sim"


class PiperArm(Wire):
    """An AgileX Piper on a CAN interface (``piper_sdk`` over python-can)."""

    driver: Literal["piper"]
    can_interface: str = Field(min_length=1)  # e.g. "can0" (a udp_multicast group for tests)
    # python-can interface: socketcan for the USB-CAN adapter the arm ships with, slcan for a
    # serial one, udp_multicast for the emulated arm of the tests
    bustype: Literal["socketcan", "slcan", "udp_multicast"] = "socketcan"
    # udp_multicast only: the UDP port (python-can binds every group to its port, so two arms
    # on one host need two ports)
    udp_port: int | None = Field(default=None, ge=1024, le=65535)
    # trajectories run this much slower than planned, and the arm's own speed rate is capped
    # at it (the first runs go slowly)
    speed_scale: float = Field(default=0.3, gt=0, le=1)
    gripper_effort_nm: float = Field(default=1.0, gt=0, le=5)  # the gripper's grip torque


class PluginArm(Wire):
    """A user's driver, ``package.module:Class``, given ``options``."""

    driver: Literal["plugin"]
    entry: str = Field(pattern=r"^[A-Za-z_][\w.]*:[A-Za-z_]\w*$")
    options: dict[str, str | int | float | bool] = Field(default_factory=dict)


ArmBinding = Annotated[SimArm | PiperArm | PluginArm, Field(discriminator="driver")]


# --- cameras ----------------------------------------------------------------------------------
class _Camera(Wire):
    width_px: int = Field(gt=0, le=4096)
    height_px: int = Field(gt=0, le=4096)
    fps: float = Field(default=30.0, gt=0, le=120)
    depth: bool = True  # serves depth_m aligned to the colour image


class SimCamera(_Camera):
    driver: Literal["sim"] = "sim"  # mounted where the scene file puts it


class _Mounted(_Camera):
    # hand-eye: the head's T_world_cam, a wrist camera's T_tcp_cam (from a calibration)
    extrinsics: Matrix4 | None = None

    @field_validator("extrinsics")
    @classmethod
    def _extrinsics_rigid(cls, v: Matrix4 | None) -> Matrix4 | None:
        return _rigid(v)


class RealSenseCamera(_Mounted):
    """An Intel RealSense (``pyrealsense2``), found by serial number."""

    driver: Literal["realsense"]
    serial: str = Field(pattern=r"^\d{6,16}$")
    intrinsics: Literal["device"] | Path = "device"  # from the device, or a calibration file
    # a recorded RealSense file (.db3/.bag) replayed in place of the device (tests, replays)
    playback: Path | None = None


class PluginCamera(_Mounted):
    driver: Literal["plugin"]
    entry: str = Field(pattern=r"^[A-Za-z_][\w.]*:[A-Za-z_]\w*$")
    options: dict[str, str | int | float | bool] = Field(default_factory=dict)


CameraBinding = Annotated[SimCamera | RealSenseCamera | PluginCamera, Field(discriminator="driver")]


class Bindings(Wire):
    arms: dict[Arm, ArmBinding]
    cameras: dict[CameraName, CameraBinding]
    # where commanded motion may go (each arm's base frame): the report's guards unless the
    # cell's table and mounts need others; the motion service and the hardware driver check
    # every trajectory against them
    guards: WorkspaceGuards = Field(default_factory=WorkspaceGuards)

    @model_validator(mode="after")
    def _complete(self) -> Bindings:
        if set(self.arms) != set(Arm):
            raise ValueError(f"arms: bind both {[a.value for a in Arm]}, got {list(self.arms)}")
        missing = [c for c in CAMERAS if c not in self.cameras]
        if missing:
            raise ValueError(f"cameras: bind every camera of the cell; missing {missing}")
        return self

    @property
    def simulated(self) -> bool:
        """Every arm and camera is the simulator's."""
        return all(b.driver == "sim" for b in [*self.arms.values(), *self.cameras.values()])


def load_bindings(path: Path = BINDINGS_FILE) -> Bindings:
    return load_yaml_model(path, Bindings, BindingsError)
