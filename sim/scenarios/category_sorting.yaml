# Two-basket category sorting: fruit into the fruit basket, vegetables into the other.
name: category_sorting
description: Sort a banana (fruit) and a chili (vegetable) into their baskets.
instruction: learn to sort the objects into the fruit basket and the vegetable basket
scene: sorting
objects: [banana, chili]
seed: 300
knobs:
  segmentation_gaps: [chili]   # the segmenter does not know the word: needs a description
reset_scatter_m: 0.05      # resets lay the objects out afresh within 5 cm of the start
human_criterion:
  container: fruit_basket
  containment: partly
  partly_fraction: 0.5
  assignments: {banana: fruit_basket, chili: vegetable_basket}
failure_modes:
  - name: unknown category name
    phase: collect
    match: ["chili is not in"]
    sentences: ["the chili is the small red pepper"]
  - name: strict containment
    phase: collect
    match: ["only partly inside"]
    sentences: ["partial containment is fine"]
  - name: exact reset
    phase: reset
    match: ["from where it started"]
    sentences: ["reset is fine as long as the objects are out of the baskets"]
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
  prompts: {chili: small red pepper}
