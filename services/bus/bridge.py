"""The single bridge from Zenoh worker threads to asyncio.

Zenoh runs callbacks on its own threads; they must not block long and must not touch asyncio
objects directly. Everything that reaches a coroutine goes through an :class:`AsyncBridge`:

- :attr:`Overflow.KEEP_NEWEST` (sensor streams): the callback schedules ``offer`` on the loop
  with ``call_soon_threadsafe``; when the queue is full the oldest item is dropped and counted.
- :attr:`Overflow.BACKPRESSURE` (commands): the callback waits until the loop has room, which
  holds that Zenoh thread and so slows the sender. It gives up only when the bridge is closed.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import threading
from enum import Enum
from typing import Generic, TypeVar

__all__ = ["AsyncBridge", "Overflow"]

T = TypeVar("T")
_CLOSED = object()


class Overflow(Enum):
    KEEP_NEWEST = "keep_newest"
    BACKPRESSURE = "backpressure"


class AsyncBridge(Generic[T]):
    """A bounded queue fed from any thread and drained by one asyncio loop."""

    def __init__(self, loop: asyncio.AbstractEventLoop, maxsize: int, overflow: Overflow) -> None:
        if maxsize < 1:
            raise ValueError("maxsize must be >= 1")
        self._loop = loop
        self._queue: asyncio.Queue[object] = asyncio.Queue(maxsize)
        self._overflow = overflow
        self._closed = threading.Event()
        self.dropped = 0

    # --- producer side: any thread -------------------------------------------------------
    def push(self, item: T) -> None:
        """Hand ``item`` to the loop. Called from Zenoh threads."""
        if self._closed.is_set():
            return
        if self._overflow is Overflow.KEEP_NEWEST:
            try:
                self._loop.call_soon_threadsafe(self._offer, item)
            except RuntimeError:  # loop closed during shutdown
                self._closed.set()
            return
        self._push_blocking(item)

    def _push_blocking(self, item: T) -> None:
        try:
            fut = asyncio.run_coroutine_threadsafe(self._queue.put(item), self._loop)
        except RuntimeError:
            self._closed.set()
            return
        while not self._closed.is_set():
            try:
                fut.result(timeout=0.1)
                return
            except concurrent.futures.TimeoutError:
                continue
            except concurrent.futures.CancelledError:
                return
        fut.cancel()

    def _offer(self, item: object) -> None:
        if self._queue.full():
            try:
                self._queue.get_nowait()
                self.dropped += 1
            except asyncio.QueueEmpty:
                pass
        self._queue.put_nowait(item)

    # --- consumer side: the loop ---------------------------------------------------------
    async def get(self) -> T:
        """Next item; raises ``StopAsyncIteration`` once the bridge is closed and drained."""
        item = await self._queue.get()
        if item is _CLOSED:
            self._queue.put_nowait(_CLOSED)  # wake any other waiter too
            raise StopAsyncIteration
        return item  # type: ignore[return-value]

    def close(self) -> None:
        """Stop accepting items and wake the consumer. Call on the loop thread."""
        self._closed.set()
        if self._queue.full():
            with contextlib.suppress(asyncio.QueueEmpty):
                self._queue.get_nowait()
        self._queue.put_nowait(_CLOSED)

    @property
    def closed(self) -> bool:
        return self._closed.is_set()
