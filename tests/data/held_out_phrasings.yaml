# Phrasings the parser was not tuned on: the accuracy figure in README comes from these.
relax_collection:
  - count it as in the basket even when part of it sticks out
  - half inside is good enough
  - being partially in the box is acceptable
relax_reset:
  - for the reset, exact positions don't matter
  - the reset only needs the fruit back on the table, anywhere
  - it's fine if they don't return to the same spots
segmentation_prompt:
  - the carambola is the yellow ribbed fruit
  - the plate is the small white disc
  - the avocado is the dark green oval
depth_offset:
  - on flat things go a centimetre deeper
  - grab low objects 8 millimeters further down
  - the chili needs a deeper grasp, about one cm
grip:
  - be gentler with soft fruit
  - the grapes need a firmer hold
  - grip the banana harder
arm_selection:
  - let the left arm take the banana
  - use the right arm for the chili
  - the gourd should be picked by the left arm
skip_object:
  - don't bother with the plate
  - forget about the gourd
  - skip the carambola for now
priority:
  - handle the pepper before anything else
  - leave the plate for the end
  - the chili should come first
retry_limit:
  - give each phase six tries
  - retry three times at most
  - let it attempt up to 5 times
nudge:
  - move it a little to the left this time only
  - just this once shift it 1 cm right
  - this time nudge it forward a bit
physical_reset:
  - I tidied the table by hand
  - I manually put everything back
  - scene reset done by me
not_understood:
  - what a lovely day
  - bananas are my favourite
  - can you sing a song
