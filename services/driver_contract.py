"""The cell driver contract, as a suite that checks a running driver over the bus.

What any cell driver (the sim, a Piper arm with RealSense cameras, a user's own) must serve,
so that perception, motion, recording and the orchestrator work on it unchanged:

- liveliness: the token ``z2s/<cell>/alive/sim`` (the driver serves the ``sim/*`` keys);
- ``sim/scene_info``: both arms with the arm model's joint names, rigid base frames, and every
  camera of ``schemas.sensors.CAMERAS`` with its size;
- ``sim/joint_states``: the arm model's names (``<arm>_<joint>``, then ``<arm>_gripper``),
  radians within the arm model's joint limits, finger openings in metres within the stroke,
  at least ``MIN_JOINT_HZ`` while idle, stamps strictly increasing on the cell's clock;
- ``sim/camera/<name>``: RGB uint8 at the declared size, with its intrinsics and a rigid
  ``T_world_cam``; where declared RGB-D, float32 depth in metres aligned to the colour image
  in every frame taken with the arms still (a driver may leave it out while an arm moves:
  the recorder logs RGB, and perception waits for a still frame);
  stamps on the same clock as the joint states;
- ``sim/execute``: a trajectory is tracked (the reply's final joints at the last target, the
  reply's ``sim_time_s`` the cell's clock), the joint states say ``moving`` meanwhile, the
  gripper opens and closes, and a malformed trajectory is refused with a typed error;
- ``sim/halt``: a running trajectory stops at once and the reply says ``halted``.

``z2s conform [--cell NAME]`` runs it against whatever driver serves the cell now (exit code 0
when every check passes; it moves the left arm a little and brings it back, so the arm must be
free to move); ``tests/e2e/test_driver_contract.py`` runs it against the sim in CI.
"""

from __future__ import annotations

import argparse
import asyncio
import itertools
import time
from collections.abc import Awaitable, Callable
from dataclasses import dataclass

import numpy as np

from schemas import endpoints as ep
from schemas.sensors import CAMERAS, CameraFrameMeta, JointState
from schemas.sim import (
    Arm,
    ExecutionResult,
    HaltRequest,
    JointTrajectory,
    SceneInfo,
    SceneInfoRequest,
)
from services.bus import Bus, BusSettings, Frame, RpcError, RpcRemoteError
from services.bus.lifecycle import load_settings
from z2s.robot.model import ARM_JOINTS, ARMS, GRIPPER_MAX_M, RATE_HZ, joint_limits

__all__ = ["MIN_JOINT_HZ", "Check", "check_driver", "main"]

MIN_JOINT_HZ = 0.5 * RATE_HZ  # idle joint-state rate a driver must keep up (wall clock)
TRACK_TOL_RAD = 0.03  # the reply's final joints vs the last target
CLOCK_TOL_S = 1.0  # camera stamps vs joint-state stamps (one clock, not the same instant)
FRAME_WAIT_S = 5.0
DRIVER = "sim"


@dataclass(frozen=True, slots=True)
class Check:
    name: str
    ok: bool
    detail: str


def _rigid(T: list[list[float]]) -> bool:
    m = np.asarray(T, dtype=float)
    if m.shape != (4, 4) or not np.allclose(m[3], [0, 0, 0, 1]):
        return False
    R = m[:3, :3]
    return bool(np.allclose(R @ R.T, np.eye(3), atol=1e-4) and np.linalg.det(R) > 0)


def _expected_names() -> list[str]:
    return [f"{a}_{j}" for a in ARMS for j in ARM_JOINTS] + [f"{a}_gripper" for a in ARMS]


async def _joint_states(bus: Bus, n: int, timeout_s: float) -> list[JointState]:
    out: list[JointState] = []
    async with bus.subscribe(ep.JOINT_STATES, maxsize=4 * n) as sub:
        deadline = time.monotonic() + timeout_s
        while len(out) < n:
            out.append(await sub.next(max(0.01, deadline - time.monotonic())))
    return out


async def _alive(bus: Bus) -> Check:
    watcher = bus.watch_alive()
    missing = await watcher.wait_for({DRIVER}, 10.0)
    watcher.close()
    return Check("liveliness", not missing, "alive" if not missing else "no liveliness token")


async def _scene_info(bus: Bus) -> tuple[Check, SceneInfo | None]:
    try:
        info = await bus.call(ep.SIM_SCENE_INFO, SceneInfoRequest())
    except RpcError as exc:
        return Check("scene_info", False, str(exc)), None
    bad = []
    arms = {a.arm.value: a for a in info.arms}
    if set(arms) != set(ARMS):
        bad.append(f"arms {sorted(arms)}, the arm model has {list(ARMS)}")
    for a in arms.values():
        if list(a.joint_names) != list(ARM_JOINTS):
            bad.append(f"{a.arm.value} joints {a.joint_names}")
        if not _rigid(a.T_world_base):
            bad.append(f"{a.arm.value} base frame is not a rigid transform")
    cams = {c.name for c in info.cameras}
    if not set(CAMERAS) <= cams:
        bad.append(f"cameras {sorted(cams)} lack {sorted(set(CAMERAS) - cams)}")
    return Check("scene_info", not bad, "; ".join(bad) or f"{len(arms)} arms, {sorted(cams)}"), info


async def _joints(bus: Bus) -> Check:
    try:
        t0 = time.monotonic()
        states = await _joint_states(bus, 30, 10.0)
        hz = (len(states) - 1) / max(1e-6, time.monotonic() - t0)
    except TimeoutError:
        return Check("joint_states", False, "fewer than 30 joint states in 10 s")
    bad = []
    names = _expected_names()
    limits = joint_limits()
    for js in states:
        if js.names != names:
            bad.append(f"names {js.names} (expected {names})")
            break
        q = np.asarray(js.position_rad)
        arm_q = q[: 6 * len(ARMS)].reshape(len(ARMS), 6)
        if not np.isfinite(q).all():
            bad.append("non-finite positions")
            break
        if ((arm_q < limits[:, 0] - 1e-3) | (arm_q > limits[:, 1] + 1e-3)).any():
            bad.append(f"positions outside the arm model's limits: {arm_q.round(3).tolist()}")
            break
        grip = q[6 * len(ARMS) :]
        if ((grip < -1e-3) | (grip > GRIPPER_MAX_M + 1e-3)).any():
            bad.append(f"finger openings {grip.tolist()} m outside [0, {GRIPPER_MAX_M:.3f}]")
            break
    stamps = [js.header.stamp_ns for js in states]
    if any(b <= a for a, b in itertools.pairwise(stamps)):
        bad.append("stamps do not strictly increase")
    if hz < MIN_JOINT_HZ:
        bad.append(f"{hz:.1f} Hz idle (at least {MIN_JOINT_HZ:.0f})")
    return Check("joint_states", not bad, "; ".join(bad) or f"{hz:.0f} Hz, names and units ok")


async def _camera(bus: Bus, name: str, info: SceneInfo | None) -> Check:
    declared = next((c for c in info.cameras if c.name == name), None) if info else None
    try:
        frame: Frame[CameraFrameMeta] = await bus.capture(ep.camera(name), FRAME_WAIT_S)
        js = (await _joint_states(bus, 1, 5.0))[0]
    except (TimeoutError, RpcError) as exc:
        return Check(f"camera {name}", False, f"no frame in {FRAME_WAIT_S:.0f} s ({exc})")
    bad = []
    meta = frame.meta
    rgb = np.asarray(frame.arrays.get("rgb"))
    k = meta.intrinsics
    if rgb.dtype != np.uint8 or rgb.shape != (k.height_px, k.width_px, 3):
        bad.append(f"rgb {rgb.dtype} {rgb.shape}, intrinsics {k.width_px}x{k.height_px}")
    if declared is not None and (declared.width_px, declared.height_px) != (
        k.width_px,
        k.height_px,
    ):
        bad.append(f"declared {declared.width_px}x{declared.height_px}")
    if not _rigid(meta.T_world_cam):
        bad.append("T_world_cam is not a rigid transform")
    if declared is not None and declared.has_depth:
        depth = frame.arrays.get("depth_m")
        if depth is None:
            bad.append("declared RGB-D, sent no depth_m")
        else:
            d = np.asarray(depth)
            valid = d[d > 0]
            if d.dtype != np.float32 or d.shape != rgb.shape[:2]:
                bad.append(f"depth {d.dtype} {d.shape} not aligned to rgb {rgb.shape[:2]}")
            elif valid.size == 0 or not 0.01 < float(np.median(valid)) < 20.0:
                bad.append("depth is not in metres (its median is outside 0.01-20)")
    skew = abs(meta.header.stamp_ns - js.header.stamp_ns) / 1e9
    if skew > CLOCK_TOL_S:
        bad.append(f"stamp {skew:.1f} s from the joint states' (not one clock)")
    what = f"{k.width_px}x{k.height_px}" + (" RGB-D" if "depth_m" in frame.arrays else " RGB")
    return Check(f"camera {name}", not bad, "; ".join(bad) or what)


def _joint0(q: np.ndarray, delta_rad: float) -> np.ndarray:
    out = q.copy()
    out[0] += delta_rad
    return out


def _trajectory(
    start: np.ndarray, delta_rad: float, grip_m: float, seconds: float, real_time: bool = False
) -> JointTrajectory:
    n = max(2, round(seconds * RATE_HZ))
    points = np.linspace(start, _joint0(start, delta_rad), n)
    return JointTrajectory(
        arm=Arm.left,
        positions_rad=points.tolist(),
        gripper_m=np.linspace(GRIPPER_MAX_M, grip_m, n).tolist(),
        phase="conformance",
        real_time=real_time,
    )


async def _left_q(bus: Bus) -> np.ndarray:
    js = (await _joint_states(bus, 1, 5.0))[0]
    return np.asarray([js.position_rad[js.names.index(f"left_{j}")] for j in ARM_JOINTS])


async def _execute(bus: Bus) -> Check:
    bad = []
    try:
        start = await _left_q(bus)
        moving: list[bool] = []

        async def watch() -> None:
            async with bus.subscribe(ep.JOINT_STATES, maxsize=256) as sub:
                while True:
                    moving.append((await sub.next(5.0)).moving)

        watcher = asyncio.ensure_future(watch())
        try:
            await asyncio.sleep(0.1)
            out: ExecutionResult = await bus.call(
                ep.SIM_EXECUTE, _trajectory(start, 0.15, 0.0, 1.0)
            )
        finally:
            watcher.cancel()
        last = start.copy()
        last[0] += 0.15
        err = float(np.abs(np.asarray(out.final_rad) - last).max())
        if err > TRACK_TOL_RAD:
            bad.append(f"final joints {err:.3f} rad from the last target")
        if out.final_gripper_m > 0.005:
            bad.append(f"gripper {out.final_gripper_m:.3f} m after closing")
        if not any(moving):
            bad.append("joint states never said moving")
        js = (await _joint_states(bus, 1, 5.0))[0]
        if abs(js.header.stamp_ns / 1e9 - out.sim_time_s) > CLOCK_TOL_S:
            bad.append("the reply's sim_time_s is not the joint states' clock")
        back = await bus.call(
            ep.SIM_EXECUTE, _trajectory(_joint0(start, 0.15), -0.15, GRIPPER_MAX_M, 1.0)
        )
        if back.final_gripper_m < GRIPPER_MAX_M - 0.005:
            bad.append(f"gripper {back.final_gripper_m:.3f} m after opening")
        try:
            await bus.call(
                ep.SIM_EXECUTE,
                JointTrajectory(arm=Arm.left, positions_rad=[[0.0] * 3], gripper_m=[0.0]),
            )
            bad.append("a 3-joint trajectory was accepted")
        except RpcRemoteError:
            pass
    except (RpcError, TimeoutError) as exc:
        bad.append(str(exc))
    return Check("execute", not bad, "; ".join(bad) or "tracked, gripper, moving, errors typed")


async def _halt(bus: Bus) -> Check:
    try:
        start = await _left_q(bus)
        run = asyncio.ensure_future(
            bus.call(ep.SIM_EXECUTE, _trajectory(start, 0.4, GRIPPER_MAX_M, 3.0, real_time=True))
        )
        await asyncio.sleep(0.6)
        t0 = time.monotonic()
        reply = await bus.call(ep.SIM_HALT, HaltRequest(arm=Arm.left))
        out: ExecutionResult = await run
        stop_s = time.monotonic() - t0
        moved = float(np.asarray(out.final_rad)[0] - start[0])
        await bus.call(
            ep.SIM_EXECUTE, _trajectory(_joint0(start, moved), -moved, GRIPPER_MAX_M, 1.0)
        )
    except (RpcError, TimeoutError) as exc:
        return Check("halt", False, str(exc))
    bad = []
    if Arm.left not in reply.halted:
        bad.append(f"the halt reply names {reply.halted}, not the moving left arm")
    if not out.halted:
        bad.append("the trajectory's reply does not say halted")
    if not 0.0 < moved < 0.35:
        bad.append(f"the arm moved {moved:.2f} of 0.4 rad: not stopped short")
    if stop_s > 0.5:
        bad.append(f"took {stop_s:.2f} s to stop")
    return Check("halt", not bad, "; ".join(bad) or f"stopped after {moved:.2f} of 0.4 rad")


async def check_driver(bus: Bus) -> list[Check]:
    """Every check of the contract against the driver serving ``bus``'s cell, in order."""
    checks = [await _alive(bus)]
    if not checks[0].ok:  # nothing serves the cell: the rest would only time out
        return checks
    info_check, info = await _scene_info(bus)
    checks.append(info_check)
    checks.append(await _joints(bus))
    for cam in CAMERAS:
        checks.append(await _camera(bus, cam, info))
    steps: list[Callable[[Bus], Awaitable[Check]]] = [_execute, _halt]
    for step in steps:
        checks.append(await step(bus))
    return checks


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="z2s conform", description=__doc__.split("\n")[0])
    p.add_argument("--cell", default=None, help="the cell to check (default: Z2S_CELL)")
    args = p.parse_args(argv)
    settings = load_settings(BusSettings, **({"cell": args.cell} if args.cell else {}))

    async def run() -> list[Check]:
        async with Bus(settings, "conformance", declare_alive=False) as bus:
            return await check_driver(bus)

    checks = asyncio.run(run())
    for c in checks:
        print(f"{'PASS' if c.ok else 'FAIL'}  {c.name:<20} {c.detail}")
    failed = [c.name for c in checks if not c.ok]
    print(
        f"{len(checks) - len(failed)}/{len(checks)} checks pass"
        + (f"; failed: {failed}" if failed else "")
    )
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
