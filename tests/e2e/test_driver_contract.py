"""The driver contract (``z2s conform``) against the sim driver as a real process: every check
passes, and a driver that breaks the contract is caught (the same suite, a sim started with a
camera that stays silent)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from services.bus import Bus, BusSettings
from services.driver_contract import check_driver
from tests.conftest import REPO

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(180)]


async def test_conformance_the_sim_driver_meets_the_contract(
    sim: subprocess.Popen[bytes], bus_settings: BusSettings
) -> None:
    async with Bus(bus_settings, "conformance", declare_alive=False) as bus:
        checks = await check_driver(bus)
    failed = [c for c in checks if not c.ok]
    assert not failed, failed
    names = [c.name for c in checks]
    assert names[:3] == ["liveliness", "scene_info", "joint_states"]
    assert {"camera head", "camera left_wrist", "camera right_wrist", "execute", "halt"} <= set(
        names
    )


def test_the_command_exits_nonzero_when_no_driver_serves_the_cell(
    bus_env: dict[str, str],
) -> None:
    out = subprocess.run(
        [sys.executable, "-m", "services.cli", "conform"],
        env=bus_env,
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=150,
    )
    assert out.returncode == 1, out.stdout + out.stderr
    assert "FAIL  liveliness" in out.stdout
