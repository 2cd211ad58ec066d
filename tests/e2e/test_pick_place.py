"""The manipulation chain as real processes over real Zenoh: sim -> perception -> grasp ->
motion, driven through the task interface and judged by the sim's ground truth."""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator, Iterator

import numpy as np
import pytest

from schemas import endpoints as ep
from schemas.manipulation import PickPlaceTask, TaskBatch, TaskBatchResult, TaskStatus
from schemas.rpc import RpcErrorKind
from schemas.sim import (
    Arm,
    GroundTruthRequest,
    ObjectPlacement,
    PlaceRequest,
    SceneInfoRequest,
    SceneReset,
    SceneState,
)
from services.bus import Bus, BusSettings, RpcRemoteError
from tests.cluster import cluster
from z2s.taxonomy import CATEGORIES

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(600)]

SERVICES = ["sim", "perception", "grasp", "motion"]
# one seeded placement per category known to succeed with the default plan
SEEDS = {
    "banana": 2,
    "grape": 1,
    "pepper": 1,
    "chili": 1,
    "avocado": 1,
    "gourd": 3,
    "carambola": 1,
    "plate": 1,
}


@pytest.fixture(scope="module")
def cell_env(router_endpoint: str) -> Iterator[tuple[str, dict[str, str]]]:
    from tests.conftest import child_env

    name = "pickplace"
    env = child_env(Z2S_CELL=name, Z2S_ZENOH_CONNECT=router_endpoint, Z2S_LOG_LEVEL="WARNING")
    with cluster(env, SERVICES):
        yield name, env


@pytest.fixture
async def bus(cell_env: tuple[str, dict[str, str]], router_endpoint: str) -> AsyncIterator[Bus]:
    settings = BusSettings(cell=cell_env[0], zenoh_connect=[router_endpoint], rpc_timeout_s=30)
    async with Bus(settings, "tester") as b:
        watcher = b.watch_alive()
        missing = await watcher.wait_for(set(SERVICES), 60)
        assert not missing, f"services never came alive: {missing}"
        yield b


async def reset(bus: Bus, objects: list[str], seed: int, **kw: object) -> SceneState:
    return await bus.call(ep.SIM_RESET, SceneReset(objects=objects, seed=seed, **kw))


async def basket_task(bus: Bus, obj: str, depth_offset_m: float = 0.0) -> PickPlaceTask:
    """Place in the basket's centre with the arm on the object's side (the default plan)."""
    info = await bus.call(ep.SIM_SCENE_INFO, SceneInfoRequest())
    truth = await bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())
    pos = next(o for o in truth.objects if o.name == obj).position_m
    arm = Arm.left if pos[1] > 0 else Arm.right
    T = np.asarray(next(a for a in info.arms if a.arm is arm).T_world_base)
    centre = np.linalg.inv(T) @ np.array([0.30, 0.0, 0.0, 1.0])
    return PickPlaceTask(
        text_prompt=obj,
        arm=arm,
        x_place_m=float(centre[0]),
        y_place_m=float(centre[1]),
        depth_offset_m=depth_offset_m,
    )


async def run(bus: Bus, tasks: list[PickPlaceTask]) -> TaskBatchResult:
    return await bus.call(ep.MOTION_RUN_TASKS, TaskBatch(tasks=tasks), timeout_s=300)


async def container_of(bus: Bus, obj: str) -> str | None:
    truth = await bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())
    return next(o for o in truth.objects if o.name == obj).container


@pytest.mark.parametrize("obj", CATEGORIES, ids=list(CATEGORIES))
async def test_each_category_is_picked_into_the_basket(bus: Bus, obj: str) -> None:
    # one retry on a fresh placement: single-attempt success is a benchmark figure, not a
    # property (grape is 4/5 there); two misses in a row is a broken routine
    for seed in (SEEDS[obj], SEEDS[obj] + 100):
        await reset(bus, [obj], seed)
        result = await run(bus, [await basket_task(bus, obj)])
        r = result.results[0]
        if r.status is TaskStatus.completed:
            break
    assert r.status is TaskStatus.completed, f"{r.failed_phase}: {r.reason}"
    assert await container_of(bus, obj) == "basket"


async def test_frames_leave_depth_out_while_an_arm_moves_and_planning_still_gets_it(
    bus: Bus,
) -> None:
    """The recorded motion frames are RGB (the recorder logs RGB; depth would double the
    sim's camera work); every plan, made with the arms still, is made on depth."""
    await reset(bus, ["banana"], SEEDS["banana"])
    heard: list[bool] = []

    async def listen() -> None:
        async with bus.subscribe_frames(ep.camera("head"), maxsize=256) as sub:
            async for frame in sub:
                heard.append("depth_m" in frame.arrays)

    listener = asyncio.create_task(listen())
    await asyncio.sleep(0.5)
    try:
        result = await run(bus, [await basket_task(bus, "banana")])
    finally:
        listener.cancel()
    assert result.results[0].status is TaskStatus.completed, result.results[0].reason
    assert heard.count(False) >= 20, "the arm's motion published no RGB-only frames"
    assert heard.count(True) >= 1, "no frame with the arms still carried depth"


async def test_guards_reject_with_the_field_named_and_no_motion(bus: Bus) -> None:
    await reset(bus, ["banana"], 2)
    before = await bus.subscribe(ep.JOINT_STATES).next(5)
    task = await basket_task(bus, "banana")
    bad = [
        task.model_copy(update={"x_place_m": 0.9}),
        task.model_copy(update={"y_place_m": -0.75}),
        task.model_copy(update={"depth_offset_m": 0.08}),
    ]
    for t, field in zip(bad, ["x_place_m", "y_place_m", "depth_offset_m"], strict=True):
        with pytest.raises(RpcRemoteError) as err:
            await run(bus, [task, t])  # the good first task must not run either
        assert err.value.kind is RpcErrorKind.rejected
        assert f"tasks[1].{field}" in err.value.reply.message
    after = await bus.subscribe(ep.JOINT_STATES).next(5)
    assert np.allclose(before.position_rad, after.position_rad, atol=1e-3)
    assert await container_of(bus, "banana") is None


async def test_missing_object_reports_no_mask(bus: Bus) -> None:
    await reset(bus, ["banana"], 2)
    task = (await basket_task(bus, "banana")).model_copy(update={"text_prompt": "teapot"})
    r = (await run(bus, [task])).results[0]
    assert r.status is TaskStatus.failed
    assert r.failed_phase == "grasp_planning"
    assert r.grasp is not None
    assert r.grasp.failure == "no_mask"


@pytest.mark.parametrize("mode", ["lazy", "diligent"])
async def test_schedule_mode_decides_whether_to_recapture(bus: Bus, mode: str) -> None:
    await reset(bus, ["grape", "avocado"], 1)
    tasks = [await basket_task(bus, "grape"), await basket_task(bus, "avocado")]
    result = await bus.call(ep.MOTION_RUN_TASKS, TaskBatch(tasks=tasks, mode=mode), timeout_s=300)
    seqs = [r.grasp.capture_seq for r in result.results if r.grasp is not None]
    assert len(seqs) == 2
    if mode == "lazy":
        assert seqs[0] == seqs[1]
    else:
        assert seqs[1] > seqs[0]


async def test_depth_bias_makes_low_objects_fail_more_often(bus: Bus) -> None:
    from schemas.sim import FailureKnobs

    successes = {}
    for bias in (0.0, 12.0):
        ok = 0
        for obj in ("chili", "plate"):
            for seed in (1, 2, 3):
                await reset(bus, [obj], seed, knobs=FailureKnobs(head_depth_bias_mm=bias))
                r = (await run(bus, [await basket_task(bus, obj)])).results[0]
                ok += r.status is TaskStatus.completed and await container_of(bus, obj) == "basket"
        successes[bias] = ok
    assert successes[12.0] < successes[0.0], successes


async def test_a_plate_hidden_behind_a_pepper_is_picked_after_a_wrist_camera_look(
    bus: Bus,
) -> None:
    """The head camera sees a strip of the plate past the pepper: no grasp fits it; the right
    arm holds its wrist camera over the plate (that camera's frames, the sim's object ids
    for it, perception and grasp planning over the bus) and puts the plate in the basket."""
    await reset(bus, ["plate", "pepper"], 0)
    await bus.call(
        ep.SIM_PLACE,
        PlaceRequest(
            placements=[
                ObjectPlacement(name="plate", x_m=0.359, y_m=-0.383),
                ObjectPlacement(name="pepper", x_m=0.308, y_m=-0.349, yaw_rad=0.3),
            ]
        ),
    )
    r = (await run(bus, [await basket_task(bus, "plate")])).results[0]
    assert r.status is TaskStatus.completed, f"{r.failed_phase}: {r.reason}"
    assert r.grasp is not None
    assert r.grasp.camera == "right_wrist"
    assert await container_of(bus, "plate") == "basket"
    assert await container_of(bus, "pepper") is None
