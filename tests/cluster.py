"""Start service processes for a test cell and stop them with SIGINT, asserting a clean exit."""

from __future__ import annotations

import signal
import subprocess
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field

from tests.conftest import REPO
from z2s.cell_file import load_cell

MODULES = {n: load_cell().processes[n].module for n in load_cell().services}


@dataclass
class Cluster:
    procs: dict[str, subprocess.Popen[bytes]] = field(default_factory=dict)

    def start(self, name: str, env: dict[str, str]) -> None:
        self.procs[name] = subprocess.Popen(
            [sys.executable, "-m", MODULES[name]], env=env, cwd=REPO
        )

    def kill(self, name: str) -> None:
        """SIGKILL one service (a crash), leaving the others running."""
        p = self.procs.pop(name)
        p.kill()
        p.wait()

    def stop(self) -> dict[str, int | None]:
        for p in self.procs.values():
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
        codes: dict[str, int | None] = {}
        for name, p in self.procs.items():
            try:
                codes[name] = p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
                codes[name] = None
        return codes


@contextmanager
def cluster(env: dict[str, str], names: list[str]) -> Iterator[Cluster]:
    c = Cluster()
    try:
        for n in names:
            c.start(n, env)
        yield c
    finally:
        codes = c.stop()
        c.procs.clear()
        bad = {n: code for n, code in codes.items() if code != 0}
        assert not bad, f"services did not exit cleanly on SIGINT: {bad}"
