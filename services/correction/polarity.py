"""Which way a containment sentence points: relax (partly inside counts) or tighten (only
fully inside counts), decided from the words that carry the meaning, not from which example
phrasing the sentence happens to resemble.

The nearest-neighbour intent of a sentence like "it's NOT ok if the banana sticks out" is the
relax example it shares most words with; its polarity is the opposite. So the parser reads the
polarity here and the sentence is stored the way it was meant, or, when the words pull both
ways or neither, not stored at all (the operator is asked to say it again).

Signals, each flipped by a negation just before it ("not", "n't", "never", "no"):
- acceptance ("fine", "ok", "counts", "acceptable", "good enough", "alright", "don't mind"):
  relax; negated ("not ok", "doesn't count", "not good enough"): tighten;
- obligation of full containment ("must", "has to", "needs to", "only count", "want every",
  "whole", "completely"/"entirely"/"fully"): tighten; negated ("doesn't have to", "no need",
  "needn't", "don't require"): relax;
- strictness ("too strict", "so strict", "picky", "relax", "lenient"): relax; "stricter": tighten;
- verdict words: "pass", "success" count as acceptance; "fail", "reject", "wrong": tighten,
  negated ("don't reject it", "shouldn't make it fail"): relax; "no big deal", "who cares":
  relax; a prohibition ("may not stick out"): tighten; "only accept ... if": tighten.
"""

from __future__ import annotations

import re
from typing import Literal

__all__ = [
    "CONTAINMENT_WORDS",
    "DEPTH_WORDS",
    "GRIP_TROUBLE",
    "GRIP_WORDS",
    "SPEED_WORDS",
    "Polarity",
    "containment_polarity",
    "depth_polarity",
    "grip_polarity",
    "mentions_containment",
    "reset_polarity",
    "speed_polarity",
]

Polarity = Literal["relax", "tighten"]

# negations, fused ones typed without the apostrophe, and "stop/quit doing" (stop accepting)
_NEG = (
    r"(?:\bnot\b|n't\b|\bnever\b|\bno\b|\bnothing\b|\bnor\b|\bstop\b|\bquit\b|"
    r"\b(?:dont|doesnt|isnt|arent|cant|shouldnt|wont|didnt|neednt|mustnt)\b)"
)
_WINDOW = 4  # words before a signal in which a negation flips it
_TOO = r"\b(?:too|so|that|very|way too|a bit too|overly)\s+"

_ACCEPT = re.compile(
    r"\b(fine|ok|okay|alright|all right|acceptable|accept(?:ed|s|ing)?|good enough|plenty|"
    r"(?<=is )enough|(?<='s )enough|will do|suffices|"
    r"counts?(?! to (?:\d|one|two|three|four|five|six|seven|eight|nine|ten)\b)|"
    r"allowed|tolerable|mind|pass(?:es|ed|ing)?|success(?:ful)?|succeeds?|credit)\b"
)
_REJECT = re.compile(r"\b(fail(?:s|ed|ing|ure)?|reject(?:s|ed|ing)?|wrong)\b")
# the robot's verdict, disputed by what follows ("you passed that but half of it hung out")
_DISPUTED = re.compile(
    r"\b(?:you|u|it|the (?:robot|check|verifier|system))\s+(?:just\s+)?"
    r"(passed|accepted|counted|approved|failed|rejected)\s+(?:it|that|this|them|the \w+)\b"
    r"[^.!?]*?\b(?:but|though|although|even though|even if|while)\b"
    # ... or complained of as a habit: "you keep failing the banana", "it keeps passing ..."
    r"|\b(?:you|u|it|the (?:robot|check|verifier|system))\s+(?:keeps?|kept)\s+"
    r"(passing|accepting|counting|approving|failing|rejecting)\b"
)
# failing an object, itself called a mistake
_WRONG_TO_FAIL = re.compile(
    r"\b(?:fail\w*|reject\w*|marking (?:it|them) (?:as )?(?:failed|a fail\w*))\b.*\b(?:is|was|are)"
    r" (?:wrong|a mistake|silly|unfair|not right|too harsh|overkill)\b|"
    # "you failed that for nothing"
    r"\b(?:fail|reject)\w* (?:that|this|it|them|the \w+) (?:for nothing|for no reason|unfairly|"
    r"wrongly|by mistake)\b"
)
_NO_MATTER = re.compile(
    r"\b(no|not a) (?:big )?(?:problem|deal|issue)\b|\bwho cares\b|"
    r"\b(?:does|do)(?:n't|nt| not) matter\b|\bdon'?t care\b"
)
_STICK_OUT = (
    r"(?:stick|poke|hang|be outside|overhang|dangl\w*|jut|protrude|spill|"
    r"be (?:past|over|beyond) the (?:rim|edge|side))"
)
_PROHIBIT = re.compile(
    r"\b(?:(?:may|must|should|can)(?:n't| not|nt)|can't|cannot|won't|mustn't) (?:\w+ )?"
    + _STICK_OUT
    + "|"
    r"\b(?:nothing|no part|no object|none of (?:it|them)) (?:may|must|should|can|is allowed to) "
    r"(?:\w+ )?" + _STICK_OUT + "|"
    # "nothing perched on the edge": no object left partly in
    r"\bnothing (?:\w+ )?(?:perched|balanced|resting|sitting|lying|left) (?:on|over|across) "
    r"the (?:rim|edge|side)"
)
# a permission to stick out: "it can stick out", "may hang over the rim", "is allowed to poke"
_PERMIT = re.compile(
    r"(?<!nothing )(?<!no part )(?<!none of it )(?<!none of them )"
    r"\b(?:can|may|could|is allowed to|are allowed to|gets? to) "
    r"(?:\w+ )?" + _STICK_OUT
)
_CONTACT = re.compile(
    r"\b(?:touch\w*|in contact with) the (?:inside|floor|bottom|base) of the "
    r"(?:basket|box|container|bin)\b"
)
_OBLIGE = re.compile(
    r"\b(must|has to|have to|had to|needs? to|need for|required?|requires?|insist\w*|"
    r"only counts?|want every(?:thing)?|whole object|completely|entirely|fully|wholly|perfectly|"
    r"all the way|deep (?:inside|in)|right inside)\b"
)
_RELAX_STRICT = re.compile(
    r"\b(too strict|so strict|that strict|this strict|less strict|picky|"
    r"(?<!too )(?<!so )(?<!that )(?<!this )lenient|relax\w*|loosen\w*|"
    r"(?<!too )(?<!so )generous|(?:too|so|being) (?:harsh|severe|demanding|fussy|pedantic)|"
    r"less harsh|fussy)\b"
)
_TIGHTEN_STRICT = re.compile(r"\b(stricter|more strict|tighten\w*|be strict|strictly in\w*)\b")
# a complaint that the check lets too much through: tighten, negated or not ("don't be so
# lenient", "you're not strict enough")
_TOO_LAX = re.compile(
    _TOO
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


def mentions_containment(text: str) -> bool:
    return bool(CONTAINMENT_WORDS.search(text.lower()))


def _clause_before(low: str, start: int) -> str:
    return re.split(r"[,;.!?]|\bbut\b", low[:start])[-1]


def _negated(low: str, start: int) -> bool:
    """A negation among the few words before position ``start`` (or fused: "isn't", "don't"),
    within its clause: "no partial credit, fully in or fail" does not negate "fully"."""
    before = " ".join(_clause_before(low, start).split()[-_WINDOW:])
    for m in re.finditer(_NEG, before):
        if m.group(0) in ("stop", "quit"):  # "stop going deeper", not "stop a bit higher"
            after = (before[m.end() :] + " " + low[start:]).split()[:2]
            if not any(w.endswith("ing") for w in after):
                continue
        return True
    return False


def containment_polarity(text: str) -> Polarity | None:
    """``relax``, ``tighten``, or None when the words point both ways or nowhere."""
    low = " ".join(text.lower().replace("\u2019", "'").split())  # a typographic apostrophe
    votes: list[Polarity] = []
    disputed = [m.span(m.lastindex or 1) for m in _DISPUTED.finditer(low)]
    for m in _DISPUTED.finditer(low):  # "you passed it, but it was hanging out": the verdict
        verdict = m.group(m.lastindex or 1)
        votes.append("relax" if verdict.startswith(("fail", "reject")) else "tighten")

    def said(m: re.Match[str]) -> bool:  # a verdict word not disputed in the same sentence
        return m.span() not in disputed

    for m in _RELAX_STRICT.finditer(low):
        votes.append("tighten" if _negated(low, m.start()) and "relax" in m.group(0) else "relax")
    for m in _TIGHTEN_STRICT.finditer(low):
        votes.append("relax" if _negated(low, m.start()) else "tighten")
    votes += ["tighten" for _ in _TOO_LAX.finditer(low)]
    if _WRONG_TO_FAIL.search(low):  # "failing it for sticking out is wrong"
        return "relax"
    for _ in _NO_MATTER.finditer(low):
        votes.append("relax")
    for m in _EVEN_IF.finditer(low):  # "call it inside even with the end poking out"
        votes.append("tighten" if _negated(low, m.start()) else "relax")
    for _ in _PROHIBIT.finditer(low):
        votes.append("tighten")
    for m in _CONTACT.finditer(low):  # touching the inside of it is enough: partly in counts
        votes.append("tighten" if _negated(low, m.start()) else "relax")
    for m in _PERMIT.finditer(low):
        if not _negated(low, m.start()):
            votes.append("relax")
    for m in filter(said, _REJECT.finditer(low)):
        votes.append("relax" if _negated(low, m.start()) else "tighten")
    for m in filter(said, _ACCEPT.finditer(low)):
        neg = _negated(low, m.start())
        if re.match(r" as (?:a )?(?:fail|failure|reject)", low[m.end() :]):
            continue  # "count it as a failure": the verdict word decides, voted above
        if re.search(r"\bwhat\s+$", low[: m.start()]):
            continue  # "be stricter about what counts as in": the rule's subject, no permission
        if m.group(0) == "mind":  # "I don't mind": acceptance; "mind the rim": nothing
            if neg:
                votes.append("relax")
            continue
        if low[: m.start()].endswith("to ") and _OBLIGE.search(low[: m.start()]):
            continue  # "it has to be all the way in to pass": the purpose, not a permission
        if re.search(
            r"\bonly\b(?! (?:a|the|one|its?|some|slightly|partly|partially|half\w*|mostly|just|"
            r"barely|somewhat)\b)(?:\s+\S+){0,8}\s*$",
            _clause_before(low, m.start()),
        ):
            # "only count it when ...", "only accept ... if", "only objects entirely within
            # the basket are a success": a condition, i.e. an obligation ("only a bit is out,
            # that's fine" is a small amount)
            if not m.group(0).startswith("count"):  # "only count" is voted as one below
                votes.append("tighten")
            continue
        votes.append("tighten" if neg else "relax")
    for m in _OBLIGE.finditer(low):
        if m.group(0) in ("completely", "entirely", "fully", "wholly", "perfectly", "all the way"):
            # "no need for it to be completely inside": the obligation word decides, not these
            if _OBLIGE.search(low[: m.start()]) or _ACCEPT.search(low):
                continue
            if _negated(low, m.start()) and _REJECT.search(_clause_before(low, m.start())):
                continue  # "fail anything that is not completely in": what fails, voted above
            votes.append("relax" if _negated(low, m.start()) else "tighten")
            continue
        if re.search(r"\b(?:only|just|merely)\s+$", low[: m.start()]):
            votes.append("relax")  # "it only has to be resting in the basket": the least asked
            continue
        votes.append("relax" if _negated(low, m.start()) else "tighten")
    if not votes and _PARTIAL_STATE.search(low):  # no other word says which way
        for m in _IS_IN.finditer(low):  # "resting on the rim is not in the basket"
            votes.append("tighten" if m.group(1) or m.group(2) else "relax")
        votes += ["tighten" for _ in _IS_OUT.finditer(low)]
    if not votes:
        return None
    if all(v == votes[0] for v in votes):
        return votes[0]
    return None


# a state between in and out, and a sentence saying whether it is in
_PARTIAL_STATE = re.compile(
    r"\b(on the (?:rim|edge)|over the (?:rim|edge|side)|half|partly|partially|part of it|"
    r"(?:one|a|some) part|"
    r"sticking out|sticks out|overhang\w*|hanging over|halfway|hang\w* out|mostly|most of it|"
    r"majority|basically|pretty much|practically|essentially|more or less|as good as)\b"
)
_IS_IN = re.compile(
    r"(?:(?:\b(?:is|are)|'s|'re|\bcounts? as|\bstill counts? as|\bcall (?:it|that|them|this))"
    r"( not|n't|nt)?(?: still| basically| pretty much| practically| essentially| more or less|"
    r" as good as)?|="
    r"( not)?) "
    r"(?:in|inside)\b(?! (?:order|case)\b)"
)
# ... or that it is out: "mostly in is still out as far as I'm concerned"
_IS_OUT = re.compile(
    r"\b(?:partly|partially|half|halfway|mostly|most of it|majority|almost|nearly) (?:in|inside) "
    r"(?:is|counts as|=) (?:still )?(?:out|outside|a fail\w*)\b"
)
# a concession: whatever sticks out, it is in ("even if the tip sticks out", "even with a bit
# hanging over the side")
_EVEN_IF = re.compile(
    r"\beven (?:with|if|when|though)\b(?:\s+\S+){0,6}?\s+(?:sticks? out|sticking out|pok\w*|"
    r"hang\w*|over the (?:rim|edge|side)|outside|overhang\w*|protrud\w*)"
)


# ------------------------------------------------------------------ grip and depth polarity
# A directive says which way to go and is flipped by a negation before it ("don't squeeze so
# hard": gentler); a complaint about what the robot did says the opposite of its word ("too
# loose": firmer, "too deep": higher); a harm the operator wants avoided points one way
# whatever the negation ("don't crush it", "it keeps slipping").
GripPolarity = Literal["firm", "gentle"]
DepthPolarity = Literal["deeper", "higher"]

_GRIP_FIRM = re.compile(
    r"\b(firm\w*|tight(?:er|ly|en)?|hard(?:er)?|strong(?:er|ly)?|secure(?:ly)?|rough(?:ly)?|"
    r"solid(?:ly)?|hang on to|hold on to|hold onto|"
    r"(?:close|shut)\w*\s+(?:the\s+|your\s+)?(?:fingers|jaws|gripper)\s+"
    r"(?:all the way|fully|completely)|"
    # a grip of the kind the object asks for ("a proper grip", "like you mean it"); "it's
    # heavy" alone is a reason, for skipping it as well as for gripping it harder
    r"(?:proper|good|real|solid|decent) (?:grip|hold|grasp)|like you mean it)\b"
)
_GRIP_SQUEEZE = re.compile(r"\b(squeez\w*|clamp\w*|pinch\w*)\b")  # weak: "squeeze gently"
# the grip's force turned up or down ("more force", "increase the clamping force", "lower the
# grip strength")
FORCE = r"(?:\s+(?:the|its|your))?(?:\s+\w+)?\s+(?:force|pressure|strength|power|grip)\b"
_GRIP_MORE = re.compile(r"\b(?:increase|raise|crank up|turn up|boost|more)" + FORCE)
_GRIP_LESS = re.compile(r"\b(?:reduce|lower|decrease|dial down|turn down|less)" + FORCE)
_GRIP_GENTLE = re.compile(
    r"\b(gentl\w*|soft(?:ly|er|en)|light(?:ly|er|en)|careful(?:ly)?|delicate(?:ly)?|tender\w*|"
    r"weak(?:er|ly)?|take it easy|go easy|easy on|(?:go|take it) easier|easier on|"
    r"ease (?:up|off)|softer touch|with care|"
    r"less (?:tight\w*|hard\w*)|loose(?:n|r|ly)?|relax\w*|"
    # the object's nature or an analogy ("it's fragile", "like an egg", "as if made of glass")
    r"fragile|breakable|bruises easily|like an egg|(?:made )?of glass)\b"
)
_GRIP_AMOUNT = re.compile(
    r"\b(?:squeez\w*|grip\w*|press\w*|clamp\w*|pinch\w*)(?:\s+(?!than\b)\w+){0,3}?\s+(less|more)\b"
    r"(?!\s+(?:gently|softly|lightly|firmly|tightly))"
)
_GRIP_HARM_FIRM = re.compile(
    # "drop the avocado" opening a sentence lets it go (a skip), "don't drop it" is a harm
    r"\b(slip\w*|dropp\w*|(?<=\w )(?<!please )drops?|(?<=\w' )drops?|fall\w* out|falls?|"
    r"slid\w* out|lost (?:it|the)|loses? (?:it|the)|"
    r"barely (?:hold|grip|grab|touch)\w*|(?:too|so|way too) soft)\b"
)
_GRIP_HARM_GENTLE = re.compile(
    r"\b(crush\w*|squash\w*|bruis\w*|damag\w*|dent\w*|deform\w*|break\w*|broke|squish\w*|"
    r"(?:too|so|that|way too) much (?:force|pressure|squeez\w*)|"
    r"hurt\w*|heavy[- ]handed|"
    r"(?:squeez|pinch|clamp|press|grip)\w*\s+(?:\w+\s+)?(?:too|so|way too) "
    r"(?:much|hard|tight\w*))\b"
)
# "get further under the avocado": the fingers go below it, deeper
UNDER = re.compile(r"\b(?:further|farther|more|well|get|go|reach|slide|come) under(?:neath)?\b")
# where on the object the fingers close: its bottom is deeper, its top higher
_NEAR = r"(?:closer|nearer)(?: to)? (?:the|its)"
DEPTH_PLACE = re.compile(
    r"\b(?:" + _NEAR + r" (?:table|bottom|top)|(?:bottom|underside|base) of|underside|"
    r"(?:further|farther) from the table|sink (?:in|down)|dig in)\b"
)
_DEPTH_DEEPER = re.compile(
    r"\b(deeper|lower|further down|farther down|more down|down(?:wards?)?|below(?! where)|"
    r"more depth|" + _NEAR + r" (?:table|bottom)|(?:bottom|underside|base) of|underside|"
    r"sink (?:in|down)|dig in)\b|" + UNDER.pattern
)
_DEPTH_HIGHER = re.compile(
    r"\b(higher|shallower|less deep|less depth|further up|farther up|up(?:wards?)?|less low|"
    r"rais(?:e|ed|ing)|(?:further|farther) from the table|" + _NEAR + r" top)\b"
)
_DEPTH_TOO_DEEP = re.compile(
    _TOO
    + r"(deep|low|far down|much down)\b|(?:\bnot|n'?t)\s+(?:\w+\s+)?high enough\b|\bbelow where\b|"
    r"\bless low\b|"
    # how much of the object the fingers take: "don't grab so much of them", "less of it"
    r"\b(?:so|too|way too) much of (?:it|them|the \w+)\b|\bless of (?:it|them|the \w+)\b|"
    r"\b(?:just|only) the (?:top|tip) (?:of (?:it|them|the \w+) )?is enough\b"
)
_DEPTH_TOO_HIGH = re.compile(
    _TOO + r"(shallow|high|far up|much up)\b|(?:\bnot|n'?t)\s+(?:\w+\s+)?(?:deep|low) enough\b|"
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
_PHRASAL_UP = re.compile(r"\b(pick|lift|pull|hold|raise|eas)\w*\s+(?:it\s+|them\s+|\w+\s+)?up\b")
_EASY_VERBS = ("take it", "go easy", "ease", "easy")  # phrases, not an adjective "too" can take
# the words of a grip's strength, and of what a grip gets wrong ("it slipped", "crushed")
GRIP_WORDS = re.compile(
    "|".join(p.pattern for p in (_GRIP_FIRM, _GRIP_GENTLE, _GRIP_SQUEEZE, _GRIP_MORE, _GRIP_LESS))
)
# a complaint about a grasp's depth, either way ("so high", "too deep", "not low enough"); a
# bare "up" or "down" is not one ("upside down", "end up")
DEPTH_WORDS = re.compile("|".join(p.pattern for p in (_DEPTH_TOO_DEEP, _DEPTH_TOO_HIGH)))
GRIP_TROUBLE = re.compile("|".join(p.pattern for p in (_GRIP_HARM_FIRM, _GRIP_HARM_GENTLE)))


def _norm(text: str) -> str:
    return " ".join(text.lower().replace("\u2019", "'").split())


def grip_polarity(text: str, bare_verbs: bool = True) -> GripPolarity | None:
    """``firm``, ``gentle``, or None when the words point both ways or nowhere; with
    ``bare_verbs`` False a squeeze verb that no word says how of ("you keep pinching air") is
    no vote."""
    low = _norm(text)
    votes: list[GripPolarity] = []
    # "you're not squeezing it enough": a complaint that there is too little, not a negation
    short = bool(re.search(_NEG + r".*\benough\b", low))
    for m in _GRIP_FIRM.finditer(low):
        if low[: m.start()].endswith("less "):
            if not _GRIP_GENTLE.match(low, m.start() - 5):
                votes.append("gentle")  # "less firm"; "less hard" is voted as gentle below
            continue
        if low[m.end() :].startswith(" enough"):
            votes.append("firm")  # "not held tight enough": a complaint, firmer
        elif re.search(_TOO + r"$", low[: m.start()]):
            votes.append("gentle")  # "too hard", "so tight"
        else:
            votes.append("gentle" if _negated(low, m.start()) and not short else "firm")
    for m in _GRIP_GENTLE.finditer(low):
        if low[: m.start()].endswith("less ") and not m.group(0).startswith("less"):
            votes.append("firm")  # "less gentle"
        elif low[: m.start()].endswith("more ") and m.group(0).startswith("loose"):
            votes.append("gentle")  # "held more loosely": a directive, not a complaint
        elif low[m.end() :].startswith(" enough"):
            votes.append("gentle")  # "not gentle enough"
        elif m.group(0).startswith(_EASY_VERBS):
            votes.append("firm" if _negated(low, m.start()) else "gentle")  # "so take it easy"
        elif re.search(_TOO + r"$", low[: m.start()]) or m.group(0) == "loose":
            votes.append("firm")  # "too gentle", "the grip is loose"; "looser" is a directive
        else:
            votes.append("firm" if _negated(low, m.start()) else "gentle")
    for m in _GRIP_AMOUNT.finditer(low):  # "squeeze the grapes less", "grip it more"
        votes.append("gentle" if m.group(1) == "less" else "firm")
    votes += ["firm" for _ in _GRIP_MORE.finditer(low)]
    votes += ["gentle" for _ in _GRIP_LESS.finditer(low)]
    votes += ["firm" for _ in _GRIP_HARM_FIRM.finditer(low)]
    votes += ["gentle" for _ in _GRIP_HARM_GENTLE.finditer(low)]
    if not votes and bare_verbs:  # "don't squeeze it", "squeeze it": when no adverb says how
        for m in _GRIP_SQUEEZE.finditer(low):
            votes.append("gentle" if _negated(low, m.start()) and not short else "firm")
    if not votes or any(v != votes[0] for v in votes):
        return None
    return votes[0]


def depth_polarity(text: str) -> DepthPolarity | None:
    """``deeper`` (further along the approach), ``higher``, or None when unclear."""
    low = _PHRASAL_UP.sub(" ", _norm(text))  # "picks it up": no direction
    low = re.sub(r"\bend(?:s|ed|ing)? up\b(?!\s+(?:\w+\s+)?above)", " ", low)  # "end up": nor
    low = _GRIP_LESS.sub(" ", _GRIP_MORE.sub(" ", low))  # "lower the grip force": no depth
    low = re.sub(r"\b(high|far) up\b", r"\1", low)  # "too high up": one complaint
    low = re.sub(r"\bclamp\w* down\b", " ", low)  # "clamp down on it": a grip, no depth
    votes: list[DepthPolarity] = []
    too = [m.span() for p in (_DEPTH_TOO_DEEP, _DEPTH_TOO_HIGH) for m in p.finditer(low)]
    votes += ["higher" for _ in _DEPTH_TOO_DEEP.finditer(low)]
    votes += ["deeper" for _ in _DEPTH_TOO_HIGH.finditer(low)]

    def free(m: re.Match[str]) -> bool:  # not the direction word of a complaint ("too much down")
        return not any(a <= m.start() < b for a, b in too)

    for m in filter(free, _DEPTH_DEEPER.finditer(low)):
        votes.append("higher" if _negated(low, m.start()) else "deeper")
    for m in filter(free, _DEPTH_HIGHER.finditer(low)):
        votes.append("deeper" if _negated(low, m.start()) else "higher")
    if not votes:
        if re.search(r"\bless\b", low):
            votes.append("higher")  # "1 cm less", "a bit less this time"
        elif m2 := re.search(r"\bdeep\b", low):
            votes.append("higher" if _negated(low, m2.start()) else "deeper")
    if not votes or any(v != votes[0] for v in votes):
        return None
    return votes[0]


# ------------------------------------------------------------------ reset criterion
ResetPolarity = Literal["exact", "loose"]
_EXACT = re.compile(
    r"\b(exact\w*|precise\w*|"
    r"(?:original|initial|starting|start|first) (?:spot|place|position|location|layout|"
    r"arrangement|setup|configuration|scene)s?|recreat\w*|restor\w*|"
    r"same (?:spot|place|position|location)s?|where (?:it|they|each \w+|every\w*|\w+) "
    r"(?:was|were|started|began|came from|stood)|(?:on|to) (?:their|its|the) marks?|"
    r"(?:layout|arrangement|scene|setup) (?:matches|is the same as|looks like) the start\w*|"
    r"(?:first|original|initial|starting|start) (?:photo|picture|image|snapshot|frame)s?|"
    r"(?:how|as) (?:it|they) (?:was|were) (?:at the start|before|originally))\b"
)
_LOOSE = re.compile(
    r"\b(anywhere|any ?where|any (?:spot|place|position)|roughly|approximately|as long as|"
    r"(?:does|do)(?:n't|nt| not) matter|no matter|(?:don't|dont|do not) care|whatever spot|"
    r"wherever|not (?:needed|necessary|required|important)|good enough|close enough|"
    r"(?:does|do)(?:n't|nt| not) (?:need|have) to|no need|needn't|need not)\b"
)

_NEED_NOT = re.compile(
    r"\b(?:does|do)(?:n't|nt| not) (?:need|have to)|\bno need\b|\bneedn't|\bneed not\b|"
    r"\bnot necessary\b|\b(?:forget|ignore|disregard|never mind|don't worry about)\b"
)


def reset_polarity(text: str) -> ResetPolarity | None:
    """``exact`` (every object back where it started), ``loose`` (out of the container is
    enough), or None when the words say neither or both."""
    low = _norm(text)
    votes: list[ResetPolarity] = ["loose" for _ in _LOOSE.finditer(low)]
    for m in _EXACT.finditer(low):
        after = " ".join(low[m.end() :].split()[:_WINDOW])
        dismissed = re.search(r"matter|not (?:needed|necessary|required|important)", after)
        waived = _NEED_NOT.search(low[: m.start()])  # "does not need to restore the exact ..."
        votes.append("loose" if _negated(low, m.start()) or dismissed or waived else "exact")
    if not votes or any(v != votes[0] for v in votes):
        return None
    return votes[0]


# ------------------------------------------------------------------ speed near containers
SpeedPolarity = Literal["slower", "normal"]
_SLOWER = re.compile(
    r"\b(slow\w*|careful\w*|crawl\w*|creep\w*|steady|gentler (?:pace|moves?|motions?|speed)|"
    r"gentle (?:pace|moves?|motions?)|calm (?:it|things|the \w+) down|tone it down|ease off the "
    r"(?:pace|speed)|take it easy|half speed|(?:reduce|lower|cut|drop)\w* (?:the |your )?"
    r"(?:speed|pace)|(?:speed|pace) (?:\w+ )?down|dial it down|less (?:hurry|speed|rush\w*)|"
    r"rush\w*|hurr\w*)\b"
)
_FASTER = re.compile(
    r"\b(faster|quicker|speed (?:it |things |everything )?up|full speed|(?:normal|usual|regular|"
    r"full|old) (?:speed|pace)|(?:move|go|run)s? normally|back to (?:normal|full)|normal again|"
    r"hurry up)\b"
)
# a complaint of too much speed asks for less: "too fast", "too quickly", "jerky"
_TOO_FAST = re.compile(
    r"\b(?:too|so|way too|a bit too) (?:fast|quick\w*|rough\w*|abrupt\w*|jerky|hasty)\b|"
    r"\bjerky\b|\brush\w*|\bhurr\w*(?! up)"
)
# the slow mode dismissed: "drop the slow mode", "the careful approach can go", "stop crawling"
_DISMISSED_BEFORE = re.compile(
    r"\b(?:drop|lose|ditch|scrap|cancel|forget|no more|no longer|enough of|stop|quit|"
    r"(?:don'?t|do not|doesn'?t|no need to|needn'?t) (?:have to |need to )?(?:be |go |move )?)"
    r"(?:\s+(?:the|your|that|this|all the|with the|so))?\s*$"
)
_DISMISSED_AFTER = re.compile(
    r"^\W*(?:\w+\s+){0,2}?(?:(?:is|are)(?:n't| not) (?:needed|necessary|required)|"
    r"(?:can|may) (?:go|stop|end)|is over|(?:is|are) no longer needed)\b"
)
SPEED_WORDS = re.compile(_SLOWER.pattern + "|" + _FASTER.pattern + "|" + _TOO_FAST.pattern)


def speed_polarity(text: str) -> SpeedPolarity | None:
    """``slower`` (below normal speed near objects and walls), ``normal`` (back to normal
    speed), or None when the words point both ways or nowhere."""
    low = _norm(text)
    votes: list[SpeedPolarity] = ["slower" for _ in _TOO_FAST.finditer(low)]
    too = [m.span() for m in _TOO_FAST.finditer(low)]
    for m in _SLOWER.finditer(low):
        if any(a <= m.start() < b for a, b in too):
            continue
        dismissed = _DISMISSED_BEFORE.search(low[: m.start()]) or _DISMISSED_AFTER.search(
            low[m.end() :]
        )
        votes.append("normal" if dismissed or _negated(low, m.start()) else "slower")
    for m in _FASTER.finditer(low):
        votes.append("slower" if _negated(low, m.start()) else "normal")
    if not votes or any(v != votes[0] for v in votes):
        return None
    return votes[0]
