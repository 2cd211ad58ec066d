"""A whole cell for an experiment: ``python -m services.launch`` (what ``make up`` runs) on its
own ports, data folder and cell name, plus the clients an experiment drives it with."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from services.bus import BusSettings
from services.bus.config import REPO_ROOT

__all__ = ["Cell", "running_cell"]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass
class Cell:
    data_dir: Path
    name: str
    router: str
    gateway_url: str
    token: str
    webhook_secret: str
    lines: list[str] = field(default_factory=list)

    def bus_settings(self) -> BusSettings:
        return BusSettings(cell=self.name, zenoh_connect=[self.router], rpc_timeout_s=120)

    @property
    def runs_dir(self) -> Path:
        return self.data_dir / "runs"


@contextlib.contextmanager
def running_cell(data_dir: Path, name: str = "exp", timeout_s: float = 300) -> Iterator[Cell]:
    """Start the cell, wait until every service is alive; SIGINT it on exit."""
    data_dir.mkdir(parents=True, exist_ok=True)
    router, gateway = _free_port(), _free_port()
    cell = Cell(
        data_dir=data_dir,
        name=name,
        router=f"tcp/127.0.0.1:{router}",
        gateway_url=f"http://127.0.0.1:{gateway}",
        token="experiment-token",
        webhook_secret="experiment-webhook-secret",
    )
    env = dict(os.environ)
    env.update(
        PYTHONPATH=str(REPO_ROOT),
        MUJOCO_GL=env.get("MUJOCO_GL", "egl"),
        Z2S_CELL=name,
        Z2S_ROUTER_LISTEN=cell.router,
        Z2S_ZENOH_CONNECT=cell.router,
        Z2S_DATA_DIR=str(data_dir),
        Z2S_GATEWAY_PORT=str(gateway),
        Z2S_GATEWAY_TOKENS=f'["{cell.token}"]',
        Z2S_GATEWAY_WEBHOOK_SECRET=cell.webhook_secret,
        Z2S_GATEWAY_WEBHOOK_ALLOWED_SENDERS='["simulated-operator"]',
        Z2S_RECORDING_LIVE_PORT="0",
        # the baselines plug into the orchestrator's collector interface
        Z2S_ORCHESTRATOR_COLLECTORS=json.dumps(
            ["experiments.collectors:SCRIPTED", "experiments.collectors:TELEOP"]
        ),
        Z2S_LOG_LEVEL=env.get("Z2S_LOG_LEVEL", "WARNING"),
    )
    proc = subprocess.Popen(
        [sys.executable, "-m", "services.launch"],
        env=env,
        cwd=REPO_ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    reader = threading.Thread(target=lambda: cell.lines.extend(proc.stdout or []), daemon=True)
    reader.start()
    try:
        deadline = time.monotonic() + timeout_s
        while not any("cluster up" in line for line in cell.lines):
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("the cell did not come up:\n" + "".join(cell.lines[-20:]))
            time.sleep(0.2)
        yield cell
    finally:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        reader.join(timeout=5)
        if proc.stdout is not None:
            proc.stdout.close()
