"""The hardware cell driver as a real process on emulated hardware: two Piper arms on a CAN bus
(python-can's UDP multicast interface, the emulator speaking the arm's CAN protocol) driven
through the vendor's ``piper_sdk``, and three RealSense cameras replayed by ``pyrealsense2`` from
playback files the test records through the SDK's software device.

It meets the driver contract (``-k conformance``); a collision on one arm halts both and fails
the trajectory naming it; an arm that loses power is reported, not waited for; a camera that
cannot start keeps the driver from coming up, saying which; Ctrl-C disables the motors.
"""

from __future__ import annotations

import asyncio
import random
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import can
import numpy as np
import pytest
import yaml

from hardware.piper_emulator import PiperEmulator
from hardware.realsense import record_playback
from schemas import endpoints as ep
from schemas.sensors import CameraIntrinsics
from schemas.sim import Arm, ExecutionResult, JointTrajectory
from services.bus import Bus, BusSettings, RpcRemoteError
from services.driver_contract import check_driver
from tests.conftest import REPO
from z2s.robot.model import HOME_RAD, RATE_HZ

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(240)]

SIZES = {"head": (160, 120), "left_wrist": (96, 72), "right_wrist": (96, 72)}
# the head camera above the table looking down and forward (a rigid T_world_cam)
HEAD = [[0.0, -1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, 0.0, -1.0, 1.2], [0.0, 0.0, 0.0, 1.0]]


def _frames(w: int, h: int, n: int, depth: bool) -> tuple[list[np.ndarray], list[np.ndarray]]:
    yy, xx = np.mgrid[0:h, 0:w]
    rgb = [np.stack([xx * 255 // w, yy * 255 // h, np.full_like(xx, 40 + i)], -1) for i in range(n)]
    dep = [np.full((h, w), 1.1, np.float32) - 0.001 * yy.astype(np.float32) for _ in range(n)]
    return [f.astype(np.uint8) for f in rgb], (dep if depth else [])


@pytest.fixture(scope="module")
def playbacks(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    root = tmp_path_factory.mktemp("realsense")
    out = {}
    for name, (w, h) in SIZES.items():
        k = CameraIntrinsics(
            width_px=w, height_px=h, fx_px=0.9 * w, fy_px=0.9 * w, cx_px=w / 2, cy_px=h / 2
        )
        rgb, dep = _frames(w, h, 12, depth=name == "head")
        out[name] = record_playback(root / name, rgb, dep or None, k, fps=30.0)
    return out


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class Arms:
    def __init__(self) -> None:
        base = f"239.{random.randint(1, 250)}.{random.randint(1, 250)}"
        self.channels = {Arm.left: f"{base}.11", Arm.right: f"{base}.12"}
        self.ports = {a: free_udp_port() for a in self.channels}
        self.buses = {
            a: can.Bus(interface="udp_multicast", channel=c, port=self.ports[a])
            for a, c in self.channels.items()
        }
        self.emulators = {
            a: PiperEmulator(b, q0_rad=np.asarray(HOME_RAD)).start() for a, b in self.buses.items()
        }

    def close(self) -> None:
        for e in self.emulators.values():
            e.stop()
        for b in self.buses.values():
            b.shutdown()


@pytest.fixture
def arms() -> Iterator[Arms]:
    a = Arms()
    yield a
    a.close()


def _bindings(path: Path, arms: Arms, playbacks: dict[str, Path], **head: object) -> Path:
    cameras: dict[str, dict[str, object]] = {}
    for i, (name, (w, h)) in enumerate(SIZES.items()):
        cameras[name] = {
            "driver": "realsense",
            "serial": f"90000000{i}",
            "width_px": w,
            "height_px": h,
            "fps": 30,
            "depth": name == "head",
            "playback": str(playbacks[name]),
        }
    cameras["head"] |= {"extrinsics": HEAD, **head}
    doc = {
        "arms": {
            a.value: {
                "driver": "piper",
                "can_interface": c,
                "bustype": "udp_multicast",
                "udp_port": arms.ports[a],
                "speed_scale": 0.5,
            }
            for a, c in arms.channels.items()
        },
        "cameras": cameras,
    }
    path.write_text(yaml.safe_dump(doc))
    return path


@pytest.fixture
def driver(
    bus_env: dict[str, str], arms: Arms, playbacks: dict[str, Path], tmp_path: Path
) -> Iterator[subprocess.Popen[bytes]]:
    env = bus_env | {"Z2S_BINDINGS": str(_bindings(tmp_path / "b.yaml", arms, playbacks))}
    with (tmp_path / "driver.log").open("wb") as log:
        proc = subprocess.Popen([sys.executable, "-m", "hardware"], env=env, cwd=REPO, stdout=log)
        yield proc
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            proc.wait(timeout=20)


async def _wait_alive(bus: Bus, timeout_s: float = 30.0) -> None:
    watcher = bus.watch_alive()
    missing = await watcher.wait_for({"sim"}, timeout_s)
    watcher.close()
    assert not missing, "the hardware driver never came up"


async def test_conformance_the_piper_realsense_driver_meets_the_contract(
    driver: subprocess.Popen[bytes], arms: Arms, bus_settings: BusSettings
) -> None:
    async with Bus(bus_settings, "conformance", declare_alive=False) as bus:
        await _wait_alive(bus)
        checks = await check_driver(bus)
    failed = [c for c in checks if not c.ok]
    assert not failed, failed
    assert len(checks) == 8
    # the contract moved the emulated left arm and brought it back; the right never moved
    assert np.abs(arms.emulators[Arm.left].joints() - HOME_RAD).max() < 0.02
    assert np.abs(arms.emulators[Arm.right].joints() - HOME_RAD).max() < 1e-3


async def _until(cond: Callable[[], bool], what: str, timeout_s: float = 60.0) -> None:
    """Wait for a condition on the emulated arms (a generous bound: a limit, not a target)."""
    deadline = time.monotonic() + timeout_s
    while not cond():
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        await asyncio.sleep(0.01)


def _moved(emulator: PiperEmulator, by_rad: float) -> bool:
    return float(np.abs(emulator.joints() - HOME_RAD).max()) > by_rad


async def _execute_once_cleared(bus: Bus, traj: JointTrajectory) -> ExecutionResult:
    """Send ``traj`` as soon as the driver has heard the cleared fault: until then it refuses
    (naming the collision), and how soon it hears depends on the host, not on the cell."""
    deadline = time.monotonic() + 60.0
    while True:
        try:
            return await bus.call(ep.SIM_EXECUTE, traj)
        except RpcRemoteError as exc:
            if "collision" not in str(exc) or time.monotonic() > deadline:
                raise
        await asyncio.sleep(0.02)


def _sweep(arm: Arm, delta: float, seconds: float) -> JointTrajectory:
    start = np.asarray(HOME_RAD)
    end = start.copy()
    end[0] += delta
    n = round(seconds * RATE_HZ)
    return JointTrajectory(
        arm=arm,
        positions_rad=np.linspace(start, end, n).tolist(),
        gripper_m=[0.03] * n,
        phase="test",
    )


async def test_piper_collision_halts_both_arms_and_fails_the_trajectory(
    driver: subprocess.Popen[bytes], arms: Arms, bus_settings: BusSettings
) -> None:
    async with Bus(bus_settings, "test", declare_alive=False) as bus:
        await _wait_alive(bus)
        right = asyncio.ensure_future(bus.call(ep.SIM_EXECUTE, _sweep(Arm.right, -0.5, 4.0)))
        left = asyncio.ensure_future(bus.call(ep.SIM_EXECUTE, _sweep(Arm.left, 0.5, 4.0)))
        # both arms under way (not a time that a loaded host may not keep)
        await _until(lambda: all(_moved(e, 0.05) for e in arms.emulators.values()), "motion")
        arms.emulators[Arm.left].inject_collision(motor=2)
        with pytest.raises(RpcRemoteError, match="collision"):
            await left
        with pytest.raises(RpcRemoteError):  # the right arm was halted with it
            await right
        held = arms.emulators[Arm.right].joints()
        await asyncio.sleep(0.5)
        assert np.abs(arms.emulators[Arm.right].joints() - held).max() < 1e-3
        assert -0.45 < held[0] - HOME_RAD[0] < 0.0, "the right arm stopped short"
        with pytest.raises(RpcRemoteError, match="collision"):  # stays refused until cleared
            await bus.call(ep.SIM_EXECUTE, _sweep(Arm.right, 0.1, 0.5))
        arms.emulators[Arm.left].clear_fault()  # a person at the arm clears it
        q = arms.emulators[Arm.left].joints()
        back = np.linspace(q, HOME_RAD, 15)
        out = await _execute_once_cleared(
            bus, JointTrajectory(arm=Arm.left, positions_rad=back.tolist(), gripper_m=[0.03] * 15)
        )
        assert np.abs(np.asarray(out.final_rad) - HOME_RAD).max() < 0.02


async def test_piper_that_loses_power_is_reported_not_waited_for(
    driver: subprocess.Popen[bytes], arms: Arms, bus_settings: BusSettings
) -> None:
    async with Bus(bus_settings, "test", declare_alive=False) as bus:
        await _wait_alive(bus)
        arms.emulators[Arm.left].power_off()
        # a 60 s trajectory (at the binding's half speed) asked to answer within 30 s: an
        # answer at all says the driver did not wait for the arm (that would time the call out)
        with pytest.raises(RpcRemoteError, match="no feedback"):
            await bus.call(ep.SIM_EXECUTE, _sweep(Arm.left, 0.2, 30.0), timeout_s=30.0)


def test_realsense_that_cannot_start_keeps_the_driver_down_naming_it(
    bus_env: dict[str, str], arms: Arms, playbacks: dict[str, Path], tmp_path: Path
) -> None:
    missing = tmp_path / "unplugged.db3"
    bindings = _bindings(tmp_path / "b.yaml", arms, playbacks, playback=str(missing))
    env = bus_env | {"Z2S_BINDINGS": str(bindings)}
    out = subprocess.run(
        [sys.executable, "-m", "hardware"],
        env=env,
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=90,
    )
    assert out.returncode != 0
    assert "camera head" in out.stderr, out.stderr[-2000:]
    assert "unplugged.db3" in out.stderr
    # the arms it had enabled were disabled again before it gave up
    assert not any(e.state.enabled.any() for e in arms.emulators.values())


async def test_piper_ctrl_c_disables_the_motors(
    driver: subprocess.Popen[bytes], arms: Arms, bus_settings: BusSettings
) -> None:
    async with Bus(bus_settings, "test", declare_alive=False) as bus:
        await _wait_alive(bus)
    assert all(e.state.enabled.all() for e in arms.emulators.values())
    driver.send_signal(signal.SIGINT)
    assert driver.wait(timeout=20) == 0
    assert not any(e.state.enabled.any() for e in arms.emulators.values())
