"""The report's pick-and-place phase chain (Appendix A, execution and motion phases).

home -> pre-grasp -> approach -> close -> lift 0.20 m -> transport to (x, y) -> lower 0.13 m
-> release -> retract 0.08 m -> home. IK is solved once per phase (each phase seeded with the
previous one's solution) and cached; lift, transport, lower and retract are position-first,
because a table-mounted arm cannot keep the gripper straight down over its whole reach.
Joint targets are sampled at 30 Hz on a minimum-jerk profile.
"""

from __future__ import annotations

import weakref
from collections import OrderedDict
from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from z2s.robot.guards import link_collision
from z2s.robot.ik import ArmIK, IKMode, IKResult
from z2s.robot.model import FINGERTIP_M, GRIPPER_MAX_M, RATE_HZ, T_TCP_WRIST_CAM

__all__ = [
    "CHAIN",
    "LIFT_M",
    "LOWER_M",
    "MAX_APPROACH_STEP_RAD",
    "PRE_GRASP_BACKOFF_M",
    "RETRACT_M",
    "IKCache",
    "Phase",
    "PhaseChainError",
    "PhaseName",
    "min_jerk",
    "path_trajectory",
    "plan_look",
    "plan_phase_chain",
    "plan_slide",
    "ready_seed",
    "straight_path",
]

PRE_GRASP_BACKOFF_M = 0.08  # pre-grasp: this far back along the approach
LIFT_M = 0.20
LOWER_M = 0.13
RETRACT_M = 0.08
MAX_JOINT_SPEED_RAD_S = 1.2
MIN_PHASE_S = 0.6
CARRY_POS_TOL_M = 0.004  # position tolerance of the position-first (carry) phases
MIN_LOWER_M = 0.02  # even onto a high pile, the last part of the way down is a lowering
STRAIGHT_STEP_M = 0.01  # waypoint spacing of the straight-line phases
STRAIGHT_TOL_M = 5e-4  # waypoint IK tolerance
MAX_APPROACH_STEP_RAD = 0.6  # pre-grasp to grasp is 8 cm: a larger joint change is a flip
STRAIGHT_DEVIATION_M = 0.002  # the TCP between two waypoints stays this close to the line
STRAIGHT_MAX_TURN_RAD = 0.08  # how far a straight pose phase may turn the hand off its target
# the phases whose TCP moves along a straight line (near objects and container walls); a
# joint-space interpolation between their end poses bows sideways by up to ~1 cm
STRAIGHT: frozenset[str] = frozenset({"approach", "lift", "lower", "retract"})


class PhaseName(StrEnum):
    """The phases of the chain, as the motion service, the policy and failure reports name them."""

    home = "home"
    pre_grasp = "pre_grasp"
    approach = "approach"
    close = "close"
    lift = "lift"
    transport = "transport"
    lower = "lower"  # type: ignore[assignment]  # the phase, not str.lower
    release = "release"
    retract = "retract"
    recover = "recover"  # lift clear after a failure, then home
    slide = "slide"  # press on a crowded object's top and drag it clear, then re-plan
    look = "look"  # the wrist camera over an object the head camera saw only in part


# home -> pre-grasp -> approach -> close -> lift -> transport -> lower -> release -> retract -> home
CHAIN: tuple[PhaseName, ...] = (
    PhaseName.pre_grasp,
    PhaseName.approach,
    PhaseName.close,
    PhaseName.lift,
    PhaseName.transport,
    PhaseName.lower,
    PhaseName.release,
    PhaseName.retract,
)


class PhaseChainError(Exception):
    def __init__(self, phase: str, message: str) -> None:
        super().__init__(f"{phase}: {message}")
        self.phase = phase


@dataclass(frozen=True, slots=True)
class Phase:
    name: str
    q: np.ndarray  # joint target at the end of the phase
    gripper_m: float  # finger opening commanded during the phase
    settle_s: float = 0.0
    duration_s: float | None = None  # None: from the joint distance
    # joint waypoints ending at q that keep the TCP on a straight line (None: joint space)
    path: np.ndarray | None = None


class IKCache:
    """Solutions keyed by (pose rounded to 0.1 mm / 1e-4, mode); the report's "solved once"."""

    def __init__(self, ik: ArmIK, size: int = 256) -> None:
        self.ik = ik
        self._cache: OrderedDict[tuple[object, ...], IKResult] = OrderedDict()
        self.size = size
        self.hits = 0

    def solve(self, T: np.ndarray, seed: np.ndarray, mode: IKMode) -> IKResult:
        key = (tuple(np.round(np.asarray(T)[:3].ravel(), 4)), mode)
        if key in self._cache:
            self.hits += 1
            self._cache.move_to_end(key)
            return self._cache[key]
        if mode is IKMode.position_first:  # the carry: a few mm off is harmless
            res = self.ik.solve(T, seed, mode=mode, pos_tol_m=CARRY_POS_TOL_M)
        else:
            res = self.ik.solve(T, seed, mode=mode)
        self._cache[key] = res
        if len(self._cache) > self.size:
            self._cache.popitem(last=False)
        return res


def min_jerk(
    q0: np.ndarray, q1: np.ndarray, duration_s: float, rate_hz: float = RATE_HZ
) -> np.ndarray:
    """(N, 6) joint targets at ``rate_hz`` from q0 (exclusive) to q1 (inclusive)."""
    n = max(1, int(np.ceil(duration_s * rate_hz)))
    s = np.arange(1, n + 1) / n
    blend = 10 * s**3 - 15 * s**4 + 6 * s**5
    return np.asarray(q0[None, :] + blend[:, None] * (q1 - q0)[None, :])


def phase_duration(q0: np.ndarray, q1: np.ndarray) -> float:
    # a min-jerk profile peaks at 1.875x its mean speed
    return max(MIN_PHASE_S, 1.875 * float(np.max(np.abs(q1 - q0))) / MAX_JOINT_SPEED_RAD_S)


_READY: weakref.WeakKeyDictionary[ArmIK, np.ndarray] = weakref.WeakKeyDictionary()


def ready_seed(ik: ArmIK, home_rad: np.ndarray) -> np.ndarray:
    """IK seed for poses near the table: the arm over the middle of its workspace, gripper
    down (solved once per solver)."""
    if ik not in _READY:  # keyed by the solver itself: an id() may be reused by a new one
        T = np.eye(4)
        T[:3, :3] = np.diag([-1.0, 1.0, -1.0])
        T[:3, 3] = (0.30, 0.0, 0.0)
        res = ik.solve(T, home_rad)
        _READY[ik] = res.q if res.ok else np.asarray(home_rad)
    return _READY[ik]


def path_trajectory(
    q0: np.ndarray, path: np.ndarray, rate_hz: float = RATE_HZ, speed: float = 1.0
) -> np.ndarray:
    """(N, 6) joint targets through the waypoints ``path`` from q0, on one min-jerk profile
    over the path's length (each joint's largest step per segment), at ``speed`` times the
    joint speed limit."""
    way = np.vstack([np.asarray(q0, dtype=float)[None, :], np.asarray(path, dtype=float)])
    seg = np.max(np.abs(np.diff(way, axis=0)), axis=1)
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    total = float(arc[-1])
    if total < 1e-9:
        return np.asarray(way[-1:])
    duration = max(MIN_PHASE_S, 1.875 * total / MAX_JOINT_SPEED_RAD_S) / speed
    n = max(1, int(np.ceil(duration * rate_hz)))
    s = np.arange(1, n + 1) / n
    at = (10 * s**3 - 15 * s**4 + 6 * s**5) * total
    return np.stack([np.interp(at, arc, way[:, j]) for j in range(way.shape[1])], axis=1)


def _rot_err(A: np.ndarray, B: np.ndarray) -> float:
    return float(np.arccos(np.clip((np.trace(A[:3, :3].T @ B[:3, :3]) - 1) / 2, -1.0, 1.0)))


def straight_path(
    ik: ArmIK, T_from: np.ndarray, T_to: np.ndarray, q_from: np.ndarray, mode: IKMode
) -> np.ndarray | None:
    """Joint waypoints (k, 6) moving the TCP from T_from to T_to in a straight line.

    Each waypoint is solved position-first, seeded by the previous one with no restarts (the
    same branch): a line through the wrist singularity (joint 5 at zero) then costs a few
    degrees of hand orientation instead of a swing of joints 4 and 6. The last waypoint is
    polished to T_to's full pose where that stays on the line. None where a waypoint is out of
    reach, the hand turns more than ``STRAIGHT_MAX_TURN_RAD`` off T_to, or the TCP between two
    waypoints leaves the line: the caller keeps the joint-space move."""
    dist = float(np.linalg.norm(T_to[:3, 3] - T_from[:3, 3]))
    n = int(np.ceil(dist / STRAIGHT_STEP_M))
    if n < 2:
        return None
    q = np.asarray(q_from, dtype=float)
    out = []
    for i in range(1, n + 1):
        T = np.array(T_to, dtype=float)
        T[:3, 3] = T_from[:3, 3] + (T_to[:3, 3] - T_from[:3, 3]) * (i / n)
        res = ik.solve(T, q, mode=IKMode.position_first, restarts=0, pos_tol_m=STRAIGHT_TOL_M)
        if i == n and mode is IKMode.pose:
            exact = ik.solve(T, res.q, mode=IKMode.pose, restarts=0)
            if exact.ok and float(np.max(np.abs(exact.q - res.q))) < 0.2:
                res = exact
        if not res.ok:
            return None
        line = T_from[:3, 3] + (T_to[:3, 3] - T_from[:3, 3]) * ((i - 0.5) / n)
        mid = ik.fk((q + res.q) / 2)
        if float(np.linalg.norm(mid[:3, 3] - line)) > STRAIGHT_DEVIATION_M:
            return None
        if mode is IKMode.pose and _rot_err(ik.fk(res.q), T_to) > STRAIGHT_MAX_TURN_RAD:
            return None
        q = res.q
        out.append(q)
    return np.asarray(out)


def _translated(
    T: np.ndarray, dz: float = 0.0, xy: tuple[float, float] | None = None
) -> np.ndarray:
    out = np.array(T, dtype=float)
    if xy is not None:
        out[0, 3], out[1, 3] = xy
    out[2, 3] += dz
    return out


def _top_down(T_grasp: np.ndarray) -> np.ndarray:
    """Orientation for transport/place: approach straight down, jaws at the grasp's yaw."""
    y = np.array(T_grasp[:3, 1], dtype=float)
    y[2] = 0.0
    if np.linalg.norm(y) < 1e-6:
        y = np.array([0.0, 1.0, 0.0])
    y /= np.linalg.norm(y)
    z = np.array([0.0, 0.0, -1.0])
    x = np.cross(y, z)
    T = np.eye(4)
    T[:3, :3] = np.stack([x, y, z], axis=1)
    T[:3, 3] = T_grasp[:3, 3]
    return T


def plan_phase_chain(
    cache: IKCache,
    T_base_tcp: np.ndarray,
    pre_grasp_backoff_m: float,
    place_xy_m: tuple[float, float],
    home_rad: np.ndarray,
    closed_m: float = 0.0,
    close_settle_s: float = 0.5,
    release_z_m: float | None = None,
    pre_grasp_seed: np.ndarray | None = None,
    open_m: float = GRIPPER_MAX_M,
) -> list[Phase]:
    """Joint targets of every phase; raises :class:`PhaseChainError` naming the phase whose
    pose the arm cannot reach. Nothing moves here.

    ``release_z_m`` (base frame) is the TCP height at which to let go: the object's grasp
    height above what it rested on, over the surface at the place point, so it is put down
    rather than dropped; None lowers the report's fixed ``LOWER_M``. ``pre_grasp_seed`` is the
    grasp planner's checked pre-grasp solution, tried first. ``open_m`` is the per-finger
    opening the jaws approach and release with (pre-shaped to the object)."""
    T_grasp = np.asarray(T_base_tcp, dtype=float)
    pre = T_grasp.copy()
    pre[:3, 3] -= T_grasp[:3, 2] * pre_grasp_backoff_m
    lifted = _translated(T_grasp, dz=LIFT_M)
    carry = _top_down(lifted)
    transport = _translated(carry, xy=place_xy_m)
    drop = LOWER_M
    if release_z_m is not None:
        drop = float(np.clip(transport[2, 3] - release_z_m, MIN_LOWER_M, LIFT_M + LOWER_M))
    lower = _translated(transport, dz=-drop)
    retract = _translated(lower, dz=RETRACT_M)
    opened, closed = float(np.clip(open_m, closed_m, GRIPPER_MAX_M)), closed_m
    steps: list[tuple[str, np.ndarray | None, IKMode, float, float]] = [
        (PhaseName.pre_grasp, pre, IKMode.pose, opened, 0.2),
        (PhaseName.approach, T_grasp, IKMode.pose, opened, 0.4),
        (PhaseName.close, None, IKMode.pose, closed, close_settle_s),
        (PhaseName.lift, lifted, IKMode.position_first, closed, 0.0),
        (PhaseName.transport, transport, IKMode.position_first, closed, 0.2),
        (PhaseName.lower, lower, IKMode.position_first, closed, 0.2),
        (PhaseName.release, None, IKMode.pose, opened, 0.4),
        (PhaseName.retract, retract, IKMode.position_first, opened, 0.0),
    ]
    assert tuple(s[0] for s in steps) == CHAIN
    phases = [Phase(PhaseName.home, np.asarray(home_rad, dtype=float), GRIPPER_MAX_M)]
    q = phases[0].q
    T_prev: np.ndarray | None = None
    for name, T, mode, grip, settle in steps:
        if T is None:
            phases.append(Phase(name, q, grip, settle, duration_s=0.3))
            continue
        path = None
        if name in STRAIGHT and T_prev is not None:
            path = straight_path(cache.ik, T_prev, T, q, mode)
        if path is not None:
            q_end = path[-1]
        else:
            if name is PhaseName.pre_grasp and pre_grasp_seed is not None:
                # the planner's checked solution (clear of the mount, no flip on the approach)
                seed = np.asarray(pre_grasp_seed, dtype=float)
                res = cache.ik.solve(T, seed, mode=mode, restarts=0)
                if not res.ok:
                    res = cache.solve(T, q, mode)
            else:
                res = cache.solve(T, q, mode)
            if not res.ok:
                raise PhaseChainError(name, f"pose unreachable ({res.describe()})")
            q_end = res.q
        if name is PhaseName.approach and float(np.max(np.abs(q_end - q))) > MAX_APPROACH_STEP_RAD:
            raise PhaseChainError(name, "the straight approach needs a branch flip of the wrist")
        q = q_end
        phases.append(Phase(name, q, grip, settle, path=path))
        T_prev = T
    phases.append(Phase(PhaseName.home, np.asarray(home_rad, dtype=float), GRIPPER_MAX_M))
    return phases


SLIDE_HOVER_M = 0.06  # the closed fingertips start and end this far above the object's top
SLIDE_PRESS_M = 0.012  # and press this far into it, so that friction drags it along


def plan_slide(
    cache: IKCache,
    top_m: tuple[float, float, float],
    by_m: tuple[float, float],
    home_rad: np.ndarray,
) -> list[Phase]:
    """Joint targets that slide an object clear of what crowds it (arm base frame): closed
    jaws straight down onto its top at ``top_m``, a straight drag by ``by_m``, up, home.
    Raises :class:`PhaseChainError` (phase ``slide``) where the arm cannot reach."""
    d = np.array([by_m[0], by_m[1], 0.0])
    if np.linalg.norm(d) < 1e-6:
        raise PhaseChainError(PhaseName.slide, "no direction to slide in")
    d /= np.linalg.norm(d)
    z = np.array([0.0, 0.0, -1.0])
    home = np.asarray(home_rad, dtype=float)
    why = "no reachable hand yaw"
    # the closed pads are about as wide as they are thick: any yaw the wrist reaches will do
    for yaw in np.radians([90.0, 0.0, 45.0, 135.0]):
        c, sn = np.cos(yaw), np.sin(yaw)
        y = np.array([c * d[0] - sn * d[1], sn * d[0] + c * d[1], 0.0])
        T = np.eye(4)
        T[:3, :3] = np.stack([np.cross(y, z), y, z], axis=1)
        T[:3, 3] = (top_m[0], top_m[1], top_m[2] + FINGERTIP_M - SLIDE_PRESS_M)
        hover = _translated(T, dz=SLIDE_HOVER_M + SLIDE_PRESS_M)
        drag = _translated(T, xy=(top_m[0] + by_m[0], top_m[1] + by_m[1]))
        up = _translated(drag, dz=SLIDE_HOVER_M + SLIDE_PRESS_M)
        res = cache.solve(hover, ready_seed(cache.ik, home), IKMode.pose)
        if not res.ok:
            why = f"pose above the object unreachable ({res.describe()})"
            continue
        phases = [Phase(PhaseName.slide, res.q, 0.0)]
        q, T_prev = res.q, hover
        for T_next in (T, drag, up):
            path = straight_path(cache.ik, T_prev, T_next, q, IKMode.pose)
            if path is None:
                why = "no straight line for the slide"
                break
            q, T_prev = path[-1], T_next
            phases.append(Phase(PhaseName.slide, q, 0.0, settle_s=0.1, path=path))
        else:
            phases.append(Phase(PhaseName.home, home, GRIPPER_MAX_M))
            return phases
    raise PhaseChainError(PhaseName.slide, why)


# the wrist camera's vantage points over an object, tried in order: height above it and how far
# back toward the arm's base (m); from 20-30 cm its view spans about 30 cm of table
LOOK_VANTAGES_M = ((0.26, 0.08), (0.26, 0.0), (0.32, 0.12), (0.22, 0.04), (0.32, 0.0))
LOOK_ROLLS_DEG = (0.0, 180.0, 90.0, -90.0, 45.0, -45.0, 135.0, -135.0)


def look_pose(at_m: np.ndarray, height_m: float, back_m: float, roll_rad: float) -> np.ndarray:
    """T_base_tcp that puts the wrist camera ``height_m`` above ``at_m`` (arm base frame) and
    ``back_m`` toward the base, its optical axis on ``at_m``, turned ``roll_rad`` about it."""
    at = np.asarray(at_m, dtype=float)
    u = np.array([at[0], at[1], 0.0])
    u = u / np.linalg.norm(u) if np.linalg.norm(u) > 1e-6 else np.array([1.0, 0.0, 0.0])
    cam = at - back_m * u + np.array([0.0, 0.0, height_m])
    z = (at - cam) / np.linalg.norm(at - cam)
    x0 = np.cross(z, [0.0, 0.0, 1.0])
    x0 = x0 / np.linalg.norm(x0) if np.linalg.norm(x0) > 1e-6 else np.cross(z, u)
    y0 = np.cross(z, x0)
    x = np.cos(roll_rad) * x0 + np.sin(roll_rad) * y0
    T = np.eye(4)
    T[:3, :3] = np.stack([x, np.cross(z, x), z], axis=1)
    T[:3, 3] = cam
    return np.asarray(T @ np.linalg.inv(T_TCP_WRIST_CAM))


def plan_look(
    cache: IKCache, at_m: tuple[float, float, float], home_rad: np.ndarray
) -> list[Phase]:
    """Joint targets that hold the wrist camera over ``at_m`` (arm base frame), jaws open so
    it looks between them: one free move from home (the motion settles before a capture).
    Raises :class:`PhaseChainError` (phase ``look``) where no vantage point is reachable
    clear of the arm's mount and the table."""
    home = np.asarray(home_rad, dtype=float)
    for height, back in LOOK_VANTAGES_M:
        for roll in np.radians(LOOK_ROLLS_DEG):
            T = look_pose(np.asarray(at_m), height, back, float(roll))
            res = cache.solve(T, ready_seed(cache.ik, home), IKMode.pose)
            if not res.ok:
                continue
            sweep = np.linspace(home, res.q, 8)
            if any(link_collision(q) for q in sweep):
                continue
            return [Phase(PhaseName.look, res.q, GRIPPER_MAX_M, settle_s=0.3)]
    raise PhaseChainError(PhaseName.look, "no reachable vantage point over the object")
