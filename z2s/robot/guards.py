"""Workspace guards on a joint trajectory: what any motion must satisfy before it reaches the
robot driver, whoever produced it (the phase chain, a learned policy, a script).

Every point must lie within the arm file's joint limits, and the TCP (forward kinematics on the
same arm model) must stay inside :class:`schemas.workspace.WorkspaceGuards`'s box.
"""

from __future__ import annotations

from functools import cache

import mujoco
import numpy as np

from schemas.sim import JointTrajectory
from schemas.workspace import GUARDS, WorkspaceGuards
from z2s.robot.ik import ArmIK
from z2s.robot.model import ARM_JOINTS, GRIPPER_MAX_M, arm_model, joint_limits

__all__ = ["link_collision", "trajectory_violations"]

LIMIT_TOL_RAD = 1e-3
LINK_MARGIN_M = 0.01
# the links that can swing into the mount or the table (link1 and the base sit on the mount)
SWEPT_GEOMS = ("link2", "link3", "link4", "link5", "palm")


@cache
def _arm() -> tuple[mujoco.MjModel, mujoco.MjData, list[int]]:
    m = arm_model()
    return m, mujoco.MjData(m), [int(m.jnt_qposadr[m.joint(j).id]) for j in ARM_JOINTS]


def _geom_points(m: mujoco.MjModel, d: mujoco.MjData, gid: int) -> tuple[np.ndarray, float]:
    """Points along a geom's core (capsule axis ends, box corners, sphere centre) and the
    radius to add around them, in the arm's base frame."""
    pos, R, size = d.geom_xpos[gid], d.geom_xmat[gid].reshape(3, 3), m.geom_size[gid]
    kind = m.geom_type[gid]
    if kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
        ends = pos + np.outer(np.linspace(-1.0, 1.0, 5), R[:, 2] * size[1])
        return ends, float(size[0])
    if kind == mujoco.mjtGeom.mjGEOM_BOX:
        signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
        return pos + (signs * size) @ R.T, 0.0
    return pos[None, :], float(size[0])


def link_collision(q: np.ndarray, guards: WorkspaceGuards = GUARDS) -> str | None:
    """Which arm link at joint positions ``q`` would be inside the arm's mount or under the
    table top (what the scene camera does not see, so the grasp's collision check cannot);
    None when clear."""
    m, d, adr = _arm()
    d.qpos[adr] = np.asarray(q, dtype=float)
    mujoco.mj_kinematics(m, d)
    for name in SWEPT_GEOMS:
        pts, r = _geom_points(m, d, m.geom(name).id)
        low = pts[:, 2] - r - LINK_MARGIN_M
        if bool(np.any(low < guards.table_z_m)):
            return f"{name} under the table top"
        near = np.hypot(pts[:, 0], pts[:, 1]) < guards.mount_radius_m + r + LINK_MARGIN_M
        if bool(np.any(near & (low < 0.0))):
            return f"{name} inside the arm's mount"
    return None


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
