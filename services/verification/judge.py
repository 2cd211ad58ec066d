"""The embedded verifier: a scene judge that reads the criterion in force and evaluates it on
the simulator's state, with the ambiguity a camera has.

It evaluates exactly the criterion object the VLM prompt is rendered from (never a scenario's
hidden human criterion): "fully inside" rejects an object that is half in, "any part inside
counts" accepts it, object by object (``containment_of``: a rule may relax the pepper alone).
Like a camera, it sees containment with noise (borderline objects can go either way; an object
deep in a container can look out of it from above), and positions to a few millimetres. It
answers "YES. <sentence>" / "NO. <sentence>", so the same parser reads both backends. A
criterion carrying operator notes (requirements in plain words, e.g. "the plate has to end up
face down") that the judge cannot evaluate is answered "I cannot tell" (UNKNOWN) where it
would otherwise pass.
"""

from __future__ import annotations

import math

import numpy as np

from schemas.criteria import CollectionCriterion, Containment, ResetCriterion, ResetMode
from schemas.sim import GroundTruth, ObjectState

__all__ = ["FULLY_INSIDE", "judge"]

FULLY_INSIDE = 0.97  # apparent fraction inside above which an object looks entirely inside
PARTLY_INSIDE = 0.05
FRACTION_NOISE = 0.04  # std-dev of the apparent inside fraction
POSITION_NOISE_M = 0.004


def _apparent_fraction(o: ObjectState, container: str, rng: np.random.Generator) -> float:
    f = o.fraction_inside if o.container == container else 0.0
    if 0.0 < f < 1.0 or f >= 0.9:
        f += float(rng.normal(0, FRACTION_NOISE))
    return float(np.clip(f, 0, 1))


def judge(c: CollectionCriterion | ResetCriterion, truth: GroundTruth, seed: int) -> str:
    rng = np.random.default_rng(seed)
    states = {o.name: o for o in truth.objects}
    missing = [o for o in c.objects if o not in states]
    if missing:
        return f"NO. I cannot see the {', '.join(missing)} anywhere."
    reply = (
        _collection(c, states, rng)
        if isinstance(c, CollectionCriterion)
        else _reset(c, states, rng)
    )
    if c.notes and reply.startswith("YES"):
        # a requirement in the operator's words: the scene judge has no way to check it, so it
        # says so (UNKNOWN, never a pass) instead of passing a scene it did not fully judge
        return (
            "I cannot tell: "
            + reply.removeprefix("YES. ").rstrip(".")
            + ", but I cannot check the operator's requirement: "
            + " ".join(c.notes)
        )
    return reply


def _gone(o: ObjectState) -> bool:
    """Off the table and in no container: on the floor or thrown, out of the camera's view."""
    return not o.on_table and o.container is None


def _cannot_see(names: list[str]) -> str:
    return f"I cannot see the {_and(names)} on the table or in any container"


def _and(names: list[str], word: str = "or") -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + f" {word} the " + names[-1]


def _collection(
    c: CollectionCriterion, states: dict[str, ObjectState], rng: np.random.Generator
) -> str:
    gone = [n for n in c.objects if _gone(states[n])]
    problems = [_cannot_see(gone)] if gone else []
    for name in c.objects:
        if name in gone:
            continue
        cont = c.container_of(name)
        f = _apparent_fraction(states[name], cont, rng)
        label = cont.replace("_", " ")
        if f <= PARTLY_INSIDE:
            where = states[name].container
            problems.append(
                f"the {name} is in the {where.replace('_', ' ')}, not the {label}"
                if where and where != cont
                else f"the {name} is not in the {label}"
            )
        elif c.containment_of(name) is Containment.fully and f < FULLY_INSIDE:
            problems.append(f"the {name} is only partly inside the {label} (about {f:.0%})")
    if problems:
        return "NO. " + _sentence(problems)
    fully = [n for n in c.objects if c.containment_of(n) is Containment.fully]
    if len(fully) == len(c.objects):
        return f"YES. All {len(c.objects)} objects are fully inside their containers."
    if not fully:
        return f"YES. All {len(c.objects)} objects are inside their containers."
    return (
        f"YES. All {len(c.objects)} objects are inside their containers, "
        f"the {_and(fully, 'and')} fully."
    )


def _reset(c: ResetCriterion, states: dict[str, ObjectState], rng: np.random.Generator) -> str:
    cont = c.container.replace("_", " ")
    gone = [n for n in c.objects if _gone(states[n])]
    outside = [
        n
        for n in c.objects
        if _apparent_fraction(states[n], c.container, rng) <= PARTLY_INSIDE and states[n].on_table
    ]
    inside = [n for n in c.objects if n not in outside and n not in gone]
    if c.mode is ResetMode.any_outside:
        if outside:
            return f"YES. The {outside[0]} is out of the {cont} on the table."
        if gone:
            return "NO. " + _sentence([_cannot_see(gone)])
        return f"NO. Every object is still in the {cont}."
    if inside or gone:
        parts = [_cannot_see(gone)] if gone else []
        parts += [
            f"the {n} is still in the {(states[n].container or '').replace('_', ' ')}"
            if states[n].container
            else f"the {n} is not on the table"
            for n in inside
        ]
        return "NO. " + _sentence(parts)
    if c.mode is ResetMode.all_outside:
        return f"YES. All objects are out of the {cont} and on the table."
    far = []
    for n in c.objects:
        if n not in c.original_xy_m:
            continue
        x0, y0 = c.original_xy_m[n]
        x, y = states[n].position_m[:2]
        d = math.hypot(x - x0, y - y0) + abs(float(rng.normal(0, POSITION_NOISE_M)))
        if d > c.tolerance_m:
            far.append(f"the {n} is {d * 100:.0f} cm from where it started")
    if far:
        return "NO. " + _sentence(far)
    return "YES. Every object is back at its original position."


def _sentence(parts: list[str]) -> str:
    text = "; ".join(parts)
    return text[0].upper() + text[1:] + "."
