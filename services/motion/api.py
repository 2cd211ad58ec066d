"""What other packages may import from the motion service: the task runner that executes a
phase's pick-and-place tasks on an arm, and the executor interface it drives."""

from services.motion.config import MotionSettings
from services.motion.service import MotionService
from services.motion.tasks import Executor, TaskRunner

__all__ = ["Executor", "MotionService", "MotionSettings", "TaskRunner"]
