"""``python -m services.motion``: the motion service (IK, phase chain, task interface)."""

from services.bus import service_main
from services.motion import service
from services.motion.config import MotionSettings

raise SystemExit(service_main("motion", MotionSettings, service.MotionService, service.__doc__))
