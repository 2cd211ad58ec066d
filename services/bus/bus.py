"""The typed bus: pydantic models over Zenoh key expressions, bridged to asyncio.

This module and its siblings in ``services.bus`` are the only code that imports ``zenoh``.

- :meth:`Bus.publisher` / :meth:`Bus.subscribe`: JSON-encoded pydantic messages;
  :meth:`Bus.frame_publisher` / :meth:`Bus.subscribe_frames`: binary sensor frames.
- :meth:`Bus.serve` / :meth:`Bus.call`: request/reply over queryables with typed requests,
  typed replies, typed error replies and a timeout on every call.
- :meth:`Bus.watch_alive`: liveliness of the cell's services (each open bus declares one token).

A payload that does not decode on a subscribed key is logged with its key and dropped; the
subscription goes on. A :class:`Bus` is opened inside a running asyncio loop and used from it.
"""

from __future__ import annotations

import asyncio
import contextlib
import inspect
import logging
import time
from collections.abc import AsyncIterator, Awaitable, Callable, Coroutine
from enum import Enum
from typing import Any, Generic, TypeVar, overload

import zenoh
from pydantic import BaseModel, ValidationError

from schemas import topics
from schemas.base import Header
from schemas.endpoints import Endpoint, FrameEndpoint, FrameTopic, Topic
from schemas.rpc import RpcErrorKind, RpcErrorReply
from services.bus.bridge import AsyncBridge, Overflow
from services.bus.codec import (
    Frame,
    decode_frame,
    decode_model,
    encode_frame,
    encode_model,
    first_error,
)
from services.bus.config import BusSettings, zenoh_config_json
from services.bus.errors import (
    BusClosedError,
    BusConfigError,
    DecodeError,
    Rejected,
    RpcRemoteError,
    RpcTimeoutError,
    RpcUnavailableError,
)

__all__ = [
    "AliveWatcher",
    "Bus",
    "BusState",
    "FramePublisher",
    "Publisher",
    "Subscription",
]

log = logging.getLogger("z2s.bus")

M = TypeVar("M", bound=BaseModel)
Req = TypeVar("Req", bound=BaseModel)
Rep = TypeVar("Rep", bound=BaseModel)
T = TypeVar("T")

# A missing queryable answers "no reply" at once; a reply this much before the deadline
# means nobody was there rather than a slow service.
_UNAVAILABLE_BEFORE_FRACTION = 0.8


class BusState(Enum):
    NEW = "new"
    OPEN = "open"
    CLOSED = "closed"


def load_zenoh_config(settings: BusSettings) -> zenoh.Config:
    try:
        conf = zenoh.Config.from_file(str(settings.zenoh_config))
        for path, value in zenoh_config_json(settings).items():
            conf.insert_json5(path, value)
    except zenoh.ZError as exc:
        raise BusConfigError(f"bad Zenoh config {settings.zenoh_config}: {exc}") from exc
    return conf


class Publisher(Generic[M]):
    """Publishes one model type on one key; stamps ``seq`` on the messages' headers."""

    def __init__(self, bus: Bus, key: str, model: type[M], pub: zenoh.Publisher) -> None:
        self.key, self.model, self._bus, self._pub = key, model, bus, pub
        self._seq = 0

    def header(self, **context: Any) -> Header:
        """A header for the next message: this cell and service, now, the next ``seq``."""
        return self._bus.header(seq=self._seq, **context)

    def put(self, message: M) -> None:
        if not isinstance(message, self.model):
            raise TypeError(f"{self.key} carries {self.model.__name__}, got {type(message)!r}")
        self._bus._check_open()
        self._pub.put(encode_model(message))
        self._seq += 1


class FramePublisher(Generic[M]):
    """Publishes binary frames (typed meta + arrays) on one key."""

    def __init__(self, bus: Bus, key: str, meta_type: type[M], pub: zenoh.Publisher) -> None:
        self.key, self.meta_type, self._bus, self._pub = key, meta_type, bus, pub
        self._seq = 0

    def header(self, **context: Any) -> Header:
        return self._bus.header(seq=self._seq, **context)

    @property
    def has_subscribers(self) -> bool:
        """Whether anyone subscribes to this key now (lets a camera skip unwatched renders)."""
        status: Any = self._pub.matching_status  # a MatchingStatus (the stubs say bool)
        return bool(status.matching)

    def put(self, frame: Frame[M]) -> None:
        if not isinstance(frame.meta, self.meta_type):
            raise TypeError(f"{self.key} carries {self.meta_type.__name__} frames")
        self._bus._check_open()
        self._pub.put(encode_frame(frame))
        self._seq += 1


class Subscription(Generic[T]):
    """An async iterator of decoded messages from one key expression.

    Undecodable payloads are logged with their key and counted in :attr:`invalid`.
    """

    def __init__(
        self,
        key: str,
        decode: Callable[[bytes], T],
        bridge: AsyncBridge[zenoh.Sample],
    ) -> None:
        self.key = key
        self._decode = decode
        self._bridge = bridge
        self._sub: zenoh.Subscriber[Any] | None = None
        self._on_close: Callable[[], None] | None = None
        self.invalid = 0

    @property
    def dropped(self) -> int:
        """Messages dropped because the consumer fell behind (keep-newest streams)."""
        return self._bridge.dropped

    def __aiter__(self) -> AsyncIterator[T]:
        return self

    async def __anext__(self) -> T:
        while True:
            sample = await self._bridge.get()
            try:
                return self._decode(sample.payload.to_bytes())
            except DecodeError as exc:
                self.invalid += 1
                log.warning("dropped payload on %s: %s", sample.key_expr, exc)

    async def next(self, timeout_s: float) -> T:
        """The next message; ``TimeoutError`` after ``timeout_s``, ``BusClosedError`` once the
        subscription is closed."""
        try:
            return await asyncio.wait_for(self.__anext__(), timeout_s)
        except StopAsyncIteration:
            raise BusClosedError(f"subscription to {self.key} is closed") from None

    async def run(self, handler: Callable[[T], Awaitable[None] | None]) -> None:
        """Call ``handler`` for every message until the subscription closes."""
        async for msg in self:
            result = handler(msg)
            if inspect.isawaitable(result):
                await result

    def close(self) -> None:
        if self._sub is not None:
            self._sub.undeclare()
            self._sub = None
        if not self._bridge.closed:
            self._bridge.close()
        if self._on_close is not None:
            self._on_close()
            self._on_close = None

    async def __aenter__(self) -> Subscription[T]:
        return self

    async def __aexit__(self, *exc: object) -> None:
        self.close()


class AliveWatcher:
    """Which services of the cell are alive, from their liveliness tokens.

    ``on_join`` / ``on_leave`` run on the loop with the service name; a coroutine they return is
    scheduled as a task. A killed process leaves when its connection drops (milliseconds); a hung
    one only when the Zenoh lease expires.
    """

    def __init__(
        self,
        on_join: Callable[[str], object] | None = None,
        on_leave: Callable[[str], object] | None = None,
    ) -> None:
        self.alive: set[str] = set()
        self._on_join, self._on_leave = on_join, on_leave
        self._changed = asyncio.Event()
        self._sub: zenoh.Subscriber[Any] | None = None
        self._tasks: set[asyncio.Task[Any]] = set()

    def _apply(self, joined: bool, service: str) -> None:
        if joined:
            self.alive.add(service)
        else:
            self.alive.discard(service)
        cb = self._on_join if joined else self._on_leave
        if cb is not None:
            result = cb(service)
            if inspect.iscoroutine(result):
                task = asyncio.ensure_future(result)
                self._tasks.add(task)
                task.add_done_callback(self._tasks.discard)
        self._changed.set()
        self._changed = asyncio.Event()

    async def wait_until(self, predicate: Callable[[set[str]], bool], timeout_s: float) -> bool:
        """Wait until ``predicate(alive)`` holds; ``False`` if it does not within ``timeout_s``."""
        deadline = time.monotonic() + timeout_s
        while not predicate(self.alive):
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return False
            try:
                await asyncio.wait_for(self._changed.wait(), remaining)
            except TimeoutError:
                return predicate(self.alive)
        return True

    async def wait_for(self, services: set[str], timeout_s: float) -> set[str]:
        """Wait for all ``services``; returns those still missing (empty set: all alive)."""
        await self.wait_until(lambda alive: services <= alive, timeout_s)
        return services - self.alive

    def close(self) -> None:
        if self._sub is not None:
            self._sub.undeclare()
            self._sub = None


class Bus:
    """One Zenoh session of one service in one cell, used from one asyncio loop.

    Lifecycle: ``NEW`` → :meth:`open` → ``OPEN`` → :meth:`close` → ``CLOSED``; using a bus
    that is not open raises :class:`BusClosedError`. Prefer ``async with Bus(...) as bus``.
    """

    def __init__(self, settings: BusSettings, service: str, *, declare_alive: bool = True) -> None:
        self.settings = settings
        self.service = topics.validate_chunk(service, "service")
        self.cell = settings.cell
        self.state = BusState.NEW
        self._declare_alive = declare_alive
        self._session: zenoh.Session | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._entities: list[Any] = []
        self._closables: list[Subscription[Any] | AliveWatcher] = []
        self._tasks: set[asyncio.Task[Any]] = set()
        self._alive_token: zenoh.LivelinessToken | None = None

    # --- lifecycle -----------------------------------------------------------------------
    def open(self) -> Bus:
        if self.state is not BusState.NEW:
            raise BusClosedError(f"bus of {self.service} is {self.state.value}; open it once")
        self._loop = asyncio.get_running_loop()
        conf = load_zenoh_config(self.settings)
        try:
            self._session = zenoh.open(conf)
        except zenoh.ZError as exc:
            raise BusConfigError(f"cannot open a Zenoh session: {exc}") from exc
        self.state = BusState.OPEN
        if self._declare_alive:
            self.declare_alive()
        return self

    def declare_alive(self) -> None:
        """Declare this service's liveliness token ``z2s/<cell>/alive/<service>`` (once)."""
        session = self._check_open()
        if self._alive_token is None:
            self._alive_token = session.liveliness().declare_token(
                topics.alive(self.cell, self.service)
            )
            self._entities.append(self._alive_token)

    def close(self) -> None:
        if self.state is not BusState.OPEN:
            self.state = BusState.CLOSED
            return
        for task in list(self._tasks):
            task.cancel()
        for c in list(self._closables):  # closing removes a subscription from the list
            c.close()
        for entity in reversed(self._entities):
            try:
                entity.undeclare()
            except zenoh.ZError as exc:  # already gone with its peer
                log.debug("undeclare failed: %s", exc)
        self._entities.clear()
        assert self._session is not None
        self._session.close()
        self.state = BusState.CLOSED

    async def __aenter__(self) -> Bus:
        return self.open()

    async def __aexit__(self, *exc: object) -> None:
        self.close()

    def _check_open(self) -> zenoh.Session:
        if self.state is not BusState.OPEN or self._session is None:
            raise BusClosedError(f"bus of {self.service} is {self.state.value}")
        return self._session

    @property
    def session(self) -> zenoh.Session:
        """The raw Zenoh session, for benchmarks comparing against the typed layer."""
        return self._check_open()

    @property
    def loop(self) -> asyncio.AbstractEventLoop:
        assert self._loop is not None
        return self._loop

    def header(self, *, seq: int = 0, **context: Any) -> Header:
        return Header(cell=self.cell, source=self.service, seq=seq, **context)

    # --- pub/sub -------------------------------------------------------------------------
    def publisher(self, topic: Topic[M]) -> Publisher[M]:
        """Control messages on ``topic``: reliable, blocking (never dropped) under congestion."""
        key, model = topic.key(self.cell), topic.model
        pub = self._check_open().declare_publisher(
            key, congestion_control=zenoh.CongestionControl.BLOCK
        )
        self._entities.append(pub)
        return Publisher(self, key, model, pub)

    def frame_publisher(self, topic: FrameTopic[M]) -> FramePublisher[M]:
        """Sensor frames on ``topic``: dropped rather than queued when the network is congested."""
        key, meta_type = topic.key(self.cell), topic.meta
        pub = self._check_open().declare_publisher(
            key, congestion_control=zenoh.CongestionControl.DROP
        )
        self._entities.append(pub)
        return FramePublisher(self, key, meta_type, pub)

    def _subscribe(
        self, key: str, decode: Callable[[bytes], T], maxsize: int, overflow: Overflow
    ) -> Subscription[T]:
        session = self._check_open()
        bridge: AsyncBridge[zenoh.Sample] = AsyncBridge(self.loop, maxsize, overflow)
        sub = Subscription(key, decode, bridge)
        sub._sub = session.declare_subscriber(
            key, zenoh.handlers.Callback(bridge.push, indirect=False)
        )
        self._closables.append(sub)
        sub._on_close = lambda: self._closables.remove(sub)
        return sub

    def subscribe(
        self,
        topic: Topic[M],
        *,
        maxsize: int = 64,
        overflow: Overflow = Overflow.BACKPRESSURE,
    ) -> Subscription[M]:
        """Messages on ``topic``; control traffic applies backpressure by default."""
        model = topic.model
        return self._subscribe(
            topic.key(self.cell), lambda b: decode_model(model, b), maxsize, overflow
        )

    def subscribe_frames(
        self,
        topic: FrameTopic[M],
        *,
        maxsize: int = 2,
        overflow: Overflow = Overflow.KEEP_NEWEST,
    ) -> Subscription[Frame[M]]:
        """Sensor frames on ``topic``; keeps the newest ``maxsize`` by default."""
        meta = topic.meta
        return self._subscribe(
            topic.key(self.cell), lambda b: decode_frame(meta, b), maxsize, overflow
        )

    async def capture(self, topic: FrameTopic[M], timeout_s: float, *, skip: int = 1) -> Frame[M]:
        """A frame produced after this call: subscribe on demand, drop ``skip`` frames that
        may have been in flight, return the next. ``TimeoutError`` if the topic stays silent."""
        loop = self.loop
        deadline = loop.time() + timeout_s
        async with self.subscribe_frames(topic, maxsize=1) as sub:
            for _ in range(skip):
                await sub.next(max(0.0, deadline - loop.time()))
            return await sub.next(max(0.0, deadline - loop.time()))

    def spawn(self, coro: Awaitable[None], name: str | None = None) -> asyncio.Task[None]:
        """Run ``coro`` as a task owned by the bus; cancelled on close, errors logged."""
        task: asyncio.Task[None] = asyncio.ensure_future(coro)
        if name:
            task.set_name(name)
        self._tasks.add(task)
        task.add_done_callback(self._task_done)
        return task

    def _task_done(self, task: asyncio.Task[Any]) -> None:
        self._tasks.discard(task)
        if not task.cancelled() and task.exception() is not None:
            log.error("task %s failed", task.get_name(), exc_info=task.exception())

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
        """Answer queries on ``endpoint`` with ``await handler(request)``.

        The reply is the endpoint's model (JSON) or, for a :class:`FrameEndpoint`, a
        :class:`Frame` (binary, for sensor data). A request that does not validate, or a handler
        that raises, gets a typed :class:`RpcErrorReply`; the handler only sees valid requests.
        """
        session = self._check_open()
        loop = self.loop
        key = endpoint.key(self.cell)
        method = endpoint.method
        request_type = endpoint.request

        async def answer(query: zenoh.Query) -> None:
            try:
                try:
                    raw = query.payload.to_bytes() if query.payload is not None else b""
                    request = request_type.model_validate_json(raw)
                except ValidationError as exc:
                    self._reply_error(
                        query, method, RpcErrorKind.invalid_request, exc, request_type
                    )
                    return
                try:
                    reply = await handler(request)
                except Rejected as exc:
                    self._reply_error(query, method, RpcErrorKind.rejected, exc)
                    return
                except Exception as exc:
                    log.exception("handler %s failed", key)
                    self._reply_error(query, method, RpcErrorKind.handler_error, exc)
                    return
                body = encode_frame(reply) if isinstance(reply, Frame) else encode_model(reply)
                query.reply(query.key_expr, body)
            finally:
                query.drop()

        queryable = session.declare_queryable(
            key, zenoh.handlers.Callback(_QueryDispatch(answer, loop), indirect=False)
        )
        self._entities.append(queryable)

    def _reply_error(
        self,
        query: zenoh.Query,
        method: str,
        kind: RpcErrorKind,
        exc: BaseException,
        request_type: type[BaseModel] | None = None,
    ) -> None:
        if isinstance(exc, ValidationError):
            name = request_type.__name__ if request_type else "request"
            message = f"not a valid {name}: {first_error(exc)}"
        else:
            message = str(exc) or type(exc).__name__
        err = RpcErrorReply(
            kind=kind,
            service=self.service,
            method=method,
            message=message,
            error_type=type(exc).__name__,
            reason=exc.reason if isinstance(exc, Rejected) else None,
            state=exc.state if isinstance(exc, Rejected) else None,
        )
        query.reply_err(encode_model(err))

    async def call(
        self,
        endpoint: Endpoint[Req, Rep],
        request: Req,
        *,
        timeout_s: float | None = None,
    ) -> Rep:
        """Send ``request`` to ``endpoint`` and return its typed reply.

        Waits ``timeout_s`` or, when None, the endpoint's declared timeout. Raises
        :class:`RpcUnavailableError` (nobody serves it), :class:`RpcTimeoutError` (no reply in
        time) or :class:`RpcRemoteError` (a typed error reply).
        """
        key = endpoint.key(self.cell)
        body = await self._request(key, request, timeout_s or endpoint.timeout_s)
        try:
            return decode_model(endpoint.reply, body)
        except DecodeError as exc:
            raise self._undecodable(key, exc) from exc

    async def call_frame(
        self,
        endpoint: FrameEndpoint[Req, M],
        request: Req,
        *,
        timeout_s: float | None = None,
    ) -> Frame[M]:
        """Like :meth:`call`, for an endpoint that replies with a binary :class:`Frame`."""
        key = endpoint.key(self.cell)
        body = await self._request(key, request, timeout_s or endpoint.timeout_s)
        try:
            return decode_frame(endpoint.meta, body)
        except DecodeError as exc:
            raise self._undecodable(key, exc) from exc

    @staticmethod
    def _undecodable(key: str, exc: DecodeError) -> RpcRemoteError:
        parts = key.split("/")
        return RpcRemoteError(
            key,
            RpcErrorReply(
                kind=RpcErrorKind.handler_error,
                service=parts[2] if len(parts) > 2 else key,
                method=parts[-1],
                message=f"reply does not decode: {exc}",
            ),
        )

    async def _request(self, key: str, request: BaseModel, timeout_s: float | None) -> bytes:
        session = self._check_open()
        timeout = self.settings.rpc_timeout_s if timeout_s is None else timeout_s
        loop = self.loop
        fut: asyncio.Future[zenoh.Reply | None] = loop.create_future()

        def settle(value: zenoh.Reply | None) -> None:
            if not fut.done():
                fut.set_result(value)

        answered = False

        def on_reply(reply: zenoh.Reply) -> None:  # Zenoh thread
            nonlocal answered
            if not answered:  # the first reply wins; later ones (if any) are ignored
                answered = True
                loop.call_soon_threadsafe(settle, reply)

        def on_done() -> None:  # Zenoh thread, after the last reply
            if not answered:
                loop.call_soon_threadsafe(settle, None)

        start = time.monotonic()
        session.get(
            key,
            zenoh.handlers.Callback(on_reply, on_done, indirect=False),
            payload=encode_model(request),
            timeout=timeout,
            target=zenoh.QueryTarget.BEST_MATCHING,
        )
        try:
            reply = await asyncio.wait_for(fut, timeout + 0.5)
        except TimeoutError:
            raise RpcTimeoutError(key, timeout) from None
        if reply is None:
            if time.monotonic() - start < _UNAVAILABLE_BEFORE_FRACTION * timeout:
                raise RpcUnavailableError(key, "no service answers this key (is it running?)")
            raise RpcTimeoutError(key, timeout)
        if reply.ok is not None:
            return bytes(reply.ok.payload.to_bytes())
        err_bytes = reply.err.payload.to_bytes() if reply.err is not None else b""
        try:
            err = decode_model(RpcErrorReply, err_bytes)
        except DecodeError:
            text = err_bytes.decode(errors="replace")
            if "timeout" in text.lower():
                raise RpcTimeoutError(key, timeout) from None
            parts = key.split("/")
            err = RpcErrorReply(
                kind=RpcErrorKind.handler_error,
                service=parts[2] if len(parts) > 2 else key,
                method=parts[-1],
                message=text or "error reply without a reason",
            )
        raise RpcRemoteError(key, err)

    # --- health --------------------------------------------------------------------------
    def watch_alive(
        self,
        on_join: Callable[[str], object] | None = None,
        on_leave: Callable[[str], object] | None = None,
    ) -> AliveWatcher:
        """Track the cell's live services; existing tokens arrive as joins at once."""
        session = self._check_open()
        loop = self.loop
        watcher = AliveWatcher(on_join, on_leave)

        def on_sample(sample: zenoh.Sample) -> None:  # Zenoh thread
            joined = sample.kind == zenoh.SampleKind.PUT
            service = topics.service_from_alive(str(sample.key_expr))
            with contextlib.suppress(RuntimeError):
                loop.call_soon_threadsafe(watcher._apply, joined, service)

        watcher._sub = session.liveliness().declare_subscriber(
            topics.alive_any(self.cell),
            zenoh.handlers.Callback(on_sample, indirect=False),
            history=True,
        )
        self._closables.append(watcher)
        return watcher


class _QueryDispatch:
    """Queryable callback: hands each query to the loop, where the typed handler answers."""

    def __init__(
        self,
        answer: Callable[[zenoh.Query], Coroutine[Any, Any, None]],
        loop: asyncio.AbstractEventLoop,
    ) -> None:
        self._answer, self._loop = answer, loop
        self._tasks: set[asyncio.Task[None]] = set()

    def __call__(self, query: zenoh.Query) -> None:  # Zenoh thread
        try:
            self._loop.call_soon_threadsafe(self._start, query)
        except RuntimeError:  # loop closed: the process is going down
            query.drop()

    def _start(self, query: zenoh.Query) -> None:  # loop thread
        task = self._loop.create_task(self._answer(query))
        self._tasks.add(task)  # keep a strong reference until it is done
        task.add_done_callback(self._tasks.discard)
