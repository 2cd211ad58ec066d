"""``python -m services.verification``: the verification service."""

from services.bus import service_main
from services.verification import service
from services.verification.config import VerifySettings

raise SystemExit(
    service_main("verification", VerifySettings, service.VerificationService, service.__doc__)
)
