# A small configuration for CI: every step runs, few episodes, one case or attempt each.
name: small
seed: 0
exp1:
  scenario: basket_clearing
  episodes: 2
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
  iterations: 30
  trials: 2
flywheel:
  episodes: 1
  max_alerts: 1
