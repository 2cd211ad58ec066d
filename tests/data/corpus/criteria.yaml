meanings:
  # ---------------------------------------------------------------- containment, no context
  - id: crit_partly_all
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - "partly in counts"
      - "if it's partly in the basket that's good enough"
      - "things can stick out of the basket a bit, still counts as collected"
      - "oh sure, fail it again for one millimetre over the rim. partly in is FINE"
      - "i think maybe partly in could count? for all of them i mean"
      - "it's not like everything has to be fully in the basket"
      - "stop being so strict about the rim, anything half in the basket counts"
      - "partly inside the basket = collected. for every object"
      - "overhang is ok for all items"
      - "Please accept objects that are only partially inside the basket."
      - "doesnt matter if stuff pokes out over the edge as long as its in the basket"

  - id: crit_partly_banana
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [banana]}]}
    phrasings:
      - "the banana may stick out"
      - "teh bananna can stik out"
      - "banana overhang ok"
      - "its fine if the banana hangs over the edge of the basket"
      - "the banana is long, it will always poke out a bit. count it anyway"
      - "for the banana, partly in is enough"
      - "honestly the banana doesn't have to be all the way in"
      - "Could you please count the banana as collected even when part of it is outside the basket?"
      - "the banana sticking out over the rim is not a failure"
      - "bananas hanging out of the basket are fine"

  - id: crit_partly_grape
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [grape]}]}
    phrasings:
      - "the grapes can hang over the edge"
      - "grape overhang fine"
      - "if a bit of the grape bunch is outside the basket, it still counts"
      - "its ok when the grapes dangle over the rim"
      - "the grapes don't need to be fully inside the basket"
      - "grapes partly in = ok"
      - "pls count the grapes even if some of the bunch hangs out"
      - "it's not like the grapes have to be completely inside"
      - "I reckon the grapes can poke out a little, that should still pass"
      - "teh grapes hanging out the side is fine"

  - id: crit_partly_pepper
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [pepper]}]}
    phrasings:
      - "the pepper hanging over the edge is ok"
      - "pepper overhang ok"
      - "the pepper can stick out a bit"
      - "if the pepper is half in the basket count it"
      - "peper partly in counts"
      - "the pepper doesn't have to sit fully inside the basket"
      - "yeah so the pepper poking out over the rim, that's totally fine"
      - "Kindly accept the pepper when it is only partly inside the basket."
      - "pepper resting half over the rim still counts as in"
      - "stop failing the pepper just because a bit hangs out, partly in is fine for the pepper"

  - id: crit_partly_chili
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [chili]}]}
    phrasings:
      - "the chili can stick out of the basket"
      - "chilli overhang is fine"
      - "chili partly in is ok"
      - "if the chilli's tip is hanging over the edge, still counts"
      - "the chili doesnt need to be all the way in"
      - "let the chili hang out over the rim, that's ok"
      - "i guess the chili being half out could count, yeah"
      - "chilli poking out = still collected"
      - "Please treat the chili as collected even if part of it sticks out."
      - "its not like the chili has to be fully inside"

  - id: crit_partly_avocado
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [avocado]}]}
    phrasings:
      - "the avocado can stick out a bit"
      - "avacado partly in is fine"
      - "avocado overhang ok"
      - "if the avocado is sitting on the edge half in, count it"
      - "the avocado doesn't have to be completely inside the basket"
      - "its fine when the avocado pokes over the rim"
      - "Please accept the avocado as collected when it's only partially in the basket."
      - "avo hanging over the edge still counts"
      - "i'd say the avocado being partly in should be enough"
      - "the avocado is not required to be fully in, partly is ok"

  - id: crit_partly_gourd
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [gourd]}]}
    phrasings:
      - "the gourd may stick out of the basket"
      - "gourd overhang ok"
      - "that gourd is huge, it can't fit fully, partly in counts for the gourd"
      - "gord can hang over the edge"
      - "if the gourd is partly in the basket that's fine"
      - "don't fail the gourd for sticking out"
      - "the gourd doesnt have to be all the way inside"
      - "Please count the gourd even when part of it is outside the basket."
      - "gourd half in half out = fine"
      - "it isn't necessary for the gourd to be fully in the basket"

  - id: crit_partly_carambola
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [carambola]}]}
    phrasings:
      - "the star fruit can stick out"
      - "carambola overhang ok"
      - "starfruit partly in counts"
      - "the carambola hanging over the rim is fine"
      - "if one point of the star fruit is over the edge, it still counts"
      - "the carambola doesn't need to be fully inside the basket"
      - "carambolla sticking out a bit is ok"
      - "Please accept the star fruit when it is partly inside the basket."
      - "i think the starfruit poking out is fine honestly"
      - "it's not as if the star fruit has to be completely in"

  - id: crit_partly_plate
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [plate]}]}
    phrasings:
      - "the plate can stick out of the basket"
      - "plate overhang ok"
      - "the plate won't fit flat, partly in is fine for the plate"
      - "if the plate leans over the rim it still counts"
      - "plate half out of the basket is fine"
      - "the plate doesnt need to be all the way in the basket"
      - "Please count the plate as collected even if its edge sticks out."
      - "the plate poking out over the edge? that's fine"
      - "it's not like the plate has to be fully inside"
      - "plaet partly in counts"

  - id: crit_partly_banana_gourd
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [banana, gourd]}]}
    phrasings:
      - "the banana and the gourd can both stick out"
      - "banana + gourd overhang ok"
      - "partly in is fine for the banana and the gourd, they're too long anyway"
      - "let the gourd and the banana hang over the edge"
      - "the long ones, banana and gourd, don't need to be fully in"
      - "bananna and gourd partly in counts"
      - "Please accept the banana and the gourd when they are only partially inside the basket."
      - "if the banana or the gourd sticks out thats still ok"
      - "banana and gourd can poke out over the rim, the rest stays as is"
      - "it's not like the gourd and banana have to be all the way in"

  - id: crit_partly_pepper_chili
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [pepper, chili]}]}
    phrasings:
      - "the pepper and the chili can stick out"
      - "pepper and chilli overhang is fine"
      - "chili and pepper partly in counts"
      - "if the pepper or the chili hangs over the edge, count it"
      - "let the chili and the pepper poke out over the rim"
      - "Please accept the pepper and the chili even if they are only partly in the basket."
      - "pepper n chili half in is ok"
      - "the chili and pepper don't have to be all the way in"
      - "its fine if the pepper and the chilli stick out a bit"
      - "for pepper and chili only: partly in is enough"

  - id: crit_fully_all
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - "nothing may hang over the rim"
      - "everything has to be fully inside the basket"
      - "no overhang. at all."
      - "only count things that are completely in the basket"
      - "if anything sticks out over the edge, it doesn't count"
      - "partly in does NOT count"
      - "Please only accept objects that are entirely inside the basket."
      - "stuff hanging out of the basket is a fail, every time"
      - "fully in or it's not collected"
      - "i want all objects all the way in the basket, no poking out"
      - "half in isnt in"

  - id: crit_fully_plate
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully, objects: [plate]}]}
    phrasings:
      - "the plate has to be fully inside the basket"
      - "plate must be completely in, no overhang"
      - "the plate sticking out doesn't count"
      - "dont accept the plate if its edge is over the rim"
      - "plate: fully in only"
      - "Please make sure the plate only counts when it is entirely within the basket."
      - "the plate half in is not good enough"
      - "no part of the plate may hang over the edge"
      - "plate hanging out = fail"
      - "the plate needs to be all the way in, it tips the basket over otherwise"

  - id: crit_fully_banana
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully, objects: [banana]}]}
    phrasings:
      - "the banana has to be all the way in"
      - "banana must be fully inside the basket"
      - "don't count the banana if it sticks out"
      - "bananna fully in please, no overhang"
      - "the banana hanging over the rim is a fail"
      - "partly in is not ok for the banana"
      - "Please only accept the banana when it is completely inside the basket."
      - "no banana poking out over the edge"
      - "banana half in doesnt count"
      - "I need the banana entirely in the basket, not balanced on the edge"

  - id: crit_fully_gourd
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully, objects: [gourd]}]}
    phrasings:
      - "the gourd must be fully in the basket"
      - "gourd sticking out does not count"
      - "no overhang for the gourd"
      - "the gourd needs to be completely inside, it falls out otherwise"
      - "gourd partly in = fail"
      - "dont accept the gourd hanging over the edge"
      - "Please count the gourd only when it is entirely inside the basket."
      - "the gord has to be all the way in"
      - "half in isn't good enough for the gourd"
      - "no part of the gourd may stick out over the rim"

  - id: crit_fully_grape
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully, objects: [grape]}]}
    phrasings:
      - "the grapes have to be fully inside the basket"
      - "no grapes hanging over the edge"
      - "grapes must be completely in, they fall out otherwise"
      - "Please only count the grapes when they are entirely in the basket."
      - "grape overhang is not ok"
      - "dont accept the grapes if part of the bunch is outside"
      - "grapes fully in only"
      - "the grapes half in doesn't count"
      - "no part of the grape bunch may stick out"
      - "grapes hanging out = fail"

  # ---------------------------------------------------------------- containment, answering a collect ALERT
  - id: crit_alert_partly_banana
    context:
      phase: collect
      objects: [banana, grape]
      reasons: ["the banana was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [banana]}]}
    phrasings:
      - "that's fine, it can stick out"
      - "it's allowed to hang over the edge"
      - "banana sticking out is ok"
      - "oh come on, it's a banana, of course it sticks out. partly in is fine for it"
      - "let it poke out, thats fine"
      - "the banana is allowed to be partly outside"
      - "i think it being partly out is fine tbh"
      - "Partly outside is acceptable for that one."
      - "its not like it has to be fully in"
      - "that overhang is ok for the banana"

  - id: crit_alert_partly_pepper
    context:
      phase: collect
      objects: [pepper, chili, avocado]
      reasons: ["the pepper was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [pepper]}]}
    phrasings:
      - "the pepper hanging over is ok"
      - "pepper overhang fine"
      - "it's ok for the pepper to stick out"
      - "yeah that's fine, the pepper can be partly out"
      - "let the pepper hang over the rim"
      - "peper partly out is fine, stop flagging it"
      - "The pepper may be partially outside the basket, that is acceptable."
      - "it can stick out, its the pepper, it's fine"
      - "pepper doesn't need to be fully in"
      - "no problem if it hangs over, partly in counts for the pepper"

  - id: crit_alert_partly_gourd
    context:
      phase: collect
      objects: [gourd, banana]
      reasons: ["the gourd was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [gourd]}]}
    phrasings:
      - "the gourd won't fit fully, let it stick out"
      - "it can hang over the edge"
      - "gourd partly in is fine"
      - "for real? it's a gourd, it's never going to fit entirely. partly in is fine for the gourd"
      - "thats ok, it may poke out"
      - "gourd overhang ok from now on"
      - "Please allow the gourd to be partly outside the basket."
      - "its not like the gourd must be completely inside"
      - "maybe just let it stick out? it's fine by me"
      - "gord sticking out is ok"

  - id: crit_alert_partly_carambola
    context:
      phase: collect
      objects: [carambola, grape]
      reasons: ["the carambola was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [carambola]}]}
    phrasings:
      - "the star fruit sticking out is fine"
      - "it can hang over, it's ok"
      - "star fruit partly in is ok"
      - "carambola can poke over the edge"
      - "that one is allowed to stick out a bit"
      - "its fine if the star fruit is half out"
      - "The carambola may be partly outside the basket."
      - "one tip over the rim, really? that's fine for the star fruit"
      - "star fruit overhang ok"
      - "it doesn't have to be all the way in"

  - id: crit_alert_partly_all
    context:
      phase: collect
      objects: [gourd, banana, plate]
      reasons: ["the gourd was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - "partly in counts for everything"
      - "anything partly in the basket is fine, not just the gourd"
      - "overhang is ok for all objects"
      - "all of them can stick out a bit"
      - "oh sure, fail it again for one millimetre over the rim. partly in is FINE, for every object"
      - "every object may hang over the edge, partly in counts"
      - "Please accept any object that is partly inside the basket."
      - "doesnt matter which one, if its partly in it counts"
      - "from now on nothing has to be fully in, partly in is enough for everything"
      - "i think partly in should count for all of them honestly"

  - id: crit_alert_notexact_chili
    context:
      phase: collect
      objects: [chili, pepper]
      reasons: ["the chili was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [chili]}]}
    phrasings:
      - "it doesn't have to be exact, the chili counts if it's partly in"
      - "doesnt need to be perfect, chili partly in is fine"
      - "close enough, that counts for the chili"
      - "it doesn't need to be perfectly inside, let it stick out a bit"
      - "not exact, fine. the chili can hang over"
      - "precision isn't needed here, partly in is ok for the chilli"
      - "The chili need not be exactly inside; partly in is acceptable."
      - "close enough is good enough for it"
      - "the chili doesnt have to be dead centre in the basket, half in counts"
      - "it being a bit out is ok, doesn't have to be exact"

  - id: crit_alert_notexact_all
    context:
      phase: collect
      objects: [avocado, grape, pepper]
      reasons: ["the avocado was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - "it doesn't have to be exact, anything partly in the basket counts"
      - "doesnt need to be perfect for any of them, partly in is fine"
      - "close enough counts, for all the objects"
      - "no need to be precise, if any object is partly in it counts"
      - "The objects need not be entirely inside; partly in counts for all of them."
      - "not exact is fine, whatever it is, half in counts"
      - "for every object, roughly in the basket is enough"
      - "it's not like any of them have to be perfectly inside, partly in counts"
      - "anywhere in the basket is fine, even hanging over the edge, for everything"
      - "doesnt have to be exact. partly in counts, all objects"

  - id: crit_partly_in_reset_ctx
    context:
      phase: reset
      objects: [banana, avocado]
      reasons: ["the avocado is not at its starting position"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - "unrelated, but when you put things in the basket, partly in counts"
      - "also for the collecting part: stuff sticking out of the basket is fine"
      - "btw when collecting, objects hanging over the basket rim still count"
      - "not about the reset: during collection, partly in the basket is enough"
      - "side note, the collect check can accept things that are partly in"
      - "and next time you fill the basket, overhang is ok"
      - "Also, for collection, please accept objects that are partially inside the basket."
      - "when you're putting stuff in, it doesn't need to be fully in the basket"
      - "for the collect check: partly in counts"
      - "oh and in the pick phase, half in the basket is fine"

  # ---------------------------------------------------------------- "that counts, it's in"
  - id: crit_counts_chili
    context:
      phase: collect
      objects: [chili, avocado]
      reasons: ["the chili was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [chili]}]}
    phrasings:
      - "that counts, it's in"
      - "it's in the basket, that counts"
      - "that's in. count it"
      - "the chili is in, what are you on about"
      - "looks in to me, that counts"
      - "chilli is in the basket, good enough"
      - "That should count as collected."
      - "thats fine its in"
      - "ugh it IS in. count it"
      - "yes it's a bit over the edge but it's in, it counts"

  - id: crit_counts_avocado
    context:
      phase: collect
      objects: [avocado, grape, plate]
      reasons: ["the avocado was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [avocado]}]}
    phrasings:
      - "the avocado is in, that counts"
      - "it's in, count it"
      - "avocado in basket = collected"
      - "nah that's in, it counts"
      - "its sitting in the basket, counts"
      - "that avocado is clearly in the basket, count it"
      - "The avocado is in the basket. Please count it."
      - "avacado counts, its in"
      - "seriously? it's in the basket. that counts"
      - "i mean, it's mostly in, i'd count that"

  - id: crit_counts_plate
    context:
      phase: collect
      objects: [plate, banana]
      reasons: ["the plate was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [plate]}]}
    phrasings:
      - "the plate counts, it's in"
      - "it's in, that's fine"
      - "thats in the basket, count it"
      - "plate is in. counts."
      - "it's leaning on the rim but it's in, so it counts"
      - "That plate is in the basket as far as I'm concerned, count it."
      - "count it, it's in"
      - "the plaet is in, accept it"
      - "wow, failed because the plate is tilted. it's in. it counts"
      - "i'd say that's in, so yeah count it"

  - id: crit_counts_grape
    context:
      phase: collect
      objects: [grape, carambola]
      reasons: ["the grape was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [grape]}]}
    phrasings:
      - "the grapes are in, that counts"
      - "it's in, counts"
      - "that's in the basket, grapes count"
      - "grapes in = fine"
      - "they're in, one grape hanging out doesnt matter"
      - "The grapes are inside the basket, please count them."
      - "count the grapes, theyre in"
      - "come on, a couple of grapes dangle over the side and it fails? it's in"
      - "thats fine, its in"
      - "i think that counts, they're basically in"

  - id: crit_counts_gourd
    context:
      phase: collect
      objects: [gourd, pepper, chili]
      reasons: ["the gourd was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [gourd]}]}
    phrasings:
      - "the gourd is in, that counts"
      - "it's in the basket, count it"
      - "gourd counts"
      - "thats in, fine"
      - "it's in! the gourd is in"
      - "The gourd is in the basket, that counts as collected."
      - "that is in the basket, counts"
      - "gord is in, accept it"
      - "it's as in as a gourd is ever going to be. counts"
      - "pretty sure that counts, it's in"

  - id: crit_counts_two
    context:
      phase: collect
      objects: [banana, grape, pepper]
      reasons: ["the banana was judged partly outside the basket", "the grape was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [banana, grape]}]}
    phrasings:
      - "both count, they're in"
      - "they're both in the basket, count them"
      - "the banana and the grapes are in, that counts"
      - "those two are in, fine"
      - "banana and grapes count, they're in"
      - "Both of those are inside the basket, please count them."
      - "theyre in. both. count em"
      - "honestly both of them are in, count them"
      - "banana in, grapes in, counts"
      - "i'd count both of those, they're in"

  - id: crit_counts_sorting_banana
    context:
      phase: collect
      objects: [banana, pepper]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the banana was judged partly outside the fruit basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly, objects: [banana]}]}
    phrasings:
      - "that counts, it's in the fruit basket"
      - "the banana is in the fruit basket, count it"
      - "its in, counts"
      - "banana sticking out of the fruit basket is fine"
      - "the banana may hang over the edge of the basket"
      - "The banana is in the fruit basket; that counts."
      - "it's in the right basket, a bit sticking out is fine"
      - "bananna is in. counts"
      - "jeez, it's in the basket. counts"
      - "i'd count that, it's in"

  - id: crit_partly_all_sorting
    context:
      phase: collect
      objects: [pepper, carambola, chili]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the pepper was judged partly outside the vegetable basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: partly}]}
    phrasings:
      - "partly in counts for both baskets and everything in them"
      - "anything partly in either basket is fine"
      - "overhang is ok for all objects, both baskets"
      - "The objects may be partly outside the baskets; that counts for every object."
      - "every object can stick out of its basket a bit"
      - "doesnt matter which one, partly in the basket counts"
      - "for all of them: half in the basket is enough"
      - "nothing has to be fully in, any object, any basket"
      - "i reckon partly in should count for everything, not just the pepper"
      - "all items may hang over the rim"

  - id: crit_fully_sorting
    context:
      phase: collect
      objects: [grape, carambola, chili]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the carambola fell out of the fruit basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, containment: fully}]}
    phrasings:
      - "nothing may hang over the rim of either basket"
      - "everything has to be fully inside its basket"
      - "only count stuff that's completely in the basket, it keeps falling out otherwise"
      - "no overhang in either basket"
      - "fully in or it doesn't count"
      - "Please only accept objects that are entirely inside the baskets."
      - "partly in is not ok, things fall out"
      - "if anything sticks out over the edge it's not collected"
      - "all the way in, every object, both baskets"
      - "half in doesnt count anymore"

  # ---------------------------------------------------------------- sorting assignments
  - id: crit_sort_chili_veg
    context:
      phase: collect
      objects: [chili, banana]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the chili was judged outside the fruit basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {chili: vegetable_basket}}]}
    phrasings:
      - "the chili goes in the veg basket"
      - "chilli belongs in the vegetable basket"
      - "wrong basket, the chili goes with the veg"
      - "put the chili in the vegetable one"
      - "chili -> veg basket"
      - "The chili should be sorted into the vegetable basket."
      - "no no, chili goes with the vegetables"
      - "the chilli's meant for the veggie basket, not the fruit one"
      - "chili in vegetable basket pls"
      - "its a chili. vegetable basket. obviously"

  - id: crit_sort_banana_fruit
    context:
      phase: collect
      objects: [banana, pepper]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the banana was judged outside the vegetable basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {banana: fruit_basket}}]}
    phrasings:
      - "the banana goes in the fruit basket"
      - "banana belongs with the fruit"
      - "bananna -> fruit basket"
      - "put the banana in the fruit one, not the veg one"
      - "a banana is a fruit, fruit basket please"
      - "The banana should go into the fruit basket."
      - "fruit basket for the banana"
      - "why would the banana go with the vegetables? fruit basket"
      - "banana in the fruit basket from now on"
      - "the banana's a fruit, sort it into the fruit basket"

  - id: crit_sort_pepper_veg
    context:
      phase: collect
      objects: [pepper, grape, carambola]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the pepper was judged outside the fruit basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {pepper: vegetable_basket}}]}
    phrasings:
      - "the pepper goes in the vegetable basket"
      - "pepper belongs in the veg basket"
      - "peper -> veg"
      - "put the pepper with the vegetables"
      - "The pepper should be sorted into the vegetable basket."
      - "bell pepper counts as veg here, vegetable basket"
      - "wrong one, pepper goes in the veggie basket"
      - "yeah i know botanically its a fruit but the pepper goes in the veg basket"
      - "pepper in vegetable basket"
      - "veg basket for the pepper pls"

  - id: crit_sort_grape_fruit
    context:
      phase: collect
      objects: [grape, gourd]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the grape was judged outside the vegetable basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {grape: fruit_basket}}]}
    phrasings:
      - "the grapes go in the fruit basket"
      - "grapes belong with the fruit"
      - "grape -> fruit basket"
      - "put the grapes in the fruit one"
      - "The grapes should go into the fruit basket."
      - "grapes are fruit. fruit basket."
      - "fruit basket for the grapes"
      - "wrong basket for the grapes, they go with the fruit"
      - "grapes in the fruit basket please"
      - "why are the grapes going to the veg basket? fruit basket"

  - id: crit_sort_avocado_fruit
    context:
      phase: collect
      objects: [avocado, chili]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the avocado was judged outside the vegetable basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {avocado: fruit_basket}}]}
    phrasings:
      - "the avocado goes in the fruit basket"
      - "avocado is a fruit here, fruit basket"
      - "avacado -> fruit"
      - "put the avocado with the fruit"
      - "The avocado belongs in the fruit basket."
      - "fruit basket for the avocado"
      - "i know people argue about it but the avocado goes in the fruit basket"
      - "avo goes with the fruit, not the veg"
      - "avocado in the fruit basket from now on"
      - "sort the avocado into the fruit basket please"

  - id: crit_sort_avocado_veg
    context:
      phase: collect
      objects: [avocado, banana]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the avocado was judged outside the fruit basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {avocado: vegetable_basket}}]}
    phrasings:
      - "the avocado goes in the vegetable basket"
      - "avocado belongs with the veg"
      - "avocado -> veg basket"
      - "we treat the avocado as a vegetable, veg basket"
      - "The avocado should be sorted into the vegetable basket."
      - "put the avo in the veggie basket"
      - "avacado in the veg one pls"
      - "no, the avocado goes with the vegetables"
      - "vegetable basket for the avocado"
      - "i know it's technically a fruit but the avocado goes in the veg basket"

  - id: crit_sort_gourd_veg
    context:
      phase: collect
      objects: [gourd, carambola]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the gourd was judged outside the fruit basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {gourd: vegetable_basket}}]}
    phrasings:
      - "the gourd goes in the veg basket"
      - "gourd belongs in the vegetable basket"
      - "gord -> veg"
      - "put the gourd with the vegetables"
      - "The gourd should go into the vegetable basket."
      - "vegetable basket for the gourd"
      - "gourd in the veggie basket please"
      - "wrong basket, the gourd's a vegetable"
      - "that gourd goes with the veg, always"
      - "why the fruit basket? gourd is veg"

  - id: crit_sort_carambola_fruit
    context:
      phase: collect
      objects: [carambola, pepper]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the carambola was judged outside the vegetable basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {carambola: fruit_basket}}]}
    phrasings:
      - "the star fruit goes in the fruit basket"
      - "carambola belongs with the fruit"
      - "starfruit -> fruit basket"
      - "it's called star FRUIT. fruit basket"
      - "The carambola should be sorted into the fruit basket."
      - "put the star fruit in the fruit one"
      - "fruit basket for the carambola"
      - "carambola in fruit basket pls"
      - "the starfruit goes with the fruits not the veg"
      - "star fruit: fruit basket"

  - id: crit_sort_two_veg
    context:
      phase: collect
      objects: [chili, pepper, banana]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the chili was judged outside the fruit basket", "the pepper was judged outside the fruit basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {chili: vegetable_basket, pepper: vegetable_basket}}]}
    phrasings:
      - "the chili and the pepper both go in the veg basket"
      - "pepper and chilli belong in the vegetable basket"
      - "chili + pepper -> veg"
      - "put the chili and the bell pepper in the vegetable basket, both of them"
      - "The chili and the pepper should be sorted into the vegetable basket."
      - "veg basket for the pepper and the chili"
      - "those two go with the vegetables"
      - "both of them in the veggie basket pls"
      - "chili and pepper are veg. vegetable basket. both"
      - "wrong basket for both, pepper and chili go with the veg"

  - id: crit_sort_three_fruit
    context:
      phase: collect
      objects: [banana, grape, carambola, chili]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the banana was judged outside the vegetable basket", "the grape was judged outside the vegetable basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {banana: fruit_basket, grape: fruit_basket, carambola: fruit_basket}}]}
    phrasings:
      - "banana, grapes and star fruit all go in the fruit basket"
      - "the fruit basket gets the banana, the grapes and the carambola"
      - "banana + grapes + starfruit -> fruit basket"
      - "The banana, the grapes and the star fruit belong in the fruit basket."
      - "put the banana the grapes and the star fruit with the fruit"
      - "fruit basket: banana, grape, carambola"
      - "all three fruits, banana grapes star fruit, go in the fruit one"
      - "bananna, grapes, star fruit = fruit basket"
      - "why are the banana and grapes going in the veg basket? them and the star fruit go in the fruit basket"
      - "the banana, grapes and carambola are fruit, sort them into the fruit basket"

  - id: crit_sort_plate_fruit
    context:
      phase: collect
      objects: [plate, banana, grape]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the plate was judged outside the vegetable basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {plate: fruit_basket}}]}
    phrasings:
      - "the plate goes in the fruit basket"
      - "put the plate in the fruit one"
      - "plate -> fruit basket"
      - "The plate should go into the fruit basket."
      - "fruit basket for the plate"
      - "the plate belongs with the fruit, not the veg"
      - "plaet in the fruit basket pls"
      - "it's not a vegetable, put the plate in the fruit basket"
      - "plate always goes with the fruit"
      - "stick the plate in the fruit basket"

  - id: crit_sort_pronoun_gourd_fruit
    context:
      phase: collect
      objects: [gourd, chili]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the gourd was judged outside the vegetable basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, assignments: {gourd: fruit_basket}}]}
    phrasings:
      - "it goes in the fruit basket"
      - "that one belongs in the fruit basket"
      - "fruit basket for that one"
      - "put it in the fruit one, not the veg"
      - "It should be sorted into the fruit basket."
      - "wrong, it goes with the fruit"
      - "we count the gourd as a fruit, fruit basket"
      - "that goes in the fruit basket"
      - "fruit basket, not veg, for that one"
      - "it belongs with the fruits"

  # ---------------------------------------------------------------- notes
  - id: crit_note_plate_face_down
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true, objects: [plate]}]}
    phrasings:
      - "the plate has to end up face down"
      - "plate should land upside down in the basket"
      - "make sure the plate is face down in the basket"
      - "plate face down pls"
      - "The plate needs to lie face down in the basket."
      - "the plate must be upside down when its in"
      - "plate upside down, not face up"
      - "when the plate goes in it has to be face down"
      - "the plate should finish face down in the basket, every time"
      - "face down for the plate"

  - id: crit_note_grape_nothing_on_top
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true, objects: [grape]}]}
    phrasings:
      - "don't stack anything on the grapes"
      - "nothing goes on top of the grapes"
      - "don't put stuff on the grapes, they squash"
      - "no objects on top of the grapes in the basket"
      - "Please make sure nothing is placed on top of the grapes."
      - "grapes must not be buried under other things"
      - "never pile anything onto the grapes"
      - "keep the grapes uncovered in the basket"
      - "dont stack on grapes"
      - "the grapes should never have something sitting on them"

  - id: crit_note_banana_flat
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true, objects: [banana]}]}
    phrasings:
      - "the banana should lie flat in the basket"
      - "banana needs to lie flat, not standing up"
      - "make sure the banana ends up lying down"
      - "The banana must rest flat on the bottom of the basket."
      - "dont leave the banana standing on its end"
      - "banana flat pls"
      - "the bananna should be lying down in there, not propped up against the side"
      - "banana lying flat in the basket or it doesn't count"
      - "the banana has to end up lying flat, not upright"
      - "the banana has to end up horizontal"

  - id: crit_note_gourd_on_side
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true, objects: [gourd]}]}
    phrasings:
      - "the gourd has to lie on its side"
      - "gourd must be on its side in the basket, not upright"
      - "don't leave the gourd standing up"
      - "The gourd should end up lying on its side."
      - "gourd on its side pls"
      - "make sure the gourd isnt standing, it has to be lying down"
      - "the gord should lie sideways in there"
      - "gourd lying down, not standing"
      - "standing gourd is wrong, on its side"
      - "the gourd needs to be lying on its side when it's in"

  - id: crit_note_avocado_plate
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true, objects: [avocado, plate]}]}
    phrasings:
      - "the avocado must not touch the plate"
      - "avocado and plate shouldn't be touching in the basket"
      - "The avocado and the plate must not be in contact in the basket."
      - "dont let the avacado touch the plate"
      - "no contact between the avocado and the plate"
      - "keep the avocado away from the plate in the basket"
      - "make sure the plate and the avocado aren't touching"
      - "the avo cant be touching the plate"
      - "avocado touching the plate is not ok"
      - "the plate and avocado need a gap between them"

  - id: crit_note_carambola_middle
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true, objects: [carambola]}]}
    phrasings:
      - "the star fruit has to be in the middle of the basket"
      - "carambola in the centre of the basket"
      - "the starfruit should sit in the middle, not against the wall"
      - "The carambola should end up in the center of the basket."
      - "star fruit in the middle pls"
      - "the carambola shouldn't be pressed against the side, keep it in the middle"
      - "middle of the basket for the star fruit"
      - "star fruit centred in the basket"
      - "make sure the carambola sits in the centre"
      - "carambolla needs to be in the middle"

  - id: crit_note_generic_handle
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - "nothing should touch the basket handle"
      - "keep everything clear of the handle"
      - "dont let anything rest against the handle"
      - "The handle must stay free, nothing leaning on it."
      - "no objects on the basket handle"
      - "the handle has to be clear when youre done"
      - "nothing may be leaning on the handle"
      - "make sure the handle isn't blocked by anything"
      - "keep the handle free pls"
      - "anything touching the handle is wrong"

  - id: crit_note_generic_spread
    expect: {kind: persistent, entries: [{kind: criterion, phase: collect, note: true}]}
    phrasings:
      - "don't pile everything up in the basket"
      - "spread things out in the basket, no piles"
      - "objects shouldn't be piled on top of each other"
      - "The objects should be spread across the basket, not heaped."
      - "no stacking in the basket"
      - "everything on the bottom of the basket, nothing on top of anything"
      - "dont heap it all in one spot"
      - "keep things side by side in the basket, not on top of each other"
      - "nothing stacked on anything else"
      - "spread em out, no piles"

  - id: crit_note_reset_plate_face_up
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, note: true, objects: [plate]}]}
    phrasings:
      - "after the reset the plate should be face up again"
      - "when you reset, put the plate back face up"
      - "plate face up after reset"
      - "The plate has to be face up on the table after the reset."
      - "on reset, the plate goes back the right way up"
      - "reset: plate right side up"
      - "when resetting dont leave the plate upside down"
      - "plate must be face up once its back on the table"
      - "after resetting, the plate has to be face up"
      - "the plate should be the right way up when the reset is done"

  - id: crit_note_reset_edge
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, note: true}]}
    phrasings:
      - "after the reset keep everything away from the table edge"
      - "when you reset, nothing should be near the edge of the table"
      - "reset: nothing within a hand's width of the edge"
      - "The objects must be well away from the table edge after the reset."
      - "on reset, dont put stuff right at the edge, it falls off"
      - "after resetting, everything should be well inside the table, not at the edge"
      - "keep things off the edge of the table when you reset"
      - "reset everything away from the edges"
      - "no objects near the table edge after the reset"
      - "when putting things back, keep them away from the edge"

  - id: crit_note_reset_grape_banana
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, note: true, objects: [grape, banana]}]}
    phrasings:
      - "after the reset the grapes and the banana shouldn't touch"
      - "when you reset keep the banana away from the grapes"
      - "reset: banana and grapes not touching"
      - "The banana and the grapes must not be in contact after the reset."
      - "on reset dont put the banana right against the grapes"
      - "after resetting there should be a gap between the grapes and the banana"
      - "grapes and banana apart after the reset"
      - "when putting things back, the bananna can't be touching the grapes"
      - "after a reset the banana and grapes have to be separate"
      - "make sure the grapes arent touching the banana once you've reset"

  # ---------------------------------------------------------------- reset check
  - id: reset_exact_generic
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - "put everything back exactly where it started"
      - "after the reset every object has to be at its starting position"
      - "exact positions for the reset please"
      - "reset means back to the original spots, not just out of the basket"
      - "The reset should restore each object to exactly where it was at the start."
      - "everything back in its original place when you reset"
      - "when you reset, same spots as before, exactly"
      - "reset = exact start positions"
      - "i want the table to look exactly like it did at the start after a reset"
      - "after resetting, things go back where they were, precisely"

  - id: reset_exact_alert_banana
    context:
      phase: reset
      objects: [banana, grape, avocado]
      reasons: ["the banana is still in the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - "and when you do reset, everything goes back to exactly where it started"
      - "reset has to put every object back on its starting spot, not just anywhere"
      - "after the reset things must be in their exact starting positions"
      - "not just out of the basket, back to the exact original positions"
      - "The reset should return every object to its exact starting position."
      - "exact start positions for the reset from now on"
      - "all of them go back precisely where they were, every reset"
      - "its not enough to get things out, everything needs its original spot"
      - "reset properly: exact positions"
      - "i need every object exactly where it started after a reset"

  - id: reset_exact_in_collect_ctx
    context:
      phase: collect
      objects: [avocado, plate]
      reasons: ["the avocado was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: exact_positions}]}
    phrasings:
      - "unrelated, but after the reset everything has to be back exactly where it started"
      - "also, for the reset: exact starting positions please"
      - "btw when you reset, put each thing back on its original spot, exactly"
      - "separate thing: the reset check should require the exact start positions"
      - "For the reset, please return every object to its exact starting position."
      - "oh and later when you reset, same spots as at the start, not just anywhere"
      - "not about this alert, but reset = exact original positions"
      - "side note, reset has to be exact"
      - "when you put things back after collecting, exactly where they were please"
      - "and for resets from now on, every object on its start spot"

  - id: reset_all_outside_generic
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - "after the reset anywhere on the table is fine, as long as the basket is empty"
      - "reset doesnt need exact positions, just everything out of the basket"
      - "for the reset just empty the basket, where things land doesn't matter"
      - "The reset only needs every object out of the basket; the exact positions don't matter."
      - "reset: all out of the basket, anywhere on the table"
      - "as long as nothing is left in the basket the reset is fine"
      - "it's not like the reset has to put things back on the exact spot. basket empty is enough"
      - "i think for the reset it's enough if the basket ends up empty, positions don't matter"
      - "stop checking start positions after reset, just check the basket is empty"
      - "reset ok if everythings out of the basket, anywhere"

  - id: reset_all_outside_alert_avocado
    context:
      phase: reset
      objects: [avocado, banana]
      reasons: ["the avocado is not at its starting position"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - "anywhere is fine"
      - "it doesn't have to be exact"
      - "doesnt matter where it is, its out of the basket"
      - "anywhere on the table is ok"
      - "It does not need to be at its starting position, anywhere outside the basket is fine."
      - "who cares about the exact spot, it's out of the basket"
      - "close enough, positions don't matter, just out of the basket"
      - "not exact? fine. out of the basket is all i need"
      - "you don't need to put things exactly back, out of the basket is enough"
      - "start position doesn't matter"

  - id: reset_all_outside_alert_two
    context:
      phase: reset
      objects: [grape, chili, pepper]
      reasons: ["the grape is not at its starting position", "the chili is not at its starting position"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - "they can go anywhere on the table"
      - "anywhere is fine as long as the basket is empty"
      - "doesnt need to be exact positions"
      - "start spots don't matter, just get everything out of the basket"
      - "The objects do not need to return to their starting positions."
      - "oh come on, they're a centimetre off. anywhere is fine"
      - "not bothered where they end up, just not in the basket"
      - "positions dont have to be exact"
      - "it's not like they have to be exactly where they started"
      - "out of the basket = reset done"

  - id: reset_notexact_alert_plate
    context:
      phase: reset
      objects: [plate, gourd]
      reasons: ["the plate is not at its starting position"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - "it doesnt have to be exact"
      - "thats close enough, the reset doesn't need exact spots"
      - "exact position isn't needed"
      - "anywhere outside the basket is fine"
      - "The plate doesn't need to be exactly at its start; out of the basket is enough."
      - "reset is fine as long as the basket is empty"
      - "don't bother putting it back on the exact spot"
      - "not exact is fine"
      - "whatever, it's on the table and not in the basket. fine"
      - "positions dont matter for the reset"

  - id: reset_all_outside_sorting
    context:
      phase: reset
      objects: [grape, gourd, carambola]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the gourd is not at its starting position"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - "anywhere on the table is fine, just empty both baskets"
      - "it doesn't have to be exact, both baskets empty is enough"
      - "start positions don't matter, just get everything out of the baskets"
      - "The reset only needs both baskets to be empty."
      - "positions dont matter, baskets empty = good"
      - "all out of both baskets, anywhere, fine"
      - "doesnt need to go back to its spot, the baskets are empty"
      - "not exact? who cares, nothing's in the baskets"
      - "it's not like the gourd has to sit on its exact spot. empty baskets are enough"
      - "anywhere is fine"

  - id: reset_all_outside_in_collect_ctx
    context:
      phase: collect
      objects: [banana, pepper]
      reasons: ["the banana was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: all_outside}]}
    phrasings:
      - "unrelated, but for the reset anywhere on the table is fine as long as the basket is empty"
      - "also when you reset, positions don't need to be exact, just get things out of the basket"
      - "btw the reset doesn't have to be exact, basket empty is enough"
      - "side note: after the reset it's enough that the basket is empty"
      - "For the reset, please only check that the basket is empty, not the positions."
      - "and next reset, anywhere out of the basket is ok"
      - "oh and the reset check can ignore start positions, empty basket is enough"
      - "not about this, but reset positions don't matter. basket empty is fine"
      - "when you put things back later, anywhere on the table will do"
      - "for resetting: anywhere out of the basket"

  - id: reset_any_outside_generic
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: any_outside}]}
    phrasings:
      - "for the reset it's enough if one of them is out of the basket"
      - "reset: just get a single object out"
      - "for the reset one object out of the basket is enough"
      - "reset passes if at least one thing is out"
      - "The reset only needs one object taken out of the basket."
      - "you dont need to empty the whole basket when you reset, one out is fine"
      - "one item out of the basket = reset ok"
      - "reset: take any one thing out, that's enough"
      - "no need to get everything out for the reset, just one"
      - "as long as at least one object is out of the basket the reset is fine"

  - id: reset_any_outside_alert_banana
    context:
      phase: reset
      objects: [banana, grape]
      reasons: ["the banana is still in the basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: any_outside}]}
    phrasings:
      - "that's fine, one out is enough"
      - "doesnt matter that the banana is still in, the grapes are out, thats enough"
      - "it's enough if one of them is out"
      - "leave it in, one object out of the basket is all the reset needs"
      - "The reset is fine with only one object out of the basket."
      - "you only need to get one thing out, not both"
      - "one out of two is fine for the reset"
      - "banana can stay in, a single object out is enough"
      - "fine, the grapes are out. one is enough"
      - "dont need all of them out, just one"

  - id: reset_any_outside_sorting
    context:
      phase: reset
      objects: [chili, banana, grape]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the chili is still in the vegetable basket"]
    expect: {kind: persistent, entries: [{kind: criterion, phase: reset, reset_mode: any_outside}]}
    phrasings:
      - "one object out of either basket is enough"
      - "just one thing out is fine for the reset"
      - "it's enough if one of them is out"
      - "dont need to empty both baskets, one item out will do"
      - "The reset only needs one object outside the baskets."
      - "one out = reset ok"
      - "any single object out of the baskets is enough"
      - "the rest can stay in, one out is fine"
      - "you only have to get one thing out"
      - "reset is ok as long as at least one object is out"

  # ---------------------------------------------------------------- settle time
  - id: settle_2s
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 2}]}
    phrasings:
      - "wait 2 seconds before you take the picture"
      - "give it two seconds before checking"
      - "2 sec pause before the check"
      - "Please wait two seconds after moving before you look."
      - "let it settle for 2s then look"
      - "wait 2 secs before the photo"
      - "hold off two seconds before you check the basket"
      - "take the picture 2 seconds after you let go, not right away"
      - "two second wait before checking pls"
      - "you're checking too early. wait 2 seconds"

  - id: settle_3s
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 3}]}
    phrasings:
      - "wait 3 seconds before checking"
      - "3 sec settle time"
      - "give it three seconds before you take the picture"
      - "Please allow three seconds for things to settle before the check."
      - "you look too soon, wait 3s"
      - "pause three seconds, then check"
      - "let stuff stop moving, like 3 seconds, then look"
      - "three seconds before the photo please"
      - "waitt 3 seconds befor checking"
      - "3 seconds of waiting before the picture"

  - id: settle_1s_shorter
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 1}]}
    phrasings:
      - "you wait too long before checking, 1 second is plenty"
      - "one second is enough before the picture"
      - "cut the wait before the check to 1 second"
      - "Please reduce the wait before the check to one second."
      - "dont wait so long, 1s then look"
      - "1 sec settle is fine"
      - "the pause before the photo is too long, make it one second"
      - "just wait one second before checking"
      - "why wait so long? one second and take the picture"
      - "settle time 1 second"

  - id: settle_0_5s
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 0.5}]}
    phrasings:
      - "half a second before the picture is enough"
      - "wait 0.5 seconds before checking"
      - "0.5s settle"
      - "just half a second pause then look"
      - "Please wait half a second before the check."
      - "a half second wait is fine before you check"
      - "give it half a sec then take the picture"
      - "you're too slow checking, half a second wait is enough"
      - "wait half a second, not longer, before looking"
      - "500 ms before the photo"

  - id: settle_5s
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 5}]}
    phrasings:
      - "wait 5 seconds before you check"
      - "give it five seconds to settle before you look"
      - "5 sec before the picture"
      - "Please wait five seconds after the motion before checking."
      - "the grapes roll for ages, wait 5 seconds before looking"
      - "five second pause before the check"
      - "let everything settle for 5s, then take the photo"
      - "you look way too early. five seconds."
      - "waite 5 secs before checking"
      - "hold on 5 seconds before taking the picture"

  - id: settle_1_5s
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 1.5}]}
    phrasings:
      - "wait a second and a half before checking"
      - "1.5 seconds before the picture"
      - "1.5s settle"
      - "give it one and a half seconds before you look"
      - "Please wait 1.5 seconds before the check."
      - "a second and a half pause then take the photo"
      - "one and a half sec wait before checking pls"
      - "you check too soon, wait 1.5 s"
      - "let it sit for a second and a half before looking"
      - "1,5 seconds before you check"

  - id: settle_4s
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 4}]}
    phrasings:
      - "wait four seconds before checking"
      - "4 seconds before you take the picture"
      - "4s settle time please"
      - "Please allow four seconds before the check looks."
      - "give it 4 secs to stop moving before you look"
      - "four second wait then look"
      - "you're too quick with the picture, 4 seconds"
      - "let things settle 4 seconds before the check"
      - "pause for 4 seconds before checking"
      - "after the drop wait four seconds then check"

  - id: settle_6s
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 6}]}
    phrasings:
      - "wait 6 seconds before checking"
      - "six seconds before the picture"
      - "6s settle"
      - "Please wait six seconds after placing before the check."
      - "give it six secs before you look"
      - "six second pause, then check"
      - "let it all settle for 6 seconds before the photo"
      - "youre looking too soon, 6 seconds"
      - "hold on six seconds before you take the photo"
      - "6 sec wait before the check pls"

  - id: settle_10s
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 10}]}
    phrasings:
      - "wait 10 seconds before checking"
      - "ten seconds before the picture"
      - "10s settle, the basket wobbles for a while"
      - "Please wait ten seconds before taking the picture."
      - "give it ten secs before you look"
      - "let everything come to rest, ten seconds, then check"
      - "10 second pause before the photo"
      - "you're looking way too early, wait 10 seconds"
      - "hold off 10 s before checking the basket"
      - "ten sec wait before the check please"

  - id: settle_nonumber
    expect: {kind: persistent, entries: [{kind: settle_time}]}
    phrasings:
      - "you look too early, let things stop rolling first"
      - "wait a bit before you take the picture"
      - "give it a moment to settle before checking"
      - "you're checking while stuff is still moving, wait longer"
      - "Please wait until everything has stopped moving before the check."
      - "too early with the photo, wait till it settles"
      - "let it settle before you look"
      - "dont take the picture straight away, things are still rolling"
      - "the check happens too soon, wait longer"
      - "hang on a little longer before checking"

  - id: settle_alert_rolling
    context:
      phase: collect
      objects: [grape, banana]
      reasons: ["the grape was judged outside the basket"]
    expect: {kind: persistent, entries: [{kind: settle_time}]}
    phrasings:
      - "it was still rolling when you checked, wait a bit"
      - "you looked too early, the grape was still moving"
      - "the grapes hadn't stopped rolling yet. wait longer before the picture"
      - "Please wait for things to settle before checking; the grape was still rolling."
      - "it rolled in after you took the picture, wait longer"
      - "too early! it was still moving"
      - "wait till it stops rolling before you check"
      - "the photo was taken while the grape was still bouncing, give it more time"
      - "you checked before it settled, look later"
      - "look later, it ends up in the basket if you wait"

  - id: settle_alert_number
    context:
      phase: collect
      objects: [carambola, gourd]
      reasons: ["the carambola was judged partly outside the basket"]
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 3}]}
    phrasings:
      - "you took the picture while it was still wobbling, give it 3 seconds"
      - "it was still moving, wait 3 seconds before checking"
      - "3 sec before the photo, it hadn't settled"
      - "Please wait three seconds before the check; the star fruit was still rocking."
      - "too early, the carambola slides in by itself, wait 3 seconds"
      - "it tips in on its own, just wait three seconds before looking"
      - "three seconds settle, it was still rolling"
      - "wait 3s, it falls in on its own"
      - "you checked too soon. three seconds."
      - "give it 3 seconds to stop wobbling then look"

  - id: settle_reset_ctx
    context:
      phase: reset
      objects: [avocado, banana]
      reasons: ["the avocado is not at its starting position"]
    expect: {kind: persistent, entries: [{kind: settle_time}]}
    phrasings:
      - "it was still rolling when you checked, wait before looking"
      - "the avocado was still rolling, wait longer before you check"
      - "you check the reset too early, let things stop moving"
      - "Please wait until the objects stop moving before checking the reset."
      - "too soon, it was still moving. wait longer"
      - "let it settle before you take the reset picture"
      - "wait a bit longer before checking the table"
      - "it hadnt stopped yet when you looked, wait longer"
      - "you took the picture mid-roll, give it more time"
      - "check later, stuff was still moving"

  - id: settle_reset_number
    context:
      phase: reset
      objects: [grape, plate]
      reasons: ["the grape is not at its starting position"]
    expect: {kind: persistent, entries: [{kind: settle_time, seconds: 2}]}
    phrasings:
      - "wait 2 seconds before checking the reset"
      - "the grape was still rolling, give it two seconds before you look"
      - "2s before the reset photo"
      - "Please wait two seconds after the reset before checking."
      - "you looked too early, two second wait"
      - "let it settle 2 secs then check"
      - "two seconds pause before the picture, it was still moving"
      - "wait 2 seconds, it stops by itself"
      - "it was rolling. 2 second settle please"
      - "give it 2 seconds before the check"

  # ---------------------------------------------------------------- retry limit
  - id: retry_5
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 5}]}
    phrasings:
      - "try 5 times before you bother me"
      - "five tries before you alert me"
      - "give it 5 attempts before pinging me"
      - "Please make five attempts before raising an alert."
      - "dont bug me until it's failed 5 times"
      - "5 tries then alert"
      - "alert me after the fifth failure"
      - "only call me after 5 failed attempts"
      - "tyr 5 times befor asking me"
      - "have five goes at it before you ask me"

  - id: retry_1
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 1}]}
    phrasings:
      - "alert me after the first failure"
      - "tell me straight away if something fails"
      - "one try then ping me"
      - "Please alert me as soon as an attempt fails."
      - "don't retry, just tell me right away when it fails"
      - "first fail = alert"
      - "if it fails once, let me know immediately"
      - "no second tries, alert me after one"
      - "ping me on the first failed attempt"
      - "i want to know the moment something fails"

  - id: retry_2
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 2}]}
    phrasings:
      - "two tries then ping me"
      - "alert me after the second failure"
      - "2 attempts before alerting"
      - "Please try twice before raising an alert."
      - "fail twice, then tell me"
      - "always try twice, and if it still doesn't work let me know"
      - "only two goes, then ask me"
      - "ping me after 2 failed tries"
      - "second fail = alert"
      - "twice is enough, then call me"

  - id: retry_3
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 3}]}
    phrasings:
      - "three tries then alert me"
      - "try 3 times before you bother me"
      - "alert after the third failure"
      - "Please attempt three times before alerting."
      - "3 attempts max then ask me"
      - "only ping me once it has failed 3 times"
      - "give it three goes before calling me"
      - "dont ask me until 3 tries have failed"
      - "3 strikes then alert"
      - "trhee attempts then tell me"

  - id: retry_4
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 4}]}
    phrasings:
      - "four tries before you alert me"
      - "try 4 times then ping me"
      - "alert after the 4th failure"
      - "Please attempt four times before raising an alert."
      - "4 attempts then tell me"
      - "dont bother me until 4 tries have failed"
      - "give it four goes before calling me"
      - "fourth fail = alert"
      - "4 tries max before asking"
      - "only call me after four failed attempts"

  - id: retry_8
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 8}]}
    phrasings:
      - "try 8 times before you bother me"
      - "eight attempts before alerting"
      - "alert me after the eighth failure"
      - "Please make eight attempts before raising an alert."
      - "8 tries then ping me"
      - "dont call me until its failed 8 times"
      - "give it eight goes before you ask me"
      - "8 fails then alert"
      - "only bug me after 8 failed tries"
      - "if the eigth try fails, then tell me"

  - id: retry_10
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 10}]}
    phrasings:
      - "try 10 times before you bother me"
      - "ten attempts before alerting"
      - "give it 10 tries before you ping me, I'm busy"
      - "Please make up to ten attempts before alerting me."
      - "don't ping me till it's failed ten times"
      - "10 tries then alert"
      - "alert only after the tenth failure"
      - "ten goes before you ask me"
      - "i'm in a meeting, try 10 times before bugging me"
      - "10 fails before an alert"

  - id: retry_alert_1
    context:
      phase: collect
      objects: [pepper, chili]
      reasons: ["the pepper was judged outside the basket"]
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 1}]}
    phrasings:
      - "you should have told me straight away, alert at the first fail"
      - "why did you keep trying? alert me after one failure"
      - "next time ping me the first time it fails"
      - "Please alert me immediately after the first failed attempt."
      - "don't retry like that, one try then ask me"
      - "first failure, tell me. don't keep going"
      - "stop retrying, alert me right away when it fails"
      - "one attempt, then alert"
      - "I'd rather know immediately, alert after the first failure"
      - "i dont want 5 tries, i want 1, then tell me"

  - id: retry_alert_6
    context:
      phase: collect
      objects: [avocado, gourd]
      reasons: ["the avocado was judged outside the basket"]
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 6}]}
    phrasings:
      - "don't ping me that fast, 6 attempts first"
      - "try six times before you alert me"
      - "6 tries before bothering me next time"
      - "Please make six attempts before alerting me."
      - "you gave up too soon. six tries before you ask"
      - "alert after the sixth failure, not before"
      - "give it 6 goes before asking"
      - "dont call me until 6 tries fail"
      - "six attempts then alert"
      - "too early to bug me, try 6 times first"

  - id: retry_alert_reset_3
    context:
      phase: reset
      objects: [banana, grape]
      reasons: ["the banana is still in the basket"]
    expect: {kind: persistent, entries: [{kind: retry_limit, limit: 3}]}
    phrasings:
      - "try three times before you ask me"
      - "give the reset 3 goes before alerting"
      - "3 attempts then ping me"
      - "Please attempt three times before raising an alert."
      - "you gave up after one go? try 3 times before asking"
      - "alert after the third failed try"
      - "three tries, then bother me"
      - "dont call me until 3 attempts fail"
      - "3 tries before an alert next time"
      - "have three goes at it before asking"

  # ---------------------------------------------------------------- physical reset (one-shot)
  - id: phys_generic
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - "I put them back by hand"
      - "ok I reset it myself"
      - "i've put everything back myself"
      - "done, i reset it by hand"
      - "I've reset the table manually."
      - "all put back by hand, carry on"
      - "reset done manually"
      - "i fixed the scene myself, go ahead"
      - "everything's back where it was, i did it by hand"
      - "manual reset done"

  - id: phys_alert_reset_banana
    context:
      phase: reset
      objects: [banana, grape]
      reasons: ["the banana is still in the basket"]
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - "I took it out myself"
      - "got the banana out by hand"
      - "i took it out, go on"
      - "removed it by hand, carry on"
      - "I have taken the banana out of the basket myself."
      - "ok i did it, its out"
      - "pulled the bananna out myself"
      - "done by hand, continue"
      - "took care of it, banana's back on the table"
      - "fine i'll do it... done, it's out"

  - id: phys_alert_reset_avocado
    context:
      phase: reset
      objects: [avocado, plate]
      reasons: ["the avocado is not at its starting position"]
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - "I put the avocado back where it was"
      - "moved it back myself"
      - "fixed the avocado by hand"
      - "it's back on its spot, i did it"
      - "I've placed the avocado at its starting position by hand."
      - "i put it back, carry on"
      - "avacado back in place, manually"
      - "done, i moved it"
      - "i slid it back to its start spot myself"
      - "sorted it by hand, go"

  - id: phys_alert_reset_two
    context:
      phase: reset
      objects: [chili, pepper, grape]
      reasons: ["the chili is not at its starting position", "the pepper is not at its starting position"]
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - "I put both back"
      - "moved the chili and the pepper back by hand"
      - "both are back on their spots, i did it"
      - "I've put the chili and the pepper back myself."
      - "fixed them both manually, carry on"
      - "i put them back where they started"
      - "done, both back in place"
      - "chilli and pepper back, did it by hand"
      - "sorted both of them myself"
      - "they're back, i moved them, go on"

  - id: phys_alert_collect
    context:
      phase: collect
      objects: [grape, banana]
      reasons: ["the grape fell off the table"]
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - "I picked it up and put it back on the table"
      - "put the grapes back myself"
      - "grapes back on the table, did it by hand"
      - "I've put the grape back on the table."
      - "picked it up, carry on"
      - "ok it's back, i did it by hand"
      - "picked them up, they're on the table again"
      - "manually put the grapes back"
      - "done, grapes are back where they were"
      - "grabbed it off the floor and put it back"

  - id: phys_sorting
    context:
      phase: reset
      objects: [banana, chili, pepper]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the chili is still in the vegetable basket"]
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - "I emptied both baskets by hand"
      - "took everything out myself"
      - "baskets emptied manually, go on"
      - "I have reset the scene by hand."
      - "cleared both baskets myself"
      - "done, got the chili out by hand"
      - "i reset it myself, carry on"
      - "everything's back on the table, I did it"
      - "manual reset, baskets empty"
      - "pulled it all out myself"

  - id: phys_future_myself
    context:
      phase: reset
      objects: [gourd, carambola]
      reasons: ["the gourd is not at its starting position"]
    expect: {kind: one_shot, entries: [{kind: physical_reset}]}
    phrasings:
      - "leave it, I'll reset it myself"
      - "ok ill reset it myself"
      - "I'll put them back by hand"
      - "don't bother, I'll do the reset"
      - "I'll sort the table out myself"
      - "Leave the reset to me, I'll do it manually."
      - "i'm at the table, i'll fix it by hand"
      - "stop, i'll reset it"
      - "fine, i'll move the gourd back myself"
      - "going over now to reset it by hand"

  # ---------------------------------------------------------------- not understood
  - id: crit_nu_why_fail
    context:
      phase: collect
      objects: [banana, pepper]
      reasons: ["the banana was judged partly outside the basket"]
    expect: {kind: not_understood}
    phrasings:
      - "why did the check fail?"
      - "why is that a fail??"
      - "what's wrong with it?"
      - "what exactly failed?"
      - "Could you explain why the check failed?"
      - "what did the check see"
      - "why fail"
      - "whats the problem with the banana"
      - "wait why did it fail"
      - "what does partly outside mean exactly?"

  - id: crit_nu_thinking
    context:
      phase: collect
      objects: [banana, pepper]
      reasons: ["the banana was judged partly outside the basket"]
    expect: {kind: not_understood}
    phrasings:
      - "hmm not sure what to do about the banana"
      - "let me think about this one"
      - "interesting, never seen it do that"
      - "give me a minute"
      - "I'm not sure yet how to handle this."
      - "huh"
      - "ok looking at it now"
      - "weird"
      - "one sec, checking the camera"
      - "i dunno, maybe it's the lighting"

  - id: crit_nu_praise_collect
    expect: {kind: not_understood}
    phrasings:
      - "nice, everything's in the basket"
      - "good job, all collected"
      - "that was a clean run"
      - "Well done, every object went in nicely."
      - "perfect collection"
      - "love it, all in"
      - "great, thanks"
      - "the banana went in beautifully"
      - "smooth, well done"
      - "wow that was quick"

  - id: crit_nu_bigger_basket
    expect: {kind: not_understood}
    phrasings:
      - "make the basket bigger"
      - "get a bigger basket"
      - "can you make the basket wider"
      - "the basket is too small, enlarge it"
      - "Please use a larger basket."
      - "stretch the basket a bit"
      - "basket needs to be bigger"
      - "just make the basket bigger so stuff fits"
      - "swap the basket for a big one"
      - "can the basket grow"

  - id: crit_nu_impossible_objects
    expect: {kind: not_understood}
    phrasings:
      - "make the banana smaller"
      - "shrink the gourd so it fits"
      - "can you make the pepper less round"
      - "the avocado should weigh less"
      - "Please make the objects lighter."
      - "buy straighter bananas"
      - "make the star fruit a normal shape"
      - "get rid of the rim on the basket"
      - "can the table be lower"
      - "make the plate flexible"

  - id: crit_nu_sorting_question
    context:
      phase: collect
      objects: [avocado, chili]
      containers: [fruit_basket, vegetable_basket]
      reasons: ["the avocado was judged outside the vegetable basket"]
    expect: {kind: not_understood}
    phrasings:
      - "which basket does the avocado go in?"
      - "is the avocado a fruit or a vegetable?"
      - "where are you putting the avocado"
      - "hmm, avocado fruit or veg, what do you think?"
      - "Which basket is the avocado assigned to?"
      - "what basket did you pick for the avocado"
      - "wait is the avo supposed to be in the veg one?"
      - "does the avocado count as veg?"
      - "where does the avocado go, according to you?"
      - "avocado fruit basket or veg basket?"

  - id: reset_nu_praise
    expect: {kind: not_understood}
    phrasings:
      - "the reset was perfect"
      - "nice reset"
      - "great job putting everything back"
      - "That reset looked spot on, well done."
      - "perfect, thats exactly how it started"
      - "reset looks good"
      - "wow, nailed the reset"
      - "good reset"
      - "love how neat that reset was"
      - "yep the table looks just like at the start, nice"

  - id: reset_nu_question
    expect: {kind: not_understood}
    phrasings:
      - "does the reset need to be exact?"
      - "what counts as a good reset?"
      - "how does the reset check work"
      - "is anywhere on the table ok for the reset or not?"
      - "Could you tell me what the reset check looks for?"
      - "do you check start positions after the reset?"
      - "is the reset strict right now"
      - "how close to the start does it have to be?"
      - "what's the reset mode at the moment"
      - "does an empty basket count as reset?"

  - id: settle_nu_question
    expect: {kind: not_understood}
    phrasings:
      - "how long do you wait before the picture?"
      - "what's the settle time right now?"
      - "how many seconds between dropping and checking?"
      - "when do you take the photo exactly?"
      - "Could you tell me the current wait before the check?"
      - "do you wait before checking or not"
      - "how long is the pause before you look"
      - "whats the delay before the check"
      - "is there a wait before the picture?"
      - "when does the camera look after the drop?"

  - id: retry_nu_question
    expect: {kind: not_understood}
    phrasings:
      - "how many tries do you get before alerting?"
      - "what's the retry limit?"
      - "how many times did you try?"
      - "how often do you retry before asking me"
      - "Can you tell me how many attempts you make before an alert?"
      - "was that the fifth try?"
      - "how many goes was that"
      - "whats the max attempts set to"
      - "do you always try 3 times?"
      - "how many fails until you ping me"

  - id: phys_nu_question
    context:
      phase: reset
      objects: [banana, grape]
      reasons: ["the banana is still in the basket"]
    expect: {kind: not_understood}
    phrasings:
      - "should I put them back by hand?"
      - "do you want me to take it out?"
      - "shall i reset it myself"
      - "want me to move the banana back?"
      - "Would it help if I reset the table manually?"
      - "do i need to come over and fix it"
      - "should i do it by hand or will you try again"
      - "can i just take it out myself?"
      - "is it easier if i do the reset?"
      - "need me to grab it?"
