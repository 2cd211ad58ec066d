# A small configuration for CI (what the test suite runs): every step runs once, on the fewest
# episodes, cases, attempts and trials that exercise it (one episode still has its reset, one
# trial its scene and its policy run); the training only has to run, not to converge.
name: small
seed: 0
exp1:
  scenario: basket_clearing
  episodes: 1
  retry_limit: 2
exp2:
  verifier_cases: 3
  settings:
    - {scenario: bluebox_fruit, phase: collect, failure_mode: ambiguous containment}
  objects: [chili]
  attempts: 1
  segmentation_gaps: []
  depth_bias_mm: 12
  aliases: {}
  depth_offsets: {chili: 0.012}
  arm_attempts: 1
exp3:
  iterations: 5
  trials: 1
flywheel:
  episodes: 1
  max_alerts: 1
