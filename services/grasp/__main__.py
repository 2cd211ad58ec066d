"""``python -m services.grasp``: the grasp service."""

from services.bus import service_main
from services.grasp import service
from services.grasp.config import GraspSettings

raise SystemExit(service_main("grasp", GraspSettings, service.GraspService, service.__doc__))
