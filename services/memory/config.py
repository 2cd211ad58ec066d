"""Settings of the memory service (environment prefix ``Z2S_MEMORY_``)."""

from __future__ import annotations

from pathlib import Path

from pydantic import AliasChoices, Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from services.bus.config import REPO_ROOT

__all__ = ["MemorySettings"]


class MemorySettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_MEMORY_", extra="ignore")

    # The Markdown file; by default <data dir>/corrective_memory.md, shared by the cell's runs.
    path: Path | None = None
    data_dir: Path = Field(
        default=REPO_ROOT / "var",
        validation_alias=AliasChoices("Z2S_MEMORY_DATA_DIR", "Z2S_DATA_DIR"),
    )
    # How often a hand edit of the file is looked for (s).
    poll_s: float = Field(default=1.0, gt=0)

    def file(self) -> Path:
        return self.path or self.data_dir / "corrective_memory.md"
