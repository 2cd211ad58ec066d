"""Experiment scenarios: a layout, its failure knobs, the human's success criterion, and the
simulated operator's sentences per failure mode, with the human-time model every data source is
charged with.

A scenario file (``sim/scenarios/<name>.yaml``) is the one source of these facts for the
experiment runner, the simulated operator and the baselines.
"""

from __future__ import annotations

from pathlib import Path

import yaml
from pydantic import Field

from schemas.base import Wire
from schemas.criteria import Containment
from schemas.run import HumanTimeModel, PhaseKind
from schemas.sim import FailureKnobs, GroundTruth, SceneReset

__all__ = [
    "ExpertKnowledge",
    "FailureMode",
    "HumanCriterion",
    "Scenario",
    "load_scenario",
    "scenario_names",
]

SCENARIO_DIR = Path(__file__).resolve().parents[1] / "sim" / "scenarios"


class HumanCriterion(Wire):
    """What the person labelling episodes calls a success (exact, from the sim state)."""

    container: str
    containment: Containment = Containment.fully
    # one object's own containment (overrides ``containment``), as in a collection criterion
    containment_by_object: dict[str, Containment] = Field(default_factory=dict)
    assignments: dict[str, str] = Field(default_factory=dict)  # object -> its container
    fully_fraction: float = Field(default=0.97, gt=0, le=1)  # "fully" means at least this
    partly_fraction: float = Field(default=0.05, ge=0, lt=1)  # "partly" means more than this

    def container_of(self, obj: str) -> str:
        return self.assignments.get(obj, self.container)

    def containment_of(self, obj: str) -> Containment:
        return self.containment_by_object.get(obj, self.containment)

    def success(self, truth: GroundTruth, objects: list[str]) -> bool:
        states = {o.name: o for o in truth.objects}
        for name in objects:
            o = states.get(name)
            if o is None or o.container != self.container_of(name):
                return False
            if self.containment_of(name) is Containment.fully:
                if o.fraction_inside < self.fully_fraction:
                    return False
            elif o.fraction_inside <= self.partly_fraction:
                return False
        return True

    def reset_success(self, truth: GroundTruth, objects: list[str]) -> bool:
        """The human's reset: every object back on the table, out of every container (where
        exactly does not matter to the person)."""
        states = {o.name: o for o in truth.objects}
        return all(
            n in states and states[n].on_table and states[n].container is None for n in objects
        )


class FailureMode(Wire):
    """One way the scenario fails and what the operator says about it."""

    name: str
    phase: PhaseKind
    # the ALERT matches when any of these (lower-case) fragments is in one of its reasons
    match: list[str] = Field(min_length=1)
    # what the simulated operator types, in order: the next one when the last was not
    # understood; empty: a physical fix only
    sentences: list[str] = Field(default_factory=list)
    physical: bool = False  # the operator (also) puts the scene back by hand


class ExpertKnowledge(Wire):
    """Plan edits an expert demonstrator makes without being told: descriptive prompts for
    names the segmenter misses, deeper grasps where depth reads short."""

    prompts: dict[str, str] = Field(default_factory=dict)  # object -> text prompt
    depth_offset_m: dict[str, float] = Field(default_factory=dict)  # object -> offset


class Scenario(Wire):
    name: str
    description: str
    instruction: str
    scene: str
    objects: list[str] = Field(min_length=1)
    seed: int = 0  # episode e of a source uses placement seed ``seed + e``
    knobs: FailureKnobs = Field(default_factory=FailureKnobs)
    # the plan's reset scatter the operator confirms (the placement distribution collection
    # covers and policies are deployed on: episode 0's layout, each object within this radius)
    reset_scatter_m: float = Field(default=0.0, ge=0.0, le=0.15)
    human_criterion: HumanCriterion
    failure_modes: list[FailureMode] = Field(default_factory=list)
    human_time: HumanTimeModel = Field(default_factory=HumanTimeModel)
    # what the scripted expert (the teleoperation stand-in) knows from the start
    expert: ExpertKnowledge = Field(default_factory=lambda: ExpertKnowledge())

    def reset(self, episode: int = 0) -> SceneReset:
        return SceneReset(
            scene=self.scene, objects=list(self.objects), seed=self.seed + episode, knobs=self.knobs
        )

    def failure_mode(self, phase: PhaseKind, reasons: list[str]) -> FailureMode | None:
        text = " ".join(reasons).lower()
        for mode in self.failure_modes:
            if mode.phase is phase and any(m in text for m in mode.match):
                return mode
        return None


def scenario_names() -> list[str]:
    return sorted(p.stem for p in SCENARIO_DIR.glob("*.yaml"))


def load_scenario(name_or_path: str | Path) -> Scenario:
    path = Path(name_or_path)
    if not path.suffix:
        path = SCENARIO_DIR / f"{name_or_path}.yaml"
    if not path.exists():
        raise FileNotFoundError(f"no scenario {name_or_path!r}; known: {scenario_names()}")
    return Scenario.model_validate(yaml.safe_load(path.read_text(encoding="utf-8")))
