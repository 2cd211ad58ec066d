"""``python -m services.orchestrator``: the orchestrator service."""

from services.bus import service_main
from services.orchestrator import service
from services.orchestrator.config import OrchestratorSettings

raise SystemExit(
    service_main("orchestrator", OrchestratorSettings, service.OrchestratorService, service.__doc__)
)
