"""Slot extractors: what a sentence says of the slots of a correction (a length in metres, a
count, seconds, the objects and attributes named, an arm, a container, a speed scale) and the
objects the ALERT being answered is about. Built on :mod:`services.correction.lexicon` only."""

from __future__ import annotations

import re

from schemas.memory import CorrectionContext, MemoryEntry
from schemas.sim import Arm
from services.correction.lexicon import (
    ARM_NAMED,
    ARM_REFUSED,
    CONTAINER_WORDS,
    COUNT,
    LEN,
    NUM,
    ORDINALS,
    OTHER_ARM,
    PERCENT,
    PRONOUN,
    SECONDS,
    TIMES,
    UNITS,
    WORD_NUMBERS,
)
from z2s.taxonomy import ALIASES, ATTRIBUTES, OBJECT_ATTRIBUTES

__all__ = [
    "alert_objects",
    "attempts",
    "bare_name",
    "container_negated",
    "container_word",
    "extract_length_m",
    "in_reasons",
    "last_rule",
    "mask",
    "named_attributes",
    "named_objects",
    "names_container",
    "number",
    "object_words",
    "other_arm",
    "referred",
    "said_arm",
    "seconds",
    "speed_scale",
    "there",
]


def number(tok: str) -> float:
    tok = tok.strip().lower()
    if tok.endswith(" and a half"):  # "one and a half", "2 and a half"
        return number(tok.removesuffix(" and a half")) + 0.5
    if tok in WORD_NUMBERS:
        return float(WORD_NUMBERS[tok])
    if tok.startswith("half"):
        return 0.5
    if "couple" in tok:
        return 2.0
    if tok == "a few":
        return 3.0
    if "/" in tok:  # "3/4 cm"
        num, den = tok.split("/")
        return float(num) / float(den) if float(den) else float(num)
    return float(tok.replace(",", "."))


def extract_length_m(text: str) -> float | None:
    m = LEN.search(text.lower())
    if not m:
        return None
    unit = m.group(2).rstrip("s")
    unit = "inch" if unit.startswith("inch") else unit
    amount = number(m.group(1))
    if text.lower()[m.end() :].startswith(" and a half"):  # "a centimetre and a half"
        amount += 0.5
    return amount * UNITS.get(unit, UNITS.get(unit[:2], 1.0))


def named_objects(text: str, known: list[str]) -> list[str]:
    """The objects the text names, in the order it names them ("by chili I mean the skinny red
    pepper": the chili first)."""
    t = f" {text.lower()} "
    at: dict[str, int] = {}
    for alias in sorted(ALIASES, key=len, reverse=True):  # "chili pepper" before "pepper"
        name = ALIASES[alias]
        for said in re.finditer(rf"(?<![a-z]){re.escape(alias)}(?![a-z])", t):
            at[name] = min(at.get(name, said.start()), said.start())
            # its words name nothing else ("chili pepper" is no pepper)
            t = t[: said.start()] + " " * len(alias) + t[said.end() :]
    for name in list(OBJECT_ATTRIBUTES) + known:
        if (m := re.search(rf"\b{re.escape(name)}s?\b", t)) and name not in at:
            at[name] = m.start()
    return sorted(at, key=lambda n: at[n])


def named_attributes(text: str) -> list[str]:
    words = set(re.findall(r"[a-z]+", text.lower()))
    if "deformable" in words:
        words.add("soft")
    attrs = sorted(
        a
        for a in ATTRIBUTES
        if a in words
        and a not in {"fruit", "vegetable", "yellow", "red", "green", "white", "purple"}
    )
    return attrs


def said_arm(text: str) -> Arm | None:
    """The arm named ("the left arm"); a negated one means the other ("not the left arm",
    "don't use the right hand"); None when none is named or the named ones disagree."""
    t = text.lower().replace("\u2019", "'")
    said: set[Arm] = set()
    for m in ARM_NAMED.finditer(t):
        arm = Arm(m.group(1) or m.group(2))
        clause = re.split(r"[,;.!?]|\bbut\b|\bso\b", t[: m.start()])[-1]
        negated = re.search(
            r"\b(not|never|don'?t|do not|no|avoid|instead of|rather than|stop|away from)\b",
            clause,
        ) or ARM_REFUSED.match(t, m.end())
        said.add((Arm.right if arm is Arm.left else Arm.left) if negated else arm)
    return said.pop() if len(said) == 1 else None


def speed_scale(low: str, way: str | None) -> float | None:
    """The fraction of normal speed a sentence asks for near objects and walls, ``way`` the
    sentence's speed polarity (``slower``, ``normal`` or None)."""
    if m := PERCENT.search(low):
        return min(1.0, max(0.1, int(m.group(1)) / 100))
    if way is None:
        return None
    if way == "normal":
        return 1.0
    if re.search(r"\bhalf (?:the )?speed\b", low):
        return 0.5
    if re.search(r"\b(much|a lot|way|very|really) (slow\w*|careful\w*)|\bcrawl\w*|\bcreep\w*", low):
        return 0.3
    return 0.5


def names_container(low: str, container: str) -> bool:
    """ "the vegetable basket", "the veg basket", "with the vegetables", "fruit box"."""
    if container.replace("_", " ") in low:
        return True
    return bool(re.search(rf"\b{container_word(container)}\b", low))


def container_word(container: str) -> str:
    """The word that names a container in a sentence: "veg..." for the vegetable basket."""
    head = container.split("_")[0]
    return CONTAINER_WORDS.get(head, re.escape(head) + "s?")


def container_negated(low: str, container: str) -> bool:
    """ "not the vegetable one", "never into the fruit basket", "rather than the veg box",
    "leave the basket out of it"."""
    word = container_word(container)
    return bool(
        re.search(
            rf"(?:\bnot|n't|\bnever|\brather than|\binstead of)\s+(?:\w+\s+){{0,4}}?"
            rf"(?:the\s+)?{word}\b|\b(?:leave|keep) (?:the\s+)?{word}\w* out\b|"
            rf"\bwithout (?:the\s+)?{word}\b",
            low,
        )
    )


def in_reasons(ctx: CorrectionContext) -> list[str]:
    """The objects the ALERT's reasons name, in the order they first appear."""
    text = " ".join(ctx.reasons).lower()
    named = [o for o in ctx.objects if re.search(rf"\b{re.escape(o)}s?\b", text)]
    return sorted(named, key=lambda o: text.find(o))


def alert_objects(ctx: CorrectionContext) -> list[str]:
    """The objects the ALERT is about: those its reasons name, or, when they name none, the one
    task of the phase being answered ("the grasp came up empty" after a phase that only picked
    the chili)."""
    named = in_reasons(ctx)
    if named or not ctx.reasons:  # no reasons: no ALERT being answered
        return named
    tasks = [o for o in ctx.arms if o in ctx.objects]
    return tasks if len(tasks) == 1 else []


def referred(low: str, ctx: CorrectionContext) -> list[str]:
    """ "it" / "that one" / "them": the object(s) the ALERT is about; "it" must be one object."""
    if not PRONOUN.search(low):
        return []
    named = alert_objects(ctx)
    if re.search(r"\bthem\b", low):
        return named
    return named if len(named) == 1 else []


def there(low: str, ctx: CorrectionContext) -> str | None:
    """ "there", "in there": the container the ALERT is about (named in its reasons, or the
    scene's only one)."""
    if not re.search(r"\bthere\b", low) or re.search(r"\b(?:get|reach|make it) there\b", low):
        return None  # "it can't get there": reaching, not a place
    text = " ".join(ctx.reasons).lower()
    named = [c for c in ctx.containers if c.replace("_", " ") in text]
    if len(named) == 1:
        return named[0]
    return ctx.containers[0] if len(ctx.containers) == 1 else None


def last_rule(memory: list[MemoryEntry], objs: list[str]) -> MemoryEntry | None:
    """The most recent active rule ("undo that", "like before"); about ``objs`` when named."""
    active = [m for m in memory if m.active and (not objs or set(objs) & set(m.trigger.objects))]
    return max(active, key=lambda m: m.created, default=None)


def other_arm(low: str, objs: list[str], ctx: CorrectionContext) -> Arm | None:
    """ "the other arm": the opposite of the arm the task of the object used."""
    if not OTHER_ARM.search(low):
        return None
    used = {ctx.arms[o] for o in (objs or alert_objects(ctx)) if o in ctx.arms}
    if len(used) != 1:
        return None
    return Arm.right if used.pop() is Arm.left else Arm.left


def bare_name(text: str) -> str:
    """ "the plates" -> "plate": what a description is when it only names the object."""
    return re.sub(r"^(?:the|a|an) ", "", text.strip()).removesuffix("s")


def object_words(obj: str) -> str:
    """The words for an object: its name and its aliases, longest first."""
    words = sorted([obj, *(a for a, n in ALIASES.items() if n == obj)], key=len, reverse=True)
    return "|".join(re.escape(w) for w in words)


def mask(text: str) -> str:
    """Replace object names with a neutral word so they do not dominate the embedding."""
    out = text.lower()
    names = sorted(list(ALIASES) + list(OBJECT_ATTRIBUTES), key=len, reverse=True)
    for n in names:
        out = re.sub(rf"\b{re.escape(n)}s?\b", "object", out)
    return out


def seconds(low: str) -> float | None:
    """The seconds a sentence says ("2 s", "two seconds", "count to three")."""
    m = SECONDS.search(low) or re.search(r"\bcount to " + NUM + r"\b", low)
    if m is None:
        return None
    half = low[m.end() :].startswith(" and a half")  # "a second and a half"
    return number(m.group(1)) + (0.5 if half else 0.0)


def attempts(low: str) -> float | None:
    """How many attempts per phase the sentence allows, None when it says no number."""
    # "three attempts is too few ... allow five": the number refused is not the limit
    low = re.sub(
        COUNT.pattern + r"\s+(?:is|are|was|were)\s+(?:too (?:few|many|much|little)|"
        r"not enough|(?:way )?too low|(?:way )?too high)\b",
        " ",
        low,
    )
    m = COUNT.search(low) or re.search(
        r"\b(?:allow|give it|make it|set it to|up to|max(?:imum)?)\s+" + NUM + r"\b"
        r"(?!\s*(?:cm|mm|s|sec\w*|centimet\w*|millimet\w*|%))",
        low,
    )
    n = number(m.group(1)) if m else next((k for w, k in TIMES.items() if w in low), None)
    if n is None and (
        m := re.search(
            r"\b(?:retr\w*|attempts?|tries|budget|limit)\b\D{0,24}?\b"
            r"(\d+|one|two|three|four|five|six|seven|eight|nine|ten)\b",
            low,
        )
    ):
        n = number(m.group(1))
    if n is None and (
        m := re.search(r"\b(second|third|fourth|fifth|sixth) (?:attempt|try|go|shot)\b", low)
    ):  # "allow a second attempt, no more": that many in all
        n = ORDINALS.index(m.group(1)) + 1
    if n is None and (
        m := re.search(
            r"\b(?:after|on) the (first|second|third|fourth|fifth|sixth) "
            r"(?:failure|fail|miss|failed (?:attempt|try)|(?:attempt|try) that "
            r"fails)\b",
            low,
        )
    ):  # "alert me after the first failure": that many attempts, then the ALERT
        n = ORDINALS.index(m.group(1)) + 1
    if n is None and re.search(
        r"\b(?:no|without|zero) retr\w*|\b(?:don'?t|do not|never) retry\b", low
    ):
        n = 1  # no retry: the one attempt, then the ALERT
    return n
