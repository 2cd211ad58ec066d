"""``python -m services.correction``: the correction service."""

from services.bus import service_main
from services.correction import service
from services.correction.config import CorrectionSettings

raise SystemExit(
    service_main("correction", CorrectionSettings, service.CorrectionService, service.__doc__)
)
