"""The gateway's HTTP contract against real orchestrator, memory and recording processes (no
sim: a run start is refused by preflight, which is the 409 path)."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest

from tests.cluster import cluster
from tests.conftest import REPO, child_env, free_port, wait_port

pytestmark = [pytest.mark.bus, pytest.mark.timeout(400)]

TOKEN = "contract-token"


@pytest.fixture(scope="module")
def gateway(router_endpoint: str, tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    port = free_port()
    env = child_env(
        Z2S_CELL="contract",
        Z2S_ZENOH_CONNECT=router_endpoint,
        Z2S_LOG_LEVEL="WARNING",
        Z2S_DATA_DIR=str(tmp_path_factory.mktemp("var")),
        Z2S_ORCHESTRATOR_PREFLIGHT_TIMEOUT_S="0.5",
        Z2S_RECORDING_LIVE_PORT="0",
        Z2S_GATEWAY_PORT=str(port),
        Z2S_GATEWAY_TOKENS=f'["{TOKEN}"]',
        Z2S_GATEWAY_RPC_TIMEOUT_S="5",
    )
    with cluster(env, ["orchestrator", "memory", "recording", "gateway"]):
        wait_port(port, 60)
        base = f"http://127.0.0.1:{port}"
        with httpx.Client(base_url=base) as c:  # every service alive before the first test
            for _ in range(200):
                if c.get("/memory", headers=auth()).status_code == 200:
                    break
        yield base


def auth(token: str = TOKEN) -> dict[str, str]:
    return {"Authorization": f"Bearer {token}"}


def operations(base: str) -> list[tuple[str, str]]:
    spec = httpx.get(f"{base}/openapi.json").json()
    return [(m.upper(), p) for p, ops in spec["paths"].items() for m in ops]


def test_every_operation_but_health_and_webhooks_requires_the_token(gateway: str) -> None:
    ops = operations(gateway)
    assert len(ops) >= 18
    with httpx.Client(base_url=gateway) as c:
        for method, path in ops:
            url = path.replace("{run_id}", "r1").replace("{entry_id}", "m1")
            if path == "/health":
                assert c.request(method, url).status_code == 200
                continue
            if path.startswith("/webhooks/"):
                continue  # authenticated by signature / secret token, tested with a live run
            for headers in ({}, auth("wrong-token")):
                r = c.request(method, url, headers=headers, json={})
                assert r.status_code == 401, (method, path, r.status_code, r.text)
        page = c.get("/")
        assert page.status_code == 200
        assert "Zero2Skill operator" in page.text


def test_refusals_map_to_404_409_and_422_with_the_reason(gateway: str) -> None:
    with httpx.Client(base_url=gateway, headers=auth()) as c:
        r = c.get("/runs/r-nope")
        assert r.status_code == 404
        assert "unknown run" in r.json()["detail"]
        r = c.post("/runs/r-nope/feedback", json={"utterance": "hi"})
        assert r.status_code == 404
        r = c.post("/runs", json={"target_episodes": 0})
        assert r.status_code == 422
        assert r.json()["detail"][0]["loc"] == ["body", "target_episodes"]
        r = c.post("/runs", json={"instruction": "tidy", "colour": "red"})
        assert r.status_code == 422
        assert r.json()["detail"][0]["loc"] == ["body", "colour"]
        r = c.post("/runs", json={})  # nothing that moves the arm is running
        assert r.status_code == 409
        assert "preflight failed" in r.json()["detail"]["message"]
        r = c.delete("/memory/m-nope")
        assert r.status_code == 404
        assert c.get("/runs").json() == {"runs": []}  # refused requests changed nothing


def test_schemathesis_finds_no_server_error_and_no_undocumented_status(
    gateway: str, tmp_path: Path
) -> None:
    proc = subprocess.run(
        [
            str(Path(sys.executable).parent / "st"),
            "run",
            f"{gateway}/openapi.json",
            "--header",
            f"Authorization: Bearer {TOKEN}",
            "--checks",
            "all",
            "--exclude-path",
            "/events",  # an endless stream, tested with a live run
            "--max-examples",
            "8",
            "--seed",
            "7",
            "--workers",
            "1",
            "--phases",
            "coverage,fuzzing",
            "--report-dir",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        cwd=REPO,
        env=child_env(NO_COLOR="1"),
        timeout=330,
    )
    tail = proc.stdout[-6000:] + proc.stderr[-2000:]
    assert proc.returncode == 0, tail
    assert "passed" in proc.stdout, tail
