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
from services.bus.api import REPO_ROOT

__all__ = ["Cell", "cpu_by_service", "running_cell"]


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
    pid: int = 0  # the launcher's process

    def cpu_seconds(self) -> dict[str, float]:
        """CPU seconds each of the cell's services has used so far, its helper processes
        (an encoder, a renderer) counted with it: the kernel's per-process counters
        (``/proc/<pid>/stat``; Linux), summed by service."""
        return cpu_by_service(self.pid)

    def bus_settings(self) -> BusSettings:
        return BusSettings(cell=self.name, zenoh_connect=[self.router], rpc_timeout_s=120)

    @property
    def runs_dir(self) -> Path:
        return self.data_dir / "runs"


def _proc(pid: str) -> tuple[int, float, str | None] | None:
    """(parent pid, CPU seconds, the module it runs with ``-m``, if any) of one process; None
    if it is gone."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
        argv = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
    except OSError:
        return None
    fields = stat[stat.rindex(")") + 2 :].split()  # after "pid (comm) "
    cpu = (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")  # utime + stime
    args = [a.decode(errors="replace") for a in argv if a]
    module = args[args.index("-m") + 1] if "-m" in args[:-1] else None
    return int(fields[1]), cpu, module


def cpu_by_service(root: int) -> dict[str, float]:
    """CPU seconds of ``root``'s descendants, each counted with its nearest ancestor started as
    ``python -m <module>`` (named by the module's last part)."""
    procs = {int(p): info for p in os.listdir("/proc") if p.isdigit() and (info := _proc(p))}
    out: dict[str, float] = {}
    for pid, (_, cpu, _) in procs.items():
        chain, p = [], pid
        while p in procs and p != root:
            chain.append(p)
            p = procs[p][0]
        if p != root:
            continue  # not the cell's
        module = next((m for c in chain if (m := procs[c][2]) is not None), "other")
        name = module.rsplit(".", 1)[-1]
        out[name] = out.get(name, 0.0) + cpu
    return out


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
            ["experiments.baselines:SCRIPTED", "experiments.baselines:TELEOP"]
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
    cell.pid = proc.pid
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
