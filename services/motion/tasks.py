"""The task interface: a sequence of pick-and-place quintuples, diligent or lazy.

Each task is the report's ``(text_prompt, arm, x_place_m, y_place_m, depth_offset_m)``.
Workspace guards check every task before any motion; then both arms go home once, and for each
task a grasp is planned (a fresh capture in ``diligent`` mode, the first capture reused in
``lazy`` mode), the phase chain is solved and executed with a reach check after every phase.
A failed task reports the phase that failed and why, and the arm backs off and goes home.
Where no grasp fits, the object is first slid clear of what crowds it; where the head camera
saw too little of it (a wall or a neighbour hides part), the arm's wrist camera looks closer.

Pure logic over two protocols, so the same runner drives the bus services and the in-process
benchmark.
"""

from __future__ import annotations

import time
from typing import Protocol

import numpy as np

from schemas.manipulation import (
    GraspFailure,
    GraspPlan,
    GraspRequest,
    PickPlaceTask,
    ScheduleMode,
    TaskBatch,
    TaskBatchResult,
    TaskResult,
    TaskStatus,
)
from schemas.sensors import CameraName
from schemas.sim import Arm, ExecutionResult, JointTrajectory
from schemas.workspace import GUARDS, WorkspaceGuards
from services.bus import RpcError
from z2s.robot.ik import ArmIK, IKMode
from z2s.robot.model import GRIPPER_MAX_M, inside_limits
from z2s.robot.phases import (
    PRE_GRASP_BACKOFF_M,
    RETRACT_M,
    STRAIGHT,
    IKCache,
    Phase,
    PhaseChainError,
    PhaseName,
    min_jerk,
    path_trajectory,
    phase_duration,
    plan_look,
    plan_phase_chain,
    plan_slide,
)

__all__ = ["Executor", "GraspSource", "GuardViolation", "TaskRunner"]

REACH_TOL_RAD = 0.03  # free arm
REACH_TOL_LOADED_RAD = 0.06  # carrying an object
HELD_MIN_M = 0.0015  # per-finger opening below this after closing: nothing between the jaws
LOADED_PHASES = {"lift", "transport", "lower"}
GENTLE_SQUEEZE_M = 0.003  # a gentle grip closes each finger only this far past the contact
PLACE_CLEARANCE_M = 0.012  # released this far above the surface it is put down on
MAX_SLIDES = 2  # a crowded object is slid clear at most this often before the task fails
# a plan that found no grasp on the object it saw (a view too partial to plan on, or only
# grasps the arm cannot reach): the wrist camera takes a closer look, once
LOOK_CLOSER = (GraspFailure.all_in_collision, GraspFailure.no_candidates, GraspFailure.unreachable)
WRIST_CAMERA: dict[Arm, CameraName] = {Arm.left: "left_wrist", Arm.right: "right_wrist"}


class GuardViolation(Exception):
    """A task outside the workspace guards; nothing moved."""


class GraspSource(Protocol):
    async def plan(self, req: GraspRequest) -> GraspPlan: ...


class Executor(Protocol):
    async def execute(self, traj: JointTrajectory) -> ExecutionResult: ...

    async def arm_state(self, arm: Arm) -> tuple[np.ndarray, float]:
        """Measured (joint positions, finger opening) of ``arm``."""
        ...


class TaskRunner:
    def __init__(
        self,
        grasps: GraspSource,
        executor: Executor,
        home_rad: np.ndarray,
        guards: WorkspaceGuards = GUARDS,
        pace: float = 1.0,
    ) -> None:
        """``pace``: every movement at this fraction of the chain's speed (a person
        teleoperating moves slower than the scripted chain)."""
        self.grasps = grasps
        self.executor = executor
        self.home = np.asarray(home_rad, dtype=float)
        self.guards = guards
        self.pace = pace
        self.ik = {arm: IKCache(ArmIK()) for arm in Arm}

    def check_guards(self, tasks: list[PickPlaceTask]) -> None:
        problems = []
        for i, t in enumerate(tasks):
            for v in self.guards.violations(t.x_place_m, t.y_place_m, t.depth_offset_m):
                problems.append(f"tasks[{i}].{v}")
        if problems:
            raise GuardViolation("rejected before any motion: " + "; ".join(problems))

    async def run(self, batch: TaskBatch) -> TaskBatchResult:
        self.check_guards(batch.tasks)
        start = time.monotonic()
        for arm in Arm:
            await self._move(arm, Phase("home", self.home, GRIPPER_MAX_M), batch.real_time)
        results = []
        for i, task in enumerate(batch.tasks):
            fresh = batch.mode is ScheduleMode.diligent or i == 0
            results.append(await self.run_task(task, fresh, batch.real_time))
        done = sum(r.status is TaskStatus.completed for r in results)
        return TaskBatchResult(
            results=results, completed=done, wall_time_s=time.monotonic() - start
        )

    async def run_task(
        self, task: PickPlaceTask, fresh: bool, real_time: bool = False
    ) -> TaskResult:
        self.check_guards([task])
        plan = await self._plan(task, fresh)
        slides, unslid = 0, ""
        for _ in range(MAX_SLIDES):
            if plan.failure is None or plan.slide_by_m is None:
                break
            try:
                slid = await self._slide(task, plan, real_time)
            except PhaseChainError as exc:
                unslid = f"; cannot slide it clear: {exc}"
                break
            if slid is not None:
                return slid
            plan = await self._plan(task, fresh=True)
            slides += 1
        if slides and plan.failure is not None:
            plan.reason += f" (after sliding it clear {slides}x)"
        plan.reason += unslid if plan.failure is not None else ""
        if plan.failure in LOOK_CLOSER and plan.seen_at_m is not None:
            looked = await self._look(task, plan, real_time)
            if isinstance(looked, TaskResult):
                return looked
            plan = looked
        if plan.failure is not None or plan.T_base_tcp is None:
            return TaskResult(
                task=task,
                status=TaskStatus.failed,
                failed_phase="grasp_planning",
                reason=f"{plan.failure}: {plan.reason}",
                grasp=plan,
            )
        T_grasp = np.asarray(plan.T_base_tcp)
        T_grasp[:2, 3] += task.nudge_xy_m
        closed = 0.0 if task.grip != "gentle" else max(0.0, plan.width_m / 2 - GENTLE_SQUEEZE_M)
        release_z = None
        if plan.support_z_m is not None and plan.place_support_z_m is not None:
            # put it down as high above the place surface as it was held above its support
            above = float(T_grasp[2, 3]) - plan.support_z_m
            release_z = plan.place_support_z_m + above + PLACE_CLEARANCE_M
        try:
            phases = plan_phase_chain(
                self.ik[task.arm],
                T_grasp,
                PRE_GRASP_BACKOFF_M,
                (task.x_place_m, task.y_place_m),
                self.home,
                closed_m=closed,
                close_settle_s=0.9 if task.grip == "firm" else 0.5,
                release_z_m=release_z,
                pre_grasp_seed=(
                    np.asarray(plan.q_pre_grasp_rad) if plan.q_pre_grasp_rad is not None else None
                ),
                open_m=plan.opening_m if plan.opening_m is not None else GRIPPER_MAX_M,
            )
        except PhaseChainError as exc:
            return TaskResult(
                task=task,
                status=TaskStatus.failed,
                failed_phase=exc.phase,
                reason=str(exc),
                grasp=plan,
            )
        sim_t = 0.0
        for phase in phases:
            res = await self._move(task.arm, phase, real_time, task.speed_scale)
            sim_t = res.sim_time_s
            if res.fault is not None:  # the scene was restored to this phase's start
                return await self._faulted(task, phase, res, plan, real_time)
            problem = self._check(phase, res)
            if problem:
                await self._recover(task.arm, real_time)
                return TaskResult(
                    task=task,
                    status=TaskStatus.failed,
                    failed_phase=phase.name,
                    reason=problem,
                    grasp=plan,
                    sim_time_s=sim_t,
                )
        return TaskResult(task=task, status=TaskStatus.completed, grasp=plan, sim_time_s=sim_t)

    async def _plan(
        self, task: PickPlaceTask, fresh: bool, camera: CameraName = "head"
    ) -> GraspPlan:
        return await self.grasps.plan(
            GraspRequest(
                text_prompt=task.text_prompt,
                arm=task.arm,
                depth_offset_m=task.depth_offset_m,
                fresh=fresh,
                place_xy_m=(task.x_place_m, task.y_place_m),
                camera=camera,
            )
        )

    async def _faulted(
        self,
        task: PickPlaceTask,
        phase: Phase,
        res: ExecutionResult,
        plan: GraspPlan,
        real_time: bool,
    ) -> TaskResult:
        """A cell fault in ``phase`` (the sim restored the scene): free the arm, report it."""
        assert res.fault is not None
        await self._recover(task.arm, real_time)
        return TaskResult(
            task=task,
            status=TaskStatus.fault,
            failed_phase=phase.name,
            reason=f"cell fault ({res.fault.kind.value}): {res.fault.detail}",
            grasp=plan,
            sim_time_s=res.sim_time_s,
        )

    def _check(self, phase: Phase, res: ExecutionResult) -> str | None:
        err = float(np.max(np.abs(np.asarray(res.final_rad) - phase.q)))
        tol = REACH_TOL_LOADED_RAD if phase.name in LOADED_PHASES else REACH_TOL_RAD
        if err > tol:
            return f"arm did not reach the {phase.name} target (joint error {err:.3f} rad)"
        if phase.name == "close" and res.final_gripper_m < phase.gripper_m + HELD_MIN_M:
            return "the gripper closed on nothing (grasp missed)"
        if phase.name in LOADED_PHASES and res.final_gripper_m < phase.gripper_m + HELD_MIN_M:
            return f"the object slipped out of the gripper during {phase.name}"
        return None

    async def _move(
        self, arm: Arm, phase: Phase, real_time: bool, speed: float = 1.0
    ) -> ExecutionResult:
        """One phase; ``speed`` (a task's ``speed_scale``) slows the phases near objects and
        walls (``STRAIGHT``), never the free moves between them."""
        q0, g0 = await self.executor.arm_state(arm)
        q0 = inside_limits(q0)
        speed = (speed if phase.name in STRAIGHT else 1.0) * self.pace
        if phase.path is not None and phase.duration_s is None:
            points = path_trajectory(q0, phase.path, speed=speed)
        else:
            duration = phase.duration_s or phase_duration(q0, phase.q)
            points = min_jerk(q0, phase.q, duration / speed)
        grip = np.full(len(points), phase.gripper_m)
        if phase.gripper_m != g0 and np.allclose(q0, phase.q, atol=1e-3):
            grip = g0 + (phase.gripper_m - g0) * np.linspace(1 / len(points), 1, len(points))
        return await self.executor.execute(
            JointTrajectory(
                arm=arm,
                positions_rad=points.tolist(),
                gripper_m=grip.tolist(),
                settle_s=phase.settle_s,
                phase=phase.name,
                real_time=real_time,
            )
        )

    async def _slide(
        self, task: PickPlaceTask, plan: GraspPlan, real_time: bool
    ) -> TaskResult | None:
        """Slide a crowded object clear (the planner's suggestion), back home for a fresh look;
        a result only when the slide itself could not be done."""
        assert plan.slide_from_m is not None
        assert plan.slide_by_m is not None
        phases = plan_slide(self.ik[task.arm], plan.slide_from_m, plan.slide_by_m, self.home)
        for phase in phases:
            res = await self._move(task.arm, phase, real_time, task.speed_scale)
            if res.fault is not None:
                return await self._faulted(task, phase, res, plan, real_time)
        return None

    async def _look(
        self, task: PickPlaceTask, plan: GraspPlan, real_time: bool
    ) -> GraspPlan | TaskResult:
        """The head camera saw too little of the object to plan on (a wall or a neighbour hides
        part of it): hold the arm's wrist camera over what it saw, plan on that view, go home.
        The plan made on the closer look, or ``plan`` when no vantage point is reachable; a
        result only for a cell fault on the way."""
        assert plan.seen_at_m is not None
        try:
            phases = plan_look(self.ik[task.arm], plan.seen_at_m, self.home)
        except PhaseChainError as exc:
            plan.reason += f"; no closer look: {exc}"
            return plan
        for phase in phases:
            res = await self._move(task.arm, phase, real_time)
            if res.fault is not None:
                return await self._faulted(task, phase, res, plan, real_time)
        try:
            near = await self._plan(task, fresh=True, camera=WRIST_CAMERA[task.arm])
        except RpcError as exc:  # a wrist camera that sends no depth, a hung one: no closer look
            near = None
            plan.reason += f"; no closer look: {exc}"
        await self._move(task.arm, Phase(PhaseName.home, self.home, GRIPPER_MAX_M), real_time)
        if near is None:
            return plan
        if near.failure is not None:
            near.reason += f" (on a closer look with the wrist camera; the head's: {plan.reason})"
        return near

    async def _recover(self, arm: Arm, real_time: bool) -> None:
        """Open, back off straight up, go home: the arm is free for the next task."""
        q, _ = await self.executor.arm_state(arm)
        ik = self.ik[arm].ik
        T = ik.fk(q)
        T[2, 3] += RETRACT_M
        up = ik.solve(T, q, mode=IKMode.position_first, restarts=0)
        if up.ok:
            await self._move(arm, Phase("recover", up.q, GRIPPER_MAX_M, duration_s=0.6), real_time)
        await self._move(arm, Phase("home", self.home, GRIPPER_MAX_M), real_time)
