"""``python -m services.motion``: the motion service (IK, phase chain, task interface)."""

from services.bus import load_settings, run_service
from services.motion.config import MotionSettings
from services.motion.service import MotionService

settings = load_settings(MotionSettings)
raise SystemExit(run_service("motion", lambda bus: MotionService(bus, settings)))
