"""``make up`` end to end: the launcher starts every process of ``deploy/cell.yaml``, one POST
starts a run, the run completes, and SIGINT (Ctrl-C) stops everything cleanly, with an event
stream and a Foxglove live-view client open; a killed service and a hung one are restarted."""

from __future__ import annotations

import asyncio
import contextlib
import os
import signal
import socket
import threading
import time
from pathlib import Path

import httpx
import pytest
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect
from websockets.typing import Subprotocol

from bench.chaos import Launched, supervised_pid
from services.bus import Bus, BusSettings
from tests.conftest import child_env, free_port
from tests.e2e.runs import one_episode

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(600)]


def listening(port: int) -> bool:
    with socket.socket() as s:
        return s.connect_ex(("127.0.0.1", port)) == 0


def test_one_command_start_one_post_run_completes_and_ctrl_c_stops_all(tmp_path: Path) -> None:
    router, gateway, token, live = free_port(), free_port(), "launch-token", free_port()
    env = child_env(
        Z2S_CELL="launch",
        Z2S_ROUTER_LISTEN=f"tcp/127.0.0.1:{router}",
        Z2S_ZENOH_CONNECT=f"tcp/127.0.0.1:{router}",
        Z2S_DATA_DIR=str(tmp_path),
        Z2S_GATEWAY_PORT=str(gateway),
        Z2S_GATEWAY_TOKENS=f'["{token}"]',
        Z2S_RECORDING_LIVE_PORT=str(live),
        Z2S_LOG_LEVEL="INFO",
    )
    cell = Launched(env)
    lines = cell.lines
    try:
        cell.wait_up()
        assert any(f"http://127.0.0.1:{gateway}/" in line for line in lines)
        headers = {"Authorization": f"Bearer {token}"}
        with httpx.Client(base_url=f"http://127.0.0.1:{gateway}", headers=headers) as api:
            run = one_episode(api)
            assert run["state"] == "DONE", run
            assert run["episodes_done"] == 1
            assert Path(run["folder"], "summary.json").exists()
        # a phone's live view keeps an event stream open through the Ctrl-C below
        stream_open = threading.Event()

        def follow() -> None:
            with (
                httpx.Client(base_url=f"http://127.0.0.1:{gateway}", headers=headers) as web,
                web.stream("GET", "/events", timeout=None) as resp,
            ):
                stream_open.set()
                with contextlib.suppress(httpx.HTTPError):
                    for _ in resp.iter_lines():
                        pass

        viewer = threading.Thread(target=follow, daemon=True)
        viewer.start()
        assert stream_open.wait(10)
        # ... and Foxglove's live view stays connected to the recorder through it too
        foxglove_open = threading.Event()

        def watch_live() -> None:
            with contextlib.suppress(OSError, ConnectionClosed):
                url = f"ws://127.0.0.1:{live}"
                with connect(url, subprotocols=[Subprotocol("foxglove.sdk.v1")]) as ws:
                    ws.recv(timeout=10)  # the server's hello
                    foxglove_open.set()
                    for _ in ws:
                        pass

        threading.Thread(target=watch_live, daemon=True).start()
        assert foxglove_open.wait(15)
    finally:
        code = cell.stop(60)
    assert code == 0, "".join(lines[-20:])
    assert any("every process stopped cleanly" in line for line in lines)
    assert not listening(gateway)
    assert not listening(router)
    log = (tmp_path / "logs" / "cluster.log").read_text()
    for name in ("router", "sim", "orchestrator", "gateway"):
        assert f"{name} stopped (rc=0)" in log


async def _back(settings: BusSettings, sock: Path, name: str, old: int, within_s: float) -> float:
    """Seconds until ``name`` runs under a new pid and is alive on the bus again."""
    t0 = time.monotonic()
    async with Bus(settings, "chaos", declare_alive=False) as bus:
        watcher = bus.watch_alive()
        while time.monotonic() - t0 < within_s:
            if supervised_pid(sock, name) not in (0, old) and name in watcher.alive:
                return time.monotonic() - t0
            await asyncio.sleep(0.2)
    raise AssertionError(f"{name} not back within {within_s} s")


def test_a_killed_service_and_a_hung_one_are_restarted_and_ctrl_c_still_stops_all(
    tmp_path: Path,
) -> None:
    router, gateway = free_port(), free_port()
    env = child_env(
        Z2S_CELL="heal",
        Z2S_ROUTER_LISTEN=f"tcp/127.0.0.1:{router}",
        Z2S_ZENOH_CONNECT=f"tcp/127.0.0.1:{router}",
        Z2S_DATA_DIR=str(tmp_path),
        Z2S_GATEWAY_PORT=str(gateway),
        Z2S_RECORDING_LIVE_PORT="0",
    )
    cell = Launched(env)
    lines = cell.lines
    sock = tmp_path / "run" / "supervisor.sock"
    settings = BusSettings(cell="heal", zenoh_connect=[f"tcp/127.0.0.1:{router}"])
    try:
        cell.wait_up()
        killed = supervised_pid(sock, "motion")
        os.kill(killed, signal.SIGKILL)
        assert asyncio.run(_back(settings, sock, "motion", killed, 10.0)) < 10.0
        hung = supervised_pid(sock, "grasp")
        os.kill(hung, signal.SIGSTOP)  # alive as a process, silent on the bus
        asyncio.run(_back(settings, sock, "grasp", hung, 45.0))
        assert any("motion exited and was restarted" in line for line in lines), lines
        assert any("grasp runs but has been off the bus" in line for line in lines), lines
    finally:
        code = cell.stop()
    assert code == 0, "".join(lines[-20:])
    assert not listening(gateway)
    log = (tmp_path / "logs" / "cluster.log").read_text()
    for name in ("motion", "grasp", "sim", "gateway"):
        assert f"{name} stopped (rc=0)" in log
