"""Success criteria: the structured objects verification prompts are rendered from.

The plan's collection and reset criteria, as corrected during a run, are the single source of
what "success" means: the VLM gets :func:`render_prompt` of the criterion in force, and the
embedded scene judge evaluates the very same object. Corrections edit fields (``containment``,
``containment_by_object``, ``mode``) or append operator ``notes``; the prompt follows.
"""

from __future__ import annotations

from enum import StrEnum
from typing import Annotated, Literal

from pydantic import Field

from schemas.base import Wire

__all__ = [
    "ANSWER_INSTRUCTION",
    "CollectionCriterion",
    "Containment",
    "Criterion",
    "ResetCriterion",
    "ResetMode",
    "render_prompt",
]

ANSWER_INSTRUCTION = "Answer YES or NO first, then give a one-sentence justification."


class Containment(StrEnum):
    fully = "fully"  # every part of the object within the container
    partly = "partly"  # any part of the object inside counts


class CollectionCriterion(Wire):
    kind: Literal["collection"] = "collection"
    objects: list[str] = Field(min_length=1)
    container: str
    containment: Containment = Containment.fully
    # one object's own containment (overrides ``containment``): "the pepper may hang over"
    containment_by_object: dict[str, Containment] = Field(default_factory=dict)
    # category-wise sorting: object -> its own container (overrides ``container``)
    assignments: dict[str, str] = Field(default_factory=dict)
    notes: list[str] = Field(default_factory=list)

    def container_of(self, obj: str) -> str:
        return self.assignments.get(obj, self.container)

    def containment_of(self, obj: str) -> Containment:
        return self.containment_by_object.get(obj, self.containment)


class ResetMode(StrEnum):
    exact_positions = "exact_positions"  # every object back where it started
    all_outside = "all_outside"  # every object out of the container, anywhere on the table
    any_outside = "any_outside"  # at least one object out of the container


class ResetCriterion(Wire):
    kind: Literal["reset"] = "reset"
    objects: list[str] = Field(min_length=1)
    container: str
    mode: ResetMode = ResetMode.exact_positions
    tolerance_m: float = Field(default=0.03, gt=0, le=0.5)
    # where each object started, world frame (x, y) in metres
    original_xy_m: dict[str, tuple[float, float]] = Field(default_factory=dict)
    notes: list[str] = Field(default_factory=list)


Criterion = Annotated[CollectionCriterion | ResetCriterion, Field(discriminator="kind")]


def _names(objects: list[str]) -> str:
    items = [o.replace("_", " ") for o in objects]
    if len(items) == 1:
        return f"the {items[0]}"
    return "the " + ", the ".join(items[:-1]) + f" and the {items[-1]}"


def _cap(text: str) -> str:
    return text[:1].upper() + text[1:]


def render_prompt(c: CollectionCriterion | ResetCriterion) -> str:
    """The verification prompt of a criterion; ends with the YES/NO instruction."""
    if isinstance(c, CollectionCriterion):
        groups: dict[str, list[str]] = {}
        for o in c.objects:
            groups.setdefault(c.container_of(o), []).append(o)
        where = "; ".join(
            f"{_names(objs)} inside the {cont.replace('_', ' ')}" for cont, objs in groups.items()
        )
        partly = [o for o in c.objects if c.containment_of(o) is Containment.partly]
        fully = [o for o in c.objects if o not in partly]
        if not partly:
            rule = "An object counts as inside only if it is entirely within the container."
            ask = f"Are all of these objects fully placed: {where}?"
        elif not fully:
            rule = "An object counts as inside the container if any part of it is inside."
            ask = f"Are all of these objects placed: {where}?"
        else:
            rule = (
                f"{_cap(_names(partly))} may be partly inside: any part inside its "
                f"container counts. {_cap(_names(fully))} must be fully inside, "
                "entirely within its container."
            )
            ask = f"Are all of these objects placed: {where}?"
    else:
        cont = c.container.replace("_", " ")
        if c.mode is ResetMode.exact_positions:
            ask = (
                f"Are {_names(c.objects)} back on the table at their original positions, "
                f"out of the {cont}?"
            )
            rule = f"Each object must be within {c.tolerance_m * 100:.0f} cm of where it started."
        elif c.mode is ResetMode.all_outside:
            ask = f"Are {_names(c.objects)} all out of the {cont} and on the table?"
            rule = "The reset does not require the exact original positions."
        else:
            ask = f"Is at least one of {_names(c.objects)} out of the {cont} and on the table?"
            rule = "The reset does not require the exact original positions."
    notes = " ".join(n.rstrip(".") + "." for n in c.notes)
    return " ".join(p for p in (ask, rule, notes, ANSWER_INSTRUCTION) if p)
