"""An emulated AgileX Piper on a CAN bus: the arm's side of the wire, for tests without the arm.

It speaks the Piper's CAN protocol (V2, 1 Mbit/s, standard 11-bit ids, big-endian payloads) on
any python-can bus, so the driver under test is the real one on the vendor's ``piper_sdk``:

- it receives the enable/disable command (``0x471``), the quick stop and resume (``0x150``), the
  control mode (``0x151``: CAN control, MOVE J, speed rate in %), the joint targets
  (``0x155``-``0x157``, 0.001 degree) and the gripper command (``0x159``, 0.001 mm, 0.001 N m);
- it answers at ``FEEDBACK_HZ`` with the arm status (``0x2A1``), the joint angles
  (``0x2A5``-``0x2A7``), the gripper (``0x2A8``) and each motor's driver status
  (``0x261``-``0x266``: the enable bit, collision, over-current);
- the joints move toward their targets at the commanded speed rate of ``MAX_JOINT_SPEED_RAD_S``
  only while the motors are enabled, CAN control is on and no quick stop or fault holds them.

What happens at the arm is injectable: :meth:`PiperEmulator.inject_collision` (a motor's
collision protection trips: the arm stops and reports it), :meth:`clear_fault` (a person clears
it), :meth:`power_off` (the feedback goes silent), :meth:`press_estop`.

``python -m hardware.piper_emulator --interface udp_multicast --channel 239.74.163.2`` runs one
as a process (Ctrl-C stops it; it prints one line once it answers on the bus).
"""

from __future__ import annotations

import argparse
import contextlib
import math
import random
import signal
import struct
import threading
import time
from dataclasses import dataclass, field

import can
import numpy as np

__all__ = ["FEEDBACK_HZ", "MAX_JOINT_SPEED_RAD_S", "PiperEmulator", "main"]

FEEDBACK_HZ = 200.0
MAX_JOINT_SPEED_RAD_S = 3.0  # at a 100 % speed rate
MAX_GRIPPER_SPEED_M_S = 0.1

# CAN ids (the vendor's protocol V2)
ENABLE, MOTION_1, MOTION_2 = 0x471, 0x150, 0x151
JOINT_CTRL = (0x155, 0x156, 0x157)
GRIPPER_CTRL = 0x159
STATUS, GRIPPER_FB = 0x2A1, 0x2A8
JOINT_FB = (0x2A5, 0x2A6, 0x2A7)
LOW_SPEED_FB = tuple(range(0x261, 0x267))

# arm_status codes of 0x2A1
NORMAL, EMERGENCY_STOP, COLLISION = 0x00, 0x01, 0x07
# driver status bits of 0x261-0x266
BIT_OVERCURRENT, BIT_COLLISION, BIT_ENABLED = 1 << 2, 1 << 4, 1 << 6


def _mdeg(rad: float) -> int:
    return round(math.degrees(rad) * 1000)


@dataclass
class _ArmState:
    q_rad: np.ndarray = field(default_factory=lambda: np.zeros(6))
    target_rad: np.ndarray = field(default_factory=lambda: np.zeros(6))
    gripper_m: float = 0.0
    gripper_target_m: float = 0.0
    gripper_enabled: bool = False
    enabled: np.ndarray = field(default_factory=lambda: np.zeros(6, dtype=bool))
    can_control: bool = False
    speed_rate: int = 0
    estop: bool = False
    collision_motor: int | None = None
    powered: bool = True


class PiperEmulator:
    """One emulated Piper on ``bus``; ``start()`` runs its receive and feedback threads."""

    def __init__(self, bus: can.BusABC, q0_rad: np.ndarray | None = None) -> None:
        self.bus = bus
        self.state = _ArmState()
        if q0_rad is not None:
            self.state.q_rad = np.asarray(q0_rad, dtype=float).copy()
            self.state.target_rad = self.state.q_rad.copy()
        self._pending = [0] * 6  # joint targets arrive in three frames of two
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._threads: list[threading.Thread] = []
        self.frames_received = 0
        self._lose: dict[int, float] = {}  # arbitration id -> the share of its frames lost
        self._noise = random.Random(0)

    # --- what a person at the arm can do ---------------------------------------------------
    def inject_collision(self, motor: int = 2) -> None:
        """The motor's collision protection trips: the arm stops where it is."""
        with self._lock:
            self.state.collision_motor = motor
            self.state.target_rad = self.state.q_rad.copy()

    def clear_fault(self) -> None:
        """The person at the arm clears the tripped protection (the arm holds where it is)."""
        with self._lock:
            self.state.collision_motor = None
            self.state.estop = False
            self.state.target_rad = self.state.q_rad.copy()

    def power_off(self) -> None:
        """The arm loses power: no more feedback on the bus."""
        with self._lock:
            self.state.powered = False

    def press_estop(self) -> None:
        with self._lock:
            self.state.estop = True

    def lose_frames(self, arbitration_id: int, share: float) -> None:
        """This share of the feedback frames with this id is lost on the bus (noise, a full
        bus), drawn frame by frame from a seeded generator."""
        with self._lock:
            self._lose[arbitration_id] = share

    def joints(self) -> np.ndarray:
        with self._lock:
            return self.state.q_rad.copy()

    # --- lifecycle -------------------------------------------------------------------------
    def start(self) -> PiperEmulator:
        for target in (self._receive, self._feedback):
            t = threading.Thread(target=target, daemon=True)
            t.start()
            self._threads.append(t)
        return self

    def stop(self) -> None:
        self._stop.set()
        for t in self._threads:
            t.join(2.0)

    def __enter__(self) -> PiperEmulator:
        return self.start()

    def __exit__(self, *_exc: object) -> None:
        self.stop()

    # --- the wire ----------------------------------------------------------------------
    def _receive(self) -> None:
        while not self._stop.is_set():
            msg = self.bus.recv(0.05)
            if msg is None or msg.is_extended_id:
                continue
            with self._lock:
                self._apply(msg.arbitration_id, bytes(msg.data))

    def _apply(self, can_id: int, data: bytes) -> None:
        s = self.state
        if not s.powered:
            return
        self.frames_received += 1
        if can_id == ENABLE:
            motor, flag = data[0], data[1]
            motors = range(6) if motor in (7, 0xFF) else [motor - 1]
            for m in motors:
                if 0 <= m < 6:
                    s.enabled[m] = flag == 0x02
            if flag == 0x02:
                s.target_rad = s.q_rad.copy()  # an enabled arm holds where it stands
        elif can_id == MOTION_1:
            if data[0] == 0x01:
                s.estop = True
            elif data[0] == 0x02:  # resume: clears the stop and a tripped protection
                s.estop = False
                s.collision_motor = None
                s.target_rad = s.q_rad.copy()
        elif can_id == MOTION_2:
            s.can_control = data[0] == 0x01
            s.speed_rate = min(100, data[2])
        elif can_id in JOINT_CTRL:
            i = JOINT_CTRL.index(can_id)
            a, b = struct.unpack(">ii", data[:8])
            self._pending[2 * i], self._pending[2 * i + 1] = a, b
            if i == 2 and self._accepting():  # the third frame completes a target
                s.target_rad = np.radians(np.asarray(self._pending, dtype=float) / 1000.0)
        elif can_id == GRIPPER_CTRL:
            angle, _effort = struct.unpack(">iH", data[:6])
            s.gripper_enabled = data[6] in (0x01, 0x03)
            if s.gripper_enabled and self._accepting():
                s.gripper_target_m = angle / 1e6

    def _accepting(self) -> bool:
        s = self.state
        return bool(s.enabled.all()) and s.can_control and not s.estop and s.collision_motor is None

    def _step(self, dt: float) -> None:
        s = self.state
        if self._accepting():
            v = MAX_JOINT_SPEED_RAD_S * s.speed_rate / 100.0 * dt
            s.q_rad = s.q_rad + np.clip(s.target_rad - s.q_rad, -v, v)
        if s.gripper_enabled and self._accepting():
            g = MAX_GRIPPER_SPEED_M_S * dt
            s.gripper_m += float(np.clip(s.gripper_target_m - s.gripper_m, -g, g))

    def _frames(self) -> list[can.Message]:
        s = self.state
        if s.estop:
            arm_status = EMERGENCY_STOP
        elif s.collision_motor is not None:
            arm_status = COLLISION
        else:
            arm_status = NORMAL
        moving = int(np.abs(s.target_rad - s.q_rad).max() > 1e-4)
        out = [
            (STATUS, struct.pack(">BBBBBBH", int(s.can_control), arm_status, 1, 0, moving, 0, 0)),
            *(
                (JOINT_FB[i], struct.pack(">ii", _mdeg(s.q_rad[2 * i]), _mdeg(s.q_rad[2 * i + 1])))
                for i in range(3)
            ),
            (GRIPPER_FB, struct.pack(">iHBB", round(s.gripper_m * 1e6), 0, 0x40, 0)),
        ]
        for m in range(6):
            bits = BIT_ENABLED if s.enabled[m] else 0
            if s.collision_motor == m + 1:
                bits |= BIT_COLLISION
            out.append((LOW_SPEED_FB[m], struct.pack(">HhbBH", 240, 30, 30, bits, 0)))
        return [can.Message(arbitration_id=i, data=d, is_extended_id=False) for i, d in out]

    def _lost(self, arbitration_id: int) -> bool:
        share = self._lose.get(arbitration_id, 0.0)
        return share > 0.0 and self._noise.random() < share

    def _feedback(self) -> None:
        period = 1.0 / FEEDBACK_HZ
        last = time.monotonic()
        while not self._stop.is_set():
            now = time.monotonic()
            with self._lock:
                self._step(now - last)
                frames = self._frames() if self.state.powered else []
                frames = [f for f in frames if not self._lost(f.arbitration_id)]
            last = now
            for f in frames:
                with contextlib.suppress(can.CanError):  # a full bus drops feedback, as the arm's
                    self.bus.send(f)
            self._stop.wait(max(0.0, period - (time.monotonic() - now)))


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m hardware.piper_emulator", description=__doc__)
    p.add_argument("--interface", default="udp_multicast", help="python-can interface")
    p.add_argument("--channel", default="239.74.163.2", help="python-can channel")
    p.add_argument("--port", type=int, default=None, help="UDP port (udp_multicast only)")
    args = p.parse_args(argv)
    options = {"port": args.port} if args.port is not None else {}
    stop = threading.Event()
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    with (
        can.Bus(interface=args.interface, channel=args.channel, **options) as bus,
        PiperEmulator(bus),
    ):
        print(f"emulated Piper on {args.interface}:{args.channel}", flush=True)
        # woken now and then: a signal taken by another thread runs its handler only once the
        # main thread is back in Python, which an untimed wait never is
        while not stop.wait(0.2):
            pass
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
