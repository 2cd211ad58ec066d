"""A secure cell on loopback: the router from ``z2s secure``'s config (TLS only, mutual
authentication, the cell file's access control), the real sim service with its own identity,
and callers holding other identities, a stranger's certificate or none."""

from __future__ import annotations

import asyncio
import subprocess
import sys
import uuid
from collections.abc import AsyncIterator, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from schemas import endpoints as ep
from schemas.sensors import JointState
from schemas.sim import Arm, JointTrajectory
from services.bus import Bus, BusConfigError, BusSettings, RpcUnavailableError
from services.bus.secure import make_secure_cell
from sim.world import HOME_RAD
from tests.conftest import REPO, child_env, free_port, wait_port

pytestmark = [pytest.mark.bus, pytest.mark.timeout(120)]


@dataclass(frozen=True)
class SecureCell:
    cell: str
    endpoint: str
    configs: Path

    def settings(self, identity: str, configs: Path | None = None) -> BusSettings:
        return BusSettings(
            cell=self.cell,
            zenoh_config=(configs or self.configs) / f"{identity}.json5",
            zenoh_connect=[self.endpoint],
            rpc_timeout_s=5.0,
        )


def _start(args: list[str], env: dict[str, str]) -> subprocess.Popen[bytes]:
    return subprocess.Popen([sys.executable, "-m", *args], env=env, cwd=REPO)


def _stop(proc: subprocess.Popen[bytes]) -> None:
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


@pytest.fixture(scope="module")
def secure_cell(tmp_path_factory: pytest.TempPathFactory) -> Iterator[SecureCell]:
    port = free_port()
    endpoint = f"tls/127.0.0.1:{port}"
    cell = f"s{uuid.uuid4().hex[:8]}"
    configs = tmp_path_factory.mktemp("zenoh-tls")
    make_secure_cell(configs, [endpoint], cell_name=cell, listen=[endpoint])
    router = _start(
        ["services.bus.router"], child_env(Z2S_ROUTER_CONFIG=str(configs / "router.json5"))
    )
    sim = None
    try:
        wait_port(port)
        sim = _start(
            ["sim"],
            child_env(
                Z2S_CELL=cell,
                Z2S_ZENOH_CONFIG=str(configs / "sim.json5"),
                Z2S_ZENOH_CONNECT=endpoint,
            ),
        )
        yield SecureCell(cell, endpoint, configs)
    finally:
        if sim is not None:
            _stop(sim)
        _stop(router)


@pytest.fixture
async def motion(secure_cell: SecureCell) -> AsyncIterator[Bus]:
    """A caller holding the motion service's identity (it may move the arm)."""
    async with Bus(secure_cell.settings("motion"), "motion", declare_alive=False) as bus:
        watcher = bus.watch_alive()
        assert not await watcher.wait_for({"sim"}, 60), "the sim never came alive"
        watcher.close()
        yield bus


def _reach(arm: Arm, delta_rad: float) -> JointTrajectory:
    start = np.asarray(HOME_RAD, dtype=float)
    goal = start.copy()
    goal[0] += delta_rad
    points = np.linspace(start, goal, 15).tolist()
    return JointTrajectory(arm=arm, positions_rad=points, gripper_m=[0.035] * 15)


async def _joints(bus: Bus, arm: Arm) -> np.ndarray:
    async with bus.subscribe(ep.JOINT_STATES, maxsize=4) as states:
        for _ in range(50):
            msg: JointState = await states.next(5.0)
            if not msg.moving:
                names = [n for n in msg.names if n.startswith(arm.value) and "gripper" not in n]
                return np.array([msg.position_rad[msg.names.index(n)] for n in names])
    raise AssertionError("the arm never stood still")


async def test_tls_refuses_a_peer_without_the_cells_certificate(
    secure_cell: SecureCell, tmp_path: Path
) -> None:
    stranger = tmp_path / "stranger"
    make_secure_cell(stranger, [secure_cell.endpoint], cell_name=secure_cell.cell)
    plain = BusSettings(
        cell=secure_cell.cell,
        zenoh_config=REPO / "deploy" / "zenoh-remote.json5",
        zenoh_connect=[secure_cell.endpoint.replace("tls/", "tcp/")],
    )
    for label, settings in [
        ("plain TCP", plain),
        (
            "a certificate of another CA, with the motion identity's name",
            (secure_cell.settings("motion", stranger)),
        ),
    ]:
        with pytest.raises(BusConfigError, match="cannot open a Zenoh session"):
            async with Bus(settings, "stranger", declare_alive=False):
                pytest.fail(f"{label} connected to the secure router")


async def test_acl_a_valid_certificate_of_another_service_cannot_move_the_arm(
    secure_cell: SecureCell, motion: Bus
) -> None:
    arm = Arm.left
    moved = await motion.call(ep.SIM_EXECUTE, _reach(arm, 0.3))  # the authorised caller
    assert abs(moved.final_rad[0] - (HOME_RAD[0] + 0.3)) < 0.05
    before = await _joints(motion, arm)
    async with Bus(secure_cell.settings("gateway"), "gateway", declare_alive=False) as gateway:
        with pytest.raises(RpcUnavailableError):
            await gateway.call(ep.SIM_EXECUTE, _reach(arm, -0.4), timeout_s=3.0)
        with pytest.raises(RpcUnavailableError):  # nor read what the sim serves motion
            await gateway.call(ep.SIM_SCENE_INFO, ep.SIM_SCENE_INFO.request(), timeout_s=3.0)
    await asyncio.sleep(0.5)
    after = await _joints(motion, arm)
    np.testing.assert_allclose(after, before, atol=0.02)  # settling; the refused move: 0.7 rad
    back = await motion.call(ep.SIM_EXECUTE, _reach(arm, 0.0))
    assert abs(back.final_rad[0] - HOME_RAD[0]) < 0.05
