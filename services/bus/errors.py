"""Errors of the bus layer.

::

    BusError                      anything the bus layer raises
    ├── BusConfigError            a bad Zenoh config or endpoint (fix-it message)
    ├── BusClosedError            use of a bus that is not open
    ├── DecodeError               bytes that are not the expected model / frame
    ├── Rejected                  raised by an RPC handler to refuse a request on purpose
    └── RpcError                  a call that did not produce a reply
        ├── RpcUnavailableError   no queryable answered the key (service not running)
        ├── RpcTimeoutError       the service did not answer within the call's timeout
        └── RpcRemoteError        the service answered with a typed error reply
            (``.reply`` holds the :class:`schemas.rpc.RpcErrorReply`)

Zenoh's own exceptions are translated at the boundary (``raise X(...) from exc``).
"""

from __future__ import annotations

from schemas.rpc import RejectReason, RpcErrorKind, RpcErrorReply

__all__ = [
    "BusClosedError",
    "BusConfigError",
    "BusError",
    "DecodeError",
    "Rejected",
    "RpcError",
    "RpcRemoteError",
    "RpcTimeoutError",
    "RpcUnavailableError",
]


class BusError(Exception):
    """Root of the bus layer's errors."""


class BusConfigError(BusError):
    pass


class BusClosedError(BusError):
    pass


class DecodeError(BusError):
    pass


class Rejected(BusError):
    """Raise inside an RPC handler to refuse a request with a reason (guards, wrong state).

    The caller receives :class:`RpcRemoteError` with kind ``rejected``, this message, and
    ``reason`` / ``state`` when given (``Rejected("...", reason=RejectReason.conflict,
    state="DONE")``), so a gateway can answer 404 or 409 without parsing the message.
    """

    def __init__(
        self, message: str, *, reason: RejectReason | None = None, state: str | None = None
    ) -> None:
        super().__init__(message)
        self.reason = reason
        self.state = state


class RpcError(BusError):
    def __init__(self, key: str, message: str) -> None:
        super().__init__(f"{key}: {message}")
        self.key = key


class RpcUnavailableError(RpcError):
    pass


class RpcTimeoutError(RpcError):
    def __init__(self, key: str, timeout_s: float) -> None:
        super().__init__(key, f"no reply within {timeout_s:.3g} s")
        self.timeout_s = timeout_s


class RpcRemoteError(RpcError):
    def __init__(self, key: str, reply: RpcErrorReply) -> None:
        super().__init__(
            key, f"{reply.service}.{reply.method} failed ({reply.kind.value}): {reply.message}"
        )
        self.reply = reply

    @property
    def kind(self) -> RpcErrorKind:
        return self.reply.kind
