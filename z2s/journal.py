"""The durable run journal: one JSON line per step, fsynced before the step counts.

Entries are the typed union of :mod:`schemas.journal`, validated when written and when read.
Killing the orchestrator at any point and starting it again replays the journal into a
:class:`RunRecord` and the run resumes from its last durable step: a collection attempt whose
verdict was journaled is never run again (so no episode is counted twice), an attempt that was
interrupted before its verdict is run again (so none is lost), and the attempts already spent
on the interrupted phase still count against its retry budget. A torn last line (a kill during
the write) is ignored; a line that is whole but not a valid entry is a :class:`JournalError`
naming the file and line.
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from schemas.criteria import CollectionCriterion, ResetCriterion
from schemas.journal import (
    ENTRY,
    Alert,
    AttemptStarted,
    Executed,
    FeedbackApplied,
    HumanTime,
    HumanWork,
    InfrastructureAlert,
    InfrastructureCleared,
    JournalEntry,
    Paused,
    PlanConfirmed,
    PlanReady,
    ReadBack,
    ReadBackDeclined,
    Resumed,
    RunAborted,
    RunCreated,
    RunDone,
    VerdictRecorded,
)
from schemas.memory import Correction
from schemas.retry import RETRY_LIMIT_DEFAULT
from schemas.run import AlertInfo, EpisodeResult, PhaseKind, Plan, RunCreate, RunPhase

__all__ = [
    "FREE_CELL_FAULTS",
    "Journal",
    "JournalError",
    "JournalWriteError",
    "RunRecord",
    "apply",
    "parse_entry",
    "replay",
]

FREE_CELL_FAULTS = 3


class JournalError(ValueError):
    """A journal line that is not a valid entry (the message names the file and line)."""


class JournalWriteError(OSError):
    """An entry that could not be written (a full disk); the journal is as it was before."""


def parse_entry(raw: dict[str, Any]) -> JournalEntry:
    """One entry from its JSON form (``t_ns`` defaults to now)."""
    return ENTRY.validate_python({"t_ns": time.time_ns(), **raw})


class Journal:
    def __init__(self, path: Path) -> None:
        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)

    def append(self, entry: JournalEntry) -> JournalEntry:
        """Write one entry, validated as it will be read; it counts once this returns
        (fsynced)."""
        kind = entry.kind
        text = entry.model_dump_json(exclude_none=True)
        try:
            ENTRY.validate_json(text)  # what a reader gets back (an edit by model_copy included)
        except ValidationError as exc:
            raise JournalError(f"not a valid {kind!r} journal entry: {exc}") from exc
        line = (text + "\n").encode()
        fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        try:
            size = os.fstat(fd).st_size
            try:
                view = memoryview(line)
                while view:
                    view = view[os.write(fd, view) :]
                os.fsync(fd)
            except OSError as exc:  # a full disk: take back the torn line, count nothing
                with contextlib.suppress(OSError):
                    os.ftruncate(fd, size)
                cause = "disk full" if exc.errno == errno.ENOSPC else "journal write failed"
                raise JournalWriteError(
                    f"{cause}: {kind} not written to {self.path}: {exc.strerror or exc}"
                ) from exc
        finally:
            os.close(fd)
        return entry

    def entries(self) -> list[JournalEntry]:
        if not self.path.exists():
            return []
        out = []
        lines = self.path.read_text(encoding="utf-8").splitlines()
        for i, line in enumerate(lines, 1):
            try:
                raw = json.loads(line)
            except json.JSONDecodeError:
                if i == len(lines):
                    break  # a torn write at the end: everything before it stands
                raise JournalError(f"{self.path}:{i}: not JSON") from None
            try:
                out.append(ENTRY.validate_python(raw))
            except ValidationError as exc:
                raise JournalError(f"{self.path}:{i}: {exc.errors()[0]['msg']}") from exc
        return out


@dataclass
class RunRecord:
    run_id: str
    create: RunCreate
    folder: Path
    created_ns: int
    state: RunPhase = RunPhase.planning
    plan: Plan | None = None
    plan_ready_ns: int = 0
    confirmed: bool = False
    collection_criterion: CollectionCriterion | None = None
    reset_criterion: ResetCriterion | None = None
    retry_limit: int = RETRY_LIMIT_DEFAULT
    passed: set[tuple[str, int]] = field(default_factory=set)
    # verdicts since the last feedback, per (phase, k): the spent retry budget
    spent: dict[tuple[str, int], int] = field(default_factory=dict)
    # attempts cut short by a cell (physics) fault, per (phase, k): not charged to the budget
    # up to FREE_CELL_FAULTS times, so a fault that keeps recurring still ends in an ALERT
    cell_faults: dict[tuple[str, int], int] = field(default_factory=dict)
    attempts_total: dict[tuple[str, int], int] = field(default_factory=dict)
    episodes: list[EpisodeResult] = field(default_factory=list)
    alert: AlertInfo | None = None
    alerts: int = 0
    # an open infrastructure ALERT (a full disk): the run waits, spending nothing, until cleared
    infrastructure_alert: AlertInfo | None = None
    human: list[tuple[HumanWork, float]] = field(default_factory=list)
    rules_applied: list[str] = field(default_factory=list)  # in force at the latest round
    # the criteria as planned and as edited directly by the operator; memory applies on top
    base_collection: CollectionCriterion | None = None
    base_reset: ResetCriterion | None = None
    pending_one_shot: list[dict[str, Any]] = field(default_factory=list)
    rejudge_queue: list[str] = field(default_factory=list)
    ended_ns: int = 0
    paused: bool = False
    verify_only: bool = False  # the next reset attempt only verifies (a person reset by hand)
    robot_time_s: float = 0.0  # commanded arm time (sim seconds in sim) over all attempts
    # a reading the parser was unsure of, read back to the operator and awaiting yes / no
    read_back: Correction | None = None
    read_back_utterance: str = ""
    message: str = ""

    @property
    def episodes_done(self) -> int:
        return sum(1 for p, _ in self.passed if p == PhaseKind.collect.value)

    @property
    def finished(self) -> bool:
        return self.state in (RunPhase.done, RunPhase.aborted)


def replay(entries: list[JournalEntry], folder: Path) -> RunRecord:
    if not entries or not isinstance(entries[0], RunCreated):
        raise JournalError(f"{folder}: journal does not start with run_created")
    first = entries[0]
    rec = RunRecord(
        run_id=first.run_id,
        create=first.create,
        folder=folder,
        created_ns=first.t_ns,
        retry_limit=first.create.retry_limit,
    )
    for e in entries[1:]:
        apply(rec, e)
    return rec


def apply(rec: RunRecord, e: JournalEntry) -> None:
    """Fold one journal entry into the record: the only place run state changes."""
    match e:
        case PlanReady():
            rec.plan = e.plan
            rec.plan_ready_ns = e.t_ns
            rec.state = RunPhase.await_confirm
        case PlanConfirmed():
            rec.plan = e.plan
            rec.collection_criterion = rec.base_collection = e.plan.collection_criterion
            rec.reset_criterion = rec.base_reset = e.plan.reset_criterion
            rec.confirmed = True
            rec.state = RunPhase.collect
        case AttemptStarted():
            rec.state = RunPhase.collect if e.phase is PhaseKind.collect else RunPhase.reset
            if e.collection is not None:  # the criteria in force for this round, memory applied
                rec.collection_criterion = e.collection
            if e.reset is not None:
                rec.reset_criterion = e.reset
            if e.retry_limit:
                rec.retry_limit = e.retry_limit
            if e.applied is not None:
                rec.rules_applied = list(e.applied)
            if e.one_shot_used:
                rec.pending_one_shot = []
            if e.verify_only is not None:
                rec.verify_only = False
        case Executed():  # the command ran; the verifier judges next
            collect = e.phase is PhaseKind.collect
            rec.state = RunPhase.verify if collect else RunPhase.verify_reset
        case VerdictRecorded():
            key = (e.phase.value, e.k)
            if e.phase is PhaseKind.collect and e.episode is not None:
                rec.state = RunPhase.record
            if e.cell_fault:  # an infrastructure problem: free, a few times over
                rec.cell_faults[key] = rec.cell_faults.get(key, 0) + 1
            free = e.cell_fault and rec.cell_faults[key] <= FREE_CELL_FAULTS
            rec.spent[key] = rec.spent.get(key, 0) + (0 if free else 1)
            rec.attempts_total[key] = rec.attempts_total.get(key, 0) + 1
            if e.episode is not None:
                rec.episodes.append(e.episode)
            rec.robot_time_s += float(e.timing.get("robot_s", 0.0))
            if e.verdict.passed or e.collected:
                rec.passed.add(key)  # collected: an unverified collector's one attempt
        case Alert():
            rec.alert = e.alert
            rec.alerts += 1
            rec.state = RunPhase.await_feedback
        case FeedbackApplied():
            rec.alert = None
            rec.read_back, rec.read_back_utterance = None, ""
            rec.spent[(e.phase.value, e.k)] = 0  # the phase resumes with a fresh retry budget
            if e.collection_criterion is not None:
                rec.collection_criterion = rec.base_collection = e.collection_criterion
            if e.reset_criterion is not None:
                rec.reset_criterion = rec.base_reset = e.reset_criterion
            rec.pending_one_shot.extend(e.one_shot)
            rec.rejudge_queue.extend(e.rejudge)
            rec.verify_only = e.verify_only
            rec.state = RunPhase.collect if e.phase is PhaseKind.collect else RunPhase.reset
        case InfrastructureAlert():
            rec.infrastructure_alert = e.alert
        case InfrastructureCleared():
            rec.infrastructure_alert = None
        case ReadBack():
            rec.read_back = e.correction
            rec.read_back_utterance = e.utterance
        case ReadBackDeclined():
            rec.read_back, rec.read_back_utterance = None, ""
        case HumanTime():
            rec.human.append((e.what, e.duration_s))
        case Paused():
            rec.paused = True
        case Resumed():
            rec.paused = False
        case RunDone():
            rec.state = RunPhase.done
            rec.ended_ns = e.t_ns
        case RunAborted():
            rec.state = RunPhase.aborted
            rec.ended_ns = e.t_ns
            rec.message = e.reason
        case RunCreated():
            raise JournalError(f"{rec.folder}: a second run_created entry")
