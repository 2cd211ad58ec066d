"""The orchestrator's loop over the in-memory bus: the real service class, its real journal on
disk, and a scripted cell (sim, motion, verifier) answering the same typed endpoints."""

from __future__ import annotations

import asyncio
import json
from collections.abc import AsyncIterator, Awaitable, Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from schemas import endpoints as ep
from schemas.criteria import CollectionCriterion, Containment, ResetMode
from schemas.manipulation import TaskBatch, TaskBatchResult, TaskResult, TaskStatus
from schemas.memory import (
    Answer,
    AnswerRequest,
    ChangeRecord,
    Correction,
    CorrectionKind,
    CriterionEdit,
    MemoryChange,
    MemoryChanged,
    MemoryList,
    MemoryQuery,
    NewEntry,
    ParseRequest,
    Trigger,
)
from schemas.run import Feedback, PlanConfirm, RunCreate, RunPhase, RunPublic, RunQuery
from schemas.sensors import JointState
from schemas.sim import (
    Arm,
    ArmInfo,
    FailureKnobs,
    GroundTruth,
    GroundTruthRequest,
    PlaceRequest,
    SceneInfo,
    SceneInfoRequest,
    SceneState,
    SettleRequest,
)
from schemas.verification import Verdict, VerdictValue, VerifyRequest
from services.bus.memory import MemoryBus, MemoryNetwork
from services.correction.answers import read_answer
from services.orchestrator.config import OrchestratorSettings
from services.orchestrator.service import OrchestratorService
from z2s.robot.model import ARM_JOINTS

pytestmark = pytest.mark.unit


@dataclass
class ScriptedCell:
    """Sim, motion and verifier: the motion always completes, the verifier answers from a
    script (then YES), the sim's clock advances one second per command."""

    verdicts: list[VerdictValue]
    fault_on_batch: set[int] = field(default_factory=set)
    batches: list[TaskBatch] = field(default_factory=list)
    verified: list[VerifyRequest] = field(default_factory=list)
    placed: list[PlaceRequest] = field(default_factory=list)
    clock_s: float = 0.0
    memory_changes: list[MemoryChange] = field(default_factory=list)
    parsed: list[str] = field(default_factory=list)

    def serve(
        self, sim: MemoryBus, motion: MemoryBus, verify: MemoryBus, memory: MemoryBus
    ) -> None:
        sim.serve(ep.SIM_SCENE_INFO, self.scene_info)
        sim.serve(ep.SIM_GROUND_TRUTH, self.ground_truth)
        sim.serve(ep.SIM_SETTLE, self.settle)
        sim.serve(ep.SIM_PLACE, self.place)
        motion.serve(ep.MOTION_RUN_TASKS, self.run_tasks)
        verify.serve(ep.VERIFY, self.verify)
        memory.serve(ep.MEMORY_LIST, self.memory)
        memory.serve(ep.MEMORY_CHANGE, self.memory_change)
        memory.serve(ep.PARSE, self.parse)  # the correction service, in the memory's process
        memory.serve(ep.ANSWER, self.answer)
        self.joints = sim.publisher(ep.JOINT_STATES)

    async def publish_joints(self) -> None:
        names = [f"{a}_{j}" for a in ("left", "right") for j in ARM_JOINTS]
        while True:
            self.joints.put(
                JointState(header=self.joints.header(), names=names, position_rad=[0.0] * 12)
            )
            await asyncio.sleep(0.01)

    async def scene_info(self, _req: SceneInfoRequest) -> SceneInfo:
        arms = []
        for arm, y in ((Arm.left, 0.3), (Arm.right, -0.3)):
            T = np.eye(4)
            T[:3, 3] = (0.0, y, 0.15)
            arms.append(
                ArmInfo(
                    arm=arm,
                    joint_names=list(ARM_JOINTS),
                    T_world_base=T.tolist(),
                    home_rad=[0.0] * 6,
                )
            )
        return SceneInfo(
            scene="basket",
            arms=arms,
            cameras=[],
            containers=["basket"],
            container_centers_m={"basket": (0.3, 0.0)},
            objects=["banana"],
            segmentation_labels={},
            vocabulary={},
            knobs=FailureKnobs(),
        )

    async def ground_truth(self, _req: GroundTruthRequest) -> GroundTruth:
        return GroundTruth(sim_time_s=self.clock_s, objects=[], containers=[])

    async def settle(self, req: SettleRequest) -> SceneState:
        self.clock_s += req.seconds
        return SceneState(scene="basket", seed=0, sim_time_s=self.clock_s, objects=[])

    async def place(self, req: PlaceRequest) -> SceneState:
        self.placed.append(req)
        return SceneState(scene="basket", seed=0, sim_time_s=self.clock_s, objects=[])

    async def run_tasks(self, batch: TaskBatch) -> TaskBatchResult:
        self.batches.append(batch)
        self.clock_s += 1.0
        status = (
            TaskStatus.fault if len(self.batches) in self.fault_on_batch else TaskStatus.completed
        )
        results = [
            TaskResult(
                task=t, status=status, reason="object thrown" if status is TaskStatus.fault else ""
            )
            for t in batch.tasks
        ]
        done = sum(r.status is TaskStatus.completed for r in results)
        return TaskBatchResult(results=results, completed=done, wall_time_s=0.01)

    async def verify(self, req: VerifyRequest) -> Verdict:
        self.verified.append(req)
        value = self.verdicts.pop(0) if self.verdicts else VerdictValue.yes
        return Verdict(verdict=value, justification=f"scripted {value.value}", prompt="p")

    async def memory(self, _req: MemoryQuery) -> MemoryList:
        return MemoryList(entries=[], path="memory.md")

    async def memory_change(self, req: MemoryChange) -> MemoryChanged:
        self.memory_changes.append(req)
        rec = ChangeRecord(id="c-1", at="2026-01-01T00:00:00Z", text="Stored: a rule.")
        return MemoryChanged(entries=[], path="memory.md", change=rec, text=rec.text)

    async def answer(self, req: AnswerRequest) -> Answer:
        return read_answer(req)  # the correction service's own reading

    async def parse(self, req: ParseRequest) -> Correction:
        """An unsure parser: it reads every sentence back as 'partly inside counts'."""
        self.parsed.append(req.utterance)
        edit = CriterionEdit(phase="collect", containment=Containment.partly)
        entry = NewEntry(
            group="verification_prompts", trigger=Trigger(phase="collect"), correction=edit
        )
        return Correction(
            kind=CorrectionKind.read_back,
            entries=[entry],
            message="Did you mean: partly inside counts? Answer yes, no, or rephrase.",
        )


@dataclass
class Cell:
    cell: ScriptedCell
    client: MemoryBus
    orchestrator: OrchestratorService
    runs_dir: Path


MakeCell = Callable[..., Awaitable[Cell]]


@pytest.fixture
async def make_cell(tmp_path: Path) -> AsyncIterator[MakeCell]:
    buses: list[MemoryBus] = []
    tasks: list[asyncio.Task[None]] = []

    async def make(verdicts: list[VerdictValue], fault_on_batch: set[int] | None = None) -> Cell:
        net = MemoryNetwork("unit")
        sim, motion, verifier, memory, orch, client = (
            net.bus(s).open()
            for s in ("sim", "motion", "verification", "memory", "orchestrator", "gateway")
        )
        buses.extend([sim, motion, verifier, memory, orch, client])
        cell = ScriptedCell(list(verdicts), fault_on_batch or set())
        cell.serve(sim, motion, verifier, memory)
        tasks.append(asyncio.ensure_future(cell.publish_joints()))
        settings = OrchestratorSettings(
            Z2S_ORCHESTRATOR_DATA_DIR=tmp_path,
            required_services=["sim", "motion", "verification"],
            required_cameras=[],
            preflight_timeout_s=2.0,
            settle_s=0.5,
        )
        assert settings.data_dir == tmp_path
        service = OrchestratorService(orch, settings)
        await service.setup()
        return Cell(cell, client, service, tmp_path / "runs")

    yield make
    for t in tasks:
        t.cancel()
    for b in buses:
        b.close()


async def wait_state(bus: MemoryBus, run_id: str, *states: RunPhase) -> RunPublic:
    for _ in range(500):
        st = await bus.call(ep.RUN_STATUS, RunQuery(run_id=run_id))
        if st.state in states:
            return st
        await asyncio.sleep(0.01)
    raise AssertionError(f"run {run_id} never reached {states}: {st.state}")


async def start(c: Cell, **create: object) -> RunPublic:
    run = await c.client.call(ep.RUN_START, RunCreate.model_validate(create))
    await wait_state(c.client, run.run_id, RunPhase.await_confirm)
    await c.client.call(ep.RUN_CONFIRM, PlanConfirm(run_id=run.run_id))
    return run


def journal(c: Cell, run_id: str) -> list[dict[str, Any]]:
    lines = (c.runs_dir / run_id / "journal.jsonl").read_text().splitlines()
    return [json.loads(line) for line in lines]


async def test_alert_after_retry_budget_spent_then_feedback_resumes_to_done(
    make_cell: MakeCell,
) -> None:
    no = VerdictValue.no
    c = await make_cell([no, no, no])
    run = await start(c, target_episodes=2, retry_limit=3)
    st = await wait_state(c.client, run.run_id, RunPhase.await_feedback)
    assert st.alert is not None
    assert st.alert.phase == "collect"
    assert st.alert.attempts == 3
    assert st.alert.reasons == ["scripted NO"] * 3
    assert len(c.cell.verified) == 3  # the arm halted: nothing more was tried
    batches_at_alert = len(c.cell.batches)

    plan = st.plan
    assert plan is not None
    relaxed = plan.collection_criterion.model_copy(update={"containment": Containment.partly})
    reply = await c.client.call(
        ep.RUN_FEEDBACK,
        Feedback(
            run_id=run.run_id, utterance="partly inside is fine", collection_criterion=relaxed
        ),
    )
    assert reply.state is not RunPhase.await_feedback
    done = await wait_state(c.client, run.run_id, RunPhase.done)
    assert done.episodes_done == 2
    assert len(c.cell.batches) == batches_at_alert + 4  # collect + reset, twice
    criterion = c.cell.verified[3].criterion
    assert isinstance(criterion, CollectionCriterion)
    assert criterion.containment is Containment.partly

    entries = journal(c, run.run_id)
    episodes = [
        e["episode"]["episode_id"] for e in entries if e["kind"] == "verdict" and e.get("episode")
    ]
    assert len(episodes) == len(set(episodes)) == 5  # 3 failed + 2 good, none twice
    kinds = [e["kind"] for e in entries]
    assert kinds.count("alert") == 1
    assert kinds[-1] == "run_done"
    assert (c.runs_dir / run.run_id / "summary.json").exists()


async def test_a_cell_fault_is_an_unknown_outcome_not_charged(make_cell: MakeCell) -> None:
    c = await make_cell([], fault_on_batch={1})
    run = await start(c, target_episodes=1, retry_limit=1)
    done = await wait_state(c.client, run.run_id, RunPhase.done, RunPhase.await_feedback)
    assert done.state is RunPhase.done  # with a budget of one, the fault cost nothing
    verdicts = [e for e in journal(c, run.run_id) if e["kind"] == "verdict"]
    first = verdicts[0]
    assert first["cell_fault"] is True
    assert first["episode"]["outcome_label"] == "unknown"
    assert first["verdict"]["infrastructure_error"] is True
    assert len(c.cell.verified) == 2  # the faulted attempt was not judged


async def test_an_unknown_collector_is_refused(make_cell: MakeCell) -> None:
    from services.bus import RpcRemoteError

    c = await make_cell([])
    with pytest.raises(RpcRemoteError, match="unknown collector 'nobody'"):
        await c.client.call(ep.RUN_START, RunCreate(collector="nobody"))


async def test_a_scatter_the_reset_criterion_forbids_is_refused_at_confirmation(
    make_cell: MakeCell,
) -> None:
    """A plan that asks for fresh layouts and for every object back exactly where it started
    would silently record one layout; the confirmation says so and changes nothing."""
    from services.bus import RpcRemoteError

    c = await make_cell([])
    run = await c.client.call(ep.RUN_START, RunCreate())
    st = await wait_state(c.client, run.run_id, RunPhase.await_confirm)
    assert st.plan is not None
    assert st.plan.reset_criterion.mode is ResetMode.exact_positions
    scatter = st.plan.model_copy(update={"reset_scatter_m": 0.05})
    with pytest.raises(RpcRemoteError, match="contradict"):
        await c.client.call(ep.RUN_CONFIRM, PlanConfirm(run_id=run.run_id, plan=scatter))
    assert (await wait_state(c.client, run.run_id, RunPhase.await_confirm)).plan is not None
    relaxed = scatter.model_copy(deep=True)
    relaxed.reset_criterion.mode = ResetMode.all_outside
    await c.client.call(ep.RUN_CONFIRM, PlanConfirm(run_id=run.run_id, plan=relaxed))
    confirmed = [e for e in journal(c, run.run_id) if e["kind"] == "plan_confirmed"]
    assert [e["plan"]["reset_criterion"]["mode"] for e in confirmed] == ["all_outside"]


async def test_planning_survives_a_perception_that_is_down(make_cell: MakeCell) -> None:
    c = await make_cell([])
    # the cell serves no perception at all: the plan is made from the scene description
    run = await start(c, target_episodes=1)
    assert (await wait_state(c.client, run.run_id, RunPhase.done)).episodes_done == 1


async def test_an_unsure_reading_is_read_back_and_applied_only_after_yes(
    make_cell: MakeCell,
) -> None:
    no = VerdictValue.no
    c = await make_cell([no])
    run = await start(c, target_episodes=1, retry_limit=1)
    await wait_state(c.client, run.run_id, RunPhase.await_feedback)

    async def say(text: str) -> RunPublic:
        return await c.client.call(ep.RUN_FEEDBACK, Feedback(run_id=run.run_id, utterance=text))

    asked = await say("the half-in thing is whatever")
    assert asked.state is RunPhase.await_feedback  # nothing changed yet
    assert asked.message.startswith("Did you mean")
    assert asked.read_back == asked.message  # what the page and the phone show
    assert c.cell.memory_changes == []
    declined = await say("no")
    assert declined.state is RunPhase.await_feedback
    assert "nothing was changed" in declined.message
    assert c.cell.memory_changes == []
    await say("half in the basket is ok I guess")  # read back again
    confirmed = await say("yes")
    assert confirmed.state is not RunPhase.await_feedback
    assert confirmed.read_back is None
    (change,) = c.cell.memory_changes
    assert change.source_utterance == "half in the basket is ok I guess"  # not "yes"
    assert c.cell.parsed == ["the half-in thing is whatever", "half in the basket is ok I guess"]
    done = await wait_state(c.client, run.run_id, RunPhase.done)
    assert done.episodes_done == 1
    entries = journal(c, run.run_id)
    spoken = [e for e in entries if e["kind"] == "human" and e["what"] == "language"]
    assert len(spoken) == 4  # every utterance is charged, the "yes" and "no" included
