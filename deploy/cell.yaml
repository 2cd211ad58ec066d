# The cell, declared once: its processes, the endpoints and topics each serves and uses, and
# what preflight requires before the arm may move. `make run` / `make up` start these processes
# (services.launch), the orchestrator's preflight defaults come from `preflight`, and the test
# cluster starts them by the same names. tests/unit/z2s/test_cell_file.py holds every list below to
# what the services' code really serves, calls, publishes and subscribes to.
#
# Endpoint and topic names are <service>/<method> and <service>/<topic> from schemas/endpoints.py
# (keys on the bus: z2s/<cell>/<service>/rpc/<method>, z2s/<cell>/<service>/<topic>).
processes:
  router:
    module: services.bus.router
  sim:  # the cell driver: the simulator, or the hardware driver when the bindings name hardware
    module: sim
    hardware_module: hardware
    serves: [sim/reset, sim/execute, sim/place, sim/scene_info, sim/ground_truth, sim/segment,
             sim/settle, sim/halt]
    publishes: [sim/joint_states, sim/camera/head, sim/camera/left_wrist, sim/camera/right_wrist]
  perception:
    module: services.perception
    serves: [perception/perceive]
    uses: [sim/segment]
    subscribes: [sim/camera/head, sim/camera/left_wrist, sim/camera/right_wrist]
  grasp:
    module: services.grasp
    serves: [grasp/plan]
    uses: [perception/perceive, sim/scene_info]
  motion:
    module: services.motion
    serves: [motion/run_tasks, motion/execute]
    uses: [grasp/plan, sim/execute, sim/scene_info]
    subscribes: [sim/joint_states]
  verification:
    module: services.verification
    serves: [verification/verify]
    uses: [sim/ground_truth]
    subscribes: [sim/camera/head, sim/camera/left_wrist, sim/camera/right_wrist]
  orchestrator:
    module: services.orchestrator
    serves: [orchestrator/start, orchestrator/confirm, orchestrator/feedback, orchestrator/status,
             orchestrator/list, orchestrator/abort, orchestrator/pause, orchestrator/resume,
             orchestrator/episodes, orchestrator/rules]
    uses: [sim/scene_info, sim/settle, sim/ground_truth, sim/reset, sim/place, perception/perceive,
           motion/run_tasks, policy/run_tasks, verification/verify, correction/parse, correction/answer,
           memory/list, memory/change, memory/undo]
    publishes: [orchestrator/events]
    subscribes: [sim/joint_states, sim/camera/head, sim/camera/left_wrist, sim/camera/right_wrist,
                 recording/health]
  recording:
    module: services.recording
    serves: [recording/report]
    publishes: [recording/health]
    uses: [sim/scene_info, sim/ground_truth]
    subscribes: [orchestrator/events, sim/joint_states, sim/camera/head, sim/camera/left_wrist,
                 sim/camera/right_wrist]
  correction:
    module: services.correction
    serves: [correction/parse, correction/answer]
  memory:
    module: services.memory
    serves: [memory/list, memory/change, memory/undo]
  gateway:
    module: services.gateway
    uses: [orchestrator/start, orchestrator/confirm, orchestrator/feedback, orchestrator/status,
           orchestrator/list, orchestrator/abort, orchestrator/pause, orchestrator/resume,
           orchestrator/episodes, orchestrator/rules, recording/report, memory/list,
           memory/change, memory/undo]
    subscribes: [orchestrator/events, sim/camera/head]
  policy:
    module: services.policy
    serves: [policy/run_tasks, policy/load]
    uses: [motion/execute, sim/scene_info]
    subscribes: [sim/camera/head]

# Before the arm moves: these services alive, and a frame heard on each camera (and joints).
preflight:
  services: [sim, perception, grasp, motion, verification]
  cameras: [head, left_wrist, right_wrist]
