"""The policy service's own requests (``policy/rpc/load``); runs use ``TaskBatch``."""

from __future__ import annotations

from typing import Any

from pydantic import Field

from schemas.base import Wire

__all__ = ["PolicyInfo", "PolicyLoad"]


class PolicyLoad(Wire):
    path: str = Field(min_length=1)  # weights written by services.policy.model.save_policy


class PolicyInfo(Wire):
    path: str | None
    loaded: bool
    info: dict[str, Any] = Field(default_factory=dict)  # training facts (samples, loss)
