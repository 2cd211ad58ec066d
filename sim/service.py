"""The sim driver service: steps the MuJoCo work cell and exposes it on the bus as a robot.

Publishes ``sim/joint_states`` and ``sim/camera/{head,left_wrist,right_wrist}``; serves
``sim/rpc/{reset,execute,place,scene_info,ground_truth,segment,settle,halt}``. Joint
trajectories arrive as 30 Hz targets and are executed point by point; the loop yields between
points so other calls stay responsive (``halt`` cuts a trajectory short: the arm holds where it
stopped). Ground truth and segmentation are simulation-only endpoints.
"""

from __future__ import annotations

import asyncio
import logging
import time
from typing import cast

import numpy as np

from schemas import endpoints as ep
from schemas.bindings import CameraBinding
from schemas.endpoints import CAMERAS
from schemas.sensors import CameraFrameMeta, CameraIntrinsics, CameraName, JointState
from schemas.sim import (
    Arm,
    ArmInfo,
    CameraInfo,
    ExecutionResult,
    GroundTruth,
    GroundTruthRequest,
    HaltReply,
    HaltRequest,
    JointTrajectory,
    PlaceRequest,
    SceneInfo,
    SceneInfoRequest,
    SceneReset,
    SceneState,
    SegmentationMeta,
    SegmentationRequest,
    SettleRequest,
)
from services.bus import Bus, Frame, Rejected
from sim.config import SimSettings
from sim.world import HOME_RAD, SimWorld, SimWorldError
from z2s.robot.model import ARM_JOINTS, ARMS

__all__ = ["SimService"]

log = logging.getLogger("z2s.sim")


class SimService:
    def __init__(self, bus: Bus, settings: SimSettings, world: SimWorld | None = None) -> None:
        self.bus = bus
        self.settings = settings
        self.bindings = settings.hardware()
        head = self.bindings.cameras["head"]
        self.world = world or SimWorld(
            SceneReset(scene=settings.scene, objects=settings.object_list(), seed=settings.seed),
            width=head.width_px,
            height=head.height_px,
        )
        self._lock = asyncio.Lock()
        self._moving = False
        self._running: set[Arm] = set()  # arms with a trajectory in progress
        self._halt: set[Arm] = set()  # of those, the ones a halt has stopped
        self._last_camera_sim_s = -1.0

    async def setup(self) -> None:
        self.joint_pub = self.bus.publisher(ep.JOINT_STATES)
        self.cam_pubs = {c: self.bus.frame_publisher(ep.camera(c)) for c in CAMERAS}
        serve = self.bus.serve
        serve(ep.SIM_RESET, self.reset)
        serve(ep.SIM_EXECUTE, self.execute)
        serve(ep.SIM_PLACE, self.place)
        serve(ep.SIM_SCENE_INFO, self.scene_info)
        serve(ep.SIM_GROUND_TRUTH, self.ground_truth)
        serve(ep.SIM_SEGMENT, self.segment)
        serve(ep.SIM_SETTLE, self.settle)
        serve(ep.SIM_HALT, self.halt)

    async def run(self) -> None:
        cam_period = 1.0 / self.settings.idle_camera_hz
        joint_period = 1.0 / self.settings.idle_joint_hz
        next_cam = time.monotonic()
        while True:
            t0 = time.monotonic()
            if not self._moving:
                async with self._lock:
                    self.world.step_for(joint_period)  # the scene lives on at wall-clock pace
                    self.publish_joints(moving=False)
                    if t0 >= next_cam:
                        self.publish_cameras()
                        next_cam = t0 + cam_period
            await asyncio.sleep(max(0.0, joint_period - (time.monotonic() - t0)))

    # --- publishing ----------------------------------------------------------------------
    def _sim_ns(self) -> int:
        return int(self.world.time_s * 1e9)

    def publish_joints(self, moving: bool) -> None:
        w = self.world
        self.joint_pub.put(
            JointState(
                header=self.joint_pub.header(stamp_ns=self._sim_ns()),
                names=w.joint_names(),
                position_rad=w.joint_positions(),
                velocity_rad_s=w.joint_velocities(),
                moving=moving,
            )
        )

    def publish_cameras(self, *, depth: bool = True) -> None:
        """One frame from each camera someone listens to; RGB-D where it is bound so and
        ``depth`` (frames an arm's motion publishes leave it out: ``motion_depth``)."""
        w = self.world
        for cam, pub in self.cam_pubs.items():
            if cam in w.knobs.silent_cameras or not pub.has_subscribers:
                continue
            width, height = self._size(cam)
            arrays = w.render(
                cam, depth=depth and self._camera(cam).depth, width=width, height=height
            )
            fx, fy, cx, cy = w.camera_intrinsics(cam, width, height)
            meta = CameraFrameMeta(
                header=pub.header(stamp_ns=self._sim_ns()),
                camera=cam,
                intrinsics=CameraIntrinsics(
                    width_px=width, height_px=height, fx_px=fx, fy_px=fy, cx_px=cx, cy_px=cy
                ),
                T_world_cam=w.T_world_cam(cam).tolist(),
            )
            pub.put(Frame(meta, arrays))
        self._last_camera_sim_s = w.time_s

    # --- RPC handlers --------------------------------------------------------------------
    async def reset(self, req: SceneReset) -> SceneState:
        async with self._lock:
            try:
                self.world.reset(req)
            except SimWorldError as exc:
                raise Rejected(str(exc)) from exc
            self.publish_cameras()
            return self._state()

    async def place(self, req: PlaceRequest) -> SceneState:
        async with self._lock:
            try:
                self.world.place_objects(req.placements, req.seed)
            except SimWorldError as exc:
                raise Rejected(str(exc)) from exc
            return self._state()

    def _state(self) -> SceneState:
        w = self.world
        return SceneState(
            scene=w.request.scene,
            seed=w.request.seed,
            sim_time_s=w.time_s,
            objects=[w.object_state(o) for o in w.objects],
        )

    async def execute(self, traj: JointTrajectory) -> ExecutionResult:
        if len(traj.gripper_m) != len(traj.positions_rad):
            raise Rejected("gripper_m and positions_rad must have one entry per point")
        if any(len(p) != len(ARM_JOINTS) for p in traj.positions_rad):
            raise Rejected(f"each point needs {len(ARM_JOINTS)} joint positions")
        w = self.world
        cam_period = 1.0 / self.settings.motion_camera_hz
        real_time = traj.real_time or self.settings.real_time
        async with self._lock:
            self._moving = True
            self._running.add(traj.arm)
            self._halt.discard(traj.arm)
            try:
                max_err, steps = 0.0, 0
                start_wall, start_sim = time.monotonic(), w.time_s
                start = w.checkpoint()
                for i, (q, g) in enumerate(zip(traj.positions_rad, traj.gripper_m, strict=True)):
                    if traj.arm in self._halt:  # hold where it is now
                        w.set_arm_target(traj.arm, w.arm_q(traj.arm), w.gripper_m(traj.arm))
                        steps += w.step_for(traj.dt_s)
                        break
                    target = np.asarray(q)
                    w.set_arm_target(traj.arm, target, g)
                    steps += w.step_for(traj.dt_s)
                    if w.fault is not None:
                        break
                    if i > 0:  # tracking error against the previous target (one-step lag)
                        err = np.abs(w.arm_q(traj.arm) - np.asarray(traj.positions_rad[i - 1]))
                        max_err = max(max_err, float(err.max()))
                    self.publish_joints(moving=True)
                    if w.time_s - self._last_camera_sim_s >= cam_period - 1e-9:
                        self.publish_cameras(depth=self.settings.motion_depth)
                    if real_time:
                        lag = (w.time_s - start_sim) - (time.monotonic() - start_wall)
                        await asyncio.sleep(max(0.0, lag))
                    else:
                        await asyncio.sleep(0)
                halted = traj.arm in self._halt
                if traj.settle_s > 0 and w.fault is None and not halted:
                    n = max(1, round(traj.settle_s / traj.dt_s))
                    for _ in range(n):
                        steps += w.step_for(traj.dt_s)
                        if w.fault is not None:
                            break
                        self.publish_joints(moving=True)
                        if w.time_s - self._last_camera_sim_s >= cam_period - 1e-9:
                            self.publish_cameras(depth=self.settings.motion_depth)
                        await asyncio.sleep(0)
                fault = w.fault
                if fault is not None:  # the sim, not a person, puts the scene back
                    log.warning("physics fault during %s: %s; scene restored", traj.phase, fault)
                    w.restore(start)
                    self.publish_cameras()
                self.publish_joints(moving=False)
                return ExecutionResult(
                    fault=fault,
                    halted=halted,
                    arm=traj.arm,
                    final_rad=[float(v) for v in w.arm_q(traj.arm)],
                    final_gripper_m=w.gripper_m(traj.arm),
                    max_tracking_error_rad=max_err,
                    sim_time_s=w.time_s,
                    steps=steps,
                )
            finally:
                self._moving = False
                self._running.discard(traj.arm)
                self._halt.discard(traj.arm)

    async def halt(self, req: HaltRequest) -> HaltReply:
        """Stop the named arm's trajectory (both: ``arm`` None) at its next point. Not behind
        the execution lock: it must get through while a trajectory runs."""
        arms = [req.arm] if req.arm is not None else [Arm(a) for a in ARMS]
        stopped = [a for a in arms if a in self._running]
        self._halt.update(stopped)
        return HaltReply(halted=stopped)

    async def settle(self, req: SettleRequest) -> SceneState:
        async with self._lock:
            self.world.step_for(req.seconds)
            return self._state()

    async def scene_info(self, _req: SceneInfoRequest) -> SceneInfo:
        w = self.world
        return SceneInfo(
            scene=w.request.scene,
            arms=[
                ArmInfo(
                    arm=Arm(a),
                    joint_names=list(ARM_JOINTS),
                    T_world_base=w.T_world_base(Arm(a)).tolist(),
                    home_rad=list(HOME_RAD),
                )
                for a in ARMS
            ],
            cameras=[
                CameraInfo(
                    name=c,
                    width_px=self._size(c)[0],
                    height_px=self._size(c)[1],
                    fovy_deg=float(w.model.cam_fovy[w.model.camera(c).id]),
                    has_depth=self._camera(c).depth,
                )
                for c in CAMERAS
            ],
            containers=sorted(w.containers),
            container_centers_m={
                n: ((c.x[0] + c.x[1]) / 2, (c.y[0] + c.y[1]) / 2) for n, c in w.containers.items()
            },
            objects=list(w.objects),
            segmentation_labels={v: k for k, v in w.seg_id.items() if k in w.objects},
            vocabulary=w.vocabulary(),
            knobs=w.knobs,
        )

    async def ground_truth(self, _req: GroundTruthRequest) -> GroundTruth:
        return self.world.ground_truth()

    def _size(self, camera: str) -> tuple[int, int]:
        if camera == "head":
            return self.world.width, self.world.height
        b = self._camera(camera)
        return b.width_px, b.height_px

    def _camera(self, camera: str) -> CameraBinding:
        return self.bindings.cameras[cast(CameraName, camera)]

    async def segment(self, req: SegmentationRequest) -> Frame[SegmentationMeta]:
        w = self.world
        if req.camera not in CAMERAS:
            raise Rejected(f"no camera {req.camera!r}: the cell has {', '.join(CAMERAS)}")
        width, height = self._size(req.camera)
        async with self._lock:
            seg = w.render(req.camera, segmentation=True, width=width, height=height)[
                "segmentation"
            ]
        meta = SegmentationMeta(
            camera=req.camera,
            sim_time_s=w.time_s,
            labels={v: k for k, v in w.seg_id.items() if k in w.objects},
            vocabulary=w.vocabulary(),
        )
        return Frame(meta, {"segmentation": seg})
