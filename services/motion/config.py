"""Settings of the motion service (environment prefix ``Z2S_MOTION_``)."""

from __future__ import annotations

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = ["MotionSettings"]


class MotionSettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_MOTION_", extra="ignore")

    # Timeout of one grasp-planning call (s).
    grasp_timeout_s: float = Field(default=30.0, gt=0)
    # Extra wall time allowed per trajectory beyond its duration (s), then the call fails.
    execute_margin_s: float = Field(default=20.0, gt=0)
    # How long to wait for the first joint state at start of a batch (s).
    joint_state_timeout_s: float = Field(default=5.0, gt=0)
