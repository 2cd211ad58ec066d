"""The correction parser's words: the word lists and compiled patterns every reading is made
of (numbers and units, cue words of each intent, clause and sentence boundaries, approval,
looks, and the polarity signals of :mod:`services.correction.polarity`). Only data here: which
way a word points and what a sentence means are decided by the modules that import it; this one
imports nothing of the package."""

from __future__ import annotations

import re

__all__ = [
    "ACCEPT",
    "ADMIRED",
    "AND",
    "ARM_NAMED",
    "ARM_REFUSED",
    "AS_IT_IS",
    "BACK",
    "BARE_AMOUNT",
    "BY_HAND",
    "CELL_WIDE",
    "CLAUSE",
    "COLOUR",
    "COMPARED",
    "CONTACT",
    "CONTAINER_NAMES",
    "CONTAINER_WORDS",
    "CONTAINMENT_INTENTS",
    "CONTAINMENT_WORDS",
    "CONTRAST",
    "COUNT",
    "CUES",
    "DEFINES",
    "DEPTH_DEEPER",
    "DEPTH_HIGHER",
    "DEPTH_PLACE",
    "DEPTH_TOO_DEEP",
    "DEPTH_TOO_HIGH",
    "DEPTH_WORDS",
    "DESC_END",
    "DIRECTIVE",
    "DISMISSED_AFTER",
    "DISMISSED_BEFORE",
    "DISPUTED",
    "EASY_VERBS",
    "EMPTIED",
    "EVEN_IF",
    "EVERYTHING",
    "EXACT",
    "EXACT_WORDS",
    "FASTER",
    "FILLER",
    "FLIP",
    "FORCE",
    "GOOD",
    "GRIP_AMOUNT",
    "GRIP_FIRM",
    "GRIP_GENTLE",
    "GRIP_HARM_FIRM",
    "GRIP_HARM_GENTLE",
    "GRIP_LESS",
    "GRIP_MORE",
    "GRIP_SAID",
    "GRIP_SQUEEZE",
    "GRIP_TROUBLE",
    "GRIP_WORDS",
    "GROUPS",
    "IS_IN",
    "IS_OUT",
    "JUST_SO",
    "KEY_WORDS",
    "KIND_WORDS",
    "LAST",
    "LATER",
    "LEN",
    "LOOKS_ONLY",
    "LOOK_ADJ",
    "LOOK_WORDS",
    "LOOSE",
    "MISTAKEN_FOR_CONTAINMENT",
    "MUSING",
    "MUST",
    "NEAR",
    "NEED_NOT",
    "NEG",
    "NOTE_STATE",
    "NOT_YET",
    "NO_MATTER",
    "NUDGE_X",
    "NUDGE_Y",
    "NUM",
    "OBLIGE",
    "OF_AN_OBJECT",
    "OF_A_KIND",
    "OF_OBJECT",
    "ONE_OUT",
    "ONE_SHOT",
    "OPPOSITE",
    "OTHER_ARM",
    "OVERRULED",
    "PARTIAL_STATE",
    "PARTLY_IN",
    "PARTLY_OUT",
    "PERCENT",
    "PERMIT",
    "PHRASAL_UP",
    "PRAISE",
    "PROHIBIT",
    "PRONOUN",
    "QUESTION",
    "RANKS",
    "REJECT",
    "RELAX_STRICT",
    "REQUIREMENT",
    "SECONDS",
    "SEGMENT_PHRASE",
    "SENTENCE",
    "SLOWER",
    "SOONER",
    "SORTING_CUE",
    "SPEED_WORDS",
    "STICK_OUT",
    "SUBJECT",
    "SUGGESTION",
    "TAKE_BACK",
    "THE_REST",
    "TIGHTEN_STRICT",
    "TOO",
    "TOO_FAST",
    "TOO_LAX",
    "UNDER",
    "UNDO",
    "UNITS",
    "UNSEEN",
    "VISUAL",
    "WORDS",
    "WORD_NUMBERS",
    "WRONG_TO_FAIL",
]


# ------------------------------------------------------------------ containment polarity
# negations, fused ones typed without the apostrophe, and "stop/quit doing" (stop accepting)
NEG = (
    r"(?:\bnot\b|n't\b|\bnever\b|\bno\b|\bnothing\b|\bnor\b|\bstop\b|\bquit\b|"
    r"\b(?:dont|doesnt|isnt|arent|cant|shouldnt|wont|didnt|neednt|mustnt)\b)"
)

TOO = r"\b(?:too|so|that|very|way too|a bit too|overly)\s+"

ACCEPT = re.compile(
    r"\b(fine|ok|okay|alright|all right|acceptable|accept(?:ed|s|ing)?|good enough|plenty|"
    r"(?<=is )enough|(?<='s )enough|will do|suffices|"
    r"counts?(?! to (?:\d|one|two|three|four|five|six|seven|eight|nine|ten)\b)|"
    r"allowed|tolerable|mind|pass(?:es|ed|ing)?|success(?:ful)?|succeeds?|credit)\b"
)

REJECT = re.compile(r"\b(fail(?:s|ed|ing|ure)?|reject(?:s|ed|ing)?|wrong)\b")

# the robot's verdict, disputed by what follows ("you passed that but half of it hung out")
DISPUTED = re.compile(
    r"\b(?:you|u|it|the (?:robot|check|verifier|system))\s+(?:just\s+)?"
    r"(passed|accepted|counted|approved|failed|rejected)\s+(?:it|that|this|them|the \w+)\b"
    r"[^.!?]*?\b(?:but|though|although|even though|even if|while)\b"
    # ... or complained of as a habit: "you keep failing the banana", "it keeps passing ..."
    r"|\b(?:you|u|it|the (?:robot|check|verifier|system))\s+(?:keeps?|kept)\s+"
    r"(passing|accepting|counting|approving|failing|rejecting)\b"
)

# failing an object, itself called a mistake
WRONG_TO_FAIL = re.compile(
    r"\b(?:fail\w*|reject\w*|marking (?:it|them) (?:as )?(?:failed|a fail\w*))\b.*\b(?:is|was|are)"
    r" (?:wrong|a mistake|silly|unfair|not right|too harsh|overkill)\b|"
    # "you failed that for nothing"
    r"\b(?:fail|reject)\w* (?:that|this|it|them|the \w+) (?:for nothing|for no reason|unfairly|"
    r"wrongly|by mistake)\b"
)

NO_MATTER = re.compile(
    r"\b(no|not a) (?:big )?(?:problem|deal|issue)\b|\bwho cares\b|"
    r"\b(?:does|do)(?:n't|nt| not) matter\b|\bdon'?t care\b"
)

STICK_OUT = (
    r"(?:stick|poke|hang|be outside|overhang|dangl\w*|jut|protrude|spill|"
    r"be (?:past|over|beyond) the (?:rim|edge|side))"
)

PROHIBIT = re.compile(
    r"\b(?:(?:may|must|should|can)(?:n't| not|nt)|can't|cannot|won't|mustn't) (?:\w+ )?"
    + STICK_OUT
    + "|"
    r"\b(?:nothing|no part|no object|none of (?:it|them)) (?:may|must|should|can|is allowed to) "
    r"(?:\w+ )?" + STICK_OUT + "|"
    # "nothing perched on the edge": no object left partly in
    r"\bnothing (?:\w+ )?(?:perched|balanced|resting|sitting|lying|left) (?:on|over|across) "
    r"the (?:rim|edge|side)"
)

# a permission to stick out: "it can stick out", "may hang over the rim", "is allowed to poke"
PERMIT = re.compile(
    r"(?<!nothing )(?<!no part )(?<!none of it )(?<!none of them )"
    r"\b(?:can|may|could|is allowed to|are allowed to|gets? to) "
    r"(?:\w+ )?" + STICK_OUT
)

CONTACT = re.compile(
    r"\b(?:touch\w*|in contact with) the (?:inside|floor|bottom|base) of the "
    r"(?:basket|box|container|bin)\b"
)

OBLIGE = re.compile(
    r"\b(must|has to|have to|had to|needs? to|need for|required?|requires?|insist\w*|"
    r"only counts?|want every(?:thing)?|whole object|completely|entirely|fully|wholly|perfectly|"
    r"all the way|deep (?:inside|in)|right inside)\b"
)

RELAX_STRICT = re.compile(
    r"\b(too strict|so strict|that strict|this strict|less strict|picky|"
    r"(?<!too )(?<!so )(?<!that )(?<!this )lenient|relax\w*|loosen\w*|"
    r"(?<!too )(?<!so )generous|(?:too|so|being) (?:harsh|severe|demanding|fussy|pedantic)|"
    r"less harsh|fussy)\b"
)

TIGHTEN_STRICT = re.compile(r"\b(stricter|more strict|tighten\w*|be strict|strictly in\w*)\b")

# a complaint that the check lets too much through: tighten, negated or not ("don't be so
# lenient", "you're not strict enough")
TOO_LAX = re.compile(
    TOO
    + r"(?:lenient|generous|loose|forgiving|easy|soft)\b|"
    + r"(?:\bnot|n't)\s+(?:\w+\s+)?strict enough\b"
)

CONTAINMENT_WORDS = re.compile(
    r"\b(inside|in the (?:basket|box|container)|into the (?:basket|box)|partly|partial\w*|"
    r"part of it|sticks? out|sticking out|pokes?|poking|hang\w* over|over the (?:rim|edge|side)|"
    r"overhang\w*|protrud\w*|"
    r"containment|fully in|completely in|entirely in|half in|mostly in|outside|strict|picky|"
    r"on the (?:rim|edge)|lenient|harsh|contained|dangl\w*|jut\w*|brim)\b"
)

# a state between in and out, and a sentence saying whether it is in
PARTIAL_STATE = re.compile(
    r"\b(on the (?:rim|edge)|over the (?:rim|edge|side)|half|partly|partially|part of it|"
    r"(?:one|a|some) part|"
    r"sticking out|sticks out|overhang\w*|hanging over|halfway|hang\w* out|mostly|most of it|"
    r"majority|basically|pretty much|practically|essentially|more or less|as good as)\b"
)

IS_IN = re.compile(
    r"(?:(?:\b(?:is|are)|'s|'re|\bcounts? as|\bstill counts? as|\bcall (?:it|that|them|this))"
    r"( not|n't|nt)?(?: still| basically| pretty much| practically| essentially| more or less|"
    r" as good as)?|="
    r"( not)?) "
    r"(?:in|inside)\b(?! (?:order|case)\b)"
)

# ... or that it is out: "mostly in is still out as far as I'm concerned"
IS_OUT = re.compile(
    r"\b(?:partly|partially|half|halfway|mostly|most of it|majority|almost|nearly) (?:in|inside) "
    r"(?:is|counts as|=) (?:still )?(?:out|outside|a fail\w*)\b"
)

# a concession: whatever sticks out, it is in ("even if the tip sticks out", "even with a bit
# hanging over the side")
EVEN_IF = re.compile(
    r"\beven (?:with|if|when|though)\b(?:\s+\S+){0,6}?\s+(?:sticks? out|sticking out|pok\w*|"
    r"hang\w*|over the (?:rim|edge|side)|outside|overhang\w*|protrud\w*)"
)


# ------------------------------------------------------------------ grip and depth polarity
GRIP_FIRM = re.compile(
    r"\b(firm\w*|tight(?:er|ly|en)?|hard(?:er)?|strong(?:er|ly)?|secure(?:ly)?|rough(?:ly)?|"
    r"solid(?:ly)?|hang on to|hold on to|hold onto|"
    r"(?:close|shut)\w*\s+(?:the\s+|your\s+)?(?:fingers|jaws|gripper)\s+"
    r"(?:all the way|fully|completely)|"
    # a grip of the kind the object asks for ("a proper grip", "like you mean it"); "it's
    # heavy" alone is a reason, for skipping it as well as for gripping it harder
    r"(?:proper|good|real|solid|decent) (?:grip|hold|grasp)|like you mean it)\b"
)

GRIP_SQUEEZE = re.compile(r"\b(squeez\w*|clamp\w*|pinch\w*)\b")  # weak: "squeeze gently"

# the grip's force turned up or down ("more force", "increase the clamping force", "lower the
# grip strength")
FORCE = r"(?:\s+(?:the|its|your))?(?:\s+\w+)?\s+(?:force|pressure|strength|power|grip)\b"

GRIP_MORE = re.compile(r"\b(?:increase|raise|crank up|turn up|boost|more)" + FORCE)

GRIP_LESS = re.compile(r"\b(?:reduce|lower|decrease|dial down|turn down|less)" + FORCE)

GRIP_GENTLE = re.compile(
    r"\b(gentl\w*|soft(?:ly|er|en)|light(?:ly|er|en)|careful(?:ly)?|delicate(?:ly)?|tender\w*|"
    r"weak(?:er|ly)?|take it easy|go easy|easy on|(?:go|take it) easier|easier on|"
    r"ease (?:up|off)|softer touch|with care|"
    r"less (?:tight\w*|hard\w*)|loose(?:n|r|ly)?|relax\w*|"
    # the object's nature or an analogy ("it's fragile", "like an egg", "as if made of glass")
    r"fragile|breakable|bruises easily|like an egg|(?:made )?of glass)\b"
)

GRIP_AMOUNT = re.compile(
    r"\b(?:squeez\w*|grip\w*|press\w*|clamp\w*|pinch\w*)(?:\s+(?!than\b)\w+){0,3}?\s+(less|more)\b"
    r"(?!\s+(?:gently|softly|lightly|firmly|tightly))"
)

GRIP_HARM_FIRM = re.compile(
    # "drop the avocado" opening a sentence lets it go (a skip), "don't drop it" is a harm
    r"\b(slip\w*|dropp\w*|(?<=\w )(?<!please )drops?|(?<=\w' )drops?|fall\w* out|falls?|"
    r"slid\w* out|lost (?:it|the)|loses? (?:it|the)|"
    r"barely (?:hold|grip|grab|touch)\w*|(?:too|so|way too) soft)\b"
)

GRIP_HARM_GENTLE = re.compile(
    r"\b(crush\w*|squash\w*|bruis\w*|damag\w*|dent\w*|deform\w*|break\w*|broke|squish\w*|"
    r"(?:too|so|that|way too) much (?:force|pressure|squeez\w*)|"
    r"hurt\w*|heavy[- ]handed|"
    r"(?:squeez|pinch|clamp|press|grip)\w*\s+(?:\w+\s+)?(?:too|so|way too) "
    r"(?:much|hard|tight\w*))\b"
)

# "get further under the avocado": the fingers go below it, deeper
UNDER = re.compile(r"\b(?:further|farther|more|well|get|go|reach|slide|come) under(?:neath)?\b")

# where on the object the fingers close: its bottom is deeper, its top higher
NEAR = r"(?:closer|nearer)(?: to)? (?:the|its)"

DEPTH_PLACE = re.compile(
    r"\b(?:" + NEAR + r" (?:table|bottom|top)|(?:bottom|underside|base) of|underside|"
    r"(?:further|farther) from the table|sink (?:in|down)|dig in)\b"
)

DEPTH_DEEPER = re.compile(
    r"\b(deeper|lower|further down|farther down|more down|down(?:wards?)?|below(?! where)|"
    r"more depth|" + NEAR + r" (?:table|bottom)|(?:bottom|underside|base) of|underside|"
    r"sink (?:in|down)|dig in)\b|" + UNDER.pattern
)

DEPTH_HIGHER = re.compile(
    r"\b(higher|shallower|less deep|less depth|further up|farther up|up(?:wards?)?|less low|"
    r"rais(?:e|ed|ing)|(?:further|farther) from the table|" + NEAR + r" top)\b"
)

DEPTH_TOO_DEEP = re.compile(
    TOO
    + r"(deep|low|far down|much down)\b|(?:\bnot|n'?t)\s+(?:\w+\s+)?high enough\b|\bbelow where\b|"
    r"\bless low\b|"
    # how much of the object the fingers take: "don't grab so much of them", "less of it"
    r"\b(?:so|too|way too) much of (?:it|them|the \w+)\b|\bless of (?:it|them|the \w+)\b|"
    r"\b(?:just|only) the (?:top|tip) (?:of (?:it|them|the \w+) )?is enough\b"
)

DEPTH_TOO_HIGH = re.compile(
    TOO + r"(shallow|high|far up|much up)\b|(?:\bnot|n'?t)\s+(?:\w+\s+)?(?:deep|low) enough\b|"
    # the fingers close on the air over it: too high
    r"\b(?:clos\w*|pinch\w*|grab\w*|grasp\w*|catch\w*|clip\w*)\s+(?:\w+\s+){0,2}?above\b|"
    r"\b(?:is|are|'re|stays?|ends? up)\s+(?:\w+\s+)?above\b|\babove where\b|\bless high\b|"
    # "keeps closing on the very top of the gourd": a habit of catching its top
    r"\b(?:keeps?|kept|always|only)\s+(?:\w+\s+){0,2}?(?:on |at )?the (?:very )?(?:top|tip)\b|"
    # too little of it between the fingers: "only catching the edge", "fingertips only", "take
    # more of the banana", "a fuller bite"
    r"\b(?:only|just|barely) (?:catch|grabb|gett|hold|touch|pinch)ing the "
    r"(?:edge|tip|top|end|rim)\b|"
    r"\bfingertips only\b|\b(?:take|get|grab|hold) more of (?:it|them|the \w+)\b|"
    r"\bfuller (?:bite|grip|grasp|hold)\b"
)

PHRASAL_UP = re.compile(r"\b(pick|lift|pull|hold|raise|eas)\w*\s+(?:it\s+|them\s+|\w+\s+)?up\b")

EASY_VERBS = ("take it", "go easy", "ease", "easy")  # phrases, not an adjective "too" can take

# the words of a grip's strength, and of what a grip gets wrong ("it slipped", "crushed")
GRIP_WORDS = re.compile(
    "|".join(p.pattern for p in (GRIP_FIRM, GRIP_GENTLE, GRIP_SQUEEZE, GRIP_MORE, GRIP_LESS))
)

# a complaint about a grasp's depth, either way ("so high", "too deep", "not low enough"); a
# bare "up" or "down" is not one ("upside down", "end up")
DEPTH_WORDS = re.compile("|".join(p.pattern for p in (DEPTH_TOO_DEEP, DEPTH_TOO_HIGH)))

GRIP_TROUBLE = re.compile("|".join(p.pattern for p in (GRIP_HARM_FIRM, GRIP_HARM_GENTLE)))


# ------------------------------------------------------------------ reset criterion
EXACT = re.compile(
    r"\b(exact\w*|precise\w*|"
    r"(?:original|initial|starting|start|first) (?:spot|place|position|location|layout|"
    r"arrangement|setup|configuration|scene)s?|recreat\w*|restor\w*|"
    r"same (?:spot|place|position|location)s?|where (?:it|they|each \w+|every\w*|\w+) "
    r"(?:was|were|started|began|came from|stood)|(?:on|to) (?:their|its|the) marks?|"
    r"(?:layout|arrangement|scene|setup) (?:matches|is the same as|looks like) the start\w*|"
    r"(?:first|original|initial|starting|start) (?:photo|picture|image|snapshot|frame)s?|"
    r"(?:how|as) (?:it|they) (?:was|were) (?:at the start|before|originally))\b"
)

LOOSE = re.compile(
    r"\b(anywhere|any ?where|any (?:spot|place|position)|roughly|approximately|as long as|"
    r"(?:does|do)(?:n't|nt| not) matter|no matter|(?:don't|dont|do not) care|whatever spot|"
    r"wherever|not (?:needed|necessary|required|important)|good enough|close enough|"
    r"(?:does|do)(?:n't|nt| not) (?:need|have) to|no need|needn't|need not)\b"
)

NEED_NOT = re.compile(
    r"\b(?:does|do)(?:n't|nt| not) (?:need|have to)|\bno need\b|\bneedn't|\bneed not\b|"
    r"\bnot necessary\b|\b(?:forget|ignore|disregard|never mind|don't worry about)\b"
)


# ------------------------------------------------------------------ speed near containers
SLOWER = re.compile(
    r"\b(slow\w*|careful\w*|crawl\w*|creep\w*|steady|gentler (?:pace|moves?|motions?|speed)|"
    r"gentle (?:pace|moves?|motions?)|calm (?:it|things|the \w+) down|tone it down|ease off the "
    r"(?:pace|speed)|take it easy|half speed|(?:reduce|lower|cut|drop)\w* (?:the |your )?"
    r"(?:speed|pace)|(?:speed|pace) (?:\w+ )?down|dial it down|less (?:hurry|speed|rush\w*)|"
    r"rush\w*|hurr\w*)\b"
)

FASTER = re.compile(
    r"\b(faster|quicker|speed (?:it |things |everything )?up|full speed|(?:normal|usual|regular|"
    r"full|old) (?:speed|pace)|(?:move|go|run)s? normally|back to (?:normal|full)|normal again|"
    r"hurry up)\b"
)

# a complaint of too much speed asks for less: "too fast", "too quickly", "jerky"
TOO_FAST = re.compile(
    r"\b(?:too|so|way too|a bit too) (?:fast|quick\w*|rough\w*|abrupt\w*|jerky|hasty)\b|"
    r"\bjerky\b|\brush\w*|\bhurr\w*(?! up)"
)

# the slow mode dismissed: "drop the slow mode", "the careful approach can go", "stop crawling"
DISMISSED_BEFORE = re.compile(
    r"\b(?:drop|lose|ditch|scrap|cancel|forget|no more|no longer|enough of|stop|quit|"
    r"(?:don'?t|do not|doesn'?t|no need to|needn'?t) (?:have to |need to )?(?:be |go |move )?)"
    r"(?:\s+(?:the|your|that|this|all the|with the|so))?\s*$"
)

DISMISSED_AFTER = re.compile(
    r"^\W*(?:\w+\s+){0,2}?(?:(?:is|are)(?:n't| not) (?:needed|necessary|required)|"
    r"(?:can|may) (?:go|stop|end)|is over|(?:is|are) no longer needed)\b"
)

SPEED_WORDS = re.compile(SLOWER.pattern + "|" + FASTER.pattern + "|" + TOO_FAST.pattern)


# ------------------------------------------------------------------ amounts, units, counts
WORD_NUMBERS = {
    "a": 1,
    "an": 1,
    "one": 1,
    "two": 2,
    "three": 3,
    "four": 4,
    "five": 5,
    "six": 6,
    "seven": 7,
    "eight": 8,
    "nine": 9,
    "ten": 10,
    "eleven": 11,
    "twelve": 12,
    "thirteen": 13,
    "fourteen": 14,
    "fifteen": 15,
    "sixteen": 16,
    "seventeen": 17,
    "eighteen": 18,
    "nineteen": 19,
    "twenty": 20,
    "thirty": 30,
    "forty": 40,
    "fifty": 50,
    "half a": 0.5,
    "half": 0.5,
}

UNITS = {
    "mm": 0.001,
    "millimeter": 0.001,
    "millimetre": 0.001,
    "cm": 0.01,
    "centimeter": 0.01,
    "centimetre": 0.01,
    "m": 1.0,
    "meter": 1.0,
    "metre": 1.0,
    "inch": 0.0254,
    "in": 0.0254,
}

# the number words of WORD_NUMBERS, longest first ("fifteen" before "five")
WORDS = "|".join(
    sorted((w for w in WORD_NUMBERS if w.isalpha() and w not in ("a", "an", "half")), key=len)[::-1]
)

NUM = (
    r"((?:\d+|an?|" + WORDS + r") and a half|\d+/\d+|"
    r"\d+(?:[.,]\d+)?|half an?|half|a couple of|a couple|couple of|a few|an?|(?:" + WORDS + "))"
)

# a unit of one letter only after a digit ("2 m", "3s"; "I am" is no metre, "was" no second)
LEN = re.compile(
    r"\b" + NUM + r"\s*-?\s*(mm|millimet(?:er|re)s?|cm|centimet(?:er|re)s?|inch(?:es)?|"
    r"(?<=\d)\s*m|(?<=\d)\s*-\s*m|met(?:er|re)s?)\b"
)

COUNT = re.compile(
    r"\b" + NUM + r"\s+(?:(?:single|failed|more|bad|unsuccessful|extra)\s+)?"
    r"(?:times|attempts?|tries|try|retries|retry|shots?|goes|failures?|fails)\b"
)

SECONDS = re.compile(r"\b" + NUM + r"(?:\s*(?:sec|secs|seconds?)\b|(?<=\d)\s*s\b)")

# a count said in one word, looked for in this order, and the ordinals of attempts and failures
TIMES = {"twice": 2, "thrice": 3, "once": 1}
ORDINALS = ["first", "second", "third", "fourth", "fifth", "sixth"]
ONE_SHOT = re.compile(
    r"\b(this time|just this once|this once|only now|for now|right now|just now|"
    r"this (?:attempt|try|round|pick|grasp) only|(?:on |for )?this (?:attempt|try|round)|"
    r"next (?:attempt|try) only|only (?:this|the next) (?:attempt|try|time))\b"
)


# ---------------------------------------------------------- intents, clauses, slots, cue words
# intents that set something of the whole cell, not of an object: a clause of a compound
# sentence may say one without naming an object ("go deeper on the gourd, and allow 3 tries")
CELL_WIDE = {
    "relax_collection",
    "tighten_collection",
    "relax_reset",
    "verification_note",
    "retry_limit",
    "settle_time",
    "speed",
}

GROUPS = {
    "relax_collection": "verification_prompts",
    "tighten_collection": "verification_prompts",
    "relax_reset": "verification_prompts",
    "sorting_rule": "verification_prompts",
    "segmentation_prompt": "segmentation_prompts",
    "depth_offset": "grasp_policies",
    "grip": "grasp_policies",
    "arm_selection": "arm_selection",
    "skip_object": "object_priorities",
    "priority": "object_priorities",
    "retry_limit": "retry_limits",
    "settle_time": "verification_timing",
    "speed": "motion",
}

# "the left arm", "the right one", "use the left" (at a clause's end)
ARM_NAMED = re.compile(
    r"\b(?:(?:arm|hand|gripper) on the (left|right)\b|(left|right)(?:-hand(?:ed)?)?"
    r"(?: (?:arm|hand|one|gripper|side arm|side)\b|(?=\s*(?:[,;.!?]|$))))"
)

# said right after the arm: it should not be used ("the right arm shouldn't pick the chili")
ARM_REFUSED = re.compile(
    r"\s+(?:should ?n'?t|should not|must ?n'?t|must not|can'?t|cannot|can not|may not|"
    r"is not|isn'?t|won'?t|never|keeps? (?:missing|failing|fumbling|dropping|botching))\b"
)

# a question about what happened, not an instruction ("why did it fail?"); "how about ..."
# and "can you ..." are requests
QUESTION = re.compile(
    # "why not ...", "why don't you ...": a suggestion, not a question
    r"^\s*(?:why(?! not\b| don'?t (?:you|we)\b)|"
    r"what(?! about| if| a | an | matters| counts| i (?:care about|want|need|mean))|how come|"
    r"who(?! cares))\b"
    r"(?!.*\b(?:should|must)\b)"
    # "when/where/which" open a question only with an auxiliary after them or a question mark:
    # "when resetting, just ..." and "where the basket is, go slower" are instructions
    # ... and not a condition before the main clause ("when something is out, it fails")
    r"|^\s*(?:when|where|which)\b(?:\s+\w+)?\s+(?:will|would|did|does|do|is|are|was|were|"
    r"can|could|has|have)\b(?!.*\b(?:should|must)\b)(?![^?]*,[^?]*$)"
    r"|^\s*(?:when|where|which)\b.*\?\s*$"
    r"|^\s*(?:did|does|do|is|was|were|are|has|have)\b.*\?\s*$"
)

SUGGESTION = re.compile(
    r"(?:^|(?<=[.!?;,]\s))\s*(?:why not|why don'?t (?:you|we)|how about you)\s+"
    r"(?=(?!(?:be|have|do|did|is|are)\b)[a-z])",
    re.IGNORECASE,
)

BY_HAND = re.compile(
    r"^(?:ok\w*,? |all good,? |done,? |right,? )?(?:i|i've|i have|i just|i've just)\b(?!.*\?)"
    r".*\b(?:myself|by hand|manually|with my hands?)\b"
)

UNDO = re.compile(r"\b(undo|like before|as before|revert (?:that|it|the last))\b")

# words the speller corrects towards besides the intents' example words
KEY_WORDS = [
    "firm",
    "firmer",
    "firmly",
    "gentle",
    "gently",
    "gentler",
    "softly",
    "tighter",
    "harder",
    "deeper",
    "higher",
    "shallower",
    "lower",
    "skip",
    "ignore",
    "retry",
    "retries",
    "attempts",
    "settle",
    "wait",
    "left",
    "right",
    "arm",
    "basket",
    "partly",
    "inside",
    "strict",
    "stick",
    "overhang",
    "segment",
    "prompt",
    "priority",
    "first",
    "last",
    "nudge",
    "slightly",
    "reset",
    "container",
    # verbs of a direction, so that none is "corrected" into its opposite (lighten -> tighter)
    "lighten",
    "loosen",
    "soften",
    "weaken",
    "tighten",
    "strengthen",
    "deepen",
    "heighten",
    "lessen",
    "rough",
    "roughly",
    "weak",
    "weaker",
]

REQUIREMENT = re.compile(
    r"\b(make sure|ensure|has to|have to|must|should|needs? to|end up|ends up|may not|"
    r"must not|never|always|(?:don'?t|do not) let|not rest\w*|on top of|check that|verify that|"
    r"stack\w*|upside down|"
    r"face (?:up|down)|lying on|resting on|standing up|upright)\b"
)

CLAUSE = re.compile(
    r",\s*(?:and\s+|but\s+)?(?:then\s+)?|;\s*|\s+but\s+|\s+while\s+|,?\s+plus\s+|"
    r"\s+and\s+(?=(?:the|for|use|grasp|grab|grip|hold|squeeze|go|pick|also|be|skip|leave|"
    r"do|start|allow|give|wait|let|don'?t|never|always|retry|move|slow|put|make|try)\b)"
)

PERCENT = re.compile(r"\b(\d{1,3})\s*(?:%|percent)")

# every object, said outright ("grip everything harder"), and objects of a kind ("long ones")
EVERYTHING = re.compile(
    r"\b(?:everything|all (?:the )?(?:objects|things|items|of them)|every (?:object|thing|item)|"
    r"any object|in general|across the board|for all)\b"
)

OF_A_KIND = re.compile(r"\b([a-z]+) (?:ones|objects?|things|items|stuff)\b")

# the other objects, as a whole ("everything else before the plate")
THE_REST = r"\b(?:everything else|all the others|all the other \w+|the rest|anything else)"

EXACT_WORDS = re.compile(
    r"\b(exact\w*|precise\w*|original|initial|same (?:spot|place|position)|recreat\w*|restor\w*)"
)

# a reset said as the container emptied: "just get everything out of the basket"
EMPTIED = re.compile(
    r"\b(out(?:side)?|empt\w*|clear\w*|anywhere|away from|off the|on the table|back on|"
    r"left in|fail\w*)\b"  # ... or a complaint: "the reset keeps failing because ..."
)

CONTAINER_WORDS = {"vegetable": r"veg\w*", "fruit": r"fruits?"}

CONTAINER_NAMES = re.compile(
    r"\b(?:veg\w*|fruits?) (?:basket|box|bin|container|one|side)s?\b|\bthe other (?:basket|one)\b"
)

KIND_WORDS = re.compile(r"\b(veg\w*|fruits?)\b")

# a sorting rule's words, for a runner-up only: a kind or a container ("wrong basket for the
# chili, it's a veg"); as a cue of the classifier they would pull every basket sentence
SORTING_CUE = re.compile(KIND_WORDS.pattern + r"|\b(?:basket|bin|box|belongs?)\b")

# an operator taking back what they just typed: "2 cm deeper, no wait, higher"
DEFINES = re.compile(
    r"^\s*(?:and\s+)?(?:by|when i say|if i say|whenever i say) (?:the |a |an )?[\w-]+,? i mean",
    re.IGNORECASE,
)

TAKE_BACK = re.compile(
    r"(?:^|[\s,;.!-])(?:no+,?\s*wait|wait,?\s*no|no,?\s*sorry|sorry,?\s*no|i mean|i meant|"
    r"scratch that|make that|or rather|no,?\s*actually|actually,?\s*no|correction:|"
    r"no\s*(?=,))[\s,:;.!-]*",
    re.IGNORECASE,
)

COMPARED = re.compile(
    r"\b(?:than|the way you \w+|like you (?:do|did) (?:with )?|as you (?:do|did) (?:with )?)\s+"
    r"((?:(?:on|for|with) )?(?:the |your )?[\w-]+)"
)

# a clause whose subject is the object an earlier one named
SUBJECT = re.compile(
    r"^(?:it|they|which|that|this)(?:'s|'re| is| are)\s+(?=(?:the|a|an)\b)", re.IGNORECASE
)

# the end of a sentence ("1.5 cm" is none)
SENTENCE = re.compile(r"(?<=[.!?])\s+(?=[A-Za-z\"'])")

BARE_AMOUNT = re.compile(r"\b(\d+(?:[.,]\d+)?|half|" + WORDS + r")\b")

OPPOSITE = re.compile(r"\b(?:the )?(?:opposite|other way(?: round)?|reverse)\b")

FLIP = {
    "deeper": "higher",
    "lower": "higher",
    "higher": "deeper",
    "firmer": "gentler",
    "harder": "softer",
    "tighter": "looser",
    "gentler": "firmer",
    "softer": "harder",
    "looser": "tighter",
}

OF_OBJECT = re.compile(r"\b(?:for|on|of|with)?\s*(?:the\s+)?[a-z]+$")

AND = re.compile(r"\s+and\s+(?!a half\b)")

# approval of what was done: "the plate was perfect", "good on the plate", "nice work overall",
# "the banana height is great"; said of a setting ("anywhere on the table is good", "a lighter
# grip is good") it is a rule, not approval
GOOD = r"(?:great|good|nice|excellent|fine|perfect(?:ly)?|well|right|nicely|spot on|fantastic)"

PRAISE = re.compile(
    r"\b(?:(?:was|were|looked|seemed|went|worked|did)\b(?:\s+\w+){0,3}?\s+" + GOOD + r"|"
    r"(?:looks?|looking|is|are|'s)\s+(?:\w+\s+)?" + GOOD + r"\s+now|looks? " + GOOD + r"$|"
    r"(?:height|depth|grip|grasp|hold|placement|pick|approach|job)\s+(?:\w+\s+){0,3}?"
    r"(?:is|are|'s)\s+(?:\w+\s+)?" + GOOD + r"$|"
    r"(?:good|great|nice|excellent) (?:job|work)|well done|nailed it|bravo|good on the \w+|"
    r"just right|(?:that|this|it) worked|worked (?:for|on))\b"
    r"|^(?:nice|great|perfect|good|cool|awesome|lovely|excellent|yay)[\s!.]*$"
)

# thinking aloud, not asking: "I wonder if ...", "we might have to ..., let's see"
MUSING = re.compile(
    r"\bi wonder (?:if|whether)\b|\b(?:might|may) (?:have|need) to\b|\blet'?s see\b|"
    r"\bwe'?ll see\b|\bi'?ll (?:let you know|tell you)\b|\bnot sure (?:if|whether)\b|"
    r"\bmaybe later\b"
)

# "it's fine as it is, don't change it": nothing to change
AS_IT_IS = re.compile(
    r"\b(?:fine|good|ok|okay|right) (?:as it is|the way it is)\b|"
    r"\b(?:don'?t|do not) change (?:it|that|this|anything|a thing|the \w+)\b|"
    r"\b(?:keep|leave) (?:it|that|this|the \w+(?: \w+)?) (?:as it is|the way it is|unchanged)\b|"
    r"\bno changes? (?:needed|necessary)\b"
)

# "that's exactly how hard it should be": approval, whatever words of a setting it has
JUST_SO = re.compile(
    r"\b(?:that|this|it)(?:'s| is| was) (?:exactly|just|precisely) (?:how|right)\b"
)

# words that ask for a change or say a setting, which approval in the same clause does not
# cancel
DIRECTIVE = re.compile(
    r"\b(?:should|need\w*|must|has to|have to|please|try|make sure|but|though|more|less|"
    r"(?:deep|high|low|soft|firm|tight|loose|light|gentl|hard|strong|slow|fast|quick|clos|far|"
    r"short|long)er|further|farther|instead|next time|from now on|again|keep|stop|if|"
    r"anywhere|tries|attempts|seconds?|times)\b|n't\b|\bnot\b|\d"
)

# a clause pointing back at another ("do the same for the gourd"): the other is no approval
BACK = re.compile(r"\b(?:the same|likewise|similarly|like that|as before|what worked|go back)\b")

FILLER = re.compile(
    r"^(?:also|and|plus|oh|ok|okay|so|then|too|as well|btw|by the way|anyway|oh and|and also)"
    r"[\s,.!]*$",
    re.IGNORECASE,
)

CONTRAST = re.compile(r"(?:not|no|never|rather than|instead of|or)\b(?!\s*,)", re.IGNORECASE)

# words that point at what the ALERT was about instead of naming it
PRONOUN = re.compile(r"\b(it|its|that one|this one|that object|this object|the object|them)\b")

# "on it", "grab that one": a pronoun standing for an object (not "make it 2 cm deeper")
OF_AN_OBJECT = re.compile(
    r"\b(?:on|of|for|into|under|around|grab|grasp|grip|pick|hold|take) (?:it|that one|this one|"
    r"them)\b"
)

OTHER_ARM = re.compile(
    r"\b(other|opposite|another|second) (arm|hand|one|side)\b|\b(?:switch|swap|change) arms\b|"
    r"\bthe other\b\s*[.!]*$"
)

# a look admired ("a lovely yellow") is a remark, unless the ALERT says the object was not found
ADMIRED = re.compile(r"\b(?:nice|lovely|pretty|beautiful|gorgeous|cute|ugly|fun|cool)\b")

# a segmentation prompt describes how the object looks: a colour, shape, size or likeness
COLOUR = r"red|green|yellow|purple|violet|white|orange|brown|black|dark|light|pale|bright|pink"

LOOK_ADJ = (  # how it looks, said of a thing: "green and bumpy"
    COLOUR + r"|round\w*|long|thin|skinny|slim|flat|curv\w*|bent|oval|small|big|large|little|"
    r"tiny|tall|short|shiny|ribbed|ridged|bumpy|knobbly|smooth|wrinkl\w*|cylind\w*|spher\w*|"
    r"glossy|matte"
)

LOOK_WORDS = (  # ... and the things it looks like: "a yellow star", "a green bottle"
    LOOK_ADJ + r"|star|ball|balls|disc|disk|dish|bunch|cluster|pod|bottle|shaped?|like|"
    r"crescent|egg|berr\w*|sphere|pear|cucumber|fruit|vegetable|plate|bowl|saucer|bell|stem|"
    r"skin|ceramic|plastic"
)

VISUAL = re.compile(r"\b(" + LOOK_WORDS + r")\b")

# "small, thin and red": a comma inside a list of looks does not end the description
DESC_END = (
    r"(?:,(?!\s*(?:" + LOOK_WORDS + r")(?:\s+and\b|\s+or\b|,|$))"
    r"| when | while | if | so | because |$)"
)

# "the gourd is green and bumpy", "it's red and thin": a colour, and looks after it
LOOKS_ONLY = re.compile(r"^(?:(?:" + LOOK_ADJ + r")(?:,\s*|\s+and\s+|\s+or\s+|\s+|$))+$")

# an ALERT whose object the camera did not find: a description answering it is a look
UNSEEN = re.compile(
    r"\b(?:not (?:found|detected|seen|visible|segmented)|found nothing|no mask|"
    r"could(?:n't| not) (?:find|see|detect|segment)|missing from the (?:image|view|picture))\b"
)

# where a segmentation prompt's description starts: "the gourd means the green bottle ...",
# "call the gourd a green bottle gourd when you search for it", "the carambola is the ..."
SEGMENT_PHRASE = (
    r"\bi mean (?:the |a |an |that )?(.+?)" + DESC_END,
    r"\bmeans? (?:the |a |an )?(.+?)" + DESC_END,
    r"^(?:the |a |an )?[\w-]+\s*(?:=|:)\s*(?:the |a |an |that )?(.+?)" + DESC_END,
    r"\b(?:look|search|check)(?:ing)? for (?:the |a |an )?(.+?) when(?:ever)? i say\b",
    r"\b(?:prompt|describ)\w* (?:the \w+ )?(?:to the \w+ )?(?:with |as )(?:the |a |an )?(.+?)"
    + DESC_END,
    r"\buse ['\"]?(.+?)['\"]? as the (?:prompt|description)\b",
    r"\b(?:look|search|check)(?:ing)? (?:for )?(?:the |a |an )?\w+ (?:as|like) "
    r"(?:the |a |an )?(.+?)" + DESC_END,
    r"\bsegment(?:ing)? (?:the |a |an )?\w+ as (?:the |a |an )?(.+?)" + DESC_END,
    r"\b(?:look|search)(?:ing)? for (?:the |a |an )?(.+?)" + DESC_END,
    r"\bcall(?:ed)? (?:the |a |an )?\w+ (?:as )?(?:the |a |an )?(.+?)" + DESC_END,
    r"\b(?:refers? to|is called) (?:the |a |an )?(.+?)" + DESC_END,
    r"\blooks? (?:a lot |a bit |quite |kind of |sort of |just |very much |more )?like "
    r"(?:the |a |an )?(.+?)" + DESC_END,
    r"\bthink of (?:the |a |an )?[\w-]+ as (?:the |a |an )?(.+?)" + DESC_END,
    # "the gourd is the long green one", not "the banana is long" (a property, not a look)
    r"(?:\b(?:is|are)|(?<=\bit)'s|(?<=\bthat)'s) (?:the|a|an|that|this|those|these) (.+?)"
    + DESC_END,
    r"(?:\b(?:is|are)|(?<=\bit)'s|(?<=\bthey)'re) ((?:" + COLOUR + r")\b.*?)" + DESC_END,
    # "it has dark bumpy skin": what it has, when that begins with a look
    r"\b(?:has|have|'s got|got) (?:a |an )?((?:" + LOOK_ADJ + r")\b.*?)" + DESC_END,
)

CONTAINMENT_INTENTS = {"relax_collection": "relax", "tighten_collection": "tighten"}

# how an object lies, which the structured criterion cannot say (a note for the verifier) ...
NOTE_STATE = re.compile(
    r"\b(upright|stand\w*|lie flat|lies flat|lying flat|flat on|face (?:up|down)|upside down|"
    r"right side up|stack\w*|piled?|on top of|touch\w*|lean\w*|tilt\w*|f[ae]ll over|tipped|"
    r"squash\w* (?:under|beneath|below|by|between)|spread out|in one bunch|scatter\w*|"
    r"in one piece|together|apart|separated?|"
    r"hidden|underneath|propped|away from|(?:lay|lays|laying|lie|lies|lying) (?:over|across)|"
    r"point\w* (?:up|down|upwards|downwards)|in the (?:middle|centre|center)|cent(?:er|re)d|"
    r"against the (?:wall|side|rim|edge))\b"
)

# ... and the words that make a sentence about how far inside it is after all
PARTLY_IN = re.compile(
    r"\b(sticks? out|sticking out|poke\w*|partly|partial\w*|overhang\w*|hang\w* over|"
    r"all the way in\w*|(?:fully|completely|entirely|half|mostly) in\w*|outside|"
    # contact with the inside is enough: "as long as it's touching the floor of the basket"
    r"(?:touch\w*|in contact with) the (?:inside|floor|bottom|base) of|"
    # touching the rim is how it lies, not how far in it is
    r"(?<!touching the )(?<!touches the )(?<!touch the )(?<!against the )(?:rim|edge))\b"
)

MUST = re.compile(r"\b(?:must|has to|have to|had to|needs? to)\b")

# intents a containment sentence is often mistaken for: "... still counts as in the basket"
# (sorting), "don't be so strict about the banana" (skip), "make sure it is not ..." (grip)
MISTAKEN_FOR_CONTAINMENT = {"sorting_rule", "skip_object", "grip", "verification_note"}

# "hold off on the pepper" waits, "hold on" is no grip unless it holds on to something
# ("the gripper" is the hand, not how hard it holds)
GRIP_SAID = re.compile(
    r"\b(?:hold(?! off\b| on\b(?! to\b))|grip(?!pers?\b)\w*|"
    r"clos\w* (?:more|less|tighter|harder|softer|gentler|firmer))\b|" + GRIP_WORDS.pattern
)

# the verifier's reason: an object partly in, failed for it
PARTLY_OUT = re.compile(
    r"\b(partly|partially|half|not (?:entirely|fully|completely|all the way)|sticks? out|"
    r"sticking out|hang\w* over|over the (?:rim|edge))\b"
)

# the operator's verdict on it, against the verifier's: "that's fine, it's in", "come on, that
# counts", "accept it" (not "count it as a fail", not "it's in the wrong basket")
OVERRULED = re.compile(
    r"^(?:(?:come on|oh|no|nah|look|honestly|but|well|hey|dude)\W+)*(?:that|it|this)"
    r"(?:'s| is| was) (?:fine|ok|okay|in|inside|good|good enough|a pass|a success|in enough|"
    r"close enough|enough)\b(?!\s+(?:the|a|an|of)\b)|"
    r"\b(?:that|it|this) (?:counts|passes|should (?:count|pass))\b|"
    r"\b(?:accept|pass|count) (?:it|that|this)\b(?! as)"
)

# an object put off until the others are done: "can wait", "don't pick it until ..."
LATER = (
    r"can wait|hold off|for later|until (?:the others|everything else|the rest|all the others)|"
    r"once (?:everything|the rest|the others|all)|back of the (?:queue|line|order|list)|"
    r"(?:don't|dont|do not|never) \w+ (?:the \w+|it|them) (?:until|till)|"
    # ... or as the order's close: "wrap up with the avocado", "the avocado is the closer"
    r"wrap\w* up with|finish\w* (?:\w+ ){0,2}?(?:with|on)|(?:the|as the) closer|"
    r"close (?:out )?(?:with|on)"
)

# words that put an object at the order's start: "lead with the gourd", "the opener"
SOONER = (
    r"lead\w* (?:off )?with|kick\w* off (?:\w+ ){0,2}?with|(?:the|as the) opener|"
    r"open (?:\w+ ){0,2}?with"
)

# "last" of the order, not of time ("the last few rounds", "last time")
LAST = (
    r"(?<!\bat )last(?! (?:few|couple|several|\d+|two|three|four|five)\b)"
    r"(?! (?:time|times|round|rounds|episode|episodes|run|runs|attempt|attempts|try|tries|night|"
    r"week|hour|one (?:was|were|went)|go)\b)"
)

CUES = {
    "relax_collection": re.compile(
        # "half", not of an amount ("one and a half seconds", "half a centimetre")
        r"\b(part|partly|partial\w*|piece|sticks? out|all the way|poke\w*|pokes out|"
        r"(?<!and a )half(?! an? (?:s|sec\w*|minute|cm|mm|centimet\w*|millimet\w*|inch)\b)|"
        r"hang\w* over|mostly)\b"
    ),
    "tighten_collection": re.compile(r"\b(completely|entirely|fully|not good enough)\b"),
    "relax_reset": re.compile(r"\breset\w*\b|original (spot|position)|same (spot|place)"),
    "segmentation_prompt": re.compile(
        r"\b(is|are) the \w+|looks? like|\bcall(ed)? the\b|\bmeans\b|\brefers? to\b|"
        r"\bwhen you (search|look)|\b(?:look|search) for an? \w+|\bwhen i say\b|"
        r"\b(?:look|search)(?:ing)? for (?:the |an? )?\w+ (?:as|like)\b|"
        r"^(?:the )?\w+\s*=|\bprompt\b|\bsegment\w*\b|\bdescribe\b"
    ),
    "depth_offset": re.compile(
        r"\b(deeper|lower(?!" + FORCE + r")|further down|shallow\w*|below|higher|"
        r"raise(?!" + FORCE + r")|go(?:es)? down|"
        r"(?:right|all the way) down|down to the table|"
        r"(?:come|go|move|aim)\w* (?:a (?:little|bit|touch) )?up)\b|"
        + DEPTH_WORDS.pattern
        + "|"
        + UNDER.pattern
        + "|"
        + DEPTH_PLACE.pattern
    ),
    "grip": re.compile(GRIP_SAID.pattern + "|" + GRIP_TROUBLE.pattern),
    "arm_selection": re.compile(
        r"\b(left|right) (?:arm|hand|gripper)\b|\barm (for|to|should)\b|"
        r"\b(?:with|by|for) the (?:left|right) one\b|" + OTHER_ARM.pattern
    ),
    "skip_object": re.compile(
        r"\b(skip\w*|ignore|forget|don.t bother|leave the \w+ on|no more|off the list|"
        r"drop the \w+ from|leave out|leave (?:the )?(?!(?:basket|box|bin|container)s?\b)\w+ "
        r"(?:alone|out|be|where)|"
        r"stays? where (?:it|they) (?:is|are)|stays? put|give up on|"
        r"(?:carry|go|move|keep) (?:on|going) without|(?:have|got) enough of|"
        r"out of the (?:rotation|mix|list|line-?up|running|task)|"
        r"(?:stop|quit) (?:wasting time|bothering) (?:on|with)|(?:stop|quit) (?:picking|trying)|"
        r"not (?:do|pick|try) (?:it|them|that|this|the \w+) at all|hopeless)\b"
    ),
    "priority": re.compile(
        r"\b(first|"
        + LAST
        + r"|before anything|for the end|goes last|begin with|start with|very end|"
        r"until the end|till the end|final (?:one|pick|object)|priorit\w*|"
        r"early|earlier|"
        + LATER
        + "|"
        + SOONER
        + r"|(?:front|head|end) of the (?:queue|line|order|list)|jumps? the queue)\b"
    ),
    "retry_limit": re.compile(r"\b(times|attempts?|tries|retr\w+|goes|failures)\b"),
    "nudge": re.compile(
        r"\b(nudge|shift|move|closer|nearer|(?:farther|further)(?! (?:down|up|in))|forwards?|"
        r"to the (?:left|right))\b"
    ),
    "physical_reset": re.compile(
        r"\b(by hand|manually|myself|by me|off the floor|"
        r"(?:i|i've|i have) (?:put|picked|moved|placed|reset|fixed)\b|back in place|i did it)"
    ),
    "undo": re.compile(
        r"\b(undo|take (?:that |it )?back|like before|as before|revert\w*|cancel\w*|go back to)\b"
    ),
    # the speed's own words (SPEED_WORDS: slower, faster, rushing ...) and its troubles
    "speed": re.compile(r"\b(speed\w*|bump\w*|knock\w*|pace)\b|" + SPEED_WORDS.pattern),
    "settle_time": re.compile(
        r"\b(wait|settle\w*|pause|delay\w*|hold off)\b.*\b(s|sec\w*|seconds?)\b|"
        r"\b(s|sec\w*|seconds?) (?:after|before)\b|"
        r"\b(s|sec\w*|seconds?)\b.*\b(settle\w*|wait\w*|pause|rest|still)\b|"
        # "the fruit is still moving when you check", "count to two before you look"
        r"\bstill (?:moving|rolling|settling|wobbling|rocking)\b|\bcount to \w+ before\b"
    ),
}

# ------------------------------------------------------------------ the intents' own slots
# a reset that one object out of the container passes
ONE_OUT = re.compile(
    r"\b(at least one|any one|one of them|a single|just one|only one|"
    r"one (?:thing|object|item))\b"
)
# an object skipped only for now: later, or not at all? (asked)
NOT_YET = re.compile(
    r"\b(?:for|until|till) (?:later|the end|last)\b|\byet\b|"
    r"\b(?:once|until|till|after) (?:everything|the rest|the others|all)\b"
)
# where a priority puts its object, looked for in this order: last (rank 99), first (rank 0)
RANKS = (
    (re.compile(r"\b(" + LAST + r"|end|after|final\w*|later|yet|" + LATER + r")\b"), 99),
    (
        re.compile(
            r"\b(first|before|begin\w*|start\w*|earl\w*|ahead|opens?|priorit\w*|"
            r"front of the \w+|head of the \w+|jumps? the queue|" + SOONER + r")\b"
        ),
        0,
    ),
)
# which way a one-shot nudge goes, looked for in this order: away from the arms (+x) or toward
# them (-x), to the left (+y) or the right (-y)
NUDGE_X = (
    (re.compile(r"\b(forward|further|farther|away)\b"), 1.0),
    (re.compile(r"\b(back|closer|nearer|toward\w*)\b"), -1.0),
)
NUDGE_Y = ((re.compile(r"\bleft\b"), 1.0), (re.compile(r"\bright\b"), -1.0))
