"""The orchestrator's calls to the rest of the cell: each one effect, with its faults as data.

Preflight (services alive, topics publishing), the phase command on the motion or policy
service and the settling after it, the verifier, Corrective Memory, the correction service,
the scene as the planner sees it, and the disk. A call that fails comes back as data the pure
core decides on (an infrastructure error, an UNKNOWN verdict, a round without memory); nothing
here decides what it means.
"""

from __future__ import annotations

import asyncio
import logging
import shutil
import zlib
from pathlib import Path

import numpy as np
from pydantic import TypeAdapter

from schemas import endpoints as ep
from schemas.criteria import CollectionCriterion, ResetCriterion
from schemas.endpoints import FrameTopic, Topic
from schemas.health import StorageHealth
from schemas.manipulation import PerceiveRequest, PickPlaceTask, TaskBatch, TaskBatchResult
from schemas.memory import (
    AnswerKind,
    AnswerRequest,
    Correction,
    CorrectionContext,
    CorrectionKind,
    MemoryEntry,
    MemoryQuery,
    OneShot,
    ParseRequest,
)
from schemas.rpc import RejectReason
from schemas.run import PhaseKind
from schemas.sensors import CameraFrameMeta, JointState
from schemas.sim import GroundTruthRequest, SceneInfoRequest, SettleRequest
from schemas.verification import Verdict, VerifyRequest
from services.bus import Bus, RpcError, RpcRemoteError
from services.orchestrator.config import OrchestratorSettings
from services.orchestrator.machine import Runner, room_problem
from services.orchestrator.outcome import CommandOutcome, infrastructure_verdict
from z2s.embedded_planner import Observation
from z2s.imaging import encode_jpeg, to_b64
from z2s.journal import RunRecord
from z2s.plan_memory import Round, apply_memory
from z2s.reset_layout import layout_seed, scatter_reset

__all__ = ["CellCalls"]

log = logging.getLogger("z2s.orchestrator")

_RUNNER_ENDPOINT = {Runner.motion: ep.MOTION_RUN_TASKS, Runner.policy: ep.POLICY_RUN_TASKS}
_ONE_SHOT: TypeAdapter[OneShot] = TypeAdapter(OneShot)


class CellCalls:
    def __init__(self, bus: Bus, settings: OrchestratorSettings) -> None:
        self.bus = bus
        self.settings = settings
        self.runs_dir: Path = settings.data_dir / "runs"
        self.storage: StorageHealth | None = None

    def setup(self) -> None:
        self.watcher = self.bus.watch_alive()
        self._storage_sub = self.bus.subscribe(ep.STORAGE_HEALTH, maxsize=4)
        self.bus.spawn(self._storage_sub.run(self._on_storage), name="storage health")

    def _on_storage(self, h: StorageHealth) -> None:
        self.storage = h

    # --- preflight and the services an attempt needs -------------------------------------
    async def absent(self, timeout_s: float) -> list[str]:
        """The required services not alive within ``timeout_s``."""
        needed = set(self.settings.required_services)
        return sorted(await self.watcher.wait_for(needed, timeout_s))

    async def preflight(self) -> list[str]:
        """What is missing before the arm may move (empty: all clear)."""
        t = self.settings.preflight_timeout_s
        missing = [f"service {s!r} is not alive" for s in await self.absent(t)]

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

    # --- the disk --------------------------------------------------------------------------
    def room_problem(self) -> str | None:
        """Why an episode cannot be recorded now (a full disk), or None."""
        try:
            free = shutil.disk_usage(self.runs_dir).free / 1e6
        except OSError:
            free = 0.0
        return room_problem(
            free, str(self.settings.data_dir), self.storage, self.settings.min_free_mb
        )

    def broken_recordings(self) -> tuple[set[str], str]:
        """The episode ids whose recording broke off, and the recorder's write error."""
        h = self.storage
        if h is None:
            return set(), ""
        return set(h.failed_episode_ids), h.write_error or ""

    # --- a phase on the arms ---------------------------------------------------------------
    async def command(
        self,
        rec: RunRecord,
        tasks: list[PickPlaceTask],
        runner: Runner = Runner.motion,
        settle_s: float | None = None,
    ) -> CommandOutcome:
        """The phase's tasks on the arms, then the scene settles (``settle_s``, a memory rule's,
        or the setting's); the cell's seconds it took."""
        assert rec.plan is not None
        if not tasks:
            return CommandOutcome(
                TaskBatchResult(results=[], completed=0, wall_time_s=0.0), None, 0.0
            )
        started = await self._sim_clock()
        loop = asyncio.get_running_loop()
        busy_until = loop.time() + self.settings.service_wait_s
        while True:
            try:
                batch = await self.bus.call(
                    _RUNNER_ENDPOINT[runner],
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

    async def verify(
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
            return infrastructure_verdict(criterion, f"verifier unavailable: {exc}")

    async def head_jpeg(self) -> str:
        try:
            frame = await self.bus.capture(ep.camera("head"), ep.CAMERA_WAIT_S)
        except TimeoutError:
            return ""
        return to_b64(encode_jpeg(np.asarray(frame.arrays["rgb"]), quality=70))

    async def observe(self) -> Observation:
        """The scene as the planner sees it: the scene's description, each object where
        perception finds it, the containers and the arms' bases."""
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
        return Observation(
            scene=info.scene,
            objects=list(info.objects),
            positions=positions,
            containers=dict(info.container_centers_m),
            T_world_base={a.arm: np.asarray(a.T_world_base) for a in info.arms},
        )

    # --- Corrective Memory and the correction service --------------------------------------
    async def memory(self) -> list[MemoryEntry]:
        try:
            return (await self.bus.call(ep.MEMORY_LIST, MemoryQuery())).entries
        except RpcError as exc:
            log.warning("Corrective Memory unavailable, this round runs without it: %s", exc)
            return []

    async def round(
        self, rec: RunRecord, phase: PhaseKind, k: int, memory: list[MemoryEntry] | None = None
    ) -> Round:
        """The round's tasks and criteria: the plan with every matching memory entry applied;
        a reset's targets scattered for episode ``k`` where the plan and criterion allow it."""
        assert rec.plan is not None
        assert rec.base_collection is not None
        assert rec.base_reset is not None
        one_shot = [_ONE_SHOT.validate_python(o) for o in rec.pending_one_shot]
        rnd = apply_memory(
            rec.plan,
            phase,
            rec.base_collection,
            rec.base_reset,
            await self.memory() if memory is None else memory,
            one_shot,
        )
        if phase is PhaseKind.reset:
            seed = layout_seed(rec.run_id, k)
            rnd.tasks = scatter_reset(rec.plan, rnd.reset.mode, rnd.tasks, seed)
        return rnd

    async def answer(self, question: str, utterance: str) -> AnswerKind:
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

    async def parse(self, rec: RunRecord, phase: PhaseKind, utterance: str) -> Correction:
        """The correction service's reading of the operator's sentence, in the ALERT's
        context; with that service down, "not understood"."""
        assert rec.plan is not None
        k = rec.alert.episode_index if rec.alert else 0
        memory = await self.memory()  # one read: the round's arms and the parser see the same
        tasks = (await self.round(rec, phase, k, memory)).tasks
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
