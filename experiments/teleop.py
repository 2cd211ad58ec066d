"""The teleoperation stand-in's eyes and hands: a person who sees the scene and does not miss.

What the person sees is the simulator's ground truth (``ObjectState``: where the object is,
its footprint's long axis and size, how high it stands), not a camera cloud; from it they
choose the grasp a person would: straight down over the middle, the jaws across the narrow
side, opened a little wider than the object, the fingertips a little below its middle (near
the bottom of a flat one). The motion is the cell's phase chain at a person's pace: every
phase a minimum-jerk movement (the classic model of human reaching) at ``HUMAN_PACE`` of the
scripted chain's speed. The demonstration runs through the same task runner and driver as
every other source, so its episodes are recorded and exported like Zero2Skill's.
"""

from __future__ import annotations

from collections.abc import Awaitable, Callable

import numpy as np

from schemas import endpoints as ep
from schemas.manipulation import GraspFailure, GraspPlan, GraspRequest, PickPlaceTask, TaskBatch
from schemas.sim import (
    Arm,
    ExecutionResult,
    GroundTruthRequest,
    JointTrajectory,
    ObjectState,
    SceneInfoRequest,
    SettleRequest,
)
from services.bus import Bus, RpcError
from services.motion.api import Executor, TaskRunner
from services.orchestrator.api import CommandOutcome
from z2s.robot.ik import ArmIK
from z2s.robot.model import ARM_JOINTS, FINGERTIP_M, GRIPPER_MAX_M, JAW_FLIP
from z2s.robot.phases import PRE_GRASP_BACKOFF_M, ready_seed

__all__ = ["HUMAN_PACE", "GroundTruthGrasps", "MotionExecutor", "human_runner", "teleoperate"]

HUMAN_PACE = 0.4  # a teleoperator's movements, as a fraction of the scripted chain's speed
OPEN_MARGIN_M = 0.010  # the jaws open this far past the object, per side
TIP_BELOW_MIDDLE_M = 0.006  # the fingertips this far below the object's middle ...
TIP_ABOVE_BOTTOM_M = 0.005  # ... but never lower than this above what it stands on


class GroundTruthGrasps:
    """A grasp source (the task runner's protocol) that plans from what a person sees.
    ``look(name)``: the object's ground-truth state (None: not in the scene);
    ``T_world_base(arm)``: the arm's mount."""

    def __init__(
        self,
        look: Callable[[str], Awaitable[ObjectState | None]],
        T_world_base: Callable[[GraspRequest], np.ndarray],
        home_rad: np.ndarray,
    ) -> None:
        self.look = look
        self.T_world_base = T_world_base
        self.home = np.asarray(home_rad, dtype=float)
        self.ik = ArmIK()

    async def plan(self, req: GraspRequest) -> GraspPlan:
        plan = GraspPlan(text_prompt=req.text_prompt, arm=req.arm)
        state = await self.look(req.text_prompt)
        if state is None:
            plan.failure = GraspFailure.no_mask
            plan.reason = f"the teleoperator sees no {req.text_prompt!r} in the scene"
            return plan
        _, width = state.footprint_m
        bottom, top = state.z_range_m
        x, y, _ = state.position_m
        a = state.long_axis_rad + np.pi / 2  # the jaws close across the narrow side
        closing = np.array([np.cos(a), np.sin(a), 0.0])
        down = np.array([0.0, 0.0, -1.0])
        tip = max(bottom + TIP_ABOVE_BOTTOM_M, 0.5 * (bottom + top) - TIP_BELOW_MIDDLE_M)
        T_world_tcp = np.eye(4)
        T_world_tcp[:3, :3] = np.stack([np.cross(closing, down), closing, down], axis=1)
        T_world_tcp[:3, 3] = (x, y, tip + FINGERTIP_M)
        T_base_world = np.linalg.inv(self.T_world_base(req))
        T_base_tcp = T_base_world @ T_world_tcp
        # the jaws are symmetric: of the grasp and the same one turned 180 deg about the
        # approach, the one whose hover pose the wrist reaches
        for T in (T_base_tcp, T_base_tcp @ JAW_FLIP):
            pre = T.copy()
            pre[:3, 3] -= T[:3, 2] * PRE_GRASP_BACKOFF_M
            res = self.ik.solve(pre, ready_seed(self.ik, self.home), restarts=3, max_iter=60)
            if res.ok:
                T_base_tcp = T
                plan.q_pre_grasp_rad = [float(v) for v in res.q]
                break
        plan.T_base_tcp = T_base_tcp.tolist()
        plan.width_m = float(width)
        plan.opening_m = float(min(GRIPPER_MAX_M, width / 2 + OPEN_MARGIN_M))
        plan.support_z_m = float((T_base_world @ np.array([x, y, bottom, 1.0]))[2])
        plan.score = 1.0
        return plan


def human_runner(grasps: GroundTruthGrasps, executor: Executor, home_rad: np.ndarray) -> TaskRunner:
    """The cell's task runner driven by a person: ground-truth grasps, a person's pace."""
    return TaskRunner(grasps, executor, home_rad, pace=HUMAN_PACE)


class MotionExecutor:
    """The task runner's executor over the motion service's ``execute`` (the workspace
    guards check every trajectory there), the arm's state from joint states and replies."""

    def __init__(self, bus: Bus) -> None:
        self.bus = bus
        self._state: dict[Arm, tuple[np.ndarray, float]] = {}

    async def execute(self, traj: JointTrajectory) -> ExecutionResult:
        res = await self.bus.call(ep.MOTION_EXECUTE, traj)
        self._state[traj.arm] = (np.asarray(res.final_rad), res.final_gripper_m)
        return res

    async def arm_state(self, arm: Arm) -> tuple[np.ndarray, float]:
        if arm not in self._state:
            async with self.bus.subscribe(ep.JOINT_STATES, maxsize=1) as sub:
                js = await sub.next(ep.CAMERA_WAIT_S)
            pos = dict(zip(js.names, js.position_rad, strict=True))
            q = np.array([pos[f"{arm.value}_{j}"] for j in ARM_JOINTS])
            self._state[arm] = (q, float(pos[f"{arm.value}_gripper"]))
        return self._state[arm]


async def teleoperate(bus: Bus, tasks: list[PickPlaceTask], settle_s: float) -> CommandOutcome:
    """The stand-in demonstrates the tasks on the cell; the cell's seconds it took."""
    info = await bus.call(ep.SIM_SCENE_INFO, SceneInfoRequest())
    bases = {a.arm: np.asarray(a.T_world_base) for a in info.arms}
    home = np.asarray(info.arms[0].home_rad)

    async def look(name: str) -> ObjectState | None:
        truth = await bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())
        return next((o for o in truth.objects if o.name == name), None)

    runner = human_runner(
        GroundTruthGrasps(look, lambda r: bases[r.arm], home), MotionExecutor(bus), home
    )
    # the person looks for the object itself, whatever a segmenter had to be told to find it
    tasks = [t.model_copy(update={"text_prompt": t.object or t.text_prompt}) for t in tasks]
    started = (await bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())).sim_time_s
    try:
        batch = await runner.run(TaskBatch(tasks=tasks))
        state = await bus.call(ep.SIM_SETTLE, SettleRequest(seconds=settle_s))
    except RpcError as exc:
        return CommandOutcome(None, f"infrastructure: {exc}", 0.0)
    return CommandOutcome(batch, None, max(0.0, state.sim_time_s - started))
