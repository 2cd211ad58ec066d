# The simulated cell's hardware bindings (the default; Z2S_BINDINGS names another file).
# A real cell differs only in this file: see piper-realsense.yaml beside it.
arms:
  left: {driver: sim}
  right: {driver: sim}
cameras:
  head: {driver: sim, width_px: 640, height_px: 480, depth: true}
  left_wrist: {driver: sim, width_px: 320, height_px: 240, depth: true}
  right_wrist: {driver: sim, width_px: 320, height_px: 240, depth: true}
