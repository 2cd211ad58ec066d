"""``python -m services.perception``: the perception service."""

from services.bus import service_main
from services.perception import service
from services.perception.config import PerceptionSettings

raise SystemExit(
    service_main("perception", PerceptionSettings, service.PerceptionService, service.__doc__)
)
