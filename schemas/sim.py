"""Messages of the simulated work cell: scene reset, failure knobs, trajectories, ground truth.

Frames: ``world`` (table top at z = 0, see ``sim/assets/workcell.xml``) and one ``base`` frame
per arm (``T_world_base``). Ground truth is for evaluation only: no service that a real cell
would run may read it to decide what to do.
"""

from __future__ import annotations

import math
from enum import StrEnum

from pydantic import Field

from schemas.base import Wire

__all__ = [
    "RATE_HZ",
    "Arm",
    "ArmInfo",
    "CameraInfo",
    "ContainmentState",
    "ExecutionResult",
    "FailureKnobs",
    "GroundTruth",
    "GroundTruthRequest",
    "JointTrajectory",
    "ObjectPlacement",
    "ObjectState",
    "Obstacle",
    "PlaceRequest",
    "SceneInfo",
    "SceneInfoRequest",
    "SceneReset",
    "SceneState",
    "SegmentationMeta",
    "SegmentationRequest",
    "SettleRequest",
    "SimFault",
    "SimFaultKind",
]


class Arm(StrEnum):
    left = "left"
    right = "right"


class Obstacle(Wire):
    """A fixed box added to the scene (e.g. a wall that blocks one arm's approach)."""

    name: str
    center_m: tuple[float, float, float]
    half_size_m: tuple[float, float, float]


class FailureKnobs(Wire):
    """Failure modes a scenario turns on; every knob is off by default."""

    # Head depth reads this much nearer than the truth (mm): objects look taller than they are,
    # so grasps come out too shallow, which low objects do not survive.
    head_depth_bias_mm: float = Field(default=0.0, ge=-50, le=50)
    # Category names the embedded segmenter does not know (descriptive aliases still work).
    segmentation_gaps: list[str] = Field(default_factory=list)
    # Fixed boxes added to the scene, e.g. blocking one arm's approach to an object.
    obstacles: list[Obstacle] = Field(default_factory=list)
    # Std-dev (m) of noise added to placements when the scene is reset to a layout.
    reset_noise_m: float = Field(default=0.0, ge=0, le=0.1)
    # Cameras whose topic stops publishing (a hung driver).
    silent_cameras: list[str] = Field(default_factory=list)


class ObjectPlacement(Wire):
    name: str
    x_m: float
    y_m: float
    yaw_rad: float = 0.0


class SceneReset(Wire):
    """Reset the scene: the scene file, then objects placed from a seed or explicitly."""

    scene: str = "basket"  # sim/assets/scene_<scene>.xml
    objects: list[str] = Field(default_factory=lambda: ["banana", "pepper", "avocado"])
    seed: int = 0
    placements: list[ObjectPlacement] | None = None  # explicit, instead of seeded
    knobs: FailureKnobs = Field(default_factory=FailureKnobs)
    # the ChArUco board clamped in this arm's gripper (the hand-eye calibration, in sim)
    calibration_board: Arm | None = None


class PlaceRequest(Wire):
    """Teleport objects to a layout: a person putting things back by hand."""

    placements: list[ObjectPlacement] = Field(min_length=1)
    seed: int = 0  # seeds the scenario's reset noise, if any


class ObjectState(Wire):
    name: str
    position_m: tuple[float, float, float]
    quat_wxyz: tuple[float, float, float, float]
    on_table: bool
    container: str | None = None  # the container holding most of it, if any
    fraction_inside: float = 0.0  # of that container's inner volume test, 0..1
    # its shape as a person looking at it sees it (sim ground truth): the footprint's length
    # and width along and across its long axis, that axis's heading, and its lowest and
    # highest point (world z)
    footprint_m: tuple[float, float] = (0.0, 0.0)
    long_axis_rad: float = 0.0
    z_range_m: tuple[float, float] = (0.0, 0.0)

    @property
    def yaw_rad(self) -> float:
        """Heading about the vertical (exact for an object resting upright)."""
        w, _, _, z = self.quat_wxyz
        return 2 * math.atan2(z, w)


class ContainmentState(Wire):
    container: str
    fully_inside: list[str]
    partly_inside: list[str]


class SceneState(Wire):
    scene: str
    seed: int
    sim_time_s: float
    objects: list[ObjectState]


class GroundTruthRequest(Wire):
    pass


class GroundTruth(Wire):
    sim_time_s: float
    objects: list[ObjectState]
    containers: list[ContainmentState]


class ArmInfo(Wire):
    arm: Arm
    joint_names: list[str]
    T_world_base: list[list[float]]
    home_rad: list[float]


class CameraInfo(Wire):
    name: str
    width_px: int
    height_px: int
    fovy_deg: float
    has_depth: bool


class SceneInfoRequest(Wire):
    pass


class SceneInfo(Wire):
    scene: str
    arms: list[ArmInfo]
    cameras: list[CameraInfo]
    containers: list[str]
    container_centers_m: dict[str, tuple[float, float]] = Field(default_factory=dict)  # world xy
    objects: list[str]  # the objects placed on the table in this episode
    segmentation_labels: dict[int, str]  # segmentation id -> object name
    vocabulary: dict[str, list[str]]  # object name -> phrases the embedded segmenter knows
    knobs: FailureKnobs


RATE_HZ = 30.0  # the cell's one trajectory and joint-state rate (z2s.robot.model re-exports it)


class JointTrajectory(Wire):
    """Joint targets for one arm, one point per ``dt_s`` (``RATE_HZ`` by default).

    ``positions_rad[i]`` holds the six arm joints; ``gripper_m[i]`` the opening of each finger
    (0 closed .. 0.035 open). ``settle_s`` keeps the last target that long after the last point.
    """

    arm: Arm
    positions_rad: list[list[float]] = Field(min_length=1)
    gripper_m: list[float] = Field(min_length=1)
    dt_s: float = Field(default=1 / RATE_HZ, gt=0, le=1)
    settle_s: float = Field(default=0.0, ge=0, le=5)
    phase: str = ""
    real_time: bool = False


class SimFaultKind(StrEnum):
    solver = "solver"  # the physics solver diverged (MuJoCo's bad-acceleration warnings)
    thrown = "thrown"  # an object moved faster than the arms or a fall could make it
    penetration = "penetration"  # an object deep inside another body
    out_of_bounds = "out_of_bounds"  # an object left the room


class SimFault(Wire):
    """A physics fault the sim detected while stepping: an infrastructure problem, not a
    manipulation outcome. The sim restores the scene as it was before the trajectory."""

    kind: SimFaultKind
    detail: str
    object: str | None = None
    sim_time_s: float = 0.0


class ExecutionResult(Wire):
    """The arm's state after a trajectory; ``fault`` set when the sim detected a physics fault
    during it (the trajectory was cut short and the scene restored to its start)."""

    arm: Arm
    final_rad: list[float]
    final_gripper_m: float
    max_tracking_error_rad: float
    sim_time_s: float
    steps: int
    fault: SimFault | None = None
    halted: bool = False  # cut short by a halt (the arm holds where it stopped)


class HaltRequest(Wire):
    """Stop the arm's trajectory now (``None``: both arms); it holds where it stopped."""

    arm: Arm | None = None


class HaltReply(Wire):
    halted: list[Arm]  # the arms that were moving and now stand still


class SegmentationRequest(Wire):
    """The renderer's object-id image of a camera for the scene as it is now (sim only: the
    embedded segmentation backend stands on it)."""

    camera: str = "head"


class SegmentationMeta(Wire):
    """Meta of a segmentation frame; array ``segmentation`` int32 (H, W), 0 = background."""

    camera: str
    sim_time_s: float
    labels: dict[int, str]
    vocabulary: dict[str, list[str]]


class SettleRequest(Wire):
    """Let the scene settle: the arms hold still while physics runs this long (sim time)."""

    seconds: float = Field(default=0.5, gt=0, le=10)
