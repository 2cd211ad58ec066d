"""Perception, grasp planning and pick-and-place messages (the report's grasp tool).

A pick-and-place task is the report's quintuple ``(text_prompt, arm, x_place_m, y_place_m,
depth_offset_m)``; the place coordinates are in that arm's base frame. Poses are 4x4 row-major
homogeneous matrices named ``T_<to>_<from>``.
"""

from __future__ import annotations

from enum import StrEnum
from typing import Literal

from pydantic import Field

from schemas.base import Wire
from schemas.sensors import CameraIntrinsics, CameraName
from schemas.sim import Arm

__all__ = [
    "Detection",
    "GraspFailure",
    "GraspPlan",
    "GraspRequest",
    "PerceiveRequest",
    "PerceptionMeta",
    "PickPlaceTask",
    "ScheduleMode",
    "TaskBatch",
    "TaskBatchResult",
    "TaskResult",
    "TaskStatus",
]


class PerceiveRequest(Wire):
    text_prompt: str = Field(min_length=1)
    fresh: bool = True  # capture a new frame; False reuses the camera's last capture (lazy mode)
    timeout_s: float = Field(default=5.0, gt=0, le=60)
    # the RGB-D camera to look with: the head, or a wrist held over the object (a closer look)
    camera: CameraName = "head"


class Detection(Wire):
    label: str  # what the segmenter matched the prompt to
    score: float
    bbox_px: tuple[int, int, int, int]  # x0, y0, x1, y1
    mask_pixels: int


class PerceptionMeta(Wire):
    """Meta of a perception reply frame.

    Arrays: ``points_m`` float32 (N, 3) the full scene cloud in the world frame (table
    included); ``colors`` uint8 (N, 3); ``pixel`` int32 (N,) the flat pixel index of each point;
    ``mask`` bool (H, W) the best detection (all False when there is none).
    """

    text_prompt: str
    detection: Detection | None
    intrinsics: CameraIntrinsics
    T_world_cam: list[list[float]]
    capture_stamp_ns: int
    capture_seq: int
    camera: CameraName = "head"


class GraspRequest(Wire):
    text_prompt: str = Field(min_length=1)
    arm: Arm
    depth_offset_m: float = 0.0
    fresh: bool = True
    # where the object will be put down (arm base frame): the plan reports the surface there
    place_xy_m: tuple[float, float] | None = None
    camera: CameraName = "head"  # which view to plan on


class GraspFailure(StrEnum):
    no_mask = "no_mask"  # the segmenter found nothing for the prompt
    no_candidates = "no_candidates"  # no antipodal grasp on the object's points
    all_in_collision = "all_in_collision"  # every candidate hit the scene
    unreachable = "unreachable"  # candidates exist but the arm cannot reach any


class GraspPlan(Wire):
    """The selected grasp, or why there is none (``failure`` set, poses empty)."""

    text_prompt: str
    arm: Arm
    failure: GraspFailure | None = None
    reason: str = ""
    T_base_tcp: list[list[float]] | None = None
    T_base_flange: list[list[float]] | None = None
    width_m: float = 0.0
    # per-finger opening to approach with: the object's extent plus a margin (the full
    # stroke when the grasp source does not say)
    opening_m: float | None = None
    grasp_depth_m: float = 0.0  # predicted push-in beyond the first contact, along approach
    depth_offset_m: float = 0.0
    score: float = 0.0
    candidates: int = 0
    after_collision: int = 0
    after_mask: int = 0
    detection: Detection | None = None
    capture_seq: int = -1  # which head frame the plan was made on
    # joint solution of the pre-grasp the planner checked (seeds the phase chain's IK)
    q_pre_grasp_rad: list[float] | None = None
    # heights (arm base frame z, m) of the surface the object rests on and of the surface at
    # the requested place point, read from the scene cloud; None when not measurable
    support_z_m: float | None = None
    place_support_z_m: float | None = None
    # with no grasp because a wall or a neighbour crowds the object: a point on its top (arm
    # base frame, m) and a horizontal shift (m) that slides it clear, for the motion to try once
    slide_from_m: tuple[float, float, float] | None = None
    slide_by_m: tuple[float, float] | None = None
    # the centre of what the camera saw of the object (arm base frame, m): where a closer look
    # with the wrist camera aims when the view was too partial to plan on
    seen_at_m: tuple[float, float, float] | None = None
    camera: CameraName = "head"  # the view the plan was made on


class PickPlaceTask(Wire):
    text_prompt: str = Field(min_length=1)
    arm: Arm
    x_place_m: float
    y_place_m: float
    depth_offset_m: float = 0.0
    object: str | None = None  # the object category the prompt is meant to find
    grip: Literal["normal", "firm", "gentle"] = "normal"
    nudge_xy_m: tuple[float, float] = (0.0, 0.0)  # shift of the grasp, arm base frame (one-shot)
    # fraction of the normal speed in the phases near objects and walls (z2s.robot.phases)
    speed_scale: float = Field(default=1.0, ge=0.1, le=1.0)


class ScheduleMode(StrEnum):
    diligent = "diligent"  # re-capture before every task
    lazy = "lazy"  # capture once, reuse for every task


class TaskBatch(Wire):
    tasks: list[PickPlaceTask] = Field(min_length=1)
    mode: ScheduleMode = ScheduleMode.diligent
    real_time: bool = False


class TaskStatus(StrEnum):
    completed = "completed"
    failed = "failed"
    rejected = "rejected"
    fault = "fault"  # the cell reported a physics/driver fault: infrastructure, not an outcome


class TaskResult(Wire):
    task: PickPlaceTask
    status: TaskStatus
    failed_phase: str | None = None
    reason: str = ""
    grasp: GraspPlan | None = None
    sim_time_s: float = 0.0


class TaskBatchResult(Wire):
    results: list[TaskResult]
    completed: int
    wall_time_s: float
