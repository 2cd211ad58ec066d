"""Inverse kinematics on the arm model MuJoCo simulates (``sim/assets/piper_arm.xml``).

Damped-least-squares closed-loop IK on the ``tcp`` frame in the arm's base frame, with step
limiting, joint clamping and joints frozen at their limits while the iteration pushes outward
(otherwise it stalls against a limit). Two objectives:

- ``pose``: full 6-D error, converged within ``pos_tol_m`` and ``rot_tol_rad``;
- ``position_first``: position is the primary task, orientation a secondary one in its null
  space (needed where the reach of a table-height arm cannot keep the gripper straight down);
  converged on position alone, the orientation error is reported.

Random restarts (seeded, reproducible) cover seeds that converge to a limit-bound local minimum.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import numpy as np
import pinocchio as pin

from z2s.robot.model import ARM_XML

__all__ = ["ArmIK", "IKMode", "IKResult"]


class IKMode(Enum):
    pose = "pose"
    position_first = "position_first"


@dataclass(frozen=True, slots=True)
class IKResult:
    q: np.ndarray
    ok: bool
    pos_err_m: float
    rot_err_rad: float
    iterations: int

    def describe(self) -> str:
        rot_deg = np.degrees(self.rot_err_rad)
        return f"pos err {self.pos_err_m * 1000:.1f} mm, rot err {rot_deg:.1f} deg"


class ArmIK:
    """IK and FK of one arm; thread-unsafe (owns a Pinocchio data buffer)."""

    def __init__(self, damping: float = 1e-3, max_step_rad: float = 0.25) -> None:
        full = pin.buildModelFromMJCF(str(ARM_XML))
        # Lock the fingers: IK acts on the six arm joints only.
        finger_ids = [full.getJointId(n) for n in ("finger_left", "finger_right")]
        self.model = pin.buildReducedModel(full, finger_ids, pin.neutral(full))
        self.data = self.model.createData()
        self.tcp = self.model.getFrameId("tcp")
        self.lower = self.model.lowerPositionLimit.copy()
        self.upper = self.model.upperPositionLimit.copy()
        self.damping = damping
        self.max_step = max_step_rad
        assert self.model.nq == 6, "the arm model must have six arm joints"

    def fk(self, q: np.ndarray) -> np.ndarray:
        """T_base_tcp (4x4) at joint positions ``q``."""
        pin.framesForwardKinematics(self.model, self.data, np.asarray(q, dtype=float))
        return np.asarray(self.data.oMf[self.tcp].homogeneous).copy()

    def _errors(self, q: np.ndarray, target: pin.SE3) -> tuple[np.ndarray, np.ndarray]:
        pin.framesForwardKinematics(self.model, self.data, q)
        cur = self.data.oMf[self.tcp]
        # world-aligned errors at the TCP
        e_pos = target.translation - cur.translation
        e_rot = pin.log3(target.rotation @ cur.rotation.T)
        return e_pos, e_rot

    def solve(
        self,
        T_base_tcp: np.ndarray,
        q_seed: np.ndarray,
        *,
        mode: IKMode = IKMode.pose,
        pos_tol_m: float = 1e-3,
        rot_tol_rad: float = np.radians(1.0),
        max_iter: int = 150,
        restarts: int = 8,
        seed: int = 0,
    ) -> IKResult:
        target = pin.SE3(np.asarray(T_base_tcp, dtype=float))
        rng = np.random.default_rng(seed)
        best: IKResult | None = None
        q0 = np.clip(np.asarray(q_seed, dtype=float), self.lower, self.upper)
        for attempt in range(restarts + 1):
            start = q0 if attempt == 0 else rng.uniform(self.lower, self.upper)
            res = self._solve_from(start, target, mode, pos_tol_m, rot_tol_rad, max_iter)
            if res.ok:
                return res
            if best is None or (res.pos_err_m, res.rot_err_rad) < (
                best.pos_err_m,
                best.rot_err_rad,
            ):
                best = res
        assert best is not None
        return best

    def _solve_from(
        self,
        q: np.ndarray,
        target: pin.SE3,
        mode: IKMode,
        pos_tol: float,
        rot_tol: float,
        max_iter: int,
    ) -> IKResult:
        q = q.copy()
        lam2 = self.damping
        for it in range(1, max_iter + 1):
            e_pos, e_rot = self._errors(q, target)
            pe, re = float(np.linalg.norm(e_pos)), float(np.linalg.norm(e_rot))
            done = pe < pos_tol and (mode is IKMode.position_first or re < rot_tol)
            if done:
                if mode is IKMode.position_first:  # polish orientation a little more
                    pass
                return IKResult(q, True, pe, re, it)
            J = pin.computeFrameJacobian(
                self.model, self.data, q, self.tcp, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
            )
            free = np.ones(6, dtype=bool)
            for _ in range(2):  # freeze joints pinned at a limit and pushed outward
                Jf = J[:, free]
                dq_f = self._step(Jf, e_pos, e_rot, mode, lam2)
                dq = np.zeros(6)
                dq[free] = dq_f
                at_low = (q <= self.lower + 1e-6) & (dq < 0)
                at_high = (q >= self.upper - 1e-6) & (dq > 0)
                blocked = (at_low | at_high) & free
                if not blocked.any():
                    break
                free &= ~blocked
            scale = max(1.0, float(np.max(np.abs(dq))) / self.max_step)
            q = np.clip(q + dq / scale, self.lower, self.upper)
        e_pos, e_rot = self._errors(q, target)
        pe, re = float(np.linalg.norm(e_pos)), float(np.linalg.norm(e_rot))
        ok = pe < pos_tol and (mode is IKMode.position_first or re < rot_tol)
        return IKResult(q, ok, pe, re, max_iter)

    @staticmethod
    def _step(
        J: np.ndarray, e_pos: np.ndarray, e_rot: np.ndarray, mode: IKMode, lam2: float
    ) -> np.ndarray:
        n = J.shape[1]
        if mode is IKMode.pose:
            e = np.concatenate([e_pos, e_rot])
            return J.T @ np.linalg.solve(J @ J.T + lam2 * np.eye(6), e)
        Jp, Jr = J[:3], J[3:]
        Jp_pinv = Jp.T @ np.linalg.inv(Jp @ Jp.T + lam2 * np.eye(3))
        dq1 = Jp_pinv @ e_pos
        N = np.eye(n) - Jp_pinv @ Jp
        JrN = Jr @ N
        dq2 = N @ (JrN.T @ np.linalg.solve(JrN @ JrN.T + 1e-2 * np.eye(3), e_rot - Jr @ dq1))
        return np.asarray(dq1 + 0.5 * dq2)
