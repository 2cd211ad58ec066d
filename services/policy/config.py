"""Settings of the policy service (environment prefix ``Z2S_POLICY_``)."""

from __future__ import annotations

from pathlib import Path

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = ["PolicySettings"]


class PolicySettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_POLICY_", extra="ignore")

    # Weights to load at start (``policy/rpc/load`` swaps them at run time); none: refuse runs.
    path: Path | None = None
    close_hold_s: float = Field(default=0.6, gt=0)  # gripper closing at the grasp keyframe
    open_hold_s: float = Field(default=0.4, gt=0)
    torch_threads: int = Field(default=2, ge=1)
