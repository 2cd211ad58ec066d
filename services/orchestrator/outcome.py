"""What an attempt's outcome means: pure decisions, no bus, no clock.

The adapter runs a phase's command and asks the verifier; this module decides what came of it.
A cell that failed (a physics fault, a service the command needs, the recording of the episode)
gets an ``UNKNOWN`` verdict marked as an infrastructure error, never a verdict on a scene nobody
commanded to the end; a verdict maps to the episode's outcome label, the batch's task results
to its execution label. A correction that changes what the verifier is asked re-judges every
episode of the run offline.
"""

from __future__ import annotations

from dataclasses import dataclass

from schemas.criteria import CollectionCriterion, ResetCriterion, render_prompt
from schemas.manipulation import TaskBatchResult, TaskStatus
from schemas.memory import Correction, CorrectionKind, MemoryGroup
from schemas.run import EpisodeResult, ExecutionLabel, OutcomeLabel, episode_id
from schemas.verification import Verdict, VerdictValue
from z2s.journal import RunRecord

__all__ = [
    "INFRASTRUCTURE",
    "OUTCOME_LABEL",
    "CommandOutcome",
    "cell_failure",
    "confirmed_kind",
    "episode_result",
    "infrastructure_verdict",
    "recording_failure",
    "rejudges",
]

INFRASTRUCTURE = (
    "infrastructure"  # the prefix of every reason that is the cell's, not the routine's
)

# the outcome label a verdict gives an episode
OUTCOME_LABEL: dict[VerdictValue, OutcomeLabel] = {
    VerdictValue.yes: OutcomeLabel.success,
    VerdictValue.no: OutcomeLabel.failure,
    VerdictValue.unknown: OutcomeLabel.unknown,
}


@dataclass(frozen=True, slots=True)
class CommandOutcome:
    """One phase command: the batch result (None when the command never ran), the
    infrastructure error that stopped it, and the cell's seconds it took (settling included)."""

    batch: TaskBatchResult | None
    error: str | None
    robot_s: float


def cell_failure(out: CommandOutcome) -> str | None:
    """Why the cell (its physics, or a service the command needs) rather than the routine cut
    the command short; None when the command ran to its end."""
    results = out.batch.results if out.batch is not None else []
    fault = next((r for r in results if r.status is TaskStatus.fault), None)
    if fault is not None:
        return f"{fault.reason} (scene restored)"
    return out.error


def recording_failure(rec: RunRecord, k: int, attempt: int, failed: set[str], why: str) -> str:
    """Why collection attempt ``attempt`` of episode ``k`` has no usable recording ("" when it
    has one); ``failed`` are the episode ids the recorder reports broken, ``why`` its error."""
    if episode_id(rec.run_id, k, attempt) not in failed:
        return ""
    return why or "the episode's recording broke off"


def infrastructure_verdict(
    criterion: CollectionCriterion | ResetCriterion, why: str, where: str = ""
) -> Verdict:
    """The UNKNOWN verdict of an attempt the cell failed: free a few times over, not a failure
    of the routine (``where``: which part of the cell, e.g. ``recording``)."""
    if where:
        why = f"{INFRASTRUCTURE}: {where}: {why}"
    elif not why.startswith(INFRASTRUCTURE):
        why = f"{INFRASTRUCTURE}: {why}"
    return Verdict(
        verdict=VerdictValue.unknown,
        prompt=render_prompt(criterion),
        justification=why,
        infrastructure_error=True,
    )


def episode_result(
    rec: RunRecord,
    k: int,
    attempt: int,
    out: CommandOutcome,
    verdict: Verdict,
    started_ns: int,
    ended_ns: int,
) -> EpisodeResult:
    """The labelled episode of one collection attempt: the execution label from the batch's
    task results, the outcome label from the verdict (:data:`OUTCOME_LABEL`)."""
    failed = None
    detail = out.error or ""
    if out.batch is not None:
        bad = [r for r in out.batch.results if r.status is not TaskStatus.completed]
        if bad:
            failed = bad[0].failed_phase
            detail = "; ".join(f"{r.task.text_prompt}: {r.failed_phase}: {r.reason}" for r in bad)
    elif out.error:
        failed = "command"
    assert rec.collection_criterion is not None
    return EpisodeResult(
        episode_id=episode_id(rec.run_id, k, attempt),
        run_id=rec.run_id,
        episode_index=k,
        attempt=attempt,
        execution_label=ExecutionLabel.failed if failed else ExecutionLabel.completed,
        failed_phase=failed,
        execution_detail=detail,
        outcome_label=OUTCOME_LABEL[verdict.verdict],
        verdict=verdict,
        criterion=rec.collection_criterion,
        rules_applied=list(rec.rules_applied),
        counted=verdict.passed,
        started_ns=started_ns,
        ended_ns=ended_ns,
    )


def rejudges(correction: Correction) -> bool:
    """Whether a stored correction changes what the verifier is asked, so that the run's
    episodes are re-judged offline under it: a new verification rule, or any edit of a rule."""
    groups = {e.group for e in correction.entries}
    return MemoryGroup.verification_prompts in groups or bool(correction.edits)


def confirmed_kind(c: Correction) -> CorrectionKind:
    """The kind a reading read back becomes once the operator confirms it."""
    return CorrectionKind.one_shot if c.one_shot and not c.entries else CorrectionKind.persistent
