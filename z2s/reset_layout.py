"""Reset layouts: where the reset puts each object back, a fresh layout each episode.

A reset that returns every object to exactly where it started records the same scene over and
over; a policy trained on it has seen one layout. Where the reset criterion allows it (any mode
but ``exact_positions``), the plan's ``reset_scatter_m`` moves each object's reset target to a
seeded point within that distance of where it started, clear of the containers and of the
other objects' targets. The teleoperation stand-in sets its scenes up from the same
distribution, and the policy experiments deploy on it: one source of truth for "the
placement distribution the data covers".
"""

from __future__ import annotations

import math
import zlib

import numpy as np

from schemas.criteria import ResetMode
from schemas.manipulation import PickPlaceTask
from schemas.run import Plan

__all__ = ["CONTAINER_KEEP_OUT_M", "OBJECT_SPACING_M", "layout_seed", "scatter_reset", "scattered"]

CONTAINER_KEEP_OUT_M = 0.17  # a target this close to a container's centre would land on it
OBJECT_SPACING_M = 0.10  # targets of two objects at least this far apart
TRIES = 64


def layout_seed(*parts: object) -> int:
    return zlib.crc32(":".join(map(str, parts)).encode())


def scattered(
    start: dict[str, tuple[float, float]],
    containers: dict[str, tuple[float, float]],
    radius_m: float,
    seed: int,
    avoid: tuple[tuple[float, float], ...] = (),
) -> dict[str, tuple[float, float]]:
    """Each object's target, uniform in the disc of ``radius_m`` around where it started
    (world x, y), clear of the containers, of the other targets and of ``avoid`` (a reset's
    hand-over spots); an object with no free spot after a few tries keeps its start."""
    rng = np.random.default_rng(seed)
    out: dict[str, tuple[float, float]] = {}
    for name, (x0, y0) in start.items():
        target = (x0, y0)
        for _ in range(TRIES):
            r, a = radius_m * math.sqrt(rng.uniform()), rng.uniform(0, 2 * math.pi)
            x, y = x0 + r * math.cos(a), y0 + r * math.sin(a)
            clear = all(
                math.hypot(x - cx, y - cy) > CONTAINER_KEEP_OUT_M for cx, cy in containers.values()
            ) and all(
                math.hypot(x - ox, y - oy) > OBJECT_SPACING_M for ox, oy in (*out.values(), *avoid)
            )
            if clear:
                target = (x, y)
                break
        out[name] = target
    return out


def _world(plan: Plan, t: PickPlaceTask) -> tuple[float, float] | None:
    base = plan.arm_bases.get(t.arm.value)
    if base is None:
        return None
    p = np.asarray(base) @ np.array([t.x_place_m, t.y_place_m, 0.0, 1.0])
    return float(p[0]), float(p[1])


def scatter_reset(
    plan: Plan, mode: ResetMode, tasks: list[PickPlaceTask], seed: int
) -> list[PickPlaceTask]:
    """The reset round's tasks with their place targets scattered (see the module doc);
    unchanged when the plan asks for no scatter or the criterion wants exact positions."""
    start = plan.reset_criterion.original_xy_m
    if plan.reset_scatter_m <= 0 or mode is ResetMode.exact_positions or not start:
        return tasks
    last = {t.object or t.text_prompt: i for i, t in enumerate(tasks)}  # an object's final leg
    spots = tuple(
        _world(plan, t) for i, t in enumerate(tasks) if last[t.object or t.text_prompt] != i
    )
    targets = scattered(
        start, plan.container_xy_m, plan.reset_scatter_m, seed, tuple(s for s in spots if s)
    )
    out = []
    for i, t in enumerate(tasks):
        obj = t.object or t.text_prompt
        base = plan.arm_bases.get(t.arm.value)
        if obj not in targets or base is None or last[obj] != i:
            out.append(t)  # a hand-over leg keeps its spot
            continue
        x, y = targets[obj]
        p = np.linalg.inv(np.asarray(base)) @ np.array([x, y, 0.0, 1.0])
        out.append(t.model_copy(update={"x_place_m": float(p[0]), "y_place_m": float(p[1])}))
    return out
