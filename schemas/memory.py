"""Corrective Memory entries and the corrections the parser produces.

An entry is the report's four fields plus bookkeeping: a ``trigger`` (when it applies), a
``correction`` (the adjustment), a ``scope`` (what it bounds, in words), and the verbatim
``source_utterance``; plus ``id``, ``group`` (the component it acts on), ``created`` and
``active``. Entries live in one Markdown file, grouped by ``group``; new groups need no code.
"""

from __future__ import annotations

from enum import StrEnum
from typing import Annotated, Literal

from pydantic import BeforeValidator, Field

from schemas.base import Wire
from schemas.criteria import Containment, ResetMode
from schemas.retry import RetryCount
from schemas.sim import Arm
from schemas.workspace import GUARDS

__all__ = [
    "UNDO_WORD",
    "Adjustment",
    "Answer",
    "AnswerKind",
    "AnswerRequest",
    "ArmChoice",
    "ChangeRecord",
    "Correction",
    "CorrectionContext",
    "CorrectionKind",
    "CriterionEdit",
    "DepthOffset",
    "EntryChange",
    "EntryEdit",
    "Grip",
    "GroupName",
    "MemoryChange",
    "MemoryChanged",
    "MemoryEntry",
    "MemoryGroup",
    "MemoryList",
    "MemoryQuery",
    "MemoryUndo",
    "NewEntry",
    "Nudge",
    "OffsetM",
    "OneShot",
    "ParseRequest",
    "PhysicalIntervention",
    "Priority",
    "RetryLimit",
    "SegmentationPrompt",
    "SettleTime",
    "Situation",
    "Skip",
    "Speed",
    "Trigger",
    "asks_undo",
]


class MemoryGroup(StrEnum):
    """The components Corrective Memory groups its entries by (a ``##`` heading of the file)."""

    verification_prompts = "verification_prompts"  # what the verifier is asked: criteria
    segmentation_prompts = "segmentation_prompts"
    grasp_policies = "grasp_policies"
    arm_selection = "arm_selection"
    object_priorities = "object_priorities"
    retry_limits = "retry_limits"


def _known_group(v: object) -> object:
    try:
        return MemoryGroup(v) if isinstance(v, str) else v
    except ValueError:
        return v  # a group of the operator's own: kept by its name


# an entry's group: one of :class:`MemoryGroup`, or any other name (more groups need no code)
GroupName = Annotated[MemoryGroup | str, BeforeValidator(_known_group)]


# an operator's shift of a grasp (deeper, higher) or of where it grasps (a nudge), in metres:
# the workspace guard bounds it here, the one place; beyond it a reading is refused, never
# clipped (the correction service says so)
OffsetM = Annotated[
    float, Field(ge=-GUARDS.depth_offset_abs_max_m, le=GUARDS.depth_offset_abs_max_m)
]


class Trigger(Wire):
    """When an entry applies. Empty fields match anything; ``objects`` and ``attributes``
    match an object if it is named or has every listed attribute."""

    objects: list[str] = Field(default_factory=list)
    attributes: list[str] = Field(default_factory=list)
    arm: Arm | None = None
    phase: Literal["collect", "reset"] | None = None
    scene: str | None = None
    near: str | None = None  # a container the object must be near


class CriterionEdit(Wire):
    kind: Literal["criterion"] = "criterion"
    phase: Literal["collect", "reset"] = "collect"
    containment: Containment | None = None
    reset_mode: ResetMode | None = None
    assignments: dict[str, str] = Field(default_factory=dict)
    note: str | None = None


class SegmentationPrompt(Wire):
    kind: Literal["segmentation_prompt"] = "segmentation_prompt"
    prompt: str = Field(min_length=1)


class DepthOffset(Wire):
    kind: Literal["depth_offset"] = "depth_offset"
    offset_m: OffsetM  # deeper along the approach


class Grip(Wire):
    kind: Literal["grip"] = "grip"
    grip: Literal["firm", "gentle"]


class ArmChoice(Wire):
    kind: Literal["arm"] = "arm"
    arm: Arm


class Skip(Wire):
    kind: Literal["skip"] = "skip"


class Priority(Wire):
    kind: Literal["priority"] = "priority"
    rank: int  # lower runs earlier; default tasks are rank 50


class RetryLimit(Wire):
    kind: Literal["retry_limit"] = "retry_limit"
    limit: RetryCount


class SettleTime(Wire):
    """How long the scene settles after a phase's motion before the verifier looks (s)."""

    kind: Literal["settle_time"] = "settle_time"
    seconds: float = Field(ge=0, le=10)


class Speed(Wire):
    """How fast the arm moves in the phases near objects and container walls (the straight
    approach, lift, lower and retract), as a fraction of its normal speed."""

    kind: Literal["speed"] = "speed"
    scale: float = Field(ge=0.1, le=1.0)
    near: str | None = None  # only tasks that pick or place at this container; None: every task


Adjustment = Annotated[
    CriterionEdit
    | SegmentationPrompt
    | DepthOffset
    | Grip
    | ArmChoice
    | Skip
    | Priority
    | RetryLimit
    | SettleTime
    | Speed,
    Field(discriminator="kind"),
]


class Nudge(Wire):
    kind: Literal["nudge"] = "nudge"
    dx_m: OffsetM = 0.0  # world frame: +x away from the arms, +y to the left
    dy_m: OffsetM = 0.0
    objects: list[str] = Field(default_factory=list)


class PhysicalIntervention(Wire):
    kind: Literal["physical_reset"] = "physical_reset"


class DepthOffsetOnce(DepthOffset):
    """A depth fix for this round only, for the objects named (none named: every object). A
    rule's objects live in its trigger; a one-shot fix has no trigger, so it carries them."""

    objects: list[str] = Field(default_factory=list)


class ArmChoiceOnce(ArmChoice):
    """An arm for this round only, for the objects named (none named: every object)."""

    objects: list[str] = Field(default_factory=list)


OneShot = Annotated[
    Nudge | PhysicalIntervention | DepthOffsetOnce | ArmChoiceOnce, Field(discriminator="kind")
]


class MemoryEntry(Wire):
    id: str
    group: GroupName
    trigger: Trigger
    correction: Adjustment
    scope: str
    source_utterance: str
    created: str  # ISO 8601, UTC
    active: bool = True


class NewEntry(Wire):
    group: GroupName
    trigger: Trigger = Field(default_factory=Trigger)
    correction: Adjustment
    scope: str = ""


class EntryEdit(Wire):
    id: str
    correction: Adjustment | None = None
    trigger: Trigger | None = None
    active: bool | None = None


class CorrectionKind(StrEnum):
    persistent = "persistent"
    one_shot = "one_shot"
    not_understood = "not_understood"
    # the parser's best reading, unsure: nothing changes until the operator answers "yes"
    read_back = "read_back"


class Correction(Wire):
    """The parser's reading of one operator sentence."""

    kind: CorrectionKind
    entries: list[NewEntry] = Field(default_factory=list)
    edits: list[EntryEdit] = Field(default_factory=list)
    one_shot: list[OneShot] = Field(default_factory=list)
    message: str = ""  # what was understood, or what to rephrase
    confidence: float = 0.0
    intent: str = ""


class CorrectionContext(Wire):
    """The ALERT being answered: what "it", "that one", "the other arm", "there" refer to."""

    phase: Literal["collect", "reset"] | None = None
    attempts: int = 0
    reasons: list[str] = Field(default_factory=list)
    objects: list[str] = Field(default_factory=list)
    containers: list[str] = Field(default_factory=list)
    arms: dict[str, Arm] = Field(default_factory=dict)  # object -> the arm its task used


class ParseRequest(Wire):
    utterance: str = Field(min_length=1, max_length=2000)
    context: CorrectionContext = Field(default_factory=CorrectionContext)
    memory: list[MemoryEntry] = Field(default_factory=list)


class Situation(Wire):
    object: str | None = None
    arm: Arm | None = None
    phase: Literal["collect", "reset"] | None = None
    scene: str | None = None
    near: list[str] = Field(default_factory=list)


class MemoryQuery(Wire):
    situation: Situation | None = None  # None: every active entry
    include_inactive: bool = False


class MemoryList(Wire):
    entries: list[MemoryEntry]
    path: str
    error: str | None = None  # the last hand edit that did not parse, with its line


class MemoryChange(Wire):
    """One change, applied atomically by the memory service. Each entry in ``add`` is folded
    into memory first: one that contradicts an active entry of the same group, trigger and
    slot replaces it (the old one is deactivated in the same write), one that only refines it
    edits it in place; then ``edits`` and ``delete`` apply. An edit that changes nothing
    (deactivating an entry the fold already deactivated) is a no-op."""

    add: list[NewEntry] = Field(default_factory=list)
    source_utterance: str = ""
    edits: list[EntryEdit] = Field(default_factory=list)
    delete: list[str] = Field(default_factory=list)


class EntryChange(Wire):
    """One entry as a change found and left it: ``before`` is None for an entry the change
    added, ``after`` None for one it deleted."""

    id: str
    before: MemoryEntry | None = None
    after: MemoryEntry | None = None


class ChangeRecord(Wire):
    """One applied :class:`MemoryChange` in the memory service's change log (kept beside the
    Markdown file, so it survives a restart): what it did to each entry, so it can be undone
    exactly."""

    id: str  # "c-" + hex, unique in the log
    at: str  # ISO 8601, UTC
    source_utterance: str = ""
    entries: list[EntryChange] = Field(default_factory=list)
    replaced: list[str] = Field(default_factory=list)  # ids a new, contradicting rule replaced
    refined: list[str] = Field(default_factory=list)  # ids a new rule edited in place
    text: str = ""  # what changed, in plain words: "Stored: grip gentle for the grape"
    undone_at: str | None = None  # when it was undone; None while it stands


class MemoryChanged(MemoryList):
    """The memory after a change (``memory/rpc/change``) or an undo (``memory/rpc/undo``)."""

    change: ChangeRecord
    undone: bool = False  # this reply reverted ``change``
    text: str  # what was done, in plain words: "Stored: ... (replaces: ...)" or "Undone: ..."


UNDO_WORD = "undo"


def asks_undo(utterance: str) -> bool:
    """Whether an operator's reply is the one word that reverts the latest stored change
    ("undo", "/undo", "Undo!"), on any channel."""
    return utterance.strip().strip(".!").strip().lower().removeprefix("/") == UNDO_WORD


class MemoryUndo(Wire):
    """Revert one change: the latest one not yet undone, or the one named."""

    change_id: str | None = Field(default=None, pattern=r"^c-[0-9a-f]{1,32}$")


class AnswerKind(StrEnum):
    yes = "yes"
    no = "no"
    other = "other"  # neither: a new sentence, read by the parser


class AnswerRequest(Wire):
    """The operator's reply to a yes/no question the cell asked (a reading read back)."""

    utterance: str = Field(min_length=1, max_length=2000)
    question: str = Field(default="", max_length=2000)


class Answer(Wire):
    kind: AnswerKind
