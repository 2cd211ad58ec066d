"""Settings of the motion service (environment prefix ``Z2S_MOTION_``)."""

from __future__ import annotations

from pathlib import Path

from pydantic import AliasChoices, Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from schemas.bindings import BINDINGS_FILE, load_bindings
from schemas.workspace import WorkspaceGuards

__all__ = ["MotionSettings"]


class MotionSettings(BaseSettings):
    model_config = SettingsConfigDict(
        env_prefix="Z2S_MOTION_", extra="ignore", populate_by_name=True
    )

    # Timeout of one grasp-planning call (s).
    grasp_timeout_s: float = Field(default=30.0, gt=0)
    # Extra wall time allowed per trajectory beyond its duration (s), then the call fails.
    execute_margin_s: float = Field(default=20.0, gt=0)
    # How long to wait for the first joint state at start of a batch (s).
    joint_state_timeout_s: float = Field(default=5.0, gt=0)
    # The hardware bindings file: its workspace guards bound every task and trajectory.
    bindings: Path = Field(
        default=BINDINGS_FILE, validation_alias=AliasChoices("Z2S_MOTION_BINDINGS", "Z2S_BINDINGS")
    )

    def guards(self) -> WorkspaceGuards:
        return load_bindings(self.bindings).guards
