"""Experiment configurations (``experiments/configs/<name>.yaml``)."""

from __future__ import annotations

from pathlib import Path

import yaml
from pydantic import Field

from schemas.base import Wire
from schemas.retry import RETRY_LIMIT_DEFAULT, RetryCount
from schemas.run import PhaseKind

__all__ = ["ExperimentConfig", "load_config"]

CONFIG_DIR = Path(__file__).resolve().parent / "configs"


class Exp1Config(Wire):
    scenario: str
    episodes: int = Field(ge=1)
    retry_limit: RetryCount = RETRY_LIMIT_DEFAULT


class VerifierSetting(Wire):
    scenario: str
    phase: PhaseKind
    failure_mode: str


class Exp2Config(Wire):
    verifier_cases: int = Field(ge=1)
    settings: list[VerifierSetting]
    objects: list[str]
    attempts: int = Field(ge=1)
    segmentation_gaps: list[str] = Field(default_factory=list)
    depth_bias_mm: float = 0.0
    aliases: dict[str, str] = Field(default_factory=dict)
    depth_offsets: dict[str, float] = Field(default_factory=dict)
    arm_attempts: int = Field(default=5, ge=1)


class Exp3Config(Wire):
    iterations: int = Field(ge=1)
    trials: int = Field(ge=1)


class FlywheelConfig(Wire):
    episodes: int = Field(ge=1)
    # the simulated operator aborts the policy's run after this many ALERTs (None: 4 per
    # episode, plus 4)
    max_alerts: int | None = Field(default=None, ge=0)


class ExperimentConfig(Wire):
    name: str
    seed: int = 0
    exp1: Exp1Config
    exp2: Exp2Config
    exp3: Exp3Config
    flywheel: FlywheelConfig


def load_config(name_or_path: str) -> ExperimentConfig:
    path = Path(name_or_path)
    if not path.suffix:
        path = CONFIG_DIR / f"{name_or_path}.yaml"
    return ExperimentConfig.model_validate(yaml.safe_load(path.read_text(encoding="utf-8")))
