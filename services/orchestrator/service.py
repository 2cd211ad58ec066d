"""The orchestrator service: the report's Algorithm 1 as a durable state machine on the bus.

RPC (``orchestrator/rpc/*``): ``start`` (RunCreate), ``confirm`` (PlanConfirm), ``feedback``
(Feedback), ``status`` (RunQuery), ``list``, ``abort`` (RunAbort), ``pause`` / ``resume``
(RunControl); all reply ``RunPublic`` (``list``: ``RunList``), and ``episodes`` (RunQuery)
replies ``EpisodeList``. Refusals carry a reason: ``not_found`` for an unknown run,
``conflict`` (with the run's state) for a command the state does not allow. Events on
``orchestrator/events`` (RunEvent); an ALERT also carries the latest head image (JPEG, base64)
in its data. A paused run finishes the attempt in flight and starts no other until resumed.

States: PLANNING -> AWAIT_CONFIRM -> (COLLECT -> VERIFY) x <= N -> RECORD ->
(RESET -> VERIFY_RESET) x <= N -> next episode; a phase out of attempts -> ALERT ->
AWAIT_FEEDBACK -> the phase resumes; DONE / ABORTED end a run. Every step is journaled before
it counts (see ``journal``), so a killed orchestrator resumes where it was.
"""

from __future__ import annotations

import asyncio
import logging
import shutil
import time
import uuid
import zlib
from typing import Any

import numpy as np
from pydantic import TypeAdapter

from schemas import endpoints as ep
from schemas.criteria import CollectionCriterion, ResetCriterion, ResetMode, render_prompt
from schemas.endpoints import FrameTopic, Topic
from schemas.health import StorageHealth
from schemas.journal import JournalEntry, VerdictRecorded
from schemas.manipulation import (
    PerceiveRequest,
    PickPlaceTask,
    TaskBatch,
    TaskBatchResult,
    TaskStatus,
)
from schemas.memory import (
    AnswerKind,
    AnswerRequest,
    ChangeRecord,
    Correction,
    CorrectionContext,
    CorrectionKind,
    MemoryChange,
    MemoryEntry,
    MemoryQuery,
    MemoryUndo,
    OneShot,
    ParseRequest,
    PhysicalIntervention,
    asks_undo,
)
from schemas.rpc import RejectReason
from schemas.run import (
    AlertInfo,
    EpisodeList,
    EpisodeResult,
    EventData,
    ExecutionLabel,
    Feedback,
    OutcomeLabel,
    PhaseKind,
    Plan,
    PlanConfirm,
    RuleList,
    RunAbort,
    RunControl,
    RunCreate,
    RunEvent,
    RunList,
    RunPhase,
    RunPublic,
    RunQuery,
    episode_id,
)
from schemas.sensors import CameraFrameMeta, JointState
from schemas.sim import (
    GroundTruthRequest,
    SceneInfoRequest,
    SettleRequest,
)
from schemas.verification import Verdict, VerdictValue, VerifyRequest
from services.bus import Bus, Rejected, RpcError, RpcRemoteError
from services.orchestrator.application import Round, apply_memory
from services.orchestrator.collectors import CommandOutcome, load_collectors
from services.orchestrator.config import OrchestratorSettings
from services.orchestrator.hands import hands_for
from services.orchestrator.layout import layout_seed, scatter_reset
from services.orchestrator.llm_planner import LLMPlanner
from services.orchestrator.machine import (
    VERIFIED,
    Attempt,
    AwaitConfirm,
    AwaitFeedback,
    CollectEpisode,
    Command,
    Finish,
    MakePlan,
    RaiseAlert,
    WaitUnpaused,
    next_command,
)
from services.orchestrator.planner import Observation, embedded_plan, save_plan
from z2s.imaging import encode_jpeg, to_b64
from z2s.journal import Journal, JournalWriteError, RunRecord, apply, replay
from z2s.rule_metrics import rule_metrics
from z2s.summary import summarize

__all__ = ["OrchestratorService"]

log = logging.getLogger("z2s.orchestrator")


def _confirmed_kind(c: Correction) -> CorrectionKind:
    return CorrectionKind.one_shot if c.one_shot and not c.entries else CorrectionKind.persistent


def _conflict(rec: RunRecord, wanted: str) -> Rejected:
    return Rejected(
        f"run {rec.run_id} is {rec.state.value}, not {wanted}",
        reason=RejectReason.conflict,
        state=rec.state.value,
    )


class _Run:
    """A live run: its record, journal, and the channels operators answer through."""

    def __init__(self, rec: RunRecord, journal: Journal) -> None:
        self.rec = rec
        self.journal = journal
        self.confirmed = asyncio.Event()
        self.unpaused = asyncio.Event()
        if not rec.paused:
            self.unpaused.set()
        self.feedback: asyncio.Queue[Feedback] = asyncio.Queue()
        self.task: asyncio.Task[None] | None = None
        self.notified = 0  # raised_ns of the ALERT this process has notified
        self.blocked: str | None = None  # what the run waits for that only a person fixes
        self.attempt = 0
        self.phase: PhaseKind | None = None

    def log(self, kind: str, **data: Any) -> JournalEntry:
        entry = self.journal.append(kind, **data)
        apply(self.rec, entry)
        return entry


class OrchestratorService:
    def __init__(self, bus: Bus, settings: OrchestratorSettings) -> None:
        self.bus = bus
        self.settings = settings
        self.runs_dir = settings.data_dir / "runs"
        self.runs_dir.mkdir(parents=True, exist_ok=True)
        self.active: _Run | None = None
        self._latest: RunRecord | None = None
        self.collectors = load_collectors(settings.collectors)
        self.hands = hands_for(settings.hands, bus)

    # --- wiring --------------------------------------------------------------------------
    async def setup(self) -> None:
        self.events = self.bus.publisher(ep.RUN_EVENTS)
        self.bus.serve(ep.RUN_START, self.start)
        self.bus.serve(ep.RUN_CONFIRM, self.confirm)
        self.bus.serve(ep.RUN_FEEDBACK, self.give_feedback)
        self.bus.serve(ep.RUN_STATUS, self.status)
        self.bus.serve(ep.RUN_LIST, self.list_runs)
        self.bus.serve(ep.RUN_ABORT, self.abort)
        self.bus.serve(ep.RUN_PAUSE, self.pause)
        self.bus.serve(ep.RUN_RESUME, self.resume)
        self.bus.serve(ep.RUN_EPISODES, self.episodes)
        self.bus.serve(ep.RUN_RULES, self.rules)
        self.watcher = self.bus.watch_alive()
        self.storage: StorageHealth | None = None
        self._storage_sub = self.bus.subscribe(ep.STORAGE_HEALTH, maxsize=4)
        self.bus.spawn(self._storage_sub.run(self._on_storage), name="storage health")

    def _on_storage(self, h: StorageHealth) -> None:
        self.storage = h

    async def run(self) -> None:
        for rec in self._load_all():
            if not rec.finished and self.active is None:
                log.info("resuming run %s in state %s", rec.run_id, rec.state.value)
                self._spawn(_Run(rec, Journal(rec.folder / "journal.jsonl")))
        await asyncio.Event().wait()

    def _load_all(self) -> list[RunRecord]:
        out = []
        for path in sorted(self.runs_dir.glob("*/journal.jsonl")):
            try:
                out.append(replay(Journal(path).entries(), path.parent))
            except (ValueError, KeyError) as exc:
                log.error("skipping unreadable journal %s: %s", path, exc)
        if out:
            self._latest = out[-1]
        return out

    def _spawn(self, run: _Run) -> None:
        self.active = run
        self._latest = run.rec
        if run.rec.confirmed:
            run.confirmed.set()
        run.task = self.bus.spawn(self._loop(run), name=f"run {run.rec.run_id}")

    # --- public view ---------------------------------------------------------------------
    def public(
        self,
        rec: RunRecord,
        message: str = "",
        change: ChangeRecord | None = None,
        undo: bool = False,
    ) -> RunPublic:
        run = self.active if self.active and self.active.rec is rec else None
        return RunPublic(
            run_id=rec.run_id,
            state=rec.state,
            instruction=rec.create.instruction,
            target_episodes=rec.create.target_episodes,
            retry_limit=rec.retry_limit,
            episodes_done=rec.episodes_done,
            phase=run.phase if run else None,
            attempt=run.attempt if run else 0,
            plan=rec.plan,
            alert=rec.alert,
            summary=summarize(rec),
            folder=str(rec.folder),
            paused=rec.paused,
            message=message or (run.blocked if run and run.blocked else "") or rec.message,
            read_back=rec.read_back.message if rec.read_back is not None else None,
            memory_change=change,
            undo=undo,
        )

    def _emit(self, rec: RunRecord, kind: str, text: str = "", **data: Any) -> None:
        self.events.put(
            RunEvent(
                header=self.events.header(run_id=rec.run_id),
                run_id=rec.run_id,
                kind=kind,
                state=rec.state,
                text=text,
                data=EventData.model_validate(data),
            )
        )

    def _find(self, run_id: str | None) -> RunRecord:
        if run_id is None or (self.active and self.active.rec.run_id == run_id):
            if self.active:
                return self.active.rec
            if run_id is None and self._latest:
                return self._latest
        path = self.runs_dir / str(run_id) / "journal.jsonl"
        if run_id and path.exists():
            return replay(Journal(path).entries(), path.parent)
        raise Rejected(f"unknown run {run_id!r}", reason=RejectReason.not_found)

    # --- RPC handlers --------------------------------------------------------------------
    async def start(self, req: RunCreate) -> RunPublic:
        if self.active and not self.active.rec.finished:
            raise Rejected(
                f"run {self.active.rec.run_id} is still {self.active.rec.state.value}; "
                "one run per cell at a time",
                reason=RejectReason.conflict,
                state=self.active.rec.state.value,
            )
        if req.collector not in VERIFIED and req.collector not in self.collectors:
            known = sorted([*VERIFIED, *self.collectors])
            raise Rejected(f"unknown collector {req.collector!r}; this cell has {known}")
        needed = set(self.settings.required_services)
        absent = await self.watcher.wait_for(needed, self.settings.preflight_timeout_s)
        if absent:
            raise Rejected(f"preflight failed, the arm will not move: not alive: {sorted(absent)}")
        if req.scenario is not None:
            try:
                await self.bus.call(ep.SIM_RESET, req.scenario)
            except RpcError as exc:
                raise Rejected(f"cannot set up the scenario: {exc}") from exc
        missing = await self.preflight()
        if missing:
            raise Rejected("preflight failed, the arm will not move: " + "; ".join(missing))
        run_id = time.strftime("r%Y%m%d-%H%M%S-") + uuid.uuid4().hex[:6]
        folder = self.runs_dir / run_id
        journal = Journal(folder / "journal.jsonl")
        entry = journal.append("run_created", run_id=run_id, create=req.model_dump(mode="json"))
        rec = replay([entry], folder)
        run = _Run(rec, journal)
        self._spawn(run)
        self._emit(rec, "state", "run created")
        return self.public(rec)

    async def confirm(self, req: PlanConfirm) -> RunPublic:
        run = self._live(req.run_id)
        if run.rec.state is not RunPhase.await_confirm:
            raise _conflict(run.rec, "AWAIT_CONFIRM")
        plan = req.plan or run.rec.plan
        assert plan is not None
        if plan.reset_scatter_m > 0 and plan.reset_criterion.mode is ResetMode.exact_positions:
            raise Rejected(
                f"the plan asks the reset to lay the objects out afresh (reset_scatter_m "
                f"{plan.reset_scatter_m:g}) and its reset criterion wants every object back "
                "exactly where it started (exact_positions): those contradict, so the scatter "
                "would never apply. Set reset_criterion.mode to all_outside (or any_outside) "
                "to scatter, or reset_scatter_m to 0 to put things back exactly."
            )
        self._confirm(run, plan, req.duration_s)
        return self.public(run.rec)

    def _confirm(self, run: _Run, plan: Plan, duration_s: float | None) -> None:
        cost = run.rec.create.human_time.plan_confirmation_s if duration_s is None else duration_s
        run.log("human", what="plan_confirmation", duration_s=cost)
        run.log("plan_confirmed", plan=plan.model_dump(mode="json"))
        save_plan(plan, run.rec.folder / "plan.yaml")
        run.confirmed.set()
        self._emit(run.rec, "state", "plan confirmed")

    async def give_feedback(self, req: Feedback) -> RunPublic:
        structured = req.collection_criterion or req.reset_criterion or req.physical_reset
        if asks_undo(req.utterance) and not structured:
            return await self._undo(req)
        run = self._live(req.run_id)
        if run.rec.state is not RunPhase.await_feedback or run.rec.alert is None:
            raise _conflict(run.rec, "AWAIT_FEEDBACK")
        message, change = await self._apply_feedback(
            run, run.rec.alert.phase, run.rec.alert.episode_index, req
        )
        if run.rec.state is RunPhase.await_feedback:  # not understood: still waiting
            return self.public(run.rec, message, change)
        run.feedback.put_nowait(req)
        return self.public(run.rec, message, change)

    async def _undo(self, req: Feedback) -> RunPublic:
        """ "undo", in any state of the run: revert the latest Corrective Memory change (the
        operator's or anyone's); an ALERT waiting stays waiting."""
        rec = self._find(req.run_id)
        live = self.active if self.active and self.active.rec is rec and not rec.finished else None
        if live is not None:
            model = rec.create.human_time
            duration = req.duration_s if req.duration_s is not None else model.utterance_s
            live.log("human", what="language", duration_s=duration)
        try:
            changed = await self.bus.call(ep.MEMORY_UNDO, MemoryUndo())
        except RpcRemoteError as exc:
            if exc.reply.reason not in (RejectReason.not_found, RejectReason.conflict):
                raise Rejected(f"could not undo: {exc}") from exc
            message = f"Nothing was undone: {exc.reply.message}."
            self._emit(rec, "feedback", f"{req.utterance} -> {message}")
            return self.public(rec, message, undo=True)
        except RpcError as exc:
            raise Rejected(f"could not undo: {exc}") from exc
        message = changed.text
        if rec.state is RunPhase.await_feedback:
            message += " The ALERT still waits for an answer."
        self._emit(rec, "feedback", f"{req.utterance} -> {message}")
        return self.public(rec, message, changed.change, undo=True)

    async def status(self, req: RunQuery) -> RunPublic:
        return self.public(self._find(req.run_id))

    async def list_runs(self, _req: RunQuery) -> RunList:
        recs = {r.run_id: r for r in self._load_all()}
        if self.active:
            recs[self.active.rec.run_id] = self.active.rec
        return RunList(runs=[self.public(r) for r in recs.values()])

    async def abort(self, req: RunAbort) -> RunPublic:
        run = self._live(req.run_id)
        if run.task is not None:
            run.task.cancel()
        run.log("run_aborted", reason=req.reason)
        run.unpaused.set()
        self._emit(run.rec, "state", req.reason)
        return self.public(run.rec)

    async def pause(self, req: RunControl) -> RunPublic:
        run = self._live(req.run_id)
        if run.rec.paused:
            raise Rejected(
                f"run {req.run_id} is already paused",
                reason=RejectReason.conflict,
                state=run.rec.state.value,
            )
        run.log("paused")
        run.unpaused.clear()
        self._emit(run.rec, "state", "paused: the attempt in flight finishes, then the run waits")
        return self.public(run.rec)

    async def resume(self, req: RunControl) -> RunPublic:
        run = self._live(req.run_id)
        if not run.rec.paused:
            raise Rejected(
                f"run {req.run_id} is not paused",
                reason=RejectReason.conflict,
                state=run.rec.state.value,
            )
        run.log("resumed")
        run.unpaused.set()
        self._emit(run.rec, "state", "resumed")
        return self.public(run.rec)

    async def rules(self, req: RunQuery) -> RuleList:
        """What each Corrective Memory rule did in the run, from its journal."""
        rec = self._find(req.run_id)
        entries = await asyncio.to_thread(Journal(rec.folder / "journal.jsonl").entries)
        return RuleList(run_id=rec.run_id, rules=rule_metrics(entries))

    async def episodes(self, req: RunQuery) -> EpisodeList:
        """The run's episodes: the journal's labels, overlaid with the recorder's result.json
        (rating, offline relabels) where it has written one."""
        rec = self._find(req.run_id)
        out = []
        for episode in rec.episodes:
            path = rec.folder / "episodes" / episode.episode_id / "result.json"
            if path.exists():
                try:
                    episode = EpisodeResult.model_validate_json(path.read_bytes())
                except ValueError as exc:
                    log.warning("unreadable %s: %s", path, exc)
            out.append(episode)
        return EpisodeList(run_id=rec.run_id, episodes=out)

    def _live(self, run_id: str) -> _Run:
        if self.active is None or self.active.rec.run_id != run_id:
            rec = self._find(run_id)  # raises for an unknown id
            raise Rejected(
                f"run {run_id} is {rec.state.value}, not the live run",
                reason=RejectReason.conflict,
                state=rec.state.value,
            )
        if self.active.rec.finished:
            raise _conflict(self.active.rec, "a live state")
        return self.active

    # --- preflight -----------------------------------------------------------------------
    async def preflight(self) -> list[str]:
        """What is missing before the arm may move (empty: all clear)."""
        t = self.settings.preflight_timeout_s
        needed = set(self.settings.required_services)
        missing = [
            f"service {s!r} is not alive" for s in sorted(await self.watcher.wait_for(needed, t))
        ]

        async def heard(topic: Topic[JointState] | FrameTopic[CameraFrameMeta]) -> str | None:
            try:
                if isinstance(topic, Topic):
                    async with self.bus.subscribe(topic, maxsize=1) as sub:
                        await sub.next(t)
                else:
                    await self.bus.capture(topic, t, skip=0)
            except TimeoutError:
                return f"topic {topic.key(self.bus.cell)} published nothing in {t:.0f} s"
            return None

        checks = [heard(ep.JOINT_STATES)]
        checks += [heard(ep.camera(c)) for c in self.settings.required_cameras]
        missing += [m for m in await asyncio.gather(*checks) if m]
        return missing

    # --- the loop ------------------------------------------------------------------------
    async def _loop(self, run: _Run) -> None:
        rec = run.rec
        try:
            while missing := await self.preflight():
                log.warning("run %s waits for preflight: %s", rec.run_id, missing)
                await asyncio.sleep(1.0)
            while (cmd := next_command(rec)) is not None:
                try:
                    await self._execute(run, cmd)
                except JournalWriteError as exc:
                    # nothing of the command was counted (the entry is not on disk): wait for
                    # room, then the journal's own next command (the same attempt, again)
                    log.error("run %s: %s", rec.run_id, exc)
                    await self._wait_for_room(run, run.phase or PhaseKind.collect, cmd, str(exc))
        except asyncio.CancelledError:
            raise
        except Exception as exc:
            log.exception("run %s failed", rec.run_id)
            run.log("run_aborted", reason=f"orchestrator error: {exc}")
            self._emit(rec, "state", f"aborted: {exc}")

    async def _execute(self, run: _Run, cmd: Command) -> None:
        """Carry out one command of the state machine; what happened is journaled."""
        rec = run.rec
        match cmd:
            case MakePlan():
                await self._plan(run)
            case AwaitConfirm(auto=True):
                assert rec.plan is not None
                self._confirm(run, rec.plan, None)
            case AwaitConfirm():
                await run.confirmed.wait()
            case WaitUnpaused():
                await run.unpaused.wait()
            case Attempt():
                await self._attempt(run, cmd)
            case RaiseAlert(phase=phase, k=k):
                self._raise_alert(run, phase, k)
            case AwaitFeedback(phase=phase, k=k):
                await self._await_feedback(run, phase, k)
            case CollectEpisode(collector=name, k=k):
                run.phase = PhaseKind.collect
                await self.collectors[name].episode(_Lent(self, run), k)
            case Finish():
                run.log("run_done")
                summary = summarize(rec)
                (rec.folder / "summary.json").write_text(summary.model_dump_json(indent=2))
                self._emit(rec, "summary", "run complete", summary=summary.model_dump(mode="json"))

    async def _plan(self, run: _Run) -> None:
        rec = run.rec
        self._emit(rec, "state", "planning")
        info = await self.bus.call(ep.SIM_SCENE_INFO, SceneInfoRequest())
        positions: dict[str, tuple[float, float]] = {}
        for obj in info.objects:
            try:
                frame = await self.bus.call_frame(ep.PERCEIVE, PerceiveRequest(text_prompt=obj))
            except RpcError as exc:
                log.warning("planning could not perceive %s: %s", obj, exc)
                continue
            if frame.meta.detection is not None:
                on = frame.arrays["mask"].reshape(-1)[frame.arrays["pixel"]]
                xy = frame.arrays["points_m"][on][:, :2].mean(axis=0)
                positions[obj] = (float(xy[0]), float(xy[1]))
        obs = Observation(
            scene=info.scene,
            objects=list(info.objects),
            positions=positions,
            containers=dict(info.container_centers_m),
            T_world_base={a.arm: np.asarray(a.T_world_base) for a in info.arms},
        )
        plan, note = embedded_plan(rec.create.instruction, obs), "embedded planner"
        if self.settings.planner == "llm" and self.settings.planner_llm_base_url:
            planner = LLMPlanner(
                self.settings.planner_llm_base_url,
                self.settings.planner_llm_model,
                self.settings.planner_llm_api_key,
            )
            plan, note = await planner.plan(rec.create.instruction, obs)
            await planner.aclose()
        save_plan(plan, rec.folder / "plan.yaml")
        run.log("plan_ready", plan=plan.model_dump(mode="json"))
        self._emit(rec, "plan", f"plan ready ({note}): {rec.folder / 'plan.yaml'}")

    def _criterion(self, rec: RunRecord, phase: PhaseKind) -> CollectionCriterion | ResetCriterion:
        c = rec.collection_criterion if phase is PhaseKind.collect else rec.reset_criterion
        assert c is not None
        return c

    async def _attempt(self, run: _Run, cmd: Attempt) -> None:
        """One attempt: the round's tasks (memory applied), the command, the verdict."""
        rec = run.rec
        phase, k, attempt = cmd.phase, cmd.k, cmd.attempt
        run.phase, run.attempt = phase, attempt
        rnd = await self._round(rec, phase, k)
        run.log(
            "attempt_started",
            phase=phase.value,
            k=k,
            attempt=attempt,
            applied=rnd.applied,
            one_shot_used=bool(rec.pending_one_shot),
            verify_only=cmd.verify_only,
            retry_limit=rnd.retry_limit,
            collection=rnd.collection.model_dump(mode="json"),
            reset=rnd.reset.model_dump(mode="json"),
        )
        self._emit(
            rec,
            "attempt",
            f"{phase.value} {k + 1}/{rec.create.target_episodes} attempt {attempt}",
            phase=phase.value,
            k=k,
            attempt=attempt,
        )
        await self._wait_for_room(run, phase, cmd)
        started = time.time_ns()
        t0 = time.monotonic()
        # a service that crashed is being restarted: wait for it (bounded) before moving
        needed = set(self.settings.required_services)
        away = sorted(await self.watcher.wait_for(needed, self.settings.service_wait_s))
        if away:
            wait = self.settings.service_wait_s
            out = CommandOutcome(None, f"infrastructure: service {away} away for {wait:.0f} s", 0.0)
        else:
            out = await self._command(rec, [] if cmd.verify_only else rnd.tasks, rnd.settle_s)
        t1 = time.monotonic()
        run.log("executed", phase=phase.value, k=k, attempt=attempt, error=out.error)
        self._emit(rec, "state", "verifying")
        criterion = self._criterion(rec, phase)
        fault = next(
            (r for r in (out.batch.results if out.batch else []) if r.status is TaskStatus.fault),
            None,
        )
        if fault is not None or out.error is not None:
            # the cell failed (its physics, or a service the command needs), not the routine:
            # no verdict on a scene nobody commanded to the end
            why = f"{fault.reason} (scene restored)" if fault is not None else str(out.error)
            verdict = Verdict(
                verdict=VerdictValue.unknown,
                prompt=render_prompt(criterion),
                justification=why if why.startswith("infrastructure") else f"infrastructure: {why}",
                infrastructure_error=True,
            )
        else:
            verdict = await self._verify(rec, criterion, phase, k, attempt)
        if phase is PhaseKind.collect and (broke := self._recording_broke(rec, k, attempt)):
            verdict = Verdict(
                verdict=VerdictValue.unknown,
                prompt=render_prompt(criterion),
                justification=f"infrastructure: recording: {broke}",
                infrastructure_error=True,
            )
        t2 = time.monotonic()
        episode = None
        if phase is PhaseKind.collect:
            episode = self._episode(rec, k, attempt, out, verdict, started)
        run.log(
            "verdict",
            phase=phase.value,
            k=k,
            attempt=attempt,
            cell_fault=verdict.infrastructure_error,  # free a few times over, not a failure
            timing={
                "command_s": t1 - t0,
                "verify_s": t2 - t1,
                "attempt_s": time.monotonic() - t0,
                "robot_s": out.robot_s,
            },
            verdict=verdict.model_dump(mode="json"),
            episode=episode.model_dump(mode="json") if episode else None,
        )
        self._emit(
            rec,
            "verdict",
            f"{verdict.verdict.value}: {verdict.justification}",
            phase=phase.value,
            k=k,
            attempt=attempt,
            verdict=verdict.verdict.value,
        )
        if episode is not None:
            self._emit(
                rec,
                "episode",
                episode.episode_id,
                outcome=episode.outcome_label.value,
                counted=episode.counted,
                result=episode.model_dump(mode="json"),
            )

    # --- room on disk ----------------------------------------------------------------------
    def _storage_problem(self) -> str | None:
        """Why an episode cannot be recorded now (a full disk), or None."""
        need = self.settings.min_free_mb
        try:
            free = shutil.disk_usage(self.runs_dir).free / 1e6
        except OSError:
            free = 0.0
        if free < need:
            return (
                f"disk full: {free:.0f} MB free under {self.settings.data_dir}"
                f" (a run needs {need:.0f} MB)"
            )
        h = self.storage
        if h is not None and h.write_error:
            return f"recording: {h.write_error}"
        if h is not None and h.free_mb < need:
            return (
                f"disk full: the recorder has {h.free_mb:.0f} MB free under {h.data_dir}"
                f" (a run needs {need:.0f} MB)"
            )
        return None

    def _recording_broke(self, rec: RunRecord, k: int, attempt: int) -> str | None:
        h = self.storage
        if h is None or episode_id(rec.run_id, k, attempt) not in h.failed_episode_ids:
            return None
        return h.write_error or "the episode's recording broke off"

    async def _wait_for_room(
        self, run: _Run, phase: PhaseKind, cmd: Command, problem: str | None = None
    ) -> None:
        """A full disk: an infrastructure ALERT (no attempt spent, nothing journaled: there is
        no room for it), then the run waits and goes on by itself once there is room."""
        problem = problem or self._storage_problem()
        if problem is None:
            return
        rec = run.rec
        k = getattr(cmd, "k", rec.episodes_done)
        info = AlertInfo(
            phase=phase,
            episode_index=k,
            attempts=0,
            reasons=[f"infrastructure: {problem}"],
            raised_ns=time.time_ns(),
            infrastructure=True,
        )
        run.blocked = f"waiting for room on disk: {problem}"
        self._emit(
            rec,
            "alert",
            f"ALERT: infrastructure: {problem}; the run goes on by itself when there is room",
            alert=info.model_dump(mode="json"),
        )
        while (still := self._storage_problem()) is not None:
            run.blocked = f"waiting for room on disk: {still}"
            await asyncio.sleep(1.0)
        run.blocked = None
        self._emit(rec, "state", "resumed: the disk has room again")

    async def _memory(self) -> list[MemoryEntry]:
        try:
            return (await self.bus.call(ep.MEMORY_LIST, MemoryQuery())).entries
        except RpcError as exc:
            log.warning("Corrective Memory unavailable, this round runs without it: %s", exc)
            return []

    async def _round(
        self, rec: RunRecord, phase: PhaseKind, k: int, memory: list[MemoryEntry] | None = None
    ) -> Round:
        """The round's tasks and criteria: the plan with every matching memory entry applied;
        a reset's targets scattered for episode ``k`` where the plan and criterion allow it."""
        assert rec.plan is not None
        assert rec.base_collection is not None
        assert rec.base_reset is not None
        one_shot = [TypeAdapter(OneShot).validate_python(o) for o in rec.pending_one_shot]
        rnd = apply_memory(
            rec.plan,
            phase,
            rec.base_collection,
            rec.base_reset,
            await self._memory() if memory is None else memory,
            one_shot,
        )
        if phase is PhaseKind.reset:
            seed = layout_seed(rec.run_id, k)
            rnd.tasks = scatter_reset(rec.plan, rnd.reset.mode, rnd.tasks, seed)
        return rnd

    async def _command(
        self, rec: RunRecord, tasks: list[PickPlaceTask], settle_s: float | None = None
    ) -> CommandOutcome:
        """The phase's tasks on the arms, then the scene settles (``settle_s``, a memory rule's,
        or the setting's); the cell's seconds it took."""
        assert rec.plan is not None
        if not tasks:
            return CommandOutcome(
                TaskBatchResult(results=[], completed=0, wall_time_s=0.0), None, 0.0
            )
        started = await self._sim_clock()
        # the policy replaces the collection routine only; resets stay scripted
        policy = rec.create.collector == "policy" and rec.state is RunPhase.collect
        endpoint = ep.POLICY_RUN_TASKS if policy else ep.MOTION_RUN_TASKS
        loop = asyncio.get_running_loop()
        busy_until = loop.time() + self.settings.service_wait_s
        while True:
            try:
                batch = await self.bus.call(
                    endpoint,
                    TaskBatch(tasks=tasks, mode=rec.plan.mode),
                    timeout_s=self.settings.phase_timeout_s,
                )
                break
            except RpcRemoteError as exc:
                # the arms are still finishing a batch (of a run that was aborted): wait
                if exc.reply.reason is RejectReason.conflict and loop.time() < busy_until:
                    await asyncio.sleep(0.5)
                    continue
                return CommandOutcome(None, f"infrastructure: {exc}", 0.0)
            except RpcError as exc:
                return CommandOutcome(None, f"infrastructure: {exc}", 0.0)
        robot_s = 0.0
        try:
            wait = self.settings.settle_s if settle_s is None else settle_s
            state = await self.bus.call(ep.SIM_SETTLE, SettleRequest(seconds=wait))
            if started is not None:
                robot_s = max(0.0, state.sim_time_s - started)
        except RpcError as exc:
            log.warning("settle failed: %s", exc)
        return CommandOutcome(batch, None, robot_s)

    async def _sim_clock(self) -> float | None:
        """The cell's clock (sim seconds) before a command: what the arms' time is measured by.
        Read from the scene state, which does not step the physics (None on hardware)."""
        try:
            truth = await self.bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())
        except RpcError:
            return None
        return truth.sim_time_s

    async def _verify(
        self,
        rec: RunRecord,
        criterion: CollectionCriterion | ResetCriterion,
        phase: PhaseKind,
        k: int,
        attempt: int,
    ) -> Verdict:
        seed = zlib.crc32(f"{rec.run_id}:{phase.value}:{k}:{attempt}".encode())
        try:
            return await self.bus.call(
                ep.VERIFY,
                VerifyRequest(criterion=criterion, seed=seed),
                timeout_s=self.settings.verify_timeout_s,
            )
        except RpcError as exc:
            return Verdict(
                verdict=VerdictValue.unknown,
                prompt=render_prompt(criterion),
                justification=f"infrastructure: verifier unavailable: {exc}",
                infrastructure_error=True,
            )

    def _episode(
        self,
        rec: RunRecord,
        k: int,
        attempt: int,
        out: CommandOutcome,
        verdict: Verdict,
        started: int,
    ) -> EpisodeResult:
        failed = None
        batch, exec_error = out.batch, out.error
        detail = exec_error or ""
        if batch is not None:
            bad = [r for r in batch.results if r.status is not TaskStatus.completed]
            if bad:
                failed = bad[0].failed_phase
                detail = "; ".join(
                    f"{r.task.text_prompt}: {r.failed_phase}: {r.reason}" for r in bad
                )
        elif exec_error:
            failed = "command"
        outcome = {
            VerdictValue.yes: OutcomeLabel.success,
            VerdictValue.no: OutcomeLabel.failure,
            VerdictValue.unknown: OutcomeLabel.unknown,
        }[verdict.verdict]
        assert rec.collection_criterion is not None
        ep = EpisodeResult(
            episode_id=episode_id(rec.run_id, k, attempt),
            run_id=rec.run_id,
            episode_index=k,
            attempt=attempt,
            execution_label=ExecutionLabel.failed if failed else ExecutionLabel.completed,
            failed_phase=failed,
            execution_detail=detail,
            outcome_label=outcome,
            verdict=verdict,
            criterion=rec.collection_criterion,
            rules_applied=list(rec.rules_applied),
            counted=verdict.passed,
            started_ns=started,
            ended_ns=time.time_ns(),
        )
        return ep

    def _raise_alert(self, run: _Run, phase: PhaseKind, k: int) -> None:
        """Halt: journal the ALERT (once; the run then waits for the operator)."""
        info = AlertInfo(
            phase=phase,
            episode_index=k,
            attempts=run.rec.spent.get((phase.value, k), 0),
            reasons=self._recent_reasons(run, phase, k),
            raised_ns=time.time_ns(),
        )
        run.log("alert", phase=phase.value, k=k, alert=info.model_dump(mode="json"))

    async def _await_feedback(self, run: _Run, phase: PhaseKind, k: int) -> None:
        """Notify the operator (once per process, so again after a restart) and wait for the
        answer that ``give_feedback`` journals."""
        rec = run.rec
        alert = rec.alert
        assert alert is not None
        if run.notified != alert.raised_ns:
            run.notified = alert.raised_ns
            image = await self._head_jpeg()
            self._emit(
                rec,
                "alert",
                f"ALERT: {phase.value} failed {alert.attempts} times: " + " | ".join(alert.reasons),
                alert=alert.model_dump(mode="json"),
                image_jpeg_b64=image,
            )
        while rec.state is RunPhase.await_feedback:
            await run.feedback.get()

    def _recent_reasons(self, run: _Run, phase: PhaseKind, k: int) -> list[str]:
        out = []
        for e in run.journal.entries():
            if isinstance(e, VerdictRecorded) and e.phase is phase and e.k == k:
                out.append(e.verdict.justification)
        return out[-run.rec.retry_limit :]

    async def _head_jpeg(self) -> str:
        try:
            frame = await self.bus.capture(ep.camera("head"), ep.CAMERA_WAIT_S)
        except TimeoutError:
            return ""
        return to_b64(encode_jpeg(np.asarray(frame.arrays["rgb"]), quality=70))

    async def _apply_feedback(
        self, run: _Run, phase: PhaseKind, k: int, fb: Feedback
    ) -> tuple[str, ChangeRecord | None]:
        """Journal the operator's answer; returns what was understood and the memory change it
        made. A sentence with no structured edits goes through the correction service (which
        also reads a yes or no to a reading read back); "not understood" changes nothing and
        the run keeps waiting."""
        rec = run.rec
        model = rec.create.human_time
        run.log(
            "human",
            what="language",
            duration_s=fb.duration_s if fb.duration_s is not None else model.utterance_s,
        )
        data: dict[str, Any] = {"utterance": fb.utterance}
        message = "feedback applied; the phase resumes"
        change: ChangeRecord | None = None
        structured = fb.collection_criterion or fb.reset_criterion or fb.physical_reset
        physical = fb.physical_reset
        if not structured:
            pending = rec.read_back
            answer = AnswerKind.other
            if pending is not None:
                answer = await self._answer(pending.message, fb.utterance)
            if pending is not None and answer is AnswerKind.yes:
                # the operator confirmed the reading that was read back: apply it as understood
                correction = pending.model_copy(
                    update={"kind": _confirmed_kind(pending), "message": "Confirmed: applied."}
                )
                data["utterance"] = rec.read_back_utterance
                data["confirmed_by"] = fb.utterance
            elif pending is not None and answer is AnswerKind.no:
                run.log("read_back_declined", phase=phase.value, k=k)
                return "OK, nothing was changed; please say it again in other words.", None
            else:
                correction = await self._parse(run, phase, fb.utterance)
            message = correction.message
            if correction.kind is CorrectionKind.read_back:
                run.log(
                    "read_back",
                    phase=phase.value,
                    k=k,
                    utterance=fb.utterance,
                    correction=correction.model_dump(mode="json"),
                )
                return message, None
            if correction.kind is CorrectionKind.not_understood:
                return message, None
            if correction.entries or correction.edits:
                try:
                    changed = await self.bus.call(
                        ep.MEMORY_CHANGE,
                        MemoryChange(
                            add=correction.entries,
                            edits=correction.edits,
                            source_utterance=data["utterance"],
                        ),
                    )
                except RpcError as exc:
                    raise Rejected(f"could not store the correction: {exc}") from exc
                # what memory did with it (the rule it replaced, if any), in the memory's words
                change = changed.change
                message = changed.text.removesuffix(".") + " (applies from the next round on)."
                if correction.one_shot:
                    message += f" {correction.message}"
                groups = {e.group for e in correction.entries}
                if "verification_prompts" in groups or correction.edits:
                    data["rejudge"] = [e.episode_id for e in rec.episodes]
            data["correction"] = correction.model_dump(mode="json")
            data["one_shot"] = [
                o.model_dump(mode="json")
                for o in correction.one_shot
                if not isinstance(o, PhysicalIntervention)
            ]
            physical = any(isinstance(o, PhysicalIntervention) for o in correction.one_shot)
        if fb.collection_criterion is not None:
            data["collection_criterion"] = fb.collection_criterion.model_dump(mode="json")
            data["rejudge"] = [e.episode_id for e in rec.episodes]
        if fb.reset_criterion is not None:
            data["reset_criterion"] = fb.reset_criterion.model_dump(mode="json")
        if physical:
            await self.hands.restore(rec)
            run.log("human", what="physical", duration_s=model.physical_intervention_s)
            if phase is PhaseKind.reset:  # the person did the reset: check it, do not redo it
                data["verify_only"] = True
        run.log("feedback", phase=phase.value, k=k, **data)
        self._emit(rec, "feedback", f"{fb.utterance} -> {message}", phase=phase.value, k=k)
        return message, change

    async def _answer(self, question: str, utterance: str) -> AnswerKind:
        """The operator's yes or no to ``question``, as the correction service reads it; with
        that service down, neither (the sentence then goes to the parser, which says so)."""
        try:
            reply = await self.bus.call(
                ep.ANSWER, AnswerRequest(utterance=utterance, question=question)
            )
        except RpcError as exc:
            log.warning("could not read the answer to the read-back: %s", exc)
            return AnswerKind.other
        return reply.kind

    async def _parse(self, run: _Run, phase: PhaseKind, utterance: str) -> Correction:
        rec = run.rec
        assert rec.plan is not None
        k = rec.alert.episode_index if rec.alert else 0
        memory = await self._memory()  # one read: the round's arms and the parser see the same
        tasks = (await self._round(rec, phase, k, memory)).tasks
        ctx = CorrectionContext(
            phase=phase.value,
            attempts=rec.alert.attempts if rec.alert else 0,
            reasons=rec.alert.reasons if rec.alert else [],
            objects=list(rec.plan.objects),
            containers=list(rec.plan.containers),
            # the arm each object's task of this phase used (memory applied): "the other arm"
            arms={t.object or t.text_prompt: t.arm for t in tasks},
        )
        try:
            return await self.bus.call(
                ep.PARSE,
                ParseRequest(utterance=utterance, context=ctx, memory=memory),
            )
        except RpcError as exc:
            return Correction(
                kind=CorrectionKind.not_understood,
                message=f"the correction service is unavailable ({exc}); "
                "nothing was changed, please answer again",
            )


class _Lent:
    """The orchestrator as a registered collector sees it (:class:`CollectorContext`)."""

    def __init__(self, service: OrchestratorService, run: _Run) -> None:
        self._service, self._run = service, run
        self.bus = service.bus
        self.rec = run.rec

    def log(self, kind: str, **data: Any) -> JournalEntry:
        return self._run.log(kind, **data)

    def emit(self, kind: str, text: str = "", **data: Any) -> None:
        self._service._emit(self.rec, kind, text, **data)

    def at(self, phase: PhaseKind, attempt: int) -> None:
        self._run.phase, self._run.attempt = phase, attempt

    async def command(self, tasks: list[PickPlaceTask]) -> CommandOutcome:
        return await self._service._command(self.rec, tasks)

    def episode_result(
        self, k: int, attempt: int, out: CommandOutcome, verdict: Verdict, started_ns: int
    ) -> EpisodeResult:
        return self._service._episode(self.rec, k, attempt, out, verdict, started_ns)

    async def restore_by_hand(self) -> None:
        await self._service.hands.restore(self.rec)
