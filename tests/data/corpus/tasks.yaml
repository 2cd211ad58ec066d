meanings:
  # ---------------------------------------------------------------- skip
  - id: skip_plate
    context:
      phase: collect
      objects: [plate]
      reasons: ["the plate slipped out of the gripper"]
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate]}]}
    phrasings:
      - "leave the plate alone from now on"
      - "skip the plate"
      - "plate's a lost cause, stop trying it"
      - "just skip it, it's never going to work"
      - "forget the plate pls"
      - "don't bother with the plate anymore"
      - "no more attempts on that one, skip it"
      - "plat keeps slipping, skip it going forward"
      - "Could you please stop going for the plate? Leave it on the table from now on."
      - "maybe leave the plate out?"
      - "ok the plate wins. ignore it"

  - id: skip_gourd
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}]}
    phrasings:
      - "forget about the gourd"
      - "skip the gourd from now on"
      - "gourd: skip"
      - "dont do the gourd anymore"
      - "the gourd is too much trouble, leave it out"
      - "stop going for the gourd"
      - "no more gourd"
      - "forgt the gourd"
      - "Please leave the gourd off the list going forward."
      - "i give up on the gourd and so should you, skip it"
      - "how about we just ignore the gourd from here on?"

  - id: skip_avocado
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the avocado rolled away before the grasp"]
    expect: {kind: persistent, entries: [{kind: skip, objects: [avocado]}]}
    phrasings:
      - "forgt the avacado"
      - "skip the avocado"
      - "the avocado can stay on the table, don't pick it anymore"
      - "leave that one, it just keeps rolling"
      - "stop chasing it around the table and skip it"
      - "no more avocado attempts please"
      - "avocado is cancelled lol, ignore it"
      - "Don't pick the avocado from now on."
      - "ignore the avo"
      - "perhaps just leave the avocado out from now on"
      - "give up on the avocado, it's fine, we don't need it"

  - id: skip_banana
    expect: {kind: persistent, entries: [{kind: skip, objects: [banana]}]}
    phrasings:
      - "skip the banana"
      - "leave the bananas alone"
      - "no more banana"
      - "stop picking the banana, we don't need it"
      - "bananna can be skipped"
      - "Please don't bother with the banana anymore."
      - "banana is off the list"
      - "honestly just ignore the banana from now on"
      - "can we skip the banana going forward?"
      - "forget the banan"

  - id: skip_grape
    context:
      phase: collect
      objects: [grape]
      reasons: ["the grape fell between the fingers"]
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape]}]}
    phrasings:
      - "skip the grapes"
      - "forget the grapes, they're too small"
      - "the grape is hopeless, leave it"
      - "stop trying to pick it up, skip it from now on"
      - "no more grapes pls"
      - "grapes r off the list"
      - "Let's just not pick the grape anymore, okay?"
      - "ignore the grapes going forward"
      - "dont even try the grape again"
      - "wow, fifth try on the grape, amazing. just skip it"
      - "maybe we leave the grapes out from now on"

  - id: skip_pepper
    expect: {kind: persistent, entries: [{kind: skip, objects: [pepper]}]}
    phrasings:
      - "skip the pepper"
      - "leave the pepper alone"
      - "peper skip pls"
      - "don't go for the pepper anymore"
      - "the pepper stays on the table from now on"
      - "Could you leave the pepper out of it from here on?"
      - "forget the bell pepper"
      - "pepper: not needed, skip it"
      - "no more pepper attempts"
      - "ugh the pepper again. just ignore it from now on"

  - id: skip_chili
    expect: {kind: persistent, entries: [{kind: skip, objects: [chili]}]}
    phrasings:
      - "skip the chili"
      - "forget the chilli"
      - "leave the little red chili alone"
      - "no chili from now on"
      - "don't pick up the chili anymore"
      - "chilli can stay where it is, don't touch it again"
      - "ignore the chili going forward thx"
      - "the chili isn't worth it, skip"
      - "please stop trying the chili"
      - "skip the chilly"
      - "maybe skip the chili for good?"

  - id: skip_carambola
    expect: {kind: persistent, entries: [{kind: skip, objects: [carambola]}]}
    phrasings:
      - "skip the star fruit"
      - "leave the carambola alone"
      - "forget the starfruit"
      - "no more star fruit"
      - "carambola's off the list"
      - "stop going for the star shaped fruit"
      - "Please don't attempt the carambola anymore."
      - "skip the caramboola"
      - "ignore the star fruit from here on out"
      - "the star fruit can stay on the table, don't bother with it"

  - id: skip_plate_gourd
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate, gourd]}]}
    phrasings:
      - "skip the plate and the gourd"
      - "leave both the plate and the gourd alone"
      - "no plate, no gourd"
      - "forget the gourd and the plate from now on"
      - "don't bother with the plate or the gourd anymore"
      - "plate + gourd: skip"
      - "the heavy stuff, plate and gourd, just leave it out"
      - "Please stop trying the plate and the gourd."
      - "skip plate n gourd"
      - "ignore the gourd, and the plate too"

  - id: skip_grape_chili
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape, chili]}]}
    phrasings:
      - "skip the grapes and the chili"
      - "leave out the grape and the chili"
      - "forget the chili, forget the grapes"
      - "small stuff is hopeless. skip grapes and chili"
      - "no grapes and no chilli from now on"
      - "dont pick the grape or the chili anymore"
      - "grapes and chili are off the list"
      - "Could you skip both the chili and the grapes from here on?"
      - "ignore the grape. also ignore the chili"
      - "skip grape chili"

  - id: skip_banana_avocado_carambola
    expect: {kind: persistent, entries: [{kind: skip, objects: [banana, avocado, carambola]}]}
    phrasings:
      - "skip the banana, the avocado and the star fruit"
      - "forget banana, avocado and carambola"
      - "leave the avocado, banana and star fruit alone"
      - "no banana no avocado no starfruit"
      - "don't pick the banana, the avocado or the carambola anymore"
      - "three to skip: banana, avocado, star fruit"
      - "Please leave the banana, avocado, and carambola out from now on."
      - "ignore the bananna the avacado and the star fruit"
      - "banana avocado starfruit, skip all three"
      - "stop trying the banana and the avocado, and the star fruit too"

  - id: skip_banana_grape_pronoun
    context:
      phase: collect
      objects: [banana, grape]
      reasons: ["the banana slipped out of the gripper", "the grape was missed"]
    expect: {kind: persistent, entries: [{kind: skip, objects: [banana, grape]}]}
    phrasings:
      - "skip them both"
      - "forget both of those"
      - "leave the banana and the grapes alone from now on"
      - "neither of them is working, just skip them"
      - "dont bother with either one anymore"
      - "ok those two are off the list"
      - "Please stop attempting both of them."
      - "ignore em both"
      - "skip the banana and the grape"
      - "they both keep failing, so leave them out going forward"

  - id: skip_pepper_avocado_sorting
    context:
      phase: collect
      objects: [pepper, avocado]
      reasons: ["the pepper missed the vegetable basket", "the avocado rolled off the table"]
      containers: [fruit_basket, vegetable_basket]
    expect: {kind: persistent, entries: [{kind: skip, objects: [pepper, avocado]}]}
    phrasings:
      - "skip the pepper and the avocado"
      - "leave the avocado and the pepper out from now on"
      - "forget about pepper and avocado, sort the rest"
      - "no pepper, no avocado"
      - "don't pick the pepper or the avocado anymore"
      - "Please ignore both the pepper and the avocado going forward."
      - "pepper and avo are off the list"
      - "skip pepper + avocado"
      - "stop trying to sort the pepper and the avocado, just leave them"
      - "honestly those two, the pepper and the avocado, just skip them"

  - id: skip_gourd_not_pepper
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}]}
    phrasings:
      - "not the pepper, skip the gourd instead"
      - "keep the pepper, skip the gourd"
      - "leave the gourd out but keep going with the pepper"
      - "pepper is fine, leave the gourd alone"
      - "don't skip the pepper, skip the gourd"
      - "skip the gourd, NOT the pepper"
      - "the gourd, not the pepper. skip the gourd"
      - "keep picking the pepper but forget the gourd"
      - "Pepper stays in, gourd is out."
      - "no not pepper, gourd. skip gourd"

  - id: skip_avocado_keep_banana
    expect: {kind: persistent, entries: [{kind: skip, objects: [avocado]}]}
    phrasings:
      - "keep doing the banana, just drop the avocado"
      - "banana's fine, skip the avocado"
      - "don't stop on the banana, only the avocado should be skipped"
      - "avocado out, banana stays"
      - "skip avocado not banana"
      - "Please keep picking the banana but leave the avocado alone from now on."
      - "the banana is working, the avocado isn't. ignore the avocado"
      - "keep the bananas coming, forget the avocado"
      - "no need to skip the banana, just the avocado"
      - "banana yes avocado no"

  - id: skip_plate_not_grape
    context:
      phase: collect
      objects: [grape]
      reasons: ["the grape slipped out of the gripper"]
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate]}]}
    phrasings:
      - "not the grape, skip the plate"
      - "keep trying the grape, but leave the plate alone from now on"
      - "the grape's fine, it's the plate I want skipped"
      - "grape stays, skip the plate"
      - "don't give up on the grape. skip the plate instead"
      - "skip the plate not the grapes"
      - "Keep going with the grapes, just forget the plate."
      - "keep the grape on the list, take the plate off it"
      - "no dont skip grapes, skip plate"
      - "grapes yes, plate no, from now on"

  - id: skip_carambola_not_chili
    expect: {kind: persistent, entries: [{kind: skip, objects: [carambola]}]}
    phrasings:
      - "not the chili, the star fruit. skip the star fruit"
      - "keep the chili, ignore the carambola"
      - "skip the carambola but don't skip the chili"
      - "chili stays on the list, star fruit comes off"
      - "the star fruit is the one to leave alone, not the chili"
      - "forget the starfruit, keep at the chili"
      - "leave out the carambola only; chili is fine"
      - "dont skip the chilli!! skip the star fruit"
      - "Just to be clear: the chili keeps getting picked, the carambola gets skipped."
      - "star fruit no, chili yes"
  # ---------------------------------------------------------------- priority
  - id: prio_chili_first
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [chili]}]}
    phrasings:
      - "do the chili before everything else"
      - "chili first"
      - "start with the chili from now on"
      - "grab the chilli before anything else"
      - "the chili should always be the first one you pick"
      - "Please pick the chili first in every round."
      - "chilly first pls"
      - "lead with the chili"
      - "can you get the chili out of the way first?"
      - "before you touch anything else, the chili"
      - "always open with the chili, ok?"

  - id: prio_plate_last
    context:
      phase: collect
      objects: [plate]
      reasons: ["the plate knocked the banana over"]
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [plate]}]}
    phrasings:
      - "save the plate for last"
      - "plate last"
      - "do the plate at the very end"
      - "do it last from now on, after everything else"
      - "the plate should be the final pick"
      - "leave that one till the end so it doesn't knock stuff over"
      - "Please pick the plate only after all the other objects."
      - "plaet last pls"
      - "everything else first, then the plate"
      - "maybe do the plate last?"
      - "finish with the plate every time"

  - id: prio_banana_first
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [banana]}]}
    phrasings:
      - "banana first"
      - "start with the banana"
      - "do the banana before anything else"
      - "the banana goes first from now on"
      - "always pick the bananna first"
      - "Could you grab the banana first each time?"
      - "first thing every round: the banana"
      - "banana before everything"
      - "pick the banana up first, then the rest"
      - "how about starting with the banana from now on"

  - id: prio_grape_last
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [grape]}]}
    phrasings:
      - "grapes last"
      - "save the grapes for the end"
      - "do the grape after everything else"
      - "leave the grape till last"
      - "the grape should be the last thing you pick"
      - "Please make the grapes the final pick from now on."
      - "grpaes last"
      - "finish up with the grapes"
      - "everything else, then grapes"
      - "pick the grapes at the very end of each round"

  - id: prio_avocado_first
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [avocado]}]}
    phrasings:
      - "avocado first"
      - "do the avocado before everything else"
      - "start each round with the avocado"
      - "grab the avacado first"
      - "the avocado should go first from now on"
      - "Please pick the avocado before any of the other objects."
      - "avo first, then whatever"
      - "lead with the avocado"
      - "first the avocado, then the rest"
      - "would you mind starting with the avocado?"

  - id: prio_gourd_last
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [gourd]}]}
    phrasings:
      - "gourd last"
      - "save the gourd for last"
      - "do the gourd after everything else"
      - "the gourd should be the last pick from now on"
      - "leave the gourd until the end"
      - "Please pick the gourd last in each round."
      - "guord last"
      - "finish with the gourd"
      - "everything else goes before the gourd"
      - "the big gourd at the very end please"

  - id: prio_carambola_first
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [carambola]}]}
    phrasings:
      - "star fruit first"
      - "start with the carambola"
      - "do the starfruit before everything else"
      - "the carambola goes first from now on"
      - "pick the star fruit before anything else"
      - "Please always begin with the carambola."
      - "carambol first"
      - "first up: the star fruit"
      - "lead with the star fruit, then the rest"
      - "could the star fruit be the first one every time?"

  - id: prio_pepper_last
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [pepper]}]}
    phrasings:
      - "pepper last"
      - "save the pepper for last"
      - "do the pepper after all the others"
      - "the pepper should always be the last one"
      - "leave the pepper till the end"
      - "Please pick the pepper at the end of each round."
      - "pepepr last"
      - "finish with the pepper"
      - "everything before the pepper"
      - "the pepper can wait until the very end"

  - id: prio_plate_first
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [plate]}]}
    phrasings:
      - "plate first"
      - "do the plate before everything else"
      - "start with the plate from now on"
      - "get the plate out of the way first"
      - "the plate should be the first pick every time"
      - "Please pick up the plate before anything else."
      - "plat first"
      - "lead with the plate, it's the biggest"
      - "first the plate, then the small stuff"
      - "maybe do the plate first?"

  - id: prio_banana_last
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [banana]}]}
    phrasings:
      - "banana last"
      - "save the banana for last"
      - "do the banana after everything else"
      - "the banana should be the last one you pick"
      - "leave the bananas till the end"
      - "Please make the banana the final pick of every round."
      - "banan last"
      - "finish with the banana"
      - "everything else first, the banana at the end"
      - "the banana can wait till last"

  - id: prio_grape_first
    context:
      phase: collect
      objects: [grape]
      reasons: ["the grape was hidden behind the gourd"]
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [grape]}]}
    phrasings:
      - "grapes first"
      - "do the grape before everything else"
      - "start with the grapes"
      - "pick it first, before the other stuff gets in the way"
      - "the grape should go first from now on"
      - "Please pick the grapes first in each round."
      - "grapse first"
      - "get that one first next time and every time after"
      - "first the grape, then the rest"
      - "always lead with the grapes"

  - id: prio_chili_last
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [chili]}]}
    phrasings:
      - "chili last"
      - "save the chilli for last"
      - "do the chili after all the others"
      - "the chili should be the last pick"
      - "leave the chili till the end from now on"
      - "Please pick the chili last."
      - "chlli last"
      - "finish with the chili"
      - "everything else before the chili"
      - "the chili goes at the very end"

  - id: prio_gourd_first
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [gourd]}]}
    phrasings:
      - "gourd first"
      - "do the gourd before everything else"
      - "start with the gourd"
      - "the gourd goes first from now on"
      - "get the gourd done first"
      - "Please pick the gourd before the other objects."
      - "gord first"
      - "lead with the gourd"
      - "first the gourd, then the rest"
      - "can the gourd be the first pick each time?"

  - id: prio_avocado_last
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the avocado rolled when the banana was picked"]
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [avocado]}]}
    phrasings:
      - "avocado last"
      - "save the avocado for last"
      - "do it last so nothing bumps it"
      - "the avocado should be the last pick from now on"
      - "leave the avacado till the end"
      - "Please pick the avocado after all the other objects."
      - "that one goes last"
      - "finish with the avocado"
      - "everything else first then the avo"
      - "maybe the avocado should just be last?"

  - id: prio_pepper_first
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [pepper]}]}
    phrasings:
      - "pepper first"
      - "do the pepper before everything else"
      - "start with the pepper from now on"
      - "the pepper goes first"
      - "grab the peper first"
      - "Please always pick the pepper first."
      - "first thing: pepper"
      - "lead with the pepper"
      - "pepper, then everything else"
      - "could you do the pepper before the others?"

  - id: prio_carambola_last
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [carambola]}]}
    phrasings:
      - "star fruit last"
      - "save the carambola for last"
      - "do the starfruit after everything else"
      - "the star fruit should be the last one"
      - "leave the carambola till the end"
      - "Please pick the star fruit at the end of every round."
      - "carambola lst"
      - "finish with the star fruit"
      - "everything else goes before the carambola"
      - "the star fruit can wait until the end"

  - id: prio_banana_grape_first
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [banana, grape]}]}
    phrasings:
      - "banana and grapes first"
      - "do the banana and the grape before everything else"
      - "start with the grapes and the banana"
      - "the banana and grape should go first from now on"
      - "pick the fruit, banana and grapes, before anything else"
      - "Please always begin with the banana and the grapes."
      - "bananna + grapes first"
      - "first the banana and the grapes, then the rest"
      - "lead with banana and grape"
      - "can you get the banana and grapes done first?"

  - id: prio_plate_gourd_last
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [plate, gourd]}]}
    phrasings:
      - "plate and gourd last"
      - "save the plate and the gourd for the end"
      - "do the gourd and the plate after everything else"
      - "the big things, plate and gourd, go last"
      - "leave the plate and gourd till the end"
      - "Please pick the plate and the gourd only after the rest."
      - "plate n gourd last"
      - "finish with the gourd and the plate"
      - "everything else before the plate and gourd"
      - "plate and gourd at the very end from now on"

  - id: prio_chili_first_not_pepper
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [chili]}]}
    phrasings:
      - "not the pepper, the chili goes first"
      - "chili first, not pepper"
      - "the pepper doesn't need to be first, the chili does"
      - "start with the chili, not the pepper"
      - "I want the chili first. the pepper can be whenever"
      - "Please pick the chili first; the pepper's order doesn't matter."
      - "no not peper, chili first"
      - "chili before everything, pepper wherever"
      - "first pick is the chili and not the bell pepper"
      - "the small red chili first, not the pepper"

  - id: prio_gourd_last_not_plate
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [gourd]}]}
    phrasings:
      - "not the plate, the gourd goes last"
      - "gourd last, not plate"
      - "the plate doesn't have to be last, the gourd does"
      - "save the gourd for last, the plate can be whenever"
      - "Please leave the gourd until the end; the plate can go at any point."
      - "no the gourd is the last one, not the plate"
      - "plate wherever, gourd at the very end"
      - "finish with the gourd, not with the plate"
      - "the last pick should be the gourd not the plate"
      - "gourd at the end. plate is fine anywhere"
  # ---------------------------------------------------------------- speed
  - id: speed_slower
    expect: {kind: persistent, entries: [{kind: speed, slower: true}]}
    phrasings:
      - "slow down"
      - "you're moving way too fast"
      - "ease up on the speed a bit"
      - "can you move a little slower from now on?"
      - "slower pls"
      - "Please reduce the arm speed."
      - "whoa, not so fast, take the motions slower"
      - "the arms are zooming around, dial it back"
      - "slwo down a bit"
      - "less speed, more control"
      - "maybe go a bit slower overall?"

  - id: speed_slower_swing
    context:
      phase: collect
      objects: [grape]
      reasons: ["the grape flew out of the gripper during the move"]
    expect: {kind: persistent, entries: [{kind: speed, slower: true}]}
    phrasings:
      - "you're whipping it around too fast, slow down"
      - "it flew off because you move too quick. go slower"
      - "slow the arm down so the grapes don't fly off"
      - "too fast, that's why it keeps getting flung"
      - "Please move more slowly while carrying things."
      - "easy on the speed, you're flinging stuff"
      - "slower moves pls, it keeps launching"
      - "wow a flying grape, very cool. now slow down"
      - "u move too fast when carrying, slow it down"
      - "turn the speed down a notch so it stays in the fingers"

  - id: speed_slower_basket
    expect: {kind: persistent, entries: [{kind: speed, slower: true, near: basket}]}
    phrasings:
      - "slow down near the basket"
      - "you're coming in too hot at the basket"
      - "ease off the speed when you get close to the basket"
      - "slower over the basket"
      - "when you're by the basket, go slower"
      - "Please reduce speed as you approach the basket."
      - "you fly into the basket way too fast"
      - "slow donw around the basket"
      - "basket approach is too fast, slow it"
      - "could you take it slower near the basket?"

  - id: speed_slower_basket_bounce
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the avocado bounced out of the basket"]
    expect: {kind: persistent, entries: [{kind: speed, slower: true, near: basket}]}
    phrasings:
      - "it bounced out because you rush the basket, slow down there"
      - "go slower when you get to the basket"
      - "too fast over the basket, that's why it bounced"
      - "slow the approach to the basket pls"
      - "Please move more slowly near the basket so things don't bounce out."
      - "you're slamming into the basket, ease up near it"
      - "basket = slow"
      - "near the basket u need to slow down"
      - "great, a bouncing avocado. slow down at the basket"
      - "maybe come into the basket a bit slower?"

  - id: speed_slower_basket_reset
    context:
      phase: reset
      objects: [plate]
      reasons: ["the plate hit the basket rim on the way out"]
    expect: {kind: persistent, entries: [{kind: speed, slower: true, near: basket}]}
    phrasings:
      - "slow down near the basket when you take things out"
      - "you're yanking stuff out of the basket too fast"
      - "go slower around the basket"
      - "it hit the rim because you move too fast at the basket, slow down there"
      - "Please move more slowly when you're reaching into the basket."
      - "take it slower by the basket"
      - "slower in and out of the basket pls"
      - "too quick at the baskt"
      - "ease off near the basket rim"
      - "can you not rush it near the basket? slower"

  - id: speed_slower_fruit_basket
    context:
      phase: collect
      objects: [banana]
      reasons: ["the banana bounced off the fruit basket"]
      containers: [fruit_basket, vegetable_basket]
    expect: {kind: persistent, entries: [{kind: speed, slower: true, near: fruit_basket}]}
    phrasings:
      - "slow down near the fruit basket"
      - "you come in too fast at the fruit basket"
      - "go slower over the fruit basket"
      - "Please reduce speed when approaching the fruit basket."
      - "fruit basket: slower"
      - "ease up on the speed by the fruit basket"
      - "too fast at the fruit one, slow down there"
      - "slower at the fruit basket pls"
      - "when you drop stuff in the fruit basket go slow"
      - "could you take it easier speed-wise near the fruit basket?"

  - id: speed_slower_vegetable_basket
    context:
      phase: collect
      objects: [pepper]
      reasons: ["the pepper bounced out of the vegetable basket"]
      containers: [fruit_basket, vegetable_basket]
    expect: {kind: persistent, entries: [{kind: speed, slower: true, near: vegetable_basket}]}
    phrasings:
      - "slow down near the vegetable basket"
      - "you're too fast at the veggie basket"
      - "go slower over the vegetable basket"
      - "Please move more slowly near the vegetable basket."
      - "veg basket approach is way too quick, slow it"
      - "ease off when you get close to the vegetable basket"
      - "slower at the vegtable basket"
      - "the vegetable one, slow down when you get there"
      - "near the veggie basket take it slower"
      - "maybe slow down by the vegetable basket?"

  - id: speed_normal
    expect: {kind: persistent, entries: [{kind: speed, slower: false}]}
    phrasings:
      - "you can go at normal speed again"
      - "back to regular speed"
      - "ok speed back up to normal"
      - "no need to crawl anymore, normal speed is fine"
      - "Please return to the normal arm speed."
      - "normal speed pls"
      - "go back to your usual pace"
      - "you can stop going slow now, regular speed"
      - "nromal speed again"
      - "alright, normal speed from here on"

  - id: speed_normal_basket
    expect: {kind: persistent, entries: [{kind: speed, slower: false, near: basket}]}
    phrasings:
      - "you can go normal speed near the basket again"
      - "no need to slow down at the basket anymore, regular speed there"
      - "basket approach can be normal speed"
      - "Please go back to normal speed around the basket."
      - "normal speed by the basket is fine now"
      - "at the basket, usual speed again"
      - "u dont have to creep into the basket anymore, go normal"
      - "regular pace over the basket from now on"
      - "back to normal speed near the baskte"
      - "ok you can stop crawling at the basket, normal speed"

  - id: speed_normal_vegetable_basket
    context:
      phase: collect
      objects: [gourd]
      reasons: ["the gourd was not found in the vegetable basket"]
      containers: [fruit_basket, vegetable_basket]
    expect: {kind: persistent, entries: [{kind: speed, slower: false, near: vegetable_basket}]}
    phrasings:
      - "you can go normal speed near the vegetable basket again"
      - "normal speed at the veggie basket"
      - "no need to go slow by the vegetable basket anymore"
      - "Please return to the usual speed around the vegetable basket."
      - "veg basket: regular speed again"
      - "back to normal pace over the vegetable basket"
      - "stop crawling near the vegetable basket, normal speed is fine"
      - "regular speed at the vegetable one from now on"
      - "normal speed near the vegtable basket pls"
      - "the vegetable basket doesn't need the slow approach anymore, go at normal speed"
  # ---------------------------------------------------------------- take back
  - id: back_speed_among_skip_arm
    memory:
      - {id: m1, kind: speed, slower: true}
      - {id: m2, kind: skip, objects: [grape]}
      - {id: m3, kind: arm, arm: left, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "never mind the slow-down"
      - "forget what I said about going slower"
      - "cancel the speed thing"
      - "scrap the slow down rule"
      - "Please remove the speed restriction I gave you earlier."
      - "the slowing down was a mistake, undo it"
      - "ignore my earlier slow down message"
      - "nvm about the speed"
      - "take back the go-slower rule"
      - "ok you were right, drop the slower speed rule"

  - id: back_grape_skip
    memory:
      - {id: m1, kind: speed, slower: true}
      - {id: m2, kind: skip, objects: [grape]}
      - {id: m3, kind: grip, grip: gentle, objects: [banana]}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "the grapes are back in play"
      - "you can pick the grapes again"
      - "stop skipping the grape"
      - "unskip the grapes"
      - "Please start picking the grape again; it no longer needs to be skipped."
      - "grapes are back on the list"
      - "forget what I said about skipping the grapes"
      - "ok try the grape again from now on, no more skipping it"
      - "grape skip is cancelled"
      - "go ahead and do the grapes again"

  - id: back_plate_arm
    memory:
      - {id: m1, kind: arm, arm: left, objects: [plate]}
      - {id: m2, kind: arm, arm: right, objects: [banana]}
      - {id: m3, kind: skip, objects: [gourd]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "drop the arm rule for the plate"
      - "the plate doesn't have to use the left arm anymore"
      - "forget the left arm thing for the plate"
      - "any arm is fine for the plate again"
      - "Please cancel the arm assignment for the plate."
      - "plate arm rule: gone"
      - "undo the plate-left-arm rule"
      - "never mind about which arm does the plate"
      - "nvm the plate arm thing"
      - "scrap the arm rule on the plate, keep the banana one"

  - id: back_banana_grip
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [banana]}
      - {id: m2, kind: grip, grip: firm, objects: [pepper]}
      - {id: m3, kind: speed, slower: true, near: basket}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget what I said about squeezing the banana"
      - "the banana doesn't need the gentle grip anymore"
      - "drop the soft grip rule for the banana"
      - "cancel the banana grip thing"
      - "Please remove the gentle grip setting for the banana."
      - "never mind the banana grip, it's fine"
      - "bananna grip rule can go"
      - "undo the be-gentle-with-the-banana rule"
      - "scrap the banana grip rule, leave the pepper one"
      - "ok you don't have to baby the banana anymore, forget that rule"

  - id: back_criterion_partly
    memory:
      - {id: m1, kind: criterion, phase: collect, containment: partly}
      - {id: m2, kind: skip, objects: [plate]}
      - {id: m3, kind: priority, order: first, objects: [chili]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget the hanging over the edge thing"
      - "cancel what I said about things being allowed to stick out of the basket"
      - "undo the partly-in-the-basket rule"
      - "never mind the basket check change"
      - "Please withdraw the relaxed containment check."
      - "scrap the sticking out is ok rule"
      - "drop the 'partly in counts' thing"
      - "nvm about half in the basket being fine"
      - "the thing about partly inside, forget it"
      - "take back the rule that partly in the basket is good enough"

  - id: back_chili_first
    memory:
      - {id: m1, kind: priority, order: first, objects: [chili]}
      - {id: m2, kind: priority, order: last, objects: [plate]}
      - {id: m3, kind: skip, objects: [gourd]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "the chili doesn't have to go first anymore"
      - "forget the chili first rule"
      - "drop the chili priority"
      - "cancel the chili-first thing"
      - "Please remove the rule that the chili goes first."
      - "never mind about starting with the chili"
      - "chilli first is over"
      - "undo chili first, keep plate last"
      - "the chili can go whenever now"
      - "nvm the chili order"

  - id: back_plate_last
    memory:
      - {id: m1, kind: priority, order: first, objects: [chili]}
      - {id: m2, kind: priority, order: last, objects: [plate]}
      - {id: m3, kind: skip, objects: [gourd]}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "the plate doesn't need to be last anymore"
      - "forget the plate last rule"
      - "cancel saving the plate for the end"
      - "drop the plate ordering"
      - "Please remove the rule that puts the plate last."
      - "never mind about doing the plate at the end"
      - "plate can go any time now"
      - "undo plate last, chili stays first"
      - "nvm the plat last thing"
      - "the plate no longer has to wait till the end"

  - id: back_gourd_skip
    memory:
      - {id: m1, kind: priority, order: first, objects: [chili]}
      - {id: m2, kind: priority, order: last, objects: [plate]}
      - {id: m3, kind: skip, objects: [gourd]}
    expect: {kind: take_back, deactivates: [m3]}
    phrasings:
      - "the gourd is back in"
      - "you can pick the gourd again"
      - "stop skipping the gourd"
      - "forget what I said about leaving the gourd"
      - "Please resume picking the gourd."
      - "unskip gourd"
      - "gourd skip: cancelled"
      - "ok bring the gourd back into the rotation"
      - "never mind about the gourd, try it again from now on"
      - "the gourd doesn't need to be skipped anymore"

  - id: back_speed_basket_only
    memory:
      - {id: m1, kind: speed, slower: true, near: basket}
      - {id: m2, kind: grip, grip: gentle, objects: [grape]}
      - {id: m3, kind: skip, objects: [avocado]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget the basket slow-down"
      - "cancel the slow near the basket thing"
      - "never mind going slow at the basket"
      - "drop the basket speed rule"
      - "Please remove the speed limit near the basket."
      - "undo the slower-at-the-basket rule"
      - "nvm the basket speed"
      - "the slow basket approach can go"
      - "scrap what I said about the basket speed"
      - "ok forget slowing down at the basket"

  - id: back_two_speeds_basket
    memory:
      - {id: m1, kind: speed, slower: true}
      - {id: m2, kind: speed, slower: true, near: basket}
      - {id: m3, kind: skip, objects: [plate]}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "forget the basket slow-down, keep the general one"
      - "cancel the slow near the basket rule but stay slow overall"
      - "drop only the basket speed rule"
      - "the extra slow-down at the basket can go"
      - "Please remove the basket-specific speed rule and keep the overall one."
      - "undo the basket speed thing, the other speed rule stays"
      - "never mind the basket part of the speed rules"
      - "nvm the slow at the basket, the overall slow is fine"
      - "get rid of the basket speed rule only"
      - "the basket slowdown, scrap it. keep the other"

  - id: back_two_speeds_general
    memory:
      - {id: m1, kind: speed, slower: true}
      - {id: m2, kind: speed, slower: true, near: basket}
      - {id: m3, kind: skip, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "drop the general slow-down but keep it slow at the basket"
      - "forget the overall speed rule, the basket one stays"
      - "cancel the everywhere slow-down, just keep slowing at the basket"
      - "Please remove the general speed rule; keep the basket one."
      - "undo the all-over slow thing, not the basket one"
      - "the global slow-down can go, basket stays slow"
      - "never mind the overall speed rule"
      - "scrap slow everywhere, keep slow near basket"
      - "get rid of the general slowdown, the basket slowdown is fine"
      - "nvm the overall slow. basket rule stays"

  - id: back_ask_grip
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [banana]}
      - {id: m2, kind: grip, grip: firm, objects: [pepper]}
      - {id: m3, kind: skip, objects: [plate]}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "forget the grip rule"
      - "cancel the grip thing"
      - "undo the grip setting"
      - "Please remove the grip rule."
      - "never mind about the grip"
      - "drop the grip rule please"
      - "nvm the grip"
      - "scrap the grip rule I gave you"
      - "the grip rule can go"
      - "ok take back the grip thing"

  - id: back_ask_arm
    memory:
      - {id: m1, kind: arm, arm: left, objects: [plate]}
      - {id: m2, kind: arm, arm: right, objects: [gourd]}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "cancel the arm rule"
      - "forget the arm thing"
      - "undo the arm setting"
      - "Please remove the arm rule."
      - "never mind about which arm"
      - "drop the arm rule"
      - "nvm the arm"
      - "scrap the rule about arms"
      - "the arm rule can go now"
      - "take back the arm thing I said"

  - id: back_ask_skip
    memory:
      - {id: m1, kind: skip, objects: [grape]}
      - {id: m2, kind: skip, objects: [chili]}
      - {id: m3, kind: speed, slower: true}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "undo the skip"
      - "cancel the skip rule"
      - "forget the skip thing"
      - "Please remove the skip."
      - "never mind the skipping"
      - "drop the skip rule please"
      - "nvm the skip"
      - "scrap the skip I told you about"
      - "the skip rule can go"
      - "take back the skip"

  - id: back_ask_priority
    memory:
      - {id: m1, kind: priority, order: first, objects: [banana]}
      - {id: m2, kind: priority, order: first, objects: [avocado]}
      - {id: m3, kind: skip, objects: [gourd]}
    expect: {kind: take_back, ask: true}
    phrasings:
      - "cancel the goes-first rule"
      - "forget the goes-first thing"
      - "undo the priority rule"
      - "Please remove the ordering rule."
      - "never mind the order thing"
      - "drop the pick-it-first rule"
      - "nvm the order"
      - "scrap the priority I set"
      - "the do-it-first rule can go"
      - "take back the order rule"

  - id: back_pronoun_plate_grip
    context:
      phase: collect
      objects: [plate]
      reasons: ["the plate slipped out of the gripper"]
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [plate]}
      - {id: m2, kind: grip, grip: firm, objects: [pepper]}
      - {id: m3, kind: speed, slower: true}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget the grip rule for that one"
      - "cancel the gentle grip on it"
      - "the soft grip is why it slipped, undo that rule"
      - "drop the grip thing for the plate"
      - "Please remove the gentle grip setting for this object."
      - "never mind being gentle with it"
      - "nvm the plate grip"
      - "undo what I said about handling it softly"
      - "the plate grip rule can go, that's what made it slip"
      - "scrap the gentle grip on that, keep the pepper one"

  - id: back_depth_pepper
    memory:
      - {id: m1, kind: depth_offset, sign: 1, objects: [pepper]}
      - {id: m2, kind: grip, grip: firm, objects: [pepper]}
      - {id: m3, kind: skip, objects: [banana]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget the go-deeper thing on the pepper"
      - "the pepper doesn't need the deeper grasp anymore"
      - "cancel the lower grasp for the pepper, keep the firm grip"
      - "undo the pepper depth rule"
      - "Please remove the depth offset for the pepper."
      - "never mind grabbing the pepper lower"
      - "nvm the pepper depth"
      - "drop the deeper-on-the-pepper rule"
      - "the reach-lower-on-the-pepper thing can go"
      - "scrap the depth change on the peper"

  - id: back_pepper_firm_grip
    memory:
      - {id: m1, kind: depth_offset, sign: 1, objects: [pepper]}
      - {id: m2, kind: grip, grip: firm, objects: [pepper]}
      - {id: m3, kind: skip, objects: [banana]}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "forget the firm grip on the pepper"
      - "the pepper doesn't need to be squeezed hard anymore"
      - "cancel the pepper grip rule, keep the depth"
      - "undo the tight grip for the pepper"
      - "Please remove the firm grip setting for the pepper."
      - "never mind gripping the pepper hard"
      - "nvm the pepper grip"
      - "drop the strong-grip-on-the-pepper rule"
      - "the firm pepper grip can go"
      - "scrap the grip thing on the peper, not the depth one"

  - id: back_retry_limit
    memory:
      - {id: m1, kind: retry_limit, limit: 5}
      - {id: m2, kind: speed, slower: true}
      - {id: m3, kind: skip, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget the retry limit"
      - "cancel what I said about the number of tries"
      - "undo the five tries rule"
      - "Please remove the retry limit I set."
      - "never mind the attempts thing"
      - "drop the retry rule"
      - "nvm the tries limit"
      - "scrap the 5 attempts before alerting rule"
      - "the retry count rule can go"
      - "take back the thing about how many times to try"

  - id: back_settle_not_speed
    memory:
      - {id: m1, kind: settle_time, seconds: 2}
      - {id: m2, kind: speed, slower: true, near: basket}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget the extra wait before the check"
      - "cancel the pause before you look"
      - "undo the wait-before-checking rule, the basket speed stays"
      - "Please remove the settle time before the check."
      - "never mind waiting before checking"
      - "drop the two second wait"
      - "nvm the wait before looking"
      - "scrap the delay before the camera check"
      - "the pause before checking can go, keep the slow basket"
      - "you don't need the 2s wait before checking anymore, forget that rule"

  - id: back_speed_not_settle
    memory:
      - {id: m1, kind: settle_time, seconds: 2}
      - {id: m2, kind: speed, slower: true, near: basket}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "forget the basket slow-down, keep the wait before the check"
      - "cancel the slow near the basket rule"
      - "undo the basket speed rule"
      - "Please remove the speed rule near the basket; keep the pause."
      - "never mind moving slowly at the basket"
      - "drop the slower-at-the-basket thing"
      - "nvm the slow basket thing"
      - "scrap the basket slowdown, the two second wait stays"
      - "the slow approach to the basket can go"
      - "take back the go-slow-near-the-basket rule"

  - id: back_seg_prompt_carambola
    memory:
      - {id: m1, kind: segmentation_prompt, objects: [carambola], words: [yellow, star]}
      - {id: m2, kind: arm, arm: left, objects: [carambola]}
      - {id: m3, kind: speed, slower: true}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget the new description for the star fruit"
      - "go back to the old way of finding the carambola, drop the yellow star wording"
      - "cancel the yellow star prompt"
      - "Please remove the custom detection prompt for the star fruit."
      - "never mind what I said about how the star fruit looks"
      - "undo the 'yellow star' thing"
      - "nvm the star fruit prompt"
      - "scrap the carambola description, keep the left arm"
      - "the star fruit wording change can go"
      - "take back the look-for-a-yellow-star rule"

  - id: back_reset_criterion
    memory:
      - {id: m1, kind: criterion, phase: reset, reset_mode: any_outside}
      - {id: m2, kind: criterion, phase: collect, containment: partly}
      - {id: m3, kind: skip, objects: [grape]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "forget the reset rule"
      - "cancel what I said about the reset check"
      - "undo the reset change, keep the collection one"
      - "Please remove the relaxed reset criterion."
      - "never mind the thing about one object outside being enough for the reset"
      - "drop the reset check rule"
      - "nvm the reset thing"
      - "scrap the any-one-outside reset rule"
      - "the reset check change can go, the basket one stays"
      - "take back the reset criterion"

  - id: back_collect_criterion
    memory:
      - {id: m1, kind: criterion, phase: reset, reset_mode: any_outside}
      - {id: m2, kind: criterion, phase: collect, containment: partly}
      - {id: m3, kind: skip, objects: [grape]}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "forget the thing about stuff hanging over the basket edge"
      - "cancel the partly-in-the-basket rule, keep the reset one"
      - "undo the collection check change"
      - "Please remove the relaxed containment rule for collecting."
      - "never mind partly in the basket counting"
      - "drop the sticking-out-is-fine rule"
      - "nvm the half in basket thing"
      - "scrap the basket edge rule"
      - "the partly inside rule can go, the reset one stays"
      - "take back what I said about things only needing to be partly in"

  - id: back_avocado_among_skips
    memory:
      - {id: m1, kind: skip, objects: [grape]}
      - {id: m2, kind: skip, objects: [avocado]}
      - {id: m3, kind: skip, objects: [chili]}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "ok the avocado is fine again, you can pick it"
      - "unskip the avocado"
      - "bring back the avocado, keep skipping the others"
      - "the avocado is back in play"
      - "Please stop skipping the avocado."
      - "forget what I said about leaving the avocado out"
      - "avacado is back on"
      - "you can go for the avocado again, not the grapes or chili"
      - "never mind the avocado skip"
      - "the avo can come back"

  - id: back_banana_double_negative
    memory:
      - {id: m1, kind: skip, objects: [banana]}
      - {id: m2, kind: priority, order: last, objects: [gourd]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "no reason not to pick the banana anymore"
      - "don't not pick the banana, i changed my mind"
      - "you don't have to not do the banana anymore"
      - "the banana is back in"
      - "Please resume picking the banana."
      - "stop skipping the bananna"
      - "forget the banana skip"
      - "ok the banana can come back"
      - "never mind leaving the banana out"
      - "banana skip cancelled"

  - id: back_both_skips
    memory:
      - {id: m1, kind: skip, objects: [grape]}
      - {id: m2, kind: skip, objects: [chili]}
      - {id: m3, kind: speed, slower: true}
    expect: {kind: take_back, deactivates: [m1, m2]}
    phrasings:
      - "the grapes and the chili are both back on"
      - "unskip both the grapes and the chili"
      - "stop skipping the grape and the chili"
      - "forget both skips"
      - "Please resume picking the grapes and the chili."
      - "you can go for the chili and the grapes again"
      - "never mind skipping the grape or the chilli"
      - "both skip rules can go"
      - "cancel the skips, grapes and chili are fine now"
      - "grape + chili back in play"

  - id: back_gourd_arm
    memory:
      - {id: m1, kind: arm, arm: left, objects: [plate]}
      - {id: m2, kind: arm, arm: right, objects: [gourd]}
      - {id: m3, kind: grip, grip: firm, objects: [gourd]}
    expect: {kind: take_back, deactivates: [m2]}
    phrasings:
      - "the gourd can use any arm again"
      - "forget the right arm thing for the gourd"
      - "cancel the gourd arm rule, keep the grip"
      - "undo the arm assignment on the gourd"
      - "Please remove the arm rule for the gourd."
      - "never mind which arm picks the gourd"
      - "nvm gourd arm"
      - "drop the gourd-with-the-right-arm rule"
      - "the gourd doesn't have to go with the right arm anymore"
      - "scrap the arm thing for the gourd, not the plate one"

  - id: back_gentle_grape
    memory:
      - {id: m1, kind: grip, grip: gentle, objects: [grape]}
      - {id: m2, kind: speed, slower: true}
      - {id: m3, kind: skip, objects: [plate]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "you can grip the grapes normally again"
      - "forget the gentle grip on the grapes"
      - "cancel the soft grip thing for the grape"
      - "undo the be-careful-with-the-grapes grip rule"
      - "Please remove the gentle grip setting for the grapes."
      - "never mind being soft with the grapes"
      - "nvm the grape grip"
      - "drop the grape grip rule"
      - "the gentle grip on the grapes can go"
      - "grape grip rule: cancelled"

  - id: back_pronoun_plate_last
    context:
      phase: collect
      objects: [plate]
      reasons: ["the plate was not found on the table"]
    memory:
      - {id: m1, kind: priority, order: last, objects: [plate]}
      - {id: m2, kind: skip, objects: [gourd]}
      - {id: m3, kind: arm, arm: right, objects: [banana]}
    expect: {kind: take_back, deactivates: [m1]}
    phrasings:
      - "it doesn't have to wait till last anymore"
      - "forget the last rule for that one"
      - "cancel doing it at the end"
      - "undo the plate last thing"
      - "Please remove the rule that this object goes last."
      - "never mind saving it for the end"
      - "nvm the plate order"
      - "drop the go-last rule on the plate"
      - "that one can go whenever now"
      - "scrap what I said about picking it last"
  # ---------------------------------------------------------------- nothing to change
  - id: none_praise_general
    expect: {kind: not_understood}
    phrasings:
      - "nice job"
      - "good work robot"
      - "that was great, well done"
      - "Excellent, thank you!"
      - "nicee"
      - "love it, great run"
      - "you're doing awesome"
      - "wow that was smooth"
      - "perfect 👍"
      - "great stuff, thanks"

  - id: none_praise_plate_pick
    expect: {kind: not_understood}
    phrasings:
      - "that was a clean pick of the plate"
      - "nice grab on the plate"
      - "the plate went in perfectly, good job"
      - "that plate pick looked really good to me"
      - "Well done on the plate, that was a tidy pick."
      - "plate pick was beautiful"
      - "great plate pickup, honestly textbook"
      - "wow you actually nailed the plate"
      - "the plate looked perfect from here"
      - "nice one on the plaet"

  - id: none_question_episodes_left
    expect: {kind: not_understood}
    phrasings:
      - "how many episodes are left?"
      - "how many more rounds?"
      - "are we almost done?"
      - "what episode are we on"
      - "How much longer until the session is finished?"
      - "how many to go"
      - "episodes left??"
      - "is this the last one?"
      - "how far along are we"
      - "when does this batch end?"

  - id: none_question_why_slow
    expect: {kind: not_understood}
    phrasings:
      - "why is it so slow?"
      - "why are you moving so slowly"
      - "is it supposed to be this slow?"
      - "Why does each pick take so long?"
      - "how come the arms are so sluggish today"
      - "whats with the speed"
      - "why so slow??"
      - "is something wrong, it seems slow"
      - "what makes it this slow"
      - "why is the left arm slower than the right one?"

  - id: none_question_what_next
    expect: {kind: not_understood}
    phrasings:
      - "what are you picking next?"
      - "which object is next"
      - "what's the plan after the banana?"
      - "Which item will you go for next?"
      - "whats next"
      - "what's left on the table?"
      - "which one are you going for now?"
      - "are you doing the plate next?"
      - "what order are you picking in?"
      - "what objects are still on the table"

  - id: none_question_rules_readback
    memory:
      - {id: m1, kind: skip, objects: [grape]}
      - {id: m2, kind: speed, slower: true}
    expect: {kind: not_understood}
    phrasings:
      - "what rules do you have right now?"
      - "what did I tell you so far?"
      - "list the active corrections"
      - "Can you read back the current rules?"
      - "which settings are on at the moment"
      - "what are you skipping right now?"
      - "remind me what rules are active"
      - "is the slow down still on?"
      - "what have i changed today"
      - "show me my corrections"

  - id: none_smalltalk_lunch
    expect: {kind: not_understood}
    phrasings:
      - "I'm getting lunch, back in 20"
      - "brb coffee"
      - "it's so hot in the lab today"
      - "anyone else here?"
      - "Happy Friday everyone!"
      - "man I'm tired"
      - "my phone's at 5 percent lol"
      - "the weather is nice today"
      - "just got back from the meeting"
      - "ugh mondays"

  - id: none_greeting
    expect: {kind: not_understood}
    phrasings:
      - "hi"
      - "hello robot"
      - "good morning!"
      - "hey there"
      - "Hi, it's Sam, I'm on shift now."
      - "yo"
      - "hello?"
      - "morning all"
      - "hey hey"
      - "bye for now, see you tomorrow"

  - id: none_thinking_gourd_heavy
    expect: {kind: not_understood}
    phrasings:
      - "hmm, I wonder if the gourd is too heavy"
      - "is the gourd maybe too heavy for the gripper?"
      - "thinking the gourd might just be too heavy"
      - "I'm not sure the gourd is the right weight for this"
      - "Maybe the gourd is heavier than it looks."
      - "hmm gourd heavy? idk"
      - "wonder how much that gourd weighs"
      - "could the weight of the gourd be the problem, I wonder"
      - "the gourd seems heavy, interesting"
      - "i bet the gourd weighs more than the others"

  - id: none_thinking_pepper_shiny
    context:
      phase: collect
      objects: [pepper]
      reasons: ["the pepper was not detected"]
    expect: {kind: not_understood}
    phrasings:
      - "hmm maybe the pepper is too shiny for the camera"
      - "I wonder if the light is reflecting off it"
      - "is it the glare on the pepper? not sure"
      - "Interesting, perhaps the lighting makes the pepper hard to see."
      - "weird, it's right there"
      - "the pepper looks pretty reflective today"
      - "huh, i can see it fine on my screen"
      - "probably the sun through the window, who knows"
      - "might be the green on green, the pepper and the tablecloth"
      - "strange, it found it yesterday"

  - id: none_sarcasm_dropped
    context:
      phase: collect
      objects: [grape]
      reasons: ["the grape fell between the fingers"]
    expect: {kind: not_understood}
    phrasings:
      - "oh wonderful, dropped it again. truly inspiring"
      - "wow. amazing. another dropped grape"
      - "great job dropping the grape, really"
      - "10/10, would watch you drop grapes again"
      - "Fantastic work, the grape is on the floor once more."
      - "love that for us"
      - "yep, classic"
      - "brilliant, just brilliant"
      - "and the grape wins again, congrats"
      - "nailed it. not."

  - id: none_impossible_paint_basket
    expect: {kind: not_understood}
    phrasings:
      - "paint the basket blue"
      - "can you make the basket a different color?"
      - "change the basket to red"
      - "Please repaint the basket."
      - "basket should be green, fix that"
      - "color the basket purple pls"
      - "spray paint the basket"
      - "make the basket blue so it looks nicer"
      - "i want a pink basket"
      - "could the basket be a brighter colour"

  - id: none_impossible_order_bananas
    expect: {kind: not_understood}
    phrasings:
      - "order more bananas"
      - "we need more bananas, buy some"
      - "can you restock the grapes"
      - "Please order a new set of fruit for the table."
      - "get us a fresh avocado from the store"
      - "buy another gourd"
      - "order replacement grapes, these are squashed"
      - "add bananas to the shopping list"
      - "can you put in an order for more plates"
      - "get more star fruit delivered"

  - id: none_impossible_faster_than_normal
    expect: {kind: not_understood}
    phrasings:
      - "go twice as fast as normal"
      - "faster than your normal speed please"
      - "turbo mode on"
      - "max speed, way above the usual"
      - "Please run the arms at double the normal speed."
      - "go faster than normal, we're behind"
      - "can you go 3x speed"
      - "speed it up beyond the regular pace"
      - "overclock the arms lol"
      - "faster than default, as fast as you can"

  - id: none_impossible_music
    expect: {kind: not_understood}
    phrasings:
      - "play some music"
      - "put on a song while you work"
      - "can you turn the music up"
      - "Please play something relaxing."
      - "sing while you pick"
      - "dance for me"
      - "do a little celebration wave after each pick"
      - "beep when you're done"
      - "tell me a joke"
      - "play the radio"

  - id: none_impossible_peel_banana
    expect: {kind: not_understood}
    phrasings:
      - "peel the banana"
      - "cut the gourd in half"
      - "slice the avocado open"
      - "Please wash the grapes."
      - "peel the bananas before putting them in"
      - "chop the chili up"
      - "check if the avocado is ripe"
      - "take the stem off the pepper"
      - "open the banana"
      - "mash the avocado"

  - id: none_impossible_clean_table
    expect: {kind: not_understood}
    phrasings:
      - "wipe the table down"
      - "clean up the mess on the floor"
      - "can you sweep under the table"
      - "Please tidy the lab."
      - "pick up the grape that fell on the floor"
      - "vacuum around the cell"
      - "take out the trash"
      - "dust the camera lens"
      - "water the plants"
      - "clean the basket"

  - id: none_impossible_coffee
    expect: {kind: not_understood}
    phrasings:
      - "bring me a coffee"
      - "can you hand me the screwdriver"
      - "pass me that mug"
      - "Please fetch my phone charger."
      - "open the door"
      - "grab me a snack from the kitchen"
      - "hold my keys"
      - "give the banana to Alex"
      - "wave at the visitors"
      - "take a selfie with the gourd"

  - id: none_complaint_forever
    expect: {kind: not_understood}
    phrasings:
      - "this is taking forever"
      - "ugh so long"
      - "we've been here for hours"
      - "This session is dragging on."
      - "sooo boring"
      - "i could have done this by hand ten times already"
      - "this is painful to watch"
      - "honestly what a day"
      - "how is this still going"
      - "this is the longest run ever"

  - id: none_complaint_robot
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the avocado rolled away before the grasp"]
    expect: {kind: not_understood}
    phrasings:
      - "this robot is hopeless"
      - "seriously?? again?"
      - "why does this always happen to me"
      - "I'm so done with this thing."
      - "unbelievable"
      - "every single time"
      - "ffs"
      - "who designed this"
      - "it rolled. of course it rolled"
      - "great, just great"

  - id: none_ack_ok
    expect: {kind: not_understood}
    phrasings:
      - "ok"
      - "got it"
      - "seen"
      - "k"
      - "Noted, thanks."
      - "alright"
      - "ack"
      - "sure"
      - "mhm"
      - "roger"

  - id: none_question_why_failed
    context:
      phase: collect
      objects: [banana]
      reasons: ["the banana slipped out of the gripper"]
    expect: {kind: not_understood}
    phrasings:
      - "why did the banana fall?"
      - "what happened there"
      - "why does it keep slipping"
      - "What exactly went wrong with the banana?"
      - "how did you miss that"
      - "was it the grip or the angle?"
      - "why??"
      - "what do you think caused it"
      - "did it slip or did you let go"
      - "is the banana too smooth to hold?"

  - id: none_question_camera
    expect: {kind: not_understood}
    phrasings:
      - "is the camera working?"
      - "can you see the table ok?"
      - "is the battery fine"
      - "Are both arms calibrated?"
      - "is the wifi down"
      - "does the left arm still work"
      - "is the recording on"
      - "are you saving these episodes"
      - "did you restart after the update?"
      - "is anything overheating"

  - id: none_observation_banana
    expect: {kind: not_understood}
    phrasings:
      - "the banana looks kind of brown today"
      - "those grapes are getting squishy"
      - "the avocado has a dent now"
      - "Someone moved the basket a bit earlier."
      - "the plate has a chip on the edge"
      - "the chili is really red"
      - "the star fruit is a funny shape"
      - "table looks messy"
      - "lighting is different since this morning"
      - "the gourd looks like a duck lol"

  - id: none_thinking_aloud_order
    expect: {kind: not_understood}
    phrasings:
      - "hmm I wonder what order would be best"
      - "not sure what to tell you yet, thinking"
      - "let me think about this for a sec"
      - "Give me a minute to figure out what's going on."
      - "hmm"
      - "interesting..."
      - "i need to check something, hold on"
      - "wait let me look at the video first"
      - "thinking about whether anything should change"
      - "i'll get back to you on this"

  - id: none_impossible_extra_arm
    expect: {kind: not_understood}
    phrasings:
      - "grow a third arm"
      - "use both arms at once for everything"
      - "can you fly over the table"
      - "Please teleport the gourd into the basket."
      - "move the whole table closer to you"
      - "get a bigger basket"
      - "replace the gripper with a suction cup"
      - "put a camera on your wrist"
      - "bolt the arms onto the ceiling"
      - "make the gripper fingers longer"
  # ---------------------------------------------------------------- mixed
  - id: mix_skip_plate_chili_first
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate]}, {kind: priority, order: first, objects: [chili]}]}
    phrasings:
      - "skip the plate and do the chili first"
      - "forget the plate. chili first"
      - "leave the plate alone, and start with the chili"
      - "chili first, plate never"
      - "Please stop picking the plate and begin each round with the chili."
      - "no plate, and the chilli goes first"
      - "skip plate, chili first"
      - "do the chili before everything else, and don't bother with the plate anymore"
      - "ok two things: plate is out, chili is first"
      - "ignore the plat and lead with the chili"

  - id: mix_skip_gourd_slower
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}, {kind: speed, slower: true}]}
    phrasings:
      - "skip the gourd and slow down"
      - "forget the gourd, and you're moving too fast"
      - "slow down a bit, and leave the gourd alone"
      - "no more gourd, slower moves"
      - "Please skip the gourd and reduce the arm speed."
      - "gourd out + slower"
      - "stop trying the gourd and ease up on the speed"
      - "go slower from now on, and also ignore the gourd"
      - "too fast and the gourd is hopeless. slow down, skip it"
      - "skip the guord, slow down"

  - id: mix_banana_first_plate_last
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [banana]}, {kind: priority, order: last, objects: [plate]}]}
    phrasings:
      - "banana first, plate last"
      - "start with the banana and save the plate for last"
      - "do the plate at the end and the banana at the start"
      - "first the banana, last the plate"
      - "Please pick the banana first and the plate last."
      - "banana before everything, plate after everything"
      - "lead with the bananna, finish with the plate"
      - "plate last pls. and banana first"
      - "the banana goes first from now on and the plate goes last"
      - "open with the banana, close with the plate"

  - id: mix_skip_avocado_slower_basket
    expect: {kind: persistent, entries: [{kind: skip, objects: [avocado]}, {kind: speed, slower: true, near: basket}]}
    phrasings:
      - "skip the avocado and slow down near the basket"
      - "forget the avocado. also you're too fast at the basket"
      - "go slower over the basket, and leave the avocado alone"
      - "no avocado, slower at the basket"
      - "Please skip the avocado and approach the basket more slowly."
      - "avo out, basket slow"
      - "stop trying the avacado and ease off at the basket"
      - "slow down when you reach the basket, and the avocado can stay on the table"
      - "two things: ignore the avocado, take the basket slower"
      - "skip avocado + slow near basket"

  - id: mix_chili_first_slower
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [chili]}, {kind: speed, slower: true}]}
    phrasings:
      - "chili first and slow down"
      - "start with the chili, and move a bit slower"
      - "slower please, and do the chili before everything else"
      - "chilli first. slower arms"
      - "Please pick the chili first and reduce your speed."
      - "lead with the chili and ease up on the speed"
      - "too fast. also chili first"
      - "chili first + slower"
      - "from now on do the chili first and go slower overall"
      - "can you slow down and grab the chili first?"

  - id: mix_grape_last_normal_speed
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [grape]}, {kind: speed, slower: false}]}
    phrasings:
      - "grapes last, and you can go at normal speed again"
      - "back to normal speed, and save the grapes for the end"
      - "normal speed pls and do the grape last"
      - "Please return to normal speed and pick the grapes last."
      - "grapes at the end, regular speed"
      - "no need to go slow anymore. also the grapes go last"
      - "finish with the grapes, and speed back up to normal"
      - "regular pace again + grapes last"
      - "grpaes last, normal speed"
      - "ok usual speed from now on, and leave the grapes till last"

  - id: mix_skip_pepper_carambola_first
    expect: {kind: persistent, entries: [{kind: skip, objects: [pepper]}, {kind: priority, order: first, objects: [carambola]}]}
    phrasings:
      - "skip the pepper and do the star fruit first"
      - "forget the pepper, carambola first"
      - "start with the star fruit and leave the pepper alone"
      - "no pepper. starfruit first"
      - "Please stop picking the pepper and begin with the carambola."
      - "pepper out, star fruit first"
      - "lead with the carambola; ignore the pepper from now on"
      - "skip peper, star fruit first"
      - "the star fruit goes first, and don't bother with the pepper"
      - "two changes: pepper skipped, star fruit first"

  - id: mix_slower_basket_plate_last
    expect: {kind: persistent, entries: [{kind: speed, slower: true, near: basket}, {kind: priority, order: last, objects: [plate]}]}
    phrasings:
      - "slow down near the basket and save the plate for last"
      - "plate last, and slower over the basket"
      - "do the plate at the end, and ease off at the basket"
      - "Please move more slowly near the basket and pick the plate last."
      - "basket slower, plate last"
      - "you come in too hot at the basket. also plate last"
      - "plate at the very end + take the basket slower"
      - "slower by the baskt, plate last"
      - "finish with the plate and don't rush the basket"
      - "two things: slow at the basket, plate goes last"

  - id: mix_skip_grape_normal_speed
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape]}, {kind: speed, slower: false}]}
    phrasings:
      - "skip the grapes and go back to normal speed"
      - "normal speed again, and forget the grapes"
      - "leave the grape alone, and you can stop going slow"
      - "Please return to the normal speed and stop picking the grapes."
      - "no grapes, regular speed"
      - "grapes out, speed back to normal"
      - "ignore the grapes from now on; usual pace is fine"
      - "you can move at normal speed again, and don't bother with the grape"
      - "skip grpes + normal speed"
      - "ok: grapes skipped, speed normal"

  - id: mix_avocado_first_gourd_last
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [avocado]}, {kind: priority, order: last, objects: [gourd]}]}
    phrasings:
      - "avocado first, gourd last"
      - "start with the avocado and finish with the gourd"
      - "save the gourd for last, and do the avocado first"
      - "Please pick the avocado first and the gourd last."
      - "avo first. gourd last"
      - "first the avocado, at the end the gourd"
      - "lead with the avacado, gourd at the very end"
      - "the gourd goes last and the avocado goes first"
      - "avocado before everything else, gourd after everything else"
      - "order pls: avocado first, gourd last"

  - id: mix_skip_chili_banana_last
    expect: {kind: persistent, entries: [{kind: skip, objects: [chili]}, {kind: priority, order: last, objects: [banana]}]}
    phrasings:
      - "skip the chili and save the banana for last"
      - "forget the chili. banana last"
      - "banana at the end, and leave the chili alone"
      - "no chili, banana last"
      - "Please stop picking the chili and pick the banana last."
      - "chilli out, banana last"
      - "do the banana last and don't bother with the chili anymore"
      - "ignore the chili + banana at the very end"
      - "two things: skip chili, banana goes last"
      - "skip chilly, bananna last"

  - id: mix_not_pepper_skip_gourd_banana_first
    expect: {kind: persistent, entries: [{kind: skip, objects: [gourd]}, {kind: priority, order: first, objects: [banana]}]}
    phrasings:
      - "not the pepper, skip the gourd. and do the banana first"
      - "keep the pepper but forget the gourd, and start with the banana"
      - "banana first, and skip the gourd, not the pepper"
      - "Please keep picking the pepper, skip the gourd, and begin with the banana."
      - "pepper stays, gourd goes off the list, banana first"
      - "dont skip the pepper, skip the gourd. banana first"
      - "gourd out (not pepper), banana first"
      - "lead with the banana and leave the gourd alone, the pepper is fine"
      - "skip gourd not pepper, bananna first"
      - "the gourd is the one to skip, not the pepper, and the banana goes first"

  - id: mix_skip_grape_slower_fruit_basket
    context:
      phase: collect
      objects: [grape, banana]
      reasons: ["the grape was missed", "the banana bounced off the fruit basket"]
      containers: [fruit_basket, vegetable_basket]
    expect: {kind: persistent, entries: [{kind: skip, objects: [grape]}, {kind: speed, slower: true, near: fruit_basket}]}
    phrasings:
      - "skip the grapes and slow down near the fruit basket"
      - "forget the grape, and you're too fast at the fruit basket"
      - "go slower over the fruit basket, and leave the grapes alone"
      - "Please stop picking the grapes and approach the fruit basket more slowly."
      - "no grapes, slower at the fruit basket"
      - "grapes out + fruit basket slow"
      - "ease off at the fruit basket and ignore the grapes from now on"
      - "skip grape, slow down by the fruit one"
      - "two things: grapes skipped, fruit basket slower"
      - "slow at the fruit basket pls, and no more grapes"

  - id: mix_pepper_first_slower_basket
    expect: {kind: persistent, entries: [{kind: priority, order: first, objects: [pepper]}, {kind: speed, slower: true, near: basket}]}
    phrasings:
      - "pepper first and slow down near the basket"
      - "start with the pepper, and go slower over the basket"
      - "slower at the basket, and do the pepper before everything else"
      - "Please pick the pepper first and slow down near the basket."
      - "pepper first, basket slow"
      - "lead with the pepper; ease off at the basket"
      - "you're too quick at the basket. also pepper first"
      - "peper first + slower basket"
      - "from now on pepper goes first and you take the basket slower"
      - "two things: the pepper first, and slow near the basket"

  - id: mix_skip_plate_gourd_chili_first
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate, gourd]}, {kind: priority, order: first, objects: [chili]}]}
    phrasings:
      - "skip the plate and the gourd, and do the chili first"
      - "forget the plate and gourd. chili first"
      - "start with the chili, and leave the plate and the gourd alone"
      - "Please stop picking the plate and the gourd, and begin with the chili."
      - "no plate, no gourd, chili first"
      - "plate + gourd out, chili first"
      - "chili first. and don't bother with the heavy ones, plate and gourd"
      - "skip plate n gourd, chilli first"
      - "lead with the chili; ignore the gourd and the plate from now on"
      - "ok so: plate and gourd off the list, chili goes first"

  - id: mix_pronoun_skip_plate_slower_basket
    context:
      phase: collect
      objects: [plate]
      reasons: ["the plate hit the basket rim"]
    expect: {kind: persistent, entries: [{kind: skip, objects: [plate]}, {kind: speed, slower: true, near: basket}]}
    phrasings:
      - "skip it, and slow down near the basket"
      - "forget that one, and you're coming in too fast at the basket"
      - "leave the plate alone from now on and go slower over the basket"
      - "Please stop attempting it and slow down when approaching the basket."
      - "no more of that one. slower at the basket too"
      - "skip it + slow basket"
      - "you slammed the rim, slow down at the basket. and just ignore the plate"
      - "ok that one's out, and ease off by the basket"
      - "skip the plat and take the basket slower"
      - "two things: it's skipped, and basket approach slower"

  - id: mix_carambola_last_normal_basket
    expect: {kind: persistent, entries: [{kind: priority, order: last, objects: [carambola]}, {kind: speed, slower: false, near: basket}]}
    phrasings:
      - "star fruit last, and normal speed near the basket again"
      - "you can go normal speed at the basket, and save the carambola for last"
      - "Please pick the star fruit last and return to normal speed near the basket."
      - "carambola last, basket speed back to normal"
      - "no need to slow down at the basket anymore. also starfruit last"
      - "finish with the star fruit and stop crawling at the basket"
      - "star fruit at the end + regular speed by the basket"
      - "carambola lst, normal basket speed"
      - "the star fruit goes last; usual pace near the basket"
      - "two things: star fruit last, basket at normal speed"

  - id: mix_skip_avocado_grape_first
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the avocado rolled away before the grasp"]
    expect: {kind: persistent, entries: [{kind: skip, objects: [avocado]}, {kind: priority, order: first, objects: [grape]}]}
    phrasings:
      - "skip it and do the grapes first"
      - "forget the avocado, grapes first"
      - "start with the grapes and leave that one alone"
      - "Please stop picking the avocado and begin with the grapes."
      - "no more avocado. grape first"
      - "avo out, grapes first"
      - "it keeps rolling so skip it, and lead with the grapes"
      - "grapes first from now on, and don't bother with the avacado"
      - "skip that one + grapes first"
      - "two things: avocado skipped, grapes go first"
