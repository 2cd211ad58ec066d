"""Where the phase chain lets go of an object in a container: the grasp planner's place surface
on a real render of the basket scene (MuJoCo), with the renderer's own masks as segmentation."""

from __future__ import annotations

import numpy as np
import pytest

from schemas.sensors import CameraIntrinsics
from schemas.sim import Arm, SceneReset
from services.grasp.grasp_planner import SLIDE_M, plan_grasp, slide_direction
from services.perception.pipeline import perception_frame
from services.perception.segmentation import Segment
from sim.world import HOME_RAD, SimWorld
from z2s.robot.ik import ArmIK

pytestmark = pytest.mark.unit

BASKET_CENTRE = (0.30, 0.0)  # world, scene_basket.xml
RIM_Z_M = 0.07  # the basket's walls, world
FLOOR_Z_M = 0.008


@pytest.fixture(scope="module")
def world() -> SimWorld:
    return SimWorld(SceneReset(scene="basket", objects=["banana", "chili"], seed=3))


def _place_surface_z(world: SimWorld, obj: str) -> float:
    f = world.render("head", depth=True, segmentation=True)
    mask = f["segmentation"] == world.seg_id[obj]
    fx, fy, cx, cy = world.camera_intrinsics("head", 640, 480)
    intr = CameraIntrinsics(width_px=640, height_px=480, fx_px=fx, fy_px=fy, cx_px=cx, cy_px=cy)
    T_cam = world.T_world_cam("head")
    frame = perception_frame(
        obj, f["rgb"], f["depth_m"], intr, T_cam, [Segment(obj, 1.0, mask)], 0.5
    )
    arm = Arm.left if world.data.body(obj).xpos[1] > 0 else Arm.right
    T_base = world.T_world_base(arm)
    place = np.linalg.inv(T_base) @ np.array([*BASKET_CENTRE, 0.0, 1.0])
    plan = plan_grasp(
        frame, arm, T_base, ArmIK(), np.array(HOME_RAD), place_xy_m=(place[0], place[1])
    )
    assert plan.failure is None, plan.reason
    assert plan.place_support_z_m is not None
    return plan.place_support_z_m + float(T_base[2, 3])


def test_a_long_object_is_let_go_above_the_rim_a_short_one_on_the_floor(world: SimWorld) -> None:
    # the banana (17.6 cm) held anywhere spans the basket's 18 cm width: it would wedge between
    # the walls if lowered to the floor a little off; the chili (11 cm) fits either way
    assert abs(_place_surface_z(world, "banana") - RIM_Z_M) < 0.01
    assert abs(_place_surface_z(world, "chili") - FLOOR_Z_M) < 0.01


def test_a_slide_goes_where_there_is_room_not_into_the_next_wall() -> None:
    """An object 5 mm from one wall with another wall 7.5 cm across: pushing straight away
    would end 5 mm from the other wall; the slide goes diagonally, into the open."""
    a = np.linspace(0, 2 * np.pi, 60)
    target = np.column_stack([0.02 * np.cos(a), 0.025 + 0.02 * np.sin(a), np.full(60, 0.03)])
    xs = np.linspace(-0.1, 0.1, 200)
    walls = np.concatenate(
        [
            np.column_stack([xs, np.zeros(200), np.full(200, 0.06)]),
            np.column_stack([xs, np.full(200, 0.1), np.full(200, 0.06)]),
        ]
    )
    d = slide_direction(target, walls, np.array([0.0, 1.0]))
    moved = target[:, :2] + d * SLIDE_M
    room = np.min(np.linalg.norm(walls[:, None, :2] - moved[None, :, :], axis=2))
    assert room > 0.015, (d, room)
    assert abs(d[0]) > 0.3  # not straight across
