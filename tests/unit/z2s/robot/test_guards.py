"""The motion service's guard on trajectories from outside the phase chain (a learned policy):
the real MotionService over the in-memory bus, a robot driver that records what reached it."""

from __future__ import annotations

import numpy as np
import pytest

from schemas import endpoints as ep
from schemas.rpc import RejectReason, RpcErrorKind
from schemas.sim import Arm, JointTrajectory
from services.bus import RpcRemoteError
from services.bus.memory import MemoryNetwork
from services.motion.config import MotionSettings
from services.motion.service import MotionService
from sim.config import SimSettings
from sim.service import SimService
from z2s.robot.guards import trajectory_violations
from z2s.robot.ik import ArmIK
from z2s.robot.model import inside_limits, joint_limits
from z2s.robot.phases import min_jerk, phase_duration

pytestmark = pytest.mark.unit

HOME = [0.0, 0.25, -0.9, 0.0, 0.75, 0.0]


def _traj(*points: list[float]) -> JointTrajectory:
    return JointTrajectory(
        arm=Arm.left, positions_rad=[list(p) for p in points], gripper_m=[0.035] * len(points)
    )


def test_guard_names_the_point_and_the_joint() -> None:
    lim = joint_limits()
    beyond = list(HOME)
    beyond[1] = float(lim[1, 1]) + 0.3
    why = trajectory_violations(_traj(HOME, beyond), ArmIK())
    assert any("point 1" in w and "joint2" in w for w in why), why
    assert trajectory_violations(_traj(HOME, HOME), ArmIK()) == []


def test_an_arm_settled_just_past_its_wrist_limit_can_be_moved_off_it() -> None:
    """Seen in a policy's deployment: the wrist, sent to its limit with an object in hand,
    stood 2-3 mrad past it, and every trajectory from there was refused at its first point."""
    lim = joint_limits()
    stood = np.asarray(HOME)
    stood[5] = float(lim[5, 0]) - 0.003
    target = np.asarray(HOME)
    raw = min_jerk(stood, target, phase_duration(stood, target))
    assert any(
        "point 0" in w and "joint6" in w for w in trajectory_violations(_traj(*raw), ArmIK())
    )
    start = inside_limits(stood)
    assert np.abs(start - stood).max() < 0.004  # a step of a few mrad, not a jump
    fixed = min_jerk(start, target, phase_duration(start, target))
    assert trajectory_violations(_traj(*fixed), ArmIK()) == []


def test_guard_refuses_a_tcp_inside_the_table() -> None:
    ik = ArmIK()
    down = np.eye(4)
    down[:3, :3] = np.diag([1.0, -1.0, -1.0])  # gripper pointing straight down
    down[:3, 3] = (0.35, 0.0, -0.20)  # 5 cm below the table top (z = -0.15 in the base frame)
    res = ik.solve(down, np.asarray(HOME))
    assert res.pos_err_m < 0.01, res.describe()
    why = trajectory_violations(_traj(HOME, list(res.q)), ik)
    assert any("TCP z" in w for w in why), why


async def test_a_policy_keyframe_out_of_bounds_never_reaches_the_driver() -> None:
    """The real motion service in front of the real sim driver (MuJoCo), over the in-memory bus:
    a refused trajectory leaves the arm and the sim clock where they were."""
    net = MemoryNetwork("guards")
    async with net.bus("sim") as sbus, net.bus("motion") as mbus, net.bus("policy") as policy:
        sim = SimService(sbus, SimSettings())
        await sim.setup()
        service = MotionService(mbus, MotionSettings())
        await service.setup()
        q0, t0 = sim.world.joint_positions(), sim.world.time_s
        lim = joint_limits()
        out = list(HOME)
        out[0] = float(lim[0, 1]) + 0.5
        with pytest.raises(RpcRemoteError) as err:
            await policy.call(ep.MOTION_EXECUTE, _traj(HOME, out))
        assert err.value.kind is RpcErrorKind.rejected
        assert err.value.reply.reason is RejectReason.guard
        assert "joint1" in err.value.reply.message
        assert sim.world.joint_positions() == q0  # nothing moved
        assert sim.world.time_s == t0
        ok = await policy.call(ep.MOTION_EXECUTE, _traj(HOME, HOME))
        assert np.allclose(ok.final_rad, HOME, atol=0.05)
        assert sim.world.time_s > t0  # this one reached the driver and ran
