# Example phrasings per intent: the embedded parser's nearest-neighbour prototypes.
# Held-out phrasings used to measure accuracy live in tests/data/held_out_phrasings.yaml.
relax_collection:
  - an object counts as inside if any part of it is inside
  - partial containment is fine
  - it is okay if the object is only partly in the basket
  - a small offset still counts as success
  - don't require the objects to be fully inside
  - it still counts when a piece of the object is outside the basket
  - accept objects that are mostly in the container
  - being half in the basket is a success
tighten_collection:
  - the objects must be completely inside the basket
  - only count it when every object is fully in the container
  - partly inside is not good enough
  - the whole object has to be in the basket to count
  - an object that is only partly in should fail
  - be stricter, everything must lie fully inside
relax_reset:
  - the reset does not need to restore the exact original positions
  - reset is fine as long as the objects are out of the basket
  - you don't have to put things back exactly where they were
  - reset succeeds when at least one object is outside the basket
  - for the reset it is enough that the objects are on the table
  - the reset has to put each object back exactly where it started
  - after a reset the objects can be anywhere outside the container
sorting_rule:
  - fruit goes in the fruit basket and vegetables in the vegetable basket
  - put the chili in the vegetable basket
  - sort the objects by category into the two baskets
  - the pepper goes into the vegetable basket
  - grapes belong in the fruit basket
  - put each object into the basket of its kind
segmentation_prompt:
  - the carambola is the yellow star fruit
  - the gourd looks like a long green cucumber
  - call the grape the purple bunch
  - the plate is the round white dish
  - when you look for the chili search for a thin red pod
  - the avocado means the dark green oval fruit
verification_note:
  - the plate has to end up face down
  - make sure no object is stacked on another one
  - the lid of the box must stay open after placing
  - check that the grapes are lying flat on the floor of the basket
  - the pepper should stand upright when you are done
  - make sure the banana does not lie on top of another object
  - the objects must not touch each other in the basket
  - check that nothing fell over after placing
depth_offset:
  - for flat low objects grasp one centimeter lower
  - go two centimeters deeper on the chili
  - grasp the plate 5 mm lower than proposed
  - the grasp is too shallow on low objects
  - you are grasping the banana too high
  - the gripper goes too deep on the plate, come up a bit
  - reach a little further down when you grab the grape
grip:
  - soft objects need a firmer grasp
  - squeeze the grapes more gently
  - hold the banana more firmly
  - the grasp on the pepper is too weak, it keeps slipping
  - you are crushing the grapes, be gentler
  - hold the avocado tighter
arm_selection:
  - use the left arm for objects near the basket
  - pick the pepper with the right arm
  - the right arm should handle the avocado
  - let the left hand pick the plate
  - don't use the right arm for the chili
  - use the other arm for that one
skip_object:
  - skip the plate
  - ignore the gourd, don't pick it
  - leave the chili on the table
  - don't pick the banana at all
  - leave the gourd alone from now on
  - stop trying to grab the carambola
priority:
  - do the banana first
  - pick the grape last
  - start with the avocado
  - the plate should be picked before everything else
  - save the banana for the end
  - begin each round with the grapes
retry_limit:
  - retry up to five times before asking me
  - allow 4 attempts per phase
  - only try twice before alerting
  - give every phase three tries before you call me
  - set the number of retries to 2
  - don't retry more than once
nudge:
  - nudge it 2 cm to the left this time
  - move the grasp a bit to the right just this once
  - shift it slightly forward this time
  - move it a bit closer to the robot this time
  - this time shift the grasp 1 cm to the right
  - for this attempt place it a little further away
settle_time:
  - wait a second after releasing before you check
  - give the objects three seconds to settle before verifying
  - pause 2 s before taking the verification picture
  - let things settle for a second before checking
  - take the verification picture two seconds after letting go
  - wait 3 seconds before you verify
speed:
  - move slower near the basket
  - go half speed when you get close to the box
  - slow down around the container, you keep hitting it
  - be more careful with the arm near the walls
  - you can move at normal speed again
# not a correction: small talk, thanks, opinions; the parser answers "nothing was changed"
chatter:
  - thanks, good job
  - hello robot, how are you
  - I like apples more than pears
  - lunch break in ten minutes
  - the weather is nice today
  - ok
undo:
  - undo that
  - take back my last correction
  - go back to how you did it before
  - forget the rule I just gave you
  - cancel the last change
physical_reset:
  - I reset the scene by hand
  - I put the objects back myself
  - I fixed the scene manually, continue
  - I picked the objects up from the floor and put them back
  - the scene is fixed by hand now, go on
  - done, I moved everything back manually
