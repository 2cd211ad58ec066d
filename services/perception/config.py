"""Settings of the perception service (environment prefix ``Z2S_PERCEPTION_``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = ["PerceptionSettings"]


class PerceptionSettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_PERCEPTION_", extra="ignore")

    # "embedded": the sim's object ids + a prompt vocabulary; "http": a SAM-style endpoint.
    backend: Literal["embedded", "http"] = "embedded"
    # URL of the HTTP segmentation endpoint (backend=http).
    http_url: str | None = None
    # API key sent as a bearer token to the endpoint, if it needs one.
    http_api_key: str | None = None
    # Timeout of one segmentation request (s).
    http_timeout_s: float = Field(default=10.0, gt=0)
    # Detections scoring below this are ignored.
    min_score: float = Field(default=0.5, ge=0, le=1)

    @model_validator(mode="after")
    def _http_needs_url(self) -> PerceptionSettings:
        if self.backend == "http" and not self.http_url:
            raise ValueError("backend=http needs Z2S_PERCEPTION_HTTP_URL (the endpoint's URL)")
        return self
