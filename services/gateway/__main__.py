"""``python -m services.gateway``: the REST gateway and operator page."""

from services.bus import load_settings, run_service
from services.gateway.config import GatewaySettings
from services.gateway.service import GatewayService

settings = load_settings(GatewaySettings)
raise SystemExit(run_service("gateway", lambda bus: GatewayService(bus, settings)))
