"""The run's state machine, pure: journal entries in, the next command out; no bus, no I/O."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from schemas.base import Header
from schemas.health import StorageHealth
from schemas.journal import JournalEntry
from schemas.run import AlertInfo, PhaseKind, RunCreate, RunPhase
from schemas.sim import Arm
from services.orchestrator.machine import (
    Attempt,
    AwaitConfirm,
    AwaitFeedback,
    AwaitRoom,
    CollectEpisode,
    Finish,
    MakePlan,
    RaiseAlert,
    RaiseInfrastructureAlert,
    Runner,
    WaitUnpaused,
    next_command,
    retry_alert,
    room_alert,
    room_problem,
    runner,
    step,
)
from z2s.embedded_planner import Observation, embedded_plan
from z2s.journal import FREE_CELL_FAULTS, RunRecord, parse_entry, replay

pytestmark = pytest.mark.unit

C, R = PhaseKind.collect, PhaseKind.reset


class Run:
    """A run fed journal entries by hand, the way the adapter journals them."""

    def __init__(self, **create: Any) -> None:
        first = {
            "t_ns": 1,
            "kind": "run_created",
            "run_id": "r1",
            "create": RunCreate(**create).model_dump(mode="json"),
        }
        self.entries: list[JournalEntry] = [parse_entry(first)]
        self.rec: RunRecord = replay(self.entries, Path("/nonexistent/r1"))
        self.t = 1

    def feed(self, kind: str, room: str | None = None, **data: Any) -> object:
        self.t += 1
        entry = parse_entry({"t_ns": self.t, "kind": kind, **data})
        return self.add(entry, room)

    def add(self, entry: JournalEntry, room: str | None = None) -> object:
        self.entries.append(entry)
        self.rec, cmd = step(self.rec, entry, room)
        return cmd

    def plan_and_confirm(self) -> object:
        T = {}
        for arm, y in ((Arm.left, 0.3), (Arm.right, -0.3)):
            m = np.eye(4)
            m[:3, 3] = (0, y, 0.15)
            T[arm] = m
        obs = Observation("basket", ["banana"], {"banana": (0.3, 0.2)}, {"basket": (0.3, 0.0)}, T)
        plan = embedded_plan("tidy up", obs).model_dump(mode="json")
        assert isinstance(self.feed("plan_ready", plan=plan), AwaitConfirm)
        return self.feed("plan_confirmed", plan=plan)

    def verdict(self, phase: PhaseKind, k: int, value: str, **extra: Any) -> object:
        attempt = self.rec.attempts_total.get((phase.value, k), 0) + 1
        self.feed("attempt_started", phase=phase.value, k=k, attempt=attempt)
        self.feed("executed", phase=phase.value, k=k, attempt=attempt)
        verdict = {"verdict": value, "justification": "j", "prompt": "p"}
        return self.feed(
            "verdict", phase=phase.value, k=k, attempt=attempt, verdict=verdict, **extra
        )

    def alert(self, phase: PhaseKind, k: int) -> object:
        info = AlertInfo(phase=phase, episode_index=k, attempts=3, reasons=[], raised_ns=self.t)
        return self.feed("alert", phase=phase.value, k=k, alert=info.model_dump(mode="json"))


def state(run: Run) -> RunPhase:
    return run.rec.state


def test_a_new_run_plans_then_waits_for_confirmation() -> None:
    run = Run()
    assert next_command(run.rec) == MakePlan()
    assert run.plan_and_confirm() == Attempt(C, 0, 1)
    auto = Run(auto_confirm=True)
    plan = run.rec.plan
    assert plan is not None
    assert auto.feed("plan_ready", plan=plan.model_dump(mode="json")) == AwaitConfirm(auto=True)


def test_collect_then_reset_then_next_episode_then_done() -> None:
    run = Run(target_episodes=2)
    run.plan_and_confirm()
    assert run.verdict(C, 0, "YES") == Attempt(R, 0, 1)
    assert run.verdict(R, 0, "YES") == Attempt(C, 1, 1)
    assert run.verdict(C, 1, "YES") == Attempt(R, 1, 1)
    assert run.verdict(R, 1, "YES") == Finish()
    assert run.feed("run_done") is None
    assert run.rec.state is RunPhase.done
    assert run.rec.episodes_done == 2


def test_state_changes_only_through_journal_entries() -> None:
    run = Run()
    run.plan_and_confirm()
    run.feed("attempt_started", phase="collect", k=0, attempt=1)
    assert state(run) is RunPhase.collect
    run.feed("executed", phase="collect", k=0, attempt=1)
    assert state(run) is RunPhase.verify
    episode = {"verdict": "NO", "justification": "j", "prompt": "p"}
    run.feed("verdict", phase="collect", k=0, attempt=1, verdict=episode)
    assert state(run) is RunPhase.verify  # no episode to record: nothing else changed it
    run.feed("attempt_started", phase="reset", k=0, attempt=1)
    run.feed("executed", phase="reset", k=0, attempt=1)
    assert state(run) is RunPhase.verify_reset


def test_alert_after_retry_budget_spent_and_feedback_gives_a_fresh_budget() -> None:
    run = Run(retry_limit=3)
    run.plan_and_confirm()
    assert run.verdict(C, 0, "NO") == Attempt(C, 0, 2)
    assert run.verdict(C, 0, "NO") == Attempt(C, 0, 3)
    assert run.verdict(C, 0, "NO") == RaiseAlert(C, 0)
    assert run.alert(C, 0) == AwaitFeedback(C, 0)
    assert run.rec.state is RunPhase.await_feedback
    # the attempt count goes on (episode ids stay unique); the budget starts afresh
    assert run.feed("feedback", phase="collect", k=0, utterance="be lenient") == Attempt(C, 0, 4)
    assert run.verdict(C, 0, "NO") == Attempt(C, 0, 5)


def test_an_alert_survives_a_restart() -> None:
    run = Run(retry_limit=1)
    run.plan_and_confirm()
    run.verdict(C, 0, "NO")
    run.alert(C, 0)
    assert next_command(run.rec) == AwaitFeedback(C, 0)
    restarted = replay(run.entries, Path("/nonexistent/r1"))  # a new orchestrator process
    assert next_command(restarted) == AwaitFeedback(C, 0)
    assert restarted.alerts == 1
    assert restarted.spent == run.rec.spent


def test_cell_faults_are_free_a_few_times_then_charged() -> None:
    run = Run(retry_limit=1)
    run.plan_and_confirm()
    for i in range(FREE_CELL_FAULTS):
        assert run.verdict(C, 0, "UNKNOWN", cell_fault=True) == Attempt(C, 0, i + 2)
    assert run.verdict(C, 0, "UNKNOWN", cell_fault=True) == RaiseAlert(C, 0)


def test_pause_holds_the_next_attempt_not_an_open_alert() -> None:
    run = Run(retry_limit=1)
    run.plan_and_confirm()
    assert run.feed("paused") == WaitUnpaused()
    assert run.feed("resumed") == Attempt(C, 0, 1)
    run.verdict(C, 0, "NO")
    run.alert(C, 0)
    assert run.feed("paused") == AwaitFeedback(C, 0)


def test_a_reset_done_by_hand_is_only_verified() -> None:
    run = Run(retry_limit=1)
    run.plan_and_confirm()
    run.verdict(C, 0, "YES")
    run.verdict(R, 0, "NO")
    run.alert(R, 0)
    cmd = run.feed("feedback", phase="reset", k=0, utterance="done", verify_only=True)
    assert cmd == Attempt(R, 0, 2, verify_only=True)
    run.feed("attempt_started", phase="reset", k=0, attempt=2, verify_only=True)
    assert not run.rec.verify_only  # used once


def test_a_registered_collector_gets_whole_episodes() -> None:
    run = Run(target_episodes=2, collector="scripted")
    assert run.plan_and_confirm() == CollectEpisode("scripted", 0)
    verdict = {"verdict": "UNKNOWN", "justification": "not verified", "prompt": ""}
    cmd = run.feed("verdict", phase="collect", k=0, attempt=1, verdict=verdict, collected=True)
    assert cmd == CollectEpisode("scripted", 1)
    run.feed("paused")
    assert next_command(run.rec) == WaitUnpaused()


def test_an_aborted_run_has_nothing_left_to_do() -> None:
    run = Run()
    run.plan_and_confirm()
    assert run.feed("run_aborted", reason="operator") is None


def test_a_full_disk_raises_an_infrastructure_alert_that_spends_no_attempt() -> None:
    run = Run(retry_limit=1)
    run.plan_and_confirm()
    full = "disk full: 3 MB free under /var (a run needs 64 MB)"
    assert next_command(run.rec, full) == RaiseInfrastructureAlert(C, 0, full)
    entry = room_alert(C, 0, full, now_ns=7)
    assert entry.alert.infrastructure
    assert entry.alert.attempts == 0
    assert entry.alert.reasons == [f"infrastructure: {full}"]
    cmd = run.add(entry)
    assert isinstance(cmd, AwaitRoom)
    assert cmd.alert == entry.alert
    assert run.rec.alerts == 0  # not an ALERT of the routine: no sentence is asked for
    restarted = replay(run.entries, Path("/nonexistent/r1"))
    assert isinstance(next_command(restarted), AwaitRoom)  # it survives a restart
    assert run.feed("infrastructure_cleared") == Attempt(C, 0, 1)  # the same attempt, unspent
    assert run.rec.spent.get(("collect", 0), 0) == 0


def test_a_full_disk_does_not_hold_an_open_alert_or_a_paused_run() -> None:
    run = Run(retry_limit=1)
    run.plan_and_confirm()
    assert run.feed("paused", room="disk full") == WaitUnpaused()
    run.feed("resumed")
    run.verdict(C, 0, "NO")
    assert next_command(run.rec, "disk full") == RaiseAlert(C, 0)


def _storage(free_mb: float, write_error: str | None = None) -> StorageHealth:
    header = Header(cell="cell0", source="recording")
    return StorageHealth(header=header, data_dir="/rec", free_mb=free_mb, write_error=write_error)


@pytest.mark.parametrize(
    ("free_mb", "health", "expected"),
    [
        (100.0, None, None),
        (10.0, None, "disk full: 10 MB free under /data (a run needs 64 MB)"),
        (
            100.0,
            _storage(free_mb=5.0),
            "disk full: the recorder has 5 MB free under /rec (a run needs 64 MB)",
        ),
        (100.0, _storage(free_mb=500.0, write_error="EIO"), "recording: EIO"),
        (100.0, _storage(free_mb=500.0), None),
    ],
    ids=["room", "own-disk-full", "recorder-disk-full", "recorder-write-error", "recorder-room"],
)
def test_room_problem_says_why_an_episode_cannot_be_recorded(
    free_mb: float, health: StorageHealth | None, expected: str | None
) -> None:
    assert room_problem(free_mb, "/data", health, need_mb=64.0) == expected


def test_the_policy_runs_the_collection_phase_only() -> None:
    policy = Run(collector="policy").rec
    assert runner(policy, C) is Runner.policy
    assert runner(policy, R) is Runner.motion
    assert runner(Run().rec, C) is Runner.motion


def test_an_alert_gives_the_reasons_of_the_last_retry_limit_verdicts() -> None:
    run = Run(retry_limit=2)
    run.plan_and_confirm()
    for why in ("first", "second"):
        attempt = run.rec.attempts_total.get(("collect", 0), 0) + 1
        verdict = {"verdict": "NO", "justification": why, "prompt": "p"}
        run.feed("verdict", phase="collect", k=0, attempt=attempt, verdict=verdict)
    run.feed("feedback", phase="collect", k=0, utterance="again")
    verdict = {"verdict": "NO", "justification": "third", "prompt": "p"}
    run.feed("verdict", phase="collect", k=0, attempt=3, verdict=verdict)
    entry = retry_alert(run.rec, C, 0, run.entries, now_ns=9)
    assert entry.alert.reasons == ["second", "third"]
    assert entry.alert.attempts == 1  # spent since the feedback
    assert entry.alert.raised_ns == 9
    assert not entry.alert.infrastructure
