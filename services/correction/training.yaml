# Training phrasings for the embedded parser's intent classifier (a logistic regression over the
# sentence encoder's embeddings, trained with intents.yaml's examples when the parser starts).
# Written per intent from its meaning: terse and chatty, polite and annoyed, hedged, misspelt.
# The parser's evaluation sentences (tests/data/parser_eval.yaml) are never copied here.
relax_collection:
  - its fine if a bit of the fruit is over the edge
  - count it as in even when the end pokes out
  - mostly inside is good enough for me
  - you can pass it when it overhangs the rim slightly
  - I don't mind if the tip is outside the basket
  - accept it when most of the object sits in the bin
  - an object resting on the rim with most of it in is a success
  - please be less strict about things sticking out of the basket
  - no need for it to be all the way in
  - stop rejecting objects that are only partly in the container
  - overhanging a little is acceptable
  - a few centimetres outside the basket still count
tighten_collection:
  - only pass it when nothing at all hangs out
  - i need every object entirely in the basket, no exceptions
  - an object on the rim is a failure
  - it must not stick out of the basket
  - half in is a fail
  - be strict, any overhang fails the check
  - don't accept it if a piece of it is outside
  - fully inside or it does not count
  - require the whole fruit to be below the rim
  - you're being too lenient, things hanging out should fail
relax_reset:
  - the reset is ok if everything is just back on the table
  - don't bother putting the objects exactly where they started
  - after resetting they only need to be out of the box
  - any spot on the table is fine after the reset
  - reset counts when nothing is left in the container
  - put them back in their original spots when you reset
  - the reset must restore the exact starting layout
  - resetting to roughly the same area is enough
  - you don't need the original positions for the reset
  - for resets, out of the basket is all I care about
sorting_rule:
  - the grapes belong with the fruit
  - chili and pepper go in the veg basket
  - put the carambola in the fruit one
  - vegetables into the vegetable basket please
  - the gourd is a vegetable, it goes in that basket
  - fruits left basket, vegetables right basket
  - the avocado should go into the fruit basket
  - "sort them: fruit with fruit, veg with veg"
  - the banana goes in the fruit basket not the other one
  - place the pepper in the basket for vegetables
segmentation_prompt:
  - the gourd is the long green thing
  - the grape looks like a small purple ball
  - look for the chili as a skinny red pepper
  - the carambola is that yellow star shaped fruit
  - by plate I mean the flat white disc
  - the avocado is the bumpy dark green one
  - when searching for the banana look for a curved yellow shape
  - the pepper is the shiny red bell pepper
  - search for the grape as a cluster of dark berries
  - the plate is the white round thing, not the table
verification_note:
  - the banana should lie flat when you are finished
  - make sure the grapes are not squashed under anything
  - the objects should not be piled up
  - check that the plate is right side up at the end
  - nothing may lean against the basket wall
  - the avocado must not end up on top of the banana
  - the pepper has to stay upright in the basket
  - make sure the fruit isn't touching the rim
  - everything should be spread out, not stacked
  - check the grapes are still in one bunch after placing
depth_offset:
  - go a bit lower on the plate
  - grab the chili 1 cm further down
  - you are too high on the flat ones
  - the fingers close above the grape, go deeper
  - go 3 mm deeper for the carambola
  - grasp point too low on the pepper, raise it a little
  - aim a centimetre higher on the avocado
  - you keep closing on air above the plate
  - less deep on the banana please
  - dip lower before closing on low objects
  - grab half a centimetre lower
grip:
  - grip the banana harder
  - it keeps sliding out of the gripper, squeeze more
  - be softer with the grapes, you're squashing them
  - more force on the avocado
  - the grip on the gourd is too loose
  - don't squeeze the carambola so hard
  - gentler on soft fruit
  - hold the plate firmly so it doesn't drop
  - the pepper slips, grip it tighter
  - ease off the grip on the grapes
arm_selection:
  - the left one should pick the banana
  - use your right hand for the avocado
  - pick it with the other arm
  - switch arms for the plate
  - grab the gourd with the left gripper
  - not the left arm for the pepper, the right
  - the right arm is closer to the chili, use that
  - let the other arm do the grape
  - always use the left arm for the carambola
  - swap to the right arm for that object
skip_object:
  - forget about the gourd
  - don't touch the plate anymore
  - leave out the chili
  - skip the banana from now on
  - we don't need the avocado, leave it
  - no more picking the grapes
  - ignore the carambola
  - the pepper stays where it is
  - drop the plate from the task
  - don't bother with the gourd
priority:
  - the avocado goes first
  - handle the plate before the others
  - leave the banana till last
  - do the grapes at the very end
  - first the chili then everything else
  - pick the pepper before anything else
  - the gourd should come last
  - start every round with the plate
  - put the carambola at the end of the order
  - grab the banana first next time
retry_limit:
  - try three times then call me
  - give it five attempts before alerting
  - retry only once and then ask
  - don't retry, just alert me
  - two tries per phase max
  - increase the retries to four
  - fewer retries please, two is enough
  - allow up to six attempts
  - stop after three failed attempts and ping me
  - retry budget of 3
nudge:
  - this time move it 1 cm left
  - just for now shift a little to the right
  - once, place it a bit further from the robot
  - for this try move the grasp slightly toward you
  - 2 cm forward on this attempt only
  - this one time nudge it right a bit
  - move the place point a little left, just now
  - shift it back toward the arms this time
  - a touch to the right for this attempt
settle_time:
  - wait two seconds before checking
  - give it a moment to settle before the picture
  - pause one second after letting go
  - let it stop rolling before you verify
  - hold on 3 s before the verification photo
  - wait a bit longer before judging
  - take the check image a second later
  - the fruit is still rolling when you check, wait
  - settle for 2 seconds then verify
  - add a short pause before verifying
speed:
  - slow down near the box
  - go slower close to the basket walls
  - you keep bumping the basket, move more carefully
  - reduce speed around the container
  - take it easy near the bin
  - slower when approaching the basket
  - half speed next to the container please
  - normal speed is fine again
  - careful, you hit the wall, go slower there
  - approach the box more slowly
chatter:
  - nice work
  - good morning
  - I'm going for a coffee
  - that was impressive
  - how long will this take
  - cool
  - the camera looks nice
  - see you tomorrow
  - haha
  - great job everyone
  - I think it's going well
  - thank you
undo:
  - revert that last rule
  - scratch my last instruction
  - never mind what I said before
  - please undo the previous correction
  - go back to the old behaviour
  - remove the rule I just added
  - ignore my last message
  - put it back the way it was
physical_reset:
  - I put the banana back on the table by hand
  - picked it up off the floor, carry on
  - I fixed it myself, you can continue
  - I've reset everything manually
  - the objects are back where they belong, I did it
  - I moved the fallen one back, resume
  - done by hand, keep going
  - I cleared the basket myself
