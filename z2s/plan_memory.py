"""Applying Corrective Memory (and one-shot fixes) at the start of every round.

Pure logic: from the plan, the criteria in force, the active memory entries and any pending
one-shot adjustments to the round's tasks and criteria, plus the ids of the entries applied.
Per task: segmentation prompts substituted, depth offsets and grip per matching object, arm
choice overridden (place coordinates re-expressed in the new arm's base frame), skipped
objects dropped (from the tasks and from the criteria), order by priority. Criterion entries
rewrite the criterion the verifier is asked with (a containment entry whose trigger names
objects, or their attributes, sets those objects' containment only); a retry-limit entry sets N.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from schemas.criteria import CollectionCriterion, ResetCriterion
from schemas.manipulation import PickPlaceTask
from schemas.memory import (
    ArmChoice,
    CriterionEdit,
    DepthOffset,
    Grip,
    MemoryEntry,
    Nudge,
    Priority,
    RetryLimit,
    SegmentationPrompt,
    SettleTime,
    Situation,
    Skip,
    Speed,
)
from schemas.run import PhaseKind, Plan
from schemas.sim import Arm
from z2s.rules import matches

__all__ = ["NEAR_M", "Round", "apply_memory"]

NEAR_M = 0.20  # an object within this of a container's centre is "near" it


@dataclass
class Round:
    tasks: list[PickPlaceTask]
    collection: CollectionCriterion
    reset: ResetCriterion
    retry_limit: int | None = None
    settle_s: float | None = None  # the scene's settling before verification, when a rule sets it
    applied: list[str] = field(default_factory=list)


def _near(plan: Plan, obj: str) -> list[str]:
    xy = plan.reset_criterion.original_xy_m.get(obj)
    if xy is None:
        return []
    return [
        c
        for c, (cx, cy) in plan.container_xy_m.items()
        if np.hypot(xy[0] - cx, xy[1] - cy) < NEAR_M
    ]


def _task_near(plan: Plan, t: PickPlaceTask, obj: str) -> list[str]:
    """The containers a task picks from or places at."""
    near = _near(plan, obj)
    if t.arm.value in plan.arm_bases:
        base = np.asarray(plan.arm_bases[t.arm.value])
        x, y, _, _ = base @ np.array([t.x_place_m, t.y_place_m, 0.0, 1.0])
        near += [
            c
            for c, (cx, cy) in plan.container_xy_m.items()
            if np.hypot(x - cx, y - cy) < NEAR_M and c not in near
        ]
    return near


def _triggered(plan: Plan, e: MemoryEntry, objects: list[str]) -> list[str]:
    """The criterion's objects an entry's trigger names or describes (by attributes)."""
    return [
        o
        for o in objects
        if matches(
            e.trigger, Situation(object=o, phase="collect", scene=plan.scene, near=_near(plan, o))
        )
    ]


def _switch_arm(plan: Plan, t: PickPlaceTask, arm: Arm) -> PickPlaceTask:
    if arm is t.arm or arm.value not in plan.arm_bases or t.arm.value not in plan.arm_bases:
        return t.model_copy(update={"arm": arm})
    world = np.asarray(plan.arm_bases[t.arm.value]) @ np.array([t.x_place_m, t.y_place_m, 0.0, 1.0])
    base = np.linalg.inv(np.asarray(plan.arm_bases[arm.value])) @ world
    return t.model_copy(
        update={"arm": arm, "x_place_m": float(base[0]), "y_place_m": float(base[1])}
    )


def apply_memory(
    plan: Plan,
    phase: PhaseKind,
    collection: CollectionCriterion,
    reset: ResetCriterion,
    entries: list[MemoryEntry],
    one_shot: Sequence[object] = (),
) -> Round:
    applied: list[str] = []
    skipped: set[str] = set()
    tasks_in = plan.collection if phase is PhaseKind.collect else plan.reset
    ranked: list[tuple[int, int, PickPlaceTask]] = []
    for i, task in enumerate(tasks_in):
        obj = task.object or task.text_prompt
        s = Situation(
            object=obj, arm=task.arm, phase=phase.value, scene=plan.scene, near=_near(plan, obj)
        )
        rank = 50
        t = task
        for e in entries:
            if not e.active or not matches(e.trigger, s):
                continue
            c = e.correction
            if isinstance(c, (CriterionEdit, RetryLimit, SettleTime)):
                continue  # round-level, below
            match c:
                case SegmentationPrompt():
                    t = t.model_copy(update={"text_prompt": c.prompt})
                case DepthOffset():
                    t = t.model_copy(update={"depth_offset_m": t.depth_offset_m + c.offset_m})
                case Grip():
                    t = t.model_copy(update={"grip": c.grip})
                case ArmChoice():
                    t = _switch_arm(plan, t, c.arm)
                case Skip():
                    skipped.add(obj)
                case Priority():
                    rank = c.rank
                case Speed() if c.near is None or c.near in _task_near(plan, t, obj):
                    t = t.model_copy(update={"speed_scale": min(t.speed_scale, c.scale)})
                case Speed():
                    continue  # a task far from that container
            if e.id not in applied:
                applied.append(e.id)
        for adj in one_shot:
            fixed: list[str] = getattr(adj, "objects", [])  # none named: every object
            if fixed and obj not in fixed:
                continue  # a fix for another object
            if isinstance(adj, Nudge):
                t = t.model_copy(update={"nudge_xy_m": (adj.dx_m, adj.dy_m)})
            elif isinstance(adj, DepthOffset):
                t = t.model_copy(update={"depth_offset_m": t.depth_offset_m + adj.offset_m})
            elif isinstance(adj, ArmChoice):
                t = _switch_arm(plan, t, adj.arm)
        if obj not in skipped:
            ranked.append((rank, i, t))
    tasks = [t for _, _, t in sorted(ranked, key=lambda x: (x[0], x[1]))]
    retry: int | None = None
    settle: float | None = None
    for e in entries:
        if not e.active:
            continue
        c = e.correction
        if isinstance(c, CriterionEdit):
            upd: dict[str, object] = {}
            if c.phase == "collect":
                named = bool(e.trigger.objects or e.trigger.attributes)
                mine = _triggered(plan, e, collection.objects) if named else []
                if named and not mine:
                    continue  # about objects this run does not have: it does not apply
                if c.containment is not None and named:
                    # "the pepper may hang over the edge": that object's containment only
                    upd["containment_by_object"] = {
                        **collection.containment_by_object,
                        **dict.fromkeys(mine, c.containment),
                    }
                elif c.containment is not None:
                    # a rule for every object: later than any one object's, so it replaces them
                    upd["containment"] = c.containment
                    upd["containment_by_object"] = {}
                if c.assignments:
                    upd["assignments"] = {**collection.assignments, **c.assignments}
                if c.note:
                    upd["notes"] = [*collection.notes, c.note]
                collection = collection.model_copy(update=upd)
            else:
                if c.reset_mode is not None:
                    upd["mode"] = c.reset_mode
                if c.note:
                    upd["notes"] = [*reset.notes, c.note]
                reset = reset.model_copy(update=upd)
            applied.append(e.id)
        elif isinstance(c, RetryLimit):
            retry = c.limit
            applied.append(e.id)
        elif isinstance(c, SettleTime) and e.trigger.phase in (None, phase.value):
            settle = c.seconds
            applied.append(e.id)
    if skipped:
        keep = [o for o in collection.objects if o not in skipped] or collection.objects
        collection = collection.model_copy(update={"objects": keep})
        keep_r = [o for o in reset.objects if o not in skipped] or reset.objects
        reset = reset.model_copy(update={"objects": keep_r})
    return Round(
        tasks=tasks,
        collection=collection,
        reset=reset,
        retry_limit=retry,
        settle_s=settle,
        applied=applied,
    )
