"""How a Corrective Memory trigger matches a situation: read by the memory service (to answer a
query) and by the orchestrator (to apply the entries of a round), so both agree.

A trigger field left empty matches anything; an object trigger matches by name or by the
taxonomy's attributes (a rule for "low objects" applies to the banana and the plate).
"""

from __future__ import annotations

from schemas.memory import Situation, Trigger
from z2s.taxonomy import attributes_of

__all__ = ["matches"]


def matches(trigger: Trigger, s: Situation) -> bool:
    if trigger.phase and s.phase and trigger.phase != s.phase:
        return False
    if trigger.arm and s.arm and trigger.arm != s.arm:
        return False
    if trigger.scene and s.scene and trigger.scene != s.scene:
        return False
    if trigger.near and trigger.near not in s.near:
        return False
    if trigger.objects or trigger.attributes:
        if s.object is None:
            return False
        named = s.object in trigger.objects
        has = bool(trigger.attributes) and set(trigger.attributes) <= attributes_of(s.object)
        if not (named or has):
            return False
    return True
