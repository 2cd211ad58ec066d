"""``python -m services.correction``: the correction service."""

from services.bus import load_settings, run_service
from services.correction.config import CorrectionSettings
from services.correction.service import CorrectionService

settings = load_settings(CorrectionSettings)
raise SystemExit(run_service("correction", lambda bus: CorrectionService(bus, settings)))
