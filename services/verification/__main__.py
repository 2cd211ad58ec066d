"""``python -m services.verification``: the verification service."""

from services.bus import load_settings, run_service
from services.verification.config import VerifySettings
from services.verification.service import VerificationService

settings = load_settings(VerifySettings)
raise SystemExit(run_service("verification", lambda bus: VerificationService(bus, settings)))
