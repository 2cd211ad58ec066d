"""Settings of the recording service (environment prefix ``Z2S_RECORDING_``)."""

from __future__ import annotations

from pathlib import Path

from pydantic import AliasChoices, Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from services.bus.config import REPO_ROOT

__all__ = ["RecordingSettings"]


class RecordingSettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_RECORDING_", extra="ignore")

    # Same folder as the orchestrator's: episodes land in <data_dir>/runs/<run>/episodes/.
    data_dir: Path = Field(
        default=REPO_ROOT / "var",
        validation_alias=AliasChoices("Z2S_RECORDING_DATA_DIR", "Z2S_DATA_DIR"),
    )
    # Cameras recorded during an episode's motion.
    cameras: list[str] = Field(default_factory=lambda: ["head", "left_wrist", "right_wrist"])
    # Live Foxglove WebSocket view: host and port (port 0: off).
    live_host: str = "127.0.0.1"
    live_port: int = Field(default=8765, ge=0, le=65535)
    # How long to wait for each final observation after the verdict (s).
    final_timeout_s: float = Field(default=3.0, gt=0)
