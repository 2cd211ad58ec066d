"""The motion service: the task interface over the bus.

``motion/rpc/run_tasks`` (TaskBatch -> TaskBatchResult) runs pick-and-place quintuples: grasp
plans from ``grasp/rpc/plan``, joint trajectories to ``sim/rpc/execute`` (the robot driver),
reach checks against the joint feedback it returns. A batch that violates the workspace guards
is rejected before any motion with the offending fields named. One batch runs at a time.
"""

from __future__ import annotations

import asyncio

import numpy as np

from schemas import topics
from schemas.manipulation import GraspPlan, GraspRequest, TaskBatch, TaskBatchResult
from schemas.sensors import JointState
from schemas.sim import Arm, ExecutionResult, JointTrajectory, SceneInfo, SceneInfoRequest
from services.bus import Bus, Rejected, RpcError
from services.bus.bridge import Overflow
from services.motion.config import MotionSettings
from services.motion.tasks import GuardViolation, TaskRunner
from z2s.robot.model import ARM_JOINTS

__all__ = ["BusExecutor", "BusGrasps", "MotionService"]


class BusGrasps:
    def __init__(self, bus: Bus, timeout_s: float) -> None:
        self.bus, self.timeout_s = bus, timeout_s

    async def plan(self, req: GraspRequest) -> GraspPlan:
        key = topics.rpc(self.bus.cell, "grasp", "plan")
        return await self.bus.call(key, req, GraspPlan, timeout_s=self.timeout_s)


class BusExecutor:
    """Trajectories to the robot driver; arm state from its joint feedback."""

    def __init__(self, bus: Bus, settings: MotionSettings) -> None:
        self.bus, self.settings = bus, settings
        self.latest: JointState | None = None
        self._state: dict[Arm, tuple[np.ndarray, float]] = {}

    def on_joint_state(self, msg: JointState) -> None:
        self.latest = msg

    async def execute(self, traj: JointTrajectory) -> ExecutionResult:
        duration = len(traj.positions_rad) * traj.dt_s + traj.settle_s
        key = topics.rpc(self.bus.cell, "sim", "execute")
        res = await self.bus.call(
            key, traj, ExecutionResult, timeout_s=duration * 2 + self.settings.execute_margin_s
        )
        self._state[traj.arm] = (np.asarray(res.final_rad), res.final_gripper_m)
        return res

    async def arm_state(self, arm: Arm) -> tuple[np.ndarray, float]:
        if arm in self._state:
            return self._state[arm]
        loop = asyncio.get_running_loop()
        deadline = loop.time() + self.settings.joint_state_timeout_s
        while self.latest is None:
            if loop.time() > deadline:
                raise Rejected("no joint state from the robot driver (is sim running?)")
            await asyncio.sleep(0.02)
        names = self.latest.names
        pos = self.latest.position_rad
        q = np.array([pos[names.index(f"{arm.value}_{j}")] for j in ARM_JOINTS])
        return q, float(pos[names.index(f"{arm.value}_gripper")])

    def forget(self) -> None:
        """Drop cached arm states (the scene was reset under us)."""
        self._state.clear()


class MotionService:
    def __init__(self, bus: Bus, settings: MotionSettings) -> None:
        self.bus = bus
        self.settings = settings
        self.executor = BusExecutor(bus, settings)
        self.grasps = BusGrasps(bus, settings.grasp_timeout_s)
        self._runner: TaskRunner | None = None
        self._busy = asyncio.Lock()

    async def setup(self) -> None:
        cell = self.bus.cell
        self.joints = self.bus.subscribe(
            topics.joint_states(cell), JointState, maxsize=4, overflow=Overflow.KEEP_NEWEST
        )
        self.bus.serve(topics.rpc(cell, "motion", "run_tasks"), TaskBatch, self.run_tasks)

    async def run(self) -> None:
        await self.joints.run(self.executor.on_joint_state)

    async def runner(self) -> TaskRunner:
        if self._runner is None:
            info = await self.bus.call(
                topics.rpc(self.bus.cell, "sim", "scene_info"), SceneInfoRequest(), SceneInfo
            )
            self._runner = TaskRunner(self.grasps, self.executor, np.asarray(info.arms[0].home_rad))
        return self._runner

    async def run_tasks(self, batch: TaskBatch) -> TaskBatchResult:
        if self._busy.locked():
            raise Rejected("a task batch is already running; one at a time")
        async with self._busy:
            try:
                runner = await self.runner()
                self.executor.forget()
                runner.check_guards(batch.tasks)
                return await runner.run(batch)
            except GuardViolation as exc:
                raise Rejected(str(exc)) from exc
            except RpcError as exc:
                raise Rejected(f"a service the batch needs failed: {exc}") from exc
