"""The small base every service process uses.

``__main__.py`` of a service does only::

    raise SystemExit(service_main("perception", PerceptionSettings, PerceptionService, __doc__))

:func:`service_main` answers ``--help`` (what the service does, every environment variable with
its default) without starting anything; otherwise it loads the settings (exit 2 naming a bad
variable) and :func:`run_service` sets up structured logging, opens the bus (which declares the
service's liveliness token), runs ``service.run()`` until it returns or SIGINT/SIGTERM arrives, then
undeclares everything, closes the session and returns the exit code (0 on a clean stop).
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import inspect
import json
import logging
import os
import signal
import sys
import time
from collections.abc import Callable
from typing import Any, Protocol, TypeVar

from pydantic import SecretStr, ValidationError
from pydantic_settings import BaseSettings, SettingsError

from services.bus.bus import Bus
from services.bus.config import BusSettings
from services.bus.errors import BusConfigError

__all__ = [
    "Service",
    "configure_logging",
    "load_settings",
    "run_service",
    "service_main",
    "settings_help",
]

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
            # a check across fields (no location) says in its message which ones
            lines.append(f"  {prefix}{field.upper()}: {err['msg']}" if field else f"  {err['msg']}")
        print("\n".join(lines), file=sys.stderr)
        raise SystemExit(2) from None
    except SettingsError as exc:
        print(f"invalid configuration for {settings_type.__name__}: {exc}", file=sys.stderr)
        raise SystemExit(2) from None


def settings_help(settings_type: type[BaseSettings]) -> str:
    """One line per environment variable of ``settings_type``: name, default, its comment."""
    prefix = str(settings_type.model_config.get("env_prefix", ""))
    comments: dict[str, str] = {}
    pending: list[str] = []
    with contextlib.suppress(OSError, TypeError):
        for line in inspect.getsource(settings_type).splitlines():
            text = line.strip()
            if text.startswith("#"):
                comment = text.lstrip("# ")
                if not comment.startswith("---"):  # a section rule, not a field's comment
                    pending.append(comment)
            elif ":" in text and text.split(":", 1)[0].isidentifier():
                comments[text.split(":", 1)[0]] = " ".join(pending)
                pending = []
            else:
                pending = []
    lines = []
    for field, info in settings_type.model_fields.items():
        default = info.get_default(call_default_factory=True)
        shown = default.get_secret_value() and "***" if isinstance(default, SecretStr) else default
        lines.append(f"  {prefix}{field.upper()}  (default: {shown!r})")
        if comments.get(field):
            lines.append(f"      {comments[field]}")
    return "\n".join(lines)


def service_main(
    name: str,
    settings_type: type[S],
    build: Callable[[Bus, S], Service],
    description: str | None,
    argv: list[str] | None = None,
) -> int:
    """The entry point of one service process: ``--help`` describes it and its settings;
    otherwise load the settings (exit 2 naming a bad variable) and run until a signal."""
    spec = getattr(sys.modules.get("__main__"), "__spec__", None)
    module = spec.name.removesuffix(".__main__") if spec is not None else name
    parser = argparse.ArgumentParser(
        prog=f"python -m {module}",
        description=(description or "").strip(),
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="environment:\n"
        + settings_help(settings_type)
        + "\n\nthe bus (every service):\n"
        + settings_help(BusSettings),
    )
    parser.parse_args(argv)
    settings = load_settings(settings_type)
    return run_service(name, lambda bus: build(bus, settings))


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
