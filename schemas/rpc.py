"""Typed RPC error replies.

A queryable never answers with silence: a request that does not validate, or a handler that
raises, produces an :class:`RpcErrorReply` sent as a Zenoh error reply. The caller turns it into
an exception naming the service, the call and the reason.
"""

from __future__ import annotations

from enum import StrEnum

from schemas.base import Wire

__all__ = ["RpcErrorKind", "RpcErrorReply"]


class RpcErrorKind(StrEnum):
    invalid_request = "invalid_request"  # the request failed schema validation
    handler_error = "handler_error"  # the handler raised
    rejected = "rejected"  # the handler refused the request on purpose (guards, state)


class RpcErrorReply(Wire):
    kind: RpcErrorKind
    service: str
    method: str
    message: str
    error_type: str | None = None
