"""The policy service: ``policy/rpc/run_tasks`` (TaskBatch -> TaskBatchResult), the same
interface as the motion service, so the orchestrator can run the policy as its collection
routine; ``policy/rpc/load`` (PolicyLoad -> PolicyInfo) swaps the weights.

Each task is one look-and-act step: capture the head image with the arms at home, predict the
arm and its five keyframe poses (the frame's calibration turns the grasp pixel into a point),
solve them to joint targets with the motion service's IK, and execute them as min-jerk joint
trajectories on ``sim/execute`` (closing the gripper at the grasp keyframe, opening it at
release), then return home. The task's text prompt and place target are not read: the image
decides, as it would for a policy deployed with no agent.
"""

from __future__ import annotations

import asyncio
import json
import logging
import time
from pathlib import Path

import numpy as np
import torch

from schemas import endpoints as ep
from schemas.manipulation import PickPlaceTask, TaskBatch, TaskBatchResult, TaskResult, TaskStatus
from schemas.policy import PolicyInfo, PolicyLoad
from schemas.rpc import RejectReason
from schemas.sim import Arm, ExecutionResult, JointTrajectory, SceneInfoRequest
from services.bus import Bus, Rejected, RpcRemoteError
from services.policy.config import PolicySettings
from services.policy.model import (
    OPEN_M,
    Calibration,
    KeyframePolicy,
    keyframe_joints,
    load_policy,
)
from z2s.robot.ik import ArmIK
from z2s.robot.model import ARMS, RATE_HZ, inside_limits
from z2s.robot.phases import PhaseName, min_jerk, phase_duration

__all__ = ["PolicyService"]

log = logging.getLogger("z2s.policy")

# the phases the jaws hold the object through: closed on nothing there, the task has failed
HOLDING = (PhaseName.close, PhaseName.lift, PhaseName.transport, PhaseName.lower)


class PolicyService:
    def __init__(self, bus: Bus, settings: PolicySettings) -> None:
        self.bus = bus
        self.settings = settings
        self.model: KeyframePolicy | None = None
        self.path: Path | None = None
        self.info: dict[str, object] = {}
        self.ik = ArmIK()  # one arm model for both arms: each keyframe pose is in its arm's frame
        torch.set_num_threads(settings.torch_threads)

    async def setup(self) -> None:
        self.bus.serve(ep.POLICY_RUN_TASKS, self.run_tasks)
        self.bus.serve(ep.POLICY_LOAD, self.load)
        if self.settings.path is not None:
            await self.load(PolicyLoad(path=str(self.settings.path)))

    async def run(self) -> None:
        await asyncio.Event().wait()

    async def load(self, req: PolicyLoad) -> PolicyInfo:
        path = Path(req.path)
        if not path.exists():
            raise Rejected(f"no policy weights at {path}", reason=RejectReason.not_found)
        self.model = await asyncio.to_thread(load_policy, path)
        self.path = path
        meta = path.with_suffix(".json")
        self.info = json.loads(meta.read_text()) if meta.exists() else {}
        log.info("policy loaded from %s", path)
        return PolicyInfo(path=str(path), loaded=True, info=self.info)

    async def _execute(self, arm: Arm, q: np.ndarray, grip: float, phase: str) -> ExecutionResult:
        return await self.bus.call(
            ep.MOTION_EXECUTE,
            JointTrajectory(
                arm=arm,
                positions_rad=q.tolist(),
                gripper_m=[grip] * len(q),
                settle_s=0.1,
                phase=phase,
            ),
            timeout_s=120,
        )

    async def run_tasks(self, batch: TaskBatch) -> TaskBatchResult:
        if self.model is None:
            raise Rejected("no policy is loaded (policy/rpc/load)", reason=RejectReason.conflict)
        t0 = time.monotonic()
        info = await self.bus.call(ep.SIM_SCENE_INFO, SceneInfoRequest())
        home = {a.arm: np.asarray(a.home_rad) for a in info.arms}
        bases = {a.arm.value: np.asarray(a.T_world_base) for a in info.arms}
        results = []
        for task in batch.tasks:
            frame = await self.bus.capture(ep.camera("head"), 5.0)
            m = frame.meta
            i = m.intrinsics
            calib = Calibration.scaled(
                np.asarray(i.matrix()),
                (i.width_px, i.height_px),
                np.asarray(m.T_world_cam),
                bases,
            )
            arm_i, poses = await asyncio.to_thread(
                self.model.predict, np.asarray(frame.arrays["rgb"]), calib
            )
            arm = Arm(ARMS[arm_i])
            kf, problems = await asyncio.to_thread(keyframe_joints, self.ik, poses, home[arm])
            if problems:
                log.info("policy keyframes not reached exactly: %s", "; ".join(problems))
            results.append(await self._act(task, arm, kf, home[arm]))
        return TaskBatchResult(
            results=results,
            completed=sum(r.status is TaskStatus.completed for r in results),
            wall_time_s=time.monotonic() - t0,
        )

    async def _act(
        self, task: PickPlaceTask, arm: Arm, kf: np.ndarray, home: np.ndarray
    ) -> TaskResult:
        s = self.settings
        sim_s = 0.0
        q = home
        plan = [
            (PhaseName.pre_grasp, kf[0], OPEN_M),
            (PhaseName.approach, kf[1], OPEN_M),
            (PhaseName.close, None, 0.0),
            (PhaseName.lift, kf[2], 0.0),
            (PhaseName.transport, kf[3], 0.0),
            (PhaseName.lower, kf[4], 0.0),
            (PhaseName.release, None, OPEN_M),
            (PhaseName.retract, kf[3], OPEN_M),
            (PhaseName.home, home, OPEN_M),
        ]
        status, failed, reason = TaskStatus.completed, None, ""
        for phase, target, grip in plan:
            if target is None:
                hold = s.close_hold_s if phase == "close" else s.open_hold_s
                traj = np.repeat(q[None], max(1, int(hold * RATE_HZ)), axis=0)
            else:
                traj = min_jerk(q, target, phase_duration(q, target))
            try:
                res = await self._execute(arm, traj, grip, phase)
            except RpcRemoteError as exc:
                if exc.reply.reason is not RejectReason.guard:
                    raise
                # the motion service refused a predicted motion: nothing moved, the task failed
                status, failed, reason = TaskStatus.failed, str(phase), exc.reply.message
                break
            sim_s += res.sim_time_s
            q = inside_limits(np.asarray(res.final_rad))
            empty = res.final_gripper_m < 0.001  # the jaws met: nothing between them
            if empty and status is TaskStatus.completed and phase in HOLDING:
                status, failed = TaskStatus.failed, str(phase)
                reason = (
                    "the gripper closed on nothing (grasp missed)"
                    if phase == "close"
                    else f"the object slipped out of the gripper during {phase}"
                )
        return TaskResult(
            task=task, status=status, failed_phase=failed, reason=reason, sim_time_s=sim_s
        )
