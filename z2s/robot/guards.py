"""Workspace guards on a joint trajectory: what any motion must satisfy before it reaches the
robot driver, whoever produced it (the phase chain, a learned policy, a script).

Every point must lie within the arm file's joint limits, and the TCP (forward kinematics on the
same arm model) must stay inside :class:`schemas.workspace.WorkspaceGuards`'s box.
"""

from __future__ import annotations

import numpy as np

from schemas.sim import JointTrajectory
from schemas.workspace import GUARDS, WorkspaceGuards
from z2s.robot.ik import ArmIK
from z2s.robot.model import GRIPPER_MAX_M, joint_limits

__all__ = ["trajectory_violations"]

LIMIT_TOL_RAD = 1e-3


def trajectory_violations(
    traj: JointTrajectory, ik: ArmIK, guards: WorkspaceGuards = GUARDS
) -> list[str]:
    """The first violation of each kind along ``traj``, naming the point; empty when it is safe."""
    q = np.asarray(traj.positions_rad, dtype=float)
    out: list[str] = []
    if q.ndim != 2 or q.shape[1] != 6:
        return [f"positions_rad must hold six joints per point, got shape {list(q.shape)}"]
    if len(traj.gripper_m) != len(q):
        out.append(f"gripper_m has {len(traj.gripper_m)} points, positions_rad {len(q)}")
    lim = joint_limits()
    bad = np.argwhere((q < lim[:, 0] - LIMIT_TOL_RAD) | (q > lim[:, 1] + LIMIT_TOL_RAD))
    if len(bad):
        i, j = (int(v) for v in bad[0])
        out.append(
            f"point {i}: joint{j + 1}={q[i, j]:.3f} rad outside its limits "
            f"[{lim[j, 0]:.3f}, {lim[j, 1]:.3f}]"
        )
    grip = np.asarray(traj.gripper_m, dtype=float)
    if len(grip) and (grip.min() < -1e-6 or grip.max() > GRIPPER_MAX_M + 1e-6):
        out.append(f"gripper opening outside [0, {GRIPPER_MAX_M:.3f}] m")
    for i, qi in enumerate(q):
        p = ik.fk(qi)[:3, 3]
        why = guards.tcp_violations((float(p[0]), float(p[1]), float(p[2])))
        if why:
            out.append(f"point {i}: " + "; ".join(why))
            break
    return out
