meanings:
  - id: x2_grip_firm_it_chili
    context: {phase: collect, objects: [chili, banana, grape], reasons: ["the chili slipped out of the gripper 3 times"], arms: {chili: left, banana: right, grape: left}}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [chili]}]}
    phrasings:
      - "hold it tighter"
      - "grip it harder pls"
      - "squeeze it more, it keeps slipping"
      - "firmer grip on that one"
      - "it needs a stronger grip"
      - "clamp down harder on it"
      - "Please grip it more firmly."
      - "tighter grip, it's not fragile"
      - "grab it harder from now on"
      - "hold that one firmer, dont be shy"

  - id: x2_grip_gentle_it_grape
    context: {phase: collect, objects: [grape, pepper, avocado], reasons: ["the grape was crushed by the gripper 2 times"], arms: {grape: right, pepper: left, avocado: right}}
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - "go easier on it"
      - "gentler with that one pls"
      - "you're squashing it, lighter grip"
      - "don't squeeze it so hard"
      - "softer grip on it"
      - "handle it more gently"
      - "be gentle with that one, it's delicate"
      - "ease off the grip on it"
      - "Please hold it more gently from now on."
      - "less force when you grab it"

  - id: x2_grip_firm_it_plate
    context: {phase: collect, objects: [plate, banana, carambola], reasons: ["the plate slid out of the fingers during the lift 3 times"], arms: {plate: right, banana: left, carambola: left}}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [plate]}]}
    phrasings:
      - "hold it firmer"
      - "it needs a tighter grip"
      - "grip that harder"
      - "squeeze it more so it doesn't slide"
      - "firm grip on it please"
      - "clamp it properly, it won't break"
      - "more grip force on that one"
      - "grab it tighter"
      - "hold on to it harder"
      - "Use a firmer grip on it."

  - id: x2_grip_gentle_it_carambola
    context: {phase: collect, objects: [carambola, gourd, grape], reasons: ["the carambola was dented by the gripper"], arms: {carambola: left, gourd: right, grape: right}}
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [carambola]}]}
    phrasings:
      - "be gentler with it"
      - "lighter touch on that one"
      - "softer grip pls it bruises"
      - "don't squeeze it that hard"
      - "easy on it, grip softer"
      - "go gentle on it from now on"
      - "hold it more softly"
      - "less squeeze on that one"
      - "you're denting it, grip it gently"
      - "Handle it with a gentle grip, please."

  - id: x2_grip_firm_them_banana_grape
    context: {phase: collect, objects: [banana, grape, pepper], reasons: ["the banana slipped out of the gripper 3 times", "the grape slipped out of the gripper 3 times"], arms: {banana: left, grape: right, pepper: left}}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [banana, grape]}]}
    phrasings:
      - "hold them tighter"
      - "grip both of them harder"
      - "firmer grip on those two"
      - "they both keep slipping, squeeze more"
      - "tighter on both"
      - "grab them more firmly pls"
      - "more grip force for both of them"
      - "hold those two harder"
      - "Please use a firm grip on both."
      - "clamp down on them, both of them"

  - id: x2_skip_it_gourd
    context: {phase: collect, objects: [gourd, avocado, plate], reasons: ["the gourd could not be grasped after 5 tries"], arms: {gourd: right, avocado: left, plate: right}}
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}]}
    phrasings:
      - "skip it"
      - "skip that one"
      - "just leave that one out"
      - "don't bother with it anymore"
      - "drop it from the list"
      - "stop trying to pick it, skip"
      - "ignore it and do the rest"
      - "Please skip that object from now on."
      - "leave it on the table, not worth it"
      - "leave it out"

  - id: x2_skip_it_avocado
    context: {phase: collect, objects: [avocado, banana, chili], reasons: ["the avocado rolled away during the grasp 4 times"], arms: {avocado: left, banana: right, chili: left}}
    expect: {kind: persistent, entries: [{kind: skip, objects: [avocado]}]}
    phrasings:
      - "skip that"
      - "just skip it"
      - "leave that one out"
      - "don't pick it anymore"
      - "no more attempts on it, skip it"
      - "give up on that one"
      - "pass on it"
      - "leave it on the table and carry on with the others"
      - "Skip it, please."
      - "don't bother with that one, do the others"

  - id: x2_skip_them_chili_pepper
    context: {phase: collect, objects: [banana, chili, pepper], reasons: ["the chili grasp missed 3 times", "the pepper grasp missed 3 times"], arms: {banana: left, chili: right, pepper: right}}
    expect: {kind: persistent, entries: [{kind: skip, objects: [chili, pepper]}]}
    phrasings:
      - "skip them"
      - "skip both"
      - "leave those two out"
      - "don't pick either of them"
      - "just do the rest, skip those"
      - "give up on both of them"
      - "no more tries on them, skip"
      - "leave them both on the table"
      - "Please skip both of those objects."
      - "drop those two from the task"

  - id: x2_arm_other_banana_to_right
    context: {phase: collect, objects: [banana, grape, plate], reasons: ["the banana grasp failed 3 times"], arms: {banana: left, grape: right, plate: left}}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [banana]}]}
    phrasings:
      - "use the other arm for it"
      - "give it to the other arm"
      - "try it with the other hand"
      - "other arm pls"
      - "switch arms for that one"
      - "let the other arm pick it from now on"
      - "wrong arm, use the other one"
      - "have the other gripper do it"
      - "Please switch to the other arm for it."
      - "swap arms on that one"

  - id: x2_arm_other_grape_to_left
    context: {phase: collect, objects: [grape, chili, avocado], reasons: ["the grape grasp failed 3 times"], arms: {grape: right, chili: left, avocado: right}}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [grape]}]}
    phrasings:
      - "other arm for it"
      - "let the other arm handle that one"
      - "use your other hand on it"
      - "it should be picked by the other arm"
      - "switch it to the other side"
      - "from now on the other arm takes it"
      - "give that one to the other gripper"
      - "Please assign it to the other arm."
      - "try the other arm on it, that one can't reach"
      - "hand it over to the other arm"

  - id: x2_arm_other_pepper_to_right
    context: {phase: collect, objects: [pepper, gourd, banana], reasons: ["the pepper could not be reached 3 times"], arms: {pepper: left, gourd: right, banana: right}}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [pepper]}]}
    phrasings:
      - "give it to the other arm"
      - "the other arm should do that one"
      - "use the other arm, it's closer"
      - "switch arms for it"
      - "other hand for it from now on"
      - "pick it with the opposite arm"
      - "let the other gripper grab it"
      - "Use the other arm for it, please."
      - "that one goes to the other arm"
      - "change arms on it"

  - id: x2_arm_other_chili_to_left
    context: {phase: collect, objects: [chili, carambola, plate], reasons: ["the chili grasp failed 4 times"], arms: {chili: right, carambola: left, plate: right}}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [chili]}]}
    phrasings:
      - "other arm"
      - "use the other arm on it"
      - "let the other one pick it up"
      - "switch it to the other hand"
      - "have the other arm take that one from now on"
      - "try the opposite arm for it"
      - "that arm isn't working, give it to the other"
      - "Please let the other arm pick it."
      - "move it over to the other arm"
      - "always use the other gripper for that one"

  - id: x2_arm_other_avocado_to_right
    context: {phase: collect, objects: [avocado, grape, pepper], reasons: ["the avocado slipped during the grasp 3 times"], arms: {avocado: left, grape: left, pepper: right}}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [avocado]}]}
    phrasings:
      - "give it to the other arm"
      - "other arm for that one pls"
      - "switch arms on it"
      - "the other hand should pick it"
      - "use the opposite arm for it"
      - "let the other gripper deal with it"
      - "Please pick it with the other arm from now on."
      - "swap it to the other arm"
      - "try it with the other arm instead"
      - "not that arm, the other one, for it"

  - id: x2_arm_other_gourd_to_left
    context: {phase: collect, objects: [gourd, banana, carambola], reasons: ["the gourd grasp failed 3 times"], arms: {gourd: right, banana: left, carambola: right}}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [gourd]}]}
    phrasings:
      - "use the other arm for it"
      - "other arm should grab that one"
      - "switch to the other hand for it"
      - "have the other arm pick it"
      - "give that one to the other side"
      - "let the opposite gripper take it"
      - "from here on the other arm does it"
      - "Please move it to the other arm."
      - "swap arms for it, that side can't get it"
      - "the other arm, for it"

  - id: x2_arm_other_carambola_to_right
    context: {phase: collect, objects: [carambola, chili, avocado], reasons: ["the carambola could not be reached 3 times"], arms: {carambola: left, chili: left, avocado: right}}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [carambola]}]}
    phrasings:
      - "give it to the other arm"
      - "let the other arm get it"
      - "switch hands for that one"
      - "other gripper for it"
      - "that one should be the other arm's job"
      - "use the opposite arm on it"
      - "Please have the other arm pick it."
      - "swap arms for it going forward"
      - "try the other arm with it"
      - "the other arm can reach it, use that"

  - id: x2_arm_other_plate_to_left
    context: {phase: collect, objects: [plate, grape, gourd], reasons: ["the plate grasp failed 3 times"], arms: {plate: right, grape: left, gourd: right}}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [plate]}]}
    phrasings:
      - "other arm for it"
      - "use the other arm"
      - "give that one to the other hand"
      - "let the other gripper pick it"
      - "switch arms on that one"
      - "the other arm should take it from now on"
      - "pick it with the opposite arm"
      - "Please use the other arm for it."
      - "swap it over to the other side arm"
      - "try the other arm for that"

  - id: x2_arm_other_once_chili_to_right
    context: {phase: collect, objects: [chili, banana, pepper], reasons: ["the chili grasp failed 3 times"], arms: {chili: left, banana: right, pepper: left}}
    expect: {kind: one_shot, entries: [{kind: arm, arm: right, objects: [chili]}]}
    phrasings:
      - "just this once use the other arm for it"
      - "try the other arm this time only"
      - "other arm for this try only"
      - "this time only, give it to the other hand"
      - "one time: switch arms on it"
      - "for this attempt only use the other gripper"
      - "let the other arm have a go at it, just this once"
      - "next try with the other arm, then back to normal"
      - "Only this time, pick it with the other arm."
      - "swap arms on it just for this round"

  - id: x2_arm_other_once_plate_to_right
    context: {phase: collect, objects: [plate, carambola, grape], reasons: ["the plate grasp failed 3 times"], arms: {plate: left, carambola: right, grape: right}}
    expect: {kind: one_shot, entries: [{kind: arm, arm: right, objects: [plate]}]}
    phrasings:
      - "other arm just this time"
      - "use the other arm for it, only this once"
      - "this round, let the other hand pick it"
      - "one-off: the other arm takes it"
      - "switch arms for this attempt only, then go back"
      - "try it once with the other gripper"
      - "Just for this try, use the other arm on it."
      - "for now only, other arm, don't keep it"
      - "give it to the other arm this one time"
      - "just once, the opposite arm"

  - id: x2_arm_other_once_grape_to_left
    context: {phase: collect, objects: [grape, avocado, gourd], reasons: ["the grape grasp failed 3 times"], arms: {grape: right, avocado: left, gourd: left}}
    expect: {kind: one_shot, entries: [{kind: arm, arm: left, objects: [grape]}]}
    phrasings:
      - "this time use the other arm for it"
      - "just once, other hand"
      - "try the other arm on it for this attempt only"
      - "one try with the other gripper, no need to remember it"
      - "only for this round: other arm"
      - "give it to the other arm this time, not forever"
      - "Please use the other arm for this attempt only."
      - "switch arms on it just this once"
      - "let the other arm try it one time"
      - "other arm for the next try only, then as before"
  - id: x2_reset_all_outside_anywhere
    context: {phase: reset, objects: [banana, grape, pepper], reasons: ["the reset check failed: the banana is 6 cm from where it started"]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - "anywhere is fine"
      - "anywhere on the table is fine"
      - "it doesn't have to be the exact spot, just out of the basket"
      - "as long as they're all out of the basket it's ok"
      - "doesn't matter where they end up, just not in the basket"
      - "exact position doesn't matter"
      - "no need to put them back exactly, on the table is enough"
      - "any spot on the table counts"
      - "Positions don't need to match; every item out of the basket is enough."
      - "good enough if everything's out of the basket"

  - id: x2_reset_any_outside
    context: {phase: reset, objects: [banana, grape, pepper], reasons: ["the reset check failed: the grape is still in the basket"]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: any_outside}]}
    phrasings:
      - "if at least one of them is out of the basket that's enough"
      - "one out of the basket is fine for the reset"
      - "doesn't need all of them out, one is enough"
      - "the reset passes as long as any one thing is out"
      - "just one object on the table is fine"
      - "it's ok if some stay in the basket, one out is enough"
      - "at least one out = reset ok"
      - "Count the reset as done once any object is out of the basket."
      - "don't need everything out, a single one will do"
      - "fine as long as one of them made it out of the basket"

  - id: x2_reset_exact_positions
    context: {phase: reset, objects: [pepper, avocado, carambola], reasons: ["the reset check failed: the pepper is still in the basket"]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - "and they need to go back exactly where they started"
      - "each one has to be back on its original spot"
      - "exact start positions or it doesn't count"
      - "out of the basket isn't enough, same spots as before"
      - "the reset only counts if everything is where it was at the start"
      - "exact positions please, not just anywhere"
      - "original spots only"
      - "Every object must return to its starting position."
      - "same place they started, not random spots"
      - "back to where they were, exactly"

  - id: x2_reset_note_plate_face_up
    context: {phase: reset, objects: [plate, banana, grape], reasons: ["the reset check failed: the plate is 5 cm from where it started"]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, note: true}]}
    phrasings:
      - "the plate has to be face up after the reset"
      - "make sure it ends up right side up"
      - "plate must lie face up on the table"
      - "also it needs to be face up, not flipped"
      - "it only counts if the plate is the right way up"
      - "face up! the plate can't be upside down"
      - "Reset is only ok when the plate lies face up."
      - "plate needs to sit on its bottom, not its top"
      - "the plate should never be upside down after a reset"
      - "check that it's facing up too"

  - id: x2_collect_note_plate_face_up
    context: {phase: collect, objects: [plate, banana, grape], reasons: ["the plate was judged not placed in the basket 3 times"]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - "it also has to end up face up in the basket"
      - "the plate must land right side up in the basket"
      - "make sure it's face up when it's in the basket"
      - "upside down in the basket doesn't count"
      - "plate in the basket, face up, that's the requirement"
      - "it only counts as placed if it's the right way up"
      - "Please also require the plate to lie face up in the basket."
      - "face up in the basket or it's a fail"
      - "the plate can't be flipped over in there"
      - "placed means face up, for the plate"

  - id: x2_reset_settle_3
    context: {phase: reset, objects: [carambola, grape, gourd], reasons: ["the reset check failed: the carambola was still rolling"]}
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 3}]}
    phrasings:
      - "wait 3 seconds before checking"
      - "give it 3 sec to settle before you look"
      - "let things settle for three seconds, then check"
      - "3s pause before the check pls"
      - "hold on 3 seconds after putting things back, then look"
      - "check after 3 seconds, not right away"
      - "Please wait three seconds before verifying the reset."
      - "it's still moving when you check, wait 3 secs"
      - "settle time 3 seconds"
      - "give the table three seconds before the camera looks"

  - id: x2_reset_settle_longer
    context: {phase: reset, objects: [grape, avocado, chili], reasons: ["the reset check failed: the grape was still rolling"]}
    expect: {kind: persistent, entries: [{kind: settle_time}]}
    phrasings:
      - "wait a bit longer before checking"
      - "let it settle first, then look"
      - "you're checking too early, give it a moment"
      - "pause before the reset check"
      - "give things time to stop rolling before you look"
      - "dont check right away, let it come to rest"
      - "Please wait a little longer before verifying."
      - "let the table settle before the check"
      - "check a bit later, stuff is still moving"
      - "a short wait before you look would help"

  - id: x2_collect_settle_2
    context: {phase: collect, objects: [avocado, banana, pepper], reasons: ["the avocado was still rocking in the basket when it was checked"]}
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 2}]}
    phrasings:
      - "wait 2 seconds before checking"
      - "give it two seconds to settle, then look"
      - "2 sec pause before the check"
      - "check two seconds after the drop, not instantly"
      - "let it settle for 2s first"
      - "you're looking too soon, wait two seconds"
      - "Please wait 2 seconds before verifying."
      - "two second settle time"
      - "hold 2 secs after release, then check"
      - "give the basket two seconds to stop moving before you look"

  - id: x2_physical_reset_by_hand
    context: {phase: reset, objects: [avocado, plate, banana], reasons: ["the reset check failed: the avocado is still in the basket"]}
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - "i took it out by hand"
      - "I put everything back myself"
      - "fixed it manually, carry on"
      - "moved it back onto the table myself"
      - "done, reset it by hand"
      - "I reset the scene by hand, you can continue"
      - "pulled it out of the basket myself, go on"
      - "sorted it physically, table's ready"
      - "put it back with my own hands, continue"
      - "Manual reset done."

  - id: x2_contain_partly_pepper
    context: {phase: collect, objects: [pepper, grape, chili], reasons: ["the pepper was judged partly outside the basket"]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [pepper]}]}
    phrasings:
      - "that counts"
      - "that's fine, it may stick out"
      - "partly in is ok for it"
      - "it can hang over the edge, still counts"
      - "it's in, count it"
      - "sticking out a bit is fine for that one"
      - "doesn't have to be all the way in"
      - "good enough if part of it is in the basket"
      - "Accept it when it is partly inside the basket."
      - "overhanging is ok for it"

  - id: x2_contain_partly_banana
    context: {phase: collect, objects: [banana, avocado, grape], reasons: ["the banana was judged partly outside the basket"]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [banana]}]}
    phrasings:
      - "that's ok, it counts"
      - "it's allowed to stick out"
      - "the end hanging over is fine"
      - "count that one, partly in is enough"
      - "it doesn't need to be fully inside"
      - "that's placed, it's just long"
      - "it may poke out of the basket"
      - "Please accept it even if part of it sticks out."
      - "half in is good for that one"
      - "a bit over the rim is fine for it"

  - id: x2_contain_partly_gourd
    context: {phase: collect, objects: [gourd, carambola, plate], reasons: ["the gourd was judged partly outside the basket"]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [gourd]}]}
    phrasings:
      - "that counts as in"
      - "it's fine if it sticks out"
      - "it's too big to fit fully, partly in is ok"
      - "accept it partly inside"
      - "let it hang over the side, still a success"
      - "that one doesn't have to be completely in"
      - "It may stick out of the basket; that still counts."
      - "over the edge is ok for that one"
      - "count it, part of it is in the basket"
      - "ok for it to poke out"

  - id: x2_contain_partly_plate
    context: {phase: collect, objects: [plate, banana, chili], reasons: ["the plate was judged partly outside the basket"]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [plate]}]}
    phrasings:
      - "that's fine, it counts"
      - "it can stick out, it's wider than the basket"
      - "partly inside is enough for it"
      - "the rim sticking out is ok"
      - "count it as placed even if it hangs over"
      - "doesn't need to be all the way in for that one"
      - "it may stick out"
      - "Accept that one when it's partly in the basket."
      - "that's a success, overhang is fine"
      - "half in the basket is good for it"

  - id: x2_contain_partly_carambola
    context: {phase: collect, objects: [carambola, grape, pepper], reasons: ["the carambola was judged partly outside the basket"]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [carambola]}]}
    phrasings:
      - "that counts"
      - "it's fine, a point sticking out is ok"
      - "partly in counts for it"
      - "it may stick out a bit"
      - "dont fail it for hanging over the edge"
      - "accept it even if it's not fully in"
      - "that one can stick out of the basket"
      - "It counts if part of it is inside."
      - "it's in enough, count it"
      - "overhang ok for that one"

  - id: x2_contain_partly_chili_sorting
    context: {phase: collect, objects: [chili, banana, grape], reasons: ["the chili was judged partly outside the vegetable basket"], containers: [fruit_basket, vegetable_basket]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [chili]}]}
    phrasings:
      - "that counts"
      - "it's fine, it can stick out"
      - "the stem hanging out is ok"
      - "partly in the vegetable basket is enough for it"
      - "count it, it's mostly in"
      - "it doesn't have to be fully inside"
      - "Please accept it when part of it is in the basket."
      - "that's good, sticking out is allowed for that one"
      - "accept it even if it hangs over the rim"
      - "it may poke out a bit"

  - id: x2_contain_partly_all_objects
    context: {phase: collect, objects: [grape, banana, avocado], reasons: ["the grape was judged partly outside the basket"]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - "partly in is fine for all of them"
      - "for every object, partly inside counts"
      - "anything partly in the basket counts, not just this one"
      - "doesn't matter which item, partly in is ok"
      - "all items may stick out a bit"
      - "relax the check for everything: partly in is enough"
      - "Any object that is partly inside should count."
      - "same for all objects, sticking out is fine"
      - "none of them need to be fully in"
      - "for all objects: as long as some of it is in the basket, it counts"
  - id: x2_seg_chili_small_red
    context: {phase: collect, objects: [chili, plate, banana], reasons: ["the chili was not found in the image"]}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [chili], words: [small, red]}]}
    phrasings:
      - "it's the small red curved one"
      - "look for a small red thing"
      - "small, red, skinny"
      - "the small red one, kind of bent"
      - "it's small and red"
      - "try 'small red curved object'"
      - "It's a small red item shaped like a hook."
      - "red and small, you can't miss it"
      - "search for small red"
      - "small red one with a stem"

  - id: x2_seg_carambola_yellow_star
    context: {phase: collect, objects: [carambola, grape, avocado], reasons: ["the carambola was not found in the image"]}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [carambola], words: [yellow, star]}]}
    phrasings:
      - "it's the yellow star shaped one"
      - "look for a yellow star"
      - "yellow, star shaped, ribbed"
      - "the yellow thing that looks like a star when you see it end on"
      - "star shape, yellow"
      - "call it a yellow star fruit"
      - "It is yellow and shaped like a star."
      - "yellow star-looking fruit, kinda waxy"
      - "try: yellow star"
      - "the star-shaped yellow one"

  - id: x2_seg_gourd_long_green
    context: {phase: collect, objects: [gourd, pepper, plate], reasons: ["the gourd was not found in the image"]}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [gourd], words: [long, green]}]}
    phrasings:
      - "it's the long green one"
      - "look for something long and green"
      - "long green thing with a bulge at one end"
      - "green and long, like a club"
      - "the long green vegetable"
      - "try 'long green bottle shape'"
      - "It is long, green and a bit curved."
      - "green, long, lying on its side"
      - "search long green"
      - "the long pale green one"

  - id: x2_seg_avocado_dark_bumpy
    context: {phase: collect, objects: [avocado, banana, carambola], reasons: ["the avocado was not found in the image"]}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [avocado], words: [dark, bumpy]}]}
    phrasings:
      - "it's the dark bumpy one"
      - "look for a dark, bumpy egg shape"
      - "dark green and bumpy"
      - "the bumpy dark thing"
      - "dark skin, bumpy, pear shaped"
      - "try 'dark bumpy oval'"
      - "It has dark, bumpy skin."
      - "bumpy and dark, almost black"
      - "search for dark bumpy"
      - "the dark one with the bumpy skin"

  - id: x2_seg_plate_white_round
    context: {phase: collect, objects: [plate, grape, gourd], reasons: ["the plate was not found in the image"]}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [plate], words: [white, round]}]}
    phrasings:
      - "it's the white round flat thing"
      - "look for something white and round"
      - "round white dish"
      - "the white round one, flat"
      - "white, round, thin"
      - "try 'white round disc'"
      - "It's a round white plate lying flat."
      - "round and white, hard to see on the light table maybe"
      - "search white round"
      - "the big round white one"

  - id: x2_seg_grape_purple
    context: {phase: collect, objects: [grape, chili, pepper], reasons: ["the grape was not found in the image"]}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [grape], words: [purple]}]}
    phrasings:
      - "it's the purple one"
      - "look for purple"
      - "small purple ball"
      - "the purple little round thing"
      - "purple, tiny, round"
      - "try 'purple berry'"
      - "It is a small purple sphere."
      - "dark purple one, next to the others"
      - "search for purple"
      - "the purple fruit"

  - id: x2_seg_pepper_big_yellow
    context: {phase: collect, objects: [pepper, carambola, banana], reasons: ["the pepper was not found in the image"]}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [pepper], words: [big, yellow]}]}
    phrasings:
      - "it's the big yellow one"
      - "look for a big yellow blob"
      - "big, yellow, shiny, lumpy"
      - "the big yellow bell shaped thing"
      - "yellow and big"
      - "try 'big yellow bell pepper'"
      - "It is big, yellow and glossy."
      - "big yellow veggie with a green stem"
      - "search big yellow"
      - "the big shiny yellow one"

  - id: x2_seg_banana_green
    context: {phase: collect, objects: [banana, grape, avocado], reasons: ["the banana was not found in the image"]}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [banana], words: [green]}]}
    phrasings:
      - "it's still green"
      - "look for a green curved one"
      - "it's an unripe green one"
      - "green, long, curved"
      - "the green banana-shaped thing"
      - "try 'green curved fruit'"
      - "It is green because it's not ripe yet."
      - "green one shaped like a crescent"
      - "search for green"
      - "its skin is green"

  - id: x2_nudge_left_grape
    context: {phase: collect, objects: [grape, banana, plate], reasons: ["the grape grasp missed 3 times"]}
    expect: {kind: one_shot, entries: [{kind: nudge, dy: 1, objects: [grape]}]}
    phrasings:
      - "this time a bit more to the left"
      - "a little left next try"
      - "go slightly to the robot's left this time"
      - "shift left a touch"
      - "aim a bit more left"
      - "move the grab point left a bit"
      - "try again but more to the left"
      - "left a hair"
      - "Next attempt, please move slightly to the left."
      - "you're too far right, go left a bit"

  - id: x2_nudge_right_chili
    context: {phase: collect, objects: [chili, avocado, gourd], reasons: ["the chili grasp missed 3 times"]}
    expect: {kind: one_shot, entries: [{kind: nudge, dy: -1, objects: [chili]}]}
    phrasings:
      - "a bit more to the right this time"
      - "little right"
      - "go right slightly"
      - "aim more to the robot's right"
      - "shift it a touch to the right"
      - "you're left of it, go right a bit"
      - "Next try, move a little to the right."
      - "more right pls"
      - "nudge right a bit on this attempt"
      - "try once more, a tad to the right"

  - id: x2_nudge_away_pepper
    context: {phase: collect, objects: [pepper, grape, carambola], reasons: ["the pepper grasp missed 3 times"]}
    expect: {kind: one_shot, entries: [{kind: nudge, dx: 1, objects: [pepper]}]}
    phrasings:
      - "a bit further away from the arms this time"
      - "go a little farther out"
      - "reach further, you're short of it"
      - "slightly further from the robot"
      - "aim a bit more away from you"
      - "you're grabbing too close, go further out"
      - "Next attempt, reach a little further away from the robot."
      - "further out a touch"
      - "a tad farther from the arms pls"
      - "extend a bit more this time, it's further away"

  - id: x2_nudge_closer_banana
    context: {phase: collect, objects: [banana, chili, plate], reasons: ["the banana grasp missed 3 times"]}
    expect: {kind: one_shot, entries: [{kind: nudge, dx: -1, objects: [banana]}]}
    phrasings:
      - "a bit closer to the robot this time"
      - "go slightly closer to the arms"
      - "you're overreaching, come back a bit"
      - "aim a little nearer to yourself"
      - "closer in a touch"
      - "Next try, grab a bit closer to the robot."
      - "less far, a little closer to you"
      - "pull back a tad toward the arms"
      - "it's nearer than you think, go closer"
      - "a hair closer to the arms pls"

  - id: x2_nudge_away_left_carambola
    context: {phase: collect, objects: [carambola, pepper, avocado], reasons: ["the carambola grasp missed 3 times"]}
    expect: {kind: one_shot, entries: [{kind: nudge, dx: 1, dy: 1, objects: [carambola]}]}
    phrasings:
      - "a bit further out and to the left this time"
      - "go left and a little further away"
      - "farther from the robot and slightly left"
      - "aim more left and further out"
      - "shift left a touch and reach further"
      - "Next attempt, move a little to the left and further from the arms."
      - "further out, more left"
      - "you're short and too far right, go out and left a bit"
      - "from the robot's side: further away and to the left"
      - "nudge it left and away from the arms"

  - id: x2_nudge_closer_right_avocado
    context: {phase: collect, objects: [avocado, grape, gourd], reasons: ["the avocado grasp missed 3 times"]}
    expect: {kind: one_shot, entries: [{kind: nudge, dx: -1, dy: -1, objects: [avocado]}]}
    phrasings:
      - "a bit closer and to the right this time"
      - "go right and a little closer to the arms"
      - "closer to the robot and slightly right"
      - "aim more right and nearer to you"
      - "you overshot, come back a bit and go right"
      - "Next try, move a little to the right and closer to the robot."
      - "closer in, more right"
      - "right a touch and pull back toward the arms"
      - "a tad nearer and a tad to the right"
      - "shift right and closer pls"

  - id: x2_nudge_away_right_plate
    context: {phase: collect, objects: [plate, banana, chili], reasons: ["the plate grasp missed 3 times"]}
    expect: {kind: one_shot, entries: [{kind: nudge, dx: 1, dy: -1, objects: [plate]}]}
    phrasings:
      - "a little further out and to the right this time"
      - "go right and further away from the arms"
      - "farther from the robot, slightly right"
      - "aim a bit more right and further out"
      - "reach further and shift right a touch"
      - "Next attempt, move slightly to the right and further from the robot."
      - "further out, more right"
      - "you're too close and too far left, go out and right a bit"
      - "a tad to the right and a tad further away"
      - "nudge right and away from the arms"

  - id: x2_depth_once_deeper_chili
    context: {phase: collect, objects: [chili, grape, pepper], reasons: ["the chili grasp closed above the chili 3 times"]}
    expect: {kind: one_shot, entries: [{kind: depth_offset, sign: 1, objects: [chili]}]}
    phrasings:
      - "this time go a bit lower"
      - "just this once grab deeper"
      - "lower on the next try"
      - "for this attempt go down a little more"
      - "one time, grip it lower"
      - "you're closing above it, go deeper this round"
      - "Only this time, please grasp a bit deeper."
      - "deeper for this try only"
      - "next attempt a touch lower, don't keep it"
      - "go down further this time"

  - id: x2_depth_once_higher_plate
    context: {phase: collect, objects: [plate, banana, avocado], reasons: ["the plate grasp hit the table 3 times"]}
    expect: {kind: one_shot, entries: [{kind: depth_offset, sign: -1, objects: [plate]}]}
    phrasings:
      - "this time grab a bit higher"
      - "just once, not so deep"
      - "higher on the next try"
      - "for this attempt stay a little higher"
      - "you're hitting the table, go shallower this round"
      - "one time, grip it higher"
      - "Only this time, please grasp a bit higher."
      - "less deep for this try only"
      - "next attempt a touch higher, then back to normal"
      - "don't go down as far this time"

  - id: x2_depth_once_deeper_1cm_gourd
    context: {phase: collect, objects: [gourd, carambola, grape], reasons: ["the gourd grasp closed above the gourd 3 times"]}
    expect: {kind: one_shot, entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [gourd]}]}
    phrasings:
      - "this time go 1 cm deeper"
      - "one centimeter lower, just this once"
      - "1cm deeper on the next try"
      - "for this attempt go down 10 mm more"
      - "a centimetre lower this round only"
      - "Only this time, grasp 1 cm deeper."
      - "deeper by 1 cm for this try"
      - "next try: 1 cm lower, don't store it"
      - "go 10mm further down this time"
      - "just once, 1 cm deeper"

  - id: x2_depth_persist_deeper_pepper
    context: {phase: collect, objects: [pepper, chili, banana], reasons: ["the pepper grasp closed above the pepper 3 times"]}
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [pepper]}]}
    phrasings:
      - "from now on grab it lower"
      - "always go deeper on it"
      - "every time, grasp it a bit deeper"
      - "go deeper on that one from here on"
      - "in future grip it lower"
      - "keep going deeper on it, not just once"
      - "Please always grasp it a little deeper."
      - "for good: lower grasp on that one"
      - "permanently go a bit lower with it"
      - "remember to grab it deeper every time"

  - id: x2_retry_limit_1
    context: {phase: collect, objects: [banana, grape, chili], reasons: ["the banana slipped out of the gripper 3 times"]}
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 1}]}
    phrasings:
      - "alert me after the first failure"
      - "next time ping me right after one fail"
      - "one try, then call me"
      - "don't retry, just alert me"
      - "stop after the first miss and tell me"
      - "ask me as soon as something fails once"
      - "Please alert me after a single failed attempt."
      - "1 attempt then alert"
      - "if anything fails once, tell me immediately"
      - "no second tries, ping me on the first failure"

  - id: x2_retry_limit_5
    context: {phase: collect, objects: [grape, pepper, plate], reasons: ["the grape grasp missed 2 times"]}
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 5}]}
    phrasings:
      - "try up to 5 times before you alert me"
      - "5 tries before pinging me"
      - "don't call me until you've tried five times"
      - "allow five attempts in total, then alert"
      - "only alert after the 5th failed try"
      - "Please make five attempts before raising an alert."
      - "5 attempts, then ask me"
      - "you can try 5 times on your own first"
      - "stop bugging me so early, five tries first"
      - "ping me after five failed attempts, not before"

  - id: x2_priority_last_it_gourd
    context: {phase: collect, objects: [gourd, banana, grape], reasons: ["the gourd grasp failed 3 times"]}
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [gourd]}]}
    phrasings:
      - "do that one last"
      - "leave it for the end"
      - "pick it last"
      - "do the others first, then it"
      - "save it for last"
      - "move it to the end of the list"
      - "Please handle it after all the others."
      - "that one goes last from now on"
      - "it last, everything else before"
      - "put it at the back of the queue"

  - id: x2_priority_first_it_banana
    context: {phase: collect, objects: [banana, avocado, gourd], reasons: ["the banana did not fit in the full basket 3 times"]}
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [banana]}]}
    phrasings:
      - "do it first, before the basket fills up"
      - "pick that one first"
      - "start with it"
      - "it goes first from now on"
      - "do that before the others"
      - "put it at the front of the queue"
      - "Please handle it before everything else."
      - "first thing: that one"
      - "move it to the top of the list"
      - "grab it first while there's room"
  - id: x2_takeback_gentle_it_grape
    context: {phase: collect, objects: [grape, chili, banana], reasons: ["the grape slipped out of the gripper 3 times"]}
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [grape]}
      - {id: m2, kind: skip, objects: [chili]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget the gentle grip on it"
      - "undo the gentle rule for that one"
      - "cancel what i said about going easy on it"
      - "ok scrap the soft grip for it"
      - "drop the gentle thing for that one"
      - "remove the gentle-grip rule for it"
      - "take back the go-gentle instruction for it"
      - "Please delete the gentle grip setting for it."
      - "never mind the gentle grip on it, my bad"
      - "the soft grip rule for it can go"

  - id: x2_takeback_arm_it_chili
    context: {phase: collect, objects: [chili, pepper, plate], reasons: ["the chili slipped out of the left gripper 3 times"], arms: {chili: left, pepper: right, plate: right}}
    memory:
      - {id: m1, kind: arm, arm: left, objects: [chili]}
      - {id: m2, kind: speed, slower: true, near: basket}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "undo the arm rule for it"
      - "forget what i said about which arm picks it"
      - "cancel the left arm thing for that one"
      - "remove the arm assignment for it"
      - "scrap the arm choice for it, that was a mistake"
      - "take back the arm instruction for that one"
      - "Please delete the arm rule I set for it."
      - "drop the left-arm rule for it"
      - "never mind the arm choice for it"
      - "the arm setting for it can go"

  - id: x2_takeback_depth_it_plate
    context: {phase: collect, objects: [plate, banana, grape], reasons: ["the plate grasp hit the table 3 times"]}
    memory:
      - {id: m1, kind: depth_offset, sign: 1, objects: [plate]}
      - {id: m2, kind: grip, grip: firm, objects: [banana]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "remove the deeper grasp rule for it"
      - "undo the go-deeper thing on that one"
      - "forget what i said about grabbing it lower"
      - "cancel the depth change for it"
      - "scrap the deeper setting for that one, it's hitting the table"
      - "take back the lower-grasp rule for it"
      - "Please delete the depth offset for it."
      - "drop the deeper grab on it"
      - "never mind the deeper grasp for it"
      - "that depth rule for it was wrong, remove it"

  - id: x2_takeback_gentle_ask
    context: {phase: collect, objects: [banana, grape, carambola], reasons: ["the banana slipped out of the gripper 3 times"]}
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [grape]}
      - {id: m2, kind: grip, grip: gentle, objects: [carambola]}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "forget the gentle grip rule"
      - "undo the gentle thing"
      - "cancel the soft grip rule"
      - "scrap the go-easy rule"
      - "remove the gentle grip setting"
      - "take back the gentle grip"
      - "Please delete the gentle grip rule."
      - "drop the gentle grip"
      - "never mind the gentle grip rule"
      - "that gentle grip rule can go"

  - id: x2_takeback_reset_mode
    context: {phase: reset, objects: [grape, banana, pepper], reasons: ["the reset failed 3 times: the basket was not emptied"]}
    memory:
      - {id: m1, kind: criterion, phase: reset, reset_mode: any_outside}
      - {id: m2, kind: settle_time, seconds: 2}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "undo what i said about one being out being enough"
      - "cancel the one-out-is-enough rule"
      - "forget the relaxed reset rule"
      - "scrap the at-least-one-out thing"
      - "take back the reset change about one object"
      - "Please remove the rule that one object out is enough."
      - "drop the any-one-out reset rule"
      - "never mind the one-out rule for the reset"
      - "that one-out-counts rule can go"
      - "remove the lenient reset check i added"

  - id: x2_takeback_containment_it_gourd
    context: {phase: collect, objects: [gourd, pepper, grape], reasons: ["the gourd fell out of the basket after it was judged placed"]}
    memory:
      - {id: m1, kind: criterion, phase: collect, containment: partly, objects: [gourd]}
      - {id: m2, kind: criterion, phase: collect, containment: partly, objects: [pepper]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "undo the sticking-out exception for it"
      - "cancel the partly-in rule for that one"
      - "forget what i said about it hanging over"
      - "remove the partly-inside rule for it"
      - "scrap the overhang allowance for that one"
      - "take back the partly-counts rule for it"
      - "Please delete the partial containment rule for it."
      - "drop the may-stick-out rule for that one"
      - "never mind the overhang exception for it"
      - "its partly-in rule can go"

  - id: x2_nu_question_collect
    context: {phase: collect, objects: [pepper, banana, grape], reasons: ["the pepper slipped out of the gripper 3 times"]}
    expect: {kind: not_understood}
    phrasings:
      - "why does it keep slipping?"
      - "what happened?"
      - "which arm was that?"
      - "is the gripper ok?"
      - "how many times did it try?"
      - "wait, was it the pepper or the banana?"
      - "What exactly went wrong?"
      - "did it drop it on the floor??"
      - "is it damaged?"
      - "how long has this been going on"

  - id: x2_nu_ok_ack
    context: {phase: collect, objects: [chili, avocado, plate], reasons: ["the chili grasp missed 3 times"]}
    expect: {kind: not_understood}
    phrasings:
      - "ok"
      - "k"
      - "got it"
      - "alright"
      - "ok thanks"
      - "noted"
      - "seen"
      - "okay okay"
      - "Understood."
      - "ack"

  - id: x2_nu_try_again
    context: {phase: collect, objects: [avocado, gourd, banana], reasons: ["the avocado grasp failed 3 times"]}
    expect: {kind: not_understood}
    phrasings:
      - "try again"
      - "go again"
      - "again"
      - "one more time"
      - "retry"
      - "just try again"
      - "Please try again."
      - "give it another go"
      - "again pls"
      - "keep going"

  - id: x2_nu_complaint
    context: {phase: collect, objects: [grape, carambola, pepper], reasons: ["the grape slipped out of the gripper 3 times"]}
    expect: {kind: not_understood}
    phrasings:
      - "ugh"
      - "seriously?"
      - "not again"
      - "come on robot"
      - "this thing is useless today"
      - "argh"
      - "for real??"
      - "jeez"
      - "This is getting ridiculous."
      - "sigh"

  - id: x2_nu_thinking_aloud
    context: {phase: collect, objects: [banana, plate, chili], reasons: ["the banana grasp failed 3 times"]}
    expect: {kind: not_understood}
    phrasings:
      - "hmm maybe the light is too dim"
      - "i wonder if the pads are worn"
      - "let me think"
      - "could be the table height..."
      - "probably the basket moved"
      - "not sure what to do here"
      - "Hmm, I wonder what is different today."
      - "maybe it's the camera angle, idk"
      - "weird, it worked yesterday"
      - "thinking..."

  - id: x2_nu_question_reset
    context: {phase: reset, objects: [banana, grape, pepper], reasons: ["the reset check failed: the banana is 6 cm from where it started"]}
    expect: {kind: not_understood}
    phrasings:
      - "what does the reset check look for?"
      - "did it put them back?"
      - "where is the banana supposed to go?"
      - "how far off is it?"
      - "is 6 cm a lot?"
      - "which one failed?"
      - "What counts as back in place?"
      - "wait what's the tolerance"
      - "hmm why is it off"
      - "is the camera seeing the whole table?"
