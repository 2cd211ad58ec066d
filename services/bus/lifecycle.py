"""The small base every service process uses.

``__main__.py`` of a service does only::

    settings = load_settings(PerceptionSettings)
    raise SystemExit(run_service("perception", lambda bus: PerceptionService(bus, settings)))

:func:`run_service` sets up structured logging, opens the bus (which declares the service's
liveliness token), runs ``service.run()`` until it returns or SIGINT/SIGTERM arrives, then
undeclares everything, closes the session and returns the exit code (0 on a clean stop).
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
import os
import signal
import sys
import time
from collections.abc import Callable
from typing import Any, Protocol, TypeVar

from pydantic import ValidationError
from pydantic_settings import BaseSettings, SettingsError

from services.bus.bus import Bus
from services.bus.config import BusSettings
from services.bus.errors import BusConfigError

__all__ = ["Service", "configure_logging", "load_settings", "run_service"]

S = TypeVar("S", bound=BaseSettings)
log = logging.getLogger("z2s.service")


class Service(Protocol):
    """A service process's main object.

    If it has ``async def setup(self)``, that runs first and declares its RPC endpoints and
    subscriptions; the liveliness token is declared only after it, so a service that is seen
    alive is ready to answer.
    """

    async def run(self) -> None:
        """Serve until cancelled (a stop signal) or done."""


class _JsonFormatter(logging.Formatter):
    def __init__(self, service: str) -> None:
        super().__init__()
        self.service = service

    def format(self, record: logging.LogRecord) -> str:
        entry = {
            "ts": round(time.time(), 3),
            "level": record.levelname.lower(),
            "service": self.service,
            "logger": record.name,
            "msg": record.getMessage(),
        }
        if record.exc_info:
            entry["exc"] = self.formatException(record.exc_info)
        return json.dumps(entry)


def configure_logging(service: str) -> None:
    """JSON lines on stderr, one per record; level from ``Z2S_LOG_LEVEL`` (default INFO)."""
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(_JsonFormatter(service))
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(os.environ.get("Z2S_LOG_LEVEL", "INFO").upper())


def load_settings(settings_type: type[S], **overrides: Any) -> S:
    """Build settings from the environment, or exit 2 with a message naming each bad field."""
    try:
        return settings_type(**overrides)
    except ValidationError as exc:
        prefix = str(settings_type.model_config.get("env_prefix", ""))
        lines = [f"invalid configuration for {settings_type.__name__}:"]
        for err in exc.errors():
            field = ".".join(str(p) for p in err["loc"])
            lines.append(f"  {prefix}{field.upper()}: {err['msg']}")
        print("\n".join(lines), file=sys.stderr)
        raise SystemExit(2) from None
    except SettingsError as exc:
        print(f"invalid configuration for {settings_type.__name__}: {exc}", file=sys.stderr)
        raise SystemExit(2) from None


def run_service(
    name: str, build: Callable[[Bus], Service], bus_settings: BusSettings | None = None
) -> int:
    """Run one service process to completion; returns its exit code."""
    configure_logging(name)
    settings = bus_settings or load_settings(BusSettings)
    try:
        return asyncio.run(_serve(name, build, settings))
    except BusConfigError as exc:
        log.error("%s", exc)
        return 2


async def _serve(name: str, build: Callable[[Bus], Service], settings: BusSettings) -> int:
    loop = asyncio.get_running_loop()
    stop = asyncio.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, stop.set)
    async with Bus(settings, name, declare_alive=False) as bus:
        service = build(bus)
        setup = getattr(service, "setup", None)
        if setup is not None:
            await setup()
        bus.declare_alive()
        log.info("started in cell %s", settings.cell)
        main = asyncio.create_task(service.run(), name=f"{name}.run")
        stopper = asyncio.create_task(stop.wait())
        await asyncio.wait({main, stopper}, return_when=asyncio.FIRST_COMPLETED)
        stopper.cancel()
        if main.done():
            exc = main.exception()
            if exc is not None:
                log.error("service failed", exc_info=exc)
                return 1
            log.info("finished")
            return 0
        main.cancel()
        with contextlib.suppress(asyncio.CancelledError):
            await main
        log.info("stopped on signal")
    return 0
