"""Settings of the correction service (environment prefix ``Z2S_CORRECTION_``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = ["CorrectionSettings"]


class CorrectionSettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_CORRECTION_", extra="ignore")

    # "rules": the rule parser (sentence embeddings + hand rules), offline; "learned": the
    # trained reader (services/correction/weights), offline; "llm": an OpenAI-compatible LLM,
    # with the rule parser behind it when it fails.
    backend: Literal["rules", "learned", "llm"] = "rules"
    # Base URL of the OpenAI-compatible API (before /chat/completions), for backend=llm.
    llm_base_url: str | None = None
    llm_model: str = "gpt-4o-mini"
    llm_api_key: str | None = None
    llm_timeout_s: float = Field(default=30.0, gt=0)
    # Below this intent similarity the rule parser answers "not understood".
    threshold: float = Field(default=0.5, ge=0, le=1)

    @model_validator(mode="after")
    def _llm_needs_url(self) -> CorrectionSettings:
        if self.backend == "llm" and not self.llm_base_url:
            raise ValueError(
                "backend=llm needs Z2S_CORRECTION_LLM_BASE_URL, e.g. http://127.0.0.1:8000/v1"
            )
        return self
