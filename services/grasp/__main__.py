"""``python -m services.grasp``: the grasp service."""

from services.bus import load_settings, run_service
from services.grasp.config import GraspSettings
from services.grasp.service import GraspService

settings = load_settings(GraspSettings)
raise SystemExit(run_service("grasp", lambda bus: GraspService(bus, settings)))
