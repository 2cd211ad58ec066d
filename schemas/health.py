"""Small control messages the bus tests and services share."""

from __future__ import annotations

from pydantic import Field

from schemas.base import Message, Wire

__all__ = ["Ping", "Pong", "StorageHealth", "Text"]


class Text(Message):
    """A line of text (logs, operator notes)."""

    text: str


class StorageHealth(Message):
    """The recorder's disk, published about once a second: free space under its data dir and
    the write that failed last (``None`` once space is back). ``failed_episode_ids``: episodes
    whose recording broke off on a write error (not complete: the run must not count them)."""

    data_dir: str
    free_mb: float
    write_error: str | None = None
    failed_episode_ids: list[str] = Field(default_factory=list)


class Ping(Wire):
    payload: str = ""
    delay_s: float = 0.0


class Pong(Wire):
    payload: str
    served_by: str
