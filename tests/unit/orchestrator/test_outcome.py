"""What an attempt's outcome means, pure: no bus, no clock."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from schemas.criteria import CollectionCriterion, ResetMode
from schemas.journal import RunCreated
from schemas.manipulation import PickPlaceTask, TaskBatchResult, TaskResult, TaskStatus
from schemas.memory import Correction, CorrectionKind, EntryEdit, NewEntry, Nudge, SettleTime
from schemas.run import ExecutionLabel, OutcomeLabel, Plan, RunCreate
from schemas.sim import Arm
from schemas.verification import Verdict, VerdictValue
from services.orchestrator.outcome import (
    CommandOutcome,
    cell_failure,
    confirmed_kind,
    episode_result,
    infrastructure_verdict,
    recording_failure,
    rejudges,
)
from z2s.embedded_planner import Observation, embedded_plan
from z2s.journal import RunRecord, replay

pytestmark = pytest.mark.unit

TASK = PickPlaceTask(
    text_prompt="banana", object="banana", arm=Arm.left, x_place_m=0.3, y_place_m=0
)
CRITERION = CollectionCriterion(objects=["banana"], container="basket")


def _result(status: TaskStatus, reason: str = "") -> TaskResult:
    failed = None if status is TaskStatus.completed else "grasp"
    return TaskResult(task=TASK, status=status, failed_phase=failed, reason=reason)


def _batch(*results: TaskResult) -> TaskBatchResult:
    done = sum(r.status is TaskStatus.completed for r in results)
    return TaskBatchResult(results=list(results), completed=done, wall_time_s=1.0)


def _plan() -> Plan:
    T = {}
    for arm, y in ((Arm.left, 0.3), (Arm.right, -0.3)):
        m = np.eye(4)
        m[:3, 3] = (0, y, 0.15)
        T[arm] = m
    obs = Observation("basket", ["banana"], {"banana": (0.3, 0.2)}, {"basket": (0.3, 0.0)}, T)
    return embedded_plan("tidy up", obs)


def _record() -> RunRecord:
    rec = replay([RunCreated(t_ns=1, run_id="r1", create=RunCreate())], Path("/nonexistent/r1"))
    rec.collection_criterion = _plan().collection_criterion
    rec.rules_applied = ["m-1"]
    return rec


def _verdict(v: VerdictValue) -> Verdict:
    return Verdict(verdict=v, prompt="p", justification="j")


@pytest.mark.parametrize(
    ("out", "expected"),
    [
        (CommandOutcome(_batch(_result(TaskStatus.completed)), None, 1.0), None),
        (CommandOutcome(_batch(_result(TaskStatus.failed, "slipped")), None, 1.0), None),
        (
            CommandOutcome(_batch(_result(TaskStatus.fault, "physics diverged")), None, 1.0),
            "physics diverged (scene restored)",
        ),
        (
            CommandOutcome(None, "infrastructure: motion timed out", 0.0),
            "infrastructure: motion timed out",
        ),
    ],
    ids=["completed", "routine-failed", "physics-fault", "service-error"],
)
def test_only_the_cell_failing_is_a_cell_failure(out: CommandOutcome, expected: str | None) -> None:
    assert cell_failure(out) == expected


def test_a_cell_failure_is_an_unknown_infrastructure_verdict() -> None:
    v = infrastructure_verdict(CRITERION, "physics diverged (scene restored)")
    assert v.verdict is VerdictValue.unknown
    assert v.infrastructure_error
    assert not v.passed
    assert v.justification == "infrastructure: physics diverged (scene restored)"
    assert v.prompt  # the criterion's prompt, as the verifier would have been asked
    already = infrastructure_verdict(CRITERION, "infrastructure: motion timed out")
    assert already.justification == "infrastructure: motion timed out"  # not said twice
    rec = infrastructure_verdict(CRITERION, "EIO", where="recording")
    assert rec.justification == "infrastructure: recording: EIO"


def test_a_broken_recording_is_named_by_the_recorder_or_said_plainly() -> None:
    rec = _record()
    mine = "r1-e000-a1"
    assert recording_failure(rec, 0, 1, set(), "") == ""
    assert recording_failure(rec, 0, 1, {mine}, "EIO") == "EIO"
    assert recording_failure(rec, 0, 1, {mine}, "") == "the episode's recording broke off"
    assert recording_failure(rec, 0, 2, {mine}, "EIO") == ""  # another attempt's


@pytest.mark.parametrize(
    ("verdict", "label"),
    [
        (VerdictValue.yes, OutcomeLabel.success),
        (VerdictValue.no, OutcomeLabel.failure),
        (VerdictValue.unknown, OutcomeLabel.unknown),
    ],
    ids=["yes", "no", "unknown"],
)
def test_the_verdict_gives_the_outcome_label(verdict: VerdictValue, label: OutcomeLabel) -> None:
    out = CommandOutcome(_batch(_result(TaskStatus.completed)), None, 1.0)
    ep = episode_result(_record(), 0, 1, out, _verdict(verdict), started_ns=5, ended_ns=9)
    assert ep.outcome_label is label
    assert ep.counted is (verdict is VerdictValue.yes)
    assert ep.execution_label is ExecutionLabel.completed
    assert (ep.episode_id, ep.rules_applied, ep.started_ns, ep.ended_ns) == (
        "r1-e000-a1",
        ["m-1"],
        5,
        9,
    )


def test_the_task_results_give_the_execution_label() -> None:
    rec = _record()
    failed = CommandOutcome(_batch(_result(TaskStatus.failed, "slipped")), None, 1.0)
    ep = episode_result(rec, 0, 1, failed, _verdict(VerdictValue.no), 0, 1)
    assert ep.execution_label is ExecutionLabel.failed
    assert (ep.failed_phase, ep.execution_detail) == ("grasp", "banana: grasp: slipped")
    never = CommandOutcome(None, "infrastructure: motion down", 0.0)
    ep = episode_result(rec, 0, 1, never, _verdict(VerdictValue.unknown), 0, 1)
    assert (ep.failed_phase, ep.execution_detail) == ("command", "infrastructure: motion down")


def _entry(group: str) -> NewEntry:
    return NewEntry(group=group, correction=SettleTime(seconds=1.0))


@pytest.mark.parametrize(
    ("correction", "expected"),
    [
        (
            Correction(kind=CorrectionKind.persistent, entries=[_entry("verification_prompts")]),
            True,
        ),
        (
            Correction(kind=CorrectionKind.persistent, edits=[EntryEdit(id="m-1", active=False)]),
            True,
        ),
        (Correction(kind=CorrectionKind.persistent, entries=[_entry("grasp_policies")]), False),
        (Correction(kind=CorrectionKind.persistent, entries=[_entry("my_own_group")]), False),
    ],
    ids=["verification-rule", "an-edit", "grasp-rule", "operator-group"],
)
def test_a_change_to_what_the_verifier_is_asked_rejudges(
    correction: Correction, expected: bool
) -> None:
    assert rejudges(correction) is expected


def test_a_confirmed_read_back_is_stored_unless_it_is_only_a_one_shot_fix() -> None:
    once = Correction(kind=CorrectionKind.read_back, one_shot=[Nudge(dx_m=0.01)])
    assert confirmed_kind(once) is CorrectionKind.one_shot
    rule = once.model_copy(update={"entries": [_entry("grasp_policies")]})
    assert confirmed_kind(rule) is CorrectionKind.persistent


def test_a_plan_that_scatters_exact_positions_cannot_be_confirmed() -> None:
    plan = _plan()
    assert plan.contradiction() is None
    scatter = plan.model_copy(update={"reset_scatter_m": 0.05})
    assert "contradict" in (scatter.contradiction() or "")
    relaxed = plan.reset_criterion.model_copy(update={"mode": ResetMode.all_outside})
    assert scatter.model_copy(update={"reset_criterion": relaxed}).contradiction() is None
