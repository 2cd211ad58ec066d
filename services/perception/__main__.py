"""``python -m services.perception``: the perception service."""

from services.bus import load_settings, run_service
from services.perception.config import PerceptionSettings
from services.perception.service import PerceptionService

settings = load_settings(PerceptionSettings)
raise SystemExit(run_service("perception", lambda bus: PerceptionService(bus, settings)))
