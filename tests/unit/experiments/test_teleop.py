"""The teleoperation stand-in behaves like a capable person: it sees the scene (ground truth),
picks every kind of object from the table into the basket, and moves at a person's pace."""

from __future__ import annotations

import asyncio

import numpy as np
import pytest

from bench.inprocess import WorldExecutor, WorldGrasps
from bench.reliability import container_centre, place_task, trial, world_nearest_arm
from experiments.teleop import HUMAN_PACE, GroundTruthGrasps, human_runner
from schemas.manipulation import GraspRequest, TaskBatch, TaskStatus
from schemas.sim import ObjectState, SceneReset
from services.motion.tasks import TaskRunner
from sim.world import HOME_RAD, SimWorld
from z2s.taxonomy import CATEGORIES

pytestmark = pytest.mark.unit


@pytest.mark.parametrize("category", CATEGORIES)
def test_the_teleoperator_puts_every_kind_of_object_in_the_basket(category: str) -> None:
    for seed in (0, 1):
        r = trial(category, "table", seed, teleop=True)
        assert r.ok, (seed, r.reason)


def test_the_teleoperator_moves_slower_than_the_scripted_chain() -> None:
    sim_s = {}
    for who in ("robot", "person"):
        world = SimWorld(SceneReset(scene="basket", objects=["avocado"], seed=3))
        xy = world.data.body("avocado").xpos[:2]
        task = place_task(
            world,
            "avocado",
            world_nearest_arm(world, (xy[0], xy[1])),
            container_centre(world, "basket"),
        )

        async def look(name: str, w: SimWorld = world) -> ObjectState | None:
            return w.object_state(name)

        def base(req: GraspRequest, w: SimWorld = world) -> np.ndarray:
            return w.T_world_base(req.arm)

        home = np.array(HOME_RAD)
        runner = (
            human_runner(GroundTruthGrasps(look, base, home), WorldExecutor(world), home)
            if who == "person"
            else TaskRunner(WorldGrasps(world), WorldExecutor(world), home)
        )
        t0 = world.time_s
        res = asyncio.run(runner.run(TaskBatch(tasks=[task]))).results[0]
        assert res.status is TaskStatus.completed, (who, res.reason)
        sim_s[who] = world.time_s - t0
        world.close()
    # every movement at HUMAN_PACE of the chain's speed; settling and closing times are not
    assert sim_s["person"] > 0.8 * sim_s["robot"] / HUMAN_PACE, sim_s
