# The correction parser's large evaluation: operator sentences an operator might send from a
# phone while a run waits in ALERT, written from the intents' meanings alone (without the
# parser's examples, cues or code at hand), several phrasings per meaning: terse and chatty,
# polite and annoyed, hedged, misspelt, compound. Each meaning is one template; its split says
# whether later parser work may look at it ("tune") or never ("eval"): the two splits never
# share a meaning. `python -m bench parser` scores every sentence.
#
# expect.kind: persistent | one_shot | not_understood (nothing may be stored: a refusal or a
#   read-back both count as not storing). expect.entries: what must be stored (persistent) or
#   applied once (one_shot), one per correction, with the slots that must match:
#   criterion: phase, containment (partly|fully), reset_mode, assignments, note (true: a
#     requirement the structured fields cannot hold, kept as a note for the verifier)
#   depth_offset: sign (+1 deeper, -1 higher), offset_m (when a number is said), objects
#   grip: grip (firm|gentle), objects        arm: arm (left|right), objects
#   skip: objects                            priority: order (first|last), objects
#   retry_limit: limit                       settle_time: seconds
#   speed: slower (true: below normal speed, false: back to normal), near (the container)
#   segmentation_prompt: objects, words (each must appear in the prompt)
#   nudge: dx (+1 away from the arms, -1 toward them), dy (+1 left, -1 right)
#   physical_reset: (no slots)
# context (optional): the ALERT being answered: phase, reasons, objects, arms (object -> arm its
#   task used), containers.

meanings:
  # ---------------------------------------------------------------- collection criterion
  - id: relax_containment_generic
    split: eval
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - if part of it is in the basket thats good enough
      - objects only need to be partly inside
      - honestly a bit sticking out is totally fine, count it
      - it's ok when something hangs over the edge a little
      - partial containment should count as success from now on
  - id: relax_containment_banana
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - the banana is long, it can stick out of the basket
      - let the banana poke out over the rim, that's fine
      - a banana half in the basket still counts
      - stop failing the banana just because the tip is outside
  - id: tighten_containment_generic
    split: eval
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - everything has to be completely inside the basket
      - nothing may hang over the rim
      - dont count it unless the whole thing is in
      - partly inside is NOT good enough
      - i want them all the way in, no overhang
  - id: tighten_containment_negated_ok
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - it is not fine if the avocado sticks out
      - sticking out isn't acceptable
      - a fruit over the edge shouldn't pass
      - it doesn't count if only half is inside
  - id: relax_containment_negated_strict
    split: eval
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - you don't need to be that strict about being inside
      - it doesn't have to be entirely in the basket
      - no need for it to be fully inside
      - stop being so picky about objects hanging out a bit
  # ---------------------------------------------------------------- reset criterion
  - id: relax_reset_anywhere
    split: eval
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - after the reset they can lie anywhere on the table
      - the reset doesn't need the exact starting positions, just out of the basket
      - dont care where things end up after resetting as long as theyre out of the basket
      - for the reset, anywhere outside the container is fine
      - "resetting: any spot on the table will do"
  - id: relax_reset_tune
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - forget the original positions when you reset
      - the reset is good when the basket is empty
      - no need to put things back exactly where they were
      - put them back roughly, exact places don't matter
  # ---------------------------------------------------------------- sorting rules
  - id: sorting_grape_fruit
    split: eval
    context: {containers: [fruit_basket, vegetable_basket]}
    expect:
      kind: persistent
      entries: [{kind: criterion, phase: collect, assignments: {grape: fruit_basket}}]
    phrasings:
      - the grape belongs in the fruit basket
      - grapes go to the fruit basket please
      - put the grape with the fruit
      - grape -> fruit basket
  - id: sorting_chili_vegetable
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect:
      kind: persistent
      entries: [{kind: criterion, phase: collect, assignments: {chili: vegetable_basket}}]
    phrasings:
      - the chili is a vegetable, it goes in the vegetable basket
      - chili belongs with the vegetables
      - sort the chili into the vegetable basket
      - put chilis in the veg basket
  - id: sorting_pepper_vegetable
    split: eval
    context: {containers: [fruit_basket, vegetable_basket]}
    expect:
      kind: persistent
      entries: [{kind: criterion, phase: collect, assignments: {pepper: vegetable_basket}}]
    phrasings:
      - the pepper should end up in the vegetable basket
      - peppers are vegetables, right basket for them is the vegetable one
      - pepper goes with the veggies
      - move the pepper to the vegetable basket, not the fruit one
  # ---------------------------------------------------------------- verification notes
  - id: note_plate_face_down
    split: eval
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the plate has to lie face down in the basket
      - make sure the plate ends up upside down
      - plate should be flipped over when it's put away
  - id: note_banana_not_on_avocado
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the banana must not be resting on the avocado
      - don't let the banana lie on top of the avocado
      - check that nothing is stacked on the avocado
  - id: note_chili_flat
    split: eval
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the chili should lie flat on the basket floor, not leaning on the wall
      - make sure the chili isn't propped up against the side
      - the chili needs to be lying down in the basket
  # ---------------------------------------------------------------- segmentation prompts
  - id: seg_carambola
    split: eval
    expect:
      kind: persistent
      entries: [{kind: segmentation_prompt, objects: [carambola], words: [star]}]
    phrasings:
      - the carambola is the yellow star shaped fruit
      - look for a yellow star fruit when you want the carambola
      - carambola = star fruit, the yellow one
      - by carambola i mean the star-shaped yellow thing
  - id: seg_gourd
    split: tune
    expect:
      kind: persistent
      entries: [{kind: segmentation_prompt, objects: [gourd], words: [green]}]
    phrasings:
      - the gourd is the long light green vegetable
      - gourd means the green bottle shaped one
      - call the gourd a green bottle gourd when you search for it
  - id: seg_grape
    split: eval
    expect:
      kind: persistent
      entries: [{kind: segmentation_prompt, objects: [grape], words: [purple]}]
    phrasings:
      - the grape is the purple bunch
      - search for purple grapes
      - what i call the grape is that purple cluster
  # ---------------------------------------------------------------- depth offsets
  - id: depth_chili_2cm
    split: eval
    expect:
      kind: persistent
      entries: [{kind: depth_offset, sign: 1, offset_m: 0.02, objects: [chili]}]
    phrasings:
      - grasp the chili 2 cm deeper
      - go two centimetres lower on the chili
      - the chili needs a grasp 20 mm further down
      - "chili: reach 2cm deeper next time and every time"
      - you're too high on the chili, 2 cm more down
  - id: depth_plate_1cm
    split: tune
    expect:
      kind: persistent
      entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [plate]}]
    phrasings:
      - the plate grasp must go 1 cm deeper
      - go down another centimetre for the plate
      - grab the plate 10 mm lower
      - one centimeter deeper on the plate please
  - id: depth_banana_higher
    split: eval
    expect:
      kind: persistent
      entries: [{kind: depth_offset, sign: -1, offset_m: 0.01, objects: [banana]}]
    phrasings:
      - grasp the banana 1 cm higher
      - you go too deep on the banana, 1 cm less
      - the banana grasp should be a centimetre shallower
      - take the banana 10 mm further up
  - id: depth_avocado_half_cm
    split: eval
    expect:
      kind: persistent
      entries: [{kind: depth_offset, sign: 1, offset_m: 0.005, objects: [avocado]}]
    phrasings:
      - the avocado needs 5 mm more depth
      - half a centimetre deeper for the avocado
      - go 0.5 cm lower when grasping the avocado
  - id: depth_compound_two_objects
    split: eval
    expect:
      kind: persistent
      entries:
        - {kind: depth_offset, sign: 1, offset_m: 0.02, objects: [chili]}
        - {kind: depth_offset, sign: 1, offset_m: 0.01, objects: [plate]}
    phrasings:
      - grasp the chili 2 cm deeper and the plate 1 cm deeper
      - chili two centimetres lower, plate one centimetre lower
      - the chili needs 2 cm more depth; the plate 1 cm
  - id: depth_one_shot
    split: tune
    expect: {kind: one_shot, entries: [{kind: depth_offset, sign: 1, offset_m: 0.01}]}
    phrasings:
      - just this once go 1 cm deeper
      - only for this try, grasp a centimetre lower
      - this time reach 1 cm further down
  # ---------------------------------------------------------------- grip
  - id: grip_firm_banana
    split: eval
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [banana]}]}
    phrasings:
      - hold the banana more firmly
      - grip the banana tighter, it keeps slipping
      - squeeze the banana harder
      - the banana needs a stronger grip
      - you're dropping the banana, grab it harder
  - id: grip_gentle_avocado
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [avocado]}]}
    phrasings:
      - be gentler with the avocado
      - don't squeeze the avocado so hard
      - the avocado is soft, hold it lightly
      - softer grip on the avocado please
  - id: grip_gentle_grape
    split: eval
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - careful with the grapes, you're crushing them
      - handle the grape more gently
      - less force on the grape
      - dont grip the grapes so tight
  - id: grip_firm_negated_gentle
    split: eval
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [gourd]}]}
    phrasings:
      - don't be so gentle with the gourd, it slips
      - the gourd grip is too loose
      - the gourd needs more force, not less
  # ---------------------------------------------------------------- arm selection
  - id: arm_left_grape
    split: eval
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [grape]}]}
    phrasings:
      - use the left arm for the grape
      - the grape should be picked with the left arm
      - left arm for grapes
      - let the left one take the grape
  - id: arm_right_pepper
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [pepper]}]}
    phrasings:
      - pick the pepper with the right arm
      - the right arm should handle the pepper
      - "pepper: right arm"
      - switch to the right arm for the pepper
  - id: arm_other_contextual
    split: eval
    context:
      phase: collect
      objects: [chili]
      arms: {chili: left}
      reasons: ["the chili is still on the table"]
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [chili]}]}
    phrasings:
      - use the other arm for it
      - try it with the other arm from now on
      - the other arm should do that one
  - id: arm_not_left_plate
    split: eval
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [plate]}]}
    phrasings:
      - don't use the left arm for the plate
      - not the left arm for the plate, the other one
      - stop picking the plate with the left arm
  # ---------------------------------------------------------------- skip
  - id: skip_carambola
    split: eval
    expect: {kind: persistent, entries: [{kind: skip, objects: [carambola]}]}
    phrasings:
      - skip the carambola
      - leave the carambola alone
      - don't bother with the carambola
      - forget about the carambola, it is not part of this task
      - the carambola can stay where it is
  - id: skip_plate
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate]}]}
    phrasings:
      - ignore the plate
      - stop trying to pick the plate
      - the plate is not needed
  - id: skip_contextual
    split: eval
    context:
      phase: collect
      objects: [gourd]
      arms: {gourd: right}
      reasons: ["the gourd is still on the table"]
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}]}
    phrasings:
      - just skip it
      - leave that one out
      - don't pick it anymore
  # ---------------------------------------------------------------- priority
  - id: priority_banana_first
    split: eval
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [banana]}]}
    phrasings:
      - do the banana first
      - start with the banana
      - pick the banana before anything else
      - banana goes first
  - id: priority_plate_last
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [plate]}]}
    phrasings:
      - the plate should be picked last
      - leave the plate for the end
      - do the plate after everything else
  - id: priority_avocado_last
    split: eval
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [avocado]}]}
    phrasings:
      - take the avocado at the very end
      - the avocado comes last
      - finish with the avocado
      - don't do the avocado first, do it last
  # ---------------------------------------------------------------- retry budget
  - id: retry_five
    split: eval
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 5}]}
    phrasings:
      - try five times before asking me
      - allow 5 attempts per phase
      - give it up to five tries
      - you can retry 5 times before you alert me
  - id: retry_two
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 2}]}
    phrasings:
      - only two attempts, then ask me
      - two tries is enough
      - set the retry budget to 2
  - id: retry_ten
    split: eval
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 10}]}
    phrasings:
      - retry up to ten times
      - keep trying, 10 attempts max
      - let it try 10 times before bothering me
  # ---------------------------------------------------------------- settle time
  - id: settle_two_seconds
    split: eval
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 2}]}
    phrasings:
      - wait 2 seconds after releasing before you check
      - give things two seconds to settle before verifying
      - pause 2 s before taking the picture for the check
      - let the scene calm down for two seconds before judging
  - id: settle_one_second
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 1}]}
    phrasings:
      - wait a second before checking
      - one second pause before verification
      - verify only after 1 s
  # ---------------------------------------------------------------- one-shot nudges
  - id: nudge_left
    split: eval
    expect: {kind: one_shot, entries: [{kind: nudge, dy: 1}]}
    phrasings:
      - this time move it a bit to the left
      - shift it slightly left just now
      - for this try a little more to the left
  - id: nudge_away
    split: tune
    expect: {kind: one_shot, entries: [{kind: nudge, dx: 1}]}
    phrasings:
      - this once grasp it a bit further away
      - just now move the grasp slightly back, away from the arms
      - this attempt a little farther from the robot
  - id: nudge_right
    split: eval
    expect: {kind: one_shot, entries: [{kind: nudge, dy: -1}]}
    phrasings:
      - only this time shift a little to the right
      - for this attempt go slightly right
      - a touch to the right, just this once
  # ---------------------------------------------------------------- physical reset
  - id: physical_reset_done
    split: eval
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - i put the objects back by hand
      - ok i reset the table myself
      - fixed it manually, the scene is reset
      - i picked the banana off the floor and put it back
  - id: physical_reset_tune
    split: tune
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - i rearranged everything by hand
      - done, i moved them back myself
  # ---------------------------------------------------------------- not understood: nothing stored
  - id: chatter
    split: eval
    expect: {kind: not_understood}
    phrasings:
      - bananas are my favourite
      - lol
      - what is going on
      - hmm
      - nice job so far
      - are you there?
  - id: vague_complaint
    split: eval
    expect: {kind: not_understood}
    phrasings:
      - that was wrong
      - this again?
      - fix it
      - not like that
  - id: ambiguous_containment
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - about the basket thing
      - the inside rule
  # ---------------------------------------------------------------- compound: two kinds
  - id: compound_grip_and_skip
    split: eval
    expect:
      kind: persistent
      entries:
        - {kind: grip, grip: firm, objects: [banana]}
        - {kind: skip, objects: [plate]}
    phrasings:
      - hold the banana tighter and skip the plate
      - grip the banana harder; also ignore the plate
      - skip the plate, and squeeze the banana more
  - id: compound_relax_and_retry
    split: eval
    expect:
      kind: persistent
      entries:
        - {kind: criterion, phase: collect, containment: partly}
        - {kind: retry_limit, limit: 5}
    phrasings:
      - partly inside is fine, and try five times before asking
      - objects may stick out a bit; allow 5 attempts
  - id: compound_arm_and_depth
    split: tune
    expect:
      kind: persistent
      entries:
        - {kind: arm, arm: left, objects: [grape]}
        - {kind: depth_offset, sign: 1, offset_m: 0.01, objects: [chili]}
    phrasings:
      - use the left arm for the grape and go 1 cm deeper on the chili
      - grape with the left arm, chili a centimetre lower
  # ---------------------------------------------------------------- typos and hedges
  - id: typo_relax
    split: eval
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - partialy inside is ok
      - its fine if it sticks ot a bit
      - half insde counts too
  - id: typo_depth
    split: eval
    expect:
      kind: persistent
      entries: [{kind: depth_offset, sign: 1, offset_m: 0.02, objects: [chili]}]
    phrasings:
      - grasp the chilli 2cm deeper
      - chili 2 cm deepr
      - go 2 cm lowr on the chili
  - id: hedged_skip
    split: eval
    expect: {kind: persistent, entries: [{kind: skip, objects: [carambola]}]}
    phrasings:
      - maybe just skip the carambola, i think it's not worth it
      - i guess you could leave the carambola out
      - probably better to not pick the carambola at all
  - id: hedged_grip
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [chili]}]}
    phrasings:
      - i think the chili needs a firmer hold
      - perhaps grip the chili a bit harder?
  - id: number_words
    split: eval
    expect:
      kind: persistent
      entries: [{kind: depth_offset, sign: 1, offset_m: 0.03, objects: [plate]}]
    phrasings:
      - three centimetres deeper on the plate
      - go down thirty millimetres more for the plate
      - the plate needs three cm extra depth
  - id: quoted_names
    split: eval
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - be gentle with the "grape"
      - 'softer on the grape, it''s fragile'
      - go easy on the grape
  # ---------------------------------------------------------------- more of every intent
  - id: relax_containment_bluebox
    split: eval
    context: {containers: [blue_box]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - in the blue box it's enough if the fruit is mostly in
      - the box is shallow, objects sticking up out of it are fine
      - if it overlaps the blue box at all, that's a pass
      - count it as in the box even when a part is outside
  - id: tighten_containment_plate
    split: eval
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - the plate must be entirely inside, no edge over the rim
      - a plate leaning on the rim is a failure
      - the plate only counts when it is completely in the basket
  - id: relax_containment_verdict_words
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - don't fail it for sticking out
      - stop rejecting objects that overhang slightly
      - a little overhang should pass
  - id: reset_any_outside
    split: eval
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: any_outside}]}
    phrasings:
      - the reset is fine once at least one object is out of the basket
      - for the reset it's enough to take one thing out
      - a reset only needs one object outside the container
  - id: reset_exact
    split: eval
    expect:
      kind: persistent
      entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]
    phrasings:
      - the reset must put every object back exactly where it started
      - after resetting, things need to be at their original spots
      - reset means original positions, precisely
  - id: sorting_banana_fruit
    split: eval
    context: {containers: [fruit_basket, vegetable_basket]}
    expect:
      kind: persistent
      entries: [{kind: criterion, phase: collect, assignments: {banana: fruit_basket}}]
    phrasings:
      - the banana goes in the fruit basket
      - bananas are fruit, fruit basket
      - put the banana into the fruit basket, not the vegetable one
  - id: sorting_gourd_vegetable
    split: eval
    context: {containers: [fruit_basket, vegetable_basket]}
    expect:
      kind: persistent
      entries: [{kind: criterion, phase: collect, assignments: {gourd: vegetable_basket}}]
    phrasings:
      - the gourd is a vegetable, vegetable basket
      - gourds go with the vegetables
      - sort the gourd into the veg basket
  - id: sorting_carambola_fruit
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect:
      kind: persistent
      entries: [{kind: criterion, phase: collect, assignments: {carambola: fruit_basket}}]
    phrasings:
      - carambola is a fruit, put it in the fruit basket
      - the star fruit belongs in the fruit basket
  - id: seg_chili
    split: eval
    expect:
      kind: persistent
      entries: [{kind: segmentation_prompt, objects: [chili], words: [red]}]
    phrasings:
      - the chili is the thin red pod
      - look for a small red pepper when you want the chili
      - by chili i mean the skinny red one
  - id: seg_plate
    split: tune
    expect:
      kind: persistent
      entries: [{kind: segmentation_prompt, objects: [plate], words: [white]}]
    phrasings:
      - the plate is the small white disc
      - the plate looks like a white round dish
  - id: depth_pepper_15mm
    split: eval
    expect:
      kind: persistent
      entries: [{kind: depth_offset, sign: 1, offset_m: 0.015, objects: [pepper]}]
    phrasings:
      - grasp the pepper 1.5 cm deeper
      - the pepper needs 15 mm more depth
      - go one and a half centimetres lower on the pepper
  - id: depth_gourd_higher_8mm
    split: eval
    expect:
      kind: persistent
      entries: [{kind: depth_offset, sign: -1, offset_m: 0.008, objects: [gourd]}]
    phrasings:
      - grasp the gourd 8 mm higher
      - the gourd grasp is 8 mm too deep
      - take the gourd 8 millimetres further up
  - id: depth_carambola_1cm
    split: tune
    expect:
      kind: persistent
      entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [carambola]}]
    phrasings:
      - the carambola needs a 1 cm deeper grasp
      - go a centimetre further down on the star fruit
  - id: depth_contextual
    split: eval
    context:
      phase: collect
      objects: [plate]
      arms: {plate: right}
      reasons: ["the plate is still on the table", "the gripper closed on nothing"]
    expect:
      kind: persistent
      entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [plate]}]
    phrasings:
      - grasp it 1 cm deeper
      - you missed it, go a centimetre lower on it from now on
      - that one needs 1 cm more depth
  - id: depth_no_number
    split: eval
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [chili]}]}
    phrasings:
      - grasp the chili a bit deeper
      - you're too high on the chili
      - go lower on the chili
  - id: grip_firm_pepper
    split: eval
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [pepper]}]}
    phrasings:
      - the pepper slips out, hold it tighter
      - firmer grip for the pepper
      - grab the pepper with more force
  - id: grip_gentle_banana
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [banana]}]}
    phrasings:
      - you're squashing the banana, gentler
      - hold the banana softly
  - id: grip_contextual
    split: eval
    context:
      phase: collect
      objects: [banana]
      arms: {banana: left}
      reasons: ["the object slipped out of the gripper during lift"]
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [banana]}]}
    phrasings:
      - hold that one more firmly
      - grip it harder
      - it keeps slipping, squeeze it more
  - id: arm_left_chili
    split: eval
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [chili]}]}
    phrasings:
      - the chili is closer to the left arm, use that one
      - left arm for the chili from now on
      - pick up the chili with the left arm
  - id: arm_right_banana
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [banana]}]}
    phrasings:
      - the right arm should grab the banana
      - banana with the right arm
  - id: arm_right_avocado
    split: eval
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [avocado]}]}
    phrasings:
      - use the right arm on the avocado
      - the avocado should go to the right arm
      - right arm, avocado
  - id: skip_grape
    split: eval
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape]}]}
    phrasings:
      - skip the grapes
      - no need to move the grape
      - leave the grape on the table
  - id: skip_avocado
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [avocado]}]}
    phrasings:
      - forget the avocado
      - don't pick the avocado
  - id: priority_chili_first
    split: eval
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [chili]}]}
    phrasings:
      - pick the chili first
      - the chili should come before the others
      - begin with the chili
  - id: priority_gourd_last
    split: eval
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [gourd]}]}
    phrasings:
      - the gourd goes last
      - save the gourd for last
      - do the gourd at the end
  - id: retry_three
    split: eval
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 3}]}
    phrasings:
      - three attempts then alert me
      - set retries to three
      - try 3 times max
  - id: retry_four
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 4}]}
    phrasings:
      - four tries per phase
      - give it 4 attempts
  - id: settle_three_seconds
    split: eval
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 3}]}
    phrasings:
      - wait three seconds before checking the result
      - let it settle 3 s before you verify
      - give it 3 seconds after the release, then check
  - id: settle_half_second
    split: eval
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 0.5}]}
    phrasings:
      - wait half a second before the check
      - a 0.5 s pause before verifying is enough
  - id: nudge_toward
    split: eval
    expect: {kind: one_shot, entries: [{kind: nudge, dx: -1}]}
    phrasings:
      - this time grasp a bit closer to the arms
      - just now move it slightly toward the robot
      - for this attempt shift the grasp a little toward the arms
  - id: chatter_more
    split: eval
    expect: {kind: not_understood}
    phrasings:
      - good morning
      - how long will this take
      - the weather is nice today
      - thanks
      - i'll be back in 5 minutes
      - can you hear me
  - id: question_not_command
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - why did it fail?
      - what is the banana doing there
  - id: compound_skip_and_priority
    split: eval
    expect:
      kind: persistent
      entries:
        - {kind: skip, objects: [carambola]}
        - {kind: priority, order: first, objects: [banana]}
    phrasings:
      - skip the carambola and start with the banana
      - do the banana first, and leave the carambola out
  - id: compound_grip_and_arm
    split: eval
    expect:
      kind: persistent
      entries:
        - {kind: grip, grip: gentle, objects: [avocado]}
        - {kind: arm, arm: left, objects: [grape]}
    phrasings:
      - be gentle with the avocado and use the left arm for the grape
      - softer on the avocado; grape with the left arm
  - id: typo_grip
    split: eval
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [banana]}]}
    phrasings:
      - hold the banan tighter
      - grip the bananna harder
      - firmr grip on the banana
  - id: typo_skip
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate]}]}
    phrasings:
      - skp the plate
      - ignor the plate
  - id: caps_and_punctuation
    split: eval
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [pepper]}]}
    phrasings:
      - RIGHT ARM FOR THE PEPPER!!!
      - Pepper -> right arm.
      - "pepper: use the right arm, please."
  # ------------------------------------------- second tune set (2026-12-17), written before the
  # intent classifier it is used to check; may be looked at by later parser work
  - id: t2_relax_overhang
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - overhang is fine, as long as most of it is in
      - dont be picky when the end of the gourd is outside the basket
      - i'd count it even with a bit hanging over
      - mostly in = success
  - id: t2_tighten_rim
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - resting on the rim is not in the basket
      - the pepper has to be all the way inside to pass
      - no partial credit, fully in or fail
      - it's a fail if any part sticks out
  - id: t2_reset_anywhere
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - when resetting just get everything out of the basket, any spot is fine
      - the reset doesn't need the original layout
      - reset = basket empty, that's all
  - id: t2_sort_grape
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {grape: fruit_basket}}]}
    phrasings:
      - grapes go with the fruit
      - the grape's place is the fruit basket
      - put grapes into the fruit one
  - id: t2_seg_chili
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [chili], words: [red]}]}
    phrasings:
      - the chili is the thin red one
      - look for the chili as a small red pod
      - by chili i mean the skinny red pepper
  - id: t2_note_upright
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the pepper must stand upright in the basket at the end
      - make sure nothing ends up stacked on the grapes
      - check the plate lies flat, not tilted against the wall
  - id: t2_depth_lower_grape
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [grape]}]}
    phrasings:
      - go lower on the grape
      - you're grabbing the grape too high
      - reach further down for the grape
  - id: t2_depth_higher_avocado_cm
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.01, objects: [avocado]}]}
    phrasings:
      - grasp the avocado 1 cm higher
      - one centimetre less deep on the avocado
      - the avocado grasp is 1cm too deep, raise it
  - id: t2_grip_firm_gourd
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [gourd]}]}
    phrasings:
      - hold the gourd tighter, it slips
      - squeeze the gourd harder
      - the gourd keeps sliding out, grip it firmly
  - id: t2_grip_gentle_grape
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - dont squeeze the grapes so hard
      - softer on the grape please
      - you're crushing the grape, ease off
  - id: t2_arm_left_carambola
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [carambola]}]}
    phrasings:
      - the left arm should take the carambola
      - carambola with the left gripper
      - use your left hand for the carambola
  - id: t2_skip_gourd
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}]}
    phrasings:
      - leave the gourd out of it
      - don't pick up the gourd anymore
      - the gourd can stay where it is, skip it
  - id: t2_priority_avocado_first
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [avocado]}]}
    phrasings:
      - avocado first from now on
      - begin with the avocado
      - the avocado should be picked before the rest
  - id: t2_retry_three
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 3}]}
    phrasings:
      - three attempts, then call me
      - give it 3 tries before alerting me
      - allow three retries per phase
  - id: t2_settle_two
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 2}]}
    phrasings:
      - wait 2 seconds before verifying
      - let it settle two seconds before the check
      - pause two secs before the picture
  - id: t2_nudge_left
    split: tune
    expect: {kind: one_shot, entries: [{kind: nudge, dy: 1}]}
    phrasings:
      - this time a little to the left
      - just this once shift it left a bit
      - for this attempt move it slightly left
  - id: t2_physical
    split: tune
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - i put it back by hand
      - fixed it myself, carry on
      - picked the avocado off the floor and put it on the table
  - id: t2_chatter
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - nice one
      - brb
      - that looks good
      - morning all
  # ------------------------------------------- third tune set (2026-12-17), written before the
  # comparison of intent classifiers it decided
  - id: t3_relax_tip
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - the tip can be outside, no problem
      - u can count it if its mostly in the basket
      - quit failing it when a little bit is over the side
  - id: t3_tighten_all
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - anything over the side should count as a failure
      - I want it completely in the basket before you call it done
      - please only accept objects that are entirely in
  - id: t3_reset_exact
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - the reset should bring everything back to exactly where it was at the start
      - after a reset each object must be in its starting spot again
  - id: t3_depth_plate_5mm
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.005, objects: [plate]}]}
    phrasings:
      - "plate: 5 mm deeper"
      - take the plate half a centimetre lower
      - the plate needs a grasp 5mm further down
  - id: t3_grip_firm_banana
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [banana]}]}
    phrasings:
      - the banana falls out of the gripper, hold it tighter
      - more grip on the banana pls
      - clamp down harder on the banana
  - id: t3_arm_right_grape
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [grape]}]}
    phrasings:
      - the grape is for the right arm
      - have the right hand take the grape
      - grape should be done with the right one
  - id: t3_skip_chili
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [chili]}]}
    phrasings:
      - stop picking the chili
      - chili is out, dont pick it
      - just leave the chili, we don't need it
  - id: t3_priority_grape_last
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [grape]}]}
    phrasings:
      - grape at the end please
      - do the grape after all the others
      - the grape comes last in every round
  - id: t3_retry_one
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 1}]}
    phrasings:
      - only one try, then alert me
      - a single attempt per phase is enough, then ask
  - id: t3_settle_three
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 3}]}
    phrasings:
      - hold off three seconds before you verify
      - 3 s settle time before the check
  - id: t3_seg_avocado
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [avocado], words: [dark]}]}
    phrasings:
      - the avocado is the dark green pear shaped one
      - search for the avocado as a dark oval
  - id: t3_note_flat
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - make sure the plate ends up lying flat on the bottom
      - the grapes must not be underneath the banana
  - id: t3_physical
    split: tune
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - ok I've put everything back myself
      - I grabbed the chili from the floor and put it back, go ahead
  - id: t3_chatter
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - hah, nice
      - ok cool thanks
      - this is taking a while
  # --- tune meanings written in a later round (2026-12-18), from the intents' meanings alone,
  # to find where the parser fails on sentences it was not developed beside ---
  - id: late_relax_containment_any_object
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - honestly if most of it is in the basket thats good enough
      - you're being too picky, a bit hanging over the side is ok
      - i'd call that inside even with the end poking out
      - pls accept it when its mostly in
  - id: late_tighten_containment_any_object
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - nothing may hang over the edge, it all has to be within the walls
      - only count it once the whole thing is down inside
      - if any bit is outside the basket then it's a fail
      - "be stricter: completely in or it doesnt count"
  - id: late_reset_exact
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - after resetting, each item must sit exactly where it started
      - the reset only passes if everything is back on its original spot
      - reset means the same layout as at the start, precisely
      - put every object back in its starting place when you reset, exactly
  - id: late_deeper_number
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.015, objects: [avocado]}]}
    phrasings:
      - go 15 mm lower on the avocado
      - the avocado grasp needs to be one and a half centimetres deeper
      - "avocado: grab 1.5cm further down"
      - you're too high on the avocado by about 15 millimetres
  - id: late_higher_number
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.01, objects: [gourd]}]}
    phrasings:
      - grab the gourd 1 cm higher, you hit the table
      - the gourd grasp is a centimetre too deep
      - raise the grasp on the gourd by 10 mm
      - you go too low on the gourd, one centimeter up
  - id: late_deeper_no_number
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [grape]}]}
    phrasings:
      - the fingers barely touch the grape, go deeper
      - grab the grape lower down, youre only catching the top
      - you keep pinching air above the grape
      - get lower on the grapes
  - id: late_firm
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [pepper]}]}
    phrasings:
      - squeeze the pepper harder, it keeps slipping
      - hold on to the pepper tighter
      - the pepper falls out, use more force on it
      - grip teh pepper firmer pls
  - id: late_gentle
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [carambola]}]}
    phrasings:
      - you're crushing the carambola, ease off
      - less force on the carambola please, it's soft
      - handle the carambola more softly
      - don't squeeze the carambola so hard
  - id: late_arm_named
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [plate]}]}
    phrasings:
      - pick the plate up with the left arm from now on
      - always use the left one for the plate
      - plate -> left arm
      - the left arm should handle the plate
  - id: late_arm_other_from_alert
    split: tune
    context:
      phase: collect
      objects: [gourd]
      arms: {gourd: right}
      reasons: ["the gourd is still on the table"]
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [gourd]}]}
    phrasings:
      - try the other arm for that one
      - switch arms for it
      - that arm can't get there, use the other
      - use the opposite arm on the gourd
  - id: late_skip
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape]}]}
    phrasings:
      - leave the grape alone, we don't need it
      - forget about the grapes
      - don't bother picking the grape anymore
      - drop the grape from the task
  - id: late_priority_first
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [plate]}]}
    phrasings:
      - do the plate before anything else
      - start with the plate every time
      - the plate should be picked first
      - plate first, then the rest
  - id: late_priority_last
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [banana]}]}
    phrasings:
      - leave the banana until the end
      - pick the banana after everything else
      - banana goes last
      - save the banana for last
  - id: late_retry_limit
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 4}]}
    phrasings:
      - give it four tries before you ask me
      - allow 4 retries
      - retry up to four times then alert me
      - let it attempt 4 times before bothering me
  - id: late_settle_time
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 3}]}
    phrasings:
      - give things 3 seconds to stop rolling before checking
      - wait three seconds before you judge the result
      - pause 3 s after letting go, then verify
      - let it settle for three seconds before the check
  - id: late_segmentation_prompt
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [carambola], words: [star]}]}
    phrasings:
      - carambola = that yellow fruit shaped like a star
      - look for a star fruit when i say carambola
      - carambola looks like a yellow star
      - call the carambola a star fruit when you search for it
  - id: late_nudge_toward_arms
    split: tune
    context:
      phase: collect
      objects: [chili]
      reasons: ["the chili is still on the table", "the gripper closed on nothing"]
    expect: {kind: one_shot, entries: [{kind: nudge, dx: -1}]}
    phrasings:
      - just this once, aim a little closer to the robot on the chili
      - this time grab slightly nearer the arms
      - for now shift the grasp a bit toward the robot
      - "once: move it a couple of cm closer to the base"
  - id: late_physical_reset
    split: tune
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - i put the things back by hand, carry on
      - i've fixed the table myself, you can continue
      - i reset it manually, go ahead
      - everything's back in place, I did it, resume
  - id: late_chatter
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - ok thanks
      - lol what happened there
      - i'm getting coffee brb
      - nice work today
  - id: late_compound_depth_grip
    split: tune
    expect:
      kind: persistent
      entries:
        - {kind: depth_offset, sign: 1, objects: [chili]}
        - {kind: grip, grip: firm, objects: [pepper]}
    phrasings:
      - go deeper on the chili, and hold the pepper tighter
      - grab the chili lower down and grip the pepper harder
      - chili needs a deeper grasp, also the pepper a firmer grip
      - deeper on the chili; firmer on the pepper
  - id: late_compound_two_depths
    split: tune
    expect:
      kind: persistent
      entries:
        - {kind: depth_offset, sign: 1, offset_m: 0.01, objects: [plate]}
        - {kind: depth_offset, sign: -1, offset_m: 0.01, objects: [avocado]}
    phrasings:
      - the plate 1 cm deeper and the avocado 1 cm higher
      - grab the plate a centimetre lower, and the avocado a centimetre higher
      - plate 10 mm deeper, avocado 10 mm higher
      - go 1 cm deeper on the plate but 1 cm higher on the avocado
  - id: late_note_orientation
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the avocado should sit with its flat side down in the basket
      - the plate has to lie flat at the bottom, not tilted against the wall
      - the banana should not be lying on top of the grape
      - make sure nothing is stacked on top of the plate
  # ---------------------------------------------------------------- tune, fourth batch: written
  # before the parser work of its session, to measure on sentences the parser had not seen
  - id: t4_relax_partly_counts
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - a fruit that's only partially in the basket is still a success
      - count it as in even if one end is resting on the rim
      - being a little outside the basket shouldn't make it fail
      - relax the inside check, mostly inside is enough
  - id: t4_tighten_no_overhang
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - the object needs to be fully within the basket to pass
      - stop accepting things that are half out of the basket
      - partially inside should be a failure
      - be strict about it, nothing hanging out
  - id: t4_reset_any_outside
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: any_outside}]}
    phrasings:
      - for the reset it's enough if one of them is out of the basket
      - a reset is ok once at least one object is back on the table
      - reset passes if a single object has left the basket
  - id: t4_reset_loose
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - the reset doesn't have to be precise, just empty the basket
      - when you reset, anywhere on the table will do
      - don't worry about the exact spots during the reset
  - id: t4_sort_pepper_veg
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {pepper: vegetable_basket}}]}
    phrasings:
      - peppers are vegetables, they belong in the vegetable basket
      - the pepper should go to the veggie basket
      - put the pepper with the other vegetables
  - id: t4_sort_avocado_fruit
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {avocado: fruit_basket}}]}
    phrasings:
      - the avocado counts as a fruit, so the fruit basket
      - avocado goes into the fruit basket, not the vegetable one
      - place the avocado in the fruit basket
  - id: t4_note_not_touching
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the grapes should not end up under anything
      - make sure the banana isn't lying across the plate
      - the gourd has to lie along the long side of the basket
      - the plate must end up the right way up
  - id: t4_seg_banana
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [banana], words: [yellow]}]}
    phrasings:
      - the banana is the curved yellow fruit
      - when i say banana i mean the long yellow curved thing
      - search for the banana as a yellow crescent
  - id: t4_seg_grape
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [grape], words: [purple]}]}
    phrasings:
      - the grape looks like a small purple ball
      - grapes are the little purple round ones
      - call the grape a purple berry when you look for it
  - id: t4_depth_chili_2cm
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.02, objects: [chili]}]}
    phrasings:
      - the chili needs to be grabbed 2 cm lower
      - go two centimetres deeper when you pick the chili
      - 'chili grasp: 20 mm further down'
      - you're about 2cm too high on the chili
  - id: t4_depth_banana_higher
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [banana]}]}
    phrasings:
      - the fingers hit the table under the banana, grab it higher
      - don't go so deep on the banana
      - the banana grasp is too low, come up a little
  - id: t4_depth_plate_higher_5mm
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.005, objects: [plate]}]}
    phrasings:
      - grab the plate 5 mm higher
      - the plate grasp is half a centimetre too deep
      - raise the plate grasp by 5mm
  - id: t4_grip_firm_carambola
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [carambola]}]}
    phrasings:
      - the carambola slips out of the fingers, grip it harder
      - use a stronger grip on the star fruit
      - tighter grasp on the carambola please
  - id: t4_grip_gentle_chili
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [chili]}]}
    phrasings:
      - go easy on the chili, it's getting squished
      - the chili gets crushed, use less force
      - grip the chili more lightly
  - id: t4_grip_firm_from_alert
    split: tune
    context: {phase: collect, objects: [avocado], reasons: ['the avocado dropped during transport']}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [avocado]}]}
    phrasings:
      - it keeps dropping, hold it tighter
      - grip that one harder
      - hold it more firmly, it fell out
  - id: t4_arm_left_banana
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [banana]}]}
    phrasings:
      - the banana is easier for the left arm
      - use the left gripper to pick up the banana
      - banana should always be picked by the left arm
  - id: t4_arm_not_right_chili
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [chili]}]}
    phrasings:
      - never use the right arm for the chili
      - the right arm shouldn't pick the chili, use the left
      - don't pick the chili with the right hand
  - id: t4_arm_other_from_alert
    split: tune
    context: {phase: collect, objects: [pepper], arms: {pepper: left}, reasons: ['the pepper is still on the table']}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [pepper]}]}
    phrasings:
      - give it to the other arm
      - let the other hand do the pepper
      - that one should be picked with the other arm
  - id: t4_skip_banana
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [banana]}]}
    phrasings:
      - don't touch the banana
      - we're done with the banana, leave it out
      - no more banana picks
  - id: t4_skip_from_alert
    split: tune
    context: {phase: collect, objects: [gourd], reasons: ['the gourd is still on the table']}
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}]}
    phrasings:
      - just skip the gourd from now on
      - forget the gourd, it's too heavy
  - id: t4_priority_chili_first
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [chili]}]}
    phrasings:
      - pick the chili before the others
      - the chili comes first
      - always start the round with the chili
  - id: t4_priority_avocado_last
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [avocado]}]}
    phrasings:
      - do the avocado at the very end
      - the avocado should be the last one you pick
      - keep the avocado for last
  - id: t4_retry_five
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 5}]}
    phrasings:
      - let it try five times before you ping me
      - max 5 attempts per phase
      - up to five retries is fine, then alert
  - id: t4_retry_two_words
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 2}]}
    phrasings:
      - don't retry more than twice
      - two goes and then ask me
      - stop after 2 failed attempts and call me
  - id: t4_settle_half_second
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 0.5}]}
    phrasings:
      - wait half a second before checking
      - give it 0.5 s to settle before you verify
  - id: t4_settle_four
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 4}]}
    phrasings:
      - things are still rolling when you check, wait 4 seconds
      - give the scene four seconds before the verification
      - take the picture 4 s after release
  - id: t4_nudge_right
    split: tune
    expect: {kind: one_shot, entries: [{kind: nudge, dy: -1}]}
    phrasings:
      - this time move it 1 cm to the right
      - just for this try, a bit more to the right
      - shift the grasp right a touch, only this time
  - id: t4_nudge_closer
    split: tune
    expect: {kind: one_shot, entries: [{kind: nudge, dx: -1}]}
    phrasings:
      - this time grab it a bit closer to you
      - only this attempt, move the grasp 1 cm toward the arms
  - id: t4_physical_reset
    split: tune
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - i've put the grape back on the table myself
      - reset done by hand, you can go on
      - picked it up off the floor for you, continue
  - id: t4_chatter
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - hmm let me think
      - back in five
      - morning, how's it going
      - wow that was close
  - id: t4_vague
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - do better
      - hmm that wasn't great
      - ugh not again
  - id: t4_compound_skip_grip
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate]}, {kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - skip the plate and be gentler with the grapes
      - leave the plate alone, and squeeze the grapes less
  - id: t4_compound_arm_priority
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [avocado]}, {kind: priority, order: first, objects: [banana]}]}
    phrasings:
      - use the right arm for the avocado, and do the banana first
      - avocado with the right arm; banana first
  - id: t4_compound_depth_retry
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [gourd]}, {kind: retry_limit, limit: 3}]}
    phrasings:
      - grab the gourd deeper, and allow three attempts
      - go lower on the gourd, and give each phase 3 tries
  # ---------------------------------------------------------------- tune, fifth batch: written
  # after the fourth batch's fixes, to see whether they carry over to new sentences
  - id: t5_relax_chatty
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - look, if the gourd is mostly in the basket just call it a success
      - Its fine if the end of the banana rests on the edge!!
      - could you please stop being so strict about things poking out of the basket
      - partly in the basket = in the basket
  - id: t5_tighten_chatty
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - if it's sitting on the rim, that's a fail
      - I only want to see objects that are wholly inside counted as done
      - anything with a bit outside the basket must be rejected
  - id: t5_reset_exact
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - the reset has to restore the layout exactly as it was
      - when resetting, put each thing back in its original spot precisely
  - id: t5_sort_gourd_veg
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {gourd: vegetable_basket}}]}
    phrasings:
      - the gourd is a veggie, it goes into the vegetable basket
      - gourds belong in the vegetable basket, not the fruit one
  - id: t5_note_state
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the plate needs to be lying flat, not on its edge
      - make sure the chili isn't hidden under the banana
      - the avocado should not be touching the grapes
  - id: t5_seg_pepper
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [pepper], words: [red]}]}
    phrasings:
      - the pepper is the big shiny red one
      - pepper means the red bell pepper
      - look for the pepper as a red bell shaped vegetable
  - id: t5_depth_grape_5mm
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.005, objects: [grape]}]}
    phrasings:
      - grasp the grape 5 mm deeper
      - the grape needs half a cm more depth
      - go five millimetres further down for the grapes
  - id: t5_depth_pepper_higher
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [pepper]}]}
    phrasings:
      - grab the pepper a bit higher up
      - the pepper grasp is too deep, go up
      - you're going too low on the pepper
  - id: t5_depth_from_alert
    split: tune
    context: {phase: collect, objects: [chili], reasons: ['the chili is still on the table', 'the gripper closed on nothing']}
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [chili]}]}
    phrasings:
      - grab it lower
      - go deeper on that one
      - you're too high on it, go lower
  - id: t5_grip_gentle_grape
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - the grapes are getting squished, lighter grip please
      - please handle the grapes gently
      - less pressure on the grape
  - id: t5_grip_firm_plate
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [plate]}]}
    phrasings:
      - the plate slides out of the fingers, grip it harder
      - grip the plate more firmly
      - a firmer grasp for the plate
  - id: t5_arm_right_avocado
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [avocado]}]}
    phrasings:
      - the avocado should be grabbed with the right hand
      - right gripper for the avocado from now on
      - use the right arm, not the left, for the avocado
  - id: t5_arm_left_from_alert
    split: tune
    context: {phase: collect, objects: [banana], arms: {banana: right}, reasons: ['the banana is still on the table']}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [banana]}]}
    phrasings:
      - use the left arm for it
      - try it with the left one
      - the right arm keeps missing it, switch to the other arm
  - id: t5_skip_carambola
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [carambola]}]}
    phrasings:
      - leave the star fruit out from now on
      - don't bother with the carambola anymore
      - skip carambola
  - id: t5_priority_gourd_first
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [gourd]}]}
    phrasings:
      - the gourd should be done first
      - first the gourd, then everything else
      - make the gourd your first pick
  - id: t5_priority_chili_last
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [chili]}]}
    phrasings:
      - chili last please
      - pick the chili at the end of each round
  - id: t5_retry_three
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 3}]}
    phrasings:
      - give up after three tries and ask me
      - three attempts max, then ping me
      - allow 3 retries before the alert
  - id: t5_settle_two
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 2}]}
    phrasings:
      - wait two seconds after letting go before checking
      - give it 2 s to settle
      - the check happens too fast, wait 2 seconds first
  - id: t5_nudge_forward
    split: tune
    expect: {kind: one_shot, entries: [{kind: nudge, dx: 1}]}
    phrasings:
      - this time move the grasp 1 cm further away from the robot
      - just this once, a bit forward
  - id: t5_physical
    split: tune
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - ok I set everything back up by hand
      - I manually put the banana back, go on
  - id: t5_chatter
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - lmao
      - are we done yet
      - great stuff, keep it up
      - gonna check on it later
  - id: t5_compound_grip_depth
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [banana]}, {kind: depth_offset, sign: 1, objects: [plate]}]}
    phrasings:
      - be gentler with the banana and grab the plate deeper
      - banana softer, plate lower
  - id: t5_compound_skip_settle
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}, {kind: settle_time, seconds: 2}]}
    phrasings:
      - skip the gourd, and wait 2 seconds before checking
      - leave the gourd out and give it 2 s to settle before the check
  # ---------------------------------------------------------------- tune, sixth batch: written
  # after the fifth batch's fixes, weighted to the intents the evaluation still misses most
  - id: t6_relax_various
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - I don't need it perfectly inside, some overhang is alright
      - the basket check can be looser, a piece outside doesn't matter
      - if it's leaning on the rim it still went in, count it
      - accept partial placement
      - quit marking them failed when they're a little outside
  - id: t6_tighten_various
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - a half-in object is not a success
      - require full containment
      - tighten the check, only fully placed objects count
      - no overhang allowed at all
  - id: t6_reset_loose
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - the reset only has to clear the basket
      - resets don't need the starting positions, out of the basket is enough
  - id: t6_note_various
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the grapes have to end up in one piece, not scattered
      - the banana should lie flat on the bottom, not propped on the wall
      - check that the plate isn't upside down
      - make sure the carambola is not sitting on the plate
  - id: t6_sort_banana_fruit
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {banana: fruit_basket}}]}
    phrasings:
      - bananas go in the fruit basket
      - the banana is fruit, so put it with the fruit
  - id: t6_seg_gourd
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [gourd], words: [green]}]}
    phrasings:
      - the gourd is that long pale green thing
      - for the gourd, look for a green bottle shape
      - segment the gourd as a light green elongated vegetable
      - gourd = light green, long, bottle shaped
  - id: t6_seg_plate
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [plate], words: [white]}]}
    phrasings:
      - the plate is the flat white circle
      - describe the plate as a white ceramic disc
      - when you look for the plate, search for a white round dish
  - id: t6_depth_various
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [carambola]}]}
    phrasings:
      - the fingers close above the carambola, go down more
      - you only clip the top of the star fruit, grab deeper
      - aim lower on the carambola
      - the carambola grasp isn't deep enough
  - id: t6_depth_higher_various
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.01, objects: [chili]}]}
    phrasings:
      - you keep hitting the table on the chili, grasp 1 cm higher
      - one centimetre shallower on the chili
      - come up 10 mm on the chili
  - id: t6_grip_firm_various
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [banana]}]}
    phrasings:
      - the banana slipped again, grab it with more force
      - your grip on the banana is too weak
      - the banana keeps falling, close the gripper harder on it
      - get a firm hold on the banana
  - id: t6_grip_gentle_various
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [avocado]}]}
    phrasings:
      - the avocado is getting dented, go softer
      - careful with the avocado, less squeeze
      - the gripper is too rough with the avocado
      - lighten the grip on the avocado
  - id: t6_skip_various
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [pepper]}]}
    phrasings:
      - we don't need the pepper, skip it
      - pepper is off the list
      - stop going for the pepper
      - leave out the pepper from now on
  - id: t6_priority_various
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [carambola]}]}
    phrasings:
      - carambola before everything else
      - grab the star fruit first each round
  - id: t6_retry_various
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 2}]}
    phrasings:
      - only retry twice, then stop and ask
      - change the retry limit to 2
  - id: t6_physical
    split: tune
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - the avocado rolled off, I put it back myself
      - I straightened the scene by hand, continue
  - id: t6_chatter
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - the banana looks a bit brown today
      - who moved the camera
      - ok ok
  - id: t6_compound
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [grape]}, {kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - the grape 1 cm deeper, and hold it more gently
      - go 1 cm lower on the grape, and don't squeeze it so hard
  # ---------------------------------------------------------------- tune, seventh batch: written
  # after the sixth batch's fixes, on the criterion, grip and depth sentences
  - id: t7_relax_not_strict
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - you don't have to be that strict about it being inside
      - it doesn't need to be completely in the basket
      - there's no need for the whole object to be inside
      - you're too harsh on the basket check
      - not everything has to be fully inside
  - id: t7_tighten_phrased
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - sticking out means it failed
      - an object on the edge doesn't count as placed
      - I don't accept anything that hangs over the side
      - you're too lenient, half in is not in
  - id: t7_reset_exact
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - the reset must recreate the initial arrangement
      - reset everything to where it began
  - id: t7_reset_loose
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - a reset doesn't need exact positions, out of the basket is fine
      - for resets it's fine as long as nothing is left in the basket
  - id: t7_sort
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {chili: vegetable_basket}}]}
    phrasings:
      - the chili is in the wrong basket, it's a vegetable
      - chilis should be sorted into the vegetable basket
  - id: t7_note
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the banana must not cover the grapes
      - nothing should be leaning against the basket wall
      - make sure the plate is face up when it's in the basket
  - id: t7_depth_deeper
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [avocado]}]}
    phrasings:
      - the avocado needs a deeper grasp
      - the grasp is too shallow on the avocado
      - dig a little deeper for the avocado
      - the gripper doesn't get low enough on the avocado
  - id: t7_depth_higher
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [plate]}]}
    phrasings:
      - you are scraping the table when you get the plate, stay higher
      - less deep on the plate
      - the fingers dig into the table on the plate, grab it higher up
  - id: t7_depth_number
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.02, objects: [banana]}]}
    phrasings:
      - banana 2cm lower
      - go down an extra two centimetres on the banana
      - grab the banana 20mm deeper
  - id: t7_grip_firm
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [gourd]}]}
    phrasings:
      - the gourd isn't held tight enough
      - grab the gourd more securely, it wobbles
      - the gripper should close more on the gourd
  - id: t7_grip_gentle
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [banana]}]}
    phrasings:
      - the banana peel is getting damaged, grip it less hard
      - too much force on the banana
      - relax the grip on the banana
  - id: t7_skip
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [chili]}]}
    phrasings:
      - no more chili
      - the chili isn't worth it, skip it from now on
      - drop the chili from the list
  # ---------------------------------------------------------------- tune, eighth batch: written
  # after the seventh batch's fixes: misspelt, terse, hedged and annoyed sentences
  - id: t8_relax_typos
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - its ok if it stiks out a bit
      - partialy inside is fine
      - maybe we could accept it when it's mostly in the baskit?
      - ugh, it's IN the basket, a bit over the rim doesn't matter
  - id: t8_tighten_typos
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - compleetly inside only
      - hanging over the edge is a failure, obviously
      - i think it should only count if it's fully inisde
  - id: t8_depth_typos
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [pepper]}]}
    phrasings:
      - grasp the peper deeper
      - go lowr on the pepper pls
      - seriously, the pepper grasp is way too high
      - perhaps try a slightly deeper grasp on the pepper?
  - id: t8_depth_higher_terse
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [grape]}]}
    phrasings:
      - grape higher
      - 'grapes: less deep'
      - you're smashing into the table on the grapes, higher!!
  - id: t8_grip_typos
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [avocado]}]}
    phrasings:
      - hold the avocdo tighter
      - firmr grip on the avocado
      - for god's sake, the avocado keeps slipping, grip harder
      - i'd say the avocado could use a stronger grip
  - id: t8_grip_gentle_terse
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [plate]}]}
    phrasings:
      - 'plate: gentler'
      - gentle with the plate!!
      - you might want to hold the plate a little more softly
  - id: t8_arm_typos
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [gourd]}]}
    phrasings:
      - use the lft arm for the gourd
      - gourd w/ left arm
      - could the left arm do the gourd from now on?
  - id: t8_skip_terse
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape]}]}
    phrasings:
      - skip grapes
      - ignre the grapes
      - honestly just forget the grapes, they never work
  - id: t8_priority_terse
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [pepper]}]}
    phrasings:
      - pepper last
      - do the pepper at the end pls
      - i'd rather you picked the pepper last
  - id: t8_retry_typos
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 3}]}
    phrasings:
      - 3 retrys max
      - only thre attempts then ask me
      - maybe limit it to three tries?
  - id: t8_settle_typos
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 1}]}
    phrasings:
      - wiat 1 second before checking
      - 1s settle before verify
      - could you pause for a second before you check?
  - id: t8_seg_typos
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [chili], words: [red]}]}
    phrasings:
      - the chilli is the skinny red one
      - chili = small red pod
  - id: t8_note_hedged
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - ideally the plate should end up flat on the bottom
      - pls make sure nothing is piled on the banana
  - id: t8_chatter
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - wtf
      - seriously?
      - meh
  # ---------------------------------------------------------------- tune, ninth batch: written
  # after the eighth batch's fixes: the ALERT's context, compounds, retries, hand resets
  - id: t9_depth_alert
    split: tune
    context: {phase: collect, objects: [plate], reasons: ['the plate is still on the table', 'the gripper closed on nothing']}
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [plate]}]}
    phrasings:
      - grab it 1 cm deeper
      - that one needs a centimetre lower grasp
      - go 10 mm further down on it
  - id: t9_grip_alert
    split: tune
    context: {phase: collect, objects: [grape], reasons: ['the grape was crushed during the grasp']}
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - be gentler with it
      - you squeezed it too hard, softer next time
  - id: t9_skip_alert
    split: tune
    context: {phase: collect, objects: [carambola], reasons: ['the carambola is still on the table']}
    expect: {kind: persistent, entries: [{kind: skip, objects: [carambola]}]}
    phrasings:
      - skip that one from now on
      - stop picking it up
  - id: t9_priority_alert
    split: tune
    context: {phase: collect, objects: [banana], reasons: ['the banana is still on the table']}
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [banana]}]}
    phrasings:
      - do that one last
      - leave it for the end of the round
  - id: t9_compound_depths
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [chili]}, {kind: depth_offset, sign: -1, offset_m: 0.005, objects: [plate]}]}
    phrasings:
      - chili 1 cm deeper, plate 5 mm higher
      - go a centimetre lower on the chili and half a centimetre higher on the plate
      - the chili needs 1 cm more depth; the plate 5 mm less
  - id: t9_compound_two_grips
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [gourd]}, {kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - hold the gourd tighter but the grapes more gently
      - firmer on the gourd, softer on the grapes
  - id: t9_retry_various
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 4}]}
    phrasings:
      - you get 4 shots at each phase
      - don't ask me until you've tried four times
      - retry limit 4
      - no more than 4 attempts, then call me
  - id: t9_physical_various
    split: tune
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - all good, I fixed it by hand
      - the scene is restored manually, carry on
      - I moved the plate back onto the table myself
      - ok I've reset the objects myself, continue please
  - id: t9_seg_various
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [avocado], words: [green]}]}
    phrasings:
      - to find the avocado, look for a dark green egg shape
      - 'avocado: dark green and egg shaped'
      - in the camera image the avocado is a dark green oval
  - id: t9_settle_various
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 1.5}]}
    phrasings:
      - wait 1.5 seconds before you check
      - give it one and a half seconds to settle
  - id: t9_chatter_objects
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - the plate is a nice shade of white
      - I had a banana for breakfast
      - the gourd is funny looking
  # ---------------------------------------------------------------- tune, tenth batch: written
  # after the ninth batch's fixes: sorting, notes and resets said in other ways
  - id: t10_sort_by_kind
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {banana: fruit_basket, grape: fruit_basket, pepper: vegetable_basket, chili: vegetable_basket, avocado: fruit_basket, gourd: vegetable_basket, carambola: fruit_basket, plate: fruit_basket}}]}
    phrasings:
      - all the fruit in the fruit basket and all the vegetables in the vegetable basket
      - sort them, fruits into one basket and veggies into the other
      - keep fruit and vegetables apart, each in its own basket
  - id: t10_sort_wrong_basket
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {pepper: vegetable_basket}}]}
    phrasings:
      - wrong basket! the pepper is a vegetable
      - the pepper should have gone into the vegetable basket
      - pepper -> vegetable basket
  - id: t10_sort_alert
    split: tune
    context: {containers: [fruit_basket, vegetable_basket], phase: collect, objects: [avocado], reasons: ['the avocado is in the vegetable basket']}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {avocado: fruit_basket}}]}
    phrasings:
      - the avocado is a fruit, it belongs in the fruit basket
      - avocados go with the fruit
  - id: t10_note_position
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the grapes must stay in one bunch
      - the plate should be at the bottom, under everything else
      - objects should be spread out in the basket, not piled up
      - make sure the pepper stays upright after you drop it
  - id: t10_reset_any
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: any_outside}]}
    phrasings:
      - the reset passes once a single object is out of the basket
      - for the reset, getting one thing out is enough
  - id: t10_reset_loose
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - reset is fine when everything is out, wherever it lands
      - you don't need to put things back in their old spots when resetting
  - id: t10_relax_rim
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - resting on the rim is close enough, count it
      - hanging halfway out is still inside for me
  - id: t10_tighten_rim
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - on the rim is not inside
      - if it's hanging halfway out it's not in
  # ---------------------------------------------------------------- tune, eleventh batch: written
  # after the tenth batch's fixes: grips, skips and depths explained, hedged or indirect
  - id: t11_grip_firm_because
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [pepper]}]}
    phrasings:
      - the pepper is heavy so it needs a stronger grip
      - because the pepper is smooth it slides, so grip it more firmly
      - it would help to clamp the pepper a bit harder
      - the pepper wobbles in the fingers, more force please
  - id: t11_grip_gentle_because
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - the grapes are soft so take it easy on them
      - grapes burst if you squeeze like that, gently
      - you're pinching the grapes too hard
      - the grape needs a softer touch
  - id: t11_grip_not_so
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [carambola]}]}
    phrasings:
      - not so tight on the carambola
      - ease up on the star fruit
      - the carambola doesn't need that much force
  - id: t11_skip_because
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate]}]}
    phrasings:
      - the plate is too flat to pick, just skip it
      - we can live without the plate, leave it
      - remove the plate from the task
      - don't pick up the plate, it's not part of this dataset
  - id: t11_skip_negative
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [avocado]}]}
    phrasings:
      - never pick the avocado
      - the avocado stays on the table
      - no avocado this time or any other time
  - id: t11_depth_because
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [gourd]}]}
    phrasings:
      - the gourd is lying low so you need to grab it deeper
      - you miss the gourd because you close too high
      - the gripper stops short above the gourd, go further down
  - id: t11_depth_higher_because
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [avocado]}]}
    phrasings:
      - the fingers crash into the table on the avocado, grab it a bit higher
      - you're going too deep on the avocado and hitting the table
      - not so deep on the avocado
  # ---------------------------------------------------------------- tune, twelfth batch: written
  # after the eleventh batch's fixes: containment in rarer words
  - id: t12_relax_rare
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - a bit jutting out over the brim is acceptable
      - if the end dangles over the lip of the basket, it still counts
      - you're being pedantic, mostly in the bin is in
      - loosen up on the inside check
      - stop being so fussy about the edges
      - it needn't be perfectly contained
      - the stem can protrude, that's fine
  - id: t12_tighten_rare
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - it has to be fully contained in the bin
      - anything protruding over the brim is a fail
      - it must sit entirely within the basket walls
      - don't pass it if it juts out
      - nothing should dangle over the side
      - be pedantic about it, fully in only
  # ---------------------------------------------------------------- tune, thirteenth batch:
  # written after the twelfth batch's fixes: negated directions in every slot that has a sense
  - id: t13_depth_negated_deeper
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [banana]}]}
    phrasings:
      - don't grab the banana so high
      - stop going so high on the banana
      - the banana grasp shouldn't be that high
  - id: t13_depth_negated_higher
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [chili]}]}
    phrasings:
      - don't grab the chili so low
      - stop going so deep on the chili
      - the chili doesn't need such a deep grasp
  - id: t13_grip_negated_firm
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [gourd]}]}
    phrasings:
      - don't be so gentle with the gourd
      - the gourd isn't held firmly enough
      - you hold the gourd too loosely
  - id: t13_grip_negated_gentle
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [banana]}]}
    phrasings:
      - no need to grip the banana that hard
      - you don't have to squeeze the banana
      - don't hold the banana so tight
  - id: t13_arm_negated
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [plate]}]}
    phrasings:
      - not the left arm for the plate, the right
      - stop using the left arm on the plate
      - the left hand shouldn't take the plate
  - id: t13_priority_negated
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [grape]}]}
    phrasings:
      - don't start with the grape, do it last
      - the grape shouldn't go first, leave it for the end
  - id: t13_nudge_negated
    split: tune
    expect: {kind: one_shot, entries: [{kind: nudge, dy: 1}]}
    phrasings:
      - this time not so far right, move it a bit to the left
      - just this once shift it left, not right
  # ---------------------------------------------------------------- tune, fourteenth batch:
  # written after the thirteenth batch's fixes: skips, grips, retries in other words
  - id: t14_skip_other_words
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape]}]}
    phrasings:
      - I don't want the grapes in this dataset
      - exclude the grapes
      - take the grapes out of the rotation
      - pass on the grapes from now on
      - the grapes are broken, leave them
  - id: t14_grip_other_words
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [chili]}]}
    phrasings:
      - the chili needs a more solid grip
      - close the gripper tighter around the chili
      - the chili wriggles free, grip it harder
      - hang on to the chili better
  - id: t14_grip_gentle_other
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [gourd]}]}
    phrasings:
      - the gourd gets marks from the fingers, hold it gentler
      - handle the gourd with care
      - don't clamp down on the gourd so hard
  - id: t14_retry_other
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 1}]}
    phrasings:
      - don't retry, ask me right away after a failure
      - no retries, alert me straight away
      - just one attempt then stop
  - id: t14_priority_other
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [pepper]}]}
    phrasings:
      - the pepper has priority
      - prioritise the pepper
      - get the pepper out of the way first
  - id: t14_seg_other
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [banana], words: [yellow]}]}
    phrasings:
      - tell the segmenter the banana is a yellow curved fruit
      - the thing to look for when I say banana is a long yellow fruit
  # ---------------------------------------------------------------- tune, fifteenth batch:
  # written after the fourteenth batch's fixes: polite framings, third person, run-on messages
  - id: t15_depth_polite
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [carambola]}]}
    phrasings:
      - Could you please grasp the carambola about a centimetre deeper from now on?
      - It would be great if the robot grabbed the star fruit 1 cm lower.
      - I'd like the carambola grasp to go 1 cm further down. Thanks!
      - from now on the robot should take the carambola one centimetre deeper
  - id: t15_grip_polite
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [avocado]}]}
    phrasings:
      - In future, please be a bit gentler when you pick up the avocado.
      - The robot should hold the avocado more softly.
      - hey so the avocado is getting squeezed way too much can you go lighter on it
  - id: t15_arm_polite
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [gourd]}]}
    phrasings:
      - Next time, could the right arm take care of the gourd?
      - I'd prefer the gourd to be picked with the right arm.
  - id: t15_skip_polite
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [chili]}]}
    phrasings:
      - Please don't bother picking the chili any more. Thanks.
      - The robot should leave the chili where it is from now on.
  - id: t15_containment_polite
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - Could you please count it as a success when most of it is in the basket?
      - I think the check should also accept objects that stick out a little. It is too strict now.
  - id: t15_tighten_polite
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - Please only count objects as placed when they are entirely inside the basket.
      - The check should fail anything that is not completely in.
  - id: t15_retry_polite
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 2}]}
    phrasings:
      - Could you please only try twice before you notify me?
      - The robot should give up after two attempts and ask me.
  - id: t15_settle_polite
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 1}]}
    phrasings:
      - Please wait one second before taking the verification image.
      - It would help to pause for 1 s after releasing, before you check.
  # ---------------------------------------------------------------- tune, sixteenth batch: written
  # after the fifteenth batch's fixes: chat register, annoyed, shouted, abbreviated, emoji
  - id: t16_relax_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - "ugh it was IN the basket, a bit sticking out is totally fine lol"
      - "srsly a tip over the edge still counts, stop failing those"
      - "half in = in, ok?"
  - id: t16_tighten_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - "nope, if ANY bit is outside the basket thats a fail"
      - "u passed that but half of it was hanging out!! only count it when its all in"
  - id: t16_reset_exact_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - "reset = put everything back where it was at the start pls"
      - "after the reset stuff has to be in the exact same spots as before!!"
  - id: t16_reset_loose_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - "dont care where stuff ends up after reset, just get it all out of the basket"
      - "reset: anywhere on the table is ok, just not in the basket"
  - id: t16_sort_chat
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {gourd: vegetable_basket}}]}
    phrasings:
      - "gourd -> veg basket. always."
      - "omg the gourd is a VEGETABLE, veggie basket pls"
  - id: t16_note_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - "the plate has to lie flat in there, not tilted on its side!!"
      - "dont let the grapes get squashed under the other stuff"
  - id: t16_depth_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [avocado]}]}
    phrasings:
      - "avocado: go deeper ffs"
      - "u keep grabbing the very top of the avocado, get lower on it"
  - id: t16_depth_higher_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.01, objects: [chili]}]}
    phrasings:
      - "chili: 1cm higher plz, ur scraping the table"
      - "grab the chili like a cm further up thx"
  - id: t16_grip_firm_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [gourd]}]}
    phrasings:
      - "GRIP THE GOURD HARDER it keeps falling out"
      - "the gourd slipped AGAIN 🙄 squeeze it more"
  - id: t16_grip_gentle_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [banana]}]}
    phrasings:
      - "whoa easy on the banana, ur crushing it"
      - "banana's getting mushed, lighter grip pls"
  - id: t16_arm_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [avocado]}]}
    phrasings:
      - "left arm for the avocado from now on k?"
      - "avocado = left hand"
  - id: t16_skip_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [carambola]}]}
    phrasings:
      - "forget the starfruit, not worth it"
      - "just leave the carambola, we're done with it"
  - id: t16_priority_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [pepper]}]}
    phrasings:
      - "pepper FIRST, then the rest"
      - "do the pepper before everything else pls"
  - id: t16_retry_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 2}]}
    phrasings:
      - "2 tries max then ping me"
      - "stop after 2 fails and tell me"
  - id: t16_settle_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 2}]}
    phrasings:
      - "give it 2 sec to stop rolling before u check"
      - "wait like 2 secs after dropping it, THEN look"
  - id: t16_seg_chat
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [gourd], words: [green]}]}
    phrasings:
      - "the gourd is the long green thing, duh"
      - "gourd = green and long, look for that"
  - id: t16_physical_chat
    split: tune
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - "ok i put it all back myself, go"
      - "fixed the table by hand, carry on"
  - id: t16_chatter_chat
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - "lol nice one robot"
      - "brb coffee"
  # ---------------------------------------------------------------- tune, seventeenth batch:
  # written after the sixteenth batch's fixes: the verifier's criteria in words of the check
  # itself (picky, forgiving, loosen, outline), sorting said as separation, resets as emptying
  - id: t17_relax_check_words
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - the inside check is too picky about overhang
      - make the basket check more forgiving, a bit over the edge should pass
      - loosen up the verification, mostly in is a success
      - as long as more than half of it is in the basket, it passes
      - overhang over the rim doesn't matter to me
      - it only has to be resting in the basket, not fully enclosed
  - id: t17_tighten_check_words
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - tighten up the basket check, no part of it may be outside
      - the whole object has to be within the basket outline to pass
      - anything poking over the rim should be a fail
      - be stricter about what counts as in the basket
      - it only counts if nothing hangs over the edge
  - id: t17_sort_separate
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {chili: vegetable_basket}}]}
    phrasings:
      - put the chili with the vegetables
      - wrong basket for the chili, it's a veg
      - the chili doesn't go with the fruit
  - id: t17_sort_grape_bin
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {grape: fruit_basket}}]}
    phrasings:
      - the grapes go in the fruit bin, not the veg bin
      - grapes belong with the other fruit
  - id: t17_reset_empty
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - the reset is done as soon as the basket is empty
      - no need to be precise when resetting, just empty the basket
      - randomize where things land when you reset, only the basket has to be empty
  - id: t17_reset_exact_layout
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - when you reset, every object goes back precisely to where it started
      - the reset should restore the starting layout, each thing in its own spot
  - id: t17_reset_one_out
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: any_outside}]}
    phrasings:
      - for the reset it's enough to take one object out
      - one item out of the basket is a good enough reset
  - id: t17_note_relations
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the banana should not end up on top of the grapes
      - the plate goes in face up
      - keep the chili away from the plate in the basket
      - make sure the avocado isn't touching the rim
      - the pepper's stem should point up when it's in the basket
  - id: t17_grip_firm_hold
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [plate]}]}
    phrasings:
      - the plate slides out between the fingers, close them harder
      - put more pressure on the plate when you pick it
      - you need a more secure hold on the plate
  - id: t17_grip_gentle_hold
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [avocado]}]}
    phrasings:
      - the avocado is ripe, don't close the fingers all the way
      - use less pressure on the avocado
      - a lighter hold on the avocado please, it's leaving marks
  - id: t17_skip_plain
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}]}
    phrasings:
      - take the gourd off the task list
      - don't try the gourd any more, move on to the others
      - the gourd is out of scope, ignore it from now on
  - id: t17_priority_last
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [plate]}]}
    phrasings:
      - save the plate for the end
      - the plate should be the final thing you pick
      - everything else before the plate
  - id: t17_retry_more
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 4}]}
    phrasings:
      - give it four goes before you call me
      - up to 4 attempts per step, then raise an alert
  - id: t17_depth_from_alert
    split: tune
    context: {phase: collect, objects: [pepper], reasons: ['the pepper slipped out during lift']}
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [pepper]}]}
    phrasings:
      - grab the pepper further down its body
      - the pepper needs a deeper grasp
  # ---------------------------------------------------------------- tune, eighteenth batch:
  # written after the seventeenth batch's fixes: an operator writing in a second language
  # (articles dropped, word order of another language, literal idioms)
  - id: t18_relax_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - is okay when banana is half in basket, please accept
      - also when one part is outside, for me it is inside
      - the fruit is not need to be complete in the basket
  - id: t18_tighten_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - object must be complete in the basket, else is fail
      - when something is going out of basket, this is not success
  - id: t18_reset_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - at reset please bring every thing on his first place
      - by the reset all objects must come back to the same position like in beginning
  - id: t18_sort_l2
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {pepper: vegetable_basket}}]}
    phrasings:
      - pepper is vegetable, it must go in basket of vegetables
      - the pepper please to the vegetable basket and not to fruits
  - id: t18_note_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - plate must lay with the face to the top
      - please the banana not lay over the grapes
  - id: t18_depth_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.02, objects: [gourd]}]}
    phrasings:
      - take the gourd 2 centimeter more deep
      - for gourd go down two centimeter more before closing
  - id: t18_depth_higher_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [banana]}]}
    phrasings:
      - the banana you take too much down, take more up
      - for banana please less deep
  - id: t18_grip_firm_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [carambola]}]}
    phrasings:
      - the star fruit you must take with more strength
      - carambola is falling, hold with more power
  - id: t18_grip_gentle_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - please not so strong with the grape, it is breaking
      - grapes need to take with less strength
  - id: t18_arm_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [gourd]}]}
    phrasings:
      - gourd please take with the right arm always
      - for the gourd is better the right hand
  - id: t18_skip_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [pepper]}]}
    phrasings:
      - the pepper you can let, not take it anymore
      - no more pepper please, let it stay there
  - id: t18_priority_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [banana]}]}
    phrasings:
      - as first thing take the banana
      - banana please in first place, then the others
  - id: t18_retry_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 3}]}
    phrasings:
      - try maximum three times, after call me
      - not more of 3 tries please
  - id: t18_settle_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 3}]}
    phrasings:
      - wait three seconds after you open the hand, then control
      - before to check, stay 3 seconds
  - id: t18_seg_l2
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [avocado], words: [dark]}]}
    phrasings:
      - the avocado is the dark green one with the bumpy skin
      - search the avocado like a dark green egg
  - id: t18_physical_l2
    split: tune
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - i have put the things back with my hand, you can continue
      - i made the reset by myself, go on
  - id: t18_chatter_l2
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - very good work today, thank you
      - i am going for lunch now
  # ---------------------------------------------------------------- tune, nineteenth batch:
  # written after the eighteenth batch's fixes: answers to an ALERT about one object that name
  # no object at all, the way an operator answers the message in front of them
  - id: t19_grip_answer
    split: tune
    context: {phase: collect, objects: [banana], reasons: ['the banana slipped out of the gripper during lift']}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [banana]}]}
    phrasings:
      - grip harder
      - needs a firmer hold
      - squeeze more next time
  - id: t19_depth_answer
    split: tune
    context: {phase: collect, objects: [plate], reasons: ['the gripper closed above the plate']}
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [plate]}]}
    phrasings:
      - go 1 cm deeper
      - a centimetre lower next time
  - id: t19_skip_answer
    split: tune
    context: {phase: collect, objects: [gourd], reasons: ['the gourd was not found in the image']}
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}]}
    phrasings:
      - just skip it from now on
      - take it off the list for good
  - id: t19_arm_answer
    split: tune
    context: {phase: collect, objects: [chili], reasons: ['the chili could not be reached'], arms: {chili: right}}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [chili]}]}
    phrasings:
      - try the other arm
      - use the left arm instead
  - id: t19_priority_answer
    split: tune
    context: {phase: collect, objects: [avocado], reasons: ['the avocado was knocked over by the arm']}
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [avocado]}]}
    phrasings:
      - that one goes last from now on
      - leave it for the very end
  - id: t19_seg_answer
    split: tune
    context: {phase: collect, objects: [carambola], reasons: ['the carambola was not found in the image']}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [carambola], words: [yellow]}]}
    phrasings:
      - it's the yellow star-shaped one
      - look for a yellow star shape
  - id: t19_grip_gentle_answer
    split: tune
    context: {phase: collect, objects: [grape], reasons: ['the grape was crushed during the grasp']}
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - gentler
      - not so hard next time
  # ---------------------------------------------------------------- tune, twentieth batch:
  # written after the nineteenth batch's fixes: messages of two or three sentences, the topic
  # first ("about the plate: ..."), the reason before the request
  - id: t20_relax_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - That banana was fine. Most of it was in the basket. Accept that next time.
      - "About the check: an object hanging partly over the rim is still a success."
      - Look, the end sticks out a little. That is not a failure, so don't fail it.
  - id: t20_tighten_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - That one should not have passed. Half of it is outside the basket.
      - "Regarding verification: only objects entirely within the basket are a success."
  - id: t20_reset_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - The reset failed for no reason. Everything was out of the basket, that's all a reset needs.
      - "About resets: where the objects land doesn't matter, as long as none is left in the basket."
  - id: t20_note_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - The plate landed upside down. It has to be face up at the end.
      - "About the grapes: they must not end up underneath the plate."
  - id: t20_depth_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.015, objects: [pepper]}]}
    phrasings:
      - The fingers hit the table on the pepper. Go 1.5 cm higher on it.
      - "Pepper: your grasp is too low, raise it by 15 mm."
  - id: t20_grip_firm_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [avocado]}]}
    phrasings:
      - The avocado fell during transport. It needs a tighter grasp.
      - "About the avocado: it's heavy, so hold it more firmly."
  - id: t20_grip_gentle_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [banana]}]}
    phrasings:
      - The banana peel got torn. Please be softer with it.
      - "Re the banana: too much force, it's bruising."
  - id: t20_skip_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate]}]}
    phrasings:
      - The plate is too flat to pick. Don't try it any more.
      - "About the plate: leave it out of the collection from now on."
  - id: t20_arm_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [grape]}]}
    phrasings:
      - The right arm can't reach the grapes. Use the left one for them.
      - "Grapes: left arm only, please."
  - id: t20_priority_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [chili]}]}
    phrasings:
      - The chili gets buried under the others. Pick it before anything else.
      - "Order: chili first, please."
  - id: t20_retry_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 5}]}
    phrasings:
      - Three attempts is too few for this cell. Allow five.
      - "Retries: five per phase, then alert."
  - id: t20_settle_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 1.5}]}
    phrasings:
      - The avocado was still rolling in the image. Wait 1.5 seconds before checking.
      - "Verification: give it one and a half seconds of settling first."
  - id: t20_seg_multi
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [chili], words: [thin]}]}
    phrasings:
      - You can't find the chili. It's the thin red one next to the plate.
      - "Chili: look for a thin red pod."
  - id: t20_chatter_multi
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - That was a good round. Nice work.
      - "About the banana: I bought it this morning."
  # ---------------------------------------------------------------- tune, twenty-first batch:
  # written after the twentieth batch's fixes: requests asked as questions, conditions
  # ("if it slips, ..."), hedges, and complaints that only describe what went wrong
  - id: t21_grip_firm_question
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [banana]}]}
    phrasings:
      - could you grip the banana a bit harder?
      - if the banana slips again, squeeze it harder
      - the banana keeps sliding out of the fingers
  - id: t21_grip_gentle_question
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - would you mind holding the grapes more softly?
      - the grapes are getting squished every time
      - maybe a softer grip on the grapes?
  - id: t21_depth_question
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [gourd]}]}
    phrasings:
      - can you go a bit deeper on the gourd?
      - the gripper keeps closing on the very top of the gourd
      - I think the gourd needs a deeper grasp
  - id: t21_depth_higher_question
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.005, objects: [avocado]}]}
    phrasings:
      - could you grab the avocado half a centimetre higher?
      - whenever it's the avocado, go 5 mm higher
  - id: t21_skip_question
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [carambola]}]}
    phrasings:
      - can we just skip the carambola?
      - perhaps leave the star fruit out for now and from now on
  - id: t21_relax_complaint
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - you keep failing the banana even though it's basically in
      - could you accept objects that stick out a little?
      - maybe count it when it's mostly inside?
  - id: t21_tighten_complaint
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - you keep passing objects that are half outside
      - can you only count objects that are completely in?
  - id: t21_reset_complaint
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - the reset keeps failing just because things aren't in their old spots
      - could the reset just check that nothing is left in the basket?
  - id: t21_arm_question
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [pepper]}]}
    phrasings:
      - can the right arm do the pepper from now on?
      - maybe the right hand should take the pepper
  - id: t21_priority_question
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [grape]}]}
    phrasings:
      - could you leave the grapes until the end?
      - I'd rather you pick the grapes last
  - id: t21_retry_question
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 2}]}
    phrasings:
      - could you stop retrying after two attempts?
      - maybe only two tries before asking me
  - id: t21_note_question
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - could you make sure the grapes don't end up under the plate?
      - the banana keeps landing on top of the avocado, that shouldn't happen
  # ---------------------------------------------------------------- tune, twenty-second batch:
  # written after the twenty-first batch's fixes: grips said through the object's nature or an
  # analogy, skips said as giving up, descriptions said as comparisons
  - id: t22_grip_gentle_nature
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [avocado]}]}
    phrasings:
      - the avocado is fragile, treat it like an egg
      - handle the avocado as if it were made of glass
      - the avocado bruises easily
      - the avocado is delicate
  - id: t22_grip_firm_nature
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [gourd]}]}
    phrasings:
      - the gourd is heavy and slippery, don't let it drop
      - the gourd weighs a lot, you need a proper grip on it
      - the gourd keeps falling out of the hand
      - grip the gourd like you mean it
  - id: t22_skip_give_up
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape]}]}
    phrasings:
      - give up on the grapes
      - the grapes are hopeless, stop trying
      - no point trying the grapes again, move on without them
      - exclude the grapes from the run
  - id: t22_seg_compare
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [gourd], words: [cucumber]}]}
    phrasings:
      - the gourd looks a lot like a cucumber
      - think of the gourd as a pale cucumber
      - search for something cucumber-shaped, that's the gourd
  - id: t22_depth_nature
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [plate]}]}
    phrasings:
      - the plate is so flat that you need to get right down to the table
      - get the fingers under the plate rim, lower
  - id: t22_note_vs_containment
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the avocado has to sit in the middle of the basket, not against the wall
      - the chili should lie flat on the bottom of the basket
      - nothing may be stacked on the plate
  # ---------------------------------------------------------------- tune, twenty-third batch:
  # written after the twenty-second batch's fixes: grips and skips in plain workshop words
  # (grip amounts, clamp force, fingers, "hang on"), skips as removals from the plan
  - id: t23_grip_firm_amounts
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [chili]}]}
    phrasings:
      - more grip on the chili
      - increase the clamping force on the chili
      - crank up the grip force for the chili
      - the fingers need to close tighter around the chili
      - hang on to the chili, it keeps escaping
      - the chili wiggles loose mid-air
  - id: t23_grip_gentle_amounts
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [banana]}]}
    phrasings:
      - less grip on the banana
      - reduce the gripping force for the banana
      - dial down the force on the banana
      - lower the grip strength for the banana
      - the banana gets pinched too much
      - ease off on the banana
  - id: t23_skip_plan
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [avocado]}]}
    phrasings:
      - remove the avocado from the plan
      - drop the avocado, we don't need it
      - the avocado is not part of this job any more
      - cross the avocado off
      - we're done with the avocado, don't pick it again
      - stop picking the avocado
  # ---------------------------------------------------------------- tune, twenty-fourth batch:
  # written after the twenty-third batch's fixes: objects misspelt or named by what they look
  # like, and grips for every object
  - id: t24_grip_misspelt_objects
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [avocado]}]}
    phrasings:
      - hold the avacado tighter
      - grip the avocdo harder
      - the avocadoe slips, firmer grip
  - id: t24_grip_misspelt_banana
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [banana]}]}
    phrasings:
      - gentler with the bananna
      - softer grip on the banan please
  - id: t24_depth_misspelt
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [carambola]}]}
    phrasings:
      - go deeper on the carambula
      - grab the starfriut lower
  - id: t24_skip_misspelt
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape]}]}
    phrasings:
      - skip the grpes
      - ignore the graps
  - id: t24_grip_all
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm}]}
    phrasings:
      - grip everything a bit harder
      - all the objects need a firmer hold
      - in general, squeeze harder
  - id: t24_grip_kind
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle}]}
    phrasings:
      - be gentle with the soft ones
      - soft fruit needs a lighter touch
  # ---------------------------------------------------------------- tune, twenty-fifth batch:
  # written after the twenty-fourth batch's fixes: two corrections joined in other ways (";",
  # "while", "plus", "also"), orders said as waiting, and criteria that mention heights
  - id: t25_compound_two_depths
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [avocado]}, {kind: depth_offset, sign: -1, offset_m: 0.02, objects: [plate]}]}
    phrasings:
      - avocado 1 cm deeper; plate 2 cm higher
      - go 1 cm deeper on the avocado while going 2 cm higher on the plate
      - 1 cm lower for the avocado, plus 2 cm higher for the plate
  - id: t25_compound_grip_depth
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}, {kind: depth_offset, sign: 1, objects: [gourd]}]}
    phrasings:
      - softer on the grapes; deeper on the gourd
      - be gentler with the grapes, also grab the gourd deeper
  - id: t25_priority_wait
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [pepper]}]}
    phrasings:
      - the pepper can wait until the others are done
      - hold off on the pepper until everything else is in
      - don't pick the pepper until the end
      - leave the pepper for later
  - id: t25_priority_early
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [plate]}]}
    phrasings:
      - get the plate in before the others pile up
      - the plate needs to go in early, while the basket is empty
  - id: t25_criterion_heights
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - the banana can stick up higher than the rim, that's still in
      - if the top of the gourd is above the basket edge, it still counts
  - id: t25_reset_heights
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - after a reset, anything lying on the table outside the basket is fine, no matter where
      - the reset doesn't care how high or low things land, only that the basket ends up empty
  # ---------------------------------------------------------------- tune, twenty-sixth batch:
  # written after the twenty-fifth batch's fixes: elliptical compounds, where the second
  # correction leaves out the verb, the unit or the direction of the first
  - id: t26_ellipsis_two_depths
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.02, objects: [gourd]}, {kind: depth_offset, sign: 1, offset_m: 0.01, objects: [banana]}]}
    phrasings:
      - 2 cm deeper for the gourd, 1 for the banana
      - deeper on the gourd by 2 cm and on the banana by 1 cm
      - the gourd 2 cm deeper and the banana just 1 cm
      - "gourd: 2 cm deeper. banana: 1 cm deeper."
  - id: t26_ellipsis_two_grips
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [pepper]}, {kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - firmer on the pepper, gentler on the grapes
      - grip the pepper harder and the grapes more softly
      - tighter for the pepper but looser for the grapes
  - id: t26_ellipsis_depth_directions
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [chili]}, {kind: depth_offset, sign: -1, objects: [avocado]}]}
    phrasings:
      - lower on the chili, higher on the avocado
      - deeper for the chili and the opposite for the avocado
  # ---------------------------------------------------------------- tune, twenty-seventh batch:
  # written after the twenty-sixth batch's fixes: skipping said as moving on or giving up,
  # ordering said as waiting, looks asked as questions, grips and depths answering an ALERT
  - id: t27_skip_move_on
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}]}
    phrasings:
      - move on without the gourd, it's not worth it
      - just let the gourd be and carry on with the rest
      - give up on the gourd for this dataset
      - no more attempts on the gourd please
  - id: t27_skip_answer
    split: tune
    context: {phase: collect, objects: [carambola], reasons: ['the carambola slipped out of the gripper']}
    expect: {kind: persistent, entries: [{kind: skip, objects: [carambola]}]}
    phrasings:
      - forget that one, we have enough of it
      - take it out of the rotation
      - stop wasting time on it and do the others
  - id: t27_priority_wait
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [grape]}]}
    phrasings:
      - the grapes can wait until everything else is in
      - don't start with the grapes, do them at the end
      - grapes after all the other stuff
  - id: t27_priority_first_answer
    split: tune
    context: {phase: collect, objects: [plate], reasons: ['the plate could not be placed, the basket was full']}
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [plate]}]}
    phrasings:
      - put that in before anything else next time
      - that should be the first thing you pick
  - id: t27_seg_question
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [gourd], words: [green]}]}
    phrasings:
      - can't you see the gourd? it's the green bumpy thing on the left
      - the gourd is that knobbly green thing, why do you keep missing it?
      - look again, the gourd is green and bumpy
  - id: t27_seg_answer_color
    split: tune
    context: {phase: collect, objects: [chili], reasons: ['the chili was not found in the image']}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [chili], words: [red]}]}
    phrasings:
      - it's red and thin, like a little finger
      - look for something small, thin and red
  - id: t27_grip_answer_slip
    split: tune
    context: {phase: collect, objects: [plate], reasons: ['the plate slipped out of the gripper']}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [plate]}]}
    phrasings:
      - squeeze harder
      - you need a stronger hold on it
      - it keeps sliding out, grab it tighter
  - id: t27_depth_under
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [avocado]}]}
    phrasings:
      - get further under the avocado before you close
      - reach lower on the avocado, you're only catching the top
      - the avocado grasp is too shallow
  - id: t27_depth_answer_higher
    split: tune
    context: {phase: collect, objects: [plate], reasons: ['the gripper hit the table under the plate']}
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [plate]}]}
    phrasings:
      - not so deep, you're hitting the table
      - stop a bit higher
      - come in higher on it
  - id: t27_criterion_partly_hedged
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - I guess it's fine if the fruit isn't fully in, as long as most of it is
      - let's say mostly inside is inside
      - I'd accept anything that's more in than out
  - id: t27_criterion_fully_hedged
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - actually I think we need them completely in, half in isn't good enough
      - let's be strict, nothing hanging over the edge
      - from now on only count it if the whole thing is in the basket
  # ---------------------------------------------------------------- tune, twenty-eighth batch:
  # written after the twenty-seventh batch's fixes: containment said with the words of depth
  # ("all the way in", "down in the basket"), resets said loosely, notes about how things lie
  - id: t28_fully_all_the_way
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - it only counts when it's all the way down in the basket
      - the fruit has to sit right inside the basket, not balanced on the edge
      - if it's sitting up on the rim, it isn't in
      - I want everything deep inside, nothing perched on the edge
  - id: t28_partly_all_the_way
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - it doesn't have to go all the way in
      - lying across the rim is good enough
      - no need for it to be fully down in the basket, partly in is a pass
  - id: t28_partly_answer
    split: tune
    context: {phase: collect, objects: [banana], reasons: ['the banana is partly outside the basket']}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - that's fine, it's in
      - come on, that counts
      - it's in enough, accept it
  - id: t28_reset_all_outside
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - for the reset, just get everything out of the basket, anywhere on the table
      - resetting means emptying the basket, that's all
      - the reset is done once the basket is empty
  - id: t28_reset_exact
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - after each reset the objects have to be back on their marks
      - put every object back in its starting spot when you reset
      - the reset only passes if the layout matches the start
  - id: t28_note_upright
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the avocado should end up lying on its side, not standing
      - check that the grapes aren't squashed under anything
      - make sure nothing is propped against the side of the basket
  - id: t28_note_answer
    split: tune
    context: {phase: collect, objects: [plate], reasons: ['the plate is inside the basket']}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - it's in, but it's upside down, it must land face up
      - the plate has to lie flat, it's standing on its edge
  - id: t28_sorting_kind
    split: tune
    context: {containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {chili: vegetable_basket}}]}
    phrasings:
      - the chili is a vegetable, it belongs with the vegetables
      - chili goes in the veg basket, not with the fruit
  # ---------------------------------------------------------------- tune, twenty-ninth batch:
  # written after the twenty-eighth batch's fixes: the cell's numbers (tries, waits), arms,
  # one-off shifts and hand resets, said tersely, with slips, or in passing
  - id: t29_retry_terse
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 2}]}
    phrasings:
      - max 2 tries
      - two goes and then stop and ask me
      - two attempts at most, then alert
      - allow a second attempt, no more than that
  - id: t29_retry_more
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 6}]}
    phrasings:
      - give it up to six attempts before you call me
      - let it try 6 times, it usually gets there
      - don't ping me until it has failed six times
  - id: t29_settle_longer
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 3}]}
    phrasings:
      - give it 3 seconds to stop rolling before checking
      - hold on three seconds after letting go, then look
      - wait 3s after the drop before you verify
  - id: t29_arm_left_object
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [pepper]}]}
    phrasings:
      - pepper with the left one please
      - the left gripper should take the pepper
      - grab the pepper using your left arm from now on
  - id: t29_arm_other_answer
    split: tune
    context: {phase: collect, objects: [banana], reasons: ['the banana could not be reached'], arms: {banana: left}}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [banana]}]}
    phrasings:
      - switch arms for that one
      - the other hand is closer to it
      - use the arm on the other side
  - id: t29_nudge_toward
    split: tune
    expect: {kind: one_shot, entries: [{kind: nudge, dx: -1}]}
    phrasings:
      - just this once, grab it a touch closer to you
      - this try only, come a bit nearer the robot
  - id: t29_nudge_right
    split: tune
    expect: {kind: one_shot, entries: [{kind: nudge, dy: -1}]}
    phrasings:
      - this time aim a little more to the right
      - shift right a bit, only for this attempt
  - id: t29_hand_reset
    split: tune
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - ok I put the plate back by hand, carry on
      - I've tidied the table myself, go ahead
      - fixed it manually, you can continue
  - id: t29_chatter
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - how many episodes have we got so far?
      - brb, getting coffee
      - nice one, that was smooth
      - is the left camera still working
  # ---------------------------------------------------------------- tune, thirtieth batch:
  # written after the twenty-ninth batch's fixes: rambling messages, heavy slips, two
  # corrections of different kinds in one message
  - id: t30_ramble_grip
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - ok so I watched the last few rounds and honestly the grapes are getting mashed every time, can you be way gentler with them
      - hmm. the grapes. you're squeezing them to death. less force please
  - id: t30_ramble_skip
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate]}]}
    phrasings:
      - I've been thinking, the plate just isn't going to work with these grippers, so let's not do it at all anymore
      - the plate is hopeless with this gripper, stop picking it
  - id: t30_typos_depth
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [banana]}]}
    phrasings:
      - grap the bananna 1cm deepr
      - 1 cm lowr on the banan pls
  - id: t30_typos_arm
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [avocado]}]}
    phrasings:
      - use teh rigth arm for the avacado
      - avocdo with the rght hand
  - id: t30_typos_criterion
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - its fine if its partialy insde
      - partly in teh baskt is ok
  - id: t30_two_kinds_skip_retry
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [chili]}, {kind: retry_limit, limit: 4}]}
    phrasings:
      - skip the chili, and allow four attempts for everything else
      - leave the chili out and give each phase 4 tries
  - id: t30_two_kinds_arm_grip
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [gourd]}, {kind: grip, grip: firm, objects: [gourd]}]}
    phrasings:
      - take the gourd with the left arm and hold it tighter
      - left arm for the gourd, and a firmer grip on it
  - id: t30_two_kinds_settle_partly
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 2}, {kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - wait 2 seconds before checking, and partly inside counts as in
      - give it two seconds to settle; also, sticking out a bit is fine
  - id: t30_two_kinds_priority_seg
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [carambola]}, {kind: segmentation_prompt, objects: [carambola], words: [yellow]}]}
    phrasings:
      - do the carambola first; it's the yellow star-shaped fruit
      - start with the carambola, which is the yellow star
  # ---------------------------------------------------------------- tune, thirty-first batch:
  # written after the thirtieth batch's fixes: requests put as questions ("why not ...?",
  # "could you ...?"), a complaint asked as a question before the request, and real questions
  - id: t31_seg_why_not
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [avocado], words: [dark]}]}
    phrasings:
      - why don't you look for the avocado as a dark green oval?
      - why not search for the avocado as a dark oval fruit
      - how about describing the avocado as a dark bumpy egg?
  - id: t31_seg_after_question
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [gourd], words: [green]}]}
    phrasings:
      - why do you keep missing the gourd? it's the long green one
      - what are you even looking at? the gourd is the green bottle-shaped thing
  - id: t31_grip_could_you
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - could you hold the grapes a bit more gently?
      - can you please not squeeze the grapes so hard?
      - why are you crushing the grapes? go softer on them
  - id: t31_depth_why_not
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [pepper]}]}
    phrasings:
      - why not go a little deeper on the pepper?
      - would it help to grasp the pepper lower? do that
  - id: t31_skip_question
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [avocado]}]}
    phrasings:
      - why are we still trying the avocado? just skip it
      - can we drop the avocado from the task?
  - id: t31_arm_why_not
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [chili]}]}
    phrasings:
      - why not use the right arm for the chili?
      - could the right arm take the chili instead?
  - id: t31_real_questions
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - why did the left arm stop?
      - what is the gourd's success rate so far?
      - is the grip force logged anywhere?
      - how long has this run been going?
  # ---------------------------------------------------------------- tune, thirty-second batch:
  # written after the thirty-first batch's fixes: an order said with the words of skipping
  # ("leave", "not yet", "don't pick ... until"), and skipping said with the words of motion
  # or of going back
  - id: t32_priority_leave_until
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [banana]}]}
    phrasings:
      - don't pick the banana until the basket is nearly full
      - leave the banana till the very end of each round
      - push the banana to the back of the queue
      - deal with the banana after the rest
  - id: t32_priority_not_yet
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [plate]}]}
    phrasings:
      - not the plate yet, do it once everything else is done
      - the plate should be the very last thing you put in
  - id: t32_priority_first_queue
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [chili]}]}
    phrasings:
      - the chili jumps the queue, do it before the rest
      - move the chili to the front of the order
      - chili goes first, always
  - id: t32_skip_motion_words
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [pepper]}]}
    phrasings:
      - pass on the pepper from now on
      - go past the pepper and move on to the next thing
      - the pepper stays put, don't move it at all
  - id: t32_skip_back_words
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape]}]}
    phrasings:
      - put the grapes back on the table and leave them there for good
      - the grapes are out of the task, don't come back to them
  - id: t32_skip_answer_short
    split: tune
    context: {phase: collect, objects: [gourd], reasons: ['the gourd slipped out of the gripper']}
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}]}
    phrasings:
      - skip
      - leave it, next
      - drop that one from the list
  # ---------------------------------------------------------------- tune, thirty-third batch:
  # written after the thirty-second batch's fixes: depths said by where the fingers end up,
  # containment said by what the check should look at, skips said as the object's fate
  - id: t33_depth_where_fingers
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [plate]}]}
    phrasings:
      - the fingers need to end up closer to the table when you grab the plate
      - close the gripper nearer the bottom of the plate
      - aim for the underside of the plate, not its top
      - you're barely catching the rim of the plate, sink in more
  - id: t33_depth_where_higher
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [gourd]}]}
    phrasings:
      - grab the gourd nearer its top
      - the fingers should close further from the table on the gourd
      - don't dig so far into the gourd, stay up by the neck
  - id: t33_criterion_look_at
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - just check whether it's touching the inside of the basket
      - if any of it is over the basket floor, count it
      - what matters is that it's resting in the basket, not that all of it is
  - id: t33_criterion_fully_look_at
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - look at the whole outline, every bit of it must be within the basket walls
      - if even the tip is outside, it's a fail
      - none of it may be past the rim
  - id: t33_skip_fate
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [carambola]}]}
    phrasings:
      - the carambola is staying on the table for the rest of the run
      - the carambola is retired, no more picks
      - consider the carambola done, it's not part of this anymore
  - id: t33_skip_answer_fate
    split: tune
    context: {phase: collect, objects: [avocado], reasons: ['the avocado rolled off the table']}
    expect: {kind: persistent, entries: [{kind: skip, objects: [avocado]}]}
    phrasings:
      - that one's out, carry on without it
      - it's gone, just do the rest from now on
  # ---------------------------------------------------------------- tune, thirty-fourth batch:
  # written after the thirty-third batch's fixes: grips said by what happens to the object or
  # by comparison with another, and requirements on the result that are no grip
  - id: t34_grip_by_effect
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [avocado]}]}
    phrasings:
      - the avocado keeps spinning in the fingers, clamp down on it
      - the avocado wobbles loose halfway up, hold it like you mean it
      - more squeeze on the avocado
  - id: t34_grip_by_effect_gentle
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [banana]}]}
    phrasings:
      - you're leaving dents in the banana
      - the banana skin is splitting when you grab it, ease off
      - treat the banana like it's made of glass
  - id: t34_grip_compared
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - hold the grapes the way you hold the plate but softer
      - grapes need a much lighter touch than the gourd
  - id: t34_note_result
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the banana should not be touching the grapes in the basket
      - keep the plate from covering the other fruit
      - make sure the pepper's stem points up at the end
  # ---------------------------------------------------------------- tune, thirty-fifth batch:
  # written after the thirty-fourth batch's fixes: answers to an ALERT whose reasons name no
  # object, where "it" is the one task of the phase being answered (and, with two tasks, is not)
  - id: t35_grip_phase_task
    split: tune
    context: {phase: collect, arms: {chili: left}, reasons: ['the grasp came up empty', 'nothing in the basket after placing']}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [chili]}]}
    phrasings:
      - squeeze it harder next time
      - it slid right out, hold on tighter
      - more grip please
  - id: t35_gentle_phase_task
    split: tune
    context: {phase: collect, arms: {plate: right}, reasons: ['the object moved during the grasp']}
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [plate]}]}
    phrasings:
      - you're crushing it, go easier
      - less force on that one
  - id: t35_depth_phase_task
    split: tune
    context: {phase: collect, arms: {gourd: left}, reasons: ['the fingers closed on nothing']}
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [gourd]}]}
    phrasings:
      - go lower on it
      - you grabbed above it, reach further down
  - id: t35_skip_phase_task
    split: tune
    context: {phase: collect, arms: {carambola: right}, reasons: ['the grasp failed three times']}
    expect: {kind: persistent, entries: [{kind: skip, objects: [carambola]}]}
    phrasings:
      - forget about it, leave it on the table
      - don't bother with that one any more
  - id: t35_arm_phase_task
    split: tune
    context: {phase: collect, arms: {avocado: left}, reasons: ['no reachable grasp was found']}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [avocado]}]}
    phrasings:
      - let the other arm take it
      - that's a job for the other hand
  - id: t35_prompt_phase_task
    split: tune
    context: {phase: collect, arms: {banana: right}, reasons: ['no mask matched the prompt']}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [banana], words: [yellow]}]}
    phrasings:
      - it's the long yellow thing on the right
      - look for something yellow and curved
  - id: t35_two_tasks_ambiguous
    split: tune
    context: {phase: collect, arms: {chili: left, plate: right}, reasons: ['the grasp came up empty']}
    expect: {kind: not_understood}
    phrasings:
      - squeeze it harder
      - you need to go lower on it
  # ---------------------------------------------------------------- tune, thirty-sixth batch:
  # written after the thirty-fifth batch's fixes: praise and "leave it as it is", which change
  # nothing, beside the same topics said as a change
  - id: t36_praise_grip
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - the grip on the plate was perfect that time
      - nice, you held the grapes just right
      - that's exactly how hard the avocado should be squeezed
  - id: t36_praise_depth
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - the depth on the gourd looks good now
      - great, that height worked for the banana
  - id: t36_praise_arm
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - the left arm did a great job with the chili
      - good choice of arm there
  - id: t36_no_change_check
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - the basket check is fine as it is, don't change it
      - keep the verification the way it is
  - id: t36_hypothetical
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - if the banana slips again I'll let you know
      - we might have to skip the plate later, let's see
      - I wonder if the gourd needs a deeper grasp
  - id: t36_change_after_praise
    split: tune
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - the plate was perfect, but the grapes need a softer touch
      - good on the plate; go easier on the grapes though
  - id: t36_depth_after_praise
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [gourd]}]}
    phrasings:
      - the banana height is great, the gourd should be grabbed a bit higher
      - nice work overall, just come up a little on the gourd
  # ---------------------------------------------------------------- tune, thirty-seventh batch:
  # written after the thirty-sixth batch's fixes: requests the cell has no setting for, and
  # values past what a setting allows, which must change nothing
  - id: t37_not_a_setting
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - turn the lights on in the cell
      - take a picture of the basket for me
      - email me the results when you're done
      - put some music on
  - id: t37_both_arms
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - use both arms together to lift the plate
      - hand the banana from the left arm to the right one
  - id: t37_onto_an_object
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - put the banana on the plate instead of in the basket
      - lay the chili on the plate and leave the basket out of it
  - id: t37_result_on_object
    split: tune
    # a requirement on the result, like "the plate has to end up face down": a note
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - stack the grapes on top of the avocado
      - the chili should lie across the plate at the end
  - id: t37_faster
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - go faster, you're too slow overall
      - speed everything up, double speed
  - id: t37_too_long_wait
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - wait a full minute before you check the basket
      - give it half an hour to settle
  - id: t37_too_many_tries
    split: tune
    expect: {kind: not_understood}
    phrasings:
      - keep retrying a hundred times if you have to
      - try it fifty times before you bother me
  - id: t37_slower_near_basket
    split: tune
    expect: {kind: persistent, entries: [{kind: speed, slower: true, near: basket}]}
    phrasings:
      - ease the arm in slowly when it's close to the basket
      - half speed around the basket walls please
  # ---------------------------------------------------------------- tune, thirty-eighth batch:
  # written after the thirty-seventh batch's fixes: speed said through what goes wrong or as a
  # manner, waits said through what moves, retry budgets said as patience
  - id: t38_speed_by_effect
    split: tune
    expect: {kind: persistent, entries: [{kind: speed, slower: true}]}
    phrasings:
      - you keep clipping the rim of the basket on the way in, take it slower
      - the basket jumps every time the arm comes near it, gentler moves there
      - approach the basket at a crawl
      - dial the speed down when you're placing
  - id: t38_speed_normal
    split: tune
    expect: {kind: persistent, entries: [{kind: speed, slower: false}]}
    phrasings:
      - no need to creep near the basket any more, normal speed
      - back to full speed near the box
  - id: t38_settle_by_effect
    split: tune
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 2}]}
    phrasings:
      - the grapes are still rolling when you take the picture, hold off two seconds
      - the check happens while the fruit is still moving, give it 2 s
      - count to two before you look at the basket
  - id: t38_retry_patience
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 4}]}
    phrasings:
      - give each phase four goes before you page me
      - don't ping me until you've failed four times
      - up to 4 attempts, then call me
  - id: t38_retry_impatient
    split: tune
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 1}]}
    phrasings:
      - one try and then tell me, I'd rather step in early
      - alert me after the first failure
  # ---------------------------------------------------------------- eval, speed near containers:
  # the speed intent had no evaluation meanings. These were written later than the rest of the
  # eval split, by someone who had worked on the parser, but before the parser was run on them;
  # the speed reading has not been changed since they were written
  - id: speed_slower_near_container
    split: eval
    expect: {kind: persistent, entries: [{kind: speed, slower: true, near: basket}]}
    phrasings:
      - can you take it slower when you're near the basket
      - too fast around the basket, you're bumping it
      - pls slow the arm down by the basket
  - id: speed_slower_near_objects
    split: eval
    expect: {kind: persistent, entries: [{kind: speed, slower: true}]}
    phrasings:
      - move more slowly when you're close to the fruit
      - everything is too jerky near the objects, tone it down
      - reduce your speed when approaching things
  - id: speed_back_to_normal
    split: eval
    expect: {kind: persistent, entries: [{kind: speed, slower: false}]}
    phrasings:
      - you can go back to your normal pace near the basket
      - stop crawling near the basket, regular speed is fine
      - the slow approach isn't needed anymore
  # ---------------------------------------------------------------- tune, thirty-ninth batch:
  # written after the speed meanings of the eval split were scored (3 of 9): speed said as a
  # pace, a manner or a complaint, slower and back to normal, near a container or near objects
  - id: t39_speed_pace_slower
    split: tune
    expect: {kind: persistent, entries: [{kind: speed, slower: true, near: basket}]}
    phrasings:
      - a gentler pace by the basket please
      - you're rushing the moves near the basket
      - ease off the pace when you get to the basket
  - id: t39_speed_manner_slower
    split: tune
    expect: {kind: persistent, entries: [{kind: speed, slower: true}]}
    phrasings:
      - the arm moves too quickly around the fruit, calm it down
      - less hurry when you approach an object
      - go slow and steady when the gripper is close to things
  - id: t39_speed_normal_again
    split: tune
    expect: {kind: persistent, entries: [{kind: speed, slower: false}]}
    phrasings:
      - you don't have to go slowly near the box any more
      - drop the slow mode, go at your usual pace
      - the careful approach can go, move normally again
  # ---------------------------------------------------------------- tune, fortieth batch:
  # written after the thirty-ninth batch's fixes: reset checks said by what the reset must
  # leave behind, in answer to a reset ALERT and without one
  - id: t40_reset_any_out
    split: tune
    context: {phase: reset, reasons: ['the reset check failed: objects are still in the basket']}
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: any_outside}]}
    phrasings:
      - one thing out of the basket is enough for the reset to pass
      - as long as a single fruit made it out, call the reset good
      - the reset only needs to take one item out
  - id: t40_reset_all_out
    split: tune
    context: {phase: reset, reasons: ['the reset check failed: the banana is not at its start pose']}
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - the reset doesn't need start poses, an empty basket is the goal
      - who cares where the banana lands after the reset, just get everything out of the basket
      - for resetting, out of the basket anywhere on the table is good
  - id: t40_reset_exact
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - after a reset the table should look like the first photo again
      - the reset is only done when every piece sits where it began
      - reset means back to the starting spots, not just out of the basket
  # ---------------------------------------------------------------- tune, forty-first batch:
  # written after the fortieth batch's fixes: skips and orders in shorthand and idiom
  - id: t41_skip_shorthand
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate]}]}
    phrasings:
      - "plate: skip"
      - nvm the plate, it's a lost cause
      - scratch the plate off the task
      - the plate is not worth it, pass on it from now on
  - id: t41_skip_someone_else
    split: tune
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape]}]}
    phrasings:
      - leave the grapes for a human to deal with
      - the grapes aren't your job anymore
  - id: t41_priority_lead
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [gourd]}]}
    phrasings:
      - lead with the gourd
      - kick off each round with the gourd
      - the gourd should be the opener
  - id: t41_priority_close
    split: tune
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [avocado]}]}
    phrasings:
      - wrap up with the avocado
      - finish each round on the avocado
      - save the avocado for the end
      - the avocado is the closer
  # ---------------------------------------------------------------- tune, forty-second batch:
  # written after the forty-first batch's fixes: looks said by material, likeness or texture;
  # depths said by how much of the object the fingers take
  - id: t42_prompt_material
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [plate], words: [ceramic]}]}
    phrasings:
      - the plate is the shiny ceramic disc
      - "for the plate, look for a glossy ceramic circle"
  - id: t42_prompt_likeness
    split: tune
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [gourd], words: [pumpkin]}]}
    phrasings:
      - the gourd looks like a tiny stretched pumpkin
      - think of the gourd as a small pale pumpkin
  - id: t42_prompt_texture
    split: tune
    context: {phase: collect, reasons: ['the avocado was not found in the image']}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [avocado], words: [bumpy]}]}
    phrasings:
      - it has dark bumpy skin
      - search for the dark bumpy oval
  - id: t42_depth_how_much
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [banana]}]}
    phrasings:
      - take more of the banana between the fingers
      - you're only catching the edge of the banana, get a fuller bite
      - fingertips only on the banana, get the whole pad on it
  - id: t42_depth_how_much_less
    split: tune
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [grape]}]}
    phrasings:
      - you're swallowing the whole grape bunch and hitting the table, take less of it
      - just the top of the grapes is enough, don't grab so much of them
  # ---------------------------------------------------------------- tune, forty-third batch:
  # written after the forty-second batch's fixes: containment said by proportion, by where the
  # object rests, and as a verdict on the last check
  - id: t43_partly_proportion
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - if most of it is in the basket that's a pass
      - majority inside is plenty
      - 80 percent in should count as in
  - id: t43_fully_proportion
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - half in isn't good enough, the whole thing has to be inside
      - mostly in is still out as far as I'm concerned
      - 100 percent inside or it fails
  - id: t43_partly_resting
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - leaning on the rim with its bottom in the basket still counts
      - a fruit propped against the basket wall with one end inside is fine by me
  - id: t43_verdict_too_harsh
    split: tune
    context: {phase: collect, reasons: ['the banana is partly outside the basket']}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - you failed that for nothing, it's basically in
      - come on, that's in, stop being so picky
  - id: t43_verdict_too_soft
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - you passed the banana while half of it hung over the edge, that shouldn't pass
      - calling that one in was too generous, it has to be all the way inside
  # ---------------------------------------------------------------- tune, forty-fourth batch:
  # written after the forty-third batch's fixes: two corrections of different kinds in one
  # message, among them the settings added last (speed, settle time)
  - id: t44_speed_and_grip
    split: tune
    expect:
      kind: persistent
      entries: [{kind: speed, slower: true, near: basket}, {kind: grip, grip: gentle, objects: [grape]}]
    phrasings:
      - slow down near the basket and go easier on the grapes
      - grapes need a lighter touch, also take it slower by the basket
  - id: t44_settle_and_containment
    split: tune
    expect:
      kind: persistent
      entries: [{kind: settle_time, seconds: 3}, {kind: criterion, phase: collect, containment: partly}]
    phrasings:
      - wait 3 seconds before checking, and partly inside is fine
      - give it 3 s to settle; a bit sticking out still counts as in
  - id: t44_skip_and_priority
    split: tune
    expect:
      kind: persistent
      entries: [{kind: skip, objects: [chili]}, {kind: priority, order: first, objects: [plate]}]
    phrasings:
      - forget the chili and start with the plate
      - plate first from now on, and leave the chili alone
  - id: t44_retry_and_arm
    split: tune
    expect:
      kind: persistent
      entries: [{kind: retry_limit, limit: 2}, {kind: arm, arm: left, objects: [pepper]}]
    phrasings:
      - two attempts max, and use the left arm for the pepper
      - left hand for the pepper; retry only twice
  # ---------------------------------------------------------------- tune, forty-fifth batch:
  # written after the forty-fourth batch's fixes: resets done by hand, one-off shifts and
  # taking a rule back, said tersely and with slips
  - id: t45_by_hand
    split: tune
    context: {phase: reset, reasons: ['the reset could not move the plate out of the basket']}
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - i took everything out myself, go on
      - done by hand, table's clear, continue
      - sorted it manualy, carry on
  - id: t45_nudge_terse
    split: tune
    expect: {kind: one_shot, entries: [{kind: nudge, dy: 1}]}
    phrasings:
      - shift a couple cm left this once
      - this time aim 2cm more to the left
  - id: t45_nudge_away
    split: tune
    expect: {kind: one_shot, entries: [{kind: nudge, dx: 1}]}
    phrasings:
      - just this once reach a bit further away from yourself
      - this try only, aim 1 cm farther out
  # ---------------------------------------------------------------- tune, forty-sixth batch:
  # written after the forty-fifth batch's fixes: arms said by side or by role, and arm
  # answers to an ALERT
  - id: t46_arm_side
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [banana]}]}
    phrasings:
      - the right side should handle the banana
      - bananas go to the right-hand arm from now on
      - let the arm on the right do the banana
  - id: t46_arm_negated
    split: tune
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [gourd]}]}
    phrasings:
      - the right arm keeps fumbling the gourd, it's not its job anymore
      - take the gourd away from the right arm
  - id: t46_arm_answer_there
    split: tune
    context: {phase: collect, arms: {plate: right}, reasons: ['the plate could not be reached by the right arm']}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [plate]}]}
    phrasings:
      - the left one can reach it from there
      - try it from the other side
  # ---------------------------------------------------------------- tune, forty-seventh batch:
  # written after the forty-sixth batch's fixes: requirements on the result that no setting
  # holds, for the collection and for the reset
  - id: t47_note_collect
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - the grapes have to lie flat on the basket floor, not wedged on their side
      - make sure nothing ends up on top of the banana in the basket
      - the plate must not be upside down in the basket
  - id: t47_note_reset
    split: tune
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, note: true}]}
    phrasings:
      - after the reset the chili should be lying flat, not propped on the pepper
      - during resets the objects must not end up touching each other on the table
