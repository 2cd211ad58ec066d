"""The run loop: ask the machine for the next command, carry it out, journal what happened.

Every decision is the pure core's (:mod:`services.orchestrator.machine`,
:mod:`services.orchestrator.outcome`); this module performs commands through
:class:`~services.orchestrator.calls.CellCalls`, journals typed entries through
:meth:`LiveRun.log` and publishes run events. A registered collector gets the same effects
through :class:`Lent`.
"""

from __future__ import annotations

import asyncio
import logging
import time
from typing import Any

from schemas.criteria import CollectionCriterion, ResetCriterion
from schemas.journal import (
    AttemptStarted,
    Executed,
    HumanTime,
    HumanWork,
    InfrastructureCleared,
    JournalEntry,
    PlanConfirmed,
    PlanReady,
    RunAborted,
    RunDone,
    VerdictRecorded,
)
from schemas.manipulation import PickPlaceTask
from schemas.run import EpisodeResult, PhaseKind, Plan, RunPhase
from schemas.verification import Verdict
from services.orchestrator.calls import CellCalls
from services.orchestrator.collectors import EpisodeCollector
from services.orchestrator.config import OrchestratorSettings
from services.orchestrator.hands import Hands
from services.orchestrator.live import LiveRun, RunEvents
from services.orchestrator.llm_planner import LLMPlanner
from services.orchestrator.machine import (
    Attempt,
    AwaitConfirm,
    AwaitFeedback,
    AwaitRoom,
    CollectEpisode,
    Command,
    Finish,
    MakePlan,
    RaiseAlert,
    RaiseInfrastructureAlert,
    WaitUnpaused,
    alert_site,
    next_command,
    retry_alert,
    room_alert,
    runner,
)
from services.orchestrator.outcome import (
    CommandOutcome,
    cell_failure,
    episode_result,
    infrastructure_verdict,
    recording_failure,
)
from z2s.embedded_planner import embedded_plan, save_plan
from z2s.journal import JournalWriteError, RunRecord
from z2s.summary import summarize

__all__ = ["Lent", "RunLoop"]

log = logging.getLogger("z2s.orchestrator")


class RunLoop:
    def __init__(
        self,
        settings: OrchestratorSettings,
        calls: CellCalls,
        events: RunEvents,
        hands: Hands,
        collectors: dict[str, EpisodeCollector],
    ) -> None:
        self.settings = settings
        self.calls = calls
        self.events = events
        self.hands = hands
        self.collectors = collectors

    async def run(self, run: LiveRun) -> None:
        rec = run.rec
        try:
            while missing := await self.calls.preflight():
                log.warning("run %s waits for preflight: %s", rec.run_id, missing)
                await asyncio.sleep(1.0)
            while (cmd := next_command(rec, self.calls.room_problem())) is not None:
                try:
                    await self._execute(run, cmd)
                except JournalWriteError as exc:
                    # nothing of the command was counted (the entry is not on disk): an
                    # infrastructure ALERT, then the journal's own next command (the same
                    # attempt, again) once there is room
                    log.error("run %s: %s", rec.run_id, exc)
                    phase, k = alert_site(rec, cmd, run.phase)
                    self._raise_room_alert(run, RaiseInfrastructureAlert(phase, k, str(exc)))
                    await asyncio.sleep(1.0)  # a write that fails with room to spare: not hot
        except asyncio.CancelledError:
            raise
        except Exception as exc:
            log.exception("run %s failed", rec.run_id)
            run.log(RunAborted(reason=f"orchestrator error: {exc}"))
            self.events.emit(rec, "state", f"aborted: {exc}")

    async def _execute(self, run: LiveRun, cmd: Command) -> None:
        """Carry out one command of the state machine; what happened is journaled."""
        rec = run.rec
        match cmd:
            case MakePlan():
                await self._plan(run)
            case AwaitConfirm(auto=True):
                assert rec.plan is not None
                self.confirm(run, rec.plan, None)
            case AwaitConfirm():
                await run.confirmed.wait()
            case WaitUnpaused():
                await run.unpaused.wait()
            case Attempt():
                await self._attempt(run, cmd)
            case RaiseAlert(phase=phase, k=k):
                # halt: journal the ALERT (once; the run then waits for the operator)
                run.log(retry_alert(rec, phase, k, run.journal.entries(), time.time_ns()))
            case RaiseInfrastructureAlert():
                self._raise_room_alert(run, cmd)
            case AwaitRoom():
                await self._await_room(run)
            case AwaitFeedback(phase=phase, k=k):
                await self._await_feedback(run, phase, k)
            case CollectEpisode(collector=name, k=k):
                run.phase = PhaseKind.collect
                await self.collectors[name].episode(Lent(self, run), k)
            case Finish():
                run.log(RunDone())
                summary = summarize(rec)
                (rec.folder / "summary.json").write_text(summary.model_dump_json(indent=2))
                self.events.emit(
                    rec, "summary", "run complete", summary=summary.model_dump(mode="json")
                )

    def confirm(self, run: LiveRun, plan: Plan, duration_s: float | None) -> None:
        """The operator confirmed ``plan`` (charged ``duration_s``, or the model's cost)."""
        cost = run.rec.create.human_time.plan_confirmation_s if duration_s is None else duration_s
        run.log(HumanTime(what=HumanWork.plan_confirmation, duration_s=cost))
        run.log(PlanConfirmed(plan=plan))
        save_plan(plan, run.rec.folder / "plan.yaml")
        run.confirmed.set()
        self.events.emit(run.rec, "state", "plan confirmed")

    async def _plan(self, run: LiveRun) -> None:
        rec = run.rec
        self.events.emit(rec, "state", "planning")
        obs = await self.calls.observe()
        plan, note = embedded_plan(rec.create.instruction, obs), "embedded planner"
        s = self.settings
        if s.planner == "llm" and s.planner_llm_base_url:
            planner = LLMPlanner(s.planner_llm_base_url, s.planner_llm_model, s.planner_llm_api_key)
            plan, note = await planner.plan(rec.create.instruction, obs)
            await planner.aclose()
        save_plan(plan, rec.folder / "plan.yaml")
        run.log(PlanReady(plan=plan))
        self.events.emit(rec, "plan", f"plan ready ({note}): {rec.folder / 'plan.yaml'}")

    @staticmethod
    def _criterion(rec: RunRecord, phase: PhaseKind) -> CollectionCriterion | ResetCriterion:
        c = rec.collection_criterion if phase is PhaseKind.collect else rec.reset_criterion
        assert c is not None
        return c

    async def _attempt(self, run: LiveRun, cmd: Attempt) -> None:
        """One attempt: the round's tasks (memory applied), the command, the verdict."""
        rec = run.rec
        phase, k, attempt = cmd.phase, cmd.k, cmd.attempt
        run.phase, run.attempt = phase, attempt
        rnd = await self.calls.round(rec, phase, k)
        run.log(
            AttemptStarted(
                phase=phase,
                k=k,
                attempt=attempt,
                applied=rnd.applied,
                one_shot_used=bool(rec.pending_one_shot),
                verify_only=cmd.verify_only,
                retry_limit=rnd.retry_limit,
                collection=rnd.collection,
                reset=rnd.reset,
            )
        )
        self.events.emit(
            rec,
            "attempt",
            f"{phase.value} {k + 1}/{rec.create.target_episodes} attempt {attempt}",
            phase=phase.value,
            k=k,
            attempt=attempt,
        )
        started = time.time_ns()
        t0 = time.monotonic()
        # a service that crashed is being restarted: wait for it (bounded) before moving
        wait = self.settings.service_wait_s
        if away := await self.calls.absent(wait):
            out = CommandOutcome(None, f"infrastructure: service {away} away for {wait:.0f} s", 0.0)
        else:
            tasks = [] if cmd.verify_only else rnd.tasks
            out = await self.calls.command(rec, tasks, runner(rec, phase), rnd.settle_s)
        t1 = time.monotonic()
        run.log(Executed(phase=phase, k=k, attempt=attempt, error=out.error))
        self.events.emit(rec, "state", "verifying")
        criterion = self._criterion(rec, phase)
        if (why := cell_failure(out)) is not None:
            verdict = infrastructure_verdict(criterion, why)  # nobody commanded it to the end
        else:
            verdict = await self.calls.verify(rec, criterion, phase, k, attempt)
        if phase is PhaseKind.collect:
            failed, error = self.calls.broken_recordings()
            if broke := recording_failure(rec, k, attempt, failed, error):
                verdict = infrastructure_verdict(criterion, broke, where="recording")
        t2 = time.monotonic()
        episode = None
        if phase is PhaseKind.collect:
            episode = episode_result(rec, k, attempt, out, verdict, started, time.time_ns())
        run.log(
            VerdictRecorded(
                phase=phase,
                k=k,
                attempt=attempt,
                cell_fault=verdict.infrastructure_error,  # free a few times over, not a failure
                timing={
                    "command_s": t1 - t0,
                    "verify_s": t2 - t1,
                    "attempt_s": time.monotonic() - t0,
                    "robot_s": out.robot_s,
                },
                verdict=verdict,
                episode=episode,
            )
        )
        self.events.emit(
            rec,
            "verdict",
            f"{verdict.verdict.value}: {verdict.justification}",
            phase=phase.value,
            k=k,
            attempt=attempt,
            verdict=verdict.verdict.value,
        )
        if episode is not None:
            self.events.emit(
                rec,
                "episode",
                episode.episode_id,
                outcome=episode.outcome_label.value,
                counted=episode.counted,
                result=episode.model_dump(mode="json"),
            )

    async def _await_feedback(self, run: LiveRun, phase: PhaseKind, k: int) -> None:
        """Notify the operator (once per process, so again after a restart) and wait for the
        answer that the feedback handler journals."""
        rec = run.rec
        alert = rec.alert
        assert alert is not None
        if run.notified != alert.raised_ns:
            run.notified = alert.raised_ns
            image = await self.calls.head_jpeg()
            self.events.emit(
                rec,
                "alert",
                f"ALERT: {phase.value} failed {alert.attempts} times: " + " | ".join(alert.reasons),
                alert=alert.model_dump(mode="json"),
                image_jpeg_b64=image,
            )
        while rec.state is RunPhase.await_feedback:
            await run.feedback.get()

    # --- room on disk ----------------------------------------------------------------------
    def _raise_room_alert(self, run: LiveRun, cmd: RaiseInfrastructureAlert) -> None:
        """A full disk: an infrastructure ALERT (no attempt spent; journaled where the disk
        still takes it), then the run waits and goes on by itself once there is room."""
        entry = room_alert(cmd.phase, cmd.k, cmd.problem, time.time_ns())
        run.hold(entry)
        run.blocked = f"waiting for room on disk: {cmd.problem}"
        self.events.emit(
            run.rec,
            "alert",
            f"ALERT: infrastructure: {cmd.problem}; the run goes on by itself when there is room",
            alert=entry.alert.model_dump(mode="json"),
        )

    async def _await_room(self, run: LiveRun) -> None:
        while (still := self.calls.room_problem()) is not None:
            run.blocked = f"waiting for room on disk: {still}"
            await asyncio.sleep(1.0)
        run.hold(InfrastructureCleared())
        run.blocked = None
        self.events.emit(run.rec, "state", "resumed: the disk has room again")


class Lent:
    """The orchestrator as a registered collector sees it (:class:`CollectorContext`)."""

    def __init__(self, loop: RunLoop, run: LiveRun) -> None:
        self._loop, self._run = loop, run
        self.bus = loop.calls.bus
        self.rec = run.rec

    def log(self, entry: JournalEntry) -> JournalEntry:
        return self._run.log(entry)

    def emit(self, kind: str, text: str = "", **data: Any) -> None:
        self._loop.events.emit(self.rec, kind, text, **data)

    def at(self, phase: PhaseKind, attempt: int) -> None:
        self._run.phase, self._run.attempt = phase, attempt

    async def command(self, tasks: list[PickPlaceTask]) -> CommandOutcome:
        return await self._loop.calls.command(self.rec, tasks)

    def episode_result(
        self, k: int, attempt: int, out: CommandOutcome, verdict: Verdict, started_ns: int
    ) -> EpisodeResult:
        return episode_result(self.rec, k, attempt, out, verdict, started_ns, time.time_ns())

    async def restore_by_hand(self) -> None:
        await self._loop.hands.restore(self.rec)
