"""Small control messages the bus tests and services share."""

from __future__ import annotations

from schemas.base import Message, Wire

__all__ = ["Ping", "Pong", "Text"]


class Text(Message):
    """A line of text (logs, operator notes)."""

    text: str


class Ping(Wire):
    payload: str = ""
    delay_s: float = 0.0


class Pong(Wire):
    payload: str
    served_by: str
