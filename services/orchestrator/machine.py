"""The run as a pure state machine: ``(state, event) -> (state, command)``.

The state is a :class:`~z2s.journal.RunRecord`; an event is one journal entry, folded in by
:func:`~z2s.journal.apply` (the only place run state changes); the command is what the run
needs done next, decided by :func:`next_command` from the state alone. The bus adapter
(:mod:`services.orchestrator.service`) executes a command, journals what happened, and asks
again, so a restarted orchestrator that replays the journal resumes with the same command.

The report's Algorithm 1: PLANNING -> AWAIT_CONFIRM -> (COLLECT -> VERIFY) x <= N -> RECORD ->
(RESET -> VERIFY_RESET) x <= N -> next episode; a phase whose retry budget is spent -> ALERT ->
AWAIT_FEEDBACK -> the phase resumes with a fresh budget; DONE / ABORTED end a run. A run
whose collector is not the verified loop hands each episode to that collector.
"""

from __future__ import annotations

from dataclasses import dataclass

from schemas.journal import JournalEntry
from schemas.run import PhaseKind, RunPhase
from z2s.journal import RunRecord, apply

__all__ = [
    "VERIFIED",
    "Attempt",
    "AwaitConfirm",
    "AwaitFeedback",
    "CollectEpisode",
    "Command",
    "Finish",
    "MakePlan",
    "RaiseAlert",
    "WaitUnpaused",
    "next_command",
    "step",
]

VERIFIED = ("zero2skill", "policy")  # collectors that run inside the verified loop


@dataclass(frozen=True, slots=True)
class MakePlan:
    """Look at the scene and write the plan."""


@dataclass(frozen=True, slots=True)
class AwaitConfirm:
    """Wait for the operator to confirm the plan (``auto``: confirm it at once)."""

    auto: bool


@dataclass(frozen=True, slots=True)
class WaitUnpaused:
    """The run is paused: start nothing until it is resumed."""


@dataclass(frozen=True, slots=True)
class Attempt:
    """One attempt of ``phase`` for episode ``k``: command, verify, journal the verdict.
    ``verify_only``: a person did the reset by hand, so only check it."""

    phase: PhaseKind
    k: int
    attempt: int
    verify_only: bool = False


@dataclass(frozen=True, slots=True)
class RaiseAlert:
    """The phase spent its retry budget: halt, raise the ALERT, notify the operator."""

    phase: PhaseKind
    k: int


@dataclass(frozen=True, slots=True)
class AwaitFeedback:
    """An ALERT is open: wait for the operator's answer."""

    phase: PhaseKind
    k: int


@dataclass(frozen=True, slots=True)
class CollectEpisode:
    """Episode ``k`` belongs to a registered collector outside the verified loop."""

    collector: str
    k: int


@dataclass(frozen=True, slots=True)
class Finish:
    """Every target episode is collected: close the run."""


Command = (
    MakePlan
    | AwaitConfirm
    | WaitUnpaused
    | Attempt
    | RaiseAlert
    | AwaitFeedback
    | CollectEpisode
    | Finish
)


def next_command(rec: RunRecord) -> Command | None:
    """What the run needs next; None once it has ended (DONE or ABORTED)."""
    if rec.finished:
        return None
    if rec.plan is None:
        return MakePlan()
    if not rec.confirmed:
        return AwaitConfirm(auto=rec.create.auto_confirm)
    if rec.state is RunPhase.await_feedback and rec.alert is not None:
        return AwaitFeedback(rec.alert.phase, rec.alert.episode_index)
    collector = rec.create.collector
    for k in range(rec.create.target_episodes):
        if collector not in VERIFIED:
            if (PhaseKind.collect.value, k) in rec.passed:
                continue
            return WaitUnpaused() if rec.paused else CollectEpisode(collector, k)
        for phase in (PhaseKind.collect, PhaseKind.reset):
            key = (phase.value, k)
            if key in rec.passed:
                continue
            if rec.spent.get(key, 0) >= rec.retry_limit:
                return RaiseAlert(phase, k)
            if rec.paused:
                return WaitUnpaused()
            return Attempt(
                phase,
                k,
                attempt=rec.attempts_total.get(key, 0) + 1,
                verify_only=rec.verify_only and phase is PhaseKind.reset,
            )
    return Finish()


def step(rec: RunRecord, entry: JournalEntry) -> tuple[RunRecord, Command | None]:
    """Fold one journal entry into the state and say what comes next."""
    apply(rec, entry)
    return rec, next_command(rec)
