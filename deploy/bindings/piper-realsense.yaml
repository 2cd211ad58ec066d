# The report's reference cell: a dual-arm AgileX Piper (one CAN interface per arm) and Intel
# RealSense cameras (a head RGB-D, one RGB camera per arm). Serial numbers and extrinsics are
# this lab's; put in your own (the extrinsics: from the hand-eye calibration).
arms:
  left: {driver: piper, can_interface: can0, speed_scale: 0.3}
  right: {driver: piper, can_interface: can1, speed_scale: 0.3}
cameras:
  head:
    driver: realsense
    serial: "233522071374"
    width_px: 640
    height_px: 480
    fps: 30
    depth: true
    intrinsics: device
    extrinsics: [[0, -0.7071, 0.7071, -0.35], [-1, 0, 0, 0.0], [0, -0.7071, -0.7071, 0.95],
                 [0, 0, 0, 1]]
  left_wrist: {driver: realsense, serial: "218622270615", width_px: 424, height_px: 240,
               fps: 30, depth: false}
  right_wrist: {driver: realsense, serial: "218622273106", width_px: 424, height_px: 240,
                fps: 30, depth: false}
