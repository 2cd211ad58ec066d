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
import zlib
from typing import Any

import numpy as np
from pydantic import TypeAdapter

from schemas import topics
from schemas.criteria import CollectionCriterion, ResetCriterion, ResetMode, render_prompt
from schemas.manipulation import (
    PerceiveRequest,
    PerceptionMeta,
    PickPlaceTask,
    TaskBatch,
    TaskBatchResult,
    TaskStatus,
)
from schemas.memory import (
    Correction,
    CorrectionContext,
    CorrectionKind,
    MemoryChange,
    MemoryEntry,
    MemoryList,
    MemoryQuery,
    OneShot,
    ParseRequest,
    PhysicalIntervention,
)
from schemas.rpc import RejectReason
from schemas.run import (
    AlertInfo,
    Collector,
    EpisodeList,
    EpisodeResult,
    ExecutionLabel,
    Feedback,
    OutcomeLabel,
    PhaseKind,
    Plan,
    PlanConfirm,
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
    GroundTruth,
    GroundTruthRequest,
    ObjectPlacement,
    PlaceRequest,
    SceneInfo,
    SceneInfoRequest,
    SceneState,
    SettleRequest,
)
from schemas.verification import Verdict, VerdictValue, VerifyRequest
from services.bus import Bus, Rejected, RpcError
from services.orchestrator.application import Round, apply_memory
from services.orchestrator.config import OrchestratorSettings
from services.orchestrator.layout import layout_seed, scatter_reset, scattered
from services.orchestrator.llm_planner import LLMPlanner
from services.orchestrator.planner import Observation, embedded_plan, save_plan
from z2s.imaging import encode_jpeg, to_b64
from z2s.journal import Journal, RunRecord, apply, replay
from z2s.summary import summarize

__all__ = ["OrchestratorService"]

log = logging.getLogger("z2s.orchestrator")

TELEOP_TRIES = 5  # demonstrations a teleoperator makes at most for one episode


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
        self.attempt = 0
        self.phase: PhaseKind | None = None

    def log(self, kind: str, **data: Any) -> dict[str, Any]:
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
        self._last_robot_s = 0.0

    # --- wiring --------------------------------------------------------------------------
    def _rpc(self, method: str) -> str:
        return topics.rpc(self.bus.cell, "orchestrator", method)

    def _key(self, service: str, method: str) -> str:
        return topics.rpc(self.bus.cell, service, method)

    async def setup(self) -> None:
        self.events = self.bus.publisher(
            topics.topic(self.bus.cell, "orchestrator", "events"), RunEvent
        )
        self.bus.serve(self._rpc("start"), RunCreate, self.start)
        self.bus.serve(self._rpc("confirm"), PlanConfirm, self.confirm)
        self.bus.serve(self._rpc("feedback"), Feedback, self.give_feedback)
        self.bus.serve(self._rpc("status"), RunQuery, self.status)
        self.bus.serve(self._rpc("list"), RunQuery, self.list_runs)
        self.bus.serve(self._rpc("abort"), RunAbort, self.abort)
        self.bus.serve(self._rpc("pause"), RunControl, self.pause)
        self.bus.serve(self._rpc("resume"), RunControl, self.resume)
        self.bus.serve(self._rpc("episodes"), RunQuery, self.episodes)
        self.watcher = self.bus.watch_alive()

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
    def public(self, rec: RunRecord, message: str = "") -> RunPublic:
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
            message=message or rec.message,
        )

    def _emit(self, rec: RunRecord, kind: str, text: str = "", **data: Any) -> None:
        self.events.put(
            RunEvent(
                header=self.events.header(run_id=rec.run_id),
                run_id=rec.run_id,
                kind=kind,
                state=rec.state,
                text=text,
                data=data,
            )
        )  # type: ignore[arg-type]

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
        needed = set(self.settings.required_services)
        absent = await self.watcher.wait_for(needed, self.settings.preflight_timeout_s)
        if absent:
            raise Rejected(f"preflight failed, the arm will not move: not alive: {sorted(absent)}")
        if req.scenario is not None:
            try:
                await self.bus.call(
                    self._key("sim", "reset"), req.scenario, SceneState, timeout_s=60
                )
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
        run = self._live(req.run_id)
        if run.rec.state is not RunPhase.await_feedback or run.rec.alert is None:
            raise _conflict(run.rec, "AWAIT_FEEDBACK")
        message = await self._apply_feedback(
            run, run.rec.alert.phase, run.rec.alert.episode_index, req
        )
        if run.rec.state is RunPhase.await_feedback:  # not understood: still waiting
            return self.public(run.rec, message)
        run.feedback.put_nowait(req)
        return self.public(run.rec, message)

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

    async def episodes(self, req: RunQuery) -> EpisodeList:
        """The run's episodes: the journal's labels, overlaid with the recorder's result.json
        (rating, offline relabels) where it has written one."""
        rec = self._find(req.run_id)
        out = []
        for ep in rec.episodes:
            path = rec.folder / "episodes" / ep.episode_id / "result.json"
            if path.exists():
                try:
                    ep = EpisodeResult.model_validate_json(path.read_bytes())
                except ValueError as exc:
                    log.warning("unreadable %s: %s", path, exc)
            out.append(ep)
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

        async def heard(key: str, kind: str) -> str | None:
            try:
                if kind == "joints":
                    async with self.bus.subscribe(key, JointState, maxsize=1) as sub:
                        await sub.next(t)
                else:
                    await self.bus.capture(key, CameraFrameMeta, t, skip=0)
            except TimeoutError:
                return f"topic {key} published nothing in {t:.0f} s"
            return None

        checks = [heard(topics.joint_states(self.bus.cell), "joints")]
        checks += [
            heard(topics.camera(self.bus.cell, c), "camera") for c in self.settings.required_cameras
        ]
        missing += [m for m in await asyncio.gather(*checks) if m]
        return missing

    # --- the loop ------------------------------------------------------------------------
    async def _loop(self, run: _Run) -> None:
        rec = run.rec
        try:
            while missing := await self.preflight():
                log.warning("run %s waits for preflight: %s", rec.run_id, missing)
                await asyncio.sleep(1.0)
            if rec.plan is None:
                await self._plan(run)
            if not rec.confirmed:
                if rec.create.auto_confirm:
                    assert rec.plan is not None
                    self._confirm(run, rec.plan, None)
                await run.confirmed.wait()
            for k in range(rec.create.target_episodes):
                await run.unpaused.wait()
                if rec.create.collector in (Collector.scripted, Collector.teleop):
                    await self._unverified_episode(run, k)
                    continue
                if (PhaseKind.collect.value, k) not in rec.passed:
                    await self._run_phase(run, PhaseKind.collect, k)
                if (PhaseKind.reset.value, k) not in rec.passed:
                    await self._run_phase(run, PhaseKind.reset, k)
            run.log("run_done")
            summary = summarize(rec)
            (rec.folder / "summary.json").write_text(summary.model_dump_json(indent=2))
            self._emit(rec, "summary", "run complete", summary=summary.model_dump(mode="json"))
        except asyncio.CancelledError:
            raise
        except Exception as exc:
            log.exception("run %s failed", rec.run_id)
            run.log("run_aborted", reason=f"orchestrator error: {exc}")
            self._emit(rec, "state", f"aborted: {exc}")

    async def _plan(self, run: _Run) -> None:
        rec = run.rec
        self._emit(rec, "state", "planning")
        info = await self.bus.call(self._key("sim", "scene_info"), SceneInfoRequest(), SceneInfo)
        positions: dict[str, tuple[float, float]] = {}
        for obj in info.objects:
            try:
                frame = await self.bus.call_frame(
                    self._key("perception", "perceive"),
                    PerceiveRequest(text_prompt=obj),
                    PerceptionMeta,
                    timeout_s=30,
                )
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

    async def _run_phase(self, run: _Run, phase: PhaseKind, k: int) -> None:
        rec = run.rec
        key = (phase.value, k)
        run.phase = phase
        while True:
            while rec.spent.get(key, 0) < rec.retry_limit:
                await run.unpaused.wait()
                attempt = rec.attempts_total.get(key, 0) + 1
                run.attempt = attempt
                rnd = await self._round(rec, phase, k)
                verify_only = rec.verify_only and phase is PhaseKind.reset
                run.log(
                    "attempt_started",
                    phase=phase.value,
                    k=k,
                    attempt=attempt,
                    applied=rnd.applied,
                    one_shot_used=bool(rec.pending_one_shot),
                    verify_only=verify_only,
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
                started = time.time_ns()
                t0 = time.monotonic()
                batch, exec_error = await self._command(rec, [] if verify_only else rnd.tasks)
                t1 = time.monotonic()
                rec.state = RunPhase.verify if phase is PhaseKind.collect else RunPhase.verify_reset
                self._emit(rec, "state", "verifying")
                criterion = self._criterion(rec, phase)
                fault = next(
                    (r for r in (batch.results if batch else []) if r.status is TaskStatus.fault),
                    None,
                )
                if fault is not None:  # the cell's physics failed, not the routine: no verdict
                    verdict = Verdict(
                        verdict=VerdictValue.unknown,
                        prompt=render_prompt(criterion),
                        justification=f"infrastructure: {fault.reason} (scene restored)",
                        infrastructure_error=True,
                    )
                else:
                    verdict = await self._verify(rec, criterion, phase, k, attempt)
                t2 = time.monotonic()
                episode = None
                if phase is PhaseKind.collect:
                    rec.state = RunPhase.record
                    episode = self._episode(rec, k, attempt, batch, exec_error, verdict, started)
                run.log(
                    "verdict",
                    phase=phase.value,
                    k=k,
                    attempt=attempt,
                    cell_fault=fault is not None,
                    timing={
                        "command_s": t1 - t0,
                        "verify_s": t2 - t1,
                        "attempt_s": time.monotonic() - t0,
                        "robot_s": self._robot_s(batch),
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
                if verdict.passed:
                    return
            await self._alert(run, phase, k)

    def _robot_s(self, batch: TaskBatchResult | None) -> float:
        """Sim seconds the last command took, settling included (0 when it never ran)."""
        return self._last_robot_s if batch is not None else 0.0

    async def _unverified_episode(self, run: _Run, k: int) -> None:
        """One episode of a baseline collector: one collection attempt, no verification, no
        retry, no language; the operator's part is charged as the collector defines it."""
        rec = run.rec
        assert rec.plan is not None
        key = (PhaseKind.collect.value, k)
        if key in rec.passed:
            return
        model = rec.create.human_time
        teleop = rec.create.collector is Collector.teleop
        run.phase, run.attempt = PhaseKind.collect, 1
        # the demonstrator redoes a demonstration that went wrong (each try is recorded and
        # charged); the scripted loop never knows, so it tries once
        tries = TELEOP_TRIES if teleop else 1
        for attempt in range(rec.attempts_total.get(key, 0) + 1, tries + 1):
            if teleop and rec.create.scenario is not None and (k > 0 or attempt > 1):
                await self._teleop_setup(rec, k, attempt)
            run.log(
                "attempt_started",
                phase=PhaseKind.collect.value,
                k=k,
                attempt=attempt,
                applied=[],
                collection=rec.plan.collection_criterion.model_dump(mode="json"),
                reset=rec.plan.reset_criterion.model_dump(mode="json"),
            )
            self._emit(
                rec,
                "attempt",
                f"collect {k + 1}/{rec.create.target_episodes} ({rec.create.collector.value})",
                phase="collect",
                k=k,
                attempt=attempt,
            )
            started = time.time_ns()
            batch, exec_error = await self._command(rec, list(rec.plan.collection))
            robot_s = self._robot_s(batch)
            done = True
            if teleop and attempt < tries:
                done = await self._looks_done(rec.plan)
            verdict = Verdict(
                verdict=VerdictValue.unknown,
                prompt="",
                justification=f"not verified ({rec.create.collector.value} collector)"
                + ("" if done else "; the demonstrator saw it fail and does it again"),
            )
            rec.state = RunPhase.record
            episode = self._episode(rec, k, attempt, batch, exec_error, verdict, started)
            episode = episode.model_copy(update={"counted": done})
            if teleop:
                run.log("human", what="teleoperation", duration_s=robot_s)
                run.log("human", what="physical", duration_s=model.teleop_overhead_s)
            run.log(
                "verdict",
                phase="collect",
                k=k,
                attempt=attempt,
                collected=done,
                timing={"robot_s": robot_s},
                verdict=verdict.model_dump(mode="json"),
                episode=episode.model_dump(mode="json"),
            )
            self._emit(
                rec,
                "episode",
                episode.episode_id,
                outcome=episode.outcome_label.value,
                counted=done,
                result=episode.model_dump(mode="json"),
            )
            if done:
                break
        if teleop:
            return
        # the scripted reset routine, once; the watching operator restores what it leaves
        rec.state = RunPhase.reset
        # (its reset is never checked, so the plan's scatter applies whatever the criterion)
        tasks = scatter_reset(
            rec.plan, ResetMode.all_outside, list(rec.plan.reset), layout_seed(rec.run_id, k)
        )
        batch, _ = await self._command(rec, tasks)
        reset_s = self._robot_s(batch)
        fixed = False
        try:
            truth = await self.bus.call(
                self._key("sim", "ground_truth"), GroundTruthRequest(), GroundTruth
            )
            left = [o.name for o in truth.objects if o.container or not o.on_table]
            if left:
                await self._physical_reset(rec)
                run.log("human", what="physical", duration_s=model.physical_intervention_s)
                fixed = True
        except RpcError as exc:
            log.warning("the monitor could not see the scene: %s", exc)
        run.log(
            "verdict",
            phase="reset",
            k=k,
            attempt=1,
            collected=True,
            timing={"robot_s": reset_s},
            verdict=Verdict(
                verdict=VerdictValue.unknown,
                prompt="",
                justification="not verified; "
                + ("restored by hand" if fixed else "left as the routine did"),
            ).model_dump(mode="json"),
            episode=None,
        )

    async def _teleop_setup(self, rec: RunRecord, k: int, attempt: int) -> None:
        """The demonstrator sets the scene up by hand: with a reset scatter, a layout from the
        same distribution the verified loop's resets produce; without, a fresh placement."""
        assert rec.plan is not None
        assert rec.create.scenario is not None
        try:
            if rec.plan.reset_scatter_m > 0 and rec.plan.reset_criterion.original_xy_m:
                truth = await self.bus.call(
                    self._key("sim", "ground_truth"), GroundTruthRequest(), GroundTruth
                )
                yaw = {o.name: o.yaw_rad for o in truth.objects}
                targets = scattered(
                    rec.plan.reset_criterion.original_xy_m,
                    rec.plan.container_xy_m,
                    rec.plan.reset_scatter_m,
                    layout_seed(rec.run_id, k, attempt),
                )
                placements = [
                    ObjectPlacement(name=n, x_m=x, y_m=y, yaw_rad=yaw.get(n, 0.0))
                    for n, (x, y) in targets.items()
                ]
                await self.bus.call(
                    self._key("sim", "place"), PlaceRequest(placements=placements), SceneState
                )
                return
            seed = rec.create.scenario.seed + k + 1000 * (attempt - 1)
            scene = rec.create.scenario.model_copy(update={"seed": seed})
            await self.bus.call(self._key("sim", "reset"), scene, SceneState, timeout_s=60)
        except RpcError as exc:
            log.warning("teleop scene set-up failed: %s", exc)

    async def _looks_done(self, plan: Plan) -> bool:
        """What a person demonstrating sees: every object mostly in its container."""
        try:
            truth = await self.bus.call(
                self._key("sim", "ground_truth"), GroundTruthRequest(), GroundTruth
            )
        except RpcError:
            return True
        states = {o.name: o for o in truth.objects}
        c = plan.collection_criterion
        return all(
            (o := states.get(n)) is not None
            and o.container == c.container_of(n)
            and o.fraction_inside > 0.5
            for n in c.objects
        )

    async def _memory(self) -> list[MemoryEntry]:
        try:
            return (
                await self.bus.call(
                    self._key("memory", "list"), MemoryQuery(), MemoryList, timeout_s=10
                )
            ).entries
        except RpcError as exc:
            log.warning("Corrective Memory unavailable, this round runs without it: %s", exc)
            return []

    async def _round(self, rec: RunRecord, phase: PhaseKind, k: int) -> Round:
        """The round's tasks and criteria: the plan with every matching memory entry applied;
        a reset's targets scattered for episode ``k`` where the plan and criterion allow it."""
        assert rec.plan is not None
        assert rec.base_collection is not None
        assert rec.base_reset is not None
        one_shot = [TypeAdapter(OneShot).validate_python(o) for o in rec.pending_one_shot]
        rnd = apply_memory(
            rec.plan, phase, rec.base_collection, rec.base_reset, await self._memory(), one_shot
        )
        if phase is PhaseKind.reset:
            seed = layout_seed(rec.run_id, k)
            rnd.tasks = scatter_reset(rec.plan, rnd.reset.mode, rnd.tasks, seed)
        return rnd

    async def _command(
        self, rec: RunRecord, tasks: list[PickPlaceTask]
    ) -> tuple[TaskBatchResult | None, str | None]:
        assert rec.plan is not None
        self._last_robot_s = 0.0
        if not tasks:
            return TaskBatchResult(results=[], completed=0, wall_time_s=0.0), None
        started = await self._sim_clock()
        # the policy replaces the collection routine only; resets stay scripted
        policy = rec.create.collector is Collector.policy and rec.state is RunPhase.collect
        service = "policy" if policy else "motion"
        try:
            batch = await self.bus.call(
                self._key(service, "run_tasks"),
                TaskBatch(tasks=tasks, mode=rec.plan.mode),
                TaskBatchResult,
                timeout_s=self.settings.phase_timeout_s,
            )
        except RpcError as exc:
            return None, f"infrastructure: {exc}"
        try:
            state = await self.bus.call(
                self._key("sim", "settle"),
                SettleRequest(seconds=self.settings.settle_s),
                SceneState,
                timeout_s=30,
            )
            if started is not None:
                self._last_robot_s = max(0.0, state.sim_time_s - started)
        except RpcError as exc:
            log.warning("settle failed: %s", exc)
        return batch, None

    async def _sim_clock(self) -> float | None:
        """The cell's clock (sim seconds) before a command: what the arms' time is measured by.
        Read from the scene state, which does not step the physics (None on hardware)."""
        try:
            truth = await self.bus.call(
                self._key("sim", "ground_truth"), GroundTruthRequest(), GroundTruth, timeout_s=30
            )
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
                self._key("verification", "verify"),
                VerifyRequest(criterion=criterion, seed=seed),
                Verdict,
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
        batch: TaskBatchResult | None,
        exec_error: str | None,
        verdict: Verdict,
        started: int,
    ) -> EpisodeResult:
        failed = None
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

    async def _alert(self, run: _Run, phase: PhaseKind, k: int) -> None:
        """Halt, raise the ALERT (once, even across a restart), wait for feedback."""
        rec = run.rec
        if rec.alert is None:  # not already raised before a restart
            info = AlertInfo(
                phase=phase,
                episode_index=k,
                attempts=rec.spent.get((phase.value, k), 0),
                reasons=self._recent_reasons(run, phase, k),
                raised_ns=time.time_ns(),
            )
            run.log("alert", phase=phase.value, k=k, alert=info.model_dump(mode="json"))
        alert = rec.alert
        assert alert is not None
        image = await self._head_jpeg()
        self._emit(
            rec,
            "alert",
            f"ALERT: {phase.value} failed {alert.attempts} times: " + " | ".join(alert.reasons),
            alert=alert.model_dump(mode="json"),
            image_jpeg_b64=image,
        )
        while rec.state is RunPhase.await_feedback:  # give_feedback journals it, then signals
            await run.feedback.get()

    def _recent_reasons(self, run: _Run, phase: PhaseKind, k: int) -> list[str]:
        out = []
        for e in run.journal.entries():
            if e["kind"] == "verdict" and e.get("phase") == phase.value and e.get("k") == k:
                out.append(e["verdict"]["justification"])
        return out[-run.rec.retry_limit :]

    async def _head_jpeg(self) -> str:
        try:
            frame = await self.bus.capture(
                topics.camera(self.bus.cell, "head"), CameraFrameMeta, 3.0
            )
        except TimeoutError:
            return ""
        return to_b64(encode_jpeg(np.asarray(frame.arrays["rgb"]), quality=70))

    async def _apply_feedback(self, run: _Run, phase: PhaseKind, k: int, fb: Feedback) -> str:
        """Journal the operator's answer; returns what was understood. A sentence with no
        structured edits goes through the correction service; "not understood" changes
        nothing and the run keeps waiting."""
        rec = run.rec
        model = rec.create.human_time
        run.log(
            "human",
            what="language",
            duration_s=fb.duration_s if fb.duration_s is not None else model.utterance_s,
        )
        data: dict[str, Any] = {"utterance": fb.utterance}
        message = "feedback applied; the phase resumes"
        structured = fb.collection_criterion or fb.reset_criterion or fb.physical_reset
        physical = fb.physical_reset
        if not structured:
            correction = await self._parse(run, phase, fb.utterance)
            message = correction.message
            if correction.kind is CorrectionKind.not_understood:
                return message
            if correction.entries or correction.edits:
                try:
                    await self.bus.call(
                        self._key("memory", "change"),
                        MemoryChange(
                            add=correction.entries,
                            edits=correction.edits,
                            source_utterance=fb.utterance,
                        ),
                        MemoryList,
                        timeout_s=10,
                    )
                except RpcError as exc:
                    raise Rejected(f"could not store the correction: {exc}") from exc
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
            await self._physical_reset(rec)
            run.log("human", what="physical", duration_s=model.physical_intervention_s)
            if phase is PhaseKind.reset:  # the person did the reset: check it, do not redo it
                data["verify_only"] = True
        run.log("feedback", phase=phase.value, k=k, **data)
        self._emit(rec, "feedback", f"{fb.utterance} -> {message}", phase=phase.value, k=k)
        return message

    async def _parse(self, run: _Run, phase: PhaseKind, utterance: str) -> Correction:
        rec = run.rec
        assert rec.plan is not None
        ctx = CorrectionContext(
            phase=phase.value,
            attempts=rec.alert.attempts if rec.alert else 0,
            reasons=rec.alert.reasons if rec.alert else [],
            objects=list(rec.plan.objects),
            containers=list(rec.plan.containers),
        )
        try:
            return await self.bus.call(
                self._key("correction", "parse"),
                ParseRequest(utterance=utterance, context=ctx, memory=await self._memory()),
                Correction,
                timeout_s=60,
            )
        except RpcError as exc:
            return Correction(
                kind=CorrectionKind.not_understood,
                message=f"the correction service is unavailable ({exc}); "
                "nothing was changed, please answer again",
            )

    async def _physical_reset(self, rec: RunRecord) -> None:
        """The operator put the objects back by hand (in sim: teleported to their origins)."""
        c = rec.reset_criterion
        if c is None or not c.original_xy_m:
            return
        placements = [
            ObjectPlacement(name=n, x_m=x, y_m=y) for n, (x, y) in c.original_xy_m.items()
        ]
        try:
            await self.bus.call(
                self._key("sim", "place"), PlaceRequest(placements=placements), SceneState
            )
        except RpcError as exc:
            log.warning("physical reset in sim failed: %s", exc)
