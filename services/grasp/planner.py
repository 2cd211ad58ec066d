"""From a perception frame to one grasp: sampling, the filter chain, reachability, flange pose.

Pure logic (no bus): the grasp service and the in-process benchmark both call
:func:`plan_grasp`.
"""

from __future__ import annotations

import numpy as np

from schemas.manipulation import GraspFailure, GraspPlan, PerceptionMeta
from schemas.sim import Arm
from services.bus.codec import Frame
from services.grasp.filters import approach_rerank, canonicalize_camera_up, mask_projection, nms
from services.grasp.gripper import gripper_geometry
from services.grasp.sampler import GraspCandidates, SamplerConfig, sample_grasps
from services.motion.ik import ArmIK
from sim.model import arm_model

__all__ = ["PRE_GRASP_BACKOFF_M", "plan_grasp", "tcp_to_flange"]

PRE_GRASP_BACKOFF_M = 0.08  # pre-grasp: this far back along the approach
MAX_IK_CHECKS = 20
# the shoulder (joint 2's origin) from the arm model; Piper reach is ~0.63 m shoulder to flange
SHOULDER_M = np.array(arm_model().body("link2").pos) + np.array(arm_model().body("link1").pos)
REACH_M = 0.62
MAX_APPROACH_JOINT_STEP_RAD = 0.6


_READY: dict[int, np.ndarray] = {}


def _ready_seed(ik: ArmIK, home_rad: np.ndarray) -> np.ndarray:
    """IK seed for grasps: the arm over the middle of its workspace, gripper down."""
    if id(ik) not in _READY:
        T = np.eye(4)
        T[:3, :3] = np.diag([-1.0, 1.0, -1.0])
        T[:3, 3] = (0.30, 0.0, 0.0)
        res = ik.solve(T, home_rad)
        _READY[id(ik)] = res.q if res.ok else np.asarray(home_rad)
    return _READY[id(ik)]


def _within_reach(T_base_tcp: np.ndarray) -> bool:
    """Flange within the arm's reach sphere around the shoulder (a necessary condition)."""
    flange = tcp_to_flange(T_base_tcp)[:3, 3]
    return float(np.linalg.norm(flange - SHOULDER_M)) <= REACH_M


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
    cands = (
        candidates
        if candidates is not None
        else sample_grasps(points, target, T_world_cam[:3, 3], cfg)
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
        return plan
    cands = mask_projection(cands, mask, meta.intrinsics, T_world_cam)
    plan.after_mask = len(cands)
    if len(cands) == 0:
        plan.failure = GraspFailure.no_candidates
        plan.reason = "no collision-free grasp centre projects into the object's mask"
        return plan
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
        T_base_tcp = T_base_world @ T_world_tcp
        pre = T_base_tcp.copy()
        pre[:3, 3] -= T_base_tcp[:3, 2] * PRE_GRASP_BACKOFF_M
        if not _within_reach(T_base_tcp) or not _within_reach(pre):
            continue  # cheaper than an IK failure
        checked += 1
        r_pre = ik.solve(pre, _ready_seed(ik, home_rad), restarts=2, max_iter=60)
        if not r_pre.ok:
            continue
        r = ik.solve(T_base_tcp, r_pre.q, restarts=0, max_iter=60)
        # the straight approach must not need a branch flip (it would sweep through the scene)
        if not r.ok or float(np.max(np.abs(r.q - r_pre.q))) > MAX_APPROACH_JOINT_STEP_RAD:
            continue
        plan.T_base_tcp = T_base_tcp.tolist()
        plan.T_base_flange = tcp_to_flange(T_base_tcp).tolist()
        plan.width_m = float(cands.widths[i])
        plan.grasp_depth_m = float(cands.depths[i])
        plan.score = float(cands.scores[i])
        return plan
    plan.failure = GraspFailure.unreachable
    plan.reason = f"the {arm.value} arm cannot reach any of {len(cands)} grasps ({checked} tried)"
    return plan
