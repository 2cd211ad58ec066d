"""One AgileX Piper arm on the vendor's ``piper_sdk`` (CAN through python-can).

Units at this boundary are the cell's: joint angles in radians in the order of the arm model
(``z2s.robot.model.ARM_JOINTS``), the gripper as the opening in metres; the SDK's 0.001 degree
and 0.001 mm integers stay inside this module.

Lifecycle (:class:`ArmState`): ``connect()`` opens the bus and waits for the arm's feedback;
``enable()`` enables the motors and takes CAN control (MOVE J at the binding's speed rate)
holding the arm where it stands; ``command()`` sends one joint + gripper target; ``halt()``
holds the arm where it is now; ``close()`` holds, disables the motors and closes the bus. A
fault (a tripped protection, an emergency stop, a status error, feedback silent for longer
than ``FEEDBACK_TIMEOUT_S``) is read by ``fault()``; ``command()`` refuses to move a faulted
arm with :class:`ArmFault`, which the cell driver turns into a halt of both arms and an
infrastructure error on the trajectory's reply.

Silence is judged on the bus's timeline, not on this process's scheduling. Every frame carries
its kernel receive stamp, but the SDK's reader thread can be kept from the CPU (or the GIL) on a
busy host for longer than the timeout while the arm keeps talking: the newest *parsed* feedback
is then old although newer frames wait in the socket. So the driver also keeps the stamp of the
newest frame of any kind the reader has taken (the bus is known up to there). Feedback older
than the timeout is a fault when the bus carried other frames (this driver's own commands, say)
for longer than the timeout after it, or when no frame waits unread (the reader is up to date
and the bus is quiet); otherwise the reader is only late, which is tolerated up to
``READER_STALL_S`` and then reported as a stalled reader. On a bus with no file descriptor to
look at (python-can interfaces without ``fileno()``) the age alone decides, as before.

Errors::

    HardwareError
    +-- ArmFault       the arm cannot move now (fault, not connected, not enabled, no feedback)
"""

from __future__ import annotations

import contextlib
import enum
import json
import logging
import math
import os
import select
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from hardware.errors import ArmFault
from schemas.bindings import PiperArm
from schemas.sim import Arm

__all__ = ["FEEDBACK_TIMEOUT_S", "READER_STALL_S", "ArmReading", "ArmState", "PiperDriver"]

log = logging.getLogger("z2s.hardware.piper")

FEEDBACK_TIMEOUT_S = 0.25  # joint feedback older than this: the link or the arm is down
# Frames waiting unread while the newest parsed one is this old: the SDK's reader is stalled
# (a host this overloaded must not drive an arm on feedback that old). Measured here with both
# cores busy, the reader's lag (kernel stamp to parse) peaked at ~70 ms.
READER_STALL_S = 1.0
# The joints arrive in three frames (0x2A5-0x2A7), the gripper and the status in others: the
# first frame heard says the arm is there, not that every field has been heard. ``connect()``
# returns once feedback has kept coming this long (twenty cycles of the arm's 200 Hz).
FEEDBACK_SETTLE_S = 0.1
ARM_STATUS = {  # the 0x2A1 arm_status codes that stop the arm (the vendor's names)
    0x01: "emergency stop",
    0x02: "no IK solution",
    0x03: "singularity",
    0x04: "target beyond a joint limit",
    0x05: "joint communication error",
    0x06: "joint brake not released",
    0x07: "collision",
    0x09: "joint status error",
    0x0A: "other error",
    0x0E: "main controller over temperature",
    0x0F: "release resistor over temperature",
}
DRIVER_BITS = (  # per motor, the driver status flags that are faults
    ("voltage_too_low", "supply voltage low"),
    ("driver_overcurrent", "over-current"),
    ("driver_overheating", "driver over temperature"),
    ("motor_overheating", "motor over temperature"),
    ("collision_status", "collision protection tripped"),
    ("driver_error_status", "driver error"),
    ("stall_status", "stall protection tripped"),
)


class ArmState(enum.Enum):
    closed = "closed"
    connected = "connected"
    enabled = "enabled"


@dataclass(frozen=True, slots=True)
class ArmReading:
    q_rad: np.ndarray  # (6,)
    gripper_m: float
    stamp_s: float  # the feedback's receive time (the host's clock)
    fault: str | None


_CONFIG_LOCK = threading.Lock()


@contextlib.contextmanager
def _can_config(extra: dict[str, int]) -> Iterator[None]:
    """Bus options the SDK has no parameter for, through python-can's own ``CAN_CONFIG``
    (the SDK opens the bus with only a channel and an interface)."""
    if not extra:
        yield
        return
    with _CONFIG_LOCK:
        before = os.environ.get("CAN_CONFIG")
        os.environ["CAN_CONFIG"] = json.dumps(extra)
        try:
            yield
        finally:
            if before is None:
                os.environ.pop("CAN_CONFIG", None)
            else:
                os.environ["CAN_CONFIG"] = before


def _code(v: Any) -> int:
    return int(getattr(v, "value", v))  # the SDK gives an enum or an int


class PiperDriver:
    def __init__(self, arm: Arm, binding: PiperArm) -> None:
        self.arm = arm
        self.binding = binding
        self.state = ArmState.closed
        self._sdk: Any = None  # the vendor's C_PiperInterface_V2 (untyped)
        self._held: str | None = None  # a stop this driver commanded, kept until close
        self._heard_s = 0.0  # receive stamp of the newest frame of any id the reader has taken

    # --- lifecycle -----------------------------------------------------------------------
    def connect(self, timeout_s: float = 5.0) -> None:
        if self.state is not ArmState.closed:
            raise ArmFault(f"{self.arm.value} arm: connect() twice")
        from piper_sdk import C_PiperInterface_V2

        b = self.binding
        extra = {"port": b.udp_port} if b.udp_port is not None else {}
        try:
            sdk = C_PiperInterface_V2(b.can_interface, judge_flag=False, can_auto_init=False)
            with _can_config(extra):
                sdk.CreateCanBus(
                    b.can_interface, bustype=b.bustype, judge_flag=b.bustype == "socketcan"
                )
            self._follow_the_reader(sdk)
            sdk.ConnectPort()
        except (ConnectionError, ValueError, RuntimeError, OSError) as exc:
            raise ArmFault(f"{self.arm.value} arm: cannot open {b.can_interface}: {exc}") from exc
        self._sdk = sdk
        deadline = time.monotonic() + timeout_s
        first: float | None = None
        while first is None or self._stamp() < first + FEEDBACK_SETTLE_S:
            if first is None and self._age_s() <= FEEDBACK_TIMEOUT_S:
                first = self._stamp()
            if time.monotonic() > deadline:
                self._disconnect()
                raise ArmFault(
                    f"{self.arm.value} arm: no feedback from the Piper on {b.can_interface}"
                    f" ({b.bustype}) in {timeout_s:.0f} s: is it powered, is the interface up"
                    " at 1 Mbit/s?"
                )
            time.sleep(0.02)
        self.state = ArmState.connected

    def enable(self, timeout_s: float = 5.0) -> None:
        if self.state is not ArmState.connected:
            raise ArmFault(f"{self.arm.value} arm: enable() needs a connected arm")
        sdk = self._api()
        deadline = time.monotonic() + timeout_s
        while not all(sdk.GetArmEnableStatus()):
            if time.monotonic() > deadline:
                raise ArmFault(f"{self.arm.value} arm: motors did not enable in {timeout_s:.0f} s")
            sdk.EnablePiper()
            time.sleep(0.05)
        r = self.read()
        self._mode()
        self._send(r.q_rad, r.gripper_m)  # hold where it stands
        self.state = ArmState.enabled

    def close(self, timeout_s: float = 2.0) -> None:
        if self.state is ArmState.closed:
            return
        sdk = self._api()
        try:
            if self.state is ArmState.enabled and self._silence() is None:
                self.halt()
                deadline = time.monotonic() + timeout_s
                while any(sdk.GetArmEnableStatus()) and time.monotonic() < deadline:
                    sdk.DisablePiper()
                    time.sleep(0.05)
        finally:
            self._disconnect()

    # --- reading -----------------------------------------------------------------------
    def read(self) -> ArmReading:
        sdk = self._api()
        j = sdk.GetArmJointMsgs()
        js = j.joint_state
        mdeg = [js.joint_1, js.joint_2, js.joint_3, js.joint_4, js.joint_5, js.joint_6]
        q = np.radians(np.asarray(mdeg, dtype=float) / 1000.0)
        g = sdk.GetArmGripperMsgs().gripper_state.grippers_angle / 1e6
        return ArmReading(
            q_rad=q, gripper_m=float(g), stamp_s=float(j.time_stamp), fault=self.fault()
        )

    def fault(self) -> str | None:
        """Why the arm cannot move now, in words; None when it can."""
        if self._held is not None:
            return self._held
        sdk = self._api()
        if (why := self._silence()) is not None:
            return why
        status = _code(sdk.GetArmStatus().arm_status.arm_status)
        if status in ARM_STATUS:
            return f"arm status: {ARM_STATUS[status]}"
        low = sdk.GetArmLowSpdInfoMsgs()
        for m in range(1, 7):
            foc = getattr(low, f"motor_{m}").foc_status
            for attr, words in DRIVER_BITS:
                if getattr(foc, attr):
                    return f"joint {m}: {words}"
            if self.state is ArmState.enabled and not foc.driver_enable_status:
                return f"joint {m}: motor disabled"
        return None

    # --- commanding ----------------------------------------------------------------------
    def command(self, q_rad: np.ndarray, gripper_m: float) -> None:
        if self.state is not ArmState.enabled:
            raise ArmFault(f"{self.arm.value} arm is {self.state.value}, not enabled")
        why = self.fault()
        if why is not None:
            raise ArmFault(f"{self.arm.value} arm: {why}")
        self._send(np.asarray(q_rad, dtype=float), gripper_m)

    def halt(self) -> None:
        """Hold where the arm is now (the motors stay enabled)."""
        r = self.read()
        self._send(r.q_rad, r.gripper_m)

    def emergency_stop(self) -> None:
        """The arm's own quick stop (it needs a resume and a re-enable to move again)."""
        self._api().EmergencyStop(0x01)
        self._held = "emergency stop commanded"

    # --- the SDK -------------------------------------------------------------------------
    def _api(self) -> Any:
        if self._sdk is None:
            raise ArmFault(f"{self.arm.value} arm: not connected")
        return self._sdk

    def _stamp(self) -> float:
        return float(self._api().GetArmJointMsgs().time_stamp)

    def _age_s(self) -> float:
        stamp = self._stamp()
        return math.inf if stamp <= 0 else max(0.0, time.time() - stamp)

    def _follow_the_reader(self, sdk: Any) -> None:
        """Keep the receive stamp of every frame the SDK's reader takes, whatever its id."""
        port = sdk.GetCanBus()
        parse = getattr(port, "callback_function", None)
        if parse is None:  # an SDK that parses otherwise: the queue alone tells a late reader
            return

        def stamped(msg: Any) -> None:
            self._heard_s = float(msg.timestamp)
            parse(msg)

        port.callback_function = stamped

    def _silence(self) -> str | None:
        """Why the arm's feedback counts as silent now; None while it does not."""
        joint = self._stamp()
        now = time.time()
        age = math.inf if joint <= 0 else max(0.0, now - joint)
        if age <= FEEDBACK_TIMEOUT_S:
            return None
        if self._heard_s - joint > FEEDBACK_TIMEOUT_S or not self._frames_waiting():
            return f"no feedback for {age:.1f} s (CAN link lost or arm powered off)"
        if now - self._heard_s > READER_STALL_S:
            return (
                f"feedback unread for {now - self._heard_s:.1f} s (the CAN reader is stalled:"
                " the host is overloaded)"
            )
        return None  # frames wait unread: the reader is late, the arm may well be talking

    def _frames_waiting(self) -> bool | None:
        """Whether frames wait in the bus's receive queue that the SDK's reader has not taken
        yet; None where the bus has no descriptor to look at."""
        port = self._api().GetCanBus()
        bus: Any = getattr(port, "recv_bus", None)  # the SDK reader's own bus (0.6: rx, tx apart)
        if bus is None:
            bus = getattr(port, "bus", None)  # older SDKs: one bus both ways
        try:
            fd = int(bus.fileno())
        except (AttributeError, NotImplementedError, OSError, ValueError):
            return None
        if fd < 0:
            return None
        try:
            readable, _, _ = select.select([fd], [], [], 0.0)
        except (OSError, ValueError):  # closed under us: nothing can be waiting
            return False
        return bool(readable)

    def _mode(self) -> None:
        rate = max(1, min(100, round(100 * self.binding.speed_scale)))
        self._api().MotionCtrl_2(0x01, 0x01, rate, 0x00)  # CAN control, MOVE J

    def _send(self, q_rad: np.ndarray, gripper_m: float) -> None:
        sdk = self._api()
        mdeg = [round(math.degrees(float(v)) * 1000) for v in q_rad]
        self._mode()  # the arm drops out of CAN control unless told every cycle
        sdk.JointCtrl(*mdeg)
        effort = round(self.binding.gripper_effort_nm * 1000)
        sdk.GripperCtrl(round(max(0.0, gripper_m) * 1e6), effort, 0x01, 0)

    def _disconnect(self) -> None:
        sdk, self._sdk = self._sdk, None
        self.state = ArmState.closed
        self._held = None
        if sdk is not None:
            try:
                sdk.DisconnectPort()  # stops its reader and closes the bus
            except Exception as exc:  # the vendor raises bare exceptions on a dead bus
                log.warning("%s arm: closing the bus: %s", self.arm.value, exc)
