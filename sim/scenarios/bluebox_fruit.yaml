# The blue-box fruit layout: a shallow box where tall fruit never sits fully inside, so
# "inside" is ambiguous (the report's hardest verification setting).
name: bluebox_fruit
description: Put a pepper and a banana into the shallow blue box.
instruction: learn to put the fruit into the blue box
scene: bluebox
objects: [pepper, banana]
seed: 200
knobs: {}
reset_scatter_m: 0.05      # resets lay the objects out afresh within 5 cm of the start
human_criterion:            # the labeller counts an object resting in the box, even if it sticks out
  container: blue_box
  containment: partly
  partly_fraction: 0.3
failure_modes:
  - name: ambiguous containment
    phase: collect
    match: ["only partly inside"]
    sentences: ["an object counts as inside if any part of it is inside"]
  - name: missed object
    phase: collect
    match: ["not in the blue box"]
    sentences: []
    physical: true
  - name: exact reset
    phase: reset
    match: ["from where it started"]
    sentences: ["you don't need to put things back exactly where they were"]
  - name: object off the table          # on the floor or out of reach: only a person can fix it
    phase: reset
    match: ["I cannot see"]
    physical: true
human_time:
  plan_confirmation_s: 60
  utterance_s: 30
  physical_intervention_s: 90
  monitoring_fraction: 0.0
  teleop_overhead_s: 20
