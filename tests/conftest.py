"""Shared fixtures: one real Zenoh router per test session on a free loopback port, and a fresh
cell name per test so key spaces never collide."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time
import uuid
from collections.abc import Iterator
from pathlib import Path

import pytest

from services.bus.config import BusSettings

REPO = Path(__file__).resolve().parents[1]
os.environ.setdefault("MUJOCO_GL", "egl")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def wait_port(port: int, timeout_s: float = 10.0) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return
        time.sleep(0.05)
    raise TimeoutError(f"nothing listens on 127.0.0.1:{port}")


def child_env(**extra: str) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO)
    env.update(extra)
    return env


@pytest.fixture(scope="session")
def router_endpoint() -> Iterator[str]:
    port = free_port()
    endpoint = f"tcp/127.0.0.1:{port}"
    proc = subprocess.Popen(
        [sys.executable, "-m", "services.bus.router"],
        env=child_env(Z2S_ROUTER_LISTEN=endpoint),
        cwd=REPO,
    )
    try:
        wait_port(port)
        yield endpoint
    finally:
        proc.terminate()
        proc.wait(timeout=10)


@pytest.fixture
def cell() -> str:
    return f"t{uuid.uuid4().hex[:10]}"


@pytest.fixture
def bus_settings(router_endpoint: str, cell: str) -> BusSettings:
    return BusSettings(cell=cell, zenoh_connect=[router_endpoint], rpc_timeout_s=5.0)


@pytest.fixture
def bus_env(router_endpoint: str, cell: str) -> dict[str, str]:
    """Environment for a service child process on this test's cell."""
    return child_env(Z2S_CELL=cell, Z2S_ZENOH_CONNECT=router_endpoint)


@pytest.fixture
def sim(bus_env: dict[str, str]) -> Iterator[subprocess.Popen[bytes]]:
    """The sim driver as a real process on this test's cell."""
    proc = subprocess.Popen([sys.executable, "-m", "sim"], env=bus_env, cwd=REPO)
    yield proc
    proc.terminate()
    proc.wait(timeout=20)
