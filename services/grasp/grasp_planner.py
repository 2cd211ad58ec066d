"""From a perception frame to one grasp: sampling, the filter chain, reachability, flange pose.

Pure logic (no bus): the grasp service and the in-process benchmark both call
:func:`plan_grasp`.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy import ndimage

from schemas.manipulation import GraspFailure, GraspPlan, PerceptionMeta
from schemas.sensors import CameraIntrinsics
from schemas.sim import Arm
from services.bus.codec import Frame
from services.grasp.filters import approach_rerank, canonicalize_camera_up, mask_projection, nms
from services.grasp.gripper import gripper_geometry
from services.grasp.sampler import GraspCandidates, SamplerConfig, sample_grasps
from z2s.robot.camera import project
from z2s.robot.guards import link_collision
from z2s.robot.ik import ArmIK, IKMode
from z2s.robot.model import JAW_FLIP, arm_model
from z2s.robot.phases import (
    MAX_APPROACH_STEP_RAD,
    PRE_GRASP_BACKOFF_M,
    ready_seed,
    straight_path,
)

__all__ = ["SLIDE_M", "plan_grasp", "slide_direction", "tcp_to_flange"]

MAX_IK_CHECKS = 20
# the shoulder (joint 2's origin) from the arm model; Piper reach is ~0.63 m shoulder to flange
SHOULDER_M = np.array(arm_model().body("link2").pos) + np.array(arm_model().body("link1").pos)
REACH_M = 0.62
SUPPORT_PROBE_M = 0.035  # least radius of the patch read for the surface height at the place point
PLACE_MARGIN_M = 0.01  # the object's reach around the place point, beyond its farthest point
PLACE_TOP_PERCENTILE = 99  # the highest of what lies within it, depth noise aside
HIDDEN_RING_PX = 12  # how far around the target's mask a raised surface counts as hiding it
HIDDEN_MARGIN_M = 0.04  # hidden space is kept this far around the target's seen extent
HIDDEN_STEP_M = 0.005
HIDDEN_STEPS = 16  # up to 8 cm behind the hiding surface
SHADOW_CELL_M = 0.005  # height-map cell of the space the target hides
SHADOW_REACH_M = 0.04  # a raised surface may run on this far into space nobody sees
CROWD_M = 0.03  # raised scene points this close outside the target's footprint crowd it
SLIDE_M = 0.05  # how far a crowded object is slid clear before a second plan
LEAN_PITCHES_DEG = (
    0.0,
    12.0,
    -12.0,
    20.0,
    -20.0,
    30.0,
    -30.0,
)  # where nothing is reachable held straight


def _within_reach(T_base_tcp: np.ndarray) -> bool:
    """Flange within the arm's reach sphere around the shoulder (a necessary condition)."""
    flange = tcp_to_flange(T_base_tcp)[:3, 3]
    return float(np.linalg.norm(flange - SHOULDER_M)) <= REACH_M


def _surface_z(points: np.ndarray, xy: np.ndarray, r0: float, r1: float, q: float) -> float | None:
    """Percentile ``q`` of the heights of scene points in the ring r0..r1 (m) around ``xy``."""
    d = np.linalg.norm(points[:, :2] - xy, axis=1)
    ring = points[(d >= r0) & (d <= r1), 2]
    return float(np.percentile(ring, q)) if len(ring) >= 10 else None


def _measure_support(
    plan: GraspPlan, points: np.ndarray, on_target: np.ndarray, base_z: float
) -> None:
    """The surface under the target (just outside its footprint, below its lowest point: the
    table or a container's floor), in the arm's base frame."""
    target, rest = points[on_target], points[~on_target]
    if len(target) < 10 or len(rest) < 10:
        return
    centre = target[:, :2].mean(axis=0)
    radius = float(np.max(np.linalg.norm(target[:, :2] - centre, axis=1)))
    low = rest[rest[:, 2] < float(target[:, 2].min()) + 0.004]
    under = _surface_z(low, centre, radius + 0.005, radius + 0.04, 50)
    if under is not None:
        plan.support_z_m = under - base_z


def _measure_place(
    plan: GraspPlan,
    points: np.ndarray,
    on_target: np.ndarray,
    T_world_base: np.ndarray,
    place_xy_m: tuple[float, float] | None,
) -> None:
    """The surface the chosen grasp puts the target down on, in the arm's base frame: the
    highest of what lies within the object's reach of the place point (as far as its farthest
    point from the grasp, plus a margin): a floor, objects already put down, or a container's
    wall where the object held there would span it. So the object is let go clear of all of
    it, however it is turned: a long one above a container's rim, not wedged between walls
    (a learned policy replaying the put-down a few centimetres off catches the wall)."""
    target, rest = points[on_target], points[~on_target]
    if place_xy_m is None or len(target) < 10 or len(rest) < 10 or plan.T_base_tcp is None:
        return
    grasp = T_world_base @ np.asarray(plan.T_base_tcp)[:, 3]
    reach = float(np.max(np.linalg.norm(target[:, :2] - grasp[:2], axis=1))) + PLACE_MARGIN_M
    p = T_world_base @ np.array([place_xy_m[0], place_xy_m[1], 0.0, 1.0])
    there = _surface_z(rest, p[:2], 0.0, max(SUPPORT_PROBE_M, reach), PLACE_TOP_PERCENTILE)
    if there is not None:
        plan.place_support_z_m = there - float(T_world_base[2, 3])


def _slide_clear(
    plan: GraspPlan,
    points: np.ndarray,
    on_target: np.ndarray,
    T_world_base: np.ndarray,
    hidden: np.ndarray,
) -> None:
    """Where no grasp fits because something raised (a container wall, a neighbour) crowds
    the target: a point on its top and a shift away from what crowds it (arm base frame).
    ``hidden``: the space the camera cannot see beside the target (behind a wall's top);
    it crowds the target as the sampler counts it, so the slide does not end next to it."""
    target, rest = points[on_target], points[~on_target]
    if len(target) < 10 or len(rest) < 10:
        return
    centre = target[:, :2].mean(axis=0)
    radius = float(np.max(np.linalg.norm(target[:, :2] - centre, axis=1)))
    bottom, top = float(target[:, 2].min()), float(target[:, 2].max())
    dist = np.linalg.norm(rest[:, :2] - centre, axis=1)
    raised = rest[(dist < radius + CROWD_M) & (rest[:, 2] > bottom + 0.01)]
    if len(raised) < 10:
        return
    # what crowds it: raised points within CROWD_M of the target's own points (a wall along
    # a long object, not the far walls of its container)
    gap = np.min(np.linalg.norm(raised[:, None, :2] - target[None, ::4, :2], axis=2), axis=1)
    crowd = raised[gap < CROWD_M]
    if len(crowd) < 5:
        return
    push = centre - crowd[:, :2]
    away = np.sum(push / np.linalg.norm(push, axis=1, keepdims=True), axis=0)
    if float(np.linalg.norm(away)) < 1e-6:
        return
    away /= np.linalg.norm(away)
    walls = np.concatenate([rest, hidden.astype(rest.dtype)])
    far = np.linalg.norm(walls[:, :2] - centre, axis=1) < radius + SLIDE_M + CROWD_M
    away = slide_direction(target, walls[far & (walls[:, 2] > bottom + 0.01)], away)
    # press where the top is highest near the centre, so the pads bear on the object
    near = target[np.linalg.norm(target[:, :2] - centre, axis=1) < 0.4 * radius + 0.005]
    z_top = float(np.percentile(near[:, 2], 90)) if len(near) >= 5 else top
    T_base_world = np.linalg.inv(T_world_base)
    p = T_base_world @ np.array([centre[0], centre[1], z_top, 1.0])
    v = T_base_world[:3, :3] @ np.array([away[0], away[1], 0.0]) * SLIDE_M
    plan.slide_from_m = (float(p[0]), float(p[1]), float(p[2]))
    plan.slide_by_m = (float(v[0]), float(v[1]))


SLIDE_DIRECTIONS = 16
# straight away from what crowds it is kept unless another direction ends this much roomier
SLIDE_ROOM_GAIN_M = 0.005


def slide_direction(target: np.ndarray, walls: np.ndarray, away: np.ndarray) -> np.ndarray:
    """The slide direction (unit, xy): ``away`` from what crowds it, unless a direction within
    90 deg of it leaves the target's footprint, moved by ``SLIDE_M``, clearly farther from every
    raised point ``walls`` (seen walls and neighbours, and the space they hide) or ``away``
    drags it into one on the way."""
    foot = target[::4, :2]
    if len(walls) == 0:
        return away
    walls = walls[:: max(1, len(walls) // 4000), :2]

    def gap(shift: np.ndarray) -> float:
        moved = foot[::2] + shift
        return float(np.min(np.linalg.norm(walls[:, None, :] - moved[None, :, :], axis=2)))

    start = gap(np.zeros(2))

    def room(d: np.ndarray) -> float:
        if min(gap(d * SLIDE_M * s) for s in (0.25, 0.5, 0.75)) < 0.5 * start:
            return -np.inf  # a wall in the way
        return gap(d * SLIDE_M)

    best, best_room = away, room(away)
    for a in np.linspace(0.0, 2 * np.pi, SLIDE_DIRECTIONS, endpoint=False):
        d = np.array([np.cos(a), np.sin(a)])
        if float(d @ away) > 0.0 and (r := room(d)) > best_room + SLIDE_ROOM_GAIN_M:
            best, best_room = d, r
    return best


def _hidden_behind(
    points: np.ndarray,
    on_target: np.ndarray,
    pixel: np.ndarray,
    mask: np.ndarray,
    T_world_cam: np.ndarray,
) -> np.ndarray:
    """Points in the space a raised surface next to the target hides from the camera (a
    container wall in front of an object on its floor, a neighbour): along each camera ray
    through the surface, beyond it, down to the target's lowest seen point. Part of the
    target may be there, so no jaw may go there."""
    ring = ndimage.binary_dilation(mask, iterations=HIDDEN_RING_PX) & ~mask
    target = points[on_target]
    if len(target) < 10:
        return np.zeros((0, 3), dtype=np.float32)
    bottom = float(target[:, 2].min())
    lo = target.min(axis=0) - HIDDEN_MARGIN_M
    hi = target.max(axis=0) + HIDDEN_MARGIN_M
    near = points[ring.reshape(-1)[pixel] & ~on_target][::2]
    near = near[near[:, 2] > bottom + 0.01]  # raised: a wall or a neighbour, not the floor
    if len(near) == 0:
        return np.zeros((0, 3), dtype=np.float32)
    cam = np.asarray(T_world_cam, dtype=float)[:3, 3]
    ray = near - cam
    ray /= np.linalg.norm(ray, axis=1, keepdims=True)
    steps = np.arange(1, HIDDEN_STEPS + 1) * HIDDEN_STEP_M
    behind = near[:, None, :] + steps[None, :, None] * ray[:, None, :]
    behind = behind.reshape(-1, 3)
    keep = (behind[:, 2] > bottom) & np.all((behind >= lo) & (behind <= hi), axis=1)
    return np.asarray(behind[keep], dtype=np.float32)


def _target_shadow(
    points: np.ndarray,
    on_target: np.ndarray,
    mask: np.ndarray,
    intr: CameraIntrinsics,
    T_world_cam: np.ndarray,
) -> np.ndarray:
    """Points where a raised surface may run on unseen behind the target. A tall object hides
    the scene behind it from the camera (its shadow: cells whose line of sight ends on the
    target); where the shadow borders a raised surface (a container wall the object stands
    against, a neighbour), that surface may continue through it, so the shadow is filled at
    the surface's height up to ``SHADOW_REACH_M`` from where it was seen, and no jaw goes
    down there. A shadow bounded by the floor alone stays free."""
    target = points[on_target]
    if len(target) < 10:
        return np.zeros((0, 3), dtype=np.float32)
    bottom = float(target[:, 2].min())
    lo = target[:, :2].min(axis=0) - HIDDEN_MARGIN_M
    hi = target[:, :2].max(axis=0) + HIDDEN_MARGIN_M
    shape = tuple(np.ceil((hi - lo) / SHADOW_CELL_M).astype(int) + 1)
    inside = np.all((points[:, :2] >= lo) & (points[:, :2] <= hi), axis=1)
    ij = np.floor((points[inside, :2] - lo) / SHADOW_CELL_M).astype(int)
    seen = np.zeros(shape, dtype=bool)
    seen[ij[:, 0], ij[:, 1]] = True
    other = ~on_target[inside]
    height = np.full(shape, -np.inf)
    np.maximum.at(height, (ij[other, 0], ij[other, 1]), points[inside][other, 2])
    height[height <= bottom + 0.01] = -np.inf  # only raised surfaces spread
    # the target's shadow: unseen cells whose floor the camera would see through the target
    cells = np.indices(shape).reshape(2, -1).T
    centres = lo + (cells + 0.5) * SHADOW_CELL_M
    uv = project(np.column_stack([centres, np.full(len(centres), bottom)]), intr, T_world_cam)
    h, w = mask.shape
    ok = np.isfinite(uv).all(axis=1)
    ui = np.clip(np.nan_to_num(uv[:, 0]).round().astype(int), 0, w - 1)
    vi = np.clip(np.nan_to_num(uv[:, 1]).round().astype(int), 0, h - 1)
    shadow = (ok & mask[vi, ui]).reshape(shape) & ~seen
    fill = height.copy()
    for _ in range(int(SHADOW_REACH_M / SHADOW_CELL_M)):  # grows through the shadow only
        grown = ndimage.grey_dilation(fill, size=(3, 3))
        fill = np.where(shadow, np.maximum(fill, grown), fill)
    gi, gj = np.nonzero(shadow & np.isfinite(fill))
    if len(gi) == 0:
        return np.zeros((0, 3), dtype=np.float32)
    xy = lo + (np.stack([gi, gj], axis=1) + 0.5) * SHADOW_CELL_M
    return np.column_stack([xy, fill[gi, gj]]).astype(np.float32)


def _pre_grasp(T_base_tcp: np.ndarray) -> np.ndarray:
    pre = T_base_tcp.copy()
    pre[:3, 3] -= T_base_tcp[:3, 2] * PRE_GRASP_BACKOFF_M
    return pre


def _approach(
    ik: ArmIK, T_base_tcp: np.ndarray, home_rad: np.ndarray
) -> tuple[np.ndarray, np.ndarray] | None:
    """The pre-grasp solution and the straight approach's waypoints the motion will run, or
    None: unreachable, a branch flip on the way down, or a link in the mount or the table."""
    pre = _pre_grasp(T_base_tcp)
    r_pre = ik.solve(pre, ready_seed(ik, home_rad), restarts=3, max_iter=60)
    if not r_pre.ok:
        return None
    path = straight_path(ik, pre, T_base_tcp, r_pre.q, IKMode.pose)
    if path is None or float(np.max(np.abs(path[-1] - r_pre.q))) > MAX_APPROACH_STEP_RAD:
        return None
    sweep = np.linspace(np.asarray(home_rad, dtype=float), r_pre.q, 8)
    if any(link_collision(q) for q in [*sweep, *path[::2], path[-1]]):
        return None
    return r_pre.q, path


def tcp_to_flange(T_base_tcp: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[2, 3] = -gripper_geometry().tcp_offset_m
    return T_base_tcp @ T


def plan_grasp(
    frame: Frame[PerceptionMeta],
    arm: Arm,
    T_world_base: np.ndarray,
    ik: ArmIK,
    home_rad: np.ndarray,
    depth_offset_m: float = 0.0,
    cfg: SamplerConfig | None = None,
    candidates: GraspCandidates | None = None,
    place_xy_m: tuple[float, float] | None = None,
) -> GraspPlan:
    """The best reachable grasp on the frame's target. ``candidates`` from a plug-in sampler
    (an AnyGrasp-style endpoint) replace the embedded sampling; the report's filter chain,
    reachability and the TCP->flange mapping apply to both."""
    meta = frame.meta
    plan = GraspPlan(
        text_prompt=meta.text_prompt,
        arm=arm,
        detection=meta.detection,
        depth_offset_m=depth_offset_m,
        capture_seq=meta.capture_seq,
        camera=meta.camera,
    )
    if meta.detection is None:
        plan.failure = GraspFailure.no_mask
        plan.reason = f"the segmenter found nothing for {meta.text_prompt!r}"
        return plan
    points = frame.arrays["points_m"]
    mask = frame.arrays["mask"]
    on_target = mask.reshape(-1)[frame.arrays["pixel"]]
    target = points[on_target]
    T_world_cam = np.asarray(meta.T_world_cam)
    if len(target):
        seen = np.linalg.inv(T_world_base) @ np.append(np.median(target, axis=0), 1.0)
        plan.seen_at_m = (float(seen[0]), float(seen[1]), float(seen[2]))
    _measure_support(plan, points, on_target, float(T_world_base[2, 3]))
    # the space a wall or a neighbour hides beside the target (it crowds the target for the
    # slide too), and where a surface may run on through the target's own shadow
    hidden = _hidden_behind(points, on_target, frame.arrays["pixel"], mask, T_world_cam)
    shadow = _target_shadow(points, on_target, mask, meta.intrinsics, T_world_cam)
    hidden_all = np.concatenate([hidden, shadow])
    cands = (
        candidates
        if candidates is not None
        else sample_grasps(points, target, T_world_cam[:3, 3], cfg, hidden_points=hidden_all)
    )
    plan.candidates = cands.sampled
    plan.after_collision = cands.collision_free
    if cands.sampled == 0:
        plan.failure = GraspFailure.no_candidates
        plan.reason = f"too few points on {meta.text_prompt!r} to sample grasps"
        return plan
    if len(cands) == 0:
        plan.failure = GraspFailure.all_in_collision
        plan.reason = f"all {cands.sampled} grasp frames collide with the scene"
        _slide_clear(plan, points, on_target, T_world_base, hidden)
        return plan
    cands = mask_projection(cands, mask, meta.intrinsics, T_world_cam)
    plan.after_mask = len(cands)
    if len(cands) == 0:
        plan.failure = GraspFailure.no_candidates
        plan.reason = "no collision-free grasp centre projects into the object's mask"
        return plan
    tried = _choose(plan, cands, T_world_base, ik, home_rad, depth_offset_m)
    if plan.failure is None:
        _measure_place(plan, points, on_target, T_world_base, place_xy_m)
        return plan
    if candidates is None:
        # none reachable held straight: the same grasps with the hand leaning out over it
        leaning = replace(cfg or SamplerConfig(), pitches_deg=LEAN_PITCHES_DEG)
        more = sample_grasps(points, target, T_world_cam[:3, 3], leaning, hidden_points=hidden_all)
        if len(more):
            more = mask_projection(more, mask, meta.intrinsics, T_world_cam)
        if len(more):
            tried += _choose(plan, more, T_world_base, ik, home_rad, depth_offset_m)
            if plan.failure is None:
                _measure_place(plan, points, on_target, T_world_base, place_xy_m)
                return plan
    plan.failure = GraspFailure.unreachable
    plan.reason = f"the {arm.value} arm cannot reach any of {len(cands)} grasps ({tried} tried)"
    _slide_clear(plan, points, on_target, T_world_base, hidden)
    return plan


def _choose(
    plan: GraspPlan,
    cands: GraspCandidates,
    T_world_base: np.ndarray,
    ik: ArmIK,
    home_rad: np.ndarray,
    depth_offset_m: float,
) -> int:
    """The best-ranked reachable candidate into ``plan`` (``failure`` cleared); how many were
    tried with IK."""
    cands = nms(cands)
    cands = canonicalize_camera_up(cands, T_world_base)
    cands = approach_rerank(cands, T_world_base)
    T_base_world = np.linalg.inv(T_world_base)
    checked = 0
    for i in range(len(cands)):
        if checked >= MAX_IK_CHECKS:
            break
        T_world_tcp = np.eye(4)
        T_world_tcp[:3, :3] = cands.rotations[i]
        T_world_tcp[:3, 3] = cands.positions[i] + cands.rotations[i][:, 2] * depth_offset_m
        T_canon = T_base_world @ T_world_tcp
        if not _within_reach(T_canon) or not _within_reach(_pre_grasp(T_canon)):
            continue  # cheaper than an IK failure
        checked += 1
        # the parallel jaws are symmetric: the grasp turned 180 deg about its approach is the
        # same grasp, and may be the one the wrist's joint limits allow
        for T_base_tcp in (T_canon, T_canon @ JAW_FLIP):
            q = _approach(ik, T_base_tcp, home_rad)
            if q is None:
                continue
            q_pre, _ = q
            plan.failure, plan.reason = None, ""
            plan.q_pre_grasp_rad = [float(v) for v in q_pre]
            plan.T_base_tcp = T_base_tcp.tolist()
            plan.T_base_flange = tcp_to_flange(T_base_tcp).tolist()
            plan.width_m = float(cands.widths[i])
            plan.opening_m = float(cands.openings[i]) if cands.openings is not None else None
            plan.grasp_depth_m = float(cands.depths[i])
            plan.score = float(cands.scores[i])
            return checked
    plan.failure = GraspFailure.unreachable
    return checked
