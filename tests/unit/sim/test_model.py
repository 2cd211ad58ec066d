"""The menagerie way: every scene under sim/ compiles and steps with deterministic noise without
a MuJoCo warning; MuJoCo and Pinocchio agree on the shared arm; IK meets its tolerances."""

from __future__ import annotations

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from schemas.sim import FailureKnobs, Obstacle, SceneReset
from sim.model import scene_model, scenes
from sim.world import SimWorld
from z2s.robot.ik import ArmIK, IKMode
from z2s.robot.model import ARM_XML, joint_limits
from z2s.taxonomy import CATEGORIES

pytestmark = pytest.mark.unit


@pytest.mark.parametrize("scene", scenes())
def test_scene_compiles_and_steps_without_warnings(scene: str) -> None:
    model = scene_model(scene)
    data = mujoco.MjData(model)
    rng = np.random.default_rng(0)
    for _ in range(200):
        data.ctrl[:] = model.actuator_ctrlrange[:, 0] + rng.random(model.nu) * (
            model.actuator_ctrlrange[:, 1] - model.actuator_ctrlrange[:, 0]
        )
        data.qfrc_applied[:] = rng.normal(0, 0.05, model.nv)
        mujoco.mj_step(model, data, 5)
    warnings = {mujoco.mjtWarning(i).name: w.number for i, w in enumerate(data.warning) if w.number}
    assert not warnings
    assert np.isfinite(data.qpos).all()


@pytest.mark.parametrize("scene", scenes())
def test_every_category_rests_on_the_table_when_placed(scene: str) -> None:
    world = SimWorld(SceneReset(scene=scene, objects=list(CATEGORIES), seed=4))
    world.step_for(1.0)
    truth = world.ground_truth()
    assert all(o.on_table for o in truth.objects), [o for o in truth.objects if not o.on_table]
    assert {c.container for c in truth.containers} == set(world.containers)


def test_obstacle_knob_adds_a_box_to_the_scene() -> None:
    knobs = FailureKnobs(
        obstacles=[Obstacle(name="wall", center_m=(0.3, 0.2, 0.1), half_size_m=(0.1, 0.01, 0.1))]
    )
    world = SimWorld(SceneReset(objects=["banana"], seed=1, knobs=knobs))
    assert world.model.geom("obstacle_wall").size[1] == pytest.approx(0.01)


def test_pinocchio_and_mujoco_agree_on_forward_kinematics() -> None:
    mj = mujoco.MjModel.from_xml_path(str(ARM_XML))
    data = mujoco.MjData(mj)
    pm = pin.buildModelFromMJCF(str(ARM_XML))
    pd = pm.createData()
    tcp = pm.getFrameId("tcp")
    lim = joint_limits()
    rng = np.random.default_rng(1)
    for _ in range(50):
        q = np.zeros(mj.nq)
        q[:6] = rng.uniform(lim[:, 0], lim[:, 1])
        data.qpos[:] = q
        mujoco.mj_forward(mj, data)
        pin.framesForwardKinematics(pm, pd, q)
        assert np.linalg.norm(pd.oMf[tcp].translation - data.site("tcp").xpos) < 1e-3
        assert np.abs(pd.oMf[tcp].rotation - data.site("tcp").xmat.reshape(3, 3)).max() < 1e-6


def test_ik_reaches_random_reachable_poses_within_tolerance() -> None:
    ik = ArmIK()
    rng = np.random.default_rng(2)
    lim = joint_limits()
    solved = 0
    for _ in range(60):
        q_true = rng.uniform(lim[:, 0] * 0.9, lim[:, 1] * 0.9)
        T = ik.fk(q_true)
        res = ik.solve(T, np.zeros(6))
        if res.ok:
            solved += 1
            T_got = ik.fk(res.q)
            assert np.linalg.norm(T_got[:3, 3] - T[:3, 3]) < 1e-3
            cos = (np.trace(T_got[:3, :3].T @ T[:3, :3]) - 1) / 2
            assert np.degrees(np.arccos(np.clip(cos, -1, 1))) < 1.0
            assert np.all(res.q >= lim[:, 0] - 1e-9)
            assert np.all(res.q <= lim[:, 1] + 1e-9)
    assert solved >= 57  # >= 95 % of reachable poses from a cold seed


@pytest.mark.parametrize(
    "position",
    [(1.0, 0.0, 0.2), (0.0, 0.0, -0.5), (0.3, 0.0, 0.9)],
    ids=["too-far", "through-the-table", "above-reach"],
)
def test_ik_reports_unreachable_poses(position: tuple[float, float, float]) -> None:
    ik = ArmIK()
    T = np.eye(4)
    T[:3, 3] = position
    res = ik.solve(T, np.zeros(6), mode=IKMode.pose)
    assert not res.ok
    assert res.pos_err_m > 1e-3
