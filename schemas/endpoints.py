"""Every RPC endpoint and topic of the cell, declared once, used by both sides.

A server binds a handler with ``bus.serve(endpoint, handler)``; a client calls
``bus.call(endpoint, request)`` and gets the declared reply type back. An endpoint carries its
default timeout, so no call site restates it; a caller whose wait is a setting (the
orchestrator's phase timeout) passes ``timeout_s``. Key expressions come from
:mod:`schemas.topics`: ``z2s/<cell>/<service>/rpc/<method>`` and ``z2s/<cell>/<service>/<topic>``.

:class:`Endpoint` replies are JSON models; :class:`FrameEndpoint` replies are binary frames (a
typed metadata header plus numpy arrays) for sensor data. :class:`Topic` carries JSON messages,
:class:`FrameTopic` sensor frames. ``ENDPOINTS`` and ``TOPICS`` list them all; ``deploy/cell.yaml``
says which process serves and uses each, and a test holds the two to each other.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from pydantic import BaseModel

from schemas import topics
from schemas.health import StorageHealth
from schemas.manipulation import (
    GraspPlan,
    GraspRequest,
    PerceiveRequest,
    PerceptionMeta,
    TaskBatch,
    TaskBatchResult,
)
from schemas.memory import (
    Answer,
    AnswerRequest,
    Correction,
    MemoryChange,
    MemoryChanged,
    MemoryList,
    MemoryQuery,
    MemoryUndo,
    ParseRequest,
)
from schemas.policy import PolicyInfo, PolicyLoad
from schemas.run import (
    EpisodeList,
    Feedback,
    PlanConfirm,
    RuleList,
    RunAbort,
    RunControl,
    RunCreate,
    RunEvent,
    RunList,
    RunPublic,
    RunQuery,
    RunReport,
)
from schemas.sensors import CAMERAS, CameraFrameMeta, JointState
from schemas.sim import (
    ExecutionResult,
    GroundTruth,
    GroundTruthRequest,
    HaltReply,
    HaltRequest,
    JointTrajectory,
    PlaceRequest,
    SceneInfo,
    SceneInfoRequest,
    SceneReset,
    SceneState,
    SegmentationMeta,
    SegmentationRequest,
    SettleRequest,
)
from schemas.verification import Verdict, VerifyRequest

__all__ = [
    "CAMERAS",
    "CAMERA_WAIT_S",
    "ENDPOINTS",
    "TOPICS",
    "Endpoint",
    "FrameEndpoint",
    "FrameTopic",
    "Topic",
    "camera",
]

Req = TypeVar("Req", bound=BaseModel)
Rep = TypeVar("Rep", bound=BaseModel)
M = TypeVar("M", bound=BaseModel)

DEFAULT_TIMEOUT_S = 10.0
CAMERA_WAIT_S = 3.0  # how long a consumer waits for the next frame of a camera


@dataclass(frozen=True, slots=True)
class _Rpc:
    service: str
    method: str

    def key(self, cell: str) -> str:
        return topics.rpc(cell, self.service, self.method)

    @property
    def name(self) -> str:
        return f"{self.service}/{self.method}"


@dataclass(frozen=True, slots=True)
class _Channel:
    service: str
    path: str

    def key(self, cell: str) -> str:
        return topics.topic(cell, self.service, *self.path.split("/"))

    @property
    def name(self) -> str:
        return f"{self.service}/{self.path}"


@dataclass(frozen=True, slots=True)
class Endpoint(_Rpc, Generic[Req, Rep]):
    """``service``'s RPC ``method``: a ``request`` in, a ``reply`` out (JSON)."""

    request: type[Req]
    reply: type[Rep]
    timeout_s: float = DEFAULT_TIMEOUT_S


@dataclass(frozen=True, slots=True)
class FrameEndpoint(_Rpc, Generic[Req, M]):
    """An RPC whose reply is a binary frame with metadata ``meta`` (sensor data)."""

    request: type[Req]
    meta: type[M]
    timeout_s: float = DEFAULT_TIMEOUT_S


@dataclass(frozen=True, slots=True)
class Topic(_Channel, Generic[M]):
    """JSON messages of ``model`` published by ``service`` on ``<service>/<path>``."""

    model: type[M]


@dataclass(frozen=True, slots=True)
class FrameTopic(_Channel, Generic[M]):
    """Binary sensor frames with metadata ``meta`` published by ``service`` on ``<path>``."""

    meta: type[M]


# --- the cell driver (sim, or hardware serving the same contract) ---------------------------
JOINT_STATES = Topic("sim", "joint_states", JointState)


def camera(name: str) -> FrameTopic[CameraFrameMeta]:
    """The frames of camera ``name`` (RGB-D: colour with aligned depth)."""
    return FrameTopic("sim", f"camera/{topics.validate_chunk(name, 'camera')}", CameraFrameMeta)


SIM_RESET = Endpoint("sim", "reset", SceneReset, SceneState, timeout_s=60.0)
SIM_EXECUTE = Endpoint("sim", "execute", JointTrajectory, ExecutionResult, timeout_s=60.0)
SIM_PLACE = Endpoint("sim", "place", PlaceRequest, SceneState)
SIM_SCENE_INFO = Endpoint("sim", "scene_info", SceneInfoRequest, SceneInfo)
SIM_GROUND_TRUTH = Endpoint("sim", "ground_truth", GroundTruthRequest, GroundTruth)
SIM_SEGMENT = FrameEndpoint("sim", "segment", SegmentationRequest, SegmentationMeta)
SIM_HALT = Endpoint("sim", "halt", HaltRequest, HaltReply, timeout_s=2.0)
SIM_SETTLE = Endpoint("sim", "settle", SettleRequest, SceneState, timeout_s=30.0)

# --- the pipeline ---------------------------------------------------------------------------
PERCEIVE = FrameEndpoint("perception", "perceive", PerceiveRequest, PerceptionMeta, 30.0)
GRASP_PLAN = Endpoint("grasp", "plan", GraspRequest, GraspPlan, timeout_s=30.0)
MOTION_RUN_TASKS = Endpoint("motion", "run_tasks", TaskBatch, TaskBatchResult, timeout_s=600.0)
# a joint trajectory from any source (a learned policy), checked by the motion guards first
MOTION_EXECUTE = Endpoint("motion", "execute", JointTrajectory, ExecutionResult, timeout_s=60.0)
POLICY_RUN_TASKS = Endpoint("policy", "run_tasks", TaskBatch, TaskBatchResult, timeout_s=600.0)
POLICY_LOAD = Endpoint("policy", "load", PolicyLoad, PolicyInfo, timeout_s=60.0)
VERIFY = Endpoint("verification", "verify", VerifyRequest, Verdict, timeout_s=60.0)
PARSE = Endpoint("correction", "parse", ParseRequest, Correction, timeout_s=60.0)
# the operator's yes / no to a reading read back
ANSWER = Endpoint("correction", "answer", AnswerRequest, Answer)
MEMORY_LIST = Endpoint("memory", "list", MemoryQuery, MemoryList)
MEMORY_CHANGE = Endpoint("memory", "change", MemoryChange, MemoryChanged)
MEMORY_UNDO = Endpoint("memory", "undo", MemoryUndo, MemoryChanged)
REPORT = Endpoint("recording", "report", RunQuery, RunReport, timeout_s=120.0)
STORAGE_HEALTH = Topic("recording", "health", StorageHealth)  # the recorder's disk, ~1 Hz

# --- the run --------------------------------------------------------------------------------
RUN_START = Endpoint("orchestrator", "start", RunCreate, RunPublic, timeout_s=120.0)
RUN_CONFIRM = Endpoint("orchestrator", "confirm", PlanConfirm, RunPublic)
RUN_FEEDBACK = Endpoint("orchestrator", "feedback", Feedback, RunPublic, timeout_s=120.0)
RUN_STATUS = Endpoint("orchestrator", "status", RunQuery, RunPublic)
RUN_LIST = Endpoint("orchestrator", "list", RunQuery, RunList)
RUN_ABORT = Endpoint("orchestrator", "abort", RunAbort, RunPublic)
RUN_PAUSE = Endpoint("orchestrator", "pause", RunControl, RunPublic)
RUN_RESUME = Endpoint("orchestrator", "resume", RunControl, RunPublic)
RUN_EPISODES = Endpoint("orchestrator", "episodes", RunQuery, EpisodeList)
RUN_RULES = Endpoint("orchestrator", "rules", RunQuery, RuleList)
RUN_EVENTS = Topic("orchestrator", "events", RunEvent)

ENDPOINTS: tuple[Endpoint[Any, Any] | FrameEndpoint[Any, Any], ...] = (
    SIM_RESET,
    SIM_EXECUTE,
    SIM_PLACE,
    SIM_SCENE_INFO,
    SIM_GROUND_TRUTH,
    SIM_SEGMENT,
    SIM_SETTLE,
    SIM_HALT,
    PERCEIVE,
    GRASP_PLAN,
    MOTION_RUN_TASKS,
    MOTION_EXECUTE,
    POLICY_RUN_TASKS,
    POLICY_LOAD,
    VERIFY,
    PARSE,
    ANSWER,
    MEMORY_LIST,
    MEMORY_CHANGE,
    MEMORY_UNDO,
    REPORT,
    RUN_START,
    RUN_CONFIRM,
    RUN_FEEDBACK,
    RUN_STATUS,
    RUN_LIST,
    RUN_ABORT,
    RUN_PAUSE,
    RUN_RESUME,
    RUN_EPISODES,
    RUN_RULES,
)
TOPICS: tuple[Topic[Any] | FrameTopic[Any], ...] = (
    JOINT_STATES,
    *(camera(c) for c in CAMERAS),
    RUN_EVENTS,
    STORAGE_HEALTH,
)
