"""Base models shared by every message on the bus.

Invariants:
- every model crossing a process boundary forbids unknown fields, so a typo in a producer is an
  error at the consumer, never a silently ignored field;
- times are integers in nanoseconds (``*_ns``) or floats in seconds (``*_s``); lengths in metres
  (``*_m``); angles in radians (``*_rad``) unless a name says otherwise.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

__all__ = ["Header", "Message", "Wire", "load_yaml_model", "now_ns"]


def now_ns() -> int:
    """Wall-clock time in integer nanoseconds since the Unix epoch."""
    return time.time_ns()


class Wire(BaseModel):
    """Base of every model that crosses a process boundary."""

    model_config = ConfigDict(extra="forbid", frozen=False, validate_assignment=False)


class Header(Wire):
    """Provenance of one message.

    ``seq`` counts messages per publisher from 0; ``stamp_ns`` is when the payload was produced
    (sim time for simulator state, wall time otherwise, as the topic documents).
    """

    stamp_ns: int = Field(default_factory=now_ns, ge=0)
    cell: str = Field(min_length=1)
    run_id: str | None = None
    episode_id: str | None = None
    seq: int = Field(default=0, ge=0)
    source: str = Field(min_length=1)


class Message(Wire):
    """A bus message: a header plus a typed body defined by the subclass."""

    header: Header


_M = TypeVar("_M", bound=BaseModel)


def load_yaml_model(path: Path, model: type[_M], error: type[ValueError]) -> _M:
    """A YAML file validated as ``model``; ``error`` names the file and the first bad field
    (``<file>: cameras.head.width_px: Input should be greater than 0``)."""
    try:
        return model.model_validate(yaml.safe_load(path.read_text(encoding="utf-8")))
    except (OSError, yaml.YAMLError) as exc:
        raise error(f"{path}: {exc}") from exc
    except ValidationError as exc:
        e = exc.errors()[0]
        where = ".".join(str(p) for p in e["loc"])
        raise error(f"{path}: {where}: {e['msg']}" if where else f"{path}: {e['msg']}") from exc
