"""Settings of the orchestrator (environment prefix ``Z2S_ORCHESTRATOR_``)."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import AliasChoices, Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from services.bus.config import REPO_ROOT
from z2s.cell_file import load_cell

__all__ = ["OrchestratorSettings"]


class OrchestratorSettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_ORCHESTRATOR_", extra="ignore")

    # Where runs live: <data_dir>/runs/<run_id>/{journal.jsonl, plan.yaml, episodes/...}.
    data_dir: Path = Field(
        default=REPO_ROOT / "var",
        validation_alias=AliasChoices("Z2S_ORCHESTRATOR_DATA_DIR", "Z2S_DATA_DIR"),
    )
    # Services that must be alive before the arm may move (default: the cell file's preflight).
    required_services: list[str] = Field(default_factory=lambda: load_cell().preflight.services)
    # Cameras whose topics must have published before the arm may move (idem).
    required_cameras: list[str] = Field(default_factory=lambda: load_cell().preflight.cameras)
    # How long preflight waits for services and topics (s).
    preflight_timeout_s: float = Field(default=10.0, gt=0)
    # How long an attempt waits for a required service that is away (crashed, restarting)
    # before it counts as an infrastructure problem; a few such in a row raise an ALERT (s).
    service_wait_s: float = Field(default=30.0, gt=0)
    # Room an episode needs on disk (MB): with less free under the data dir, or the recorder's,
    # the run waits (an infrastructure ALERT, no attempt spent) until there is room again.
    min_free_mb: float = Field(default=64.0, ge=0)
    # Sim time to let the scene settle after a phase's command (s).
    settle_s: float = Field(default=0.5, ge=0)
    # Timeout of one phase command (a batch of pick-and-place tasks), wall seconds.
    phase_timeout_s: float = Field(default=600.0, gt=0)
    # "embedded" planner, or "llm": an OpenAI-compatible LLM writes the plan (validated).
    planner: Literal["embedded", "llm"] = "embedded"
    planner_llm_base_url: str | None = None
    planner_llm_model: str = "gpt-4o-mini"
    planner_llm_api_key: str | None = None
    # Timeout of one verification call (s).
    verify_timeout_s: float = Field(default=60.0, gt=0)
    # Collectors beyond the verified loop, by import path ("package.module:NAME"), e.g. the
    # experiments' baselines; a run names one in its ``collector``.
    collectors: list[str] = Field(default_factory=list)
    # What a restore "by hand" does: "sim" moves the objects back (simulation), "person"
    # nothing (on hardware a person does it).
    hands: Literal["sim", "person"] = "sim"
