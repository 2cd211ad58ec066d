"""Typed RPC error replies.

A queryable never answers with silence: a request that does not validate, or a handler that
raises, produces an :class:`RpcErrorReply` sent as a Zenoh error reply. The caller turns it into
an exception naming the service, the call and the reason.
"""

from __future__ import annotations

from enum import StrEnum

from schemas.base import Wire

__all__ = ["RejectReason", "RpcErrorKind", "RpcErrorReply"]


class RpcErrorKind(StrEnum):
    invalid_request = "invalid_request"  # the request failed schema validation
    handler_error = "handler_error"  # the handler raised
    rejected = "rejected"  # the handler refused the request on purpose (guards, state)


class RejectReason(StrEnum):
    """Why a ``rejected`` request was refused, for callers that map it (the gateway: 404/409)."""

    not_found = "not_found"  # the request names something that does not exist
    conflict = "conflict"  # the request is illegal in the target's current state
    guard = "guard"  # a safety or validity guard refused it


class RpcErrorReply(Wire):
    kind: RpcErrorKind
    service: str
    method: str
    message: str
    error_type: str | None = None
    reason: RejectReason | None = None  # for kind ``rejected``
    state: str | None = None  # the target's state when ``reason`` is ``conflict``
