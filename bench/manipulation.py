"""Manipulation benchmark: IK, grasp planning, rendering, sim real-time factor, and one full
pick-and-place over the bus vs the same chain in-process. Success rates per category and
context live in ``bench.reliability``.
"""

from __future__ import annotations

import asyncio
import signal
import subprocess
import sys
import time

import numpy as np

from bench.harness import REPO, child_env, print_table, router
from bench.inprocess import WorldExecutor, WorldGrasps
from schemas import endpoints as ep
from schemas.manipulation import GraspRequest, PickPlaceTask, TaskBatch, TaskStatus
from schemas.sim import Arm, GroundTruthRequest, SceneReset
from services.bus import Bus, BusSettings
from services.motion.api import TaskRunner
from sim.world import HOME_RAD, SimWorld
from z2s.robot.ik import ArmIK
from z2s.robot.model import joint_limits
from z2s.taxonomy import CATEGORIES

CELL = "benchmanip"


def basket_task(world: SimWorld, obj: str) -> PickPlaceTask:
    pos = world.data.body(obj).xpos
    arm = Arm.left if pos[1] > 0 else Arm.right
    c = world.containers["basket"]
    centre = np.array([(c.x[0] + c.x[1]) / 2, (c.y[0] + c.y[1]) / 2, 0.0, 1.0])
    p = np.linalg.inv(world.T_world_base(arm)) @ centre
    return PickPlaceTask(text_prompt=obj, arm=arm, x_place_m=float(p[0]), y_place_m=float(p[1]))


def bench_ik(n: int = 300) -> tuple[float, float]:
    ik = ArmIK()
    lim = joint_limits()
    rng = np.random.default_rng(0)
    cold, warm = [], []
    for _ in range(n):
        q = rng.uniform(lim[:, 0] * 0.9, lim[:, 1] * 0.9)
        T = ik.fk(q)
        t = time.perf_counter()
        ik.solve(T, np.zeros(6))
        cold.append(time.perf_counter() - t)
        seed = q + rng.normal(0, 0.05, 6)  # a neighbouring waypoint, as in the phase chain
        t = time.perf_counter()
        ik.solve(T, seed)
        warm.append(time.perf_counter() - t)
    return float(np.median(cold) * 1e3), float(np.median(warm) * 1e3)


async def bench_grasp_and_render() -> tuple[dict[str, float], float, float]:
    per_obj: dict[str, float] = {}
    world = SimWorld(SceneReset(objects=list(CATEGORIES), seed=3))
    grasps = WorldGrasps(world)
    for obj in CATEGORIES:
        arm = Arm.left if world.data.body(obj).xpos[1] > 0 else Arm.right
        await grasps.plan(GraspRequest(text_prompt=obj, arm=arm))  # warm
        times = []
        for _ in range(3):
            t = time.perf_counter()
            await grasps.plan(GraspRequest(text_prompt=obj, arm=arm, fresh=False))
            times.append(time.perf_counter() - t)
        per_obj[obj] = float(np.median(times) * 1e3)
    rgbd, rgb = [], []
    for _ in range(20):
        t = time.perf_counter()
        world.render("head", depth=True)
        rgbd.append(time.perf_counter() - t)
        t = time.perf_counter()
        world.render("head")
        rgb.append(time.perf_counter() - t)
    return per_obj, float(np.median(rgbd) * 1e3), float(np.median(rgb) * 1e3)


async def inprocess_pick(obj: str, seed: int) -> tuple[bool, float, float]:
    world = SimWorld(SceneReset(objects=[obj], seed=seed))
    runner = TaskRunner(WorldGrasps(world), WorldExecutor(world), np.array(HOME_RAD))
    t0, s0 = time.perf_counter(), world.time_s
    res = await runner.run(TaskBatch(tasks=[basket_task(world, obj)]))
    wall, sim = time.perf_counter() - t0, world.time_s - s0
    ok = (
        res.results[0].status is TaskStatus.completed
        and world.object_state(obj).container == "basket"
    )
    return ok, wall, sim


async def bus_pick(bus: Bus, obj: str, seed: int) -> tuple[bool, float, float]:
    state = await bus.call(ep.SIM_RESET, SceneReset(objects=[obj], seed=seed))
    world = SimWorld(SceneReset(objects=[obj], seed=seed))  # same seed: the same task
    task = basket_task(world, obj)
    world.close()
    t0 = time.perf_counter()
    res = await bus.call(ep.MOTION_RUN_TASKS, TaskBatch(tasks=[task]), timeout_s=300)
    wall = time.perf_counter() - t0
    truth = await bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())
    ok = res.results[0].status is TaskStatus.completed and truth.objects[0].container == "basket"
    return ok, wall, truth.sim_time_s - state.sim_time_s


async def main() -> None:
    cold, warm = bench_ik()
    per_obj, rgbd_ms, rgb_ms = await bench_grasp_and_render()
    print_table(
        "Manipulation: compute costs (this CPU)",
        ["measure", "median"],
        [
            ["IK solve, cold seed (ms)", cold],
            ["IK solve, warm seed (ms)", warm],
            ["head render RGB + depth 640x480 (ms)", rgbd_ms],
            ["head render RGB 640x480 (ms)", rgb_ms],
            *[[f"grasp plan: {o} (ms)", v] for o, v in per_obj.items()],
        ],
    )
    with router() as endpoint:
        env = child_env(Z2S_CELL=CELL, Z2S_ZENOH_CONNECT=endpoint)
        procs = [
            subprocess.Popen([sys.executable, "-m", m], env=env, cwd=REPO)
            for m in ("sim", "services.perception", "services.grasp", "services.motion")
        ]
        try:
            async with Bus(BusSettings(cell=CELL, zenoh_connect=[endpoint]), "bench") as bus:
                watcher = bus.watch_alive()
                if await watcher.wait_for({"sim", "perception", "grasp", "motion"}, 60):
                    raise RuntimeError("services did not start")
                bus_wall, bus_sim, pairs = [], [], []
                ip_wall: list[float] = []
                ip_sim: list[float] = []
                for obj in ("banana", "avocado", "grape"):
                    _ok, wall, sim = await bus_pick(bus, obj, 1)
                    bus_wall.append(wall)
                    bus_sim.append(sim)
                    _, w_ip, s_ip = await inprocess_pick(obj, 1)
                    pairs.append((wall, w_ip))
                    ip_wall.append(w_ip)
                    ip_sim.append(s_ip)
        finally:
            for p in procs:
                p.send_signal(signal.SIGINT)
            for p in procs:
                p.wait(timeout=20)
    bus_w = float(np.median([p[0] for p in pairs]))
    ip_w = float(np.median([p[1] for p in pairs]))
    print_table(
        "Manipulation: one full pick-and-place (banana, avocado, grape; seed 1; median)",
        ["chain", "wall (s)", "sim time (s)", "real-time factor (sim/wall)"],
        [
            [
                "over the bus (4 processes)",
                bus_w,
                float(np.median(bus_sim)),
                float(np.median(np.array(bus_sim) / np.array(bus_wall))),
            ],
            [
                "in-process (same logic)",
                ip_w,
                float(np.median(ip_sim)),
                float(np.median(np.array(ip_sim) / np.array(ip_wall))),
            ],
            ["ratio bus / in-process", bus_w / ip_w, "", ""],
        ],
    )


if __name__ == "__main__":
    asyncio.run(main())
