"""Runs: the plan, the state machine's states, operator interactions, episodes and summaries.

A run collects ``target_episodes`` (K) trajectories with the report's Algorithm 1: collection
and reset phases, each retried up to ``retry_limit`` (N) times on a verdict other than YES,
then ALERT -> operator feedback -> the phase resumes. REST models follow ``RunCreate`` /
``RunPublic``.
"""

from __future__ import annotations

from enum import StrEnum
from typing import Literal

from pydantic import Field

from schemas.base import Message, Wire
from schemas.criteria import CollectionCriterion, ResetCriterion, ResetMode
from schemas.manipulation import PickPlaceTask, ScheduleMode
from schemas.memory import ChangeRecord
from schemas.retry import RETRY_LIMIT_DEFAULT, RetryCount
from schemas.sim import SceneReset
from schemas.verification import Verdict, VerdictValue

__all__ = [
    "AlertInfo",
    "Collector",
    "EpisodeList",
    "EpisodeResult",
    "EventData",
    "ExecutionLabel",
    "Feedback",
    "HumanTimeModel",
    "OutcomeLabel",
    "PhaseKind",
    "Plan",
    "PlanConfirm",
    "Rating",
    "Relabel",
    "RuleList",
    "RuleStats",
    "RunAbort",
    "RunControl",
    "RunCreate",
    "RunEvent",
    "RunList",
    "RunPhase",
    "RunPublic",
    "RunQuery",
    "RunReport",
    "RunSummary",
    "episode_id",
]


class RunPhase(StrEnum):
    planning = "PLANNING"
    await_confirm = "AWAIT_CONFIRM"
    collect = "COLLECT"
    verify = "VERIFY"
    record = "RECORD"
    reset = "RESET"
    verify_reset = "VERIFY_RESET"
    alert = "ALERT"
    await_feedback = "AWAIT_FEEDBACK"
    done = "DONE"
    aborted = "ABORTED"


class PhaseKind(StrEnum):
    collect = "collect"
    reset = "reset"


class Collector(StrEnum):
    """The collectors of the verified loop itself; any other name is a collector registered
    with the orchestrator (``Z2S_ORCHESTRATOR_COLLECTORS``), outside that loop."""

    zero2skill = "zero2skill"  # the cell's own routine, verified, retried, corrected
    policy = "policy"  # the policy service runs the collection phase inside that loop


class HumanTimeModel(Wire):
    """What each operator interaction costs, in seconds; the same model charges baselines."""

    plan_confirmation_s: float = Field(default=60.0, ge=0)
    utterance_s: float = Field(default=30.0, ge=0)
    physical_intervention_s: float = Field(default=90.0, ge=0)
    monitoring_fraction: float = Field(default=0.0, ge=0, le=1)  # of the robot's busy time
    # teleoperation: operator seconds per episode on top of the demonstration (scene set-up)
    teleop_overhead_s: float = Field(default=20.0, ge=0)


class Plan(Wire):
    """The four parts the report's planner writes, plus what it saw. Operator-editable YAML."""

    instruction: str
    scene: str
    objects: list[str]
    containers: list[str]
    collection: list[PickPlaceTask] = Field(min_length=1)
    collection_criterion: CollectionCriterion
    reset: list[PickPlaceTask] = Field(min_length=1)
    reset_criterion: ResetCriterion
    mode: ScheduleMode = ScheduleMode.diligent
    container_xy_m: dict[str, tuple[float, float]] = Field(default_factory=dict)  # world frame
    arm_bases: dict[str, list[list[float]]] = Field(default_factory=dict)  # arm -> T_world_base
    # where the reset criterion allows it, the reset puts each object back up to this far from
    # where it started, a fresh layout every episode (diverse training data; 0: where it was)
    reset_scatter_m: float = Field(default=0.0, ge=0.0, le=0.15)

    def contradiction(self) -> str | None:
        """Why the operator cannot confirm the plan as it stands (None: it can). A plan may be
        drafted with a contradiction (the operator edits it before confirming); a run starts
        only from one without."""
        if self.reset_scatter_m > 0 and self.reset_criterion.mode is ResetMode.exact_positions:
            return (
                f"the plan asks the reset to lay the objects out afresh (reset_scatter_m "
                f"{self.reset_scatter_m:g}) and its reset criterion wants every object back "
                "exactly where it started (exact_positions): those contradict, so the scatter "
                "would never apply. Set reset_criterion.mode to all_outside (or any_outside) "
                "to scatter, or reset_scatter_m to 0 to put things back exactly."
            )
        return None


class RunCreate(Wire):
    instruction: str = Field(default="learn to tidy the tabletop", min_length=3)
    target_episodes: int = Field(default=5, ge=1, le=10000)
    retry_limit: RetryCount = RETRY_LIMIT_DEFAULT
    # simulation only: reset the sim to this scenario before planning (None: use the scene as is)
    scenario: SceneReset | None = None
    auto_confirm: bool = False  # confirm the plan without waiting (charged as a confirmation)
    # Who collects: a :class:`Collector` of the verified loop (retries, ALERT, language,
    # memory), or the name of a collector registered with the orchestrator
    # (Z2S_ORCHESTRATOR_COLLECTORS).
    collector: str = Field(default=Collector.zero2skill.value, pattern=r"^[a-z][a-z0-9_]{0,39}$")
    human_time: HumanTimeModel = Field(default_factory=HumanTimeModel)


class PlanConfirm(Wire):
    run_id: str
    plan: Plan | None = None  # an edited plan replaces the proposed one
    duration_s: float | None = Field(default=None, ge=0)  # operator time, if measured


class Feedback(Wire):
    """The operator's answer to an ALERT: a sentence, optionally with structured edits. The one
    word "undo" (``schemas.memory.asks_undo``) is taken in any state of the run: it reverts the
    latest Corrective Memory change and answers no ALERT."""

    run_id: str
    utterance: str = Field(min_length=1, max_length=2000)
    collection_criterion: CollectionCriterion | None = None
    reset_criterion: ResetCriterion | None = None
    physical_reset: bool = False  # the operator put the scene back by hand
    duration_s: float | None = Field(default=None, ge=0)


class RunControl(Wire):
    """Pause or resume a run: a paused run finishes the attempt in flight, then waits."""

    run_id: str


class RunQuery(Wire):
    run_id: str | None = None  # None: the current (or latest) run


class RunAbort(Wire):
    run_id: str
    reason: str = "aborted by the operator"


class AlertInfo(Wire):
    phase: PhaseKind
    episode_index: int
    attempts: int
    reasons: list[str]
    raised_ns: int
    # the cell itself needs a person (a full disk), not the routine: the run resumes by itself
    # once it is fixed, and no sentence is asked for
    infrastructure: bool = False


class RunSummary(Wire):
    attempted_episodes: int = 0
    successful_episodes: int = 0
    failed_episodes: int = 0
    unknown_episodes: int = 0
    wall_time_s: float = 0.0
    robot_time_s: float = 0.0  # simulated (or real) seconds the arms were commanded
    human_time_s: float = 0.0
    teleoperation_time_s: float = 0.0
    alerts: int = 0
    language_interventions: int = 0
    physical_interventions: int = 0
    collection_success_rate: float = 0.0
    tphm: float = 0.0  # successful trajectories per human minute


class RunPublic(Wire):
    run_id: str
    state: RunPhase
    instruction: str
    target_episodes: int
    retry_limit: int
    episodes_done: int
    phase: PhaseKind | None = None
    attempt: int = 0
    plan: Plan | None = None
    alert: AlertInfo | None = None
    summary: RunSummary = Field(default_factory=RunSummary)
    folder: str
    paused: bool = False
    message: str = ""
    # the parser was unsure: its reading, asked back; answer "yes" or "no" (nothing changed yet)
    read_back: str | None = None
    # the Corrective Memory change this reply made ("Stored: ..."), or, when the reply was
    # "undo" (``undo``), the change it reverted (None: nothing could be); ``message`` says it
    memory_change: ChangeRecord | None = None
    undo: bool = False


class RunList(Wire):
    runs: list[RunPublic]


def episode_id(run_id: str, k: int, attempt: int) -> str:
    """The id of collection attempt ``attempt`` for target trajectory ``k`` of a run."""
    return f"{run_id}-e{k:03d}-a{attempt}"


class ExecutionLabel(StrEnum):
    completed = "completed"
    failed = "failed"


class OutcomeLabel(StrEnum):
    success = "success"
    failure = "failure"
    unknown = "unknown"


class Rating(StrEnum):
    """Recording quality, independent of task success."""

    good = "good"
    marginal = "marginal"
    bad = "bad"


class Relabel(Wire):
    """An offline re-judgement: which criterion produced which outcome, when."""

    criterion: CollectionCriterion
    prompt: str
    verdict: Verdict
    outcome_label: OutcomeLabel
    at_ns: int


class EpisodeResult(Wire):
    """``result.json`` of one collection attempt (an episode).

    ``outcome_label`` is the label under the latest criterion: the live verdict's, or the last
    entry of ``relabels`` when the episode was re-judged offline.
    """

    episode_id: str
    run_id: str
    episode_index: int  # k: which of the K target trajectories this attempt was for
    attempt: int
    execution_label: ExecutionLabel
    failed_phase: str | None = None
    execution_detail: str = ""
    outcome_label: OutcomeLabel
    verdict: Verdict
    criterion: CollectionCriterion
    rules_applied: list[str] = Field(default_factory=list)
    counted: bool = False  # a passing attempt: one of the K trajectories
    started_ns: int
    ended_ns: int
    rating: Rating | None = None
    rating_reasons: list[str] = Field(default_factory=list)
    recording_complete: bool = True  # False: rebuilt from a recorder crash's prefix
    relabels: list[Relabel] = Field(default_factory=list)


class RunReport(Wire):
    """A run's self-contained HTML report (``recording/rpc/report``, asked with RunQuery)."""

    run_id: str
    html: str


class EpisodeList(Wire):
    run_id: str
    episodes: list[EpisodeResult]


class RuleStats(Wire):
    """What one Corrective Memory rule did in a run (z2s.rule_metrics)."""

    rule_id: str
    fired: int = 0  # attempts whose round applied it
    phases: list[str] = Field(default_factory=list)
    before: tuple[int, int] = (0, 0)  # (passed, judged) attempts of its phase before it applied
    with_rule: tuple[int, int] = (0, 0)  # (passed, judged) attempts that applied it
    answered: list[str] = Field(default_factory=list)  # the reasons of the ALERT it answered
    recurred: int = 0  # later ALERTs of that phase with the same reasons
    avoided: int = 0  # later episodes / resets that applied it and raised no ALERT


class RuleList(Wire):
    run_id: str
    rules: list[RuleStats]


class EventData(Wire):
    """What an event carries besides its kind and text; each kind sets the fields it has:
    ``attempt``/``verdict``/``feedback``: phase, k, attempt (and verdict); ``episode``: outcome,
    counted, result; ``alert``: alert and the head image (JPEG, base64; the gateway keeps it and
    serves ``alert.jpg`` instead of pushing it down event streams); ``summary``: summary."""

    phase: PhaseKind | None = None
    k: int | None = None
    attempt: int | None = None
    verdict: VerdictValue | None = None
    outcome: OutcomeLabel | None = None
    counted: bool | None = None
    result: EpisodeResult | None = None
    alert: AlertInfo | None = None
    image_jpeg_b64: str | None = None
    summary: RunSummary | None = None


class RunEvent(Message):
    """Published on ``orchestrator/events`` for every state change, verdict and alert."""

    run_id: str
    kind: Literal["state", "plan", "attempt", "verdict", "episode", "alert", "feedback", "summary"]
    state: RunPhase
    text: str = ""
    data: EventData = Field(default_factory=EventData)
