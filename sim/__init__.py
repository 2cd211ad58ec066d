"""The simulated work cell: MuJoCo scenes under ``sim/assets`` and the sim driver service."""

import os

# Offscreen rendering without a display (Mesa EGL); set before mujoco is first imported.
os.environ.setdefault("MUJOCO_GL", "egl")
