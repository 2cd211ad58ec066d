"""Experiment 2: does correction work?

- Table 2: verifier accuracy against the human labels, before and after the operator's
  correction, on four settings (basket containment, the blue box's ambiguous containment,
  two-basket sorting, the reset). Each case is a scene arranged by hand (``sim/place``), judged
  by the live verification service under the plan's criterion and under the criterion the
  correction service makes of the scenario's sentence.
- Figure 5: single-attempt pick-and-place success per object category under the agent's plan,
  with the segmentation re-prompt, and with the depth offset too (each attempt a fresh scene).
- The arm-selection comparison: an obstacle in front of the nearest arm, nearest vs the other.
- Table 3: success as interventions accumulate (the Figure 5 stages, then the arm choice).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from experiments.common import (
    case_seed,
    corrected_round,
    ground_truth,
    plan_for_scene,
    reset_scene,
    run_tasks,
    verify,
)
from schemas import endpoints as ep
from schemas.manipulation import PickPlaceTask, TaskBatch
from schemas.run import PhaseKind, Plan
from schemas.scenario import Scenario
from schemas.sim import (
    Arm,
    FailureKnobs,
    ObjectPlacement,
    Obstacle,
    PlaceRequest,
    SceneReset,
)
from schemas.verification import VerdictValue
from services.bus import Bus

__all__ = ["arm_selection", "object_success", "verifier_accuracy"]


async def _place(bus: Bus, placements: list[ObjectPlacement]) -> None:
    await bus.call(ep.SIM_PLACE, PlaceRequest(placements=placements))


async def verifier_accuracy(
    bus: Bus, scenario: Scenario, phase: PhaseKind, mode_name: str, cases: int
) -> dict[str, Any]:
    """Agreement of the verifier with the human label over ``cases`` arranged scenes."""
    mode = next(m for m in scenario.failure_modes if m.name == mode_name)
    rows = []
    for i in range(cases):
        await reset_scene(bus, scenario.reset(500 + i))
        plan = await plan_for_scene(bus, scenario.instruction)
        rnd, parsed = await corrected_round(bus, plan, phase, mode.sentences, [])
        rng = np.random.default_rng(case_seed(scenario.name, phase.value, i))
        kind = i % 3
        placements = []
        objs = list(plan.objects)
        odd = objs[i % len(objs)]  # the object that is out of place in cases of kind 1 and 2
        if phase is PhaseKind.collect:
            for o in objs:
                cont = plan.collection_criterion.container_of(o)
                cx, cy = plan.container_xy_m[cont]
                jitter = rng.normal(0, 0.01, 2)
                if kind == 1 and o == odd:  # on the rim
                    ang = rng.uniform(0, 2 * math.pi)
                    dx, dy = 0.075 * math.cos(ang), 0.075 * math.sin(ang)
                elif kind == 2 and o == odd:  # left out (or, sorting: the other basket)
                    others = [c for c in plan.container_xy_m if c != cont]
                    if plan.collection_criterion.assignments and others:
                        cx, cy = plan.container_xy_m[others[0]]
                        dx, dy = 0.0, 0.0
                    else:
                        cx, cy = plan.reset_criterion.original_xy_m[o]
                        dx, dy = 0.0, 0.0
                else:
                    dx, dy = 0.03 * (objs.index(o) - (len(objs) - 1) / 2), 0.0
                placements.append(
                    ObjectPlacement(name=o, x_m=cx + dx + jitter[0], y_m=cy + dy + jitter[1])
                )
        else:
            for o in objs:
                x0, y0 = plan.reset_criterion.original_xy_m[o]
                if kind == 1:  # put back on the table, but not exactly where it was
                    ang = rng.uniform(0, 2 * math.pi)
                    d = rng.uniform(0.05, 0.09)
                    x0, y0 = x0 + d * math.cos(ang), y0 + d * math.sin(ang)
                elif kind == 2 and o == odd:  # still in the container
                    x0, y0 = plan.container_xy_m[plan.reset_criterion.container]
                placements.append(ObjectPlacement(name=o, x_m=x0, y_m=y0))
        await _place(bus, placements)
        truth = await ground_truth(bus)
        human = (
            scenario.human_criterion.success(truth, objs)
            if phase is PhaseKind.collect
            else scenario.human_criterion.reset_success(truth, objs)
        )
        before_c = plan.collection_criterion if phase is PhaseKind.collect else plan.reset_criterion
        after_c = rnd.collection if phase is PhaseKind.collect else rnd.reset
        seed = case_seed(scenario.name, phase.value, "verify", i)
        before = await verify(bus, before_c, seed)
        after = await verify(bus, after_c, seed)
        rows.append(
            {
                "case": i,
                "human": human,
                "before": before.verdict.value,
                "after": after.verdict.value,
                "before_reason": before.justification,
                "after_reason": after.justification,
                "correction": [c.message for c in parsed],
            }
        )

    def agree(key: str) -> int:
        return sum((r[key] == VerdictValue.yes.value) == r["human"] for r in rows)

    return {
        "scenario": scenario.name,
        "phase": phase.value,
        "failure_mode": mode_name,
        "sentences": mode.sentences,
        "cases": len(rows),
        "agree_before": agree("before"),
        "agree_after": agree("after"),
        "rows": rows,
    }


async def _attempt(
    bus: Bus, scene: SceneReset, task: PickPlaceTask, container: str
) -> tuple[bool, str]:
    await reset_scene(bus, scene)
    batch = await run_tasks(bus, TaskBatch(tasks=[task]))
    truth = await ground_truth(bus)
    o = next(s for s in truth.objects if s.name == task.object)
    ok = o.container == container and o.fraction_inside > 0.5
    r = batch.results[0]
    why = "" if ok else (r.reason or f"{task.object} not in the {container}")
    return ok, why


async def object_success(
    bus: Bus,
    objects: list[str],
    attempts: int,
    gaps: list[str],
    depth_bias_mm: float,
    aliases: dict[str, str],
    depth_offsets: dict[str, float],
) -> dict[str, Any]:
    """Figure 5: per object, single-attempt success under three cumulative settings."""
    settings = ["agent plan", "+ segmentation re-prompt", "+ depth offset"]
    out: dict[str, dict[str, list[bool]]] = {}
    reasons: dict[str, dict[str, list[str]]] = {}
    knobs = FailureKnobs(head_depth_bias_mm=depth_bias_mm, segmentation_gaps=gaps)
    for obj in objects:
        out[obj], reasons[obj] = {s: [] for s in settings}, {s: [] for s in settings}
        for a in range(attempts):
            scene = SceneReset(scene="basket", objects=[obj], seed=700 + a, knobs=knobs)
            await reset_scene(bus, scene)
            plan = await plan_for_scene(bus, "put everything into the basket")
            base = plan.collection[0]
            for s in settings:
                task = base.model_copy()
                if s != "agent plan" and obj in aliases:
                    task.text_prompt = aliases[obj]
                if s == "+ depth offset" and obj in depth_offsets:
                    task.depth_offset_m = depth_offsets[obj]
                ok, why = await _attempt(bus, scene, task, plan.collection_criterion.container)
                out[obj][s].append(ok)
                reasons[obj][s].append(why)
    return {"settings": settings, "success": out, "reasons": reasons, "attempts": attempts}


async def arm_selection(bus: Bus, objects: list[str], attempts: int) -> dict[str, Any]:
    """An obstacle between the nearest arm and the object: the agent's nearest-arm choice
    against the other arm (the operator's "use the other arm")."""
    res: dict[str, list[bool]] = {"nearest arm": [], "other arm": []}
    for a in range(attempts):
        obj = objects[a % len(objects)]
        scene = SceneReset(scene="basket", objects=[obj], seed=900 + a, knobs=FailureKnobs())
        await reset_scene(bus, scene)
        plan = await plan_for_scene(bus, "put everything into the basket")
        task = plan.collection[0]
        base = np.asarray(plan.arm_bases[task.arm.value])[:2, 3]
        ox, oy = plan.reset_criterion.original_xy_m[obj]
        mx, my = (base[0] + ox) / 2, (base[1] + oy) / 2
        wall = Obstacle(name="wall", center_m=(mx, my, 0.25), half_size_m=(0.02, 0.02, 0.25))
        scene = scene.model_copy(update={"knobs": FailureKnobs(obstacles=[wall])})
        for name, arm in (("nearest arm", task.arm), ("other arm", _other(task.arm))):
            t = task
            if arm is not task.arm:
                # the same world place target, expressed in the other arm's base frame
                t = _replan_arm(plan, task, arm)
            ok, _ = await _attempt(bus, scene, t, plan.collection_criterion.container)
            res[name].append(ok)
    return {"attempts": attempts, "success": res}


def _other(arm: Arm) -> Arm:
    return Arm.right if arm is Arm.left else Arm.left


def _replan_arm(plan: Plan, task: PickPlaceTask, arm: Arm) -> PickPlaceTask:
    T_from = np.asarray(plan.arm_bases[task.arm.value])
    T_to = np.asarray(plan.arm_bases[arm.value])
    p = T_from @ np.array([task.x_place_m, task.y_place_m, 0.0, 1.0])
    q = np.linalg.inv(T_to) @ p
    return task.model_copy(update={"arm": arm, "x_place_m": float(q[0]), "y_place_m": float(q[1])})
