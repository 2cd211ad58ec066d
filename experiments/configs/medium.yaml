# A medium configuration that fits about an hour on a laptop CPU: 20-episode runs per source,
# 6 verification cases per setting, 2 attempts per object per setting, 8 policy trials.
name: medium
seed: 0
exp1:
  scenario: basket_clearing
  episodes: 20
  retry_limit: 3
exp2:
  verifier_cases: 6
  settings:
    - {scenario: basket_clearing, phase: collect, failure_mode: strict containment}
    - {scenario: basket_clearing, phase: reset, failure_mode: exact reset}
    - {scenario: bluebox_fruit, phase: collect, failure_mode: ambiguous containment}
    - {scenario: category_sorting, phase: collect, failure_mode: strict containment}
  objects: [banana, grape, pepper, chili, avocado, gourd, carambola, plate]
  attempts: 2
  segmentation_gaps: [carambola, gourd]
  depth_bias_mm: 12
  aliases: {carambola: yellow star fruit, gourd: bottle gourd}
  depth_offsets: {chili: 0.012, plate: 0.012}
  arm_attempts: 2
exp3:
  iterations: 600
  trials: 8
flywheel:
  episodes: 6
  max_alerts: 6
