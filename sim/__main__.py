"""``python -m sim``: the sim driver service."""

from services.bus import load_settings, run_service
from sim.config import SimSettings
from sim.service import SimService

settings = load_settings(SimSettings)
raise SystemExit(run_service("sim", lambda bus: SimService(bus, settings)))
