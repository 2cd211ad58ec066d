"""The object taxonomy: the one table of what the cell knows about each object category.

Every consumer reads it here: the simulator (which bodies exist, the phrases its embedded
segmenter recognises), the correction parser (the words an operator uses for an object, the
attributes a rule may condition on), Corrective Memory's rule matching (attributes), and the
planner (which sorting basket a category belongs in).

- ``phrases``: text prompts the embedded segmenter knows (the first is the category name); a
  prompt outside them is a segmentation miss, which a re-prompting rule fixes.
- ``aliases``: other words an operator may write for the object (plurals, spellings).
- ``attributes``: what an operator says about a kind of object ("low, flat objects").
- ``sorting_basket``: the container the sorting instruction sends it to.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "ALIASES",
    "ATTRIBUTES",
    "CATEGORIES",
    "OBJECT_ATTRIBUTES",
    "TAXONOMY",
    "VOCABULARY",
    "Category",
    "attributes_of",
    "object_list",
    "sorting_basket",
]


@dataclass(frozen=True, slots=True)
class Category:
    name: str
    attributes: frozenset[str]
    phrases: tuple[str, ...]
    aliases: tuple[str, ...]
    sorting_basket: str


def _c(
    name: str, attrs: str, phrases: tuple[str, ...], aliases: tuple[str, ...], basket: str
) -> Category:
    return Category(name, frozenset(attrs.split()), (name, *phrases), aliases, basket)


_FRUIT, _VEG = "fruit_basket", "vegetable_basket"
TAXONOMY: dict[str, Category] = {
    c.name: c
    for c in (
        _c("banana", "low long soft fruit yellow", ("yellow banana",), ("bananas",), _FRUIT),
        _c(
            "grape",
            "soft deformable fruit purple round",
            ("grapes", "grape bunch", "bunch of grapes", "purple grapes"),
            ("grapes", "bunch"),
            _FRUIT,
        ),
        _c("pepper", "tall vegetable red round", ("bell pepper", "red pepper"), ("peppers",), _VEG),
        _c(
            "chili",
            "low thin small vegetable red long",
            ("chilli", "chili pepper", "red chili", "small red pepper"),
            ("chilli", "chilies", "chillies", "chili pepper", "chilli pepper", "small red pepper"),
            _VEG,
        ),
        _c("avocado", "fruit green round", ("dark green avocado",), ("avocados",), _FRUIT),
        _c(
            "gourd",
            "long vegetable green",
            ("green gourd", "bottle gourd", "light green gourd"),
            ("gourds",),
            _VEG,
        ),
        _c(
            "carambola",
            "fruit yellow ribbed",
            ("star fruit", "starfruit", "yellow star fruit"),
            ("star fruit", "starfruit", "star-fruit"),
            _FRUIT,
        ),
        # tableware travels with the fruit in the sorting task
        _c(
            "plate",
            "flat low rigid white round",
            ("white plate", "small plate", "toy plate"),
            ("plates", "dish", "dishes"),
            _FRUIT,
        ),
    )
}
CATEGORIES: tuple[str, ...] = tuple(TAXONOMY)
OBJECT_ATTRIBUTES: dict[str, frozenset[str]] = {n: c.attributes for n, c in TAXONOMY.items()}
ATTRIBUTES: frozenset[str] = frozenset().union(*OBJECT_ATTRIBUTES.values())
VOCABULARY: dict[str, list[str]] = {n: list(c.phrases) for n, c in TAXONOMY.items()}
ALIASES: dict[str, str] = {a: n for n, c in TAXONOMY.items() for a in c.aliases}


def attributes_of(obj: str) -> frozenset[str]:
    return OBJECT_ATTRIBUTES.get(obj, frozenset())


def object_list(objects: str) -> list[str]:
    """The categories of a comma-separated setting (``"banana, pepper"``); an unknown one is a
    ValueError naming the known ones (a settings validator's message)."""
    names = [o.strip() for o in objects.split(",") if o.strip()]
    bad = [o for o in names if o not in CATEGORIES]
    if bad:
        raise ValueError(f"unknown objects {bad}; known: {', '.join(CATEGORIES)}")
    return names


def sorting_basket(obj: str) -> str:
    """The sorting basket of a category; an unknown object goes with the vegetables."""
    c = TAXONOMY.get(obj)
    return c.sorting_basket if c else _VEG
