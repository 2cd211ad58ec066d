"""Settings of the verification service (environment prefix ``Z2S_VERIFICATION_``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = ["VerifySettings"]


class VerifySettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_VERIFICATION_", extra="ignore")

    # "embedded": the scene judge on the simulator's state; "vlm": an OpenAI-compatible VLM.
    backend: Literal["embedded", "vlm"] = "embedded"
    # Base URL of the OpenAI-compatible API (the part before /chat/completions).
    vlm_base_url: str | None = None
    # Model name sent in each request.
    vlm_model: str = "gpt-4o-mini"
    # API key (sent as a bearer token; never logged).
    vlm_api_key: str | None = None
    # Timeout of one VLM call (s); past it the verdict is UNKNOWN (infrastructure).
    vlm_timeout_s: float = Field(default=30.0, gt=0)

    @model_validator(mode="after")
    def _vlm_needs_url(self) -> VerifySettings:
        if self.backend == "vlm" and not self.vlm_base_url:
            raise ValueError(
                "backend=vlm needs Z2S_VERIFICATION_VLM_BASE_URL, e.g. http://127.0.0.1:8000/v1"
            )
        return self
