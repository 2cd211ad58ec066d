"""The single bridge from Zenoh worker threads to asyncio.

Zenoh runs callbacks on its own threads; they must not block long and must not touch asyncio
objects directly. Everything that reaches a coroutine goes through an :class:`AsyncBridge`:
the callback appends to a lock-guarded deque and wakes the loop with ``call_soon_threadsafe``
only when the consumer is actually waiting (so a busy consumer costs no wake-up per message).

- :attr:`Overflow.KEEP_NEWEST` (sensor streams): when full, the oldest item is dropped and
  counted in :attr:`AsyncBridge.dropped`; the producer never waits.
- :attr:`Overflow.BACKPRESSURE` (commands): when full, the producing Zenoh thread waits for a
  free slot, which slows the sender; it gives up only when the bridge is closed.
"""

from __future__ import annotations

import asyncio
import threading
from collections import deque
from enum import Enum
from typing import Generic, TypeVar

__all__ = ["AsyncBridge", "Overflow"]

T = TypeVar("T")


class Overflow(Enum):
    KEEP_NEWEST = "keep_newest"
    BACKPRESSURE = "backpressure"


class AsyncBridge(Generic[T]):
    """A bounded queue fed from any thread and drained by one asyncio loop."""

    def __init__(self, loop: asyncio.AbstractEventLoop, maxsize: int, overflow: Overflow) -> None:
        if maxsize < 1:
            raise ValueError("maxsize must be >= 1")
        self._loop = loop
        self._maxsize = maxsize
        self._overflow = overflow
        self._items: deque[T] = deque()
        self._lock = threading.Lock()
        self._slots = threading.Semaphore(maxsize) if overflow is Overflow.BACKPRESSURE else None
        self._waiter: asyncio.Future[None] | None = None
        self._wake_scheduled = False
        self._closed = False
        self.dropped = 0

    # --- producer side: any thread -------------------------------------------------------
    def push(self, item: T) -> None:
        """Hand ``item`` to the loop. Called from Zenoh threads."""
        if self._slots is not None:
            while not self._slots.acquire(timeout=0.1):
                if self._closed:
                    return
        with self._lock:
            if self._closed:
                return
            if self._slots is None and len(self._items) >= self._maxsize:
                self._items.popleft()
                self.dropped += 1
            self._items.append(item)
            wake = self._waiter is not None and not self._wake_scheduled
            if wake:
                self._wake_scheduled = True
        if wake:
            try:
                self._loop.call_soon_threadsafe(self._wake)
            except RuntimeError:  # loop closed during shutdown
                self._closed = True

    def _wake(self) -> None:
        with self._lock:
            self._wake_scheduled = False
            waiter, self._waiter = self._waiter, None
        if waiter is not None and not waiter.done():
            waiter.set_result(None)

    # --- consumer side: the loop ---------------------------------------------------------
    async def get(self) -> T:
        """Next item; raises ``StopAsyncIteration`` once the bridge is closed and drained."""
        while True:
            with self._lock:
                if self._items:
                    item = self._items.popleft()
                    if self._slots is not None:
                        self._slots.release()
                    return item
                if self._closed:
                    raise StopAsyncIteration
                waiter = self._loop.create_future()
                self._waiter = waiter
            await waiter

    def close(self) -> None:
        """Stop accepting items and wake the consumer. Call on the loop thread."""
        with self._lock:
            self._closed = True
        self._wake()

    @property
    def closed(self) -> bool:
        return self._closed

    def __len__(self) -> int:
        return len(self._items)
