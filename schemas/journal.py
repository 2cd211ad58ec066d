"""The run journal's entries: one JSON line each, a union discriminated by ``kind``.

The orchestrator writes them (``z2s.journal.Journal``); the run's state is their fold
(``z2s.journal.apply``); recording, rejudging, consolidation and the report read them. Every
entry carries ``t_ns`` (wall clock, ns) and ``kind``; ``phase``/``k``/``attempt`` name the
phase of episode ``k`` an entry belongs to. Writers build the typed entry (``t_ns`` defaults
to now); an entry that does not validate is a corrupt journal, reported with its line.
"""

from __future__ import annotations

import time
from enum import StrEnum
from typing import Annotated, Any, Literal

from pydantic import Field, TypeAdapter

from schemas.base import Wire
from schemas.criteria import CollectionCriterion, ResetCriterion
from schemas.memory import Correction
from schemas.run import AlertInfo, EpisodeResult, PhaseKind, Plan, RunCreate
from schemas.verification import Verdict

__all__ = [
    "ENTRY",
    "Alert",
    "AttemptStarted",
    "Executed",
    "FeedbackApplied",
    "HumanTime",
    "HumanWork",
    "InfrastructureAlert",
    "InfrastructureCleared",
    "JournalEntry",
    "Paused",
    "PlanConfirmed",
    "PlanReady",
    "ReadBack",
    "ReadBackDeclined",
    "Resumed",
    "RunAborted",
    "RunCreated",
    "RunDone",
    "VerdictRecorded",
]


class _Entry(Wire):
    t_ns: int = Field(default_factory=time.time_ns)


class _PhaseEntry(_Entry):
    phase: PhaseKind
    k: int = Field(ge=0)


class RunCreated(_Entry):
    kind: Literal["run_created"] = "run_created"
    run_id: str
    create: RunCreate


class PlanReady(_Entry):
    kind: Literal["plan_ready"] = "plan_ready"
    plan: Plan


class PlanConfirmed(_Entry):
    kind: Literal["plan_confirmed"] = "plan_confirmed"
    plan: Plan


class AttemptStarted(_PhaseEntry):
    """An attempt began, with the round's criteria (memory applied) in force."""

    kind: Literal["attempt_started"] = "attempt_started"
    attempt: int = Field(ge=1)
    applied: list[str] | None = None  # memory entries applied this round
    one_shot_used: bool = False  # the pending one-shot fixes were consumed
    verify_only: bool | None = None  # set: the attempt only verifies (a person did it)
    retry_limit: int | None = None
    collection: CollectionCriterion | None = None
    reset: ResetCriterion | None = None


class Executed(_PhaseEntry):
    """The attempt's command ran (or failed to); verification follows."""

    kind: Literal["executed"] = "executed"
    attempt: int = Field(ge=1)
    error: str | None = None


class VerdictRecorded(_PhaseEntry):
    """The attempt's verdict; a collection attempt's episode with its labels."""

    kind: Literal["verdict"] = "verdict"
    attempt: int = Field(ge=1)
    verdict: Verdict
    episode: EpisodeResult | None = None
    cell_fault: bool = False  # a physics fault cut it short: infrastructure, not the routine
    collected: bool = False  # an unverified collector's attempt that counts as collected
    timing: dict[str, float] = Field(default_factory=dict)  # command_s, verify_s, robot_s, ...


class Alert(_PhaseEntry):
    kind: Literal["alert"] = "alert"
    alert: AlertInfo


class FeedbackApplied(_PhaseEntry):
    """The operator's answer to the ALERT, as understood; the phase resumes afresh."""

    kind: Literal["feedback"] = "feedback"
    utterance: str = ""
    confirmed_by: str | None = None  # the "yes" that confirmed a read-back reading
    correction: Correction | None = None
    one_shot: list[dict[str, Any]] = Field(default_factory=list)  # applied to the next round
    collection_criterion: CollectionCriterion | None = None  # edited directly
    reset_criterion: ResetCriterion | None = None
    rejudge: list[str] = Field(default_factory=list)  # episodes to re-judge offline
    verify_only: bool = False  # a person did the reset: check it, do not redo it


class InfrastructureAlert(_PhaseEntry):
    """The cell itself needs a person before phase ``phase`` of episode ``k`` may start (a
    full disk): no attempt is spent, no sentence is asked for, and the run goes on by itself
    once it is fixed (:class:`InfrastructureCleared`)."""

    kind: Literal["infrastructure_alert"] = "infrastructure_alert"
    alert: AlertInfo


class InfrastructureCleared(_Entry):
    """What the open infrastructure ALERT waited for is fixed: the run goes on."""

    kind: Literal["infrastructure_cleared"] = "infrastructure_cleared"


class ReadBack(_PhaseEntry):
    """The parser was unsure: its reading was read back to the operator, awaiting yes / no."""

    kind: Literal["read_back"] = "read_back"
    utterance: str
    correction: Correction


class ReadBackDeclined(_PhaseEntry):
    kind: Literal["read_back_declined"] = "read_back_declined"


class HumanWork(StrEnum):
    """What the operator's time was spent on (the summary's TpHM counts each)."""

    plan_confirmation = "plan_confirmation"
    language = "language"
    physical = "physical"
    teleoperation = "teleoperation"


class HumanTime(_Entry):
    """Operator time spent on one interaction."""

    kind: Literal["human"] = "human"
    what: HumanWork
    duration_s: float = Field(ge=0)


class Paused(_Entry):
    kind: Literal["paused"] = "paused"


class Resumed(_Entry):
    kind: Literal["resumed"] = "resumed"


class RunDone(_Entry):
    kind: Literal["run_done"] = "run_done"


class RunAborted(_Entry):
    kind: Literal["run_aborted"] = "run_aborted"
    reason: str = ""


JournalEntry = Annotated[
    RunCreated
    | PlanReady
    | PlanConfirmed
    | AttemptStarted
    | Executed
    | VerdictRecorded
    | Alert
    | InfrastructureAlert
    | InfrastructureCleared
    | FeedbackApplied
    | ReadBack
    | ReadBackDeclined
    | HumanTime
    | Paused
    | Resumed
    | RunDone
    | RunAborted,
    Field(discriminator="kind"),
]
ENTRY: TypeAdapter[JournalEntry] = TypeAdapter(JournalEntry)
