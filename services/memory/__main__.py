"""``python -m services.memory``: the Corrective Memory service."""

from services.bus import service_main
from services.memory import service
from services.memory.config import MemorySettings

raise SystemExit(service_main("memory", MemorySettings, service.MemoryService, service.__doc__))
