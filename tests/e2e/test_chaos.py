"""Chaos at a small size: the whole cell under the launcher's supervisor, a real run, and a
service SIGKILLed in the middle of a phase. The run finishes with exactly K counted episodes,
none counted twice, every episode's MCAP readable, and the killed process back within 10 s.
``pytest -m chaos`` selects it."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
import xmlrpc.client
from pathlib import Path

import httpx
import pytest
from supervisor.xmlrpc import SupervisorTransport

from schemas.run import RunCreate
from schemas.sim import FailureKnobs, SceneReset
from services.recording.mcap_log import read_messages
from tests.conftest import REPO, child_env, free_port
from z2s.journal import Journal, replay

pytestmark = [pytest.mark.e2e, pytest.mark.chaos, pytest.mark.timeout(900)]

K = 2


def _pid(sock: Path, name: str) -> int:
    transport = SupervisorTransport(None, None, f"unix://{sock}")
    try:
        proxy = xmlrpc.client.ServerProxy("http://127.0.0.1", transport=transport)
        info = proxy.supervisor.getProcessInfo(name)
    finally:
        transport.close()
    assert isinstance(info, dict)
    return int(info["pid"]) if info["statename"] == "RUNNING" else 0


@pytest.mark.parametrize("victim", ["motion", "recording"])
def test_a_service_killed_mid_phase_loses_no_episode_and_counts_none_twice(
    tmp_path: Path, victim: str
) -> None:
    router, gateway, token = free_port(), free_port(), "chaos-token"
    env = child_env(
        Z2S_CELL=f"chaos{victim}",
        Z2S_ROUTER_LISTEN=f"tcp/127.0.0.1:{router}",
        Z2S_ZENOH_CONNECT=f"tcp/127.0.0.1:{router}",
        Z2S_DATA_DIR=str(tmp_path),
        Z2S_GATEWAY_PORT=str(gateway),
        Z2S_GATEWAY_TOKENS=f'["{token}"]',
        Z2S_RECORDING_LIVE_PORT="0",
    )
    proc = subprocess.Popen(
        [sys.executable, "-m", "services.launch"],
        env=env,
        cwd=REPO,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    lines: list[str] = []
    reader = threading.Thread(target=lambda: lines.extend(proc.stdout or []), daemon=True)
    reader.start()
    sock = tmp_path / "run" / "supervisor.sock"
    back_s = None
    try:
        deadline = time.monotonic() + 240
        while not any("cluster up" in line for line in lines):
            assert proc.poll() is None, "".join(lines)
            assert time.monotonic() < deadline, "".join(lines)
            time.sleep(0.2)
        headers = {"Authorization": f"Bearer {token}"}
        with httpx.Client(base_url=f"http://127.0.0.1:{gateway}", headers=headers) as api:
            create = RunCreate(
                target_episodes=K,
                auto_confirm=True,
                scenario=SceneReset(
                    scene="basket", objects=["banana"], seed=2, knobs=FailureKnobs()
                ),
            )
            r = api.post("/runs", json=create.model_dump(mode="json"), timeout=180)
            assert r.status_code == 201, r.text
            run_id = r.json()["run_id"]
            # mid-phase: the first collection attempt is moving the arm
            deadline = time.monotonic() + 300
            while (run := api.get(f"/runs/{run_id}").json())["state"] != "COLLECT":
                assert time.monotonic() < deadline, run
                time.sleep(0.1)
            time.sleep(1.5)
            old = _pid(sock, victim)
            os.kill(old, signal.SIGKILL)
            t0 = time.monotonic()
            while _pid(sock, victim) in (0, old):
                assert time.monotonic() - t0 < 30, f"{victim} not restarted"
                time.sleep(0.1)
            back_s = time.monotonic() - t0
            deadline = time.monotonic() + 600
            while (run := api.get(f"/runs/{run_id}").json())["state"] not in ("DONE", "ABORTED"):
                if run["state"] == "AWAIT_FEEDBACK":  # the operator puts the scene back
                    api.post(
                        f"/runs/{run_id}/feedback",
                        json={"utterance": "I reset it by hand", "physical_reset": True},
                        timeout=60,
                    )
                assert time.monotonic() < deadline, run
                time.sleep(0.5)
            assert run["state"] == "DONE", run
            folder = Path(run["folder"])
    finally:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=90)
        except subprocess.TimeoutExpired:
            proc.kill()
            raise
        reader.join(timeout=5)
        if proc.stdout is not None:
            proc.stdout.close()
    assert back_s is not None
    assert back_s < 10.0, back_s
    rec = replay(Journal(folder / "journal.jsonl").entries(), folder)
    counted = [e for e in rec.episodes if e.counted]
    assert sorted(e.episode_index for e in counted) == list(range(K))  # K, none twice
    logged = {}
    for e in rec.episodes:  # every episode's log opens in a reader, the interrupted one too
        mcap = folder / "episodes" / e.episode_id / "episode.mcap"
        assert mcap.exists(), e.episode_id
        logged[e.episode_id] = len(read_messages(mcap))
        assert (folder / "episodes" / e.episode_id / "result.json").exists(), e.episode_id
    # only the episode a killed recorder was writing may have lost its (unflushed) start
    assert sum(n > 0 for n in logged.values()) >= len(logged) - 1, logged
