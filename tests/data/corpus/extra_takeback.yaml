meanings:
  - id: x3_tb_grip_banana_gentle_off
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [banana]}
      - {id: m2, kind: skip, objects: [grape]}
      - {id: m3, kind: speed, slower: true, near: basket}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "you can squeeze the banana normally again"
      - "bananas dont need the gentle grip anymore"
      - "ok drop the soft grip on the banana"
      - "normal grip for bananas again pls"
      - "forget what I said about being gentle with the banana"
      - "no more kid gloves for the banana, back to the usual grip"
      - "Please stop handling the banana so gently, the regular grip is fine."
      - "undo the gentle banana grip"
      - "banana: back to default grip"
      - "the gentle grip on the bananas can go, grab them like before"

  - id: x3_tb_grip_grape_gentle_off
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [grape]}
      - {id: m2, kind: arm, arm: left, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "no need to be gentle with the grapes any more"
      - "grapes can get the normal grip again"
      - "cancel the gentle grip for grapes"
      - "stop babying the grapes, regular grip"
      - "forget the soft touch on the grapes"
      - "go back to your usual grip on the grapes"
      - "the grape grip rule can go"
      - "you dont have to go light on the grapes now"
      - "Grapes are fine with the standard grip again, remove the gentle setting."
      - "undo gentle grapes"

  - id: x3_tb_grip_chili_firm_off
    memory:
      - {id: m1, kind: grip, grip: firm, objects: [chili]}
      - {id: m2, kind: priority, order: first, objects: [banana]}
      - {id: m3, kind: retry_limit, limit: 3}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "no need to squeeze the chilis so hard anymore"
      - "chili can go back to a normal grip"
      - "drop the firm grip on the chili"
      - "forget the tight grip for chilies"
      - "stop clamping down on the chili, usual grip is fine"
      - "undo the firm chili thing"
      - "the chili doesnt need the extra squeeze now"
      - "Please return to the default grip strength for the chili."
      - "regular grip on chillies again"
      - "loosen back up on the chili, the firm rule can go"

  - id: x3_tb_grip_gourd_firm_off
    memory:
      - {id: m1, kind: depth_offset, sign: 1, objects: [avocado]}
      - {id: m2, kind: grip, grip: firm, objects: [gourd]}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "the gourd doesnt need a firm grip anymore"
      - "back to normal grip on the gourd"
      - "cancel firm grip gourd"
      - "you can stop gripping the gourd so hard"
      - "remove the firm grip rule for the gourd"
      - "forget the strong grip on the gourd, default is fine"
      - "gourd: normal grip again"
      - "no more death grip on the gourd lol"
      - "I don't think the gourd needs the extra force any more, go back to how you usually hold it"
      - "drop the gourd firm grip"

  - id: x3_tb_arm_plate_left_off
    memory:
      - {id: m1, kind: arm, arm: left, objects: [plate]}
      - {id: m2, kind: grip, grip: gentle, objects: [banana]}
      - {id: m3, kind: settle_time, seconds: 2}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "the plate can go back to the right arm"
      - "you can use the right arm for the plate again"
      - "stop using the left arm for the plate"
      - "forget the left arm rule for the plate"
      - "plate doesnt have to be left arm anymore"
      - "undo the arm switch for the plate"
      - "plate back on the right arm pls"
      - "Let the right arm handle the plate again like it used to."
      - "drop left-arm-only for plates"
      - "no need to pick the plate with the left one now"

  - id: x3_tb_arm_pepper_right_off
    memory:
      - {id: m1, kind: arm, arm: right, objects: [pepper]}
      - {id: m2, kind: skip, objects: [chili]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "the pepper can go back to the left arm"
      - "left arm can take the pepper again"
      - "stop picking the pepper with the right arm"
      - "cancel the right arm rule for peppers"
      - "undo the pepper arm change"
      - "pepper doesnt need the right arm anymore"
      - "go back to the left hand for the pepper"
      - "forget what I said about the right arm and the pepper"
      - "Please return the pepper to the left arm."
      - "peppers: drop the right-arm thing"

  - id: x3_tb_arm_carambola_left_off
    memory:
      - {id: m1, kind: skip, objects: [grape]}
      - {id: m2, kind: arm, arm: left, objects: [carambola]}
      - {id: m3, kind: speed, slower: true}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "the star fruit doesnt need the left arm anymore"
      - "carambola can go back to the right arm"
      - "stop using the left arm for the star fruit"
      - "undo the left arm for carambolas"
      - "forget the arm rule for the star fruit"
      - "right arm can pick the carambola again"
      - "drop the starfruit arm thing"
      - "You can go back to the usual arm for the carambola."
      - "carambola left arm rule, cancel it"
      - "no more left arm for star fruits, back to right"

  - id: x3_tb_skip_grape_off
    memory:
      - {id: m1, kind: skip, objects: [grape]}
      - {id: m2, kind: grip, grip: gentle, objects: [banana]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "stop skipping the grapes"
      - "you can pick the grapes again"
      - "grapes are back on the list"
      - "dont skip grapes anymore"
      - "ok start collecting the grapes again"
      - "forget the grape skip"
      - "unskip grapes"
      - "Please include the grapes again from now on."
      - "the grapes dont need to be left out anymore"
      - "grapes back in, undo the skip"

  - id: x3_tb_skip_plate_off
    memory:
      - {id: m1, kind: retry_limit, limit: 4}
      - {id: m2, kind: skip, objects: [plate]}
      - {id: m3, kind: arm, arm: right, objects: [gourd]}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "go ahead and pick the plate again"
      - "stop leaving the plate on the table"
      - "plate is back in, dont skip it"
      - "undo skipping the plate"
      - "you can include the plate again"
      - "cancel the plate skip"
      - "No need to skip the plate anymore."
      - "plates: pick them up again"
      - "the plate should be collected again, forget the skip"
      - "ok the plate can go in the basket again"

  - id: x3_tb_skip_chili_pepper_off
    memory:
      - {id: m1, kind: skip, objects: [chili, pepper]}
      - {id: m2, kind: speed, slower: true, near: basket}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "you can pick up the chilis and peppers again"
      - "stop skipping the chili and the pepper"
      - "chilies and peppers are back on"
      - "undo the skip on the peppers and chilis"
      - "dont leave out the pepper and chili anymore"
      - "forget the skip rule for chili and pepper"
      - "Please start collecting the peppers and the chillies again."
      - "pepper + chili back in the basket pls"
      - "unskip chili and pepper"
      - "collect the chilis and peppers again like normal"

  - id: x3_tb_skip_avocado_off_two_skips
    memory:
      - {id: m1, kind: skip, objects: [avocado]}
      - {id: m2, kind: skip, objects: [grape]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "stop skipping the avocado"
      - "avocado is back on, keep skipping grapes though"
      - "you can pick the avocados again"
      - "undo the avocado skip"
      - "dont skip avocados anymore"
      - "avocado can go in the basket again"
      - "Please resume collecting the avocado."
      - "unskip the avocado, only the avocado"
      - "forget skipping avocados"
      - "the avocado doesnt need to be left out now"

  - id: x3_tb_settle_off
    memory:
      - {id: m1, kind: settle_time, seconds: 3}
      - {id: m2, kind: grip, grip: gentle, objects: [grape]}
      - {id: m3, kind: arm, arm: left, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget the pause before the check"
      - "no need to wait before checking anymore"
      - "drop the extra wait before the check"
      - "you can check right away again"
      - "stop pausing before you look"
      - "cancel the settle time"
      - "undo the 3 second wait"
      - "Please remove the delay before the check."
      - "no more waiting after the move, just check"
      - "get rid of the wait before checking"

  - id: x3_tb_speed_basket_off
    memory:
      - {id: m1, kind: speed, slower: true, near: basket}
      - {id: m2, kind: skip, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "no need to be slow near the basket any more"
      - "you can go normal speed near the basket again"
      - "stop slowing down by the basket"
      - "drop the slow mode near the basket"
      - "forget the basket slowdown"
      - "full speed near the basket is fine again"
      - "undo slow near basket"
      - "Please stop creeping around the basket, normal speed is fine."
      - "basket speed back to normal"
      - "the slowdown near the basket can go"

  - id: x3_tb_speed_general_off
    memory:
      - {id: m1, kind: speed, slower: true}
      - {id: m2, kind: grip, grip: firm, objects: [gourd]}
      - {id: m3, kind: retry_limit, limit: 2}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "you can go full speed again"
      - "no need to move slowly anymore"
      - "drop the slow mode"
      - "back to normal speed"
      - "stop going so slow"
      - "forget the slowdown"
      - "undo the speed thing"
      - "Please return to your regular speed."
      - "speed back up to normal pls"
      - "you dont have to be slow anymore"

  - id: x3_tb_speed_fruit_basket_off
    memory:
      - {id: m1, kind: speed, slower: true, near: fruit_basket}
      - {id: m2, kind: speed, slower: true, near: vegetable_basket}
      - {id: m3, kind: skip, objects: [carambola]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "no need to slow down near the fruit basket anymore"
      - "fruit basket: normal speed again"
      - "stop being slow by the fruit basket, keep it slow at the veg one"
      - "drop the slowdown near the fruit basket"
      - "you can go full speed near the fruit basket"
      - "undo slow near fruit basket"
      - "Please go back to normal speed around the fruit basket."
      - "forget the fruit basket slowdown, veggie basket stays slow"
      - "the fruit basket doesnt need the slow approach now"
      - "normal speed at the fruit bin again"

  - id: x3_tb_speed_both_baskets_off
    memory:
      - {id: m1, kind: speed, slower: true, near: fruit_basket}
      - {id: m2, kind: speed, slower: true, near: vegetable_basket}
      - {id: m3, kind: grip, grip: gentle, objects: [grape]}
    expect: {kind: take_back, deactivates: [m1, m2]}
    phrasings:
      - "no need to be slow near either basket anymore"
      - "drop the slowdown at both baskets"
      - "normal speed near the fruit basket and the veg basket again"
      - "stop slowing down by the baskets, both of them"
      - "undo both basket slowdowns"
      - "forget the slow approach for the two baskets"
      - "Please go back to normal speed near both baskets."
      - "full speed at both bins again"
      - "the baskets dont need slow mode anymore, either one"
      - "remove the slow rules for the fruit and vegetable baskets"

  - id: x3_tb_retry_limit_off
    memory:
      - {id: m1, kind: retry_limit, limit: 2}
      - {id: m2, kind: skip, objects: [grape]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "go back to the normal number of tries before alerting"
      - "forget the 2 tries rule"
      - "drop the retry limit"
      - "undo the try limit I set"
      - "use the default number of attempts again"
      - "cancel the retry change"
      - "Please go back to the standard retry count."
      - "retries back to default"
      - "no more alerting after 2 tries, do it like before"
      - "remove the limit on attempts I gave you"

  - id: x3_tb_retry_one_off
    memory:
      - {id: m1, kind: retry_limit, limit: 1}
      - {id: m2, kind: arm, arm: left, objects: [plate]}
      - {id: m3, kind: speed, slower: true, near: basket}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "you can stop alerting me after every single failure"
      - "no need to ping me on the first fail anymore"
      - "forget the alert-after-one-try rule"
      - "drop the one try limit"
      - "undo alerting me right away"
      - "go back to the usual number of tries before you alert"
      - "dont alert after the first failure anymore, default retries"
      - "Please stop calling me after one failed attempt; return to the normal retry count."
      - "retry limit of 1 can go"
      - "cancel the instant alert thing"

  - id: x3_tb_priority_plate_last_off
    memory:
      - {id: m1, kind: priority, order: last, objects: [plate]}
      - {id: m2, kind: grip, grip: gentle, objects: [grape]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "the plate doesnt have to be last anymore"
      - "stop leaving the plate for last"
      - "forget doing the plate last"
      - "drop the plate-last rule"
      - "plate can go in any order again"
      - "undo plate last"
      - "no need to save the plate for the end now"
      - "Please cancel the rule about picking the plate last."
      - "plate order back to normal"
      - "you dont need to wait until the end for the plate anymore"

  - id: x3_tb_priority_banana_first_off
    memory:
      - {id: m1, kind: priority, order: first, objects: [banana]}
      - {id: m2, kind: arm, arm: left, objects: [plate]}
      - {id: m3, kind: settle_time, seconds: 2}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "no need to do the banana first anymore"
      - "banana doesnt have to go first now"
      - "forget banana first"
      - "drop the rule about starting with the banana"
      - "undo the banana priority"
      - "stop picking the banana before everything else"
      - "normal order again, the banana doesnt need to lead"
      - "Please remove the banana-first ordering."
      - "banana first rule, cancel"
      - "you dont have to start with bananas anymore"

  - id: x3_tb_depth_avocado_deeper_off
    memory:
      - {id: m1, kind: depth_offset, sign: 1, objects: [avocado]}
      - {id: m2, kind: skip, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "stop going deeper on the avocado"
      - "avocado grasp depth back to normal"
      - "drop the deeper grab on the avocado"
      - "no need to go lower on the avocado now"
      - "forget the extra depth for avocados"
      - "undo the avocado depth change"
      - "grab the avocado at the usual height again"
      - "Please return to the standard grasp depth for the avocado."
      - "the avocado depth offset can go"
      - "dont reach so deep into the avocado anymore, like before is fine"

  - id: x3_tb_depth_gourd_higher_off
    memory:
      - {id: m1, kind: depth_offset, sign: -1, offset_m: 0.01, objects: [gourd]}
      - {id: m2, kind: grip, grip: gentle, objects: [banana]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "you can grab the gourd at the normal height again"
      - "stop grabbing the gourd higher up"
      - "forget the 1 cm higher thing on the gourd"
      - "drop the height offset for the gourd"
      - "gourd: no more shallow grab"
      - "undo grabbing the gourd higher"
      - "Please go back to the default grasp height on the gourd."
      - "no need to stay high on the gourd anymore"
      - "the gourd height adjustment can go"
      - "gourd grasp height back to normal"

  - id: x3_tb_seg_chili_off
    memory:
      - {id: m1, kind: segmentation_prompt, objects: [chili], words: [red, small]}
      - {id: m2, kind: speed, slower: true, near: basket}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "go back to the old description for the chili"
      - "forget what I said about how the chili looks"
      - "drop the small red chili prompt"
      - "stop looking for a small red thing, find the chili the normal way"
      - "undo the chili description change"
      - "use the default prompt for the chili again"
      - "Please remove the custom wording for the chili."
      - "the chili prompt can go back to normal"
      - "cancel the red chili description"
      - "no need to describe the chili specially anymore"

  - id: x3_tb_seg_carambola_off
    memory:
      - {id: m1, kind: segmentation_prompt, objects: [carambola], words: [yellow, star]}
      - {id: m2, kind: skip, objects: [grape]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "stop calling the carambola a yellow star"
      - "drop the star fruit description I gave"
      - "go back to the normal prompt for the star fruit"
      - "forget the yellow star wording"
      - "undo the carambola prompt change"
      - "Please restore the default description for the star fruit."
      - "the starfruit prompt can be default again"
      - "no more custom description for carambolas"
      - "cancel the yellow star prompt"
      - "find the star fruit with the usual description again"

  - id: x3_tb_reset_strict_again
    memory:
      - {id: m1, kind: criterion, phase: reset, reset_mode: all_outside}
      - {id: m2, kind: grip, grip: gentle, objects: [grape]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "the reset can be strict again"
      - "for the reset, objects need to go back to their exact spots again like before"
      - "forget the relaxed reset"
      - "drop the anywhere-on-the-table reset rule"
      - "undo the loose reset"
      - "reset check back to normal"
      - "Please go back to the standard reset check."
      - "no more 'just out of the basket' resets, original positions again"
      - "cancel the easy reset rule"
      - "the reset doesnt get to be sloppy anymore, back to exact"

  - id: x3_tb_reset_any_outside_off
    memory:
      - {id: m1, kind: criterion, phase: reset, reset_mode: any_outside}
      - {id: m2, kind: skip, objects: [plate]}
      - {id: m3, kind: retry_limit, limit: 3}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "drop the rule that one object out is enough for the reset"
      - "forget the one-thing-out reset"
      - "undo the reset shortcut where a single item out counts"
      - "the reset needs the normal check again, not just one object out"
      - "cancel the any-object-out reset rule"
      - "Please remove the reset rule that only needs one object out of the basket."
      - "reset: stop accepting just one thing outside"
      - "no more passing the reset with only one piece out"
      - "the one-out reset thing can go"
      - "go back to the default reset check instead of one object out"

  - id: x3_tb_containment_avocado_off
    memory:
      - {id: m1, kind: criterion, phase: collect, containment: partly, objects: [avocado]}
      - {id: m2, kind: arm, arm: left, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "drop the rule about the avocado sticking out"
      - "forget letting the avocado stick out"
      - "avocado sticking out is not ok anymore, undo that rule"
      - "undo the avocado overhang exception"
      - "cancel the partly-in rule for avocados"
      - "Please remove the exception that let the avocado hang over the edge."
      - "no more free pass for the avocado poking out"
      - "the avocado overhang rule can go"
      - "stop accepting the avocado half out, go back to the normal check"
      - "take back what I said about the avocado being allowed to stick out"

  - id: x3_tb_containment_all_partly_off
    memory:
      - {id: m1, kind: criterion, phase: collect, containment: partly}
      - {id: m2, kind: grip, grip: gentle, objects: [banana]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget the rule that stuff can stick out of the basket"
      - "drop the partly-inside rule"
      - "undo letting things hang over the edge"
      - "no more accepting half-in objects, back to the normal check"
      - "cancel the overhang rule"
      - "Please remove the rule allowing objects to stick out of the basket."
      - "things sticking out is no longer fine, take that rule back"
      - "the hanging over the edge exception can go"
      - "go back to the normal basket check, forget the sticking out thing"
      - "undo partly in"

  - id: x3_tb_sorting_gourd_off
    memory:
      - {id: m1, kind: criterion, phase: collect, assignments: {gourd: fruit_basket}}
      - {id: m2, kind: speed, slower: true, near: vegetable_basket}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "the gourd doesnt have to go in the fruit basket anymore"
      - "forget putting the gourd in the fruit basket"
      - "drop the gourd fruit basket rule"
      - "undo the gourd sorting change"
      - "stop sending the gourd to the fruit basket, sort it like normal"
      - "Please cancel the rule that puts the gourd with the fruit."
      - "gourd back to the normal sorting"
      - "gourd doesnt go with the fruit anymore, undo that"
      - "the gourd-in-fruit-basket thing can go"
      - "take back the gourd going in the fruit basket"

  - id: x3_tb_note_plate_face_down_off
    memory:
      - {id: m1, kind: criterion, phase: collect, note: true, objects: [plate]}
      - {id: m2, kind: skip, objects: [grape]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget about the plate needing to be face down"
      - "the plate doesnt have to be face down anymore"
      - "drop the face down rule"
      - "undo the plate face-down requirement"
      - "plate can land any way up again"
      - "no need for the plate to end up face down now"
      - "Please remove the requirement that the plate ends up face down."
      - "cancel the upside down plate thing"
      - "face down plate rule can go"
      - "stop insisting on the plate being face down"

  - id: x3_tb_pron_banana_grip
    context:
      phase: collect
      objects: [banana, grape, plate]
      reasons: ["the banana slipped out of the gripper"]
      arms: {banana: right, grape: right, plate: left}
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [banana]}
      - {id: m2, kind: grip, grip: gentle, objects: [grape]}
      - {id: m3, kind: priority, order: last, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "its slipping, grip it normally again"
      - "the gentle grip is too weak for that one, go back to the normal grip"
      - "forget the gentle grip on that one"
      - "normal grip for it again"
      - "it keeps sliding out, no more soft grip on it"
      - "undo the gentle setting for this one"
      - "Please go back to the regular grip strength for it."
      - "stop being gentle with it"
      - "that one needs its normal grip back"
      - "take the gentle grip off it"

  - id: x3_tb_pron_plate_arm
    context:
      phase: collect
      objects: [plate, banana, avocado]
      reasons: ["the left arm could not reach the plate"]
      arms: {plate: left, banana: right, avocado: right}
    memory:
      - {id: m1, kind: arm, arm: left, objects: [plate]}
      - {id: m2, kind: skip, objects: [grape]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "ok put it back on the right arm"
      - "left arm cant reach it, go back to the right one"
      - "forget the left arm rule for that one"
      - "undo the arm switch for it"
      - "let the right arm take it again"
      - "it can go back to the right arm"
      - "Please return that one to the right arm."
      - "stop using the left arm for it"
      - "back to right arm for this one"
      - "my bad, the left arm thing for it was a mistake, undo"

  - id: x3_tb_pron_gourd_depth
    context:
      phase: collect
      objects: [gourd, pepper, chili]
      reasons: ["the gripper closed above the gourd and missed it"]
    memory:
      - {id: m1, kind: depth_offset, sign: -1, objects: [gourd]}
      - {id: m2, kind: priority, order: last, objects: [chili]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "stop grabbing that one higher"
      - "you keep missing above it, undo the higher grab"
      - "forget the shallow grasp for it"
      - "go back to the normal grasp height for that one"
      - "the height offset on it was a bad idea, remove that"
      - "no more grabbing it high"
      - "Please undo the raised grasp on it."
      - "normal depth for it again"
      - "drop the height change for this one"
      - "take the offset off it"

  - id: x3_tb_pron_chili_seg
    context:
      phase: collect
      objects: [chili, pepper, banana]
      reasons: ["the chili was not found on the table"]
    memory:
      - {id: m1, kind: segmentation_prompt, objects: [chili], words: [green, small]}
      - {id: m2, kind: priority, order: last, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "the description i gave for it isnt working, go back to the default"
      - "forget the custom prompt for that one"
      - "undo the description change for it"
      - "use the normal name for it again"
      - "my wording isnt finding it, drop that prompt"
      - "Please restore the default prompt for that object."
      - "stop searching for a small green thing, use the usual prompt for it"
      - "cancel the prompt I made for it"
      - "back to the original description for this one"
      - "the green small wording for it can go"

  - id: x3_tb_pron_grape_grip_plural
    context:
      phase: collect
      objects: [grape, banana, avocado]
      reasons: ["the grapes fell out of the gripper on the way to the basket"]
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [grape]}
      - {id: m2, kind: arm, arm: right, objects: [banana]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "remove the gentle grip for them"
      - "they keep falling, grip them normally again"
      - "forget being gentle with those"
      - "undo the soft grip on them"
      - "normal grip for them again pls"
      - "Please stop handling them gently; the standard grip is fine."
      - "no more light touch on those"
      - "the gentle rule for them can go"
      - "take the soft grip off them"
      - "back to the usual grip on these"

  - id: x3_tb_reset_phase_check_strict
    context:
      phase: reset
      objects: [banana, grape, plate]
      reasons: ["the banana is still in the basket"]
    memory:
      - {id: m1, kind: criterion, phase: collect, containment: partly}
      - {id: m2, kind: criterion, phase: reset, reset_mode: all_outside}
      - {id: m3, kind: skip, objects: [avocado]}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "the check can be strict again"
      - "forget the loose check"
      - "undo the relaxed check, go back to normal"
      - "no more 'anywhere is fine', back to exact spots"
      - "drop the lenient check rule"
      - "Please go back to the standard check."
      - "the easy check can go"
      - "check back to normal"
      - "cancel the relaxed rule for the check"
      - "stop being lenient on the check"

  - id: x3_tb_grip_all_normal
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [banana]}
      - {id: m2, kind: grip, grip: gentle, objects: [grape]}
      - {id: m3, kind: arm, arm: left, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1, m2]}
    phrasings:
      - "you can grip everything normally again"
      - "drop both grip rules"
      - "normal grip on bananas and grapes again"
      - "forget all the gentle grip stuff"
      - "undo the gentle grips, both of them"
      - "Please return to the standard grip for all objects."
      - "no more gentle grips on anything"
      - "cancel the grip rules for the banana and the grape"
      - "grips back to default across the board"
      - "stop being gentle with the bananas and grapes"

  - id: x3_ask_grip_two
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [banana]}
      - {id: m2, kind: grip, grip: firm, objects: [gourd]}
      - {id: m3, kind: skip, objects: [plate]}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "forget the grip rule"
      - "undo the grip change"
      - "drop the grip setting"
      - "cancel the grip thing"
      - "take back the grip rule"
      - "Please remove the grip adjustment."
      - "grip rule can go"
      - "remove the grip override"
      - "undo my grip correction"
      - "get rid of the grip rule i made"

  - id: x3_ask_arm_two
    memory:
      - {id: m1, kind: arm, arm: left, objects: [plate]}
      - {id: m2, kind: arm, arm: right, objects: [pepper]}
      - {id: m3, kind: speed, slower: true, near: basket}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "undo the arm change"
      - "forget the arm rule"
      - "drop the arm switch"
      - "the arm rule can go"
      - "cancel the arm assignment i set"
      - "Please remove the arm override."
      - "take back the arm thing"
      - "remove the arm swap"
      - "scrap the arm rule"
      - "get rid of the arm setting"

  - id: x3_ask_skip_two
    memory:
      - {id: m1, kind: skip, objects: [grape]}
      - {id: m2, kind: skip, objects: [plate]}
      - {id: m3, kind: grip, grip: gentle, objects: [banana]}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "undo the skip"
      - "forget the skip rule"
      - "cancel the skip"
      - "drop the skip i set"
      - "Please remove the skip rule."
      - "the skip can go"
      - "take back the skip"
      - "scrap the skip rule"
      - "get rid of the skip"
      - "undo that skip rule of mine"

  - id: x3_ask_speed_two
    memory:
      - {id: m1, kind: speed, slower: true, near: basket}
      - {id: m2, kind: speed, slower: true}
      - {id: m3, kind: retry_limit, limit: 3}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "drop the slowdown rule"
      - "undo the speed change"
      - "forget the slow rule"
      - "cancel the speed rule"
      - "the slow-down thing can go"
      - "Please remove the speed adjustment."
      - "take back the speed rule"
      - "scrap the slow mode rule"
      - "get rid of the speed setting i made"
      - "undo the slowdown"

  - id: x3_ask_depth_two
    memory:
      - {id: m1, kind: depth_offset, sign: 1, objects: [avocado]}
      - {id: m2, kind: depth_offset, sign: -1, objects: [gourd]}
      - {id: m3, kind: arm, arm: left, objects: [plate]}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "forget the height adjustment"
      - "undo the depth change"
      - "drop the grasp depth rule"
      - "cancel the depth offset"
      - "the height offset can go"
      - "Please remove the grasp height correction."
      - "take back the depth thing"
      - "scrap the depth rule"
      - "get rid of the offset"
      - "undo the grasp height tweak"

  - id: x3_ask_priority_two
    memory:
      - {id: m1, kind: priority, order: first, objects: [banana]}
      - {id: m2, kind: priority, order: last, objects: [plate]}
      - {id: m3, kind: settle_time, seconds: 2}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "drop the order rule"
      - "forget the order rule i set"
      - "undo the priority change"
      - "cancel the order thing"
      - "the priority rule can go"
      - "Please remove the ordering rule."
      - "take back the order rule"
      - "scrap the priority"
      - "undo the pick order tweak"
      - "get rid of the order rule"

  - id: x3_ask_criterion_two
    memory:
      - {id: m1, kind: criterion, phase: reset, reset_mode: all_outside}
      - {id: m2, kind: criterion, phase: collect, containment: partly, objects: [avocado]}
      - {id: m3, kind: skip, objects: [grape]}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "forget the check rule"
      - "undo the check change"
      - "drop the relaxed check"
      - "the lenient check rule can go"
      - "cancel the check exception"
      - "Please remove the relaxed check rule."
      - "take back the check thing"
      - "make the check strict again"
      - "scrap the loose check"
      - "undo the check tweak"

  - id: x3_ask_seg_two
    memory:
      - {id: m1, kind: segmentation_prompt, objects: [chili], words: [red, small]}
      - {id: m2, kind: segmentation_prompt, objects: [pepper], words: [green, bell]}
      - {id: m3, kind: speed, slower: true, near: basket}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "go back to the old description"
      - "forget the prompt change"
      - "undo the custom description"
      - "drop the prompt i wrote"
      - "Please restore the default prompt."
      - "cancel the description rule"
      - "the custom prompt can go"
      - "take back the wording change"
      - "scrap the description tweak"
      - "undo the segmentation prompt"

  - id: x3_new_skip_plate_too
    memory:
      - {id: m1, kind: skip, objects: [grape]}
      - {id: m2, kind: speed, slower: true, near: basket}
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate]}]}
    phrasings:
      - "skip the plate too"
      - "also skip plates"
      - "leave the plate out as well"
      - "add the plate to the skip list"
      - "dont pick the plate either"
      - "plate too, skip it"
      - "Please skip the plate in addition to the grapes."
      - "and ignore the plate as well"
      - "skip plates also, keep skipping grapes"
      - "no plates either"

  - id: x3_new_grip_gentle_grape_too
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [banana]}
      - {id: m2, kind: speed, slower: true}
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - "be gentle with the grapes as well"
      - "grapes need the soft grip too"
      - "gentle grip on grapes also"
      - "same gentle grip for the grapes"
      - "go easy on the grapes too"
      - "Please use a gentle grip on the grapes as well."
      - "add grapes to the gentle grip"
      - "the grapes also get squished, lighter grip on those too"
      - "softer with grapes too pls"
      - "treat the grapes gently like the bananas"

  - id: x3_new_arm_left_gourd_too
    memory:
      - {id: m1, kind: arm, arm: left, objects: [plate]}
      - {id: m2, kind: grip, grip: gentle, objects: [banana]}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [gourd]}]}
    phrasings:
      - "use the left arm for the gourd too"
      - "gourd also goes with the left arm"
      - "left arm for gourds as well"
      - "same as the plate, left arm for the gourd"
      - "Please pick the gourd with the left arm as well."
      - "the left arm should take the gourd too"
      - "gourd -> left arm too"
      - "add the gourd to the left arm"
      - "left hand for the gourd also"
      - "let the left arm do the gourd too"

  - id: x3_new_retry_5
    memory:
      - {id: m1, kind: retry_limit, limit: 3}
      - {id: m2, kind: skip, objects: [plate]}
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 5}]}
    phrasings:
      - "allow 5 tries before alerting me"
      - "take five attempts before you alert"
      - "5 tries then alert"
      - "change the retry limit to 5"
      - "try five times before pinging me"
      - "Please make the retry limit five."
      - "up the tries to 5 before alerting"
      - "alert only after 5 failed tries"
      - "five attempts, then call me"
      - "up to 5 tries in total before the alert"

  - id: x3_new_settle_4
    memory:
      - {id: m1, kind: settle_time, seconds: 2}
      - {id: m2, kind: grip, grip: gentle, objects: [grape]}
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 4}]}
    phrasings:
      - "wait 4 seconds before checking instead"
      - "make the pause before the check 4 seconds"
      - "4 sec wait before you look"
      - "change the settle time to four seconds"
      - "Please wait four seconds after the motion before checking."
      - "longer pause, 4s"
      - "bump the wait before the check up to 4 seconds"
      - "wait 4s instead of 2 before checking"
      - "let things settle for 4 seconds before the check"
      - "4 second pause before checking pls"

  - id: x3_new_reset_any_outside
    memory:
      - {id: m1, kind: criterion, phase: reset, reset_mode: all_outside}
      - {id: m2, kind: skip, objects: [grape]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: any_outside}]}
    phrasings:
      - "for the reset one object being out is enough"
      - "reset passes if at least one thing is out of the basket"
      - "just one item out of the basket is fine for the reset"
      - "loosen the reset further, a single object out counts"
      - "Please accept the reset when at least one object is outside the basket."
      - "reset: one out is enough"
      - "dont need everything out for the reset, one is enough"
      - "if any object is out, the reset is good"
      - "the reset only needs one thing taken out"
      - "one object outside the basket = reset done"

  - id: x3_new_depth_gourd_higher
    memory:
      - {id: m1, kind: depth_offset, sign: 1, objects: [avocado]}
      - {id: m2, kind: skip, objects: [plate]}
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [gourd]}]}
    phrasings:
      - "go higher on the gourd"
      - "grab the gourd a bit higher"
      - "gourd: shallower grasp"
      - "aim higher on the gourds"
      - "Please grasp the gourd higher up."
      - "dont go so low on the gourd, grab it higher"
      - "for the gourd, grasp further up"
      - "higher grab on the gourd pls"
      - "the gourd needs a shallower grasp"
      - "raise the grasp point on the gourd"

  - id: x3_new_priority_banana_first
    memory:
      - {id: m1, kind: priority, order: last, objects: [plate]}
      - {id: m2, kind: arm, arm: left, objects: [plate]}
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [banana]}]}
    phrasings:
      - "do the banana first"
      - "banana first from now on"
      - "start with the bananas"
      - "pick the banana before anything else"
      - "Please always begin with the banana."
      - "bananas go first"
      - "put the banana at the front of the order"
      - "always grab the banana first"
      - "first the banana, then the rest"
      - "banana should be the first pick"

  - id: x3_new_seg_pepper
    memory:
      - {id: m1, kind: segmentation_prompt, objects: [chili], words: [red, small]}
      - {id: m2, kind: speed, slower: true, near: basket}
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [pepper], words: [green, bell]}]}
    phrasings:
      - "describe the pepper as a green bell pepper"
      - "call the pepper a green bell pepper when you look for it"
      - "the pepper is a green bell pepper, use that to find it"
      - "look for a green bell pepper when you want the pepper"
      - "Please change the pepper prompt to green bell pepper."
      - "pepper prompt: green bell pepper"
      - "search for the pepper as 'green bell pepper'"
      - "tell the detector the pepper is a green bell one"
      - "use green bell pepper as the description for peppers"
      - "find the pepper by calling it green bell pepper"

  - id: x3_new_containment_gourd_too
    memory:
      - {id: m1, kind: criterion, phase: collect, containment: partly, objects: [avocado]}
      - {id: m2, kind: grip, grip: gentle, objects: [banana]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [gourd]}]}
    phrasings:
      - "the gourd can stick out of the basket too"
      - "let the gourd hang over the edge as well"
      - "gourd partly in is fine too"
      - "same for the gourd, it can poke out"
      - "Please accept the gourd partly inside the basket as well."
      - "gourd sticking out is ok too"
      - "also fine if the gourd is half out"
      - "the gourd doesnt need to be fully in either"
      - "allow the gourd to overhang too"
      - "gourd can be partly in like the avocado"

  - id: x3_new_speed_everywhere
    memory:
      - {id: m1, kind: speed, slower: true, near: basket}
      - {id: m2, kind: skip, objects: [grape]}
    expect: {kind: persistent, entries: [{kind: speed, slower: true}]}
    phrasings:
      - "slow down everywhere, not just near the basket"
      - "go slow all the time"
      - "be slower in general too"
      - "slow the whole motion down, not only by the basket"
      - "Please move more slowly overall."
      - "slower everywhere pls"
      - "reduce speed for all moves"
      - "slow the whole way, not only at the basket"
      - "general slowdown please, not just at the basket"
      - "move slower overall as well"

  - id: x3_new_grip_firm_banana
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [banana]}
      - {id: m2, kind: skip, objects: [plate]}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [banana]}]}
    phrasings:
      - "actually the banana needs a firm grip"
      - "grip the banana firmly"
      - "bananas keep slipping, squeeze them harder than normal"
      - "firm grip on the banana please"
      - "hold the banana tight"
      - "Please use a firm grip for the banana."
      - "banana: firm"
      - "grab bananas hard, they slide out"
      - "tighter than usual on the banana"
      - "the banana wants a strong grip, not gentle"

  - id: x3_new_priority_plate_last
    memory:
      - {id: m1, kind: arm, arm: left, objects: [plate]}
      - {id: m2, kind: grip, grip: gentle, objects: [grape]}
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [plate]}]}
    phrasings:
      - "also pick the plate last"
      - "leave the plate for the end"
      - "plate goes last"
      - "do the plate after everything else"
      - "Please collect the plate last."
      - "save plates for last"
      - "the plate should be the final pick"
      - "plate at the end of the order"
      - "everything else first, then the plate"
      - "make the plate the last one"

  - id: x3_new_reset_phase_anywhere
    context:
      phase: reset
      objects: [banana, grape, plate]
      reasons: ["the grape is not back at its start position"]
    memory:
      - {id: m1, kind: skip, objects: [avocado]}
      - {id: m2, kind: speed, slower: true, near: basket}
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - "anywhere is fine"
      - "doesnt need to be in the exact spot, anywhere on the table works"
      - "any position on the table is ok"
      - "dont worry about exact spots"
      - "Please accept objects anywhere on the table."
      - "close enough, just out of the basket is fine"
      - "exact placement doesnt matter"
      - "positions dont matter, as long as everything is out"
      - "no need for exact positions"
      - "wherever on the table is fine"

  - id: x3_new_containment_pron_avocado
    context:
      phase: collect
      objects: [avocado, banana, grape]
      reasons: ["the avocado is sticking out of the basket"]
    memory:
      - {id: m1, kind: criterion, phase: reset, reset_mode: all_outside}
      - {id: m2, kind: grip, grip: gentle, objects: [grape]}
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [avocado]}]}
    phrasings:
      - "thats fine, it can stick out"
      - "let it hang over the edge"
      - "it sticking out is ok"
      - "partly in is fine for that one"
      - "Please accept it partly inside the basket."
      - "its fine if that one pokes out"
      - "dont worry about it sticking out, counts as in"
      - "that one can overhang"
      - "it doesnt need to be all the way in"
      - "half in is good enough for it"

  - id: x3_oneshot_arm_right_plate
    context:
      phase: collect
      objects: [plate, banana, avocado]
      reasons: ["the plate could not be grasped"]
      arms: {plate: left, banana: right, avocado: right}
    memory:
      - {id: m1, kind: arm, arm: left, objects: [plate]}
      - {id: m2, kind: skip, objects: [grape]}
    expect: {kind: one_shot, entries: [{kind: arm, arm: right, objects: [plate]}]}
    phrasings:
      - "use the right arm for it just this once"
      - "this time only, try it with the right arm"
      - "right arm for that one, only this round"
      - "just for now grab it with the right arm, keep the left arm rule after"
      - "one time: right arm for it"
      - "Please use the right arm for it on this attempt only."
      - "try the right arm on it this once"
      - "right arm this round for it, then back to left"
      - "only this time, pick it up with the right arm"
      - "this try, right arm on that one"

  - id: x3_nu_list_rules
    memory:
      - {id: m1, kind: skip, objects: [grape]}
      - {id: m2, kind: grip, grip: gentle, objects: [banana]}
      - {id: m3, kind: speed, slower: true, near: basket}
    expect: {kind: not_understood}
    phrasings:
      - "what rules do you have?"
      - "which rules are active right now"
      - "list my corrections"
      - "what have i told you so far"
      - "Can you show me the current rules?"
      - "what's in your memory"
      - "rules?"
      - "remind me what corrections are on"
      - "how many rules are active"
      - "what are you doing differently now"

  - id: x3_nu_plate_arm_q
    memory:
      - {id: m1, kind: arm, arm: left, objects: [plate]}
      - {id: m2, kind: skip, objects: [grape]}
    expect: {kind: not_understood}
    phrasings:
      - "which arm do you use for the plate?"
      - "is the plate still on the left arm?"
      - "what arm picks the plate now"
      - "plate = left arm still?"
      - "Which arm is handling the plate at the moment?"
      - "are you still using the left one for plates"
      - "did the arm rule for the plate stick?"
      - "left or right for the plate these days?"
      - "what hand goes to the plate"
      - "remind me which arm the plate uses"

  - id: x3_nu_skip_grape_q
    memory:
      - {id: m1, kind: skip, objects: [grape]}
      - {id: m2, kind: retry_limit, limit: 3}
    expect: {kind: not_understood}
    phrasings:
      - "are you still skipping the grapes?"
      - "grapes still skipped?"
      - "is the grape skip on"
      - "did you stop skipping the grapes or not"
      - "Are the grapes still excluded?"
      - "you are still leaving the grapes, right?"
      - "wait are grapes off the list"
      - "is the grape rule active"
      - "are grapes being picked now?"
      - "do you still ignore grapes"

  - id: x3_nu_retry_q
    memory:
      - {id: m1, kind: retry_limit, limit: 3}
      - {id: m2, kind: arm, arm: left, objects: [plate]}
    expect: {kind: not_understood}
    phrasings:
      - "how many tries do you get before alerting me?"
      - "whats the retry limit now"
      - "how many attempts before an alert"
      - "still 3 tries?"
      - "What is the current number of retries?"
      - "retry count?"
      - "how often do you try before pinging me"
      - "when do you alert me, after how many fails"
      - "did the 3 try limit save?"
      - "remind me the retry setting"

  - id: x3_nu_speed_q
    memory:
      - {id: m1, kind: speed, slower: true, near: basket}
      - {id: m2, kind: grip, grip: firm, objects: [gourd]}
    expect: {kind: not_understood}
    phrasings:
      - "why are you so slow near the basket?"
      - "is the basket slowdown still on?"
      - "are you slowing down by the basket on purpose"
      - "how slow are you going near the basket"
      - "Is that slow approach to the basket one of my rules?"
      - "wait why the slow mode at the basket"
      - "still slow at the basket?"
      - "who told you to slow down near the basket lol"
      - "did I set the basket slowdown?"
      - "what speed do you use near the basket"

  - id: x3_nu_thinking_rules
    memory:
      - {id: m1, kind: skip, objects: [grape]}
      - {id: m2, kind: grip, grip: gentle, objects: [banana]}
    expect: {kind: not_understood}
    phrasings:
      - "hmm maybe i'll drop the grape skip later, not sure yet"
      - "not sure if we should keep skipping grapes, let me think"
      - "thinking about whether the gentle banana grip is still needed"
      - "I might undo the grape skip at some point, dont change anything yet"
      - "leave everything as is for now, i'll decide about the grapes later"
      - "let me think about the skip rules before changing anything"
      - "hold on, considering removing the banana grip rule"
      - "maybe later we put grapes back, for now nothing"
      - "ill come back to the grape thing"
      - "dunno if the banana rule helps, ill check and get back to you"

  - id: x3_nu_praise_rules
    memory:
      - {id: m1, kind: speed, slower: true, near: basket}
      - {id: m2, kind: grip, grip: gentle, objects: [grape]}
    expect: {kind: not_understood}
    phrasings:
      - "the slowdown near the basket is working great"
      - "nice, the gentle grip on grapes did the trick"
      - "good job, grapes look perfect now"
      - "love the slow basket approach"
      - "Great, the grape grip change worked."
      - "perfect, nice work"
      - "yes!! no more squished grapes"
      - "thats much better near the basket"
      - "the rules are doing their job, thanks"
      - "smooth now, well done"

  - id: x3_nu_avocado_q
    memory:
      - {id: m1, kind: criterion, phase: collect, containment: partly, objects: [avocado]}
      - {id: m2, kind: depth_offset, sign: 1, objects: [avocado]}
    expect: {kind: not_understood}
    phrasings:
      - "what did i tell you about the avocado?"
      - "which avocado rules are on"
      - "is the avocado allowed to stick out right now?"
      - "how deep do you grab the avocado these days"
      - "What's the current setting for avocados?"
      - "avocado rules?"
      - "did i say something about the avocado depth"
      - "remind me the avocado stuff"
      - "do you still go deeper on avocados?"
      - "is the avocado overhang thing still active"

  - id: x3_nu_reset_q
    memory:
      - {id: m1, kind: criterion, phase: reset, reset_mode: all_outside}
      - {id: m2, kind: skip, objects: [plate]}
    expect: {kind: not_understood}
    phrasings:
      - "did the reset rule get removed?"
      - "is the relaxed reset still active"
      - "how strict is the reset now"
      - "what does the reset check look for at the moment?"
      - "reset still anywhere on the table?"
      - "Is the reset check using exact positions or not?"
      - "which reset rule is on"
      - "do i still have the loose reset"
      - "wait is the reset strict again?"
      - "what counts as a good reset right now"

  - id: x3_nu_rules_no_setting
    memory:
      - {id: m1, kind: skip, objects: [grape]}
      - {id: m2, kind: arm, arm: left, objects: [plate]}
    expect: {kind: not_understood}
    phrasings:
      - "save these rules for tomorrow too"
      - "keep my rules for the next session"
      - "make these corrections permanent for every day"
      - "export my rules to a file"
      - "Please email me a copy of the active rules."
      - "back up the rule list"
      - "store these for next week"
      - "remember this setup tomorrow too"
      - "send the rules to my laptop"
      - "can the rules carry over to the next shift"
