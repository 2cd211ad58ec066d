"""``python -m services.policy``: the learned policy as a collection routine."""

from services.bus import service_main
from services.policy import service
from services.policy.config import PolicySettings

raise SystemExit(service_main("policy", PolicySettings, service.PolicyService, service.__doc__))
