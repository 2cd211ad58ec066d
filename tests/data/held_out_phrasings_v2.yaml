# A second held-out set, written before the parser's keyword cues were measured on it.
relax_collection:
  - if a piece of it is in the container that counts
  - it doesn't have to be all the way in
relax_reset:
  - after the reset they can be anywhere on the table
  - don't insist on the original spots when resetting
segmentation_prompt:
  - the gourd is the pale green long vegetable
  - the grape is the purple cluster
depth_offset:
  - grasp low things a centimetre further down
  - the plate grasp should be 6 mm deeper
grip:
  - hold soft produce more gently
  - squeeze the avocado harder
arm_selection:
  - the left arm is better for the grape
  - right arm for anything near the basket
skip_object:
  - ignore the banana
  - the plate can be skipped
priority:
  - the gourd goes last
  - begin with the carambola
retry_limit:
  - two attempts per phase are enough
  - try up to seven times
nudge:
  - this time move it slightly back
  - shift it 2 cm to the left just once
physical_reset:
  - I rearranged the objects myself
  - I reset everything by hand
not_understood:
  - the weather is nice
  - who built you
