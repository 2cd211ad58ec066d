"""The manipulation chain wired in one process around a :class:`SimWorld` (no bus).

Used by tests of the pure logic and by the benchmark that compares the bus chain with the
same chain called in-process. The bus services use the same logic modules.
"""

from __future__ import annotations

import numpy as np

from schemas.manipulation import GraspPlan, GraspRequest
from schemas.sensors import CameraIntrinsics
from schemas.sim import Arm, ExecutionResult, JointTrajectory
from services.grasp.api import plan_grasp
from services.perception.api import VocabularySegmenter, perception_frame
from sim.config import SimSettings
from sim.world import HOME_RAD, SimWorld
from z2s.robot.ik import ArmIK

__all__ = ["WorldExecutor", "WorldGrasps"]


class WorldExecutor:
    def __init__(self, world: SimWorld) -> None:
        self.world = world

    async def execute(self, traj: JointTrajectory) -> ExecutionResult:
        w = self.world
        steps, max_err = 0, 0.0
        start = w.checkpoint()
        for q, g in zip(traj.positions_rad, traj.gripper_m, strict=True):
            w.set_arm_target(traj.arm, np.asarray(q), g)
            steps += w.step_for(traj.dt_s)
            if w.fault is not None:
                break
        if traj.settle_s and w.fault is None:
            steps += w.step_for(traj.settle_s)
        fault = w.fault
        if fault is not None:
            w.restore(start)
        return ExecutionResult(
            fault=fault,
            arm=traj.arm,
            final_rad=[float(v) for v in w.arm_q(traj.arm)],
            final_gripper_m=w.gripper_m(traj.arm),
            max_tracking_error_rad=max_err,
            sim_time_s=w.time_s,
            steps=steps,
        )

    async def arm_state(self, arm: Arm) -> tuple[np.ndarray, float]:
        return self.world.arm_q(arm), self.world.gripper_m(arm)


class WorldGrasps:
    """Perception (embedded segmentation, open3d cloud) and grasp planning on the world."""

    def __init__(self, world: SimWorld, min_score: float = 0.5) -> None:
        self.world = world
        self.min_score = min_score
        self.ik = ArmIK()
        self._frames: dict[str, dict[str, np.ndarray]] = {}
        wrist = SimSettings().hardware().cameras["left_wrist"]
        self.wrist_px = wrist.width_px, wrist.height_px

    async def plan(self, req: GraspRequest) -> GraspPlan:
        w = self.world
        cam = req.camera
        width, height = (w.width, w.height) if cam == "head" else self.wrist_px
        if req.fresh or cam not in self._frames:
            self._frames[cam] = w.render(
                cam, depth=True, segmentation=True, width=width, height=height
            )
            self._frames[cam]["T_world_cam"] = w.T_world_cam(cam)  # where it was taken from
        f = self._frames[cam]
        seg = VocabularySegmenter()
        seg.update(
            f["segmentation"], {v: k for k, v in w.seg_id.items() if k in w.objects}, w.vocabulary()
        )
        fx, fy, cx, cy = w.camera_intrinsics(cam, width, height)
        intr = CameraIntrinsics(
            width_px=width, height_px=height, fx_px=fx, fy_px=fy, cx_px=cx, cy_px=cy
        )
        frame = perception_frame(
            req.text_prompt,
            f["rgb"],
            f["depth_m"],
            intr,
            f["T_world_cam"],
            await seg.segment(f["rgb"], req.text_prompt),
            self.min_score,
            camera=cam,
        )
        return plan_grasp(
            frame,
            req.arm,
            w.T_world_base(req.arm),
            self.ik,
            np.array(HOME_RAD),
            req.depth_offset_m,
            place_xy_m=req.place_xy_m,
        )
