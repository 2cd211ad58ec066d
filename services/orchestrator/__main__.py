"""``python -m services.orchestrator``: the orchestrator service."""

from services.bus import load_settings, run_service
from services.orchestrator.config import OrchestratorSettings
from services.orchestrator.service import OrchestratorService

settings = load_settings(OrchestratorSettings)
raise SystemExit(run_service("orchestrator", lambda bus: OrchestratorService(bus, settings)))
