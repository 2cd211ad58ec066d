"""What the system knows about each object category: the attributes corrections condition on.

Attributes are what an operator says ("flat, low objects", "soft objects"); one table so the
parser, memory matching and the planner agree.
"""

from __future__ import annotations

__all__ = ["ATTRIBUTES", "OBJECT_ATTRIBUTES", "attributes_of"]

OBJECT_ATTRIBUTES: dict[str, frozenset[str]] = {
    "banana": frozenset({"low", "long", "soft", "fruit", "yellow"}),
    "grape": frozenset({"soft", "deformable", "fruit", "purple", "round"}),
    "pepper": frozenset({"tall", "vegetable", "red", "round"}),
    "chili": frozenset({"low", "thin", "small", "vegetable", "red", "long"}),
    "avocado": frozenset({"fruit", "green", "round"}),
    "gourd": frozenset({"long", "vegetable", "green"}),
    "carambola": frozenset({"fruit", "yellow", "ribbed"}),
    "plate": frozenset({"flat", "low", "rigid", "white", "round"}),
}
ATTRIBUTES = frozenset().union(*OBJECT_ATTRIBUTES.values())


def attributes_of(obj: str) -> frozenset[str]:
    return OBJECT_ATTRIBUTES.get(obj, frozenset())
