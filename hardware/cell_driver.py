"""The hardware cell driver: real arms and cameras behind the same keys the sim serves.

Built from the bindings file: one :class:`ArmDriver` per arm (a Piper on CAN, or a user's
plug-in by import path) and one :class:`CameraDriver` per camera (a RealSense, or a plug-in).
It serves what ``services/driver_contract.py`` checks, so perception, motion, recording and the
orchestrator run on it unchanged:

- ``sim/joint_states`` at ``joint_hz`` on the host's clock (the cell's one clock);
- ``sim/camera/<name>`` at each camera's rate: colour, depth aligned to it in metres, the
  intrinsics, and ``T_world_cam`` (the head's from its hand-eye extrinsics, a wrist's from the
  arm's forward kinematics and its ``T_tcp_cam``);
- ``sim/execute``: the trajectory is checked (joint limits and workspace guards, whoever
  planned it), streamed to the arm at the cell rate stretched by the binding's ``speed_scale``,
  and its end waited for; an arm fault halts both arms and the call fails with an
  infrastructure error naming the fault (the run's ALERT says what to check);
- ``sim/halt``: the arm holds where it is at the next point;
- ``sim/scene_info``: the arms, cameras and table layout (the scene file named in the settings).

The simulation-only keys (reset, place, ground truth, segmentation, settle) are not served: a
real cell's scene is reset by its arms. Devices are opened and a cold camera waited for in
``setup()``, so the driver is alive only once every arm and camera delivers.
"""

from __future__ import annotations

import asyncio
import importlib
import logging
import math
import time
from typing import Any, Protocol, cast

import mujoco
import numpy as np

from hardware.config import HardwareSettings
from hardware.errors import ArmFault, HardwareError
from hardware.piper import ArmReading, PiperDriver
from hardware.realsense import CameraReading, RealSenseDriver
from schemas import endpoints as ep
from schemas.bindings import (
    ArmBinding,
    CameraBinding,
    PiperArm,
    PluginArm,
    PluginCamera,
    RealSenseCamera,
)
from schemas.endpoints import CAMERAS
from schemas.rpc import RejectReason
from schemas.sensors import CameraFrameMeta, CameraIntrinsics, CameraName, JointState
from schemas.sim import (
    Arm,
    ArmInfo,
    CameraInfo,
    ExecutionResult,
    FailureKnobs,
    HaltReply,
    HaltRequest,
    JointTrajectory,
    SceneInfo,
    SceneInfoRequest,
)
from services.bus import Bus, Frame, Rejected
from sim.model import scene_model
from z2s.robot.guards import trajectory_violations
from z2s.robot.ik import ArmIK
from z2s.robot.model import ARM_JOINTS, ARMS, HOME_RAD, T_TCP_WRIST_CAM
from z2s.taxonomy import VOCABULARY

__all__ = ["ArmDriver", "CameraDriver", "HardwareCell", "Layout", "build_arm", "build_camera"]

log = logging.getLogger("z2s.hardware")

ARRIVE_TOL_RAD = 0.01  # a trajectory's end counts as reached within this


class ArmDriver(Protocol):
    """What the cell needs of an arm (``hardware.piper.PiperDriver`` is one)."""

    def connect(self, timeout_s: float = 5.0) -> None: ...
    def enable(self, timeout_s: float = 5.0) -> None: ...
    def read(self) -> ArmReading: ...
    def fault(self) -> str | None: ...
    def command(self, q_rad: np.ndarray, gripper_m: float) -> None: ...
    def halt(self) -> None: ...
    def close(self, timeout_s: float = 2.0) -> None: ...


class CameraDriver(Protocol):
    """What the cell needs of a camera (``hardware.realsense.RealSenseDriver`` is one)."""

    def start(self, timeout_s: float = 15.0) -> None: ...
    def stop(self) -> None: ...
    def intrinsics(self) -> CameraIntrinsics: ...
    def latest(self) -> CameraReading | None: ...
    def stalled(self) -> bool: ...


def _plugin(entry: str, *args: Any) -> Any:
    module, _, name = entry.partition(":")
    try:
        return getattr(importlib.import_module(module), name)(*args)
    except (ImportError, AttributeError) as exc:
        raise HardwareError(f"plug-in {entry!r} cannot be loaded: {exc}") from exc


def build_arm(arm: Arm, binding: ArmBinding) -> ArmDriver:
    match binding:
        case PiperArm():
            return PiperDriver(arm, binding)
        case PluginArm():
            return cast(ArmDriver, _plugin(binding.entry, arm, binding.options))
    raise HardwareError(f"arm {arm.value}: the {binding.driver!r} driver is not hardware")


def build_camera(name: str, binding: CameraBinding) -> CameraDriver:
    match binding:
        case RealSenseCamera():
            return RealSenseDriver(name, binding)
        case PluginCamera():
            return cast(CameraDriver, _plugin(binding.entry, name, binding))
    raise HardwareError(f"camera {name}: the {binding.driver!r} driver is not hardware")


class Layout:
    """The table as the scene file describes it: arm bases and containers (world frame)."""

    def __init__(self, scene: str) -> None:
        m = scene_model(scene)
        d = mujoco.MjData(m)
        mujoco.mj_kinematics(m, d)
        self.T_world_base: dict[Arm, np.ndarray] = {}
        for a in ARMS:
            body = d.body(f"{a}_base_link")
            T = np.eye(4)
            T[:3, :3] = body.xmat.reshape(3, 3)
            T[:3, 3] = body.xpos
            self.T_world_base[Arm(a)] = T
        self.containers: dict[str, tuple[float, float]] = {}
        for i in range(m.nbody):
            name = m.body(i).name
            if name and mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"{name}_floor") >= 0:
                self.containers[name] = (float(d.xpos[i][0]), float(d.xpos[i][1]))


class HardwareCell:
    def __init__(
        self,
        bus: Bus,
        settings: HardwareSettings,
        arms: dict[Arm, ArmDriver] | None = None,
        cameras: dict[str, CameraDriver] | None = None,
    ) -> None:
        self.bus = bus
        self.settings = settings
        self.bindings = settings.hardware()
        self.arms = arms or {a: build_arm(a, b) for a, b in self.bindings.arms.items()}
        self.cameras = cameras or {c: build_camera(c, b) for c, b in self.bindings.cameras.items()}
        self.layout = Layout(settings.scene)
        self.ik = ArmIK()
        self._running: set[Arm] = set()
        self._halt: set[Arm] = set()
        self._sent: dict[str, int] = {}
        self._fault: str | None = None  # an arm's fault stops the cell until it is cleared

    # --- lifecycle -----------------------------------------------------------------------
    async def setup(self) -> None:
        try:
            for arm, drv in self.arms.items():
                await asyncio.to_thread(drv.connect)
                await asyncio.to_thread(drv.enable)
                log.info("%s arm enabled", arm.value)
            for name, cam in self.cameras.items():
                await asyncio.to_thread(cam.start)
                log.info("camera %s streaming", name)
            self._check_extrinsics()
        except HardwareError:
            await asyncio.to_thread(self._close)
            raise
        self.joint_pub = self.bus.publisher(ep.JOINT_STATES)
        self.cam_pubs = {c: self.bus.frame_publisher(ep.camera(c)) for c in CAMERAS}
        self.bus.serve(ep.SIM_EXECUTE, self.execute)
        self.bus.serve(ep.SIM_HALT, self.halt)
        self.bus.serve(ep.SIM_SCENE_INFO, self.scene_info)

    def _check_extrinsics(self) -> None:
        head = self.bindings.cameras["head"]
        if getattr(head, "extrinsics", None) is None:
            raise HardwareError(
                "camera head: no extrinsics in the bindings file; run the hand-eye calibration"
                " (python -m hardware.hand_eye) and put its T_world_cam there"
            )

    async def run(self) -> None:
        try:
            await asyncio.gather(self._publish_joints(), self._publish_cameras())
        finally:
            await asyncio.to_thread(self._close)

    def _close(self) -> None:
        for cam in self.cameras.values():
            cam.stop()
        for arm, drv in self.arms.items():
            try:
                drv.close()
            except HardwareError as exc:
                log.error("%s arm: %s", arm.value, exc)

    # --- publishing ----------------------------------------------------------------------
    def _readings(self) -> dict[Arm, ArmReading]:
        return {a: d.read() for a, d in self.arms.items()}

    def publish_joints(self, readings: dict[Arm, ArmReading]) -> None:
        names = [f"{a}_{j}" for a in ARMS for j in ARM_JOINTS] + [f"{a}_gripper" for a in ARMS]
        q = [float(v) for a in ARMS for v in readings[Arm(a)].q_rad]
        g = [readings[Arm(a)].gripper_m for a in ARMS]
        self.joint_pub.put(
            JointState(
                header=self.joint_pub.header(stamp_ns=time.time_ns()),
                names=names,
                position_rad=q + g,
                moving=bool(self._running),
            )
        )

    async def _publish_joints(self) -> None:
        period = 1.0 / self.settings.joint_hz
        while True:
            t0 = time.monotonic()
            self.publish_joints(self._readings())
            await asyncio.sleep(max(0.0, period - (time.monotonic() - t0)))

    def T_world_cam(self, name: str, readings: dict[Arm, ArmReading]) -> np.ndarray:
        b = self.bindings.cameras[cast(CameraName, name)]
        extrinsics = getattr(b, "extrinsics", None)
        if name == "head":
            return np.asarray(extrinsics, dtype=float)
        arm = Arm(name.removesuffix("_wrist"))
        T_tcp_cam = np.asarray(extrinsics) if extrinsics is not None else T_TCP_WRIST_CAM
        T_base_tcp = self.ik.fk(readings[arm].q_rad)
        return cast(np.ndarray, self.layout.T_world_base[arm] @ T_base_tcp @ T_tcp_cam)

    async def _publish_cameras(self) -> None:
        period = 1.0 / max(b.fps for b in self.bindings.cameras.values())
        while True:
            t0 = time.monotonic()
            readings = self._readings()
            for name, cam in self.cameras.items():
                r = cam.latest()
                if r is None or cam.stalled() or self._sent.get(name) == r.index:
                    continue  # nothing new: never an old frame passed off as a new one
                self._sent[name] = r.index
                pub = self.cam_pubs[name]
                arrays = {"rgb": r.rgb}
                if r.depth_m is not None:
                    arrays["depth_m"] = r.depth_m
                meta = CameraFrameMeta(
                    header=pub.header(stamp_ns=round(r.stamp_s * 1e9)),
                    camera=name,
                    intrinsics=cam.intrinsics(),
                    T_world_cam=self.T_world_cam(name, readings).tolist(),
                )
                pub.put(Frame(meta, arrays))
            await asyncio.sleep(max(0.0, period - (time.monotonic() - t0)))

    # --- RPC handlers --------------------------------------------------------------------
    async def execute(self, traj: JointTrajectory) -> ExecutionResult:
        if len(traj.gripper_m) != len(traj.positions_rad):
            raise Rejected("gripper_m and positions_rad must have one entry per point")
        if any(len(p) != len(ARM_JOINTS) for p in traj.positions_rad):
            raise Rejected(f"each point needs {len(ARM_JOINTS)} joint positions")
        bad = trajectory_violations(traj, self.ik, self.bindings.guards)
        if bad:  # whoever planned it: the motion service checks too, a plug-in may not
            raise Rejected(
                f"trajectory refused by the workspace guards: {'; '.join(bad)}",
                reason=RejectReason.guard,
            )
        if traj.arm in self._running:
            raise Rejected(f"the {traj.arm.value} arm is already running a trajectory")
        if self._fault is not None:
            still = [f"{a.value}: {w}" for a, d in self.arms.items() if (w := d.fault())]
            if still:
                raise Rejected(
                    f"hardware fault, the cell is stopped: {'; '.join(still)}",
                    reason=RejectReason.conflict,
                    state="fault",
                )
            log.info("fault cleared (%s): the cell moves again", self._fault)
            self._fault = None
        drv = self.arms[traj.arm]
        binding = self.bindings.arms[traj.arm]
        scale = getattr(binding, "speed_scale", 1.0)
        dt = traj.dt_s / scale
        self._running.add(traj.arm)
        self._halt.discard(traj.arm)
        max_err, steps = 0.0, 0
        try:
            t0 = time.monotonic()
            for i, (q, g) in enumerate(zip(traj.positions_rad, traj.gripper_m, strict=True)):
                if traj.arm in self._halt:
                    drv.halt()
                    break
                if self._fault is not None:  # the other arm faulted: this one holds too
                    self._stop_cell(self._fault)
                self._command(drv, np.asarray(q), g)
                steps += 1
                if i > 0:
                    err = np.abs(drv.read().q_rad - np.asarray(traj.positions_rad[i - 1]))
                    max_err = max(max_err, float(err.max()))
                await asyncio.sleep(max(0.0, t0 + (i + 1) * dt - time.monotonic()))
            halted = traj.arm in self._halt
            if not halted:
                await self._arrive(drv, np.asarray(traj.positions_rad[-1]), traj.settle_s)
            r = drv.read()
            return ExecutionResult(
                arm=traj.arm,
                final_rad=[float(v) for v in r.q_rad],
                final_gripper_m=r.gripper_m,
                max_tracking_error_rad=max_err,
                sim_time_s=time.time(),
                steps=steps,
                halted=halted,
            )
        finally:
            self._running.discard(traj.arm)
            self._halt.discard(traj.arm)

    def _command(self, drv: ArmDriver, q: np.ndarray, g: float) -> None:
        try:
            drv.command(q, g)
        except ArmFault as exc:
            self._stop_cell(str(exc))

    def _stop_cell(self, why: str) -> None:
        """One arm's fault stops the cell: the other arm holds, the call fails naming it."""
        self._fault = why
        for drv in self.arms.values():
            if drv.fault() is None:
                drv.halt()
        log.error("hardware fault, both arms halted: %s", why)
        raise Rejected(
            f"hardware fault, both arms halted: {why}", reason=RejectReason.conflict, state="fault"
        )

    async def _arrive(self, drv: ArmDriver, target: np.ndarray, settle_s: float) -> None:
        deadline = time.monotonic() + self.settings.settle_timeout_s
        while time.monotonic() < deadline:
            r = drv.read()
            if r.fault is not None:
                self._stop_cell(f"{r.fault}")
            if float(np.abs(r.q_rad - target).max()) < ARRIVE_TOL_RAD:
                break
            await asyncio.sleep(0.01)
        if settle_s > 0:
            await asyncio.sleep(settle_s)

    async def halt(self, req: HaltRequest) -> HaltReply:
        arms = [req.arm] if req.arm is not None else [Arm(a) for a in ARMS]
        stopped = [a for a in arms if a in self._running]
        self._halt.update(stopped)
        for a in stopped:
            self.arms[a].halt()  # at once, not at the next point
        return HaltReply(halted=stopped)

    async def scene_info(self, _req: SceneInfoRequest) -> SceneInfo:
        objects = self.settings.object_list()
        cams = []
        for c in CAMERAS:
            k = self.cameras[c].intrinsics()
            cams.append(
                CameraInfo(
                    name=c,
                    width_px=k.width_px,
                    height_px=k.height_px,
                    fovy_deg=math.degrees(2 * math.atan(k.height_px / (2 * k.fy_px))),
                    has_depth=self.bindings.cameras[cast(CameraName, c)].depth,
                )
            )
        return SceneInfo(
            scene=self.settings.scene,
            arms=[
                ArmInfo(
                    arm=Arm(a),
                    joint_names=list(ARM_JOINTS),
                    T_world_base=self.layout.T_world_base[Arm(a)].tolist(),
                    home_rad=list(HOME_RAD),
                )
                for a in ARMS
            ],
            cameras=cams,
            containers=sorted(self.layout.containers),
            container_centers_m=self.layout.containers,
            objects=objects,
            segmentation_labels={},
            vocabulary={o: VOCABULARY[o] for o in objects},
            knobs=FailureKnobs(),
        )
