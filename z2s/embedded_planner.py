"""Task analysis and planning: one pass from an instruction and an observation to the plan.

The embedded planner makes the report's fallible default choices on purpose: the arm nearest to
each object (for a reset, to the container it is picked out of), strict criteria ("all objects
fully inside", "every object back at its original position"). Those are what operators correct
through language. The plan is a YAML file the operator can read and edit before confirming.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from schemas.criteria import CollectionCriterion, Containment, ResetCriterion, ResetMode
from schemas.manipulation import PickPlaceTask
from schemas.run import Plan
from schemas.sim import Arm
from z2s.reset_layout import CONTAINER_KEEP_OUT_M, OBJECT_SPACING_M
from z2s.taxonomy import sorting_basket

__all__ = [
    "EASY_REACH_M",
    "Observation",
    "embedded_plan",
    "handover_spot",
    "load_plan",
    "nearest_arm",
    "reset_arm",
    "reset_legs",
    "save_plan",
]

STAGING_XY_BASE_M = (0.25, 0.0)  # where an object with no known origin is put back
EASY_REACH_M = 0.50  # a place point this close to an arm's base (horizontally) is easy for it
# a hand-over spot is sought on the line equidistant from both arms, this far in front of them
HANDOVER_AHEAD_M = (0.14, 0.40)


@dataclass
class Observation:
    scene: str
    objects: list[str]  # what the scene description names
    positions: dict[str, tuple[float, float]]  # world xy of the objects perception found
    containers: dict[str, tuple[float, float]]  # container -> world xy centre
    T_world_base: dict[Arm, np.ndarray]


def _in_base(obs: Observation, arm: Arm, xy: tuple[float, float]) -> tuple[float, float]:
    p = np.linalg.inv(obs.T_world_base[arm]) @ np.array([xy[0], xy[1], 0.0, 1.0])
    return float(p[0]), float(p[1])


def nearest_arm(T_world_base: Mapping[Arm, np.ndarray], xy: tuple[float, float]) -> Arm:
    """The arm whose base is nearest (horizontally) to the world point ``xy``."""
    return min(Arm, key=lambda a: float(np.hypot(*(np.asarray(xy) - T_world_base[a][:2, 3]))))


def reset_arm(
    T_world_base: Mapping[Arm, np.ndarray],
    pick_xy: tuple[float, float],
    place_xy: tuple[float, float] | None,
) -> Arm:
    """The reset picks out of a container, the harder half: the arm nearest to it, unless the
    place point lies beyond that arm's easy reach."""
    arm = nearest_arm(T_world_base, pick_xy)
    if place_xy is None or _easy(T_world_base, arm, place_xy):
        return arm
    return nearest_arm(T_world_base, place_xy)


def _easy(T_world_base: Mapping[Arm, np.ndarray], arm: Arm, xy: tuple[float, float]) -> bool:
    base = T_world_base[arm][:2, 3]
    return float(np.hypot(xy[0] - base[0], xy[1] - base[1])) <= EASY_REACH_M


def handover_spot(
    T_world_base: Mapping[Arm, np.ndarray],
    containers: Mapping[str, tuple[float, float]],
    avoid: Sequence[tuple[float, float]] = (),
) -> tuple[float, float] | None:
    """A table spot (world x, y) both arms reach easily, as far as possible from the
    containers and from ``avoid`` (where other objects lie or are going); None if there is
    no clear one."""
    bases = np.stack([np.asarray(T_world_base[a], dtype=float) for a in Arm])
    mid = bases[:, :2, 3].mean(axis=0)
    ahead = bases[:, :2, 0].sum(axis=0)
    ahead /= max(float(np.linalg.norm(ahead)), 1e-9)
    best: tuple[float, tuple[float, float]] | None = None
    for d in np.arange(HANDOVER_AHEAD_M[0], HANDOVER_AHEAD_M[1] + 1e-9, 0.02):
        x, y = float(mid[0] + d * ahead[0]), float(mid[1] + d * ahead[1])
        if not all(_easy(T_world_base, a, (x, y)) for a in Arm):
            continue
        clear = min(
            [
                float(np.hypot(x - cx, y - cy)) - CONTAINER_KEEP_OUT_M
                for cx, cy in containers.values()
            ]
            + [float(np.hypot(x - ox, y - oy)) - OBJECT_SPACING_M for ox, oy in avoid],
            default=1.0,
        )
        if clear > 0 and (best is None or clear > best[0]):
            best = (clear, (x, y))
    return None if best is None else best[1]


def reset_legs(
    T_world_base: Mapping[Arm, np.ndarray],
    pick_xy: tuple[float, float],
    place_xy: tuple[float, float] | None,
    containers: Mapping[str, tuple[float, float]],
    avoid: Sequence[tuple[float, float]] = (),
) -> list[tuple[Arm, tuple[float, float] | None]]:
    """How the reset carries one object from ``pick_xy`` (in a container) to ``place_xy``:
    ``(arm, world place point)`` per leg. One leg when one arm reaches both ends easily
    (:func:`reset_arm`'s choice); otherwise a hand-over: the arm nearest the container puts
    it down on a spot both arms reach, the arm nearest the place point takes it on from
    there. No such spot: one leg, the best single arm's try."""
    arm = reset_arm(T_world_base, pick_xy, place_xy)
    if place_xy is None or (
        _easy(T_world_base, arm, pick_xy) and _easy(T_world_base, arm, place_xy)
    ):
        return [(arm, place_xy)]
    spot = handover_spot(T_world_base, containers, [*avoid, place_xy])
    if spot is None:
        return [(arm, place_xy)]
    return [
        (nearest_arm(T_world_base, pick_xy), spot),
        (nearest_arm(T_world_base, place_xy), place_xy),
    ]


def _nearest_arm(obs: Observation, xy: tuple[float, float] | None) -> Arm:
    return Arm.left if xy is None else nearest_arm(obs.T_world_base, xy)


def embedded_plan(instruction: str, obs: Observation) -> Plan:
    if not obs.containers:
        raise ValueError("the scene has no container to clear the table into")
    names = sorted(obs.containers)
    if "fruit_basket" in obs.containers and "vegetable_basket" in obs.containers:
        assignments = {o: sorting_basket(o) for o in obs.objects}
        container = "fruit_basket"
    else:
        container = names[0]
        assignments = {}
    collection, reset = [], []
    for obj in obs.objects:
        xy = obs.positions.get(obj)
        target = assignments.get(obj, container)
        arm = _nearest_arm(obs, xy)
        px, py = _in_base(obs, arm, obs.containers[target])
        collection.append(
            PickPlaceTask(text_prompt=obj, object=obj, arm=arm, x_place_m=px, y_place_m=py)
        )
        others = [p for o, p in obs.positions.items() if o != obj]
        for back_arm, to in reset_legs(
            obs.T_world_base, obs.containers[target], xy, obs.containers, others
        ):
            bx, by = _in_base(obs, back_arm, to) if to else STAGING_XY_BASE_M
            reset.append(
                PickPlaceTask(text_prompt=obj, object=obj, arm=back_arm, x_place_m=bx, y_place_m=by)
            )
    return Plan(
        instruction=instruction,
        scene=obs.scene,
        objects=list(obs.objects),
        containers=names,
        collection=collection,
        collection_criterion=CollectionCriterion(
            objects=list(obs.objects),
            container=container,
            containment=Containment.fully,
            assignments=assignments,
        ),
        reset=reset,
        reset_criterion=ResetCriterion(
            objects=list(obs.objects),
            container=container,
            mode=ResetMode.exact_positions,
            original_xy_m=dict(obs.positions),
        ),
        container_xy_m=dict(obs.containers),
        arm_bases={a.value: np.asarray(T).tolist() for a, T in obs.T_world_base.items()},
    )


def save_plan(plan: Plan, path: Path) -> None:
    text = "# Zero2Skill plan: edit freely, then confirm the run.\n" + yaml.safe_dump(
        plan.model_dump(mode="json"), sort_keys=False
    )
    tmp = path.with_suffix(".tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(path)


def load_plan(path: Path) -> Plan:
    return Plan.model_validate(yaml.safe_load(path.read_text(encoding="utf-8")))
