"""Settings of the grasp service (environment prefix ``Z2S_GRASP_``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = ["GraspSettings"]


class GraspSettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_GRASP_", extra="ignore")

    # "embedded": antipodal sampling on the cloud; "http": an AnyGrasp-style endpoint.
    backend: Literal["embedded", "http"] = "embedded"
    # URL of the grasp endpoint (backend=http).
    http_url: str | None = None
    # Timeout of one perception call (s); a capture waits for a fresh head frame.
    perception_timeout_s: float = Field(default=15.0, gt=0)
    # Surface points sampled per target by the embedded sampler.
    samples: int = Field(default=48, ge=4, le=512)

    @model_validator(mode="after")
    def _http_needs_url(self) -> GraspSettings:
        if self.backend == "http" and not self.http_url:
            raise ValueError("backend=http needs Z2S_GRASP_HTTP_URL (the endpoint's URL)")
        return self
