"""``python -m services.gateway``: the REST gateway and operator page."""

from services.bus import service_main
from services.gateway import service
from services.gateway.config import GatewaySettings

raise SystemExit(service_main("gateway", GatewaySettings, service.GatewayService, service.__doc__))
