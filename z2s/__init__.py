"""Shared libraries of the cell: knowledge that several services (and the sim) read.

No service imports another service; what they share lives here:

- :mod:`z2s.robot`: the arm description, kinematics (IK), gripper and rate constants, the
  report's phase chain, camera projection;
- :mod:`z2s.taxonomy`: the object categories (names, aliases, attributes, segmenter phrases);
- :mod:`z2s.imaging`: the image codec (JPEG bytes);
- :mod:`z2s.journal` / :mod:`z2s.summary`: the run journal format, its replay and summary;
- :mod:`z2s.dataset`: the LeRobot dataset layout, written by recording and read by the policy;
- :mod:`z2s.chat`: the chat-completions client of the remote model backends;
- :mod:`z2s.rules`: how a Corrective Memory trigger matches a situation;
- :mod:`z2s.cell_file`: the cell file (processes, endpoints, preflight);
- :mod:`z2s.embedded_planner`: the embedded task planner (instruction + observation -> plan);
- :mod:`z2s.plan_memory`: applying Corrective Memory and one-shot fixes to a round of a plan;
- :mod:`z2s.reset_layout`: where a reset puts each object back (the placement distribution).

Experiments and benchmarks use these (or a service's ``api`` module, or the bus), never a
service's internals.
"""
