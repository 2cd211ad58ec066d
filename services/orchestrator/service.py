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
import time
import uuid

from schemas import endpoints as ep
from schemas.journal import Paused, Resumed, RunAborted, RunCreated
from schemas.memory import ChangeRecord, asks_undo
from schemas.rpc import RejectReason
from schemas.run import (
    EpisodeList,
    EpisodeResult,
    Feedback,
    PlanConfirm,
    RuleList,
    RunAbort,
    RunControl,
    RunCreate,
    RunList,
    RunPhase,
    RunPublic,
    RunQuery,
)
from services.bus import Bus, Rejected, RpcError
from services.orchestrator.calls import CellCalls
from services.orchestrator.collectors import load_collectors
from services.orchestrator.config import OrchestratorSettings
from services.orchestrator.feedback import FeedbackDesk
from services.orchestrator.hands import hands_for
from services.orchestrator.live import LiveRun, RunEvents
from services.orchestrator.loop import RunLoop
from services.orchestrator.machine import VERIFIED
from z2s.journal import Journal, RunRecord, replay
from z2s.rule_metrics import rule_metrics
from z2s.summary import summarize

__all__ = ["OrchestratorService"]

log = logging.getLogger("z2s.orchestrator")


def _conflict(rec: RunRecord, wanted: str) -> Rejected:
    return Rejected(
        f"run {rec.run_id} is {rec.state.value}, not {wanted}",
        reason=RejectReason.conflict,
        state=rec.state.value,
    )


class OrchestratorService:
    def __init__(self, bus: Bus, settings: OrchestratorSettings) -> None:
        self.bus = bus
        self.settings = settings
        self.runs_dir = settings.data_dir / "runs"
        self.runs_dir.mkdir(parents=True, exist_ok=True)
        self.active: LiveRun | None = None
        self._latest: RunRecord | None = None
        self.collectors = load_collectors(settings.collectors)
        self.hands = hands_for(settings.hands, bus)
        self.calls = CellCalls(bus, settings)

    # --- wiring --------------------------------------------------------------------------
    async def setup(self) -> None:
        self.calls.setup()
        self.events = RunEvents(self.bus.publisher(ep.RUN_EVENTS))
        self.loop = RunLoop(self.settings, self.calls, self.events, self.hands, self.collectors)
        self.desk = FeedbackDesk(self.bus, self.calls, self.hands, self.events)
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

    async def run(self) -> None:
        for rec in self._load_all():
            if not rec.finished and self.active is None:
                log.info("resuming run %s in state %s", rec.run_id, rec.state.value)
                self._spawn(LiveRun(rec, Journal(rec.folder / "journal.jsonl")))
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

    def _spawn(self, run: LiveRun) -> None:
        self.active = run
        self._latest = run.rec
        if run.rec.confirmed:
            run.confirmed.set()
        run.task = self.bus.spawn(self.loop.run(run), name=f"run {run.rec.run_id}")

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
        absent = await self.calls.absent(self.settings.preflight_timeout_s)
        if absent:
            raise Rejected(f"preflight failed, the arm will not move: not alive: {absent}")
        if req.scenario is not None:
            try:
                await self.bus.call(ep.SIM_RESET, req.scenario)
            except RpcError as exc:
                raise Rejected(f"cannot set up the scenario: {exc}") from exc
        missing = await self.calls.preflight()
        if missing:
            raise Rejected("preflight failed, the arm will not move: " + "; ".join(missing))
        run_id = time.strftime("r%Y%m%d-%H%M%S-") + uuid.uuid4().hex[:6]
        folder = self.runs_dir / run_id
        journal = Journal(folder / "journal.jsonl")
        entry = journal.append(RunCreated(run_id=run_id, create=req))
        rec = replay([entry], folder)
        run = LiveRun(rec, journal)
        self._spawn(run)
        self.events.emit(rec, "state", "run created")
        return self.public(rec)

    async def confirm(self, req: PlanConfirm) -> RunPublic:
        run = self._live(req.run_id)
        if run.rec.state is not RunPhase.await_confirm:
            raise _conflict(run.rec, "AWAIT_CONFIRM")
        plan = req.plan or run.rec.plan
        assert plan is not None
        if (why := plan.contradiction()) is not None:
            raise Rejected(why)
        self.loop.confirm(run, plan, req.duration_s)
        return self.public(run.rec)

    async def give_feedback(self, req: Feedback) -> RunPublic:
        structured = req.collection_criterion or req.reset_criterion or req.physical_reset
        if asks_undo(req.utterance) and not structured:
            return await self._undo(req)
        run = self._live(req.run_id)
        if run.rec.state is not RunPhase.await_feedback or run.rec.alert is None:
            raise _conflict(run.rec, "AWAIT_FEEDBACK")
        message, change = await self.desk.answer(
            run, run.rec.alert.phase, run.rec.alert.episode_index, req
        )
        if run.rec.state is RunPhase.await_feedback:  # not understood: still waiting
            return self.public(run.rec, message, change)
        run.feedback.put_nowait(req)
        return self.public(run.rec, message, change)

    async def _undo(self, req: Feedback) -> RunPublic:
        """ "undo", in any state of the run (an ALERT waiting stays waiting)."""
        rec = self._find(req.run_id)
        live = self.active if self.active and self.active.rec is rec and not rec.finished else None
        message, change = await self.desk.undo(req, rec, live)
        return self.public(rec, message, change, undo=True)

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
        run.log(RunAborted(reason=req.reason))
        run.unpaused.set()
        self.events.emit(run.rec, "state", req.reason)
        return self.public(run.rec)

    async def pause(self, req: RunControl) -> RunPublic:
        run = self._live(req.run_id)
        if run.rec.paused:
            raise Rejected(
                f"run {req.run_id} is already paused",
                reason=RejectReason.conflict,
                state=run.rec.state.value,
            )
        run.log(Paused())
        run.unpaused.clear()
        self.events.emit(
            run.rec, "state", "paused: the attempt in flight finishes, then the run waits"
        )
        return self.public(run.rec)

    async def resume(self, req: RunControl) -> RunPublic:
        run = self._live(req.run_id)
        if not run.rec.paused:
            raise Rejected(
                f"run {req.run_id} is not paused",
                reason=RejectReason.conflict,
                state=run.rec.state.value,
            )
        run.log(Resumed())
        run.unpaused.set()
        self.events.emit(run.rec, "state", "resumed")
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

    def _live(self, run_id: str) -> LiveRun:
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
