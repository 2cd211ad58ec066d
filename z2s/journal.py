"""The durable run journal: one JSON line per step, fsynced before the step counts.

Killing the orchestrator at any point and starting it again replays the journal into a
:class:`RunRecord` and the run resumes from its last durable step: a collection attempt whose
verdict was journaled is never run again (so no episode is counted twice), an attempt that was
interrupted before its verdict is run again (so none is lost), and the attempts already spent
on the interrupted phase still count against its retry budget. A torn last line (a kill during
the write) is ignored.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from schemas.criteria import CollectionCriterion, ResetCriterion
from schemas.run import AlertInfo, EpisodeResult, PhaseKind, Plan, RunCreate, RunPhase

__all__ = ["FREE_CELL_FAULTS", "Journal", "RunRecord", "apply", "replay"]

FREE_CELL_FAULTS = 3


class Journal:
    def __init__(self, path: Path) -> None:
        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)

    def append(self, kind: str, **data: Any) -> dict[str, Any]:
        entry = {"t_ns": time.time_ns(), "kind": kind, **data}
        line = json.dumps(entry, separators=(",", ":")) + "\n"
        with self.path.open("a", encoding="utf-8") as f:
            f.write(line)
            f.flush()
            os.fsync(f.fileno())
        return entry

    def entries(self) -> list[dict[str, Any]]:
        if not self.path.exists():
            return []
        out = []
        for line in self.path.read_text(encoding="utf-8").splitlines():
            try:
                out.append(json.loads(line))
            except json.JSONDecodeError:
                break  # a torn write at the end: everything before it stands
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
    retry_limit: int = 3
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
    human: list[tuple[str, float]] = field(default_factory=list)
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
    message: str = ""

    @property
    def episodes_done(self) -> int:
        return sum(1 for p, _ in self.passed if p == PhaseKind.collect.value)

    @property
    def finished(self) -> bool:
        return self.state in (RunPhase.done, RunPhase.aborted)


def replay(entries: list[dict[str, Any]], folder: Path) -> RunRecord:
    if not entries or entries[0]["kind"] != "run_created":
        raise ValueError(f"{folder}: journal does not start with run_created")
    first = entries[0]
    create = RunCreate.model_validate(first["create"])
    rec = RunRecord(
        run_id=first["run_id"],
        create=create,
        folder=folder,
        created_ns=first["t_ns"],
        retry_limit=create.retry_limit,
    )
    for e in entries[1:]:
        apply(rec, e)
    return rec


def apply(rec: RunRecord, e: dict[str, Any]) -> None:
    """Fold one journal entry into the record: the only place run state changes."""
    kind = e["kind"]
    key = (e.get("phase", ""), int(e.get("k", -1)))
    match kind:
        case "plan_ready":
            rec.plan = Plan.model_validate(e["plan"])
            rec.plan_ready_ns = e["t_ns"]
            rec.state = RunPhase.await_confirm
        case "plan_confirmed":
            rec.plan = Plan.model_validate(e["plan"])
            rec.collection_criterion = rec.base_collection = rec.plan.collection_criterion
            rec.reset_criterion = rec.base_reset = rec.plan.reset_criterion
            rec.confirmed = True
            rec.state = RunPhase.collect
        case "attempt_started":
            rec.state = RunPhase.collect if key[0] == "collect" else RunPhase.reset
            if e.get("collection"):  # the criteria in force for this round, memory applied
                rec.collection_criterion = CollectionCriterion.model_validate(e["collection"])
            if e.get("reset"):
                rec.reset_criterion = ResetCriterion.model_validate(e["reset"])
            if e.get("retry_limit"):
                rec.retry_limit = int(e["retry_limit"])
            if "applied" in e:
                rec.rules_applied = list(e["applied"])
            if e.get("one_shot_used"):
                rec.pending_one_shot = []
            if "verify_only" in e:
                rec.verify_only = False
        case "executed":  # the command ran; the verifier judges next
            rec.state = RunPhase.verify if key[0] == "collect" else RunPhase.verify_reset
        case "verdict":
            if key[0] == "collect" and e.get("episode"):
                rec.state = RunPhase.record
            if e.get("cell_fault"):  # an infrastructure problem: free, a few times over
                rec.cell_faults[key] = rec.cell_faults.get(key, 0) + 1
            free = e.get("cell_fault") and rec.cell_faults[key] <= FREE_CELL_FAULTS
            rec.spent[key] = rec.spent.get(key, 0) + (0 if free else 1)
            rec.attempts_total[key] = rec.attempts_total.get(key, 0) + 1
            if e.get("episode"):
                rec.episodes.append(EpisodeResult.model_validate(e["episode"]))
            rec.robot_time_s += float(e.get("timing", {}).get("robot_s", 0.0))
            if e["verdict"]["verdict"] == "YES" or e.get("collected"):
                rec.passed.add(key)  # collected: an unverified collector's one attempt
        case "alert":
            rec.alert = AlertInfo.model_validate(e["alert"])
            rec.alerts += 1
            rec.state = RunPhase.await_feedback
        case "feedback":
            rec.alert = None
            rec.spent[key] = 0  # the phase resumes with a fresh retry budget
            if e.get("collection_criterion"):
                rec.collection_criterion = rec.base_collection = CollectionCriterion.model_validate(
                    e["collection_criterion"]
                )
            if e.get("reset_criterion"):
                rec.reset_criterion = rec.base_reset = ResetCriterion.model_validate(
                    e["reset_criterion"]
                )
            rec.pending_one_shot.extend(e.get("one_shot", []))
            if e.get("retry_limit"):
                rec.retry_limit = int(e["retry_limit"])
            rec.rejudge_queue.extend(e.get("rejudge", []))
            rec.verify_only = bool(e.get("verify_only", False))
            rec.state = RunPhase.collect if key[0] == "collect" else RunPhase.reset
        case "human":
            rec.human.append((e["what"], float(e["duration_s"])))
        case "paused":
            rec.paused = True
        case "resumed":
            rec.paused = False
        case "run_done":
            rec.state = RunPhase.done
            rec.ended_ns = e["t_ns"]
        case "run_aborted":
            rec.state = RunPhase.aborted
            rec.ended_ns = e["t_ns"]
            rec.message = e.get("reason", "")
