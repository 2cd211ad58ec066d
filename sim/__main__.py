"""``python -m sim``: the sim driver service."""

from services.bus import service_main
from sim import service
from sim.config import SimSettings

raise SystemExit(service_main("sim", SimSettings, service.SimService, service.__doc__))
