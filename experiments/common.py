"""What the experiments share: bus calls to the cell, the human labeller, plans for a scene."""

from __future__ import annotations

import datetime as dt
import zlib
from pathlib import Path
from typing import Any

import numpy as np

from schemas import endpoints as ep
from schemas.manipulation import TaskBatch, TaskBatchResult
from schemas.memory import (
    Correction,
    CorrectionContext,
    MemoryEntry,
    ParseRequest,
)
from schemas.run import EpisodeResult, PhaseKind, Plan
from schemas.scenario import Scenario
from schemas.sim import (
    GroundTruth,
    GroundTruthRequest,
    SceneInfoRequest,
    SceneReset,
    SceneState,
    SettleRequest,
)
from schemas.verification import Verdict, VerifyRequest
from services.bus import Bus
from z2s.embedded_planner import Observation, embedded_plan
from z2s.plan_memory import Round, apply_memory

__all__ = [
    "EpisodeLabel",
    "case_seed",
    "corrected_round",
    "ground_truth",
    "label_episodes",
    "plan_for_scene",
    "reset_scene",
    "run_tasks",
    "verify",
]


async def reset_scene(bus: Bus, scene: SceneReset) -> SceneState:
    return await bus.call(ep.SIM_RESET, scene, timeout_s=60)


async def ground_truth(bus: Bus) -> GroundTruth:
    return await bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())


async def run_tasks(bus: Bus, batch: TaskBatch, service: str = "motion") -> TaskBatchResult:
    endpoint = ep.POLICY_RUN_TASKS if service == "policy" else ep.MOTION_RUN_TASKS
    out = await bus.call(endpoint, batch)
    await bus.call(ep.SIM_SETTLE, SettleRequest(seconds=0.5))
    return out


async def verify(bus: Bus, criterion: Any, seed: int) -> Verdict:
    return await bus.call(ep.VERIFY, VerifyRequest(criterion=criterion, seed=seed), timeout_s=120)


async def plan_for_scene(bus: Bus, instruction: str) -> Plan:
    """The embedded planner's plan for the scene as it is (positions from the sim state, as
    an ideal perception would give them)."""
    info = await bus.call(ep.SIM_SCENE_INFO, SceneInfoRequest())
    truth = await ground_truth(bus)
    obs = Observation(
        scene=info.scene,
        objects=list(info.objects),
        positions={o.name: (o.position_m[0], o.position_m[1]) for o in truth.objects},
        containers=dict(info.container_centers_m),
        T_world_base={a.arm: np.asarray(a.T_world_base) for a in info.arms},
    )
    return embedded_plan(instruction, obs)


async def corrected_round(
    bus: Bus, plan: Plan, phase: PhaseKind, sentences: list[str], reasons: list[str]
) -> tuple[Round, list[Correction]]:
    """The plan's round after the operator's sentences went through the correction service and
    were applied as Corrective Memory entries would be."""
    entries: list[MemoryEntry] = []
    parsed = []
    for i, text in enumerate(sentences):
        ctx = CorrectionContext(
            phase=phase.value,
            attempts=3,
            reasons=reasons,
            objects=list(plan.objects),
            containers=list(plan.containers),
        )
        c = await bus.call(
            ep.PARSE, ParseRequest(utterance=text, context=ctx, memory=entries), timeout_s=60
        )
        parsed.append(c)
        for j, e in enumerate(c.entries):
            entries.append(
                MemoryEntry(
                    id=f"x{i}-{j}",
                    group=e.group,
                    trigger=e.trigger,
                    correction=e.correction,
                    scope=e.scope,
                    source_utterance=text,
                    created=dt.datetime.now(dt.UTC).isoformat(),
                )
            )
    rnd = apply_memory(plan, phase, plan.collection_criterion, plan.reset_criterion, entries, [])
    return rnd, parsed


class EpisodeLabel:
    """One recorded episode with the human's label from its final scene state."""

    def __init__(self, folder: Path, scenario: Scenario) -> None:
        self.folder = folder
        self.result = EpisodeResult.model_validate_json((folder / "result.json").read_text())
        truth_path = folder / "final" / "ground_truth.json"
        self.truth = (
            GroundTruth.model_validate_json(truth_path.read_text()) if truth_path.exists() else None
        )
        self.human_success = bool(
            self.truth is not None
            and scenario.human_criterion.success(self.truth, scenario.objects)
        )


def label_episodes(run_dir: Path, scenario: Scenario) -> list[EpisodeLabel]:
    return [
        EpisodeLabel(f.parent, scenario)
        for f in sorted((run_dir / "episodes").glob("*/result.json"))
    ]


def case_seed(*parts: object) -> int:
    return zlib.crc32(":".join(map(str, parts)).encode())
