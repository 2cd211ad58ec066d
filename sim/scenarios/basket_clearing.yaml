# Desktop clearing (the report's Exp. 1 task): put every object on the table into the basket.
name: basket_clearing
description: Clear a banana and a chili from the table into the basket.
instruction: learn to tidy the tabletop by putting everything into the basket
scene: basket
objects: [banana, chili]
seed: 100
knobs:
  head_depth_bias_mm: 7    # low objects (the chili) look taller: grasps come out too shallow
                           # (the chili then misses in about 1 layout of 5: bench reliability)
  reset_noise_m: 0.01
reset_scatter_m: 0.05      # resets lay the objects out afresh within 5 cm of the start
human_criterion:            # the labeller: each object mostly in the basket
  container: basket
  containment: partly
  partly_fraction: 0.5
failure_modes:
  - name: strict containment
    phase: collect
    match: ["only partly inside"]
    sentences: ["it still counts as inside the basket when a bit of it sticks out"]
  - name: shallow grasp on the chili
    phase: collect
    match: ["chili is not in", "closed on nothing"]
    sentences: ["grasp the chili 1 cm deeper", "go one centimeter deeper on the chili"]
  - name: exact reset
    phase: reset
    match: ["from where it started"]
    sentences: ["the reset is fine once the objects are out of the basket anywhere on the table"]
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
expert:
  depth_offset_m: {chili: 0.012}
