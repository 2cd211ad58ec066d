"""The cell's Zenoh router: a Python session in router mode (no zenohd binary is needed).

``python -m services.bus.router`` listens on ``deploy/zenoh-router.json5``'s endpoint
(``tcp/127.0.0.1:7447``); ``Z2S_ROUTER_CONFIG`` names another config file (a secure cell's
``router.json5`` from ``z2s secure``) and ``Z2S_ROUTER_LISTEN`` overrides the listen endpoints
(comma-separated).
Stops cleanly on SIGINT/SIGTERM.
"""

from __future__ import annotations

import json
import logging
import os
import signal
import threading
from pathlib import Path

import zenoh

from services.bus.config import REPO_ROOT
from services.bus.lifecycle import configure_logging

__all__ = ["main", "open_router"]

log = logging.getLogger("z2s.router")


def open_router(listen: list[str] | None = None, config: Path | None = None) -> zenoh.Session:
    conf = zenoh.Config.from_file(str(config or REPO_ROOT / "deploy" / "zenoh-router.json5"))
    if listen:
        conf.insert_json5("listen/endpoints", json.dumps(listen))
    return zenoh.open(conf)


def main() -> int:
    configure_logging("router")
    raw = os.environ.get("Z2S_ROUTER_LISTEN", "")
    listen = [e.strip() for e in raw.split(",") if e.strip()] or None
    stop = threading.Event()
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    config = os.environ.get("Z2S_ROUTER_CONFIG") or None
    session = open_router(listen, Path(config) if config else None)
    log.info("router %s listening on %s", session.zid(), listen or config or "zenoh-router.json5")
    stop.wait()
    session.close()
    log.info("router stopped")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
