meanings:
  # ---------------------------------------------------------------- grip, persistent, per object
  - id: grip_firm_avocado
    context:
      phase: collect
      objects: [avocado, banana]
      reasons: ["the avocado slipped out of the gripper"]
      arms: {avocado: right, banana: left}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [avocado]}]}
    phrasings:
      - "hold the avocado tighter"
      - "squeze the avacado harder"
      - "it keeps slipping, squeeze it harder"
      - "avocado: firmer grip"
      - "firmer grip on the avo from now on please"
      - "the avocado is not going to break, you can grip it harder"
      - "maybe a bit more force on the avocado?"
      - "ugh it dropped the avocado AGAIN. grip it properly, tighter"
      - "you're holding the avocado like it's made of glass, squeeze more"
      - "avocado harder"
      - "don't be so timid with the avocado, hold it firmly"

  - id: grip_gentle_avocado
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the avocado was squashed"]
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [avocado]}]}
    phrasings:
      - "you're squeezing the avocado way too hard"
      - "gentler with the avocado please, it's getting bruised"
      - "avocado gentler"
      - "ease up on the avo"
      - "dont squeeze the avocado so hard"
      - "lighter grip on the avacado"
      - "it's ripe, don't crush it"
      - "could you hold the avocado a little more softly?"
      - "wow, guacamole already. maybe squeeze the avocado less"
      - "not so tight on the avocado"
      - "the avocado needs a softer touch from now on"

  - id: grip_firm_banana
    context:
      phase: collect
      objects: [banana, grape]
      reasons: ["the banana fell out of the gripper during transport"]
      arms: {banana: left, grape: right}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [banana]}]}
    phrasings:
      - "grip the banana harder"
      - "the banana keeps sliding out, hold it tighter"
      - "banana firmer"
      - "bananna tighter pls"
      - "you can squeeze the banana more, it won't bruise that easily"
      - "hold it more firmly, it fell again"
      - "is it too much to ask to actually hold onto the banana? tighter grip"
      - "maybe a slightly firmer grip on the banana?"
      - "stop being so gentle with the banana"
      - "leave the grapes alone, it's the banana that needs squeezing harder"
      - "more grip force on the banana from now on"

  - id: grip_firm_grape
    context:
      phase: collect
      objects: [grape]
      reasons: ["the grape fell from the fingers"]
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [grape]}]}
    phrasings:
      - "hold the grapes tighter, they keep dropping"
      - "grapes firmer"
      - "grip the grapes a bit harder"
      - "you're barely holding the grapes, squeeze a little more"
      - "grapse keep falling, tighter grip"
      - "they slide out every time, hold them more firmly"
      - "don't be so soft with the grapes, they fall"
      - "a bit more force on the grape bunch please"
      - "perhaps grip the grapes slightly more firmly?"
      - "not so loose on the grapes"

  - id: grip_firm_pepper
    context:
      phase: collect
      objects: [pepper, chili]
      reasons: ["the pepper slipped while lifting"]
      arms: {pepper: right, chili: left}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [pepper]}]}
    phrasings:
      - "squeeze the pepper harder"
      - "pepper tighter"
      - "the bell pepper keeps slipping, grip it firmer"
      - "hold the peper more firmly"
      - "you're too gentle with the pepper, it just slides out"
      - "grip it harder, it's a pepper not an egg"
      - "could the pepper get a firmer grip please"
      - "firm grip on the capsicum from now on"
      - "great, the pepper is on the floor again. hold it like you mean it"
      - "dont hold the pepper so loosely"

  - id: grip_firm_gourd
    context:
      phase: collect
      objects: [pepper, gourd]
      reasons: ["the gourd slipped out of the gripper", "the pepper was dropped"]
      arms: {pepper: left, gourd: right}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [gourd]}]}
    phrasings:
      - "not the pepper, the gourd needs a firmer grip"
      - "the pepper is fine, grip the gourd harder"
      - "leave the pepper grip alone, it's the gourd that needs squeezing harder"
      - "pepper ok. gourd tighter"
      - "not pepper, gourd. firmer"
      - "the gourd is heavy, hold it tighter"
      - "it's not the pepper that's slipping, it's the gourd, so grip the gourd harder"
      - "gord keeps sliding out, squeeze it harder"
      - "the pepper's grip is fine as is but please hold the gourd more firmly"
      - "firmer on the gourd, don't touch the pepper settings"

  - id: grip_firm_chili
    context:
      phase: collect
      objects: [chili]
      reasons: ["the chili slipped out of the gripper"]
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [chili]}]}
    phrasings:
      - "the chili wriggles free, grip it harder"
      - "chili tighter"
      - "hold the chilli more firmly"
      - "squeeze the chili a bit harder, it keeps escaping"
      - "u need to hold the chili tighter"
      - "that tiny chili keeps getting away, firmer grip on it"
      - "don't go so easy on the chili"
      - "could you grip the chili pepper a little tighter?"
      - "grip harder on the chile from now on"
      - "the chilli is not fragile, squeeze it"

  - id: grip_firm_carambola
    context:
      phase: collect
      objects: [carambola]
      reasons: ["the carambola fell during transport"]
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [carambola]}]}
    phrasings:
      - "hold the star fruit tighter"
      - "carambola firmer"
      - "grip the carambola harder, it keeps falling"
      - "starfruit slipping again, more force please"
      - "you could squeeze the star fruit a bit more"
      - "dont be so gentle with the carambola"
      - "the carambula needs a tighter grip"
      - "it fell again. tighter grip on the star fruit"
      - "hold on to the carambola like you actually want it"
      - "firmer grip on the star-shaped fruit please"

  - id: grip_firm_plate
    context:
      phase: collect
      objects: [plate]
      reasons: ["the plate slipped out of the gripper"]
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [plate]}]}
    phrasings:
      - "don't be so gentle with the plate"
      - "great, you dropped the plate again. maybe hold it like you mean it"
      - "plate tighter"
      - "grip the plate harder"
      - "the plate keeps sliding out of the fingers, squeeze more"
      - "hold the plate firmly, it's not going to break"
      - "more grip on the plate pls"
      - "plat keeps falling, grip it tighter"
      - "could you hold the plate a bit more firmly please"
      - "you're barely touching the plate, grip it properly"
      - "it's not that you shouldn't squeeze the plate harder, you really should"

  - id: grip_gentle_banana
    context:
      phase: collect
      objects: [grape, banana]
      reasons: ["the banana was bruised"]
      arms: {grape: left, banana: right}
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [banana]}]}
    phrasings:
      - "the grapes are fine, it's the banana that needs a softer grip"
      - "not the grapes, the banana. gentler"
      - "don't squeeze the banana so hard"
      - "banana gentler"
      - "leave the grape grip as it is, just be softer with the banana"
      - "you're squishing the bananna"
      - "grapes ok, banana too tight"
      - "easy on the banana, it's bruising"
      - "it's not the grapes I'm worried about, it's the banana, hold it more gently"
      - "could you handle the banana a little more gently?"

  - id: grip_gentle_grape
    context:
      phase: collect
      objects: [grape]
      reasons: ["the grape was crushed"]
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - "you're crushing the grapes"
      - "grapes gentler"
      - "maybe a bit gentler on the grapes?"
      - "go easy on the grapes"
      - "lighter grip on the grapes, they're getting squished"
      - "not so tight"
      - "grapse getting squashed, softer pls"
      - "wow, grape juice. nice. squeeze them less"
      - "hold them more gently, they burst"
      - "don't squeeze the grapes that hard from now on"
      - "you don't need that much force for the grapes"

  - id: grip_gentle_pepper
    context:
      phase: collect
      objects: [pepper]
      reasons: ["the pepper was dented"]
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [pepper]}]}
    phrasings:
      - "gentler on the pepper"
      - "you're denting the pepper, ease off"
      - "pepper softer"
      - "don't squeeze the bell pepper so hard"
      - "lighter touch on the peper"
      - "you can loosen your grip on the pepper a bit"
      - "not so hard on the pepper, it cracked"
      - "maybe hold the pepper a little less tightly?"
      - "the capsicum isn't going anywhere, relax your grip"
      - "stop strangling the pepper"

  - id: grip_gentle_chili
    context:
      phase: collect
      objects: [chili, gourd]
      reasons: ["the chili was squashed"]
      arms: {chili: left, gourd: right}
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [chili]}]}
    phrasings:
      - "the chili is getting squashed, gentler"
      - "chilli softer"
      - "ease up on the chili"
      - "don't crush the chili"
      - "you're squeezing the chili too hard"
      - "gentler grip on the chile from now on"
      - "it's a tiny chili, you don't need to squeeze it that hard"
      - "go lighter on that chili"
      - "lol the chili is flat. less force please"
      - "could you hold the chili more softly"

  - id: grip_gentle_gourd
    context:
      phase: collect
      objects: [gourd]
      reasons: ["the gourd showed marks from the fingers"]
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [gourd]}]}
    phrasings:
      - "gentler with the gourd, you're leaving marks"
      - "gourd softer"
      - "don't grip the gourd so hard"
      - "the gord is getting scratched, lighter grip"
      - "ease off on the gourd"
      - "you don't have to squeeze the gourd that tight"
      - "a softer grip on the gourd would be good"
      - "hold it less tightly, there are finger marks all over it"
      - "not so hard on the gourd pls"
      - "relax the grip on the gourd"

  - id: grip_gentle_carambola
    context:
      phase: collect
      objects: [carambola]
      reasons: ["the carambola was bruised"]
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [carambola]}]}
    phrasings:
      - "gentler on the star fruit, the ridges are getting crushed"
      - "carambola softer"
      - "you're squashing the starfruit"
      - "dont squeeze the carambola so hard"
      - "easy on the star fruit"
      - "the carambolla is bruising, lighter grip"
      - "please hold the carambola more gently"
      - "it's bruised again. less force on it"
      - "no need to grip the star fruit that hard"
      - "not so tight on the starfruit"

  - id: grip_gentle_plate
    context:
      phase: collect
      objects: [plate]
      reasons: ["the plate showed a crack"]
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [plate]}]}
    phrasings:
      - "you're squeezing the plate too hard, it'll crack"
      - "plate gentler"
      - "lighter grip on the plate"
      - "the plate is cracking, ease off"
      - "don't hold the plate so tight"
      - "go easy on the plate"
      - "maybe a softer grip on the plate?"
      - "the plate is fragile, stop squeezing it so hard"
      - "plate too tight"
      - "less force on the plate from now on"

  # ---------------------------------------------------------------- grip, every object / several objects
  - id: grip_firm_all
    context:
      phase: collect
      objects: [banana, grape, pepper]
      reasons: ["the banana slipped out of the gripper", "the pepper slipped out of the gripper"]
    expect: {kind: persistent, entries: [{kind: grip, grip: firm}]}
    phrasings:
      - "grip everything harder"
      - "squeeze all of them tighter"
      - "everything keeps slipping, firmer grip across the board"
      - "hold every object more firmly from now on"
      - "all objects tighter"
      - "you're too gentle with everything, grip harder"
      - "more grip force on all the objects please"
      - "nothing stays in the gripper, squeeze harder on everything"
      - "increase the grip for all items"
      - "could you hold all the objects a bit tighter"
      - "dont be so gentle with any of them"

  - id: grip_gentle_all
    context:
      phase: collect
      objects: [grape, avocado, carambola]
      reasons: ["the grape was crushed", "the avocado was bruised"]
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle}]}
    phrasings:
      - "gentler with everything"
      - "you're crushing everything, ease off"
      - "lighter grip on all objects"
      - "squeeze everything less"
      - "not so tight on any of them"
      - "all objects softer pls"
      - "go easy on all the items from now on"
      - "everything is getting squashed, reduce the grip force"
      - "could you hold all the objects more gently?"
      - "stop squeezing everything so hard"

  - id: grip_gentle_grape_carambola
    context:
      phase: collect
      objects: [grape, carambola, plate]
      reasons: ["the grape was crushed", "the carambola was bruised"]
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [grape, carambola]}]}
    phrasings:
      - "go easy on the grapes and the star fruit"
      - "grapes and carambola gentler"
      - "you're crushing the grapes and the starfruit, lighter grip on both"
      - "softer grip for the grapes and the carambola"
      - "dont squeeze the grapes or the star fruit so hard"
      - "the grapes and the star fruit both need a gentler touch"
      - "grapes + carambola: less force"
      - "less force on the grapes and the carambola"
      - "gentler on the grapes, and the star fruit too"
      - "ease up on the grapes and on the carambola please"
      - "the plate is fine but the grapes and the star fruit are getting squashed, be gentler with them"

  - id: grip_firm_plate_gourd
    context:
      phase: collect
      objects: [plate, gourd, banana]
      reasons: ["the plate slipped out of the gripper", "the gourd slipped out of the gripper"]
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [plate, gourd]}]}
    phrasings:
      - "hold the plate and the gourd tighter"
      - "plate and gourd firmer"
      - "grip both the plate and the gourd harder"
      - "the plate and the gourd keep slipping, squeeze more"
      - "more force on the plate and the gourd please"
      - "don't be so gentle with the plate or the gourd"
      - "tighter grip for plate + gourd"
      - "the gourd and the plate need a firmer grip from now on"
      - "banana is fine. plate and gourd need a stronger grip"
      - "firmer on the gourd, and on the plate as well"

  - id: grip_gentle_banana_avocado
    context:
      phase: collect
      objects: [banana, avocado, gourd]
      reasons: ["the banana was bruised", "the avocado was bruised"]
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [banana, avocado]}]}
    phrasings:
      - "you're bruising the banana and the avocado, gentler"
      - "banana and avocado softer"
      - "go easy on the banana and the avo"
      - "lighter grip on both the banana and the avocado"
      - "dont squeeze the bananna or the avacado so hard"
      - "the gourd is fine, but the banana and the avocado need a softer grip"
      - "less force on the banana and the avocado from now on"
      - "could you hold the banana and the avocado more gently?"
      - "banana + avocado: not so tight"
      - "ease off on the avocado, and on the banana too"

  # ---------------------------------------------------------------- grasp depth, persistent
  - id: depth_deeper_pepper
    context:
      phase: collect
      objects: [pepper]
      reasons: ["the grasp on the pepper failed"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [pepper]}]}
    phrasings:
      - "grab lower on the pepper"
      - "go deeper on the pepper"
      - "pepper deeper"
      - "you're only catching the top of the pepper, get further down"
      - "grasp the peper a bit lower"
      - "get more of the pepper between the fingers, go deeper"
      - "the fingers are too high on the pepper, go lower"
      - "maybe grab the pepper a little deeper?"
      - "you're grabbing it too high, go lower"
      - "dont grab the pepper so shallow"
      - "from now on go lower when you grab the pepper"

  - id: depth_deeper_gourd_1cm
    context:
      phase: collect
      objects: [gourd]
      reasons: ["the grasp on the gourd failed"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [gourd]}]}
    phrasings:
      - "go 1 cm deeper on the gourd"
      - "gourd 1cm deeper"
      - "grab the gourd one centimetre lower"
      - "go 10 mm deeper on the gourd"
      - "a centimeter lower on the gord please"
      - "you're too high on the gourd, go down 1 cm"
      - "grasp the gourd 10mm deeper"
      - "try grabbing it a cm lower from now on"
      - "go one centimeter deeper when you pick the gourd"
      - "could you go about 1 cm deeper on the gourd?"
      - "the fingers barely reach the gourd, lower by a centimetre"

  - id: depth_shallower_plate
    context:
      phase: collect
      objects: [plate]
      reasons: ["the fingers touched the table while grasping the plate"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [plate]}]}
    phrasings:
      - "you're grabbing too deep, the fingers hit the table"
      - "grab the plate higher"
      - "plate shallower"
      - "not so deep on the plate"
      - "the fingers keep scraping the table, go higher on the plate"
      - "less deep on the plate please"
      - "stop going so low on the plate"
      - "grab it a bit higher, you're hitting the table"
      - "maybe not go quite so deep on the plate?"
      - "youre jamming the fingers into the table on the plate, higher"
      - "shallower grasp on the plate from now on"

  - id: depth_deeper_banana_5mm
    context:
      phase: collect
      objects: [banana]
      reasons: ["the grasp on the banana failed"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.005, objects: [banana]}]}
    phrasings:
      - "go 5mm deeper on the banana"
      - "banana 5 mm lower"
      - "grab the banana half a centimetre lower"
      - "go half a cm deeper on the bananna"
      - "five millimetres deeper on the banana please"
      - "you're just missing the banana, go 0.5 cm deeper"
      - "lower by 5 mm on the banana"
      - "grab it five mm deeper"
      - "could you go half a centimeter deeper on the banana"
      - "0,5 cm deeper on the banana"

  - id: depth_shallower_avocado_5mm
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the fingers touched the table while grasping the avocado"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.005, objects: [avocado]}]}
    phrasings:
      - "go 5 mm higher on the avocado"
      - "avocado half a centimetre shallower"
      - "grab the avocado 5mm higher, the fingers touch the table"
      - "half a cm less deep on the avo"
      - "you're grabbing the avacado too deep, raise it 5 mm"
      - "five millimetres higher on the avocado please"
      - "not so deep on the avocado, 0.5 cm higher"
      - "lift the grasp point on the avocado by half a centimeter"
      - "go up 5mm when you grab it"
      - "grasp the avocado 5 mm shallower from now on"

  - id: depth_deeper_chili_15mm
    context:
      phase: collect
      objects: [chili]
      reasons: ["the grasp on the chili failed"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.015, objects: [chili]}]}
    phrasings:
      - "go 1,5 cm deeper on the chili"
      - "chili 1.5 cm lower"
      - "grab the chilli 15 mm deeper"
      - "one and a half centimetres deeper on the chili"
      - "go 15mm lower on the chili please"
      - "you're way above the chili, go down a centimetre and a half"
      - "grasp the chile 1.5cm deeper"
      - "deeper on the chili by 15 millimetres"
      - "try 1,5cm lower on it"
      - "could you grab the chili one and a half cm deeper?"

  - id: depth_deeper_carambola_2cm
    context:
      phase: collect
      objects: [carambola]
      reasons: ["the grasp on the carambola failed"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.02, objects: [carambola]}]}
    phrasings:
      - "go 2 cm deeper on the carambola"
      - "star fruit 2cm lower"
      - "grab the starfruit two centimetres deeper"
      - "20 mm deeper on the carambola"
      - "you're catching only the tip of the star fruit, go 2 cm lower"
      - "deeper on the carambula, 2 cm"
      - "grab it two centimeters lower"
      - "could you go 20mm deeper on the star fruit please"
      - "lower the grasp on the carambola by 2 cm"
      - "two cm deeper on the carambola from now on"

  - id: depth_shallower_grape_3mm
    context:
      phase: collect
      objects: [grape]
      reasons: ["the fingers touched the table while grasping the grape"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.003, objects: [grape]}]}
    phrasings:
      - "go 3 mm higher on the grapes"
      - "grapes 3mm shallower"
      - "grab the grapes three millimetres higher"
      - "you're hitting the table under the grapes, go up 3 mm"
      - "0.3 cm less deep on the grapes"
      - "grasp the grapse 3 mm higher"
      - "raise the grab on the grapes by three mm"
      - "grab them 3mm higher, the fingers scrape the table"
      - "maybe 3 mm higher on the grapes?"
      - "not so deep on the grapes, three millimeters higher"

  - id: depth_deeper_all_inch
    context:
      phase: collect
      objects: [banana, pepper, gourd]
      reasons: ["the grasp on the banana failed", "the grasp on the gourd failed"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.0254}]}
    phrasings:
      - "go an inch deeper on everything"
      - "grab everything one inch lower"
      - "all objects 1 inch deeper"
      - "you're too high on all of them, go down an inch"
      - "deeper by an inch for every object"
      - "go one inch deeper on all of them from now on"
      - "an inch lower on every grab"
      - "everything: one inch deeper"
      - "grab all the objects about an inch deeper"
      - "could you go an inch deeper on all the items?"

  - id: depth_shallower_all
    context:
      phase: collect
      objects: [plate, avocado, grape]
      reasons: ["the fingers touched the table while grasping the plate", "the fingers touched the table while grasping the avocado"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1}]}
    phrasings:
      - "you're grabbing everything too deep"
      - "grab all objects higher"
      - "everything shallower"
      - "the fingers keep hitting the table on every grab, go higher"
      - "not so deep on any of them"
      - "less deep for all objects please"
      - "stop going so low on everything"
      - "higher grasps on all the items from now on"
      - "maybe grab everything a bit higher?"
      - "all of them too deep, go shallower"

  - id: depth_deeper_avocado
    context:
      phase: collect
      objects: [pepper, avocado]
      reasons: ["the grasp on the avocado failed"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [avocado]}]}
    phrasings:
      - "not the pepper, go deeper on the avocado"
      - "leave the pepper as it is, grab the avocado lower"
      - "the pepper is fine, it's the avocado you need to grab deeper"
      - "avocado deeper"
      - "grab the avo lower"
      - "pepper ok, avocado lower"
      - "you're too high on the avacado, go deeper"
      - "it's the avocado, not the pepper, that needs a deeper grasp"
      - "deeper on the avocado please, don't change the pepper"
      - "grab it lower, you're only getting the top"

  - id: depth_shallower_gourd_2cm
    context:
      phase: collect
      objects: [gourd]
      reasons: ["the fingers touched the table while grasping the gourd"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.02, objects: [gourd]}]}
    phrasings:
      - "go 2 cm higher on the gourd"
      - "gourd two centimetres shallower"
      - "grab the gourd 20 mm higher, you're hitting the table"
      - "gord 2cm higher"
      - "you're going too deep on the gourd, raise it by 2 cm"
      - "less deep on the gourd, by two centimeters"
      - "grab it 2 cm higher"
      - "20mm shallower on the gourd please"
      - "two cm higher on the gourd from now on"
      - "not so low on the gourd, 2 cm up"

  - id: depth_shallower_pepper_1cm
    context:
      phase: collect
      objects: [pepper, banana]
      reasons: ["the fingers touched the table while grasping the pepper"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.01, objects: [pepper]}]}
    phrasings:
      - "grab the pepper 1 cm higher"
      - "pepper 1cm shallower"
      - "go a centimetre higher on the pepper"
      - "10 mm less deep on the pepper"
      - "you're too deep on the bell pepper, go up one centimeter"
      - "peper 10mm higher pls"
      - "grab it a cm higher, the fingers hit the table"
      - "not so deep on the pepper, 1 cm higher"
      - "raise the grasp on the pepper by one centimetre"
      - "one centimeter shallower on the pepper please"

  - id: depth_deeper_plate_halfinch
    context:
      phase: collect
      objects: [plate]
      reasons: ["the grasp on the plate failed"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.0127, objects: [plate]}]}
    phrasings:
      - "go half an inch deeper on the plate"
      - "plate half an inch lower"
      - "grab the plate 1/2 inch deeper"
      - "you're missing the rim of the plate, go down half an inch"
      - "half an inch deeper on the plat"
      - "grab it half an inch lower"
      - "deeper by half an inch on the plate please"
      - "0.5 inch lower on the plate"
      - "could you go half an inch deeper when you grab the plate?"
      - "lower on the plate, half an inch"

  - id: depth_deeper_grape
    context:
      phase: collect
      objects: [grape]
      reasons: ["the grasp on the grape failed"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [grape]}]}
    phrasings:
      - "grab the grapes lower"
      - "go deeper on the grapes"
      - "grapes deeper"
      - "you're only catching the top of the bunch, go further down on the grapes"
      - "grapse lower"
      - "grab them deeper"
      - "the fingers are too high on the grapes"
      - "maybe go a little deeper on the grapes?"
      - "dont grab the grapes so high"
      - "deeper grasp on the grapes from now on"

  - id: depth_shallower_banana
    context:
      phase: collect
      objects: [banana]
      reasons: ["the fingers touched the table while grasping the banana"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [banana]}]}
    phrasings:
      - "grab the banana higher"
      - "you're going too deep on the banana"
      - "banana shallower"
      - "not so deep on the bananna"
      - "the fingers hit the table on the banana, go higher"
      - "grab it higher"
      - "less deep on the banana please"
      - "stop grabbing the banana so low"
      - "maybe a little higher on the banana?"
      - "shallower on the banana from now on"

  - id: depth_shallower_chili_4mm
    context:
      phase: collect
      objects: [chili]
      reasons: ["the fingers touched the table while grasping the chili"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.004, objects: [chili]}]}
    phrasings:
      - "go 4 mm higher on the chili"
      - "chili 4mm shallower"
      - "grab the chilli four millimetres higher"
      - "0.4 cm higher on the chili"
      - "you're scraping the table on the chili, go up 4 mm"
      - "4 mm less deep on the chile"
      - "grab it 4mm higher"
      - "raise the grab on the chili by four millimeters"
      - "could you grab the chili 4 mm higher please"
      - "not so deep on the chili, 4 mm up"

  - id: depth_deeper_all_3cm
    context:
      phase: collect
      objects: [gourd, avocado, pepper]
      reasons: ["the grasp on the gourd failed", "the grasp on the pepper failed"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, offset_m: 0.03}]}
    phrasings:
      - "go 3 cm deeper on everything"
      - "grab all objects 3cm lower"
      - "everything 30 mm deeper"
      - "three centimetres lower on all of them"
      - "you're too high on every object, go down 3 cm"
      - "deeper by 3 cm for all items"
      - "30mm deeper on every grab from now on"
      - "could you grab everything three centimeters deeper?"
      - "all items: 3 cm lower"
      - "lower every grasp by 3 cm"

  - id: depth_shallower_carambola
    context:
      phase: collect
      objects: [carambola]
      reasons: ["the fingers touched the table while grasping the carambola"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [carambola]}]}
    phrasings:
      - "grab the star fruit higher"
      - "not so deep on the carambola"
      - "starfruit shallower"
      - "you're grabbing the carambola too deep, the fingers hit the table"
      - "higher on the carambula"
      - "grab it a bit higher"
      - "less deep on the star fruit please"
      - "dont go so low on the carambola"
      - "the fingers jam into the table under the star fruit, go higher"
      - "shallower grasp for the carambola from now on"

  - id: depth_shallower_banana_plate_1cm
    context:
      phase: collect
      objects: [banana, plate, grape]
      reasons: ["the fingers touched the table while grasping the banana", "the fingers touched the table while grasping the plate"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.01, objects: [banana, plate]}]}
    phrasings:
      - "go 1 cm higher on the banana and the plate"
      - "banana and plate 1cm shallower"
      - "grab both the banana and the plate a centimetre higher"
      - "you're too deep on the banana and the plate, raise both by 10 mm"
      - "1 cm less deep on the plate and the banana"
      - "the banana and the plate need to be grabbed one centimetre higher"
      - "bananna + plate 10mm higher"
      - "grapes are fine, but go 1 cm higher on the banana and the plate"
      - "grab the plate and the banana a cm higher from now on"
      - "one centimeter higher on banana and plate please"

  - id: depth_deeper_pepper_chili
    context:
      phase: collect
      objects: [pepper, chili]
      reasons: ["the grasp on the pepper failed", "the grasp on the chili failed"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [pepper, chili]}]}
    phrasings:
      - "grab the pepper and the chili lower"
      - "go deeper on the pepper and the chili"
      - "pepper and chili deeper"
      - "you're too high on both the pepper and the chilli"
      - "deeper on the peper and chili pls"
      - "grab them both lower"
      - "the pepper and the chili both need a deeper grasp"
      - "lower on the pepper, and on the chili too"
      - "maybe go a bit deeper on the pepper and the chili?"
      - "dont grab the pepper or the chili so high"

  - id: depth_shallower_gourd
    context:
      phase: collect
      objects: [carambola, gourd]
      reasons: ["the fingers touched the table while grasping the gourd"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, objects: [gourd]}]}
    phrasings:
      - "not the star fruit, the gourd is where you grab too deep"
      - "the carambola is fine, go higher on the gourd"
      - "leave the star fruit alone, grab the gourd higher"
      - "carambola ok, gourd shallower"
      - "it's the gourd, not the carambola, that needs a higher grasp"
      - "the gord needs a higher grab, don't change the star fruit"
      - "not the starfruit. gourd. higher."
      - "you're fine on the carambola but too deep on the gourd"
      - "only the gourd needs to go higher, keep the carambola as is"
      - "grab the gourd higher, the fingers hit the table"

  # ---------------------------------------------------------------- arm choice, persistent
  - id: arm_left_banana
    context:
      phase: collect
      objects: [banana]
      reasons: ["the banana fell during transport"]
      arms: {banana: right}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [banana]}]}
    phrasings:
      - "use the left arm for the banana"
      - "banana with the left arm"
      - "left arm for the bananna"
      - "from now on the left arm should take the banana"
      - "let the left arm pick the banana"
      - "switch the banana to the left arm"
      - "pick it with the left one"
      - "could the left arm handle the banana instead?"
      - "the right arm keeps messing up the banana, give it to the left"
      - "other arm for the banana"

  - id: arm_right_pepper
    context:
      phase: collect
      objects: [pepper, grape]
      reasons: ["the pepper slipped out of the gripper"]
      arms: {pepper: left, grape: right}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [pepper]}]}
    phrasings:
      - "let the other arm take it"
      - "try the other arm for the pepper"
      - "switch arms for the pepper"
      - "use the right arm for the pepper"
      - "pepper right arm"
      - "the left arm is hopeless with the pepper, use the other one"
      - "other arm on the peper from now on"
      - "maybe the right arm should do the pepper?"
      - "swap to the other arm for it"
      - "dont use the left arm for the pepper anymore"

  - id: arm_left_plate
    context:
      phase: collect
      objects: [plate]
      reasons: ["the plate slipped out of the gripper"]
      arms: {plate: right}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [plate]}]}
    phrasings:
      - "the right arm keeps fumbling the plate"
      - "use the left arm for the plate"
      - "plate left arm"
      - "the right arm is useless with the plate, let the left one do it"
      - "not the right arm for the plate, the left"
      - "switch the plate over to the left arm"
      - "stop using the right arm for the plate"
      - "left one should grab the plat"
      - "could the left arm pick up the plate from now on?"
      - "other arm for the plate please"

  - id: arm_right_grape
    context:
      phase: collect
      objects: [grape, banana]
      reasons: ["the grape fell during transport"]
      arms: {grape: left, banana: left}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [grape]}]}
    phrasings:
      - "use the right arm for the grapes"
      - "grapes with the right arm"
      - "right arm for the grapse"
      - "switch the grapes to the right arm"
      - "the left arm keeps dropping the grapes, use the right"
      - "let the right one pick the grapes from now on"
      - "other arm for the grapes"
      - "could the right arm handle the grapes?"
      - "not the left arm for the grapes"
      - "pick them with the right arm"

  - id: arm_left_chili
    context:
      phase: collect
      objects: [chili]
      reasons: ["the chili was dropped"]
      arms: {chili: right}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [chili]}]}
    phrasings:
      - "use the left arm for the chili"
      - "chili left arm"
      - "left arm for the chilli please"
      - "switch the chili to the left one"
      - "the right arm can't get the chili, try the left"
      - "give the chili to the other arm"
      - "let the left arm pick it"
      - "from now on the chile goes with the left arm"
      - "no more right arm for the chili"
      - "maybe the left arm does better on the chili?"

  - id: arm_right_avocado
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the avocado slipped out of the gripper"]
      arms: {avocado: left}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [avocado]}]}
    phrasings:
      - "use the right arm for the avocado"
      - "avocado right arm"
      - "right arm on the avacado"
      - "switch the avo to the right arm"
      - "the left arm keeps fumbling the avocado"
      - "let the other arm do the avocado"
      - "pick it with the right one from now on"
      - "stop using the left arm for the avocado"
      - "could you use the right arm for the avocado instead?"
      - "left arm is bad at avocados. right arm please"

  - id: arm_left_gourd
    context:
      phase: collect
      objects: [gourd, plate]
      reasons: ["the gourd fell during transport"]
      arms: {gourd: right, plate: left}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [gourd]}]}
    phrasings:
      - "use the left arm for the gourd"
      - "gourd left arm"
      - "left arm for the gord"
      - "switch the gourd to the left arm"
      - "the right arm keeps dropping the gourd, give it to the left"
      - "other arm for the gourd"
      - "pick the gourd with the left one from now on"
      - "let the left arm take it"
      - "could the left arm try the gourd?"
      - "not the right arm for the gourd anymore"

  - id: arm_left_carambola
    context:
      phase: collect
      objects: [carambola, avocado]
      reasons: ["the carambola slipped out of the gripper"]
      arms: {carambola: right, avocado: left}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [carambola]}]}
    phrasings:
      - "switch arms for the star fruit"
      - "use the other arm for the carambola"
      - "left arm for the starfruit"
      - "carambola left arm"
      - "the right arm keeps dropping the star fruit, switch"
      - "let the other one pick the carambola from now on"
      - "try the left arm on the carambula"
      - "swap arms on it"
      - "dont use the right arm for the star fruit"
      - "could the other arm take the carambola?"

  - id: arm_left_all
    context:
      phase: collect
      objects: [banana, pepper, plate]
      reasons: ["the right arm failed to grasp the banana", "the right arm failed to grasp the plate"]
      arms: {banana: right, pepper: right, plate: right}
    expect: {kind: persistent, entries: [{kind: arm, arm: left}]}
    phrasings:
      - "use the left arm for everything"
      - "left arm only from now on"
      - "all objects with the left arm"
      - "the right arm is having a bad day, use the left for all of them"
      - "stop using the right arm, left for everything"
      - "let the left one do all the picking"
      - "left arm for all items pls"
      - "could you switch everything to the left arm?"
      - "everything left arm"
      - "no more right arm, do it all with the left"

  - id: arm_right_all
    context:
      phase: collect
      objects: [grape, chili, avocado]
      reasons: ["the left arm failed to grasp the grape", "the left arm failed to grasp the chili"]
      arms: {grape: left, chili: left, avocado: left}
    expect: {kind: persistent, entries: [{kind: arm, arm: right}]}
    phrasings:
      - "use the right arm for everything"
      - "right arm for all objects"
      - "everything with the right arm from now on"
      - "the left arm keeps failing, let the right one pick all of them"
      - "switch all the objects to the right arm"
      - "all items right arm"
      - "only use the right arm"
      - "could the right arm do all the picks?"
      - "dont use the left arm for anything"
      - "right one for everything pls"

  - id: arm_right_banana_chili
    context:
      phase: collect
      objects: [banana, chili, gourd]
      reasons: ["the banana was dropped", "the chili was dropped"]
      arms: {banana: left, chili: left, gourd: right}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [banana, chili]}]}
    phrasings:
      - "use the right arm for the banana and the chili"
      - "banana and chili with the right arm"
      - "right arm for both the banana and the chilli"
      - "switch the banana and the chili to the right arm"
      - "the left arm keeps dropping the banana and the chili, use the right"
      - "let the right one pick the banana and the chili from now on"
      - "gourd is fine. banana and chili right arm"
      - "could the right arm take the banana and the chili?"
      - "other arm for the banana and the chili"
      - "bananna + chili: right arm"

  - id: arm_right_plate
    context:
      phase: collect
      objects: [banana, plate]
      reasons: ["the plate slipped out of the gripper"]
      arms: {banana: left, plate: left}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [plate]}]}
    phrasings:
      - "the banana is fine, switch the plate to the right arm"
      - "not the banana, the plate should use the right arm"
      - "keep the banana as it is, right arm for the plate"
      - "banana ok. plate right arm"
      - "only the plate needs the other arm, not the banana"
      - "it's the plate that needs switching, not the banana. use the right arm"
      - "leave the banana on the left, give the plate to the right arm"
      - "use the right arm for the plate"
      - "the left arm can't handle the plate, let the right one"
      - "right arm for the plat from now on, banana stays"

  - id: arm_left_banana_right_grape
    context:
      phase: collect
      objects: [banana, grape]
      reasons: ["the banana was dropped", "the grape was dropped"]
      arms: {banana: right, grape: left}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [banana]}, {kind: arm, arm: right, objects: [grape]}]}
    phrasings:
      - "swap the arms: left for the banana, right for the grapes"
      - "use the left arm for the banana and the right arm for the grapes"
      - "banana left arm, grapes right arm"
      - "switch arms on both the banana and the grapes"
      - "the banana should go with the left one and the grapes with the right one"
      - "other arm for the banana, and other arm for the grapes too"
      - "right arm for the grapse and left arm for the bananna"
      - "could you swap which arm does the banana and which does the grapes?"
      - "each arm keeps dropping its object, so swap: banana left, grapes right"
      - "from now on left takes the banana, right takes the grapes"

  # ---------------------------------------------------------------- one-shot nudges
  - id: nudge_left_chili
    context:
      phase: collect
      objects: [chili]
      reasons: ["the grasp on the chili failed"]
    expect: {kind: one_shot, entries: [{kind: nudge, dy: 1, objects: [chili]}]}
    phrasings:
      - "just this once move a bit to the left on the chili"
      - "this time aim a little more left on the chili"
      - "for this try go slightly left on the chili"
      - "only this attempt, shift left a bit for the chilli"
      - "this time grab the chili a bit more to the left"
      - "just for this one, a touch to the left on it"
      - "for this attempt move a little left on the chile"
      - "one time only: a bit further left on the chili"
      - "on this retry nudge left on the chili, don't keep it"
      - "only now, not in general: slightly more to the left for the chili"

  - id: nudge_right_banana
    context:
      phase: collect
      objects: [banana]
      reasons: ["the grasp on the banana failed"]
    expect: {kind: one_shot, entries: [{kind: nudge, dy: -1, objects: [banana]}]}
    phrasings:
      - "just this once move a bit to the right on the banana"
      - "this time go a little more right on the banana"
      - "for this attempt shift right on the bananna"
      - "only this try, a bit to the right for the banana"
      - "this time aim slightly right of where you grabbed the banana last time"
      - "move right a little on it, just this time"
      - "for this pick only, the banana is a bit further right"
      - "one-off: nudge right on the banana"
      - "just this attempt, slightly to the right on the banana please"
      - "this round only go a touch right on the banana"

  - id: nudge_away_plate
    context:
      phase: collect
      objects: [plate]
      reasons: ["the grasp on the plate failed"]
    expect: {kind: one_shot, entries: [{kind: nudge, dx: 1, objects: [plate]}]}
    phrasings:
      - "just this once reach a bit further away on the plate"
      - "this time grab the plate a little further from the arms"
      - "for this try go a bit farther out on the plate, away from the robot"
      - "only this attempt, move away from the robot a bit on the plate"
      - "this time reach a little further out for the plate, away from the arms"
      - "just for this pick, aim a touch further from the arms on it"
      - "for this attempt only, go slightly further away from the arms on the plat"
      - "this go, nudge away from the arms on the plate"
      - "just this time grab the plate a bit farther from the robot"
      - "only now: a bit further from the arms on the plate, then back to normal"

  - id: nudge_toward_gourd
    context:
      phase: collect
      objects: [gourd]
      reasons: ["the grasp on the gourd failed"]
    expect: {kind: one_shot, entries: [{kind: nudge, dx: -1, objects: [gourd]}]}
    phrasings:
      - "just this once move a bit closer to the arms on the gourd"
      - "this time grab the gourd a little nearer to the robot"
      - "for this try aim slightly toward the arms on the gourd"
      - "only this attempt, come in a bit closer to the robot on the gord"
      - "this time the gourd is closer to you than you think, aim nearer the arms"
      - "just for this pick, a touch toward the robot on it"
      - "for this attempt, bring the grasp on the gourd a bit closer to the arms"
      - "this round only: nudge toward the arms on the gourd"
      - "just this time go a bit nearer the robot for the gourd"
      - "one time: slightly closer to the arms on the gourd"

  - id: nudge_left_away_avocado
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the grasp on the avocado failed"]
    expect: {kind: one_shot, entries: [{kind: nudge, dx: 1, dy: 1, objects: [avocado]}]}
    phrasings:
      - "just this once go a bit to the left and a bit further away on the avocado"
      - "this time aim slightly left and further from the arms on the avocado"
      - "for this try, the avocado is a little to the left and farther from the robot"
      - "only this attempt: left a bit and away from the robot on the avo"
      - "this time grab the avacado a touch further from the arms and to the left"
      - "just for this pick, move left and further away from the arms on it"
      - "for this attempt go a bit away from the arms and a bit left on the avocado"
      - "this round only nudge left and away from the robot on the avocado"
      - "just this time, a little further from the robot and more to the left for the avocado"
      - "one time only: avocado, a bit further from the arms and left"

  - id: nudge_right_toward_pepper
    context:
      phase: collect
      objects: [pepper]
      reasons: ["the grasp on the pepper failed"]
    expect: {kind: one_shot, entries: [{kind: nudge, dx: -1, dy: -1, objects: [pepper]}]}
    phrasings:
      - "just this once go a bit to the right and closer to the arms on the pepper"
      - "this time aim slightly right and nearer the robot on the pepper"
      - "for this try, the pepper is a little to the right and closer to the arms"
      - "only this attempt: right a bit and toward the arms on the peper"
      - "this time grab the pepper a touch closer to the arms and to the right"
      - "just for this pick, move right and come in closer to the robot on it"
      - "for this attempt go a bit toward the robot and a bit right on the pepper"
      - "this round only nudge right and toward the arms on the pepper"
      - "just this time, a little nearer the arms and more to the right for the bell pepper"
      - "one time only: pepper, a bit closer to the robot and right"

  - id: nudge_left_grape
    context:
      phase: collect
      objects: [grape, plate]
      reasons: ["the grasp on the grape failed"]
    expect: {kind: one_shot, entries: [{kind: nudge, dy: 1, objects: [grape]}]}
    phrasings:
      - "just this once a bit more to the left on the grapes"
      - "this time move left a little on the grapes"
      - "for this try, the grapes are slightly further left"
      - "only this attempt, shift the grab on the grapes a bit to the left"
      - "this time go a touch left on them"
      - "just for this pick nudge left on the grapse"
      - "for this attempt only move slightly left for the grapes"
      - "this round: grapes a bit to the left"
      - "just this time grab the grapes a little more to the left please"
      - "once only, left a bit on the grape bunch"

  - id: nudge_away_carambola
    context:
      phase: collect
      objects: [carambola]
      reasons: ["the grasp on the carambola failed"]
    expect: {kind: one_shot, entries: [{kind: nudge, dx: 1, objects: [carambola]}]}
    phrasings:
      - "just this once reach a bit further away from the arms on the star fruit"
      - "this time grab the carambola a little farther from the arms"
      - "for this try aim slightly further from the robot on the starfruit"
      - "only this attempt: a bit away from the robot on the carambola"
      - "this time go a touch further from the arms on it"
      - "just for this pick, the star fruit is further from the arms than you think"
      - "for this attempt only reach further out, away from the robot, for the carambula"
      - "this round nudge away from the arms on the carambola"
      - "just this time a little farther from the robot for the star fruit"
      - "one off: further away from the arms on the carambola"

  - id: nudge_toward_plate
    context:
      phase: collect
      objects: [plate]
      reasons: ["the grasp on the plate failed"]
    expect: {kind: one_shot, entries: [{kind: nudge, dx: -1, objects: [plate]}]}
    phrasings:
      - "just this once come a bit closer to the arms on the plate"
      - "this time grab the plate a little nearer the robot"
      - "for this try, the plate is slightly closer to the arms"
      - "only this attempt: toward the robot a bit on the plate"
      - "this time a touch closer to the arms on it"
      - "just for this pick, pull the grasp on the plate in toward the arms"
      - "for this attempt go a bit nearer to the robot on the plat"
      - "this round only nudge toward the arms for the plate"
      - "just this time aim closer to the arms on the plate please"
      - "once: plate, a bit closer to the robot"

  - id: nudge_right_gourd
    context:
      phase: collect
      objects: [gourd, banana]
      reasons: ["the grasp on the gourd failed"]
    expect: {kind: one_shot, entries: [{kind: nudge, dy: -1, objects: [gourd]}]}
    phrasings:
      - "just this once move a bit to the right on the gourd"
      - "this time aim a little more right on the gourd"
      - "for this try, the gourd is slightly further right"
      - "only this attempt: shift right a bit on the gord"
      - "this time go a touch right on it"
      - "just for this pick nudge right on the gourd"
      - "for this attempt only move slightly to the right for the gourd"
      - "this round: gourd, a bit to the right"
      - "just this time grab the gourd a little more to the right please, no need to remember it"
      - "once only, right a bit on the gourd"

  - id: nudge_toward_chili
    context:
      phase: collect
      objects: [chili]
      reasons: ["the grasp on the chili failed"]
    expect: {kind: one_shot, entries: [{kind: nudge, dx: -1, objects: [chili]}]}
    phrasings:
      - "just this once a bit closer to the arms on the chili"
      - "this time the chili is nearer the robot than where you went"
      - "for this try, come in a little toward the arms for the chilli"
      - "only this attempt: chili, closer to the robot"
      - "this time pull in a touch toward the arms on it"
      - "just for this pick, grab the chile a bit nearer to the robot"
      - "for this attempt go slightly closer to the arms on the chili"
      - "this round only the chili needs a grasp nearer the arms"
      - "on this retry aim closer to the robot for the chili please"
      - "one go only, toward the arms a bit on the chili"

  # ---------------------------------------------------------------- one-shot depth
  - id: once_deeper_pepper
    context:
      phase: collect
      objects: [pepper]
      reasons: ["the grasp on the pepper failed"]
    expect: {kind: one_shot, entries: [{kind: depth_offset, sign: 1, objects: [pepper]}]}
    phrasings:
      - "only this time go a bit deeper on the pepper"
      - "just this once grab the pepper lower"
      - "for this try go deeper on the peper"
      - "this attempt only, grab it a bit lower"
      - "one time: pepper deeper"
      - "this time grab the pepper lower, but don't make it a rule"
      - "for this pick only go further down on the pepper"
      - "just this attempt, deeper on the pepper, not permanently"
      - "this round go a little deeper on the bell pepper"
      - "only this once: lower on the pepper"

  - id: once_shallower_plate
    context:
      phase: collect
      objects: [plate]
      reasons: ["the fingers touched the table while grasping the plate"]
    expect: {kind: one_shot, entries: [{kind: depth_offset, sign: -1, objects: [plate]}]}
    phrasings:
      - "just this once grab the plate higher"
      - "only this time not so deep on the plate"
      - "for this try go a bit shallower on the plate"
      - "this attempt only, grab it higher, the fingers hit the table"
      - "one time only: plate higher"
      - "this round grab the plat a little higher"
      - "for this pick only, less deep on the plate"
      - "just this time go higher on the plate, don't keep it for later"
      - "only for this attempt, a bit higher on the plate please"
      - "this once, the plate a touch higher"

  - id: once_deeper_gourd_1cm
    context:
      phase: collect
      objects: [gourd]
      reasons: ["the grasp on the gourd failed"]
    expect: {kind: one_shot, entries: [{kind: depth_offset, sign: 1, offset_m: 0.01, objects: [gourd]}]}
    phrasings:
      - "just this once go 1 cm deeper on the gourd"
      - "only this time grab the gourd a centimetre lower"
      - "for this try, 10 mm deeper on the gourd"
      - "this attempt only: gourd 1cm deeper"
      - "one time, go one centimeter lower on the gord"
      - "for this pick only grab it 1 cm deeper"
      - "this round go 10mm deeper on the gourd, don't store it"
      - "just this time a centimetre deeper on the gourd, not for good"
      - "only for this attempt, lower by 1 cm on the gourd"
      - "this once: 1 cm deeper on the gourd"

  - id: once_shallower_avocado_5mm
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the fingers touched the table while grasping the avocado"]
    expect: {kind: one_shot, entries: [{kind: depth_offset, sign: -1, offset_m: 0.005, objects: [avocado]}]}
    phrasings:
      - "just this once go 5 mm higher on the avocado"
      - "only this time grab the avocado half a centimetre higher"
      - "for this try, 5mm shallower on the avo"
      - "this attempt only: avocado 5 mm up"
      - "one time, half a cm higher on the avacado"
      - "for this pick only grab it 5 mm higher"
      - "this round go five millimetres higher on the avocado"
      - "just this time 0.5 cm less deep on the avocado, not permanently"
      - "only for this attempt, raise the grasp on the avocado by 5 mm"
      - "this once: 5mm higher on the avocado"

  - id: once_deeper_all
    context:
      phase: collect
      objects: [banana, grape, chili]
      reasons: ["the grasp on the banana failed", "the grasp on the chili failed"]
    expect: {kind: one_shot, entries: [{kind: depth_offset, sign: 1}]}
    phrasings:
      - "only this time go a bit deeper on everything"
      - "just this once grab all of them lower"
      - "for this round, deeper on all objects"
      - "this attempt only: everything a bit lower"
      - "one time only, go deeper on every object"
      - "for this try grab all the items a little deeper"
      - "just this round, lower grasps for everything, then back to normal"
      - "only this time, all of them deeper"
      - "this once go a bit further down on all the objects"
      - "for this attempt only, deeper grabs across the board"

  - id: once_shallower_all
    context:
      phase: collect
      objects: [plate, grape, gourd]
      reasons: ["the fingers touched the table while grasping the plate", "the fingers touched the table while grasping the gourd"]
    expect: {kind: one_shot, entries: [{kind: depth_offset, sign: -1}]}
    phrasings:
      - "only this time grab everything a bit higher"
      - "just this once not so deep on any of them"
      - "for this round, shallower on all objects"
      - "this attempt only: everything higher"
      - "one time only, less deep on every object"
      - "for this try grab all the items a little higher, the fingers keep hitting the table"
      - "just this round higher grasps for everything, then back to normal"
      - "only this time all of them shallower"
      - "this once go a bit less deep on all the objects"
      - "for this attempt only, higher grabs across the board"

  # ---------------------------------------------------------------- one-shot arm
  - id: once_arm_right_banana
    context:
      phase: collect
      objects: [banana]
      reasons: ["the grasp on the banana failed"]
      arms: {banana: left}
    expect: {kind: one_shot, entries: [{kind: arm, arm: right, objects: [banana]}]}
    phrasings:
      - "for this try use the right arm for the banana"
      - "just this once let the right arm take the banana"
      - "only this time, banana with the right arm"
      - "this attempt only: right arm for the bananna"
      - "one time, try the other arm on the banana"
      - "for this pick only use the right one for it"
      - "this round let the other arm grab it"
      - "just this time right arm for the banana, don't change it for good"
      - "only for this attempt, switch the banana to the right arm"
      - "this once: banana, right arm"

  - id: once_arm_left_grape
    context:
      phase: collect
      objects: [grape]
      reasons: ["the grasp on the grape failed"]
      arms: {grape: right}
    expect: {kind: one_shot, entries: [{kind: arm, arm: left, objects: [grape]}]}
    phrasings:
      - "for this try use the left arm for the grapes"
      - "just this once let the left arm take the grapes"
      - "only this time grapes with the left arm"
      - "this attempt only: left arm for the grapse"
      - "one time, try the other arm for the grapes"
      - "for this pick only use the left one for them"
      - "this round let the other arm pick them"
      - "just this time left arm on the grapes, not permanently"
      - "only for this attempt, switch the grapes to the left arm"
      - "this once: grapes, left arm"

  - id: once_arm_left_chili
    context:
      phase: collect
      objects: [chili, pepper]
      reasons: ["the grasp on the chili failed"]
      arms: {chili: right, pepper: left}
    expect: {kind: one_shot, entries: [{kind: arm, arm: left, objects: [chili]}]}
    phrasings:
      - "just this once let the other arm try the chili"
      - "for this attempt switch arms on the chili"
      - "only this time use the left arm for the chili"
      - "this try: other arm for the chilli"
      - "one time only, swap arms for the chili"
      - "for this pick let the left one grab it"
      - "this round the chili goes with the other arm, just this once"
      - "just this time try the left arm on the chile"
      - "only for this attempt, chili with the other arm"
      - "this once swap to the left arm for the chili"

  - id: once_arm_right_plate
    context:
      phase: collect
      objects: [plate]
      reasons: ["the grasp on the plate failed"]
      arms: {plate: left}
    expect: {kind: one_shot, entries: [{kind: arm, arm: right, objects: [plate]}]}
    phrasings:
      - "for this try use the right arm for the plate"
      - "just this once let the right arm take the plate"
      - "only this time, plate with the right arm"
      - "this attempt only: right arm for the plat"
      - "one time, the other arm for the plate"
      - "for this pick only, right one on it"
      - "this round let the other arm grab the plate"
      - "just this time right arm for the plate, then go back to normal"
      - "only for this attempt switch the plate to the right arm"
      - "this once: plate, right arm"

  - id: once_arm_left_avocado
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the grasp on the avocado failed"]
      arms: {avocado: right}
    expect: {kind: one_shot, entries: [{kind: arm, arm: left, objects: [avocado]}]}
    phrasings:
      - "just this once use the left arm for the avocado"
      - "for this try let the other arm do the avocado"
      - "only this time: avocado with the left arm"
      - "this attempt, switch the avo to the left arm, just once"
      - "one time only try the left one on the avacado"
      - "for this pick let the left arm take it"
      - "this round the other arm for the avocado, then back to the right"
      - "just this time left arm on the avocado, don't make it permanent"
      - "only for this attempt, swap arms on the avocado"
      - "this once: left arm, avocado"

  # ---------------------------------------------------------------- one-shot grip
  - id: once_grip_firm_avocado
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the avocado slipped out of the gripper"]
    expect: {kind: one_shot, entries: [{kind: grip, grip: firm, objects: [avocado]}]}
    phrasings:
      - "just this once squeeze the avocado harder"
      - "only this time hold the avocado tighter"
      - "for this try grip the avo a bit firmer"
      - "this attempt only: avocado tighter"
      - "one time, firmer grip on the avacado"
      - "for this pick only hold it harder"
      - "this round squeeze the avocado more, but don't keep it"
      - "just this time more force on the avocado, not permanently"
      - "only for this attempt, a tighter grip on the avocado"
      - "this once: hold the avocado firmly"

  - id: once_grip_gentle_grape
    context:
      phase: collect
      objects: [grape]
      reasons: ["the grape was crushed"]
    expect: {kind: one_shot, entries: [{kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - "just this once go easy on the grapes"
      - "only this time hold the grapes more gently"
      - "for this try, gentler on the grapes"
      - "this attempt only: grapes softer"
      - "one time, lighter grip on the grapse"
      - "for this pick only don't squeeze them so hard"
      - "this round ease up on the grapes, then back to normal"
      - "just this time a softer grip on the grapes, not for good"
      - "only for this attempt, less force on the grapes"
      - "this once: not so tight on the grapes"

  # ---------------------------------------------------------------- one-shot, two requests
  - id: once_arm_left_deeper_banana
    context:
      phase: collect
      objects: [banana]
      reasons: ["the grasp on the banana failed"]
      arms: {banana: right}
    expect: {kind: one_shot, entries: [{kind: arm, arm: left, objects: [banana]}, {kind: depth_offset, sign: 1, objects: [banana]}]}
    phrasings:
      - "this time use the left arm and grab the banana a bit lower"
      - "just this once: left arm for the banana, and go deeper"
      - "for this try, switch the banana to the left arm and grab it lower"
      - "only this attempt, other arm on the banana and a deeper grasp"
      - "one time only: left arm, deeper, banana"
      - "this round let the left one take the banana and go a bit further down on it"
      - "just this time grab the bananna lower with the left arm"
      - "for this pick only, deeper on the banana and use the left arm"
      - "only this once, left arm plus deeper grab on the banana"
      - "this time left arm on the banana, and lower. not permanently"

  - id: nudge_left_deeper_carambola
    context:
      phase: collect
      objects: [carambola]
      reasons: ["the grasp on the carambola failed"]
    expect: {kind: one_shot, entries: [{kind: nudge, dy: 1, objects: [carambola]}, {kind: depth_offset, sign: 1, objects: [carambola]}]}
    phrasings:
      - "just this once a bit more to the left on the star fruit, and go deeper"
      - "this time move left a little and grab the carambola lower"
      - "for this try: carambola, slightly left and deeper"
      - "only this attempt, shift left on the starfruit and go further down"
      - "this round go a touch left and a bit deeper on it"
      - "just for this pick, a little left and lower on the carambula"
      - "for this attempt only, deeper and a bit to the left on the star fruit"
      - "one time only: left a bit, lower a bit, star fruit"
      - "just this time grab the carambola a bit lower and more to the left"
      - "this once nudge left and deeper on the carambola"

  # ---------------------------------------------------------------- segmentation prompts
  - id: prompt_carambola_yellow_star
    context:
      phase: collect
      objects: [carambola, banana]
      reasons: ["the carambola was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [carambola], words: [yellow, star]}]}
    phrasings:
      - "it's the yellow star shaped fruit"
      - "the carambola is the yellow star thing"
      - "look for a yellow star"
      - "star fruit = the yellow one shaped like a star"
      - "its yellow and shaped like a star"
      - "the carambola looks like a yellow star from above"
      - "yellow, star shaped. that's the carambola"
      - "try 'yellow star-shaped fruit'"
      - "it's a yellow fruit with a star cross-section"
      - "you can't see it? it's the yellow star"
      - "the thing that looks like a yellow star is the carambola"

  - id: prompt_chili_red_thin
    context:
      phase: collect
      objects: [chili, pepper]
      reasons: ["the chili was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [chili], words: [red, thin]}]}
    phrasings:
      - "the chili is the thin red one"
      - "it's small, thin and red"
      - "look for a thin red pod"
      - "chilli: thin and red"
      - "try describing it as a thin red chili"
      - "the thin red one, that's the chili"
      - "it's red and really thin, like a finger"
      - "you missed it, it's the thin red chile"
      - "the chili is red and thin, not the big pepper"
      - "search for something thin and red"

  - id: prompt_gourd_green_bumpy
    context:
      phase: collect
      objects: [gourd]
      reasons: ["the gourd was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [gourd], words: [green, bumpy]}]}
    phrasings:
      - "the gourd is the green bumpy one"
      - "look for something green and bumpy"
      - "it's green with a bumpy skin"
      - "gourd: bumpy green vegetable"
      - "its the bumpy green thing"
      - "try 'green bumpy gourd'"
      - "the gord is green and bumpy"
      - "can't find it? it's the bumpy green one"
      - "describe it as green and bumpy"
      - "green, bumpy, kind of long. that's the gourd"

  - id: prompt_plate_white_round
    context:
      phase: collect
      objects: [plate, grape]
      reasons: ["the plate was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [plate], words: [white, round]}]}
    phrasings:
      - "the plate is the white round thing"
      - "look for a round white plate"
      - "it's white and round, you can't miss it"
      - "plate: white, round, flat"
      - "its a round white dish"
      - "try 'white round plate'"
      - "the plat is white and round"
      - "the white round one is the plate"
      - "you didn't see it? it's the round white thing on the table"
      - "search for something round and white"

  - id: prompt_grape_purple_bunch
    context:
      phase: collect
      objects: [grape]
      reasons: ["the grape was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [grape], words: [purple, bunch]}]}
    phrasings:
      - "the grapes are a purple bunch"
      - "look for a bunch of purple grapes"
      - "it's a purple bunch"
      - "grapes: small purple balls in a bunch"
      - "its the purple bunch of berries"
      - "try 'purple grape bunch'"
      - "the grapse are purple and in a bunch"
      - "can't see them? purple bunch, right there"
      - "describe them as a bunch of purple fruit"
      - "purple, in a bunch. those are the grapes"

  - id: prompt_grape_green_small
    context:
      phase: collect
      objects: [grape, avocado]
      reasons: ["the grape was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [grape], words: [green, small]}]}
    phrasings:
      - "the grapes are small and green"
      - "look for small green grapes"
      - "they're green and small, in a little cluster"
      - "grapes: small green balls"
      - "its the small green ones, not the avocado"
      - "try 'small green grapes'"
      - "the grapse are small green berries"
      - "can't see them? small and green"
      - "describe them as small green fruit"
      - "small, green, round. those are the grapes"

  - id: prompt_banana_yellow_curved
    context:
      phase: collect
      objects: [banana]
      reasons: ["the banana was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [banana], words: [yellow, curved]}]}
    phrasings:
      - "the banana is the yellow curved one"
      - "look for something yellow and curved"
      - "it's long, yellow and curved"
      - "banana: curved yellow fruit"
      - "its the curved yellow thing"
      - "try 'yellow curved banana'"
      - "the bananna is yellow and curved"
      - "you missed it? it's the curved yellow one"
      - "describe it as a curved yellow fruit"
      - "yellow and curved, thats the banana"

  - id: prompt_avocado_dark_green
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the avocado was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [avocado], words: [dark, green]}]}
    phrasings:
      - "the avocado is the dark green one"
      - "look for a dark green oval thing"
      - "it's dark green and egg shaped"
      - "avocado: dark green, bumpy skin"
      - "its dark green, almost black"
      - "try 'dark green avocado'"
      - "the avacado is the dark green fruit"
      - "can't find it? dark green, about the size of a fist"
      - "describe it as dark green"
      - "dark green and pear shaped, that's the avocado"

  - id: prompt_pepper_orange_bell
    context:
      phase: collect
      objects: [pepper, chili]
      reasons: ["the pepper was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [pepper], words: [orange, bell]}]}
    phrasings:
      - "the pepper is the orange bell pepper"
      - "look for an orange bell pepper"
      - "it's an orange bell pepper, big and shiny"
      - "pepper: orange, bell shape"
      - "its orange and shaped like a bell"
      - "try 'orange bell pepper'"
      - "the peper is orange, a bell pepper"
      - "you missed it? the big orange bell one"
      - "describe it as an orange bell pepper"
      - "orange, bell shaped, that's the pepper, not the chili"

  - id: prompt_plate_blue_plastic
    context:
      phase: reset
      objects: [plate, banana]
      reasons: ["the plate was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [plate], words: [blue, plastic]}]}
    phrasings:
      - "the plate is blue plastic"
      - "look for a blue plastic plate"
      - "it's a blue plastic thing, flat"
      - "plate: blue, plastic"
      - "its the blue plastic dish"
      - "try 'blue plastic plate'"
      - "the plat is made of blue plastic"
      - "cant see it? its blue plastic"
      - "describe it as a blue plastic plate"
      - "blue and plastic, that's the plate"

  - id: prompt_carambola_green_ridged
    context:
      phase: collect
      objects: [carambola, avocado]
      reasons: ["the carambola was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [carambola], words: [green, ridged]}]}
    phrasings:
      - "the star fruit is still green, look for a green ridged fruit"
      - "it's green and ridged"
      - "carambola: green and ridged"
      - "look for something green and ridged"
      - "its the ridged green one"
      - "try 'green ridged fruit'"
      - "the carambula is green and ridged"
      - "can't find it? it's the green ridged one"
      - "describe it as a ridged green fruit"
      - "green, ridged, a bit waxy. that's the star fruit"

  # ---------------------------------------------------------------- two requests in one message
  - id: prompt_carambola_chili
    context:
      phase: collect
      objects: [carambola, chili]
      reasons: ["the carambola was not found in the image", "the chili was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [carambola], words: [yellow, star]}, {kind: segmentation_prompt, objects: [chili], words: [small, red]}]}
    phrasings:
      - "the star fruit is the yellow star and the chili is the small red one"
      - "carambola: yellow star. chili: small red pod"
      - "look for a yellow star for the carambola and a small red thing for the chili"
      - "the yellow star is the carambola, the small red one is the chili"
      - "star fruit looks like a yellow star, chilli is small and red"
      - "both missing? the carambola is a yellow star, the chili is small and red"
      - "yellow star = carambola, small red = chili"
      - "the carambola is yellow and star shaped; the chili is small and red"
      - "try 'yellow star' for the star fruit and 'small red' for the chili"
      - "chili is the small red one and the carambola is the yellow star shaped one"

  - id: depth_deeper_gourd_grip_gentle_grape
    context:
      phase: collect
      objects: [gourd, grape]
      reasons: ["the grasp on the gourd failed", "the grape was crushed"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [gourd]}, {kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - "go deeper on the gourd and hold the grapes gentler"
      - "gourd deeper, grapes softer"
      - "grab the gourd lower. also you're crushing the grapes, ease up"
      - "two things: deeper on the gourd, gentler on the grapes"
      - "lower on the gord and dont squeeze the grapse so hard"
      - "the gourd needs a deeper grasp and the grapes a lighter grip"
      - "you're too high on the gourd and too rough with the grapes"
      - "go further down on the gourd, and go easy on the grapes"
      - "could you grab the gourd a bit lower and be gentler with the grapes?"
      - "grapes are getting squished and the gourd grab is too shallow, fix both"

  - id: grip_firm_banana_arm_left_plate
    context:
      phase: collect
      objects: [banana, plate]
      reasons: ["the banana slipped out of the gripper", "the plate was dropped"]
      arms: {banana: right, plate: right}
    expect: {kind: persistent, entries: [{kind: grip, grip: firm, objects: [banana]}, {kind: arm, arm: left, objects: [plate]}]}
    phrasings:
      - "hold the banana tighter and use the left arm for the plate"
      - "banana firmer, plate left arm"
      - "grip the banana harder. and the plate should go with the left arm"
      - "two things: tighter on the banana, left arm for the plate"
      - "squeeze the bananna more and switch the plate to the left arm"
      - "the banana needs a firmer grip and the plate needs the other arm"
      - "left arm for the plate, and stop being so gentle with the banana"
      - "could you grip the banana harder and let the left arm take the plate?"
      - "the banana keeps slipping, squeeze it; also the right arm keeps fumbling the plate, give it to the left"
      - "plate with the left one, banana with more force"

  - id: arm_right_depth_shallower_avocado
    context:
      phase: collect
      objects: [avocado]
      reasons: ["the fingers touched the table while grasping the avocado"]
      arms: {avocado: left}
    expect: {kind: persistent, entries: [{kind: arm, arm: right, objects: [avocado]}, {kind: depth_offset, sign: -1, objects: [avocado]}]}
    phrasings:
      - "use the right arm for the avocado and grab it higher"
      - "avocado: right arm, shallower"
      - "switch the avo to the right arm and don't go so deep"
      - "right arm for the avocado, and a higher grasp"
      - "the left arm is going too deep on the avocado. use the right one, and grab higher"
      - "other arm for the avacado, and less deep"
      - "grab the avocado higher, with the right arm"
      - "could the right arm take the avocado, and not so deep please"
      - "two changes for the avocado: right arm, higher grab"
      - "higher on the avocado and switch to the right arm for it"

  - id: depth_shallower_plate_5mm_grip_firm_plate
    context:
      phase: collect
      objects: [plate]
      reasons: ["the plate slipped out of the gripper"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: -1, offset_m: 0.005, objects: [plate]}, {kind: grip, grip: firm, objects: [plate]}]}
    phrasings:
      - "grab the plate 5 mm higher and hold it tighter"
      - "plate: 5mm higher, firmer grip"
      - "go half a centimetre higher on the plate and squeeze it harder"
      - "the fingers hit the table and the plate slips, so 5 mm higher and grip harder"
      - "5 mm less deep on the plate, and more grip force"
      - "hold the plat tighter and go up 5mm"
      - "raise the grasp on the plate by half a cm and don't be so gentle with it"
      - "could you grip the plate harder and grab it 5 mm higher?"
      - "two things on the plate: half a centimeter higher, tighter grip"
      - "firmer on the plate, and five millimetres shallower"

  - id: grip_firm_all_depth_deeper_pepper_1cm
    context:
      phase: collect
      objects: [pepper, banana, grape]
      reasons: ["the grasp on the pepper failed", "the banana slipped out of the gripper"]
    expect: {kind: persistent, entries: [{kind: grip, grip: firm}, {kind: depth_offset, sign: 1, offset_m: 0.01, objects: [pepper]}]}
    phrasings:
      - "grip everything harder and go 1 cm deeper on the pepper"
      - "all objects tighter, pepper 1cm deeper"
      - "squeeze all of them more, and grab the pepper a centimetre lower"
      - "two things: firmer grip on everything, 10 mm deeper on the pepper"
      - "hold every object tighter. also the peper needs to be grabbed 1 cm lower"
      - "go one centimeter deeper on the pepper and grip all the items harder"
      - "everything keeps slipping so grip harder, and the pepper: 1 cm lower"
      - "could you grip all objects more firmly and go 10mm deeper on the pepper?"
      - "pepper a cm lower please, and more grip force across the board"
      - "dont be so gentle with any of them, and go 1 cm deeper on the bell pepper"

  - id: arm_left_grip_gentle_grape
    context:
      phase: collect
      objects: [grape]
      reasons: ["the grape was crushed"]
      arms: {grape: right}
    expect: {kind: persistent, entries: [{kind: arm, arm: left, objects: [grape]}, {kind: grip, grip: gentle, objects: [grape]}]}
    phrasings:
      - "use the left arm for the grapes and hold them more gently"
      - "grapes: left arm, softer grip"
      - "switch the grapes to the left arm and ease up on them"
      - "left arm for the grapse, and dont squeeze them so hard"
      - "the right arm keeps crushing the grapes. left arm, and gentler"
      - "other arm for the grapes and a lighter grip"
      - "gentler on the grapes and let the left one pick them"
      - "could the left arm take the grapes, and go easy on them?"
      - "two changes for the grapes: left arm, less force"
      - "grapes with the left arm from now on, and not so tight"

  - id: grip_gentle_avocado_firm_pepper
    context:
      phase: collect
      objects: [avocado, pepper]
      reasons: ["the avocado was bruised", "the pepper slipped out of the gripper"]
    expect: {kind: persistent, entries: [{kind: grip, grip: gentle, objects: [avocado]}, {kind: grip, grip: firm, objects: [pepper]}]}
    phrasings:
      - "gentler on the avocado, harder on the pepper"
      - "avocado softer, pepper tighter"
      - "you're crushing the avocado but the pepper keeps slipping. ease off the avocado and squeeze the pepper more"
      - "less force on the avo, more force on the pepper"
      - "hold the pepper tighter and the avocado gentler"
      - "dont squeeze the avacado so hard, but do squeeze the peper harder"
      - "the avocado needs a lighter grip and the pepper a firmer one"
      - "could you go easy on the avocado and grip the pepper harder?"
      - "two things: avocado gentler, pepper firmer"
      - "stop being so soft with the pepper and so rough with the avocado"

  - id: depth_deeper_grip_firm_chili
    context:
      phase: collect
      objects: [chili]
      reasons: ["the chili slipped out of the gripper"]
    expect: {kind: persistent, entries: [{kind: depth_offset, sign: 1, objects: [chili]}, {kind: grip, grip: firm, objects: [chili]}]}
    phrasings:
      - "the chili wriggles free because you only catch the tip, go deeper and squeeze harder"
      - "chili: deeper and tighter"
      - "grab the chilli lower and hold it harder"
      - "you're too high on the chili and too gentle with it, fix both"
      - "deeper grasp and firmer grip on the chili"
      - "it keeps slipping, grab it lower and squeeze more"
      - "go further down on the chile and don't be so gentle with it"
      - "could you go deeper on the chili and grip it a bit tighter?"
      - "two things for the chili: lower, harder"
      - "tighter on the chili and deeper as well"

  - id: prompt_gourd_striped_grip_firm_gourd
    context:
      phase: collect
      objects: [gourd]
      reasons: ["the gourd was not found in the image"]
    expect: {kind: persistent, entries: [{kind: segmentation_prompt, objects: [gourd], words: [striped]}, {kind: grip, grip: firm, objects: [gourd]}]}
    phrasings:
      - "the gourd is the striped one, and hold it tighter, it's heavy"
      - "it's the striped thing. also squeeze it harder when you pick it"
      - "gourd: striped. grip: firmer"
      - "look for something striped, and grip it firmly"
      - "the gord is striped; and it's heavy so hold it harder"
      - "striped one = gourd. don't be gentle with it"
      - "try 'striped gourd', and a tighter grip on it please"
      - "it's striped, and it slips easily, so grip harder"
      - "two things: the gourd is striped, and it needs a firmer grip"
      - "the striped one is the gourd, grab it with more force"

  # ---------------------------------------------------------------- not understood
  - id: grip_praise_plate
    context:
      phase: collect
      objects: [plate]
      reasons: ["the plate was not fully inside the basket"]
    expect: {kind: not_understood}
    phrasings:
      - "that grip on the plate was perfect"
      - "nice, the plate grip looks great now"
      - "good job holding the plate"
      - "wow perfect grab on the plate"
      - "the grip on the plate is spot on, well done"
      - "yes!! that's how you hold a plate"
      - "love how you picked up the plate"
      - "great plate pick, thanks"
      - "you finally got the plate right, nice work"
      - "plate grip: chef's kiss"

  - id: arm_question
    context:
      phase: collect
      objects: [banana, grape]
      reasons: ["the banana was dropped"]
      arms: {banana: left, grape: left}
    expect: {kind: not_understood}
    phrasings:
      - "why do you always use the left arm?"
      - "which arm picked the banana?"
      - "is the right arm broken or something?"
      - "how do you decide which arm to use"
      - "does the left arm have a better gripper?"
      - "what arm are you using for the grapes?"
      - "can the right arm even reach the banana?"
      - "why is it always the left one"
      - "wait, which arm dropped the banana"
      - "is there a reason the right arm never moves?"

  - id: arm_impossible
    context:
      phase: collect
      objects: [plate, gourd]
      reasons: ["the plate was dropped"]
      arms: {plate: left, gourd: right}
    expect: {kind: not_understood}
    phrasings:
      - "use a third arm"
      - "can you add a third arm for the plate"
      - "get a third arm in there to hold the plate"
      - "use both arms at the same time to lift the plate"
      - "have both arms carry the gourd together"
      - "grow another arm lol"
      - "use the middle arm for the gourd"
      - "bring in a third robot arm for the gourd"
      - "attach a suction cup to the left arm"
      - "swap the gripper for a bigger one"

  - id: grip_impossible
    context:
      phase: collect
      objects: [gourd]
      reasons: ["the gourd slipped out of the gripper"]
    expect: {kind: not_understood}
    phrasings:
      - "grip with 200 newtons"
      - "squeeze the gourd with 500 N"
      - "use a thousand newtons of force on the gourd"
      - "set the grip force on the gourd to 2 kilonewtons"
      - "glue the gourd to the fingers"
      - "magnetize the gripper"
      - "use vacuum suction on the gourd"
      - "heat the fingers up so they stick to the gourd"
      - "grip it at 250 N"
      - "apply exactly 150 newtons to the gourd"

  - id: depth_question
    context:
      phase: collect
      objects: [pepper]
      reasons: ["the grasp on the pepper failed"]
    expect: {kind: not_understood}
    phrasings:
      - "how deep do you grab the pepper?"
      - "hmm, maybe the pepper is just too shiny"
      - "what's the current grasp depth?"
      - "is the pepper too big for the gripper?"
      - "i wonder if the pepper is rolling"
      - "why does it keep missing the pepper"
      - "did the fingers touch the table?"
      - "interesting, it grabbed the pepper fine yesterday"
      - "how many centimetres deep does it grab?"
      - "what's going wrong with the pepper"

  - id: nudge_smalltalk
    context:
      phase: collect
      objects: [chili]
      reasons: ["the grasp on the chili failed"]
    expect: {kind: not_understood}
    phrasings:
      - "ok that was close"
      - "almost had it!"
      - "so close, the chili was right there"
      - "lol the chili is winning"
      - "where exactly did it try to grab?"
      - "was that off to the left or the right?"
      - "hold on, let me look at the camera"
      - "brb checking the table"
      - "nice try"
      - "hmm"

  - id: prompt_question
    context:
      phase: collect
      objects: [carambola]
      reasons: ["the carambola was not found in the image"]
    expect: {kind: not_understood}
    phrasings:
      - "what do you see in the image?"
      - "can't you see the carambola?"
      - "how can you not find it, it's right there"
      - "is the camera even on?"
      - "what does a carambola look like to you?"
      - "why is the star fruit never detected"
      - "ugh, the camera again"
      - "did someone move the star fruit?"
      - "i put it there myself, weird that you don't see it"
      - "which objects did you find?"
