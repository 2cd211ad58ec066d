"""Reliability of the simulated cell: single-attempt pick-and-place per category and context,
a soak of pick/place/reset cycles counting physics faults, and reset success per scene.

``python -m bench reliability [--trials N] [--soak N] [--json]``. Every trial is seeded and
in-process (the same logic modules the bus services run: perception, grasp planning, the
motion task runner, the sim world), no failure knob on. A trial succeeds when the task
completes, the object ends where it was sent (inside the container, or on the open table
outside every container) and no object left the table or tripped the sim's fault watch.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import math
import os
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TypeVar

import numpy as np
from scipy.spatial import cKDTree

from bench.harness import print_table
from bench.inprocess import WorldExecutor, WorldGrasps
from schemas.manipulation import PickPlaceTask, TaskBatch, TaskResult, TaskStatus
from schemas.sim import Arm, FailureKnobs, ObjectPlacement, ObjectState, SceneReset
from services.motion.api import TaskRunner
from sim.world import HOME_RAD, PLACE_X_M, PLACE_Y_M, SimWorld
from z2s.embedded_planner import EASY_REACH_M, nearest_arm, reset_legs
from z2s.stats import wilson
from z2s.taxonomy import CATEGORIES

_T = TypeVar("_T")
_R = TypeVar("_R")

__all__ = [
    "CONTEXTS",
    "TrialResult",
    "container_centre",
    "place_task",
    "reset_trial",
    "run_tasks",
    "soak_cycle",
    "trial",
    "wilson",
    "world_nearest_arm",
]

# context -> (scene, container the object starts in; None: the open table)
CONTEXTS: dict[str, tuple[str, str | None]] = {
    "table": ("basket", None),
    "next_to": ("basket", None),
    "basket": ("basket", "basket"),
    "blue_box": ("bluebox", "blue_box"),
    "fruit_basket": ("sorting", "fruit_basket"),
    "vegetable_basket": ("sorting", "vegetable_basket"),
}
SCENE_CONTAINER = {"basket": "basket", "bluebox": "blue_box", "sorting": "fruit_basket"}
LOW_OBJECTS = ("chili", "plate")  # what the head depth bias hits (grasped near the table)
NEIGHBOUR_GAP_M = 0.015  # footprint to footprint, for "next to another object"
RESET_ATTEMPTS = 3  # a reset round and the loop's retries for what is still inside (N = 3)


@dataclass(frozen=True, slots=True)
class TrialResult:
    category: str
    context: str
    seed: int
    ok: bool
    reason: str
    wall_s: float
    fault: bool


def _bases(world: SimWorld) -> dict[Arm, np.ndarray]:
    return {a: world.T_world_base(a) for a in Arm}


def world_nearest_arm(world: SimWorld, xy: tuple[float, float]) -> Arm:
    return nearest_arm(_bases(world), xy)


def _in_base(world: SimWorld, arm: Arm, xy: tuple[float, float]) -> tuple[float, float]:
    p = np.linalg.inv(world.T_world_base(arm)) @ np.array([xy[0], xy[1], 0.0, 1.0])
    return float(p[0]), float(p[1])


def _inside_spot(
    world: SimWorld, container: str, name: str, rng: np.random.Generator
) -> tuple[float, float, float]:
    """A seeded pose (x, y, yaw) at which the object lies flat inside the container's walls,
    as the robot or a person would have put it there."""
    c = world.containers[container]
    pts = world._obj_points[name][:, :2]
    for _ in range(2000):
        x = float(rng.uniform(*c.x))
        y = float(rng.uniform(*c.y))
        yaw = float(rng.uniform(-np.pi, np.pi))
        rot = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
        p = pts @ rot.T * 1.05 + (x, y)
        if (
            p[:, 0].min() > c.x[0] + 0.004
            and p[:, 0].max() < c.x[1] - 0.004
            and p[:, 1].min() > c.y[0] + 0.004
            and p[:, 1].max() < c.y[1] - 0.004
        ):
            return x, y, yaw
    raise RuntimeError(f"{name} does not fit flat inside {container}")


# the gap a person leaves between two objects laid inside one container
FOOTPRINT_GAP_M = 0.015


def _footprint(world: SimWorld, name: str, x: float, y: float, yaw: float) -> np.ndarray:
    """The object's outline points (xy, world) lying at (x, y) turned by ``yaw``."""
    rot = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
    return np.asarray(world._obj_points[name][:, :2] @ rot.T + (x, y))


def _gap(a: np.ndarray, b: np.ndarray) -> float:
    """Closest distance between two footprints' points (they fill the body, 20 % in from its
    surface: two that overlap have points close together)."""
    return float(cKDTree(a).query(b)[0].min())


def _inside_layout(
    world: SimWorld, names: list[str], rng: np.random.Generator
) -> tuple[list[ObjectPlacement], list[tuple[float, float]]]:
    """Seeded spots inside the containers (round robin), each object flat and clear of the
    others by ``FOOTPRINT_GAP_M``: the whole layout drawn again until every one fits."""
    for _ in range(200):
        placements: list[ObjectPlacement] = []
        feet: list[np.ndarray] = []
        for i, n in enumerate(names):
            cont = list(world.containers)[i % len(world.containers)]
            for _ in range(20):
                x, y, yaw = _inside_spot(world, cont, n, rng)
                foot = _footprint(world, n, x, y, yaw)
                if all(_gap(foot, f) > FOOTPRINT_GAP_M for f in feet):
                    break
            else:
                break
            feet.append(foot)
            placements.append(ObjectPlacement(name=n, x_m=x, y_m=y, yaw_rad=yaw))
        else:
            return placements, [(p.x_m, p.y_m) for p in placements]
    raise RuntimeError(f"{names} do not fit side by side inside {list(world.containers)}")


def _table_spot(
    world: SimWorld,
    name: str,
    rng: np.random.Generator,
    avoid: list[tuple[float, float]],
    arm: Arm | None = None,
) -> tuple[float, float]:
    """A free seeded spot on the open table; with ``arm``, one that arm reaches easily."""
    r = world.footprint_radius(name)
    base = world.T_world_base(arm)[:2, 3] if arm is not None else None
    for _ in range(500):
        x, y = float(rng.uniform(*PLACE_X_M)), float(rng.uniform(*PLACE_Y_M))
        if base is not None and math.hypot(x - base[0], y - base[1]) > EASY_REACH_M:
            continue
        if world._clear_of_containers(x, y, r + 0.03) and all(
            math.hypot(x - ax, y - ay) > r + 0.08 for ax, ay in avoid
        ):
            return x, y
    raise RuntimeError(f"no free table spot for {name}")


def container_centre(world: SimWorld, container: str) -> tuple[float, float]:
    c = world.containers[container]
    return (c.x[0] + c.x[1]) / 2, (c.y[0] + c.y[1]) / 2


def _scene_problem(world: SimWorld, names: list[str]) -> str | None:
    """An object off the table: on the floor or thrown (a person would have to fetch it)."""
    for n in names:
        st = world.object_state(n)
        if not st.on_table and st.container is None:
            return f"{n} left the table (at {tuple(round(v, 2) for v in st.position_m)})"
    return None


async def run_tasks(
    world: SimWorld, tasks: list[PickPlaceTask], teleop: bool = False
) -> list[TaskResult]:
    """The tasks on the world: the cell's own perception and grasping, or (``teleop``) the
    teleoperation stand-in's hands (ground-truth grasps at a person's pace)."""
    if teleop:
        from experiments.teleop import GroundTruthGrasps, human_runner

        async def look(name: str) -> ObjectState | None:
            return world.object_state(name) if name in world.objects else None

        grasps = GroundTruthGrasps(look, lambda r: world.T_world_base(r.arm), np.array(HOME_RAD))
        runner = human_runner(grasps, WorldExecutor(world), np.array(HOME_RAD))
    else:
        runner = TaskRunner(WorldGrasps(world), WorldExecutor(world), np.array(HOME_RAD))
    return (await runner.run(TaskBatch(tasks=tasks))).results


def _why(results: list[TaskResult]) -> str:
    bad = [r for r in results if r.status is not TaskStatus.completed]
    return "; ".join(f"{r.task.text_prompt}: {r.failed_phase}: {r.reason}" for r in bad)


def place_task(world: SimWorld, name: str, arm: Arm, goal: tuple[float, float]) -> PickPlaceTask:
    px, py = _in_base(world, arm, goal)
    return PickPlaceTask(text_prompt=name, object=name, arm=arm, x_place_m=px, y_place_m=py)


def trial(
    category: str,
    context: str,
    seed: int,
    teleop: bool = False,
    depth_bias_mm: float = 0.0,
    depth_offset_m: float = 0.0,
) -> TrialResult:
    """One seeded single-attempt pick-and-place of ``category`` in ``context`` (``teleop``:
    by the teleoperation stand-in instead of the cell's own grasping; ``depth_bias_mm``: the
    head depth knob on; ``depth_offset_m``: the task's grasp that much deeper)."""
    scene, start_in = CONTEXTS[context]
    rng = np.random.default_rng([seed, CATEGORIES.index(category), list(CONTEXTS).index(context)])
    knobs = FailureKnobs(head_depth_bias_mm=depth_bias_mm)
    world = SimWorld(SceneReset(scene=scene, objects=[category], seed=seed, knobs=knobs))
    names = [category]
    try:
        if start_in is not None:
            x, y, yaw = _inside_spot(world, start_in, category, rng)
            world.place_objects([ObjectPlacement(name=category, x_m=x, y_m=y, yaw_rad=yaw)])
            arm = world_nearest_arm(world, (x, y))  # the arm nearest to where it is picked
            goal = _table_spot(world, category, rng, [], arm)
            want: str | None = None
        else:
            if context == "next_to":
                other = CATEGORIES[(CATEGORIES.index(category) + 1 + seed % 7) % len(CATEGORIES)]
                world.reset(
                    SceneReset(scene=scene, objects=[category, other], seed=seed, knobs=knobs)
                )
                names = [category, other]
                p = world.data.body(category).xpos
                gap = world.footprint_radius(category) + world.footprint_radius(other)
                gap += NEIGHBOUR_GAP_M
                for _ in range(100):
                    a = float(rng.uniform(0, 2 * np.pi))
                    q = (float(p[0] + gap * np.cos(a)), float(p[1] + gap * np.sin(a)))
                    r = world.footprint_radius(other)
                    if (
                        PLACE_X_M[0] < q[0] < PLACE_X_M[1]
                        and PLACE_Y_M[0] < q[1] < PLACE_Y_M[1]
                        and world._clear_of_containers(q[0], q[1], r + 0.02)
                    ):
                        break
                world.place_objects(
                    [
                        ObjectPlacement(
                            name=category,
                            x_m=float(p[0]),
                            y_m=float(p[1]),
                            yaw_rad=world.object_state(category).yaw_rad,
                        ),
                        ObjectPlacement(
                            name=other,
                            x_m=q[0],
                            y_m=q[1],
                            yaw_rad=float(rng.uniform(-np.pi, np.pi)),
                        ),
                    ]
                )
            xy0 = world.data.body(category).xpos
            arm = world_nearest_arm(world, (float(xy0[0]), float(xy0[1])))
            goal = container_centre(world, SCENE_CONTAINER[scene])
            want = SCENE_CONTAINER[scene]
        t0 = time.perf_counter()
        task = place_task(world, category, arm, goal).model_copy(
            update={"depth_offset_m": depth_offset_m}
        )
        results = asyncio.run(run_tasks(world, [task], teleop))
        wall = time.perf_counter() - t0
        fault = any(r.status is TaskStatus.fault for r in results)
        reason = _scene_problem(world, names) or _why(results)
        state = world.object_state(category)
        if not reason:
            if want is not None and state.container != want:
                reason = f"ended in {state.container or 'no container'}, not {want}"
            if want is None and (state.container is not None or not state.on_table):
                reason = f"ended in {state.container}, not on the open table"
        return TrialResult(category, context, seed, not reason, reason, wall, fault)
    finally:
        world.close()


# the scenarios' object sets, for resets and the soak
SCENE_OBJECTS = {
    "basket": ("banana", "chili", "avocado", "plate"),
    "bluebox": ("banana", "grape", "carambola", "avocado"),
    "sorting": ("banana", "grape", "pepper", "chili", "gourd"),
}


@dataclass(frozen=True, slots=True)
class CycleResult:
    scene: str
    seed: int
    ok: bool
    reason: str
    faults: int
    left_table: int
    wall_s: float
    rounds: int = 1  # reset rounds run (1: done first time)


def reset_trial(scene: str, seed: int, n_objects: int = 2, attempts: int = 1) -> CycleResult:
    """Objects inside the scene's container(s) as a collection leaves them; the reset routine
    takes each out and lays it out on the table (fresh seeded spots), up to ``attempts``
    rounds for what is still inside (the loop's retry budget); success when every one is on
    the open table and none left it."""
    rng = np.random.default_rng([seed, 7, list(SCENE_OBJECTS).index(scene)])
    pool = SCENE_OBJECTS[scene]
    names = [str(n) for n in rng.choice(pool, size=n_objects, replace=False)]
    world = SimWorld(SceneReset(scene=scene, objects=names, seed=seed))
    try:
        placements, spots = _inside_layout(world, names, rng)
        world.place_objects(placements)
        goals: list[tuple[float, float]] = []
        for n in names:
            goals.append(_table_spot(world, n, rng, goals))
        centres = {c: container_centre(world, c) for c in world.containers}
        tasks = []
        for n, (sx, sy), goal in zip(names, spots, goals, strict=True):
            # the embedded planner's legs: one arm, or a hand-over between the two
            for arm, to in reset_legs(_bases(world), (sx, sy), goal, centres, goals):
                tasks.append(place_task(world, n, arm, to or goal))
        t0 = time.perf_counter()
        results = asyncio.run(run_tasks(world, tasks))
        rounds = 1
        for _ in range(attempts - 1):
            again = [t for t in tasks if world.object_state(t.text_prompt).container is not None]
            if not again:
                break
            rounds += 1
            results += asyncio.run(run_tasks(world, again))
        wall = time.perf_counter() - t0
        gone = [n for n in names if _scene_problem(world, [n])]
        still = [n for n in names if world.object_state(n).container is not None]
        reason = _why(results)
        if gone or still:
            reason = f"left the table: {gone}; still inside: {still}; {reason}"
        faults = sum(r.status is TaskStatus.fault for r in results)
        ok = not (gone or still)
        return CycleResult(scene, seed, ok, reason, faults, len(gone), wall, rounds)
    finally:
        world.close()


def soak_cycle(index: int) -> CycleResult:
    """Cycle ``index``: a seeded object of a scene picked from the table into a container,
    then picked out and put back on the table; counts the physics faults the sim reported."""
    scene = list(SCENE_OBJECTS)[index % len(SCENE_OBJECTS)]
    name = CATEGORIES[(index // len(SCENE_OBJECTS)) % len(CATEGORIES)]
    world = SimWorld(SceneReset(scene=scene, objects=[name], seed=index))
    rng = np.random.default_rng([index, 11])
    try:
        xy = world.data.body(name).xpos
        start = (float(xy[0]), float(xy[1]))
        cont = list(world.containers)[index % len(world.containers)]
        t0 = time.perf_counter()
        results = asyncio.run(
            run_tasks(
                world,
                [
                    place_task(
                        world, name, world_nearest_arm(world, start), container_centre(world, cont)
                    )
                ],
            )
        )
        goal = _table_spot(world, name, rng, [])
        results += asyncio.run(
            run_tasks(world, [place_task(world, name, world_nearest_arm(world, goal), goal)])
        )
        wall = time.perf_counter() - t0
        gone = _scene_problem(world, [name])
        faults = sum(r.status is TaskStatus.fault for r in results)
        ok = not gone and not _why(results)
        return CycleResult(scene, index, ok, gone or _why(results), faults, int(bool(gone)), wall)
    finally:
        world.close()


def _trial_args(a: tuple[str, str, int]) -> TrialResult:
    return trial(*a)


def _teleop_args(a: tuple[str, str, int]) -> TrialResult:
    return trial(*a, teleop=True)


def _depth_args(a: tuple[str, int, float, float]) -> TrialResult:
    category, seed, bias, offset = a
    return trial(category, "table", seed, depth_bias_mm=bias, depth_offset_m=offset)


def _reset_args(a: tuple[str, int]) -> CycleResult:
    return reset_trial(*a, attempts=RESET_ATTEMPTS)


def _mapped(
    pool: ProcessPoolExecutor, fn: Callable[[_T], _R], jobs: Sequence[_T], label: str
) -> list[_R]:
    """``pool.map`` in order, with a progress line on stderr every tenth of the jobs."""
    out: list[_R] = []
    step = max(1, len(jobs) // 10)
    t0 = time.monotonic()
    results: Iterable[_R] = pool.map(fn, jobs, chunksize=4)
    for r in results:
        out.append(r)
        if len(out) % step == 0 or len(out) == len(jobs):
            print(
                f"{label}: {len(out)}/{len(jobs)} in {time.monotonic() - t0:.0f} s", file=sys.stderr
            )
    return out


def _keep(path: Path | None, part: str, results: Sequence[object]) -> None:
    """A finished part's results, one JSON line each, so a long run's parts outlive it."""
    if path is None:
        return
    with path.open("a", encoding="utf-8") as f:
        for r in results:
            f.write(json.dumps({"part": part, **asdict(r)}) + "\n")  # type: ignore[call-overload]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench reliability", description=__doc__)
    ap.add_argument("--trials", type=int, default=50, help="trials per category x context cell")
    ap.add_argument("--soak", type=int, default=504, help="pick/place/reset cycles in the soak")
    ap.add_argument("--resets", type=int, default=50, help="reset trials per scene")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument(
        "--teleop",
        type=int,
        default=0,
        help="also this many seeded layouts per category for the teleoperation stand-in "
        "(collection from the open table and next to another object into the basket)",
    )
    ap.add_argument(
        "--depth-bias",
        default="",
        help="comma-separated head depth biases (mm): the knob's effect on the low objects "
        "(chili, plate) picked from the open table into the basket, --depth-trials seeded "
        "layouts each, without and with each --depth-offsets grasp correction",
    )
    ap.add_argument("--depth-trials", type=int, default=20)
    ap.add_argument("--depth-offsets", default="0.01", help="comma-separated offsets (m)")
    ap.add_argument("--json", action="store_true", help="print one JSON object last")
    ap.add_argument(
        "--results",
        type=Path,
        default=None,
        help="also append every trial's result to this JSONL file as each part finishes",
    )
    args = ap.parse_args(argv)
    jobs = [(c, ctx, s) for ctx in CONTEXTS for c in CATEGORIES for s in range(args.trials)]
    with ProcessPoolExecutor(args.workers) as pool:
        table = _mapped(pool, _trial_args, jobs, "pick-and-place")
        _keep(args.results, "pick-and-place", table)
        reset_jobs = [(sc, s) for sc in SCENE_OBJECTS for s in range(args.resets)]
        resets = _mapped(pool, _reset_args, reset_jobs, "resets")
        _keep(args.results, "resets", resets)
        soak = _mapped(pool, soak_cycle, range(args.soak), "soak")
        _keep(args.results, "soak", soak)
        teleop_jobs = [
            (c, ctx, s)
            for ctx in ("table", "next_to")
            for c in CATEGORIES
            for s in range(args.teleop)
        ]
        teleop = _mapped(pool, _teleop_args, teleop_jobs, "teleop")
        biases = [float(b) for b in args.depth_bias.split(",") if b.strip()]
        offsets = [0.0, *(float(o) for o in args.depth_offsets.split(",") if o.strip())]
        depth_jobs = [
            (c, s, b, o)
            for c in LOW_OBJECTS
            for b in biases
            for o in offsets
            for s in range(args.depth_trials)
        ]
        depth = list(
            zip(depth_jobs, _mapped(pool, _depth_args, depth_jobs, "depth knob"), strict=True)
        )
        _keep(args.results, "depth knob", [r for _, r in depth])
    rows = []
    rates = []
    for c in CATEGORIES:
        row: list[object] = [c]
        for ctx in CONTEXTS:
            cell = [r for r in table if r.category == c and r.context == ctx]
            k = sum(r.ok for r in cell)
            lo, hi = wilson(k, len(cell))
            if cell:  # --trials 0: the table part is skipped
                rates.append(k / len(cell))
            row.append(f"{k}/{len(cell)} [{lo:.2f}, {hi:.2f}]")
        rows.append(row)
    print_table(
        f"Single-attempt pick-and-place, no failure knob ({args.trials} seeded layouts per cell;"
        " successes/trials [Wilson 95 %])",
        ["category", *CONTEXTS],
        rows,
    )
    reset_rows = []
    for sc in SCENE_OBJECTS:
        reset_cell = [r for r in resets if r.scene == sc]
        k = sum(r.ok for r in reset_cell)
        first = sum(r.ok and r.rounds == 1 for r in reset_cell)
        lo, hi = wilson(k, len(reset_cell))
        reset_rows.append(
            [
                sc,
                f"{first}/{len(reset_cell)}",
                f"{k}/{len(reset_cell)}",
                f"[{lo:.2f}, {hi:.2f}]",
                sum(r.left_table for r in reset_cell),
            ]
        )
    print_table(
        "Reset in software (2 objects out of the container(s) onto the table; the loop's"
        f" retries, up to {RESET_ATTEMPTS} rounds, for what is still inside)",
        [
            "scene",
            "done in round 1",
            f"done within {RESET_ATTEMPTS}",
            "Wilson 95 %",
            "objects off the table",
        ],
        reset_rows,
    )
    walls = np.array([r.wall_s for r in table] or [math.nan])
    soak_faults = sum(r.faults for r in soak)  # the JSON key counts the soak only
    print_table(
        "Soak and timing",
        ["measure", "value"],
        [
            ["soak cycles (pick into a container, pick out onto the table)", len(soak)],
            ["physics faults in the soak (target 0)", sum(r.faults for r in soak)],
            ["physics faults in the table trials", sum(r.fault for r in table)],
            ["objects off the table in the soak", sum(r.left_table for r in soak)],
            ["soak cycles fully successful", sum(r.ok for r in soak)],
            ["pick-and-place wall time, median (s)", float(np.median(walls))],
            ["pick-and-place wall time, p95 (s)", float(np.percentile(walls, 95))],
        ],
    )
    failures: dict[str, int] = {}
    for r in table:
        if not r.ok:
            parts = r.reason.split(": ")
            why = (
                "left the table" if "left the table" in r.reason else parts[min(1, len(parts) - 1)]
            )
            failures[why] = failures.get(why, 0) + 1
    print_table(
        "Failures by phase (table trials)",
        ["phase", "count"],
        [[k, v] for k, v in sorted(failures.items(), key=lambda kv: -kv[1])],
    )
    if teleop:
        print_table(
            f"Teleoperation stand-in: single-attempt collection into the basket ({args.teleop}"
            " seeded layouts per cell; the same layouts as above)",
            ["category", "table", "next_to"],
            [
                [
                    c,
                    *(
                        f"{sum(r.ok for r in cell)}/{len(cell)}"
                        for ctx in ("table", "next_to")
                        if (cell := [r for r in teleop if r.category == c and r.context == ctx])
                    ),
                ]
                for c in CATEGORIES
            ],
        )
        k = sum(r.ok for r in teleop)
        lo, hi = wilson(k, len(teleop))
        tw = np.array([r.wall_s for r in teleop])
        print(f"teleop: {k}/{len(teleop)} [{lo:.2f}, {hi:.2f}], wall median {np.median(tw):.2f} s")
        for r in teleop:
            if not r.ok:
                print(f"  teleop failed: {r.category} {r.context} seed {r.seed}: {r.reason}")
    if depth:
        cols = [f"+{1000 * o:.0f} mm deeper" if o else "no correction" for o in offsets]
        print_table(
            f"The head depth knob: single-attempt pick from the open table into the basket "
            f"({args.depth_trials} seeded layouts per cell; successes/trials [Wilson 95 %])",
            ["object", "bias (mm)", *cols],
            [
                [
                    c,
                    f"{b:g}",
                    *(
                        f"{k}/{len(cell)} [{lo:.2f}, {hi:.2f}]"
                        for o in offsets
                        if (
                            cell := [r for (jc, _, jb, jo), r in depth if (jc, jb, jo) == (c, b, o)]
                        )
                        for k in [sum(r.ok for r in cell)]
                        for lo, hi in [wilson(k, len(cell))]
                    ),
                ]
                for c in LOW_OBJECTS
                for b in biases
            ],
        )
    if args.json:
        print(
            json.dumps(
                {
                    "teleop_rate": sum(r.ok for r in teleop) / len(teleop) if teleop else None,
                    "trials_per_cell": args.trials,
                    "overall_rate": sum(r.ok for r in table) / len(table) if table else None,
                    "min_cell_rate": min(rates) if rates else None,
                    "reset_rate": sum(r.ok for r in resets) / max(1, len(resets)),
                    "soak_cycles": len(soak),
                    "soak_faults": soak_faults,
                    "pick_place_wall_s_median": float(np.median(walls)) if table else None,
                }
            )
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
