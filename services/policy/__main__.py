"""``python -m services.policy``: the learned policy as a collection routine."""

from services.bus import load_settings, run_service
from services.policy.config import PolicySettings
from services.policy.service import PolicyService

settings = load_settings(PolicySettings)
raise SystemExit(run_service("policy", lambda bus: PolicyService(bus, settings)))
