# The full reproduction (`make experiments`): 50-episode runs per source, 10 verification cases
# per setting, 5 attempts per object per setting, 20 policy trials. Hours on a laptop CPU.
name: full
seed: 0
exp1:
  scenario: basket_clearing
  episodes: 50
  retry_limit: 3
exp2:
  verifier_cases: 10
  settings:
    - {scenario: basket_clearing, phase: collect, failure_mode: strict containment}
    - {scenario: basket_clearing, phase: reset, failure_mode: exact reset}
    - {scenario: bluebox_fruit, phase: collect, failure_mode: ambiguous containment}
    - {scenario: category_sorting, phase: collect, failure_mode: strict containment}
  objects: [banana, grape, pepper, chili, avocado, gourd, carambola, plate]
  attempts: 5
  segmentation_gaps: [carambola, gourd]
  depth_bias_mm: 12
  aliases: {carambola: yellow star fruit, gourd: bottle gourd}
  depth_offsets: {chili: 0.012, plate: 0.012}
  arm_attempts: 5
exp3:
  iterations: 800
  trials: 20
flywheel:
  episodes: 20
