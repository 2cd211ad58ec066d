"""``python -m services.memory``: the Corrective Memory service."""

from services.bus import load_settings, run_service
from services.memory.config import MemorySettings
from services.memory.service import MemoryService

settings = load_settings(MemorySettings)
raise SystemExit(run_service("memory", lambda bus: MemoryService(bus, settings)))
