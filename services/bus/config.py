"""Bus settings: which cell, and how to reach the Zenoh router.

Read from the environment (prefix ``Z2S_``) or passed in. The router endpoint is the only thing
that differs between one machine and several: ``Z2S_ZENOH_CONNECT=tcp/10.0.0.5:7447``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

from schemas.topics import validate_chunk

__all__ = ["BusSettings", "zenoh_config_json"]

REPO_ROOT = Path(__file__).resolve().parents[2]


class BusSettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_", extra="ignore")

    # Work cell name; the first chunk under z2s/ of every key this process uses.
    cell: str = "cell0"
    # Zenoh JSON5 config file; relative paths are resolved against the repository root.
    zenoh_config: Path = REPO_ROOT / "deploy" / "zenoh-local.json5"
    # Router endpoints to connect to; overrides the config file's connect/endpoints when set.
    zenoh_connect: Annotated[list[str], NoDecode] = Field(default_factory=list)
    # Zenoh session mode of this process ("peer" on one machine, "client" on a thin host).
    zenoh_mode: Literal["peer", "client", "router"] | None = None
    # Default RPC timeout in seconds when a call does not pass its own.
    rpc_timeout_s: float = Field(default=10.0, gt=0)

    @field_validator("cell")
    @classmethod
    def _cell_is_one_chunk(cls, v: str) -> str:
        return validate_chunk(v, "Z2S_CELL")

    @field_validator("zenoh_connect", mode="before")
    @classmethod
    def _split_endpoints(cls, v: Any) -> Any:
        if isinstance(v, str):
            v = v.strip()
            if v.startswith("["):
                return json.loads(v)
            return [e.strip() for e in v.split(",") if e.strip()]
        return v

    @field_validator("zenoh_connect")
    @classmethod
    def _endpoints_have_protocol(cls, v: list[str]) -> list[str]:
        for e in v:
            if "/" not in e:
                raise ValueError(
                    f"endpoint {e!r} needs a protocol prefix, e.g. 'tcp/127.0.0.1:7447'"
                )
        return v

    @field_validator("zenoh_config")
    @classmethod
    def _config_exists(cls, v: Path) -> Path:
        p = v if v.is_absolute() else REPO_ROOT / v
        if not p.is_file():
            raise ValueError(f"Zenoh config {p} not found; set Z2S_ZENOH_CONFIG to a json5 file")
        return p


def zenoh_config_json(settings: BusSettings) -> dict[str, str]:
    """Overrides to insert into the loaded Zenoh config, as JSON5 values by config path."""
    out: dict[str, str] = {}
    if settings.zenoh_connect:
        out["connect/endpoints"] = json.dumps(settings.zenoh_connect)
    if settings.zenoh_mode:
        out["mode"] = json.dumps(settings.zenoh_mode)
    return out
