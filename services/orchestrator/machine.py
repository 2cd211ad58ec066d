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

Besides "what comes next", the machine owns the run's other decisions: which service runs a
phase (:func:`runner`), when the cell itself needs a person (a full disk, :func:`room_problem`:
an infrastructure ALERT that spends no attempt and resumes by itself), what an ALERT says
(:func:`retry_alert`, :func:`room_alert`). What an attempt's outcome means is
:mod:`services.orchestrator.outcome`.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from enum import StrEnum

from schemas.health import StorageHealth
from schemas.journal import Alert, InfrastructureAlert, JournalEntry, VerdictRecorded
from schemas.run import AlertInfo, Collector, PhaseKind, RunPhase
from z2s.journal import RunRecord, apply

__all__ = [
    "VERIFIED",
    "Attempt",
    "AwaitConfirm",
    "AwaitFeedback",
    "AwaitRoom",
    "CollectEpisode",
    "Command",
    "Finish",
    "MakePlan",
    "RaiseAlert",
    "RaiseInfrastructureAlert",
    "Runner",
    "WaitUnpaused",
    "alert_site",
    "next_command",
    "retry_alert",
    "room_alert",
    "room_problem",
    "runner",
    "step",
]

VERIFIED = frozenset(c.value for c in Collector)  # collectors of the verified loop


class Runner(StrEnum):
    """Which service runs a phase's tasks."""

    motion = "motion"  # the cell's scripted routine (grasp planning, IK, the phase chain)
    policy = "policy"  # the learned policy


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
class RaiseInfrastructureAlert:
    """The cell itself needs a person before the phase may start (``problem``): journal an
    infrastructure ALERT (no attempt spent) and notify."""

    phase: PhaseKind
    k: int
    problem: str


@dataclass(frozen=True, slots=True)
class AwaitRoom:
    """An infrastructure ALERT is open: wait until what it needs is fixed, then clear it."""

    alert: AlertInfo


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
    | RaiseInfrastructureAlert
    | AwaitRoom
    | AwaitFeedback
    | CollectEpisode
    | Finish
)


def next_command(rec: RunRecord, room: str | None = None) -> Command | None:
    """What the run needs next; None once it has ended (DONE or ABORTED). ``room``: why the
    cell cannot record an episode now (:func:`room_problem`), None when it can."""
    if rec.finished:
        return None
    if rec.plan is None:
        return MakePlan()
    if not rec.confirmed:
        return AwaitConfirm(auto=rec.create.auto_confirm)
    if rec.state is RunPhase.await_feedback and rec.alert is not None:
        return AwaitFeedback(rec.alert.phase, rec.alert.episode_index)
    if rec.infrastructure_alert is not None:
        return AwaitRoom(rec.infrastructure_alert)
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
            if room is not None:
                return RaiseInfrastructureAlert(phase, k, room)
            return Attempt(
                phase,
                k,
                attempt=rec.attempts_total.get(key, 0) + 1,
                verify_only=rec.verify_only and phase is PhaseKind.reset,
            )
    return Finish()


def step(
    rec: RunRecord, entry: JournalEntry, room: str | None = None
) -> tuple[RunRecord, Command | None]:
    """Fold one journal entry into the state and say what comes next."""
    apply(rec, entry)
    return rec, next_command(rec, room)


def runner(rec: RunRecord, phase: PhaseKind) -> Runner:
    """The policy replaces the collection routine only; resets stay scripted."""
    if rec.create.collector == Collector.policy and phase is PhaseKind.collect:
        return Runner.policy
    return Runner.motion


def retry_alert(
    rec: RunRecord, phase: PhaseKind, k: int, entries: Iterable[JournalEntry], now_ns: int
) -> Alert:
    """The ALERT of a phase out of retries: the reasons of its last ``retry_limit`` verdicts."""
    reasons = [
        e.verdict.justification
        for e in entries
        if isinstance(e, VerdictRecorded) and e.phase is phase and e.k == k
    ]
    info = AlertInfo(
        phase=phase,
        episode_index=k,
        attempts=rec.spent.get((phase.value, k), 0),
        reasons=reasons[-rec.retry_limit :],
        raised_ns=now_ns,
    )
    return Alert(phase=phase, k=k, alert=info)


def room_alert(phase: PhaseKind, k: int, problem: str, now_ns: int) -> InfrastructureAlert:
    """The infrastructure ALERT of a cell that cannot record (no attempt is spent on it)."""
    info = AlertInfo(
        phase=phase,
        episode_index=k,
        attempts=0,
        reasons=[f"infrastructure: {problem}"],
        raised_ns=now_ns,
        infrastructure=True,
    )
    return InfrastructureAlert(phase=phase, k=k, alert=info)


def alert_site(rec: RunRecord, cmd: Command, phase: PhaseKind | None) -> tuple[PhaseKind, int]:
    """Where an infrastructure ALERT raised while carrying out ``cmd`` belongs: the command's
    own phase and episode, else the phase the run is at and the next episode."""
    match cmd:
        case Attempt() | RaiseAlert() | RaiseInfrastructureAlert() | AwaitFeedback():
            return cmd.phase, cmd.k
        case CollectEpisode():
            return PhaseKind.collect, cmd.k
    return phase or PhaseKind.collect, rec.episodes_done


def room_problem(
    free_mb: float, data_dir: str, health: StorageHealth | None, need_mb: float
) -> str | None:
    """Why an episode cannot be recorded now, or None: less than ``need_mb`` free under the
    orchestrator's ``data_dir`` (``free_mb``) or the recorder's, or a recorder write error."""
    if free_mb < need_mb:
        return f"disk full: {free_mb:.0f} MB free under {data_dir} (a run needs {need_mb:.0f} MB)"
    if health is not None and health.write_error:
        return f"recording: {health.write_error}"
    if health is not None and health.free_mb < need_mb:
        return (
            f"disk full: the recorder has {health.free_mb:.0f} MB free under {health.data_dir}"
            f" (a run needs {need_mb:.0f} MB)"
        )
    return None
