"""The motion service: the task interface over the bus.

``motion/rpc/run_tasks`` (TaskBatch -> TaskBatchResult) runs pick-and-place quintuples: grasp
plans from ``grasp/rpc/plan``, joint trajectories to ``sim/rpc/execute`` (the robot driver),
reach checks against the joint feedback it returns. A batch that violates the workspace guards
is rejected before any motion with the offending fields named. One batch runs at a time.

``motion/rpc/execute`` (JointTrajectory -> ExecutionResult) is the guarded way for any other
source of motion (a learned policy) to move an arm: a trajectory outside the joint limits or
whose TCP leaves the workspace box is refused (reason ``guard``) before it reaches the driver.
"""

from __future__ import annotations

import asyncio

import numpy as np

from schemas import endpoints as ep
from schemas.manipulation import GraspPlan, GraspRequest, TaskBatch, TaskBatchResult
from schemas.rpc import RejectReason
from schemas.sensors import JointState
from schemas.sim import Arm, ExecutionResult, JointTrajectory, SceneInfoRequest
from services.bus import Bus, Rejected, RpcError
from services.bus.bridge import Overflow
from services.motion.config import MotionSettings
from services.motion.tasks import GuardViolation, TaskRunner
from z2s.robot.guards import trajectory_violations
from z2s.robot.ik import ArmIK
from z2s.robot.model import ARM_JOINTS

__all__ = ["BusExecutor", "BusGrasps", "MotionService"]


class BusGrasps:
    def __init__(self, bus: Bus, timeout_s: float) -> None:
        self.bus, self.timeout_s = bus, timeout_s

    async def plan(self, req: GraspRequest) -> GraspPlan:
        return await self.bus.call(ep.GRASP_PLAN, req, timeout_s=self.timeout_s)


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
        res = await self.bus.call(
            ep.SIM_EXECUTE, traj, timeout_s=duration * 2 + self.settings.execute_margin_s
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
        self._ik: ArmIK | None = None
        self.guards = settings.guards()

    async def setup(self) -> None:
        self.joints = self.bus.subscribe(ep.JOINT_STATES, maxsize=4, overflow=Overflow.KEEP_NEWEST)
        self.bus.serve(ep.MOTION_RUN_TASKS, self.run_tasks)
        self.bus.serve(ep.MOTION_EXECUTE, self.execute)

    async def run(self) -> None:
        await self.joints.run(self.executor.on_joint_state)

    async def runner(self) -> TaskRunner:
        if self._runner is None:
            info = await self.bus.call(ep.SIM_SCENE_INFO, SceneInfoRequest())
            home = np.asarray(info.arms[0].home_rad)
            self._runner = TaskRunner(self.grasps, self.executor, home, guards=self.guards)
        return self._runner

    async def execute(self, traj: JointTrajectory) -> ExecutionResult:
        """One trajectory from outside the phase chain, checked by the guards first."""
        if self._ik is None:
            self._ik = ArmIK()
        problems = trajectory_violations(traj, self._ik, self.guards)
        if problems:
            raise Rejected(
                f"trajectory refused by the workspace guards: {'; '.join(problems)}",
                reason=RejectReason.guard,
            )
        if self._busy.locked():
            raise Rejected("a task batch is running; trajectories wait for it to finish")
        return await self.executor.execute(traj)

    async def run_tasks(self, batch: TaskBatch) -> TaskBatchResult:
        if self._busy.locked():
            raise Rejected(
                "a task batch is already running; one at a time", reason=RejectReason.conflict
            )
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
