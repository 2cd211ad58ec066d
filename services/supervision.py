"""The cell's processes under supervisord, and a watchdog that restarts what stops answering.

supervisord (the supervisor package: maintained, the usual choice for long-running services
on a robot computer, controllable over XML-RPC on a unix socket, no daemon to install) starts
every process of ``deploy/cell.yaml`` and restarts one that exits; one that dies again within
``START_S`` of a start is retried with a growing pause, ``START_RETRIES`` times. On top of it:

- :class:`Watchdog` kills (and so restarts) a service whose process still runs but which left
  the bus (a hung process: its liveliness token goes when its Zenoh lease expires), and
- a restart budget: a process restarted ``BUDGET`` times within ``BUDGET_WINDOW_S`` is stopped
  and left stopped; the orchestrator then raises an ALERT naming the service that stays away.

Each process logs to ``<logs>/<name>.log``; the launcher's own record of starts, restarts and
exit codes goes to ``<logs>/cluster.log``.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import os
import shlex
import subprocess
import sys
import time
import xmlrpc.client
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, cast

from supervisor.xmlrpc import SupervisorTransport

from z2s.cell_file import CellFile

__all__ = ["BUDGET", "BUDGET_WINDOW_S", "ProcessState", "Supervisor", "Watchdog"]

log = logging.getLogger("z2s.supervision")

START_S = 3  # a process must run this long for its start to count as a success
START_RETRIES = 5  # failed starts in a row before supervisord gives a process up (FATAL)
STOP_WAIT_S = 15  # SIGINT, then this long, then SIGKILL
BUDGET = 5  # restarts of one process ...
BUDGET_WINDOW_S = 600.0  # ... within this long, and it is left stopped
AWAY_GRACE_S = 3.0  # a running service off the bus this long is restarted


@dataclass(frozen=True, slots=True)
class ProcessState:
    name: str
    state: str  # supervisord's: RUNNING, STARTING, BACKOFF, STOPPED, EXITED, FATAL, ...
    pid: int
    start: int  # unix time of the last start
    exitstatus: int


def _conf_value(value: str) -> str:
    return value.replace("%", "%%")  # supervisord expands %(name)s in its values


class Supervisor:
    """One supervisord for the cell's processes on this host (file order is start order).

    ``names``: the processes this host runs (default: all of the cell file); ``program_env``:
    environment a process gets on top of ``env`` (its own Zenoh config on a secure cell).
    """

    def __init__(
        self,
        cell: CellFile,
        run_dir: Path,
        log_dir: Path,
        env: dict[str, str],
        names: list[str] | None = None,
        program_env: dict[str, dict[str, str]] | None = None,
    ) -> None:
        self.cell = cell
        self.names = [n for n in cell.processes if names is None or n in names]
        self.program_env = program_env or {}
        self.run_dir, self.log_dir = run_dir, log_dir
        self.env = env
        self.socket = run_dir / "supervisor.sock"
        self.conf = run_dir / "supervisord.conf"
        self.proc: subprocess.Popen[bytes] | None = None

    def _call(self, method: str, *args: Any) -> Any:
        """One XML-RPC call on its own connection (the launcher and the watchdog call from two
        threads; a proxy is not shared between them)."""
        transport = SupervisorTransport(None, None, f"unix://{self.socket}")
        try:
            proxy = xmlrpc.client.ServerProxy("http://127.0.0.1", transport=transport)
            return getattr(proxy.supervisor, method)(*args)
        finally:
            transport.close()

    def write_conf(self, cwd: Path) -> None:
        self.run_dir.mkdir(parents=True, exist_ok=True)
        self.log_dir.mkdir(parents=True, exist_ok=True)
        lines = [
            "[unix_http_server]",
            f"file={_conf_value(str(self.socket))}",
            "chmod=0700",
            "[supervisord]",
            "nodaemon=true",
            f"logfile={_conf_value(str(self.log_dir / 'supervisord.log'))}",
            f"pidfile={_conf_value(str(self.run_dir / 'supervisord.pid'))}",
            f"childlogdir={_conf_value(str(self.log_dir))}",
            "[rpcinterface:supervisor]",
            "supervisor.rpcinterface_factory = supervisor.rpcinterface:make_main_rpcinterface",
        ]
        for i, name in enumerate(self.names):
            # the venv's interpreter, whatever PATH the supervisor was given
            args = shlex.split(self.cell.command(name))
            if args[0] == "python":
                args[0] = sys.executable
            lines += [
                f"[program:{name}]",
                f"command={_conf_value(shlex.join(args))}",
                f"directory={_conf_value(str(cwd))}",
                f"priority={10 * (i + 1)}",  # started in order, stopped in reverse
                "autostart=true",
                "autorestart=true",
                f"startsecs={START_S}",
                f"startretries={START_RETRIES}",
                "stopsignal=INT",  # the services' lifecycle stops cleanly on SIGINT
                f"stopwaitsecs={STOP_WAIT_S}",
                "stopasgroup=true",
                "killasgroup=true",
                "redirect_stderr=true",
                f"stdout_logfile={_conf_value(str(self.log_dir / f'{name}.log'))}",
                "stdout_logfile_maxbytes=50MB",
                "stdout_logfile_backups=3",
            ]
            if extra := self.program_env.get(name):
                pairs = ",".join(f'{k}="{_conf_value(v)}"' for k, v in extra.items())
                lines.append(f"environment={pairs}")
        self.conf.write_text("\n".join(lines) + "\n")

    def start(self, cwd: Path, timeout_s: float = 30.0) -> None:
        self.write_conf(cwd)
        with contextlib.suppress(FileNotFoundError):
            self.socket.unlink()  # a stale socket of a supervisord that was killed
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "supervisor.supervisord", "-c", str(self.conf)],
            env=self.env,
            cwd=cwd,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            start_new_session=True,  # Ctrl-C reaches the launcher only; it stops the rest
        )
        deadline = time.monotonic() + timeout_s
        while True:
            try:
                self._call("getState")
                return
            except (OSError, xmlrpc.client.Fault):
                if self.proc.poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError(
                        f"supervisord did not start (see {self.log_dir / 'supervisord.log'})"
                    ) from None
                time.sleep(0.1)

    @property
    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def states(self) -> dict[str, ProcessState]:
        infos = cast(list[dict[str, Any]], self._call("getAllProcessInfo"))
        return {
            i["name"]: ProcessState(
                i["name"], i["statename"], i["pid"], i["start"], i["exitstatus"]
            )
            for i in infos
        }

    def kill(self, name: str) -> None:
        """SIGKILL; supervisord then restarts it as a process that exited unexpectedly."""
        with contextlib.suppress(xmlrpc.client.Fault):  # NOT_RUNNING: it is gone already
            self._call("signalProcess", name, "KILL")

    def stop(self, name: str) -> None:
        with contextlib.suppress(xmlrpc.client.Fault):
            self._call("stopProcess", name, True)

    def stop_all(self) -> dict[str, int | None]:
        """Stop every process (reverse start order, each SIGINT then SIGKILL after the wait);
        each one's exit status, None for one killed or never started."""
        with contextlib.suppress(OSError, xmlrpc.client.Fault):
            self._call("stopAllProcesses", True)
        codes: dict[str, int | None] = {}
        with contextlib.suppress(OSError, xmlrpc.client.Fault):
            for name, st in self.states().items():
                codes[name] = st.exitstatus if st.state in ("STOPPED", "EXITED") else None
        return codes

    def shutdown(self, timeout_s: float = 30.0) -> None:
        if self.proc is None:
            return
        with contextlib.suppress(OSError, xmlrpc.client.Fault):
            self._call("shutdown")
        try:
            self.proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, 9)
            self.proc.wait()


@dataclass
class Watchdog:
    """Restarts running services that left the bus, counts every restart of every process
    against the budget, and stops a process that spent it."""

    supervisor: Supervisor
    say: Callable[[str], None]
    away: dict[str, float] = field(default_factory=dict)  # service -> since when (monotonic)
    restarts: dict[str, deque[float]] = field(default_factory=dict)
    given_up: set[str] = field(default_factory=set)
    stopping: bool = False  # the cell is being stopped: nothing is restarted any more
    _starts: dict[str, int] = field(default_factory=dict)

    def left(self, service: str) -> None:
        self.away.setdefault(service, time.monotonic())

    def joined(self, service: str) -> None:
        self.away.pop(service, None)

    def _count(self, name: str, now: float) -> bool:
        """Record a restart; False once the process has spent its budget."""
        q = self.restarts.setdefault(name, deque())
        q.append(now)
        while q and now - q[0] > BUDGET_WINDOW_S:
            q.popleft()
        return len(q) <= BUDGET

    def tick(self, others_alive: bool) -> None:
        """One look: supervisord's restarts of exited processes, and services away too long.
        ``others_alive``: some service is still on the bus (if none is, the bus itself is away
        and restarting services would not bring it back)."""
        if self.stopping:
            return
        now = time.monotonic()
        states = self.supervisor.states()
        for name, st in states.items():
            if name in self.given_up:
                continue
            seen = self._starts.get(name)
            self._starts[name] = st.start
            if seen is not None and st.start != seen:  # supervisord restarted it (it exited)
                self.say(f"{name} exited and was restarted (pid {st.pid})")
                if not self._count(name, now):
                    self._give_up(name)
        for service, since in list(self.away.items()):
            info = states.get(service)
            if info is None or service in self.given_up or info.state != "RUNNING":
                continue  # not ours, or supervisord is restarting it already
            if now - since < AWAY_GRACE_S or not others_alive:
                continue
            if time.time() - info.start < AWAY_GRACE_S + START_S:
                continue  # just (re)started: it is still joining the bus
            self.away[service] = now
            self.say(
                f"{service} runs but has been off the bus for {now - since:.0f} s: restarting it"
            )
            # a hung process may not heed SIGINT: killed, supervisord starts it again, and the
            # new start is counted against the budget above on the next look
            self.supervisor.kill(service)

    def _give_up(self, name: str) -> None:
        self.given_up.add(name)
        self.supervisor.stop(name)
        self.say(
            f"{name} was restarted {BUDGET} times within {BUDGET_WINDOW_S / 60:.0f} min: left "
            "stopped (fix it and restart the cell)"
        )

    async def run(self, alive: Callable[[], set[str]], period_s: float = 1.0) -> None:
        while True:
            try:  # XML-RPC blocks: off the loop
                await asyncio.to_thread(self.tick, bool(alive()))
            except (OSError, xmlrpc.client.Fault) as exc:
                log.warning("supervisor not answering: %s", exc)
            await asyncio.sleep(period_s)
