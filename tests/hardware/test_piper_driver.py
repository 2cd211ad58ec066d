"""The Piper driver on the vendor's ``piper_sdk`` against the emulated arm on a CAN bus
(python-can's UDP multicast interface on loopback; the emulator speaks the arm's protocol)."""

from __future__ import annotations

import random
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator

import can
import numpy as np
import piper_sdk  # noqa: F401  (imported here, not inside the loss window of connect())
import pytest

from hardware.errors import ArmFault
from hardware.piper import FEEDBACK_TIMEOUT_S, ArmState, PiperDriver
from hardware.piper_emulator import JOINT_FB, PiperEmulator
from schemas.bindings import PiperArm
from schemas.sim import Arm
from tests.conftest import REPO, child_env
from z2s.robot.model import HOME_RAD

pytestmark = [pytest.mark.hardware, pytest.mark.timeout(60)]


def _port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture
def binding() -> PiperArm:
    group = f"239.{random.randint(1, 250)}.{random.randint(1, 250)}.{random.randint(1, 250)}"
    return PiperArm(
        driver="piper",
        can_interface=group,
        bustype="udp_multicast",
        udp_port=_port(),
        speed_scale=0.4,
    )


@pytest.fixture
def emulator(binding: PiperArm) -> Iterator[PiperEmulator]:
    bus = can.Bus(interface="udp_multicast", channel=binding.can_interface, port=binding.udp_port)
    emu = PiperEmulator(bus, q0_rad=np.asarray(HOME_RAD)).start()
    yield emu
    emu.stop()
    bus.shutdown()


@pytest.fixture
def arm(binding: PiperArm, emulator: PiperEmulator) -> Iterator[PiperDriver]:
    drv = PiperDriver(Arm.left, binding)
    drv.connect()
    yield drv
    drv.close()


def _until(cond: object, timeout_s: float = 10.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not cond():  # type: ignore[operator]
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.01)


def test_piper_reads_the_arms_joints_in_radians(arm: PiperDriver) -> None:
    r = arm.read()
    assert np.abs(r.q_rad - HOME_RAD).max() < 1e-4  # 0.001 degree on the wire
    assert r.fault is None
    assert abs(r.stamp_s - time.time()) < 1.0


def test_piper_moves_only_once_enabled_at_the_bindings_speed(
    arm: PiperDriver, emulator: PiperEmulator
) -> None:
    target = np.asarray(HOME_RAD) + np.array([0.2, 0.1, -0.1, 0.0, 0.0, 0.3])
    with pytest.raises(ArmFault, match="not enabled"):
        arm.command(target, 0.02)
    arm.enable()
    assert arm.state is ArmState.enabled
    assert emulator.state.enabled.all()
    _until(lambda: emulator.state.speed_rate == 40)  # speed_scale 0.4 (the frame in flight)
    arm.command(target, 0.02)
    _until(lambda: np.abs(arm.read().q_rad - target).max() < 1e-3)
    _until(lambda: abs(arm.read().gripper_m - 0.02) < 1e-5)


def test_piper_connected_while_a_joint_frame_is_lost_reads_every_joint(
    binding: PiperArm, emulator: PiperEmulator
) -> None:
    # Joints 1-2 are unheard for the first 60 ms while the other frames come through: a
    # driver that trusts the first frame it hears would read them as zero.
    emulator.lose_frames(JOINT_FB[0], 1.0)
    heal = threading.Timer(0.06, emulator.lose_frames, (JOINT_FB[0], 0.0))
    heal.start()
    drv = PiperDriver(Arm.left, binding)
    drv.connect()
    try:
        assert np.abs(drv.read().q_rad - HOME_RAD).max() < 1e-4
    finally:
        heal.join()
        drv.close()


@pytest.mark.parametrize(
    ("inject", "words"),
    [("inject_collision", "collision"), ("press_estop", "emergency stop")],
    ids=["collision", "estop"],
)
def test_piper_fault_stops_commands_naming_it(
    arm: PiperDriver, emulator: PiperEmulator, inject: str, words: str
) -> None:
    arm.enable()
    getattr(emulator, inject)()
    _until(lambda: arm.fault() is not None)
    with pytest.raises(ArmFault, match=words):
        arm.command(np.asarray(HOME_RAD) + 0.1, 0.0)
    held = emulator.joints()
    time.sleep(0.2)
    assert np.abs(emulator.joints() - held).max() < 1e-6
    emulator.clear_fault()
    _until(lambda: arm.fault() is None)
    arm.command(np.asarray(HOME_RAD), 0.0)  # moves again once a person cleared it


def test_piper_silent_feedback_is_a_fault(arm: PiperDriver, emulator: PiperEmulator) -> None:
    arm.enable()
    emulator.power_off()
    _until(lambda: arm.fault() is not None)
    assert "no feedback" in (arm.fault() or "")
    with pytest.raises(ArmFault, match="no feedback"):
        arm.command(np.asarray(HOME_RAD), 0.0)


@pytest.fixture
def arm_elsewhere(binding: PiperArm) -> Iterator[tuple[PiperDriver, subprocess.Popen[str]]]:
    """The driver here, the emulated arm in its own process: it keeps talking on the bus while
    this process is starved."""
    where = ["--channel", binding.can_interface, "--port", str(binding.udp_port)]
    emu = subprocess.Popen(
        [sys.executable, "-m", "hardware.piper_emulator", *where],
        env=child_env(),
        cwd=REPO,
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert emu.stdout is not None
        assert "emulated Piper" in emu.stdout.readline()  # it answers on the bus
        drv = PiperDriver(Arm.left, binding)
        drv.connect()
        yield drv, emu
        drv.close()
    finally:
        if emu.poll() is None:
            emu.send_signal(signal.SIGCONT)
            emu.terminate()
        try:
            emu.wait(timeout=20)
        finally:
            if emu.poll() is None:  # never left behind on the bus
                emu.kill()
                emu.wait()
        if emu.stdout is not None:
            emu.stdout.close()


def _starve_the_reader(seconds: float) -> None:
    """Hold the GIL in this thread for this long: the SDK's reader thread gets no turn (with a
    switch interval this long the GIL changes hands only where a thread blocks, which the
    reader does outside the SDK's locks)."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass


def test_piper_whose_reader_is_starved_is_not_silent(
    arm_elsewhere: tuple[PiperDriver, subprocess.Popen[str]],
) -> None:
    arm, _emu = arm_elsewhere
    arm.enable()
    interval = sys.getswitchinterval()
    sys.setswitchinterval(30.0)
    try:
        time.sleep(0.05)  # the reader drains the queue and blocks; then this thread holds on
        _starve_the_reader(3 * FEEDBACK_TIMEOUT_S)
        r = arm.read()
    finally:
        sys.setswitchinterval(interval)
    assert time.time() - r.stamp_s > FEEDBACK_TIMEOUT_S  # the newest frame read is that old,
    assert r.fault is None  # yet the arm kept talking: its frames wait in the queue
    arm.command(np.asarray(HOME_RAD), 0.0)


def test_piper_silent_bus_is_a_fault_even_while_the_reader_is_starved(
    arm_elsewhere: tuple[PiperDriver, subprocess.Popen[str]],
) -> None:
    arm, emu = arm_elsewhere
    arm.enable()
    emu.send_signal(signal.SIGSTOP)  # the arm goes quiet mid-stream
    interval = sys.getswitchinterval()
    sys.setswitchinterval(30.0)
    try:
        _starve_the_reader(3 * FEEDBACK_TIMEOUT_S)
    finally:
        sys.setswitchinterval(interval)
    _until(lambda: arm.fault() is not None)
    assert "no feedback" in (arm.fault() or "")


def test_piper_that_does_not_answer_fails_connect_with_what_to_check(binding: PiperArm) -> None:
    drv = PiperDriver(Arm.right, binding)  # no emulator on this bus
    with pytest.raises(ArmFault, match="is it powered"):
        drv.connect(timeout_s=1.0)
    assert drv.state is ArmState.closed


def test_piper_close_disables_the_motors(arm: PiperDriver, emulator: PiperEmulator) -> None:
    arm.enable()
    arm.close()
    assert not emulator.state.enabled.any()
    assert arm.state is ArmState.closed


def test_piper_silent_arm_is_a_fault_while_the_drivers_own_commands_fill_the_bus(
    arm_elsewhere: tuple[PiperDriver, subprocess.Popen[str]],
) -> None:
    """The driver's own commands come back to its reader (a CAN bus echoes every frame to the
    host's other sockets): frames waiting unread are then no sign that the arm still talks."""
    arm, emu = arm_elsewhere
    arm.enable()
    emu.send_signal(signal.SIGSTOP)

    def commanding_is_refused() -> bool:
        if arm.fault() is not None:
            return True
        arm.command(np.asarray(HOME_RAD), 0.0)
        return arm.read().fault is not None  # read at once after sending, as a trajectory does

    _until(commanding_is_refused)
    assert "no feedback" in (arm.fault() or "")
    with pytest.raises(ArmFault, match="no feedback"):
        arm.command(np.asarray(HOME_RAD), 0.0)
