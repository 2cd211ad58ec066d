"""The simulated cell's competence and honesty: physics faults are caught and undone by the sim,
seeded pick/place/reset cycles never throw an object off the table, a reset empties the
container with the default plan, and the verifier never calls an object that left the table
"still in the basket"."""

from __future__ import annotations

import asyncio
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import pytest

from bench.inprocess import WorldExecutor, WorldGrasps
from bench.reliability import reset_trial, soak_cycle
from schemas.criteria import ResetCriterion, ResetMode
from schemas.journal import JournalEntry
from schemas.manipulation import (
    GraspFailure,
    GraspPlan,
    GraspRequest,
    PickPlaceTask,
    TaskBatch,
    TaskStatus,
)
from schemas.run import RunCreate
from schemas.sensors import CameraIntrinsics
from schemas.sim import Arm, JointTrajectory, ObjectPlacement, SceneReset, SimFaultKind
from services.motion.tasks import TaskRunner
from services.verification.judge import judge
from sim.world import HOME_RAD, SimWorld
from z2s.journal import FREE_CELL_FAULTS, Journal, parse_entry, replay
from z2s.robot.camera import backproject, project
from z2s.robot.ik import ArmIK
from z2s.robot.model import WRIST_SELF_DEPTH_M
from z2s.robot.phases import IKCache, PhaseName, plan_look, plan_phase_chain

pytestmark = pytest.mark.unit


def _add(journal: Journal, kind: str, **data: Any) -> JournalEntry:
    """Journal one entry given in its JSON form."""
    return journal.append(parse_entry({"kind": kind, **data}))


def test_a_thrown_object_is_a_sim_fault_and_the_sim_restores_the_scene() -> None:
    world = SimWorld(SceneReset(scene="basket", objects=["banana", "avocado"], seed=0))
    before = world.data.body("avocado").xpos.copy()
    dof = world._obj_dof["avocado"]
    world.data.qvel[dof : dof + 3] = (0.0, 30.0, 8.0)  # a solver blow-up's kick
    traj = JointTrajectory(arm=Arm.left, positions_rad=[list(HOME_RAD)] * 3, gripper_m=[0.035] * 3)
    res = asyncio.run(WorldExecutor(world).execute(traj))
    assert res.fault is not None
    assert res.fault.kind is SimFaultKind.thrown
    assert res.fault.object == "avocado"
    after = world.data.body("avocado").xpos
    assert np.linalg.norm(after - before) < 0.01  # put back by the sim, not a person
    assert world.fault is None
    assert world.object_state("avocado").on_table


def test_an_object_put_down_where_another_lies_lands_on_it_not_inside_it() -> None:
    # two objects put down on the same spot (a person dropping them into the box): the second
    # lies on the first and settles, where inside one another the sim would report a
    # penetration fault on every later motion
    world = SimWorld(SceneReset(scene="bluebox", objects=["banana", "carambola"], seed=0))
    same = [ObjectPlacement(name=n, x_m=0.30, y_m=0.0, yaw_rad=0.0) for n in world.objects]
    world.place_objects(same)
    assert world._overlap() is None
    traj = JointTrajectory(
        arm=Arm.left, positions_rad=[list(HOME_RAD)] * 30, gripper_m=[0.035] * 30
    )
    res = asyncio.run(WorldExecutor(world).execute(traj))
    assert res.fault is None
    banana, carambola = (world.object_state(n) for n in ("banana", "carambola"))
    assert carambola.z_range_m[0] > banana.z_range_m[1] - 0.005  # on it, not in it


def test_quiet_motion_raises_no_fault() -> None:
    world = SimWorld(SceneReset(scene="sorting", objects=["banana", "pepper"], seed=3))
    traj = JointTrajectory(arm=Arm.right, positions_rad=[list(HOME_RAD)] * 30, gripper_m=[0.0] * 30)
    res = asyncio.run(WorldExecutor(world).execute(traj))
    assert res.fault is None


@pytest.mark.parametrize("index", range(6), ids=lambda i: f"cycle{i}")
def test_pick_place_reset_cycles_never_throw_an_object(index: int) -> None:
    # scenes cycle basket/bluebox/sorting; categories advance every three cycles
    r = soak_cycle(index)
    assert r.faults == 0, r.reason
    assert r.left_table == 0, r.reason


@pytest.mark.parametrize("scene", ["basket", "bluebox", "sorting"])
def test_reset_never_throws_an_object_off_the_table(scene: str) -> None:
    for seed in range(2):
        r = reset_trial(scene, seed, attempts=3)
        assert r.left_table == 0, r.reason
        assert r.faults == 0, r.reason


@pytest.mark.parametrize("scene", ["basket", "bluebox", "sorting"])
def test_reset_takes_every_object_out_of_the_container(scene: str) -> None:
    # two seeded resets per scene, with the loop's retry budget (N = 3) for what stays inside;
    # in the sorting scene an object in one basket whose place point lies on the far side of
    # the table is handed over between the arms
    results = [reset_trial(scene, seed, attempts=3) for seed in range(2)]
    assert all(r.ok for r in results), [r.reason for r in results if not r.ok]


def test_verifier_never_calls_an_object_off_the_table_still_in_the_basket() -> None:
    """The make-run case: both objects thrown off the table after a reset attempt."""
    world = SimWorld(SceneReset(scene="basket", objects=["banana", "avocado"], seed=0))
    for name, pos in (("banana", (-0.03, 6.45, -0.73)), ("avocado", (-3.03, -1.9, -0.72))):
        adr = world._obj_qpos[name]
        world.data.qpos[adr : adr + 3] = pos
    mujoco.mj_forward(world.model, world.data)
    truth = world.ground_truth()
    for mode in ResetMode:
        c = ResetCriterion(
            objects=["banana", "avocado"],
            container="basket",
            mode=mode,
            original_xy_m={"banana": (0.2, 0.2), "avocado": (0.2, -0.2)},
        )
        text = judge(c, truth, seed=1)
        assert text.startswith("NO."), text
        assert "still in" not in text, text
        assert "cannot see the banana" in text, text
        assert "avocado" in text, text


def test_a_cell_fault_is_not_charged_to_the_retry_budget_unless_it_recurs(tmp_path: Path) -> None:
    j = Journal(tmp_path / "r1" / "journal.jsonl")
    _add(j, "run_created", run_id="r1", create=RunCreate(retry_limit=2).model_dump(mode="json"))
    verdict = {"verdict": "UNKNOWN", "prompt": "p", "justification": "infrastructure: fault"}
    for a in range(1, FREE_CELL_FAULTS + 2):
        _add(j, "attempt_started", phase="collect", k=0, attempt=a)
        _add(j, "verdict", phase="collect", k=0, attempt=a, verdict=verdict, cell_fault=True)
    rec = replay(j.entries(), j.path.parent)
    assert rec.attempts_total[("collect", 0)] == FREE_CELL_FAULTS + 1
    assert rec.spent[("collect", 0)] == 1  # only the fault past the free ones is charged


class _CountingGrasps(WorldGrasps):
    def __init__(self, world: SimWorld) -> None:
        super().__init__(world)
        self.failures: list[GraspFailure | None] = []

    async def plan(self, req: GraspRequest) -> GraspPlan:
        plan = await super().plan(req)
        self.failures.append(plan.failure)
        return plan


@pytest.mark.parametrize("wall", ["far", "side"])
def test_a_chili_lying_along_a_basket_wall_is_slid_clear_and_picked(wall: str) -> None:
    """No open jaw fits between the wall and the chili: the arm drags it clear, looks again,
    and picks it out onto the table in one task."""
    world = SimWorld(SceneReset(scene="sorting", objects=["chili"], seed=0))
    c = world.containers["fruit_basket"]
    gap = 0.0095 + 0.003  # the chili's radius plus 3 mm
    x, y, yaw = {
        "far": (c.x[1] - gap, (c.y[0] + c.y[1]) / 2, np.pi / 2),
        "side": ((c.x[0] + c.x[1]) / 2, c.y[0] + gap, 0.0),
    }[wall]
    world.place_objects([ObjectPlacement(name="chili", x_m=x, y_m=y, yaw_rad=yaw)])
    assert world.object_state("chili").container == "fruit_basket"
    grasps = _CountingGrasps(world)
    goal = np.linalg.inv(world.T_world_base(Arm.left)) @ np.array([0.25, 0.34, 0.0, 1.0])
    task = PickPlaceTask(
        text_prompt="chili", object="chili", arm=Arm.left, x_place_m=goal[0], y_place_m=goal[1]
    )
    runner = TaskRunner(grasps, WorldExecutor(world), np.array(HOME_RAD))
    res = asyncio.run(runner.run(TaskBatch(tasks=[task]))).results[0]
    assert res.status is TaskStatus.completed, res.reason
    assert grasps.failures[0] is not None  # crowded at first: no grasp fitted
    assert grasps.failures[-1] is None
    state = world.object_state("chili")
    assert state.on_table, state
    assert state.container is None
    world.close()


def test_the_approach_and_the_lift_move_the_gripper_along_a_straight_line() -> None:
    """Joint-space interpolation between two poses bows sideways by up to a centimetre: the
    width of the jaws' clearance around an object. The chain's straight phases do not."""
    ik = ArmIK()
    T = np.eye(4)
    T[:3, :3] = np.diag([-1.0, 1.0, -1.0])  # straight down
    T[:3, 3] = (0.30, 0.12, -0.12)
    phases = plan_phase_chain(IKCache(ik), T, 0.08, (0.3, -0.1), np.array(HOME_RAD))
    by_name = {p.name: p for p in phases}
    for name, start, end in (
        (PhaseName.approach, T[:3, 3] + (0, 0, 0.08), T[:3, 3]),
        (PhaseName.lift, T[:3, 3], T[:3, 3] + (0, 0, 0.20)),
    ):
        path = by_name[name].path
        assert path is not None, name
        line = end - start
        for q in path:
            p = ik.fk(q)[:3, 3]
            off = (p - start) - np.dot(p - start, line) / np.dot(line, line) * line
            assert float(np.linalg.norm(off)) < 0.003, (name, off)
        assert np.linalg.norm(ik.fk(path[-1])[:3, 3] - end) < 0.003


def test_a_pepper_standing_in_a_basket_corner_is_picked_without_a_jaw_over_the_wall() -> None:
    """The pepper (8 cm tall) hides the wall behind it from the head camera; a jaw sent into
    that unseen space would come down on the wall's top edge and stall the approach."""
    world = SimWorld(SceneReset(scene="sorting", objects=["pepper"], seed=0))
    c = world.containers["vegetable_basket"]
    x, y = c.x[1] - 0.027, c.y[0] + 0.037  # 2 mm off the far wall, 12 mm off the side one
    world.place_objects([ObjectPlacement(name="pepper", x_m=x, y_m=y, yaw_rad=0.0)])
    assert world.object_state("pepper").container == "vegetable_basket"
    goal = np.linalg.inv(world.T_world_base(Arm.right)) @ np.array([0.25, -0.34, 0.0, 1.0])
    task = PickPlaceTask(
        text_prompt="pepper", object="pepper", arm=Arm.right, x_place_m=goal[0], y_place_m=goal[1]
    )
    runner = TaskRunner(WorldGrasps(world), WorldExecutor(world), np.array(HOME_RAD))
    res = asyncio.run(runner.run(TaskBatch(tasks=[task]))).results[0]
    assert res.status is TaskStatus.completed, (res.failed_phase, res.reason)
    state = world.object_state("pepper")
    assert state.on_table, state
    assert state.container is None, state
    world.close()


def _hidden_plate(world: SimWorld, where: str) -> Arm:
    """The plate on the table where the head camera cannot see around it: just behind the
    basket's far corner next to a carambola, behind a standing pepper, or behind the middle
    of the basket's far wall (a strip of it seen)."""
    plate, other = {
        "basket": ((0.476, 0.106), ("carambola", 0.41, 0.16)),
        "pepper": ((0.359, -0.383), ("pepper", 0.308, -0.349)),
        "wall": ((0.455, 0.02), ("carambola", 0.3, 0.3)),
    }[where]
    world.place_objects(
        [
            ObjectPlacement(name="plate", x_m=plate[0], y_m=plate[1], yaw_rad=0.0),
            ObjectPlacement(name=other[0], x_m=other[1], y_m=other[2], yaw_rad=0.3),
        ]
    )
    return Arm.left if plate[1] > 0 else Arm.right


class _CameraGrasps(WorldGrasps):
    def __init__(self, world: SimWorld) -> None:
        super().__init__(world)
        self.plans: list[GraspPlan] = []

    async def plan(self, req: GraspRequest) -> GraspPlan:
        self.plans.append(await super().plan(req))
        return self.plans[-1]


@pytest.mark.parametrize("where", ["basket", "pepper"])
def test_a_plate_the_head_camera_sees_only_in_part_is_picked_after_a_closer_look(
    where: str,
) -> None:
    """No grasp fits what the head camera sees of it: the arm holds its wrist camera over the
    plate, plans on that view and puts the plate in the basket, in one task."""
    other = "pepper" if where == "pepper" else "carambola"
    world = SimWorld(SceneReset(scene="basket", objects=["plate", other], seed=0))
    arm = _hidden_plate(world, where)
    grasps = _CameraGrasps(world)
    goal = np.linalg.inv(world.T_world_base(arm)) @ np.array([0.30, 0.0, 0.0, 1.0])
    task = PickPlaceTask(
        text_prompt="plate", object="plate", arm=arm, x_place_m=goal[0], y_place_m=goal[1]
    )
    runner = TaskRunner(grasps, WorldExecutor(world), np.array(HOME_RAD))
    res = asyncio.run(runner.run(TaskBatch(tasks=[task]))).results[0]
    assert res.status is TaskStatus.completed, res.reason
    first, last = grasps.plans[0], grasps.plans[-1]
    assert first.camera == "head", first
    assert first.failure is not None, first
    assert last.camera == f"{arm.value}_wrist", last
    assert last.failure is None, last
    assert world.object_state("plate").container == "basket"
    assert world.object_state(other).container is None  # the neighbour stayed where it was
    world.close()


def test_the_wrist_camera_over_an_object_sees_all_of_it_and_none_of_its_own_jaws() -> None:
    world = SimWorld(SceneReset(scene="basket", objects=["plate", "carambola"], seed=0))
    arm = _hidden_plate(world, "wall")
    T_base = world.T_world_base(arm)
    at = np.linalg.inv(T_base) @ np.append(world.data.body("plate").xpos, 1.0)
    runner = TaskRunner(WorldGrasps(world), WorldExecutor(world), np.array(HOME_RAD))
    for phase in plan_look(IKCache(ArmIK()), tuple(at[:3]), np.array(HOME_RAD)):
        asyncio.run(runner._move(arm, phase, False))
    plate_id = world.seg_id["plate"]
    seen = {}
    for cam, size in (("head", (world.width, world.height)), (f"{arm.value}_wrist", (320, 240))):
        out = world.render(cam, depth=True, segmentation=True, width=size[0], height=size[1])
        fx, fy, cx, cy = world.camera_intrinsics(cam, *size)
        intr = CameraIntrinsics(
            width_px=size[0], height_px=size[1], fx_px=fx, fy_px=fy, cx_px=cx, cy_px=cy
        )
        mask = out["segmentation"] == plate_id
        cloud = backproject(
            out["rgb"], out["depth_m"], intr, world.T_world_cam(cam), WRIST_SELF_DEPTH_M
        )
        on = mask.reshape(-1)[cloud.pixel]
        # the share of the plate's top (5 mm cells of its 50 mm disc) the view has points on
        rel = cloud.points_m[on, :2] - world.data.body("plate").xpos[:2]
        cells = {tuple(c) for c in np.floor(rel / 0.005).astype(int)}
        disc = [
            (i, j) for i in range(-5, 5) for j in range(-5, 5) if np.hypot(i + 0.5, j + 0.5) < 4
        ]
        seen[cam] = sum(c in cells for c in disc) / len(disc)
        if cam != "head":
            uv = project(world.data.body("plate").xpos[None], intr, world.T_world_cam(cam))[0]
            assert abs(uv[0] - cx) < 0.25 * size[0], uv
            assert abs(uv[1] - cy) < 0.3 * size[1], uv
            cam_xyz = world.T_world_cam(cam)[:3, 3]
            assert np.min(np.linalg.norm(cloud.points_m - cam_xyz, axis=1)) > WRIST_SELF_DEPTH_M
    assert seen["head"] < 0.5, seen  # the basket hides most of it from the head
    assert seen[f"{arm.value}_wrist"] > 0.9, seen
    world.close()
