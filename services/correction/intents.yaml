# Example phrasings per intent: the embedded parser's nearest-neighbour prototypes.
# Held-out phrasings used to measure accuracy live in tests/data/held_out_phrasings.yaml.
relax_collection:
  - an object counts as inside if any part of it is inside
  - partial containment is fine
  - it is okay if the object is only partly in the basket
  - a small offset still counts as success
  - don't require the objects to be fully inside
tighten_collection:
  - the objects must be completely inside the basket
  - only count it when every object is fully in the container
  - partly inside is not good enough
relax_reset:
  - the reset does not need to restore the exact original positions
  - reset is fine as long as the objects are out of the basket
  - you don't have to put things back exactly where they were
  - reset succeeds when at least one object is outside the basket
sorting_rule:
  - fruit goes in the fruit basket and vegetables in the vegetable basket
  - put the chili in the vegetable basket
  - sort the objects by category into the two baskets
segmentation_prompt:
  - the carambola is the yellow star fruit
  - the gourd looks like a long green cucumber
  - call the grape the purple bunch
depth_offset:
  - for flat low objects grasp one centimeter lower
  - go two centimeters deeper on the chili
  - grasp the plate 5 mm lower than proposed
  - the grasp is too shallow on low objects
grip:
  - soft objects need a firmer grasp
  - squeeze the grapes more gently
  - hold the banana more firmly
arm_selection:
  - use the left arm for objects near the basket
  - pick the pepper with the right arm
  - the right arm should handle the avocado
skip_object:
  - skip the plate
  - ignore the gourd, don't pick it
  - leave the chili on the table
priority:
  - do the banana first
  - pick the grape last
  - start with the avocado
retry_limit:
  - retry up to five times before asking me
  - allow 4 attempts per phase
  - only try twice before alerting
nudge:
  - nudge it 2 cm to the left this time
  - move the grasp a bit to the right just this once
  - shift it slightly forward this time
settle_time:
  - wait a second after releasing before you check
  - give the objects three seconds to settle before verifying
  - pause 2 s before taking the verification picture
physical_reset:
  - I reset the scene by hand
  - I put the objects back myself
  - I fixed the scene manually, continue
