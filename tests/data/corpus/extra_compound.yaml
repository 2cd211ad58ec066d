meanings:
  - id: x1_gentle_grape_left_plate
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}, {kind: arm, arm: left, objects: [plate]}]}
    phrasings:
      - "softer grip on the grapes and use the left arm for the plate"
      - "grapes gentler; plate with left arm"
      - "pls be gentler w the grapes and do the plate with ur left arm"
      - "The grapes are getting squashed, so a gentler grip please. Also, the plate should be picked with the left arm from now on."
      - "left arm for the plate from now on, and handle the grapes more gently"
      - "grapes r getting mushed lighter grip and left arm on the plate ok"
      - "could you grip the grapes a bit more softly, and switch the plate over to the left arm please"
      - "lighter touch with grapes. plate = left arm."
      - "gentle on the grapes, left hand for the plate, ta"
      - "oh lovely, grape juice again. gentler grip on the grapes please, and the left arm takes the plate"

  - id: x1_deeper_banana_retry_4
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [banana]}, {kind: retry_limit, limit: 4}]}
    phrasings:
      - "grab the banana lower down and try 4 times before alerting me"
      - "go deeper on the banana, and 4 attempts max before you ping me"
      - "banana deeper; alert after 4 tries"
      - "ur grabbing the banana way too shallow go further down on the banana and give it 4 goes before u call me"
      - "Please grasp the banana deeper, and only alert me once 4 attempts have failed."
      - "banana needs a deeper grab. 4 tries then shout"
      - "the banana keeps slipping off the top, grab the banana deeper, and make it four tries before the alert"
      - "4 attempts before alerting, and grab the banan lower"
      - "deeper grasp on the banana pls and four tries before asking me"
      - "go lower into the banana when grasping, and I want four attempts before any alert"

  - id: x1_skip_gourd_first_plate
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}, {kind: priority, order: first, objects: [plate]}]}
    phrasings:
      - "skip the gourd and do the plate first"
      - "forget about the gourd entirely, plate goes first"
      - "dont bother with the gourd and start with the plate"
      - "gourd: skip. plate: first."
      - "Leave the gourd out altogether, and pick the plate before anything else."
      - "stop picking the gourd at all and plate first pls"
      - "plate first from now on and just skip the gourd"
      - "skp the gourd n do plate 1st"
      - "Could you please leave out the gourd and begin each round with the plate?"
      - "the gourd's a lost cause, leave the gourd out and grab the plate first"

  - id: x1_slow_all_settle_3
    expect: {kind: persistent, entries: [{kind: speed, slower: true}, {kind: settle_time, seconds: 3}]}
    phrasings:
      - "slow down a bit overall and wait 3 seconds before checking"
      - "move slower and give the scene 3 s to settle before you look"
      - "everything's too fast. slower moves, and a 3 second pause before the check"
      - "go slower pls and wait 3 secs b4 checking"
      - "Please reduce your speed and allow three seconds of settling before verifying."
      - "slower; 3s settle"
      - "ur rushing everything slow down and wait like 3 seconds before the camera checks"
      - "wait three seconds after moving before you check, and slow down in general"
      - "bit slower everywhere please, and let things settle for 3 seconds before the check"
      - "can u slow ur arms down and pause 3 sec before verifying"

  - id: x1_partly_banana_firm_pepper
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [banana]}, {kind: grip, grip: firm, objects: [pepper]}]}
    phrasings:
      - "the banana can hang over the edge of the basket, that's fine. and grip the pepper harder"
      - "banana sticking out is ok, counts as in. firmer grip on the pepper"
      - "its fine if the banana is only partly in the basket, but squeeze the pepper tighter"
      - "banana partly in = success. pepper firmer."
      - "Please accept the banana as placed even if part of the banana sticks out of the basket, and use a firmer grip on the pepper."
      - "the pepper keeps sliding out, grip the pepper harder; and a banana poking out over the rim still counts as in"
      - "grip the pepper tighter, and a banana half in the basket is good enough"
      - "firmer on the peper pls n the banana can stick out a bit thats fine"
      - "banana doesn't need to be fully inside the basket. pepper needs a stronger grip."
      - "honestly the banana hanging over the rim is fine, that counts as placed. and hold the pepper firmer"

  - id: x1_reset_anywhere_last_grape
    context:
      phase: reset
      objects: [grape, banana, plate]
      reasons: ["the banana was not back at its starting position"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}, {kind: priority, order: last, objects: [grape]}]}
    phrasings:
      - "anywhere is fine, and do the grapes last"
      - "doesnt need to be the exact spot, anywhere on the table is ok. grapes last"
      - "Positions don't matter as long as everything's out of the basket. Leave the grapes until last."
      - "anywhere on the table works. grapes at the end"
      - "no need for exact positions, just everything out of the basket onto the table. and the grapes should go last"
      - "anywhere is fine tbh, grapes last pls"
      - "stop being fussy about where things land, anywhere out of the basket is good. do grapes last"
      - "grapes last, and any spot on the table is fine for everything"
      - "exact position doesn't matter, all out of the basket is enough; grapes last."
      - "just get everything out of the basket, anywhere on the table, and leave the grapes for the end"

  - id: x1_firm_right_chili
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [chili]}, {kind: arm, arm: right, objects: [chili]}]}
    phrasings:
      - "grip the chili harder and use the right arm for the chili"
      - "chili: firmer grip, right arm"
      - "use the right arm on the chilli, with a tighter grip"
      - "the chili keeps slipping, do the chili with the right arm and a firmer grip"
      - "Please switch the chili to the right arm and grip the chili more firmly."
      - "right hand for the chilli and grab the chilli harder"
      - "chili w right arm + firmer grip"
      - "firm grip n right arm for the chili from now on"
      - "the chilli needs a stronger grip and the right arm should be the one picking the chilli"
      - "lol the chili escaped again. firmer grip and the right arm for the chili"

  - id: x1_higher_2cm_gentle_carambola
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.02, objects: [carambola]}, {kind: grip, grip: gentle, objects: [carambola]}]}
    phrasings:
      - "grab the star fruit 2 cm higher and more gently"
      - "carambola: 2cm shallower and softer grip"
      - "you're going too deep on the starfruit, come up 2 cm, and be gentler with the starfruit"
      - "Please grasp the carambola two centimetres higher, with a gentler grip."
      - "starfruit 2 cm higher, lighter grip"
      - "2cm less deep on the star fruit and dont squeeze the star fruit so hard"
      - "raise the grasp on the carambola by 2 cm and go easy on the grip"
      - "the star fruit's getting bruised. grip the star fruit softer and 2cm higher"
      - "star fruit gentler + grasp 2 cm higher"
      - "grasp the carambola 20 mm higher and more softly"

  - id: x1_retry_1_slow_basket
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 1}, {kind: speed, slower: true, near: basket}]}
    phrasings:
      - "alert me after the first failure, and slow down near the basket"
      - "no retries, ping me straight away when a pick fails. and go slower by the basket"
      - "one try then alert me; slower around the basket"
      - "Please call me after a single failed attempt, and reduce speed when approaching the basket."
      - "slow down by the basket and dont retry, just alert me"
      - "1 attempt max. slower near basket"
      - "go easy near the basket, speed wise, and tell me the moment something fails"
      - "the moment a pick fails, alert me. also slower moves near the basket"
      - "stop retrying stuff, flag me after the first miss, and slow down close to the basket"
      - "slower at the basket pls and alert on first fail"

  - id: x1_skip_avocado_retry_3
    expect: {kind: persistent, entries: [{kind: skip, objects: [avocado]}, {kind: retry_limit, limit: 3}]}
    phrasings:
      - "skip the avocado and give up after 3 tries"
      - "leave the avocado out, and alert me after three attempts"
      - "avocado: skip. tries before alert: 3"
      - "dont pick the avo anymore and 3 goes max b4 calling me"
      - "Please skip the avocado from now on, and make it three attempts before you alert me."
      - "3 tries then ping me, and forget about the avocado"
      - "no more avocado picks. and three attempts then alert"
      - "skp avocado, 3 tries"
      - "the avocado isn't worth it, leave the avocado out. three tries per pick before you call me"
      - "ignore the avocado and let me know after 3 failed tries"

  - id: x1_first_grape_last_plate
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [grape]}, {kind: priority, order: last, objects: [plate]}]}
    phrasings:
      - "do the grapes first and the plate last"
      - "grapes first, plate last"
      - "start with the grapes and leave the plate till the end"
      - "Please pick the grapes before everything else and the plate after everything else."
      - "plate at the end, grapes at the start"
      - "grapes 1st plate last pls"
      - "order: grapes first, plate last"
      - "can u always begin with the grapes and finish with the plate"
      - "the plate should be last and the grapes first"
      - "get the grapes done first, plate goes last"

  - id: x1_fully_gentle_all
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}, {kind: grip, grip: gentle}]}
    phrasings:
      - "everything has to be fully inside the basket, and grip everything more gently"
      - "only count an object as placed when it's completely in the basket. and softer grip on all objects"
      - "fully inside or it doesn't count. gentler grips across the board"
      - "Please require every object to be entirely within the basket, and use a gentle grip for all objects."
      - "nothing hanging over the edge counts, all must be fully in. and be gentle with everything"
      - "gentle grip on everything + fully in basket only"
      - "stop counting half-in stuff as success, has to be all the way in. also lighter grip on all items"
      - "fully contained only; gentle grip everywhere"
      - "be gentler with all the objects and make sure everything is entirely inside the basket before calling it done"
      - "soft grip for everything pls, and things only count when they're completely in the basket"

  - id: x1_settle_longer_retry_5
    expect: {kind: persistent, entries: [{kind: settle_time}, {kind: retry_limit, limit: 5}]}
    phrasings:
      - "wait a bit longer before checking, and try 5 times before alerting"
      - "give the scene a moment to settle before you look, and 5 attempts before calling me"
      - "let things settle longer before the check; 5 tries max"
      - "Please allow more settling time before verifying, and only alert me after five failed attempts."
      - "5 goes then alert, and pause longer b4 checking"
      - "ur checking too quickly, stuff is still rolling. wait longer. and make it five tries"
      - "longer settle time. 5 tries."
      - "five attempts before you ping me, and dont check the instant you let go, wait a bit"
      - "hold on a little before verifying and try five times in total"
      - "let the scene calm down before checking pls, 5 tries before alert"

  - id: x1_left_banana_right_pepper
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [banana]}, {kind: arm, arm: right, objects: [pepper]}]}
    phrasings:
      - "use the left arm for the banana and the right arm for the pepper"
      - "banana left arm, pepper right arm"
      - "left hand on the banana, right hand on the pepper"
      - "Please assign the banana to the left arm and the pepper to the right arm."
      - "pepper with the right, banana with the left"
      - "swap so the banana is done by the left arm and the pepper by the right"
      - "banana=left, pepper=right"
      - "lefty for the banana, righty for the pepper pls"
      - "do the banana with ur left arm n the pepper with ur right"
      - "the right arm should pick the pepper and the left arm the banana"

  - id: x1_normal_speed_first_gourd
    expect: {kind: persistent, entries: [{kind: speed, slower: false}, {kind: priority, order: first, objects: [gourd]}]}
    phrasings:
      - "you can go back to normal speed, and do the gourd first"
      - "normal speed again pls, gourd first"
      - "stop crawling, regular speed is fine. start with the gourd"
      - "Please return to your normal speed and pick the gourd before the others."
      - "gourd first; speed back to normal"
      - "u can speed back up to normal now. and gourd goes first"
      - "no need to go slow anymore, and begin with the gourd"
      - "back to usual speed and the gourd first"
      - "gourd at the start of each round, and return to normal speed"
      - "ok the slow mode isn't needed, normal speed. gourd first please"

  - id: x1_firm_gourd_pepper_skip_chili
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [gourd, pepper]}, {kind: skip, objects: [chili]}]}
    phrasings:
      - "grip the gourd and the pepper harder, and skip the chili"
      - "firmer on the gourd and pepper; skip chili"
      - "skip the chili altogether, and squeeze the gourd and pepper tighter"
      - "Please use a firmer grip on both the gourd and the pepper, and leave out the chili."
      - "gourd + pepper firmer grip, chili skip"
      - "dont pick the chili, and hold the pepper and gourd more firmly"
      - "the gourd and pepper keep dropping so grip the gourd and pepper harder and forget the chili"
      - "tighter grip for gourd n pepper pls, leave chilli out"
      - "chili: skip. gourd, pepper: firm grip."
      - "stop picking the chilli and give the gourd and the pepper a firmer grip"

  - id: x1_deeper_1cm_left_pepper
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [pepper]}, {kind: arm, arm: left, objects: [pepper]}]}
    phrasings:
      - "grab the pepper 1 cm deeper and use the left arm for the pepper"
      - "pepper: 1cm lower, left arm"
      - "use the left arm on the pepper and go 1 cm deeper on the pepper"
      - "Please grasp the pepper one centimetre deeper, using the left arm."
      - "pepper w left arm, 1 cm deeper"
      - "1cm further down on the pepper n do the pepper with the left"
      - "left hand for the pepper and a centimetre lower on the pepper grasp"
      - "the pepper grab is too high, drop the grasp 1 cm, and switch the pepper to the left arm"
      - "peper 1 cm deeper + left arm pls"
      - "go 10 mm deeper on the pepper and do the pepper with the left arm"

  - id: x1_gentle_grape_last_plate_retry_3
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}, {kind: priority, order: last, objects: [plate]}, {kind: retry_limit, limit: 3}]}
    phrasings:
      - "gentler on the grapes, plate last, and alert me after 3 tries"
      - "grapes gentler; plate last; 3 tries"
      - "softer grip on the grapes, do the plate at the end, and give up after three attempts"
      - "Please handle the grapes more gently, pick the plate last, and alert me after three failed attempts."
      - "3 attempts then ping me, plate last, and go easy on the grapes"
      - "grapes r squished again lighter grip pls also plate last and 3 goes max"
      - "plate goes last. grapes need a softer touch. three tries before you call me."
      - "be gentle w grapes, leave plate for last, 3 tries b4 alert"
      - "gentle grip for grapes, plate at the end of the round, three attempts max"
      - "ok three things: grapes softer, plate last, alert after 3 tries"

  - id: x1_skip_carambola_slow_basket_settle_2
    expect: {kind: persistent, entries: [{kind: skip, objects: [carambola]}, {kind: speed, slower: true, near: basket}, {kind: settle_time, seconds: 2}]}
    phrasings:
      - "skip the star fruit, slow down near the basket, and wait 2 seconds before checking"
      - "star fruit skip; slower at basket; 2s settle"
      - "leave the carambola out, go slower around the basket and give it 2 seconds before you look"
      - "Please skip the carambola, reduce speed near the basket, and wait two seconds before verifying."
      - "no more starfruit. slower by the basket. 2 sec wait before check."
      - "wait 2 s before checking, slower near the basket, and dont pick the star fruit at all"
      - "skip carambola pls + slow near basket + 2 second pause b4 verify"
      - "forget the starfruit, move slower near the basket, and pause two seconds before the camera checks"
      - "3 changes: skip star fruit, slower near basket, 2 secs settle"
      - "starfruit skip, basket slower, wait 2 seconds then check"

  - id: x1_right_deeper_firm_avocado
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [avocado]}, {kind: depth_offset, sign: 1, objects: [avocado]}, {kind: grip, grip: firm, objects: [avocado]}]}
    phrasings:
      - "for the avocado use the right arm, grab deeper and grip harder"
      - "avocado: right arm, deeper, firmer"
      - "do the avo with the right arm, go lower into the avo and squeeze the avo a bit more"
      - "Please pick the avocado with the right arm, using a deeper and firmer grasp."
      - "right arm on the avocado with a deeper, firmer grab"
      - "avocado keeps slipping: switch the avocado to the right arm, deeper grasp, tighter grip"
      - "avocado = right arm + deeper + firm grip"
      - "deeper and firmer on the avocado, and the right arm should do the avocado"
      - "use ur right for the avocado n grab the avocado lower and harder"
      - "the avocado needs the right arm, a deeper grasp and a stronger grip"
  - id: x1_sort_avocado_fruit_gentle_grape
    context:
      phase: collect
      objects: [avocado, grape, pepper]
      reasons: ["the avocado was put in the vegetable basket"]
      containers: [fruit_basket, vegetable_basket]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {avocado: fruit_basket}}, {kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - "the avocado goes in the fruit basket, and be gentler with the grapes"
      - "avocado belongs in the fruit basket not the veg one. softer grip on grapes"
      - "avocado -> fruit basket; grapes gentler"
      - "Please put the avocado in the fruit basket, and handle the grapes more gently."
      - "the avo is a fruit, fruit basket please. also lighter on the grapes"
      - "grapes need a softer grip and the avocado should end up in the fruit basket"
      - "put avocado in fruit basket n go easy w grapes"
      - "wrong basket for the avocado, the fruit basket is where the avocado goes. and the grapes are getting crushed, gentler"
      - "fruit basket for the avocado, gentle grip for grapes"
      - "the avocado counts as fruit so it goes in the fruit basket; grapes softer pls"

  - id: x1_seg_yellow_gentle_carambola
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [carambola], words: [yellow]}, {kind: grip, grip: gentle, objects: [carambola]}]}
    phrasings:
      - "the star fruit is the yellow star-shaped one, and grip the star fruit gently"
      - "look for the yellow one with ridges, that's the carambola. softer grip on the carambola too"
      - "carambola = the yellow star-shaped fruit. go gentle on the carambola"
      - "Please detect the carambola as the yellow, star-shaped fruit, and grip the carambola more gently."
      - "starfruit is the yellow star shaped thing; also grip the starfruit lighter"
      - "ur picking the wrong thing, the star fruit is the yellow one. and be gentle with the star fruit"
      - "the carambola's the yellow ridged fruit, gentler grip on the carambola please"
      - "star fruit: yellow, star shaped. star fruit grip: gentle"
      - "to find the star fruit look for yellow with five ridges; handle the star fruit softly"
      - "the yellow star-shaped fruit is the carambola, and don't squeeze the carambola so hard"

  - id: x1_note_plate_flat_slow_basket
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}, {kind: speed, slower: true, near: basket}]}
    phrasings:
      - "the plate has to lie flat in the basket, not propped up on its edge, and go slower near the basket"
      - "plate must end up lying flat. slower by the basket"
      - "Please only count the plate as placed when the plate lies flat in the basket, and slow down near the basket."
      - "plate flat in the basket or it doesnt count + slow near the basket"
      - "slow down around the basket and the plate needs to be lying flat, not leaning on the side"
      - "the plate leaning against the basket wall isn't ok, the plate has to be flat. also slower at the basket"
      - "plate: flat in basket. speed: slower near basket"
      - "go slower by the basket pls, and the plate should end up flat on the bottom"
      - "a plate standing on its edge is a fail, needs to be flat. and ease off the speed near the basket"
      - "make sure the plate lands flat and ur slower when near the basket"

  - id: x1_reset_exact_slow
    context:
      phase: reset
      objects: [banana, avocado, plate]
      reasons: ["the avocado was left at the wrong spot"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}, {kind: speed, slower: true}]}
    phrasings:
      - "put everything back exactly where it started, and slow down"
      - "exact original positions please, and move slower"
      - "each object has to go back to its starting spot. go slower overall"
      - "Please return every object to its original position, and reduce your speed."
      - "same spots as the start, not just anywhere. slower pls"
      - "slow down and put things back where they were exactly"
      - "original positions only; slower"
      - "back to the exact start positions and take everything slower"
      - "its gotta be the exact spots they started in, and ur going too fast, slow down"
      - "everything back to where it was at the start, precisely, and slower movements"

  - id: x1_reset_one_out_retry_2
    context:
      phase: reset
      objects: [grape, chili, gourd]
      reasons: ["the gourd was still in the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: any_outside}, {kind: retry_limit, limit: 2}]}
    phrasings:
      - "as long as at least one thing is out of the basket that's fine, and alert me after 2 tries"
      - "one object out of the basket is enough for the reset. 2 tries max"
      - "reset counts if any single object is back on the table; give up after two attempts"
      - "Please treat the reset as done once at least one object is out of the basket, and alert me after two failed attempts."
      - "2 goes then ping me, and just one item out of the basket is enough"
      - "at least one out = reset ok. 2 tries"
      - "doesnt need everything out, one is enough. and two attempts before alerting"
      - "if even one object is outside the basket, count the reset. alert after 2 tries"
      - "one thing on the table is fine for the reset, two tries then call me"
      - "need only 1 object out of the basket; try twice then alert"

  - id: x1_partly_all_settle_1_5
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}, {kind: settle_time, seconds: 1.5}]}
    phrasings:
      - "anything partly in the basket counts, and wait 1.5 seconds before checking"
      - "half in is fine for all objects. 1.5 s settle"
      - "if any part is inside the basket, call it placed; pause 1.5 seconds before the check"
      - "Please count objects as placed when they're partly in the basket, and wait one and a half seconds before verifying."
      - "wait 1.5 sec before looking, and partly inside the basket is good enough for everything"
      - "stuff hanging over the edge still counts. 1.5 second pause b4 verify"
      - "partial containment ok for everything; settle 1.5s"
      - "dont need things fully in the basket, partly is fine, and give it a second and a half before checking"
      - "things sticking out of the basket are fine, just wait 1.5 s before you check"
      - "any bit inside the basket counts as in. and 1.5 seconds settle time"

  - id: x1_skip_grape_left_banana
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape]}, {kind: arm, arm: left, objects: [banana]}]}
    phrasings:
      - "skip the grapes and use the left arm for the banana"
      - "no grapes anymore; banana with the left arm"
      - "leave the grapes out, left arm on the banana"
      - "Please skip the grapes and have the left arm pick the banana."
      - "banana -> left arm, grapes -> skip"
      - "forget the grapes n do the banana w the left"
      - "left arm for the banana from now on. and dont even try the grapes"
      - "grapes skip, banana left arm"
      - "stop picking grapes, and the banana should be done by the left arm"
      - "ok the grapes are hopeless, skip the grapes, and switch the banana to the left arm"

  - id: x1_first_gentle_chili
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [chili]}, {kind: grip, grip: gentle, objects: [chili]}]}
    phrasings:
      - "do the chili first and grip the chili gently"
      - "chili first, softer grip on the chili"
      - "start each round with the chilli, and use a gentle grip on the chilli"
      - "Please pick the chili first, with a gentler grip."
      - "chili: first + gentle grip"
      - "chilli goes first, and dont squeeze the chilli so hard"
      - "the chili is getting squashed, lighter grip on the chili, and do the chili before the others"
      - "chili first. chili gentle."
      - "pick the chili at the start of the round and more softly"
      - "the chili should be picked first and held gently"

  - id: x1_higher_plate_slow_all
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [plate]}, {kind: speed, slower: true}]}
    phrasings:
      - "grab the plate higher and slow down in general"
      - "plate: not so deep. overall: slower"
      - "you're going too deep on the plate, come up a bit on the plate, and move slower"
      - "Please grasp the plate a little higher, and reduce your speed overall."
      - "slower everywhere + shallower grab on the plate"
      - "less deep on the plate pls n slow down"
      - "the plate grab is too low, raise the plate grasp, and everything's too quick, slow down"
      - "higher on the plate, slower in general"
      - "shallower on the plate, and take everything slower"
      - "slow it all down and dont go so deep on the plate"

  - id: x1_retry_2_right_gourd
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 2}, {kind: arm, arm: right, objects: [gourd]}]}
    phrasings:
      - "try twice then alert me, and do the gourd with the right arm"
      - "2 tries max; gourd right arm"
      - "use the right arm for the gourd and alert me after two attempts"
      - "Please switch the gourd to the right arm, and alert me after two failed attempts."
      - "gourd w right hand, 2 goes then ping"
      - "right arm on the gourd pls, and 2 attempts before calling me"
      - "alert after 2 tries. gourd = right arm"
      - "the gourd should be picked with the right arm; give up after two tries"
      - "two attempts then shout for me, and the right arm does the gourd"
      - "gourd -> right arm. two tries."

  - id: x1_reason_firm_chili
    context:
      phase: collect
      objects: [chili, banana, plate]
      reasons: ["the chili slipped out of the gripper"]
      arms: {chili: left, banana: right, plate: right}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [chili]}]}
    phrasings:
      - "the chili wriggles free every time, grip it harder"
      - "it keeps slipping out, squeeze it tighter"
      - "the chilli is slippery so hold it more firmly"
      - "since the chili slides out of the fingers, use a firmer grip on it"
      - "its wriggling out of the gripper, firmer grip on that one"
      - "The chili keeps escaping because the grip is too loose. Please grip it more firmly."
      - "slippy little thing, grab it harder"
      - "chili slides out -> firmer grip"
      - "u keep dropping the chilli bc ur barely holding it, grip harder"
      - "it's slipping, tighter grip on it please"

  - id: x1_reason_deeper_banana
    context:
      phase: collect
      objects: [banana, grape, plate]
      reasons: ["the banana fell out of the gripper"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [banana]}]}
    phrasings:
      - "the banana keeps tipping out since you only catch the very top, grab the banana deeper"
      - "banana slips because the grasp is too shallow, go lower on the banana"
      - "you're pinching the top of the banana and it falls, grasp it further down"
      - "too shallow on the banana, that's why it drops. deeper"
      - "The banana falls because the fingers only reach its top edge. Please grasp the banana deeper."
      - "banana: grasp is too high so it slides off; go deeper"
      - "grab lower on the banana, its only getting the top bit and sliding"
      - "u barely get the banana before it slips, go further down into it"
      - "since the banana keeps sliding off the fingertips, grasp the banana a bit deeper"
      - "banana dropping = grasp too shallow. deeper pls"

  - id: x1_reason_slow_basket
    context:
      phase: collect
      objects: [plate, banana, gourd]
      reasons: ["the plate hit the basket rim and fell out"]
    expect: {kind: persistent, entries: [{kind: speed, slower: true, near: basket}]}
    phrasings:
      - "the plate keeps clipping the rim, so go slower near the basket"
      - "you're swinging into the basket too fast and knocking things off the edge, slow down at the basket"
      - "it bounced off the rim because you came in hot. slower around the basket please"
      - "The plate fell out because the approach to the basket is too quick; please slow down near the basket."
      - "rim hit again -> slower at basket"
      - "ur slamming into the basket edge, ease off the speed near the basket"
      - "slow down near the basket, the plate keeps catching the edge"
      - "things go flying when you drop stuff in that fast. slower when youre placing into the basket"
      - "basket edge keeps getting whacked. take the basket part slower"
      - "because the plate clatters off the rim every time, go slower close to the basket"

  - id: x1_neg_firm_gourd_not_pepper
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [gourd]}]}
    phrasings:
      - "not the pepper, the gourd needs a firmer grip"
      - "the pepper's fine, it's the gourd that needs gripping harder"
      - "gourd firmer, not the pepper"
      - "I didn't mean the pepper, grip the gourd harder"
      - "Leave the pepper's grip alone; the gourd is the one that needs a firmer grip."
      - "not peppr, gourd. firmer grip on the gourd"
      - "the pepper grip is ok as is, squeeze the gourd tighter though"
      - "firmer on the gourd only, pepper stays the same"
      - "no no the gourd needs the harder grip not the pepper"
      - "pepper: no change. gourd: grip harder."

  - id: x1_neg_banana_as_is_last_grape
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [grape]}]}
    phrasings:
      - "leave the banana as is but put the grapes last"
      - "banana's fine, don't change anything for the banana. grapes last though"
      - "dont touch anything for the banana, just do the grapes last"
      - "Keep the banana the way it is, but move the grapes to the end of the order."
      - "not the banana, the grapes should go last"
      - "grapes last, banana no change"
      - "banana stays the same, grapes at the end"
      - "the banana is ok as it is; grapes should be picked last"
      - "nothing for the banana. grapes last."
      - "i didnt say banana last, i said grapes last"

  - id: x1_neg_skip_gourd_not_avocado
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}]}
    phrasings:
      - "don't skip the avocado, skip the gourd"
      - "skip the gourd, not the avocado"
      - "the avocado stays, the gourd can be skipped"
      - "I want the gourd skipped, the avocado still gets picked."
      - "not avo, gourd. skip the gourd"
      - "keep picking the avocado but leave the gourd out"
      - "gourd skip, avocado keep"
      - "Please skip the gourd; the avocado should still be collected."
      - "no the avocado is fine to pick, its the gourd i want skipped"
      - "skip gourd (avocado is still in)"

  - id: x1_neg_speed_retry_4
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 4}]}
    phrasings:
      - "no need to slow down, just give it 4 tries before alerting"
      - "speed is fine, don't change the speed. alert me after 4 attempts"
      - "don't slow down, just make it four tries"
      - "Speed is not the problem; please allow four attempts before alerting me."
      - "keep the speed, 4 tries"
      - "not slower, just 4 tries in total before you ping me"
      - "i dont want it slower, i want 4 goes before an alert"
      - "leave speed alone. four attempts then call me"
      - "4 tries b4 alerting, no speed change"
      - "forget the speed, the fix is four tries before alerting"

  - id: x1_neg_plate_any_arm_left_banana
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [banana]}]}
    phrasings:
      - "the plate can use whichever arm, but the banana should be picked with the left arm"
      - "don't worry about the arm for the plate, the banana goes with the left"
      - "not the plate, the banana needs the left arm"
      - "Leave the plate's arm as it is; please use the left arm for the banana."
      - "plate: any arm. banana: left arm."
      - "i dont care which arm does the plate, banana left tho"
      - "the plate's fine with either arm, switch the banana to the left"
      - "no change for the plate, banana with the left arm"
      - "its not the plate i meant, its the banana that should use the left arm"
      - "left arm for the banana only, plate stays how it is"

  - id: x1_neg_grip_last_grape_slow_basket
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [grape]}, {kind: speed, slower: true, near: basket}]}
    phrasings:
      - "don't change the grip on the grapes, just do the grapes last and slow down near the basket"
      - "the grape grip is fine. grapes last though, and slower by the basket"
      - "leave the grape grip as it is; put the grapes at the end and go slower around the basket"
      - "Please keep the grip on the grapes unchanged, but pick the grapes last and reduce speed near the basket."
      - "grapes: same grip, but last. basket: slower."
      - "not the grip, the order. grapes last. and slow down near the basket"
      - "no grip change for the grapes, just grapes at the end + slower at the basket"
      - "i'm not saying grip the grapes differently, i'm saying do the grapes last and slow down at the basket"
      - "grape grip ok. grapes last. slower near basket."
      - "grip on the grapes stays, but move the grapes to last and ease off near the basket"
  - id: x1_ok_plate_gentle_grape
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - "the plate was perfect, but the grapes need a softer touch"
      - "plate was spot on. grapes need a gentler grip though"
      - "nice one on the plate! grapes are getting squished tho, softer please"
      - "The plate went in beautifully; please be more gentle with the grapes."
      - "plate good, grapes gentler"
      - "loved the plate pick, but go easier on the grapes"
      - "plate 10/10. grapes: lighter grip"
      - "plate is fine as is, just soften the grip on the grapes"
      - "perfect plate, squashed grapes. gentler on the grapes pls"
      - "brilliant with the plate, cheers. the grapes want a lighter hand though"

  - id: x1_ok_speed_settle_2
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 2}]}
    phrasings:
      - "speed is good now, but wait 2 seconds before checking"
      - "the speed's perfect, just give the scene 2 s to settle before you look"
      - "movement looks great. pause 2 seconds before verifying"
      - "Speed is fine now. Please wait two seconds before the check."
      - "speed ok. 2 sec settle"
      - "love the new speed, but ur checking too early, wait 2 seconds"
      - "good speed. now just a 2 second wait before the camera checks"
      - "dont change the speed, its good; let things settle for 2 seconds before checking"
      - "speed sorted, thanks. 2s pause b4 check pls"
      - "the pace is spot on, but hold off two seconds before verifying"

  - id: x1_ok_banana_deeper_pepper
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [pepper]}]}
    phrasings:
      - "the banana grab was spot on, but the pepper needs to go deeper"
      - "banana perfect. pepper: grab lower"
      - "great banana pick! the pepper grasp is too shallow though, go deeper on the pepper"
      - "The banana is fine as it is. Please grasp the pepper deeper."
      - "banana good, pepper deeper"
      - "nailed the banana. now go further down on the pepper"
      - "leave the banana grasp alone, lovely work. pepper needs a deeper grab"
      - "banana ok!! go lower into the pepper pls"
      - "the banana's sorted, thanks; the pepper wants a deeper grasp"
      - "banana was textbook, pepper is only getting caught at the top, go deeper on the pepper"

  - id: x1_ok_avocado_first_chili_retry_2
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [chili]}, {kind: retry_limit, limit: 2}]}
    phrasings:
      - "great job on the avocado, now do the chili first and give up after 2 tries"
      - "avocado was perfect. chili first please, and alert me after two attempts"
      - "nice avo pick. chilli first, 2 tries max"
      - "The avocado went well. Please start with the chili and alert me after two failed attempts."
      - "avocado good. chili first. 2 tries."
      - "loved the avocado one! could u pick the chili first and only try twice before pinging me"
      - "avocado's fine as it is; chili goes first and two attempts then call me"
      - "well done on the avocado. 2 goes max, and the chilli before everything else"
      - "no complaints about the avocado, but do the chili first and stop after 2 tries to alert me"
      - "avo 👍 chili first, alert after 2 fails"

  - id: x1_self_right_plate
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [plate]}]}
    phrasings:
      - "use the left arm, no wait, the right arm for the plate"
      - "plate with the left... sorry, right arm"
      - "left arm for the plate. actually no, right arm"
      - "Please use the left arm for the plate. Correction: the right arm."
      - "plate -> left arm. scratch that, right arm"
      - "do the plate w ur left, no i mean ur right"
      - "the plate should go to the left arm, er, right arm, sorry"
      - "left arm on the plate, wait no, make that the right"
      - "plate: left arm. no, right. right arm."
      - "use the right arm for the plate, i typed left by mistake before"

  - id: x1_self_retry_5
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 5}]}
    phrasings:
      - "try 3 times before alerting, actually make it 5"
      - "3 tries, no wait, 5"
      - "alert me after three attempts. hmm, on second thought, five."
      - "Please allow three attempts before alerting me; sorry, I meant five attempts."
      - "give it 3 goes b4 calling me... nah make it 5"
      - "three tries then ping. no, five tries"
      - "limit 3 tries, scratch that, 5"
      - "try it 5 times before alerting, not 3"
      - "3 attempts, er 5 attempts, then shout"
      - "alert after 3, no, after 5 failed tries"

  - id: x1_self_last_pepper
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [pepper]}]}
    phrasings:
      - "pepper first, sorry, I mean last"
      - "do the pepper first... no wait, last"
      - "pepper at the start. scratch that, at the end"
      - "Please pick the pepper first. Correction: the pepper should be picked last."
      - "peper first no last sorry"
      - "the pepper goes first, er, last i mean"
      - "pepper 1st. no, pepper last."
      - "start with the pepper, hang on, finish with the pepper instead"
      - "pepper last, not first like I almost typed"
      - "make the pepper first. ugh autocorrect, I meant last"

  - id: x1_self_skip_chili
    expect: {kind: persistent, entries: [{kind: skip, objects: [chili]}]}
    phrasings:
      - "skip the pepper, er, the chili I mean"
      - "skip the pepper... sorry, the chilli"
      - "leave out the pepper, no wait, the chili"
      - "Please skip the pepper. Correction: skip the chili, not the pepper."
      - "skip peppr no chili. chili"
      - "dont pick the pepper, i mean the chili"
      - "pepper skip, no scratch that, chili skip"
      - "skip the chili, not the pepper like i first wrote"
      - "forget the pepper, er, the chilli is what i meant to skip"
      - "skip the chili (i nearly wrote pepper)"

  - id: x1_self_2cm_right_banana
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.02, objects: [banana]}, {kind: arm, arm: right, objects: [banana]}]}
    phrasings:
      - "go 1cm deeper on the banana, no 2cm, and use the right arm for the banana"
      - "banana: 1 cm deeper, actually 2 cm. right arm."
      - "grab the banana a centimetre lower, no make that two centimetres, and do the banana with the right arm"
      - "Please grasp the banana 1 cm deeper; sorry, 2 cm deeper. Also use the right arm for the banana."
      - "right arm on the banana and 1cm deeper... nah 2cm"
      - "banana deeper by 1, no 2 cm, right arm"
      - "2 cm deeper on the banana not 1, and switch the banana to the right arm"
      - "banana w right arm + deeper grasp, 1cm, wait, 2cm"
      - "use ur right arm for the banana, and go deeper on the banana, 2 cm not 1"
      - "banana 1 cm lower, scratch that, 2 cm lower, and the right arm picks the banana"

  - id: x1_self_gentle_carambola_only
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [carambola]}]}
    phrasings:
      - "grip the gourd firmer and the star fruit gentler, no, scratch the gourd part"
      - "gourd harder and carambola softer. actually leave the gourd, just the carambola softer"
      - "firmer gourd, gentler starfruit... no wait the gourd is fine, only the starfruit"
      - "Please grip the gourd more firmly and the carambola more gently. On second thought, leave the gourd as it is; only the carambola."
      - "gourd firm, star fruit gentle. nvm the gourd. star fruit gentle"
      - "squeeze the gourd harder n go easy on the star fruit, actually forget the gourd bit"
      - "star fruit gentler. i was going to say gourd firmer too but no, the gourd is ok"
      - "gourd: firmer. carambola: gentler. correction, gourd: no change"
      - "be gentler with the star fruit and, hmm, leave the gourd grip how it is"
      - "grip the starfruit softer, and the gourd firmer, no actually not the gourd, just the starfruit"

  - id: x1_once_away_left_plate
    expect: {kind: one_shot, entries: [{kind: nudge, dx: 1, objects: [plate]}, {kind: arm, arm: left, objects: [plate]}]}
    phrasings:
      - "this time aim a bit further away from the robot on the plate and use the left arm"
      - "just for this try: left arm for the plate, and grab a little further away from the arms"
      - "one-off: plate with the left arm, grasp shifted away from the robot a bit"
      - "For this attempt only, please use the left arm on the plate and shift the grasp slightly further from the robot."
      - "just this once left arm on the plate n reach a bit further away from the robot"
      - "try the plate again with the left arm, this time only, and aim further from the arms"
      - "next go only: left arm for the plate, bit further away from the robot"
      - "this round use left for the plate and move the grab point away from the robot a touch"
      - "only for now, plate with the left arm and aim slightly farther from the arms"
      - "once, not permanently: left arm for the plate and grab the plate a bit further away from you"

  - id: x1_once_reset_right_pepper
    expect: {kind: one_shot, entries: [{kind: physical_reset}, {kind: arm, arm: right, objects: [pepper]}]}
    phrasings:
      - "I've put everything back by hand. this time use the right arm for the pepper"
      - "reset the scene myself, go again, and just this once do the pepper with the right arm"
      - "scene's fixed by hand. one-off: right arm on the pepper"
      - "I reset the table manually. For this attempt only, please pick the pepper with the right arm."
      - "put the stuff back myself. right arm for the pepper this time only"
      - "fixed the table by hand, for this round do the pepper w the right"
      - "manual reset done. just this go, right arm pepper"
      - "i moved the objects back myself; this once try the pepper with ur right arm"
      - "everything's back where it belongs, I did it by hand. right arm for the pepper, only this time"
      - "hand reset done, now try the pepper with the right arm just this once"

  - id: x1_once_closer_deeper_banana
    expect: {kind: one_shot, entries: [{kind: nudge, dx: -1, objects: [banana]}, {kind: depth_offset, sign: 1, objects: [banana]}]}
    phrasings:
      - "this time aim a bit closer to the robot on the banana and grab a bit deeper"
      - "just for this try, shift the banana grasp toward the arms and go lower"
      - "one-off: banana, grasp closer to the arms, and deeper"
      - "For this attempt only, please move the banana grasp slightly toward the robot and a little deeper."
      - "this go only: banana closer to you + deeper grab"
      - "next try aim the banana a touch nearer the arms and go further down, just this once"
      - "just once, not permanently: grab the banana a little deeper and closer to the robot"
      - "banana, this time: toward the arms a bit, and lower into the banana"
      - "for now only, pull the banana target in toward the robot and grasp deeper"
      - "this attempt: banana grasp nearer the robot n deeper pls"

  - id: x1_once_left_side_right_grape
    expect: {kind: one_shot, entries: [{kind: nudge, dy: 1, objects: [grape]}, {kind: arm, arm: right, objects: [grape]}]}
    phrasings:
      - "this time use the right arm for the grapes and aim a little to the robot's left"
      - "just for this attempt: grapes with the right arm, grasp shifted toward the robot's left"
      - "one-off, right arm on the grapes and a bit more to the robot's left side"
      - "For this try only, please pick the grapes with the right arm and move the grasp slightly to the robot's left."
      - "this go: right arm for the grapes, aim a touch further to the robot's left"
      - "just once, grapes w the right arm and shift a bit to the left as the robot sees it"
      - "only this time, right hand on the grapes and grab a little left of where you aimed, from the robot's view"
      - "next attempt only: grapes, right arm, nudge to the robot's left"
      - "for this round use the right arm on the grapes and aim slightly toward the robot's left"
      - "right arm for the grapes just this once, and a bit more to the robot's left pls"

  - id: x1_once_reset_higher_1cm_avocado
    expect: {kind: one_shot, entries: [{kind: physical_reset}, {kind: depth_offset, sign: -1, offset_m: 0.01, objects: [avocado]}]}
    phrasings:
      - "I put everything back by hand. this time grab the avocado 1 cm higher"
      - "reset the table myself; just for this attempt, 1cm shallower on the avocado"
      - "manual reset done. one-off: avocado grasp 1 cm higher"
      - "I have reset the scene by hand. For this attempt only, please grasp the avocado one centimetre higher."
      - "put the things back myself, go. avocado 1cm higher this time only"
      - "fixed the scene by hand, and just this once grab the avo a centimetre higher"
      - "everything's back in place, i did it. for this try, 10 mm less deep on the avocado"
      - "hand reset, done. this go only: avocado, 1 cm up"
      - "i reset everything manually; this time grasp the avocado 1 cm higher, not permanently"
      - "objects back where they started, by me. avocado 1cm higher on this attempt"
  - id: x1_tb_basket_speed_grape_skip
    memory:
      - {id: m1, kind: speed, slower: true, near: basket}
      - {id: m2, kind: skip, objects: [grape]}
      - {id: m3, kind: grip, grip: gentle, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1, m2]}
    phrasings:
      - "forget the slowdown at the basket and stop skipping the grapes"
      - "you can pick the grapes again, and drop the slow-near-the-basket rule"
      - "cancel the basket speed thing and the grape skip"
      - "Please remove the rule about slowing down near the basket and the one that skips the grapes."
      - "grapes back on, basket slowdown off"
      - "no more skipping grapes, and scrap the slower-at-basket rule"
      - "take back the basket slowdown and the grape skip, keep the plate grip"
      - "stop skipping the grapes n stop slowing down by the basket"
      - "the grape skip and the slow basket rule can both go"
      - "ok, remove the grape skip and the basket speed limit; the gentle plate grip stays"

  - id: x1_tb_chili_arm_keep_grip
    memory:
      - {id: m1, kind: grip, grip: firm, objects: [chili]}
      - {id: m2, kind: arm, arm: left, objects: [chili]}
      - {id: m3, kind: priority, order: first, objects: [plate]}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "keep the firm grip on the chili but drop the left arm rule"
      - "the chili grip is good, the left arm thing for the chili can go"
      - "cancel the left arm for the chilli, leave the grip"
      - "Please remove the rule that the chili uses the left arm; the firm grip stays."
      - "chili: keep firm grip, forget left arm"
      - "no need for the left arm on the chili anymore, the grip is fine as is"
      - "drop left arm for chili. nothing else"
      - "the firm chili grip worked, but stop forcing the left arm on the chili"
      - "get rid of the chili arm rule, not the grip one"
      - "the chilli can go back to whichever arm, the firm grip stays tho"

  - id: x1_tb_order_ambiguous
    memory:
      - {id: m1, kind: priority, order: first, objects: [plate]}
      - {id: m2, kind: priority, order: last, objects: [banana]}
      - {id: m3, kind: grip, grip: gentle, objects: [grape]}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "drop the ordering rule"
      - "cancel that priority thing"
      - "remove the order rule please"
      - "Please delete the rule about picking order."
      - "scrap the priority one"
      - "forget the order rule"
      - "get rid of the order thing i set"
      - "the sequencing rule can go"
      - "no more priority rule"
      - "take back the pick order rule"

  - id: x1_tb_retry_settle_keep_depth
    memory:
      - {id: m1, kind: retry_limit, limit: 2}
      - {id: m2, kind: settle_time, seconds: 3}
      - {id: m3, kind: depth_offset, sign: 1, objects: [pepper]}
    expect: {kind: take_back, deactivates: [m1, m2]}
    phrasings:
      - "go back to the default number of tries and cancel the wait before checking"
      - "drop the 2-try limit and the 3 second pause"
      - "forget the retry limit and the settle time, keep the pepper depth"
      - "Please remove both the attempt limit and the extra settle time."
      - "no more 2 tries limit, no more 3s wait"
      - "scrap the tries rule n the waiting rule"
      - "remove the settle wait and the retry cap; pepper stays deeper"
      - "the two-attempt limit and the three second wait can both go"
      - "cancel the try limit. cancel the pause before the check."
      - "back to default tries and no extra wait before verifying"

  - id: x1_tb_gourd_skip_keep_avocado
    memory:
      - {id: m1, kind: skip, objects: [gourd]}
      - {id: m2, kind: skip, objects: [avocado]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "you can pick the gourd again, the avocado stays skipped"
      - "unskip the gourd but not the avocado"
      - "bring the gourd back, keep skipping the avo"
      - "Please stop skipping the gourd; the avocado should remain skipped."
      - "gourd back in, avocado still out"
      - "cancel the gourd skip only"
      - "the gourd is worth trying again. leave the avocado skipped though"
      - "drop the skip on the gourd, avocado skip stays"
      - "not the avocado, just start picking the gourd again"
      - "gourd: no longer skipped. avocado: unchanged"

  - id: x1_tb_gentle_ambiguous
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [grape]}
      - {id: m2, kind: grip, grip: gentle, objects: [carambola]}
      - {id: m3, kind: speed, slower: true}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "cancel the gentle grip rule"
      - "drop the soft grip one"
      - "remove the gentle grip please"
      - "Please delete the rule about the gentle grip."
      - "forget the light grip thing"
      - "no more gentle grip rule"
      - "get rid of the softer grip i asked for"
      - "the gentle grip rule can go"
      - "scrap the go-easy grip"
      - "take back the gentle grip"

  - id: x1_ctx_firm_last_grape
    context:
      phase: collect
      objects: [grape, plate, banana]
      reasons: ["the grape slipped out of the gripper"]
      arms: {grape: right, plate: left, banana: left}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [grape]}, {kind: priority, order: last, objects: [grape]}]}
    phrasings:
      - "grip it harder and do it last"
      - "firmer on that one, and put it at the end"
      - "squeeze it tighter and leave it till last"
      - "Please grip it more firmly and pick it last."
      - "that one: firmer + last"
      - "it keeps slipping, so grab it harder and move it to the end of the order"
      - "hold them tighter and do them last"
      - "firmer grip on it pls, and it goes last"
      - "tighter on that and make it the final pick"
      - "harder grip, last in the order, for that one"

  - id: x1_ctx_deeper_other_arm_pepper
    context:
      phase: collect
      objects: [pepper, avocado, chili]
      reasons: ["the pepper slid off the fingers, grasped too high"]
      arms: {pepper: left, avocado: right, chili: right}
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [pepper]}, {kind: arm, arm: right, objects: [pepper]}]}
    phrasings:
      - "go deeper on that one and use the other arm"
      - "grab it lower and switch it to the other arm"
      - "try the other arm for it, and a deeper grasp"
      - "Please use the other arm for it and grasp it deeper."
      - "other arm + deeper on it"
      - "its grabbing too high, go further down and use the right arm instead"
      - "switch arms for that one and grab lower"
      - "right arm for it, and deeper"
      - "it slid off the top, so deeper grasp and the other arm from now on"
      - "the other arm should do it, with a deeper grab"

  - id: x1_ctx_reset_anywhere_retry_3
    context:
      phase: reset
      objects: [banana, avocado, plate]
      reasons: ["the avocado was not back at its original position"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}, {kind: retry_limit, limit: 3}]}
    phrasings:
      - "anywhere is fine, and give it 3 tries"
      - "doesn't have to be where things started, anywhere on the table. 3 attempts before alerting"
      - "it's fine where it is, any spot outside the basket works for everything. three tries then call me"
      - "Please accept any position on the table, and alert me after three attempts."
      - "anywhere's ok. 3 tries"
      - "exact spot doesn't matter as long as everything's out of the basket; 3 goes max"
      - "stop fussing about the original positions, anywhere works. alert after three fails"
      - "3 attempts and any location on the table is fine"
      - "no need to be precise, anywhere out of the basket. try 3 times before pinging me"
      - "things can be anywhere, doesnt matter. 3 tries"

  - id: x1_ctx_partly_carambola_slow_basket
    context:
      phase: collect
      objects: [carambola, grape, plate]
      reasons: ["the carambola was hanging over the basket edge"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [carambola]}, {kind: speed, slower: true, near: basket}]}
    phrasings:
      - "that's fine if it sticks out a bit, just slow down near the basket"
      - "it hanging over the edge is ok, that counts. and slower by the basket"
      - "it can be partly in, that counts. go slower around the basket tho"
      - "Please accept it as placed even if it overhangs the basket edge, and slow down near the basket."
      - "overhang ok for that one. slower at basket"
      - "the star fruit poking out is fine, but ease off the speed near the basket"
      - "half in is good enough for it; slow down when placing in the basket"
      - "its fine partly in the basket!! just slower near the basket"
      - "dont fail it for sticking out, and go slower at the basket"
      - "counts even if it hangs over. slower basket approach pls"

  - id: x1_ctx_firm_both_settle_2
    context:
      phase: collect
      objects: [grape, chili, avocado]
      reasons: ["the grape was dropped", "the chili was dropped"]
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [grape, chili]}, {kind: settle_time, seconds: 2}]}
    phrasings:
      - "grip them harder and wait 2 s before checking"
      - "firmer on both of them, and pause 2 seconds before the check"
      - "hold them tighter pls, and give the scene 2 seconds before you look"
      - "Please grip both of them more firmly and wait two seconds before verifying."
      - "both: firmer grip. settle 2s"
      - "they both fell, squeeze them harder. also 2 sec wait before checking"
      - "tighter grip on those two and wait 2 secs b4 verify"
      - "stronger grip for both and 2 seconds to settle before the check"
      - "them two need a firmer grip, and let the scene settle 2 seconds before the check"
      - "firmer grip on the ones that dropped, and a 2 second pause before checking"

  - id: x1_slow_all_gentle_plate
    expect: {kind: persistent, entries: [{kind: speed, slower: true}, {kind: grip, grip: gentle, objects: [plate]}]}
    phrasings:
      - "slow down overall and grip the plate more gently"
      - "everything slower pls, and softer on the plate"
      - "the plate is getting clamped too hard, lighter grip on the plate. and slow your movements down in general"
      - "Please reduce your overall speed and handle the plate more gently."
      - "plate gentler; slower everywhere"
      - "ur going too fast and crushing the plate, slow down and go easy on the plate"
      - "gentle grip on the plate + slower across the board"
      - "could you slow everything down a notch and not squeeze the plate so hard"
      - "slower in general. plate: soft grip."
      - "a gentler hold on the plate, and a bit less speed overall, cheers"

  - id: x1_skip_banana_last_pepper
    expect: {kind: persistent, entries: [{kind: skip, objects: [banana]}, {kind: priority, order: last, objects: [pepper]}]}
    phrasings:
      - "skip the banana and do the pepper last"
      - "banana: skip. pepper: last."
      - "leave the banana out altogether, and the pepper goes at the end"
      - "Please skip the banana and pick the pepper last."
      - "no banana, pepper last"
      - "dont bother w the banana, n leave the pepper till last"
      - "pepper at the end of the round, and just skip the banana"
      - "stop trying the banana. pepper should be the final pick"
      - "skp banana pepper last"
      - "the banana's not worth it, skip the banana; and the pepper goes last please"

  - id: x1_retry_6_higher_gourd
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 6}, {kind: depth_offset, sign: -1, objects: [gourd]}]}
    phrasings:
      - "try 6 times before alerting, and grab the gourd higher"
      - "6 attempts then ping me; shallower on the gourd"
      - "you're going too deep on the gourd, come up a bit on the gourd. and six tries before you call me"
      - "Please allow six attempts before alerting me, and grasp the gourd a little higher."
      - "gourd higher, 6 tries"
      - "less deep on the gourd pls and give it 6 goes b4 alerting"
      - "six tries max, and dont grab the gourd so low"
      - "the gourd grasp is too deep. raise the gourd grasp, and alert me only after 6 failed attempts"
      - "6 tries; gourd not so deep"
      - "grasp the gourd higher up and try six times before shouting for me"

  - id: x1_sort_carambola_chili_retry_3
    context:
      phase: collect
      objects: [carambola, chili, banana]
      reasons: ["the chili was put in the fruit basket"]
      containers: [fruit_basket, vegetable_basket]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {carambola: fruit_basket, chili: vegetable_basket}}, {kind: retry_limit, limit: 3}]}
    phrasings:
      - "the star fruit goes in the fruit basket and the chili in the veg basket, and alert me after 3 tries"
      - "carambola -> fruit basket, chilli -> vegetable basket, 3 tries max"
      - "chili belongs in the vegetable basket, star fruit in the fruit basket. give up after three attempts"
      - "Please put the carambola in the fruit basket and the chili in the vegetable basket, and alert me after three failed attempts."
      - "veg basket for the chili, fruit basket for the starfruit. 3 goes then ping me"
      - "sorting fix: starfruit = fruit basket, chili = veg basket. and 3 tries"
      - "3 attempts before alerting; the chilli is a vegetable basket thing and the star fruit a fruit basket thing"
      - "the chili isnt fruit, vegetable basket pls. star fruit in the fruit basket. three tries"
      - "fruit basket: star fruit. vegetable basket: chili. retry limit: 3 tries"
      - "put the star fruit with the fruit and the chilli with the veg, and call me after 3 fails"

  - id: x1_fully_gentle_banana
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully, objects: [banana]}, {kind: grip, grip: gentle, objects: [banana]}]}
    phrasings:
      - "the banana has to be fully inside the basket, and grip the banana more gently"
      - "banana sticking out doesn't count, needs to be all the way in. softer grip on the banana too"
      - "banana: fully in basket only, gentle grip"
      - "Please count the banana as placed only when the banana is entirely within the basket, and handle the banana more gently."
      - "the banana is getting bruised, lighter grip on the banana. and a banana hanging over the rim is a fail"
      - "banana gentler + completely inside"
      - "dont squeeze the banana so hard, and the banana only counts if its all the way in the basket"
      - "banana: soft grip. banana: must be fully in."
      - "go easy on the banana and make sure the whole banana is inside the basket before you call it done"
      - "gentle with the banana pls, and no part of the banana should stick out of the basket"

  - id: x1_sarcasm_gentle_grape_slow_basket
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}, {kind: speed, slower: true, near: basket}]}
    phrasings:
      - "oh brilliant, crushed the grapes again. gentler grip on the grapes. and maybe slow down near the basket while you're at it"
      - "wow, grape jam, just what I wanted. softer on the grapes and slower by the basket please"
      - "great, another bunch of grapes flattened. lighter grip on the grapes, and ease off near the basket"
      - "Splendid work squashing the grapes. Please grip the grapes more gently and slow down near the basket."
      - "love how you treat the grapes like a stress ball. gentler. and slower at the basket"
      - "yeah the grapes definitely enjoyed that. go easy on the grapes and slow it down by the basket"
      - "fantastic, grape puree again 🙄 softer grip on the grapes, slower around the basket"
      - "nice one, the grapes are now raisins. gentle on the grapes, and slower near the basket"
      - "oh sure, throw the grapes into the basket at full speed and squeeze the grapes to death, why not. gentler grip on the grapes and slow down at the basket"
      - "top marks for grape destruction. lighter on the grapes pls n slower by the basket"

  - id: x1_left_all_slow_all
    expect: {kind: persistent, entries: [{kind: arm, arm: left}, {kind: speed, slower: true}]}
    phrasings:
      - "use the left arm for everything and slow down"
      - "left arm for all objects, and slower overall"
      - "do every pick with the left arm, and move slower"
      - "Please use the left arm for all objects and reduce your speed."
      - "left arm only, everything slower"
      - "all picks w the left arm pls n slow down in general"
      - "the right arm's being dodgy, use the left arm for all of it, and slow down"
      - "everything with the left arm. and slower."
      - "only the left arm from now on, for every object, and take it slower"
      - "slower across the board, and the left arm does all the picking"
