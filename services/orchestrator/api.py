"""What other packages may import from the orchestrator: the collector interface a
registered collector implements (experiments' baselines), the plug-in LLM planner, and the
service itself."""

from services.orchestrator.collectors import (
    CollectorContext,
    CollectorError,
    EpisodeCollector,
    load_collectors,
)
from services.orchestrator.config import OrchestratorSettings
from services.orchestrator.llm_planner import LLMPlanner, PlanningError
from services.orchestrator.outcome import CommandOutcome
from services.orchestrator.service import OrchestratorService

__all__ = [
    "CollectorContext",
    "CollectorError",
    "CommandOutcome",
    "EpisodeCollector",
    "LLMPlanner",
    "OrchestratorService",
    "OrchestratorSettings",
    "PlanningError",
    "load_collectors",
]
