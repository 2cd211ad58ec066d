"""An in-memory bus with the :class:`~services.bus.Bus` interface, for fast unit tests of a
service's logic (several services in one asyncio loop, no Zenoh, no processes).

Everything still crosses the same codec: requests, replies and messages are encoded to bytes
and validated on the way in, handler errors come back as the same typed error replies
(:class:`RpcRemoteError` with ``kind``/``reason``), a key nobody serves raises
:class:`RpcUnavailableError` at once and a slow handler :class:`RpcTimeoutError`. What it does
not model is the network: no loss, no reordering, no separate processes (the ``bus`` and
``e2e`` test tiers cover those on real Zenoh).

    net = MemoryNetwork("cell0")
    async with net.bus("orchestrator") as bus: ...
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Awaitable, Callable
from dataclasses import dataclass
from typing import Any, TypeVar, overload

from pydantic import BaseModel, ValidationError

from schemas.endpoints import Endpoint, FrameEndpoint, FrameTopic, Topic
from schemas.rpc import RpcErrorKind, RpcErrorReply
from services.bus.bridge import AsyncBridge, Overflow
from services.bus.bus import AliveWatcher, Bus, BusState, FramePublisher, Publisher, Subscription
from services.bus.codec import (
    Frame,
    decode_frame,
    decode_model,
    encode_frame,
    encode_model,
    first_error,
)
from services.bus.errors import (
    BusClosedError,
    DecodeError,
    Rejected,
    RpcRemoteError,
    RpcTimeoutError,
    RpcUnavailableError,
)

__all__ = ["MemoryBus", "MemoryNetwork"]

log = logging.getLogger("z2s.bus.memory")

M = TypeVar("M", bound=BaseModel)
Req = TypeVar("Req", bound=BaseModel)
Rep = TypeVar("Rep", bound=BaseModel)


@dataclass(frozen=True, slots=True)
class _Payload:
    data: bytes

    def to_bytes(self) -> bytes:
        return self.data


@dataclass(frozen=True, slots=True)
class _Sample:
    """What :class:`Subscription` reads off a Zenoh sample: its key and payload bytes."""

    key_expr: str
    payload: _Payload


class MemoryNetwork:
    """The shared medium of one cell's in-memory buses (what a Zenoh router is to sessions)."""

    def __init__(self, cell: str = "cell0") -> None:
        self.cell = cell
        self.queryables: dict[str, Callable[[bytes], Awaitable[bytes]]] = {}
        self.subscribers: dict[str, list[AsyncBridge[Any]]] = {}
        self.alive: set[str] = set()
        self.watchers: list[AliveWatcher] = []

    def bus(self, service: str) -> MemoryBus:
        return MemoryBus(self, service)

    def _liveliness(self, service: str, joined: bool) -> None:
        if joined:
            self.alive.add(service)
        else:
            self.alive.discard(service)
        for w in self.watchers:
            w._apply(joined, service)

    def _publish(self, key: str, data: bytes) -> None:
        for bridge in list(self.subscribers.get(key, [])):
            bridge.push(_Sample(key, _Payload(data)))


class _Publisher(Publisher[M]):
    def __init__(self, bus: MemoryBus, key: str, model: type[M]) -> None:
        self.key, self.model, self._bus, self._net = key, model, bus, bus.net
        self._seq = 0

    def put(self, message: M) -> None:
        if not isinstance(message, self.model):
            raise TypeError(f"{self.key} carries {self.model.__name__}, got {type(message)!r}")
        self._bus._check_open()
        self._net._publish(self.key, encode_model(message))
        self._seq += 1


class _FramePublisher(FramePublisher[M]):
    def __init__(self, bus: MemoryBus, key: str, meta_type: type[M]) -> None:
        self.key, self.meta_type, self._bus, self._net = key, meta_type, bus, bus.net
        self._seq = 0

    @property
    def has_subscribers(self) -> bool:
        return bool(self._net.subscribers.get(self.key))

    def put(self, frame: Frame[M]) -> None:
        if not isinstance(frame.meta, self.meta_type):
            raise TypeError(f"{self.key} carries {self.meta_type.__name__} frames")
        self._bus._check_open()
        self._net._publish(self.key, encode_frame(frame))
        self._seq += 1


class MemoryBus(Bus):
    """One service's view of a :class:`MemoryNetwork`; the :class:`Bus` API, in process."""

    def __init__(  # no Zenoh session: the base class's constructor is not called
        self, net: MemoryNetwork, service: str, *, declare_alive: bool = True
    ) -> None:
        self.net, self.service, self.cell = net, service, net.cell
        self.state = BusState.NEW
        self._declare_alive = declare_alive
        self._keys: list[str] = []
        self._tasks: set[asyncio.Task[Any]] = set()
        self._subs: list[Subscription[Any]] = []

    # --- lifecycle -----------------------------------------------------------------------
    def open(self) -> MemoryBus:
        if self.state is not BusState.NEW:
            raise BusClosedError(f"bus of {self.service} is {self.state.value}; open it once")
        self.state = BusState.OPEN
        self._loop = asyncio.get_running_loop()  # Bus.capture and Bus.loop read it
        if self._declare_alive:
            self.net._liveliness(self.service, True)
        return self

    def close(self) -> None:
        if self.state is BusState.OPEN:
            for task in list(self._tasks):
                task.cancel()
            for sub in list(self._subs):
                sub.close()
            for key in self._keys:
                self.net.queryables.pop(key, None)
            if self._declare_alive:
                self.net._liveliness(self.service, False)
        self.state = BusState.CLOSED

    async def __aenter__(self) -> MemoryBus:
        return self.open()

    async def __aexit__(self, *exc: object) -> None:
        self.close()

    def _check_open(self) -> Any:
        if self.state is not BusState.OPEN:
            raise BusClosedError(f"bus of {self.service} is {self.state.value}")
        return None

    # --- pub/sub -------------------------------------------------------------------------
    def publisher(self, topic: Topic[M]) -> Publisher[M]:
        self._check_open()
        return _Publisher(self, topic.key(self.cell), topic.model)

    def frame_publisher(self, topic: FrameTopic[M]) -> FramePublisher[M]:
        self._check_open()
        return _FramePublisher(self, topic.key(self.cell), topic.meta)

    def _subscribe(
        self, key: str, decode: Callable[[bytes], Any], maxsize: int, overflow: Overflow
    ) -> Subscription[Any]:
        self._check_open()
        bridge: AsyncBridge[Any] = AsyncBridge(asyncio.get_running_loop(), maxsize, overflow)
        sub: Subscription[Any] = Subscription(key, decode, bridge)
        listeners = self.net.subscribers.setdefault(key, [])
        listeners.append(bridge)
        self._subs.append(sub)

        def gone() -> None:
            listeners.remove(bridge)
            self._subs.remove(sub)

        sub._on_close = gone
        return sub

    def subscribe(
        self, topic: Topic[M], *, maxsize: int = 64, overflow: Overflow = Overflow.BACKPRESSURE
    ) -> Subscription[M]:
        model = topic.model
        return self._subscribe(
            topic.key(self.cell), lambda b: decode_model(model, b), maxsize, overflow
        )

    def subscribe_frames(
        self, topic: FrameTopic[M], *, maxsize: int = 2, overflow: Overflow = Overflow.KEEP_NEWEST
    ) -> Subscription[Frame[M]]:
        meta = topic.meta
        return self._subscribe(
            topic.key(self.cell), lambda b: decode_frame(meta, b), maxsize, overflow
        )

    # --- RPC -----------------------------------------------------------------------------
    @overload
    def serve(
        self, endpoint: Endpoint[Req, Rep], handler: Callable[[Req], Awaitable[Rep]]
    ) -> None: ...

    @overload
    def serve(
        self, endpoint: FrameEndpoint[Req, M], handler: Callable[[Req], Awaitable[Frame[M]]]
    ) -> None: ...

    def serve(
        self,
        endpoint: Endpoint[Req, Any] | FrameEndpoint[Req, Any],
        handler: Callable[[Req], Awaitable[Any]],
    ) -> None:
        self._check_open()
        key = endpoint.key(self.cell)
        request_type, method, service = endpoint.request, endpoint.method, self.service

        def error(kind: RpcErrorKind, exc: BaseException, message: str) -> RpcRemoteError:
            return RpcRemoteError(
                key,
                RpcErrorReply(
                    kind=kind,
                    service=service,
                    method=method,
                    message=message,
                    error_type=type(exc).__name__,
                    reason=exc.reason if isinstance(exc, Rejected) else None,
                    state=exc.state if isinstance(exc, Rejected) else None,
                ),
            )

        async def answer(raw: bytes) -> bytes:
            try:
                request = request_type.model_validate_json(raw)
            except ValidationError as exc:
                msg = f"not a valid {request_type.__name__}: {first_error(exc)}"
                raise error(RpcErrorKind.invalid_request, exc, msg) from None
            try:
                reply = await handler(request)
            except Rejected as exc:
                raise error(RpcErrorKind.rejected, exc, str(exc)) from None
            except Exception as exc:
                log.exception("handler %s failed", key)
                raise error(
                    RpcErrorKind.handler_error, exc, str(exc) or type(exc).__name__
                ) from None
            return encode_frame(reply) if isinstance(reply, Frame) else encode_model(reply)

        self.net.queryables[key] = answer
        self._keys.append(key)

    async def _request(self, key: str, request: BaseModel, timeout_s: float | None) -> bytes:
        self._check_open()
        answer = self.net.queryables.get(key)
        if answer is None:
            raise RpcUnavailableError(key, "no service answers this key (is it running?)")
        try:
            return await asyncio.wait_for(answer(encode_model(request)), timeout_s)
        except TimeoutError:
            raise RpcTimeoutError(key, timeout_s or 0.0) from None

    async def call(
        self, endpoint: Endpoint[Req, Rep], request: Req, *, timeout_s: float | None = None
    ) -> Rep:
        key = endpoint.key(self.cell)
        body = await self._request(key, request, timeout_s or endpoint.timeout_s)
        try:
            return decode_model(endpoint.reply, body)
        except DecodeError as exc:
            raise RpcRemoteError(
                key,
                RpcErrorReply(
                    kind=RpcErrorKind.handler_error,
                    service=endpoint.service,
                    method=endpoint.method,
                    message=f"reply does not decode: {exc}",
                ),
            ) from exc

    async def call_frame(
        self, endpoint: FrameEndpoint[Req, M], request: Req, *, timeout_s: float | None = None
    ) -> Frame[M]:
        body = await self._request(
            endpoint.key(self.cell), request, timeout_s or endpoint.timeout_s
        )
        return decode_frame(endpoint.meta, body)

    # --- health --------------------------------------------------------------------------
    def watch_alive(
        self,
        on_join: Callable[[str], object] | None = None,
        on_leave: Callable[[str], object] | None = None,
    ) -> AliveWatcher:
        self._check_open()
        watcher = AliveWatcher(on_join, on_leave)
        for s in sorted(self.net.alive):
            watcher._apply(True, s)
        self.net.watchers.append(watcher)
        return watcher
