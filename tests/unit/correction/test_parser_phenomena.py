"""What an operator types that the first parser got backwards or refused: a grip or depth
said through a negation or a complaint ("don't squeeze it so hard", "too deep"), an exact or a
loose reset, a negated arm, a question, a typing slip, and the speed near a container, which
the round applies to the tasks it concerns and the motion then runs slower."""

from __future__ import annotations

import asyncio
from pathlib import Path

import numpy as np
import pytest

from bench.reliability import container_centre, place_task, run_tasks, world_nearest_arm
from schemas.criteria import Containment, ResetMode
from schemas.manipulation import TaskStatus
from schemas.memory import (
    ArmChoice,
    Correction,
    CorrectionContext,
    CorrectionKind,
    CriterionEdit,
    DepthOffset,
    Grip,
    MemoryEntry,
    ParseRequest,
    Priority,
    RetryLimit,
    SegmentationPrompt,
    SettleTime,
    Skip,
    Speed,
)
from schemas.run import PhaseKind, Plan
from schemas.sim import Arm, SceneReset
from services.correction.parser import EmbeddedParser
from services.correction.polarity import depth_polarity, grip_polarity, reset_polarity
from services.correction.spelling import Speller, edit_distance
from sim.world import SimWorld
from z2s.embedded_planner import Observation, embedded_plan
from z2s.plan_memory import apply_memory

pytestmark = pytest.mark.unit

CTX = CorrectionContext(
    phase="collect",
    objects=["banana", "avocado", "grape", "pepper", "plate"],
    containers=["basket"],
    reasons=["The pepper slipped out of the gripper during lift."],
    arms={"pepper": Arm.left},
)


@pytest.fixture(scope="module")
def parser() -> EmbeddedParser:
    return EmbeddedParser()


def parse(p: EmbeddedParser, text: str) -> Correction:
    return p.parse(ParseRequest(utterance=text, context=CTX))


def stored(p: EmbeddedParser, text: str) -> object:
    c = parse(p, text)
    assert c.kind is CorrectionKind.persistent, (text, c.message)
    (entry,) = c.entries
    return entry.correction


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("don't squeeze the avocado so hard", "gentle"),
        ("hold the banana softly", "gentle"),
        ("you are crushing the grapes", "gentle"),
        ("the grip on the grapes is too tight", "gentle"),
        ("squeeze the grapes more gently", "gentle"),
        ("the grip on the pepper is too loose", "firm"),
        ("it keeps slipping out, hold the pepper tighter", "firm"),
        ("not so gentle with the plate", "firm"),
    ],
)
def test_a_grip_said_through_a_negation_or_a_complaint_keeps_its_sense(
    parser: EmbeddedParser, text: str, want: str
) -> None:
    assert grip_polarity(text) == want
    adj = stored(parser, text)
    assert isinstance(adj, Grip)
    assert adj.grip == want, (text, adj)


@pytest.mark.parametrize(
    ("text", "sign", "metres"),
    [
        ("grasp the plate 5 mm less deep", -1, 0.005),
        ("you go too deep on the banana", -1, 0.01),
        ("the grasp on the plate is too shallow", 1, 0.01),
        ("don't go so low on the avocado", -1, 0.01),
        ("go lower on the grape, it only picks up the top", 1, 0.01),
        ("reach two centimetres further down on the banana", 1, 0.02),
    ],
)
def test_a_depth_keeps_its_direction(
    parser: EmbeddedParser, text: str, sign: int, metres: float
) -> None:
    assert depth_polarity(text) == ("deeper" if sign > 0 else "higher")
    adj = stored(parser, text)
    assert isinstance(adj, DepthOffset)
    assert adj.offset_m == pytest.approx(sign * metres), (text, adj)


def test_a_depth_that_points_both_ways_is_asked_not_stored(parser: EmbeddedParser) -> None:
    c = parse(parser, "the plate grasp is off, deeper or higher, I am not sure")
    assert c.kind is CorrectionKind.not_understood
    assert "deeper or higher" in c.message


@pytest.mark.parametrize(
    ("text", "mode"),
    [
        ("the reset must put every object back in its original spot", ResetMode.exact_positions),
        ("after resetting the exact positions don't matter", ResetMode.all_outside),
        ("forget the original positions when you reset", ResetMode.all_outside),
        ("the reset does not need to restore the exact positions", ResetMode.all_outside),
        ("a reset is fine when at least one object is out", ResetMode.any_outside),
        # "as before" says where things go here, it takes back no rule
        (
            "after the reset things must be in the exact same spots as before",
            ResetMode.exact_positions,
        ),
    ],
)
def test_a_reset_rule_is_exact_or_loose_as_said(
    parser: EmbeddedParser, text: str, mode: ResetMode
) -> None:
    adj = stored(parser, text)
    assert isinstance(adj, CriterionEdit)
    assert adj.reset_mode is mode, (text, adj)
    if mode is not ResetMode.any_outside:
        assert reset_polarity(text) == ("exact" if mode is ResetMode.exact_positions else "loose")


def test_a_negated_arm_is_the_other_one(parser: EmbeddedParser) -> None:
    assert stored(parser, "don't use the left arm for the pepper") == ArmChoice(arm=Arm.right)
    assert stored(parser, "not the right hand, use the left one for the banana") == ArmChoice(
        arm=Arm.left
    )


@pytest.mark.parametrize(
    "text", ["why did it fail?", "what is the banana doing there", "is the pepper broken?"]
)
def test_a_question_changes_nothing(parser: EmbeddedParser, text: str) -> None:
    c = parse(parser, text)
    assert c.kind is CorrectionKind.not_understood
    assert not c.entries
    assert not c.one_shot
    assert "question" in c.message


def test_typing_slips_are_read_as_the_word_meant(parser: EmbeddedParser) -> None:
    assert edit_distance("skp", "skip") == 1
    assert edit_distance("teh", "the") == 1
    speller = Speller(["skip", "slide", "avocado"])
    assert speller.correct("skp the avacado") == "skip the avocado"
    # as near to a name as to its plural: the name, one object either way
    assert Speller(["avocado", "avocados"]).correct("the avocadoe") == "the avocado"
    assert speller.correct("the side wall") == "the side wall"  # an English word stays
    assert speller.correct("it needn't be, dont worry") == "it needn't be, dont worry"
    assert isinstance(stored(parser, "skp the plate"), Skip)
    assert isinstance(stored(parser, "ignor the plate"), Skip)
    assert stored(parser, "set the retry budget to 2") == RetryLimit(limit=2)


def _rule(i: int, text: str, c: Correction) -> MemoryEntry:
    (e,) = c.entries
    return MemoryEntry(
        id=f"m-{i}",
        group=e.group,
        trigger=e.trigger,
        correction=e.correction,
        scope=e.scope,
        source_utterance=text,
        created=f"2026-12-15T00:00:0{i}Z",
        active=True,
    )


def _plan() -> Plan:
    T = {}
    for arm, y in ((Arm.left, 0.3), (Arm.right, -0.3)):
        m = np.eye(4)
        m[:3, 3] = (0, y, 0.15)
        T[arm] = m
    at = {"banana": (0.3, 0.2), "plate": (0.35, -0.2)}
    return embedded_plan("tidy", Observation("basket", list(at), at, {"basket": (0.3, 0.0)}, T))


def test_slower_near_the_basket_is_a_rule_the_round_applies_to_the_tasks_there(
    parser: EmbeddedParser,
) -> None:
    c = parse(parser, "move slower near the basket, you keep bumping it")
    assert c.kind is CorrectionKind.persistent, c.message
    assert c.entries[0].correction == Speed(scale=0.5, near="basket")
    assert stored(parser, "go at 30 % speed near the basket") == Speed(scale=0.3, near="basket")
    plan = _plan()
    rule = _rule(1, "move slower near the basket, you keep bumping it", c)
    args = (plan.collection_criterion, plan.reset_criterion)
    collect = apply_memory(plan, PhaseKind.collect, *args, [rule])
    assert collect.tasks
    assert all(t.speed_scale == 0.5 for t in collect.tasks)  # every task places in the basket
    assert rule.id in collect.applied
    plain = apply_memory(plan, PhaseKind.collect, *args, [])
    assert all(t.speed_scale == 1.0 for t in plain.tasks)
    far = rule.model_copy(update={"correction": Speed(scale=0.5, near="blue_box")})
    assert all(
        t.speed_scale == 1.0 for t in apply_memory(plan, PhaseKind.collect, *args, [far]).tasks
    )


def test_a_slowed_task_takes_longer_near_the_object_and_still_succeeds() -> None:
    """The same seeded pick and place at normal and at half speed in the simulator: the
    slowed one runs longer in sim time and still puts the object in the basket."""
    times = {}
    for scale in (1.0, 0.5):
        world = SimWorld(SceneReset(scene="basket", objects=["avocado"], seed=3))
        try:
            xy = world.data.body("avocado").xpos
            arm = world_nearest_arm(world, (float(xy[0]), float(xy[1])))
            task = place_task(world, "avocado", arm, container_centre(world, "basket"))
            t0 = float(world.data.time)
            (res,) = asyncio.run(run_tasks(world, [task.model_copy(update={"speed_scale": scale})]))
            assert res.status is TaskStatus.completed, res.reason
            assert world.object_state("avocado").container == "basket"
            times[scale] = float(world.data.time) - t0
        finally:
            world.close()
    assert times[0.5] > times[1.0] + 0.5, times


def test_undo_and_like_before_deactivate_the_latest_rule_they_refer_to(
    parser: EmbeddedParser,
) -> None:
    said = ["grasp the banana 1 cm deeper", "hold the pepper more firmly"]
    memory = [_rule(i, t, parse(parser, t)) for i, t in enumerate(said)]
    c = parser.parse(ParseRequest(utterance="undo that", context=CTX, memory=memory))
    assert c.kind is CorrectionKind.persistent, c.message
    assert not c.entries
    assert [(e.id, e.active) for e in c.edits] == [("m-1", False)]  # the latest one
    c = parser.parse(
        ParseRequest(utterance="grasp the banana like before", context=CTX, memory=memory)
    )
    assert [(e.id, e.active) for e in c.edits] == [("m-0", False)]  # the banana's
    none = parser.parse(ParseRequest(utterance="undo that", context=CTX))
    assert none.kind is CorrectionKind.not_understood
    assert "no stored rule" in none.message


def test_there_is_the_container_the_alert_is_about(parser: EmbeddedParser) -> None:
    ctx = CTX.model_copy(
        update={
            "containers": ["fruit_basket", "vegetable_basket"],
            "reasons": ["The pepper is not in the vegetable basket."],
        }
    )
    c = parser.parse(ParseRequest(utterance="slow down in there", context=ctx))
    assert c.kind is CorrectionKind.persistent, c.message
    assert c.entries[0].correction == Speed(scale=0.5, near="vegetable_basket")


@pytest.mark.parametrize(
    ("text", "rule"),
    [
        ("use the left arm", "the left arm for ['pepper']"),
        ("be firmer", "firmer grasp for ['pepper']"),
        ("skip", "skip the pepper"),
        ("leave it for the very end", "the pepper last"),
        ("it's the shiny red bell-shaped one", "segment the pepper as 'shiny red bell-shaped one'"),
    ],
)
def test_an_answer_naming_no_object_is_about_the_alerts_object(
    parser: EmbeddedParser, text: str, rule: str
) -> None:
    """The sentence names no object; the ALERT it answers is about the pepper alone: the rule
    is the pepper's, and the reply says so. With two objects in the ALERT nothing is stored."""
    c = parse(parser, text)
    assert c.kind is CorrectionKind.persistent, c.message
    assert c.message.startswith(f"Stored: {rule}")
    assert c.entries[0].trigger.objects == ["pepper"]
    two = CTX.model_copy(update={"reasons": ["The pepper and the plate are still outside."]})
    c = parser.parse(ParseRequest(utterance=text, context=two))
    assert c.kind is not CorrectionKind.persistent  # no single object meant: asked or refused


def test_a_grip_for_no_object_and_no_alert_is_asked_back(parser: EmbeddedParser) -> None:
    """Nothing names an object: soft ones for a gentler grip, every one for a firmer grip
    (soft objects want no firmer grasp), read back, not stored; said outright, stored."""
    bare = CTX.model_copy(update={"reasons": []})

    def read(text: str) -> Correction:
        return parser.parse(ParseRequest(utterance=text, context=bare))

    c = read("be gentler")
    assert c.kind is CorrectionKind.read_back, c.message
    assert c.message.startswith("Did you mean: gentler grasp for ['soft']?")
    c = read("be firmer")
    assert c.kind is CorrectionKind.read_back, c.message
    assert c.message.startswith("Did you mean: firmer grasp for every object?")
    every = read("grip everything a bit harder")
    assert every.kind is CorrectionKind.persistent, every.message
    assert every.entries[0].trigger.objects == []
    assert every.entries[0].trigger.attributes == []
    kind = read("hold the long ones more firmly")
    assert kind.kind is CorrectionKind.persistent, kind.message
    assert kind.entries[0].trigger.attributes == ["long"]


@pytest.mark.parametrize(
    ("text", "kind", "want"),
    [
        ("grasp the pepper 2 cm deeper, no wait, 2 cm higher", DepthOffset, -0.02),
        ("grasp the pepper deeper, no wait, higher", DepthOffset, -0.01),
        ("grasp the pepper 1 cm deeper, make that 2 cm", DepthOffset, 0.02),
        ("hold the pepper firmer - scratch that, gentler", Grip, "gentle"),
        ("use the left arm for the pepper, I mean the right arm", ArmChoice, Arm.right),
    ],
)
def test_what_the_operator_takes_back_mid_sentence_is_not_stored(
    parser: EmbeddedParser, text: str, kind: type, want: object
) -> None:
    """Only what follows the take-back is meant; the object named before it carries over."""
    c = parse(parser, text)
    assert c.kind is CorrectionKind.persistent, (text, c.message)
    (entry,) = c.entries
    adj = entry.correction
    assert isinstance(adj, kind), (text, adj)
    field: dict[type, str] = {DepthOffset: "offset_m", Grip: "grip", ArmChoice: "arm"}
    value = getattr(adj, field[kind])
    assert value == (pytest.approx(want) if isinstance(want, float) else want), adj
    assert entry.trigger.objects == ["pepper"], entry


@pytest.mark.parametrize(
    ("text", "want"),
    [
        # a negation does not reach across a comma into the next clause
        ("no partial credit, fully in or fail", Containment.fully),
        # "to pass" after an obligation is what passing takes, not a permission
        ("the pepper has to be all the way inside to pass", Containment.fully),
        # a state between in and out, said to be in or not
        ("resting on the rim is not in the basket", Containment.fully),
        ("anything over the side should count as a failure", Containment.fully),
        # "picky" is a word, not a slip of "pick"
        ("dont be picky when the end of the banana is outside the basket", Containment.partly),
    ],
)
def test_containment_keeps_its_sense_across_clauses_and_purposes(
    parser: EmbeddedParser, text: str, want: Containment
) -> None:
    adj = stored(parser, text)
    assert isinstance(adj, CriterionEdit)
    assert adj.containment is want, (text, adj)


def test_how_an_object_must_lie_is_a_note_not_a_containment_rule(parser: EmbeddedParser) -> None:
    adj = stored(parser, "the pepper must stand upright in the basket at the end")
    assert isinstance(adj, CriterionEdit)
    assert adj.containment is None
    assert adj.note == "The pepper must stand upright in the basket at the end"


@pytest.mark.parametrize(
    "text",
    [
        "make sure the avocado isn't touching the rim",
        "the pepper's stem should point up when it's in the basket",
        "keep the grape away from the plate in the basket",
    ],
)
def test_where_an_object_lies_in_the_basket_is_a_note(parser: EmbeddedParser, text: str) -> None:
    adj = stored(parser, text)
    assert isinstance(adj, CriterionEdit)
    assert adj.containment is None
    assert adj.note is not None


@pytest.mark.parametrize(
    "text",
    [
        "the pepper can wait until the others are done",
        "hold off on the pepper until everything else is in",
        "leave the pepper for later",  # later, not never: no skip
    ],
)
def test_an_object_that_can_wait_goes_last(parser: EmbeddedParser, text: str) -> None:
    adj = stored(parser, text)
    assert isinstance(adj, Priority), (text, adj)
    assert adj.rank > 0


def test_go_in_early_is_no_containment_rule(parser: EmbeddedParser) -> None:
    """A "needs to go in" with no word of how far in is not stored as "entirely inside"."""
    c = parse(parser, "the plate needs to go in early, while the basket is empty")
    assert not any(
        isinstance(e.correction, CriterionEdit) and e.correction.containment for e in c.entries
    ), c.message


def test_the_rest_before_an_object_puts_it_last(parser: EmbeddedParser) -> None:
    last = stored(parser, "everything else before the plate")
    assert isinstance(last, Priority)
    assert last.rank > 0
    first = stored(parser, "the plate before everything else")
    assert isinstance(first, Priority)
    assert first.rank == 0


def test_fingers_not_closed_all_the_way_is_a_gentler_grip(parser: EmbeddedParser) -> None:
    adj = stored(parser, "the avocado is ripe, don't close the fingers all the way")
    assert isinstance(adj, Grip)
    assert adj.grip == "gentle"


def test_an_object_squashed_under_the_others_is_a_note_not_a_grip(parser: EmbeddedParser) -> None:
    adj = stored(parser, "don't let the grapes get squashed under the other stuff")
    assert isinstance(adj, CriterionEdit)
    assert adj.note is not None
    # squashed by the fingers is the grip's business
    grip = stored(parser, "you're squashing the grapes, gentler")
    assert isinstance(grip, Grip)
    assert grip.grip == "gentle"


def test_a_second_language_operator_is_understood(parser: EmbeddedParser) -> None:
    prompt = stored(parser, "search the avocado like a dark green egg")
    assert isinstance(prompt, SegmentationPrompt)
    assert "dark green egg" in prompt.prompt
    depth = stored(parser, "for grape go down two centimeter more before closing")
    assert isinstance(depth, DepthOffset)
    assert depth.offset_m == pytest.approx(0.02)
    note = stored(parser, "please the banana not lay over the grapes")
    assert isinstance(note, CriterionEdit)
    assert note.note is not None
    # a condition opening with "when", then the main clause: an instruction, not a question
    rule = stored(parser, "when something is going out of basket, this is not success")
    assert isinstance(rule, CriterionEdit)
    assert rule.containment is Containment.fully


def test_of_several_sentences_the_request_is_read(parser: EmbeddedParser) -> None:
    """A message of a reason and a request: the request, "it" being the object named first."""
    skip = parse(parser, "The plate is too flat to pick. Don't try it any more.")
    assert skip.kind is CorrectionKind.persistent, skip.message
    assert isinstance(skip.entries[0].correction, Skip)
    assert skip.entries[0].trigger.objects == ["plate"]
    settle = stored(parser, "The avocado was still rolling in the image. Wait 1.5 seconds.")
    assert isinstance(settle, SettleTime)
    assert settle.seconds == pytest.approx(1.5)  # "was" is no second
    # "and a half" is an amount, not a containment word: a settle time (stored or asked back)
    half = parse(parser, "Verification: give it one and a half seconds of settling first.")
    assert half.kind in (CorrectionKind.persistent, CorrectionKind.read_back), half.message
    assert half.entries[0].correction == SettleTime(seconds=1.5)
    retry = stored(parser, "Three attempts is too few for this cell. Allow five.")
    assert isinstance(retry, RetryLimit)
    assert retry.limit == 5  # the number refused is not the limit
    arm = stored(parser, "The right arm can't reach the grapes. Use the left one for them.")
    assert isinstance(arm, ArmChoice)
    assert arm.arm is Arm.left


CTX_GOURD = CTX.model_copy(update={"objects": [*CTX.objects, "gourd"]})


def test_a_comparison_describes_the_object(parser: EmbeddedParser) -> None:
    for text in ("the gourd looks a lot like a cucumber", "think of the gourd as a pale cucumber"):
        c = parser.parse(ParseRequest(utterance=text, context=CTX_GOURD))
        assert c.kind is CorrectionKind.persistent, (text, c.message)
        (entry,) = c.entries
        assert isinstance(entry.correction, SegmentationPrompt), text
        assert "cucumber" in entry.correction.prompt


def test_a_note_is_not_asked_back_as_the_rule_it_only_resembles(parser: EmbeddedParser) -> None:
    """Where an object sits is a note; a containment reading, whose words the sentence lacks,
    is no second reading to ask about."""
    adj = stored(parser, "the avocado has to sit in the middle of the basket, not against the wall")
    assert isinstance(adj, CriterionEdit)
    assert adj.note is not None
    depth = stored(parser, "the plate is so flat that you need to get right down to the table")
    assert isinstance(depth, DepthOffset)
    assert depth.offset_m > 0


def test_an_instruction_opening_with_when_is_not_a_question(parser: EmbeddedParser) -> None:
    adj = stored(parser, "when resetting just get everything out of the basket, any spot is fine")
    assert isinstance(adj, CriterionEdit)
    assert adj.reset_mode is ResetMode.all_outside
    assert parse(parser, "when will it be done?").kind is CorrectionKind.not_understood


def test_by_x_i_mean_describes_x_and_takes_nothing_back(parser: EmbeddedParser) -> None:
    c = parse(parser, "by pepper i mean the shiny red bell-shaped vegetable")
    assert c.kind is CorrectionKind.persistent, c.message
    (entry,) = c.entries
    assert entry.trigger.objects == ["pepper"]
    assert isinstance(entry.correction, SegmentationPrompt)
    assert "shiny red" in entry.correction.prompt


@pytest.mark.parametrize(
    ("text", "limit"),
    [
        ("only one try, then alert me", 1),
        ("a single attempt, then ask", 1),
        ("stop after 2 fails and tell me", 2),
    ],
)
def test_a_single_try_is_a_retry_limit_of_one(
    parser: EmbeddedParser, text: str, limit: int
) -> None:
    adj = stored(parser, text)
    assert isinstance(adj, RetryLimit)
    assert adj.limit == limit


def test_the_gripper_names_the_arm(parser: EmbeddedParser) -> None:
    adj = stored(parser, "the avocado with the right gripper from now on")
    assert isinstance(adj, ArmChoice)
    assert adj.arm is Arm.right


def test_a_sentence_that_reads_as_two_corrections_alike_is_asked_back(tmp_path: Path) -> None:
    """Two intents whose examples the sentence matches equally well, and whose slots it fills
    both: the parser asks which was meant and stores nothing; a sentence that reads as one of
    them is stored."""
    intents = tmp_path / "intents.yaml"
    intents.write_text(
        "depth_offset: [grasp the banana differently]\n"
        "grip: [grasp the banana differently]\n"
        "chatter: [hello there how are you]\n"
    )
    p = EmbeddedParser(intents=intents)
    both = parse(p, "grasp the chili firmer 1 cm deeper")
    assert both.kind is CorrectionKind.read_back, both.message
    assert both.message.startswith("Did you mean:")
    one = parse(p, "grasp the chili 1 cm deeper")
    assert one.kind is CorrectionKind.persistent, one.message
    (entry,) = one.entries
    assert isinstance(entry.correction, DepthOffset)


@pytest.mark.parametrize(
    ("text", "metres"),
    [
        ("go fifteen millimetres lower on the plate", 0.015),
        ("grasp the plate 1,5 cm deeper", 0.015),  # a decimal comma, not "5 cm"
        ("a centimetre and a half deeper on the plate", 0.015),
        ("grab the plate a couple of centimetres lower", 0.02),
        # "I am" is no metre: the default step, not a guard refusal
        ("I am sure the plate needs a deeper grasp", 0.01),
    ],
)
def test_an_amount_is_read_as_said(parser: EmbeddedParser, text: str, metres: float) -> None:
    adj = stored(parser, text)
    assert isinstance(adj, DepthOffset)
    assert adj.offset_m == pytest.approx(metres), (text, adj)


def test_a_direction_verb_is_not_spelt_into_its_opposite(parser: EmbeddedParser) -> None:
    # "lighten" is one edit from nothing but two from "tighter": it stays what it is
    assert stored(parser, "lighten the grip on the avocado") == Grip(grip="gentle")
    assert stored(parser, "the avocado isn't held tight enough") == Grip(grip="firm")
    assert stored(parser, "the pepper grasp isn't deep enough") == DepthOffset(offset_m=0.01)
    assert parser.speller.correct("go lowr on the peper, use the lft arm") == (
        "go lower on the pepper, use the left arm"
    )


def test_an_arm_refused_after_its_name_is_the_other_one(parser: EmbeddedParser) -> None:
    assert stored(parser, "the right arm shouldn't pick the banana, use the left") == ArmChoice(
        arm=Arm.left
    )
    assert stored(parser, "don't pick the banana with the right hand") == ArmChoice(arm=Arm.left)


def test_each_clause_of_a_compound_sentence_is_its_own_rule(parser: EmbeddedParser) -> None:
    c = parse(parser, "go deeper on the banana, and allow three attempts")
    assert c.kind is CorrectionKind.persistent
    assert sorted(type(e.correction).__name__ for e in c.entries) == ["DepthOffset", "RetryLimit"]
    c = parse(parser, "the grape 1 cm deeper, and hold it more gently")  # "it": the grape
    assert [(type(e.correction).__name__, e.trigger.objects) for e in c.entries] == [
        ("DepthOffset", ["grape"]),
        ("Grip", ["grape"]),
    ]
    c = parse(
        parser, "go a centimetre lower on the plate and half a centimetre higher on the banana"
    )
    assert [e.correction for e in c.entries] == [
        DepthOffset(offset_m=0.01),
        DepthOffset(offset_m=-0.005),
    ]
    # a second clause leaving out the verb, the unit or the direction takes the first one's
    for text, second in (
        ("2 cm deeper for the plate, 1 for the banana", 0.01),
        ("deeper on the plate by 2 cm and on the banana by 1 cm", 0.01),
        ("plate: 2 cm deeper. banana: 1 cm deeper.", 0.01),
        ("2 cm deeper for the plate and the opposite for the banana", -0.02),
    ):
        c = parse(parser, text)
        assert [(e.correction, e.trigger.objects) for e in c.entries] == [
            (DepthOffset(offset_m=0.02), ["plate"]),
            (DepthOffset(offset_m=second), ["banana"]),
        ], (text, c.message)
    # "while" and "plus" join two corrections too
    for text in (
        "go 1 cm deeper on the plate while going 2 cm higher on the banana",
        "1 cm lower for the plate, plus 2 cm higher for the banana",
    ):
        c = parse(parser, text)
        assert [(e.correction, e.trigger.objects) for e in c.entries] == [
            (DepthOffset(offset_m=0.01), ["plate"]),
            (DepthOffset(offset_m=-0.02), ["banana"]),
        ], (text, c.message)


def test_one_object_before_another_is_the_one_moved(parser: EmbeddedParser) -> None:
    c = parse(parser, "do the banana before the grape")
    assert c.kind is CorrectionKind.persistent
    (entry,) = c.entries
    assert entry.trigger.objects == ["banana"]
    assert entry.correction == Priority(rank=0)


def test_a_chili_pepper_is_the_chili_and_a_property_is_no_description(
    parser: EmbeddedParser,
) -> None:
    req = ParseRequest(
        utterance="grab the chili pepper 1 cm deeper",
        context=CTX.model_copy(update={"objects": [*CTX.objects, "chili"]}),
    )
    (entry,) = parser.parse(req).entries
    assert entry.trigger.objects == ["chili"]
    c = parse(parser, "bananas are my favourite")
    assert c.kind is CorrectionKind.not_understood
    assert not c.entries


def test_a_sorting_rule_names_its_objects_by_kind_or_by_clause(parser: EmbeddedParser) -> None:
    ctx = CorrectionContext(
        objects=["banana", "gourd", "chili", "grape"],
        containers=["fruit_basket", "vegetable_basket"],
    )

    def sorting(text: str) -> dict[str, str]:
        c = parser.parse(ParseRequest(utterance=text, context=ctx))
        assert c.kind is CorrectionKind.persistent, (text, c.message)
        (entry,) = c.entries  # one rule, whatever the number of clauses
        assert isinstance(entry.correction, CriterionEdit)
        return dict(entry.correction.assignments)

    veg = {"gourd": "vegetable_basket", "chili": "vegetable_basket"}
    assert sorting("anything that is a vegetable goes to the vegetable basket") == veg
    assert sorting("the gourd goes with the vegetables, the banana with the fruit") == {
        "gourd": "vegetable_basket",
        "banana": "fruit_basket",
    }
    # no basket named: the basket of the object's kind, never the first one listed
    assert sorting("the chili ended up in the wrong basket") == {"chili": "vegetable_basket"}
    assert sorting("wrong basket for the chili, it's a veg") == {"chili": "vegetable_basket"}
    # the basket named is refused: the other one
    assert sorting("the chili doesn't go with the fruit") == {"chili": "vegetable_basket"}
    assert sorting("don't put the gourd in the fruit basket") == {"gourd": "vegetable_basket"}


def test_stop_at_a_height_is_no_negation(parser: EmbeddedParser) -> None:
    assert depth_polarity("stop a bit higher") == "higher"
    assert depth_polarity("stop going so high") == "deeper"  # a habit stopped: the other way
    assert depth_polarity("get further under it before you close") == "deeper"
    adj = stored(parser, "get further under the avocado before you close")
    assert isinstance(adj, DepthOffset)
    assert adj.offset_m > 0


def test_a_look_answering_an_unseen_object_is_its_prompt(parser: EmbeddedParser) -> None:
    unseen = CTX.model_copy(update={"reasons": ["the banana was not found in the image"]})
    c = parser.parse(ParseRequest(utterance="it's yellow and curved", context=unseen))
    assert c.kind is CorrectionKind.persistent, c.message
    (entry,) = c.entries
    assert entry.trigger.objects == ["banana"]
    assert isinstance(entry.correction, SegmentationPrompt)
    assert entry.correction.prompt == "yellow and curved banana"
    # a list of looks is one description, not cut at its first comma
    prompt = stored(parser, "look for the avocado as something small, dark and round")
    assert isinstance(prompt, SegmentationPrompt)
    assert prompt.prompt == "something small, dark and round"


def test_giving_up_on_an_object_skips_it(parser: EmbeddedParser) -> None:
    for text in ("give up on the plate for this dataset", "take the plate out of the rotation"):
        assert isinstance(stored(parser, text), Skip), text


def test_a_verdict_overruling_a_partly_in_alert_relaxes_containment(
    parser: EmbeddedParser,
) -> None:
    partly = CTX.model_copy(update={"reasons": ["the banana is partly outside the basket"]})
    for text in ("that's fine, it's in", "come on, that counts"):
        c = parser.parse(ParseRequest(utterance=text, context=partly))
        assert c.kind is CorrectionKind.persistent, (text, c.message)
        (entry,) = c.entries
        assert isinstance(entry.correction, CriterionEdit)
        assert entry.correction.containment is Containment.partly
    # the same words answering another failure say nothing of containment
    c = parser.parse(ParseRequest(utterance="that's fine, it's in", context=CTX))
    assert c.kind is CorrectionKind.not_understood


def test_a_reset_rule_with_no_word_of_the_basket_is_not_taken_as_loose(
    parser: EmbeddedParser,
) -> None:
    for text in (
        "after each reset the objects have to be back on their marks",
        "the reset only passes if the layout matches the start",
    ):
        adj = stored(parser, text)
        assert isinstance(adj, CriterionEdit)
        assert adj.reset_mode is ResetMode.exact_positions, text
    adj = stored(parser, "the reset is done once the basket is empty")
    assert isinstance(adj, CriterionEdit)
    assert adj.reset_mode is ResetMode.all_outside


def test_a_suggestion_put_as_a_question_is_the_suggestion(parser: EmbeddedParser) -> None:
    adj = stored(parser, "why not go a little deeper on the pepper?")
    assert isinstance(adj, DepthOffset)
    assert adj.offset_m > 0  # its "not" negates nothing
    arm = stored(parser, "why don't you use the right arm for the avocado?")
    assert isinstance(arm, ArmChoice)
    assert arm.arm is Arm.right
    # a complaint asked, then the request said
    prompt = stored(parser, "why do you keep missing the avocado? it's the dark green oval one")
    assert isinstance(prompt, SegmentationPrompt)
    assert "dark green oval" in prompt.prompt
    assert parse(parser, "why did the left arm stop?").kind is CorrectionKind.not_understood


def test_the_last_rounds_are_a_time_not_an_order(parser: EmbeddedParser) -> None:
    c = parse(
        parser, "I watched the last few rounds and the grapes get mashed, be gentler with them"
    )
    assert c.kind is CorrectionKind.persistent, c.message
    (entry,) = c.entries
    assert isinstance(entry.correction, Grip)


def test_clauses_join_up_around_fillers_and_relative_pronouns(parser: EmbeddedParser) -> None:
    c = parse(parser, "start with the banana, which is the long yellow one")
    assert c.kind is CorrectionKind.persistent, c.message
    kinds = {type(e.correction).__name__ for e in c.entries}
    assert kinds == {"Priority", "SegmentationPrompt"}
    prompt = next(e.correction for e in c.entries if isinstance(e.correction, SegmentationPrompt))
    assert prompt.prompt == "long yellow one"
    c = parse(parser, "give it two seconds to settle; also, sticking out a bit is fine")
    assert {type(e.correction).__name__ for e in c.entries} == {"SettleTime", "CriterionEdit"}


def test_a_slip_before_an_article_is_a_verb_not_a_name() -> None:
    speller = Speller(["grab", "grape", "banana"], english=frozenset({"the"}), names=["grape"])
    assert speller.correct("grap the banana") == "grab the banana"
    assert speller.correct("the grap is crushed") == "the grape is crushed"


@pytest.mark.parametrize(
    ("text", "rank"),
    [
        ("don't pick the banana until the basket is nearly full", 99),
        ("push the banana to the back of the queue", 99),
        ("not the plate yet, do it once everything else is done", 99),
        ("move the avocado to the front of the order", 0),
        ("do the banana first, until I say otherwise", 0),
    ],
)
def test_an_order_said_with_waiting_words_is_an_order_not_a_skip(
    parser: EmbeddedParser, text: str, rank: int
) -> None:
    adj = stored(parser, text)
    assert isinstance(adj, Priority), text
    assert adj.rank == rank


@pytest.mark.parametrize(
    ("text", "way"),
    [
        ("the fingers need to end up closer to the table", "deeper"),
        ("close the gripper nearer the bottom of it", "deeper"),
        ("aim for the underside, not its top", "deeper"),
        ("grab it nearer its top", "higher"),
        ("the fingers should close further from the table", "higher"),
        ("it ends up above the banana", "deeper"),
    ],
)
def test_where_the_fingers_close_is_a_depth(text: str, way: str) -> None:
    assert depth_polarity(text) == way


def test_a_place_on_the_object_is_a_depth_not_a_shift(parser: EmbeddedParser) -> None:
    adj = stored(parser, "close the gripper nearer the bottom of the plate")
    assert isinstance(adj, DepthOffset)
    assert adj.offset_m > 0


def test_none_of_it_may_be_past_the_rim_is_strict(parser: EmbeddedParser) -> None:
    adj = stored(parser, "none of it may be past the rim")
    assert isinstance(adj, CriterionEdit)
    assert adj.containment is Containment.fully


def test_the_object_compared_with_gets_no_rule(parser: EmbeddedParser) -> None:
    for text in (
        "hold the grapes the way you hold the plate but softer",
        "grapes need a much lighter touch than the banana",
    ):
        c = parse(parser, text)
        assert c.kind is CorrectionKind.persistent, (text, c.message)
        (entry,) = c.entries
        assert entry.trigger.objects == ["grape"], text
        assert isinstance(entry.correction, Grip)
        assert entry.correction.grip == "gentle"


def test_one_container_is_no_sorting_rule(parser: EmbeddedParser) -> None:
    c = parse(parser, "keep the plate from covering the other fruit")
    assert not any(
        isinstance(e.correction, CriterionEdit) and e.correction.assignments for e in c.entries
    )


def _answering(reasons: list[str], arms: dict[str, Arm]) -> CorrectionContext:
    return CTX.model_copy(update={"reasons": reasons, "arms": arms})


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ("squeeze it harder next time", Grip),
        ("go lower on it", DepthOffset),
        ("forget about it, leave it on the table", Skip),
        ("let the other arm take it", ArmChoice),
    ],
)
def test_it_is_the_one_task_of_the_phase(parser: EmbeddedParser, text: str, kind: type) -> None:
    """An ALERT whose reasons name no object, after a phase with one task: "it" is that task's
    object; with two tasks it is neither, and nothing is stored."""
    one = _answering(["the grasp came up empty"], {"avocado": Arm.left})
    c = parser.parse(ParseRequest(utterance=text, context=one))
    assert c.kind is CorrectionKind.persistent, (text, c.message)
    (entry,) = c.entries
    assert isinstance(entry.correction, kind)
    assert entry.trigger.objects == ["avocado"]
    if isinstance(entry.correction, ArmChoice):
        assert entry.correction.arm is Arm.right
    two = _answering(["the grasp came up empty"], {"avocado": Arm.left, "plate": Arm.right})
    c = parser.parse(ParseRequest(utterance=text, context=two))
    assert c.kind is not CorrectionKind.persistent, (text, c.entries)


def test_where_the_fingers_close_is_no_grip(parser: EmbeddedParser) -> None:
    """A squeeze verb saying where the fingers close is a depth; "clamp down" is a grip."""
    adj = stored(parser, "you keep pinching air above the grape")
    assert isinstance(adj, DepthOffset)
    assert adj.offset_m > 0
    adj = stored(parser, "the avocado keeps spinning in the fingers, clamp down on it")
    assert isinstance(adj, Grip)
    assert adj.grip == "firm"


def test_a_look_admired_is_a_remark(parser: EmbeddedParser) -> None:
    bare = CTX.model_copy(update={"reasons": []})
    c = parser.parse(ParseRequest(utterance="the plate is a nice shade of white", context=bare))
    assert c.kind is CorrectionKind.not_understood, c.message
    adj = stored(parser, "the plate is the flat white disc")
    assert isinstance(adj, SegmentationPrompt)
    assert "white" in adj.prompt


@pytest.mark.parametrize(
    "text",
    [
        "the grip on the plate was perfect that time",
        "the left arm did a great job with the chili",
        "the basket check is fine as it is, don't change it",
    ],
)
def test_approval_changes_nothing(parser: EmbeddedParser, text: str) -> None:
    c = parse(parser, text)
    assert c.kind is CorrectionKind.not_understood, (text, c.entries)
    assert "Nothing was changed" in c.message


def test_approval_beside_a_request_leaves_the_request(parser: EmbeddedParser) -> None:
    c = parse(parser, "the plate was perfect, but the grapes need a softer touch")
    assert c.kind is CorrectionKind.persistent, c.message
    (entry,) = c.entries
    assert entry.trigger.objects == ["grape"]  # not the plate too
    assert isinstance(entry.correction, Grip)
    assert entry.correction.grip == "gentle"
    # said of a setting, "good" is a rule: "anywhere on the table is good" is no approval
    assert stored(parser, "a lighter grip on the grapes is good") == Grip(grip="gentle")


def test_thinking_aloud_is_read_back(parser: EmbeddedParser) -> None:
    for text in ("I wonder if the gourd needs a deeper grasp", "we might have to skip the plate"):
        c = parse(parser, text)
        assert c.kind is CorrectionKind.read_back, (text, c.message)
        assert c.message.startswith("Did you mean:")


def test_patience_and_pace_said_plainly(parser: EmbeddedParser) -> None:
    assert stored(parser, "alert me after the first failure") == RetryLimit(limit=1)
    adj = stored(parser, "dial the speed down when you're placing")
    assert isinstance(adj, Speed)
    assert adj.scale < 1.0
    adj = stored(parser, "the check happens while the fruit is still moving, give it 2 s")
    assert adj == SettleTime(seconds=2)


@pytest.mark.parametrize(
    ("text", "slower"),
    [
        ("you're rushing the moves near the basket", True),
        ("a gentler pace by the basket please", True),
        ("stop rushing near the basket", True),
        ("drop the slow mode near the basket, go at your usual pace", False),
        ("you don't have to go slowly near the basket any more", False),
    ],
)
def test_speed_said_as_a_pace(parser: EmbeddedParser, text: str, slower: bool) -> None:
    """Slower, or back to normal: a dismissed slow mode is normal speed, not a slower one."""
    adj = stored(parser, text)
    assert isinstance(adj, Speed), text
    assert (adj.scale < 1.0) is slower, (text, adj)
    assert adj.near == "basket"


def test_faster_than_normal_is_refused(parser: EmbeddedParser) -> None:
    c = parse(parser, "speed everything up, double speed")
    assert c.kind is CorrectionKind.not_understood, c.entries
    assert "normal speed at most" in c.message


@pytest.mark.parametrize(
    ("text", "first"),
    [
        ("lead with the banana", True),
        ("the banana should be the opener", True),
        ("wrap up with the banana", False),
        ("the banana is the closer", False),
    ],
)
def test_an_order_said_as_opening_or_closing(
    parser: EmbeddedParser, text: str, first: bool
) -> None:
    adj = stored(parser, text)
    assert isinstance(adj, Priority), text
    assert (adj.rank == 0) is first, (text, adj)


@pytest.mark.parametrize(
    ("text", "deeper"),
    [
        ("take more of the banana between the fingers", True),
        ("you're only catching the edge of the banana, get a fuller bite", True),
        ("just the top of the banana is enough, don't grab so much of it", False),
    ],
)
def test_how_much_of_the_object_is_a_depth(parser: EmbeddedParser, text: str, deeper: bool) -> None:
    adj = stored(parser, text)
    assert isinstance(adj, DepthOffset), text
    assert (adj.offset_m > 0) is deeper, (text, adj)


def test_what_it_has_is_its_look(parser: EmbeddedParser) -> None:
    unseen = CTX.model_copy(update={"reasons": ["the avocado was not found in the image"]})
    c = parser.parse(ParseRequest(utterance="it has dark bumpy skin", context=unseen))
    assert c.kind is CorrectionKind.persistent, c.message
    (entry,) = c.entries
    assert entry.trigger.objects == ["avocado"]
    assert isinstance(entry.correction, SegmentationPrompt)
    assert "bumpy" in entry.correction.prompt


@pytest.mark.parametrize(
    ("text", "way"),
    [
        ("majority inside is plenty", Containment.partly),
        ("you failed that for nothing, it's basically in", Containment.partly),
        ("mostly in is still out as far as I'm concerned", Containment.fully),
    ],
)
def test_containment_said_by_proportion_or_verdict(
    parser: EmbeddedParser, text: str, way: Containment
) -> None:
    adj = stored(parser, text)
    assert isinstance(adj, CriterionEdit), text
    assert adj.containment is way, (text, adj)


def test_a_slip_that_reads_as_a_stem_and_suffix_is_the_key_word() -> None:
    """ "manualy" is "manual" + "y" to a suffix rule, but one letter short of "manually"."""
    speller = Speller(["manually"], english=frozenset({"manual", "sorted", "it"}))
    assert speller.correct("sorted it manualy") == "sorted it manually"
    assert speller.correct("the manual way") == "the manual way"


@pytest.mark.parametrize(
    ("text", "arm"),
    [
        ("the right side should handle the banana", Arm.right),
        ("let the arm on the right do the banana", Arm.right),
        ("bananas go to the right-hand arm from now on", Arm.right),
        ("take the banana away from the right arm", Arm.left),
        ("the right arm keeps fumbling the banana, it's not its job anymore", Arm.left),
    ],
)
def test_an_arm_said_by_side_or_taken_away(parser: EmbeddedParser, text: str, arm: Arm) -> None:
    adj = stored(parser, text)
    assert adj == ArmChoice(arm=arm), text


def test_how_objects_lie_after_a_reset_is_a_reset_note(parser: EmbeddedParser) -> None:
    adj = stored(
        parser, "after the reset the chili should be lying flat, not propped on the pepper"
    )
    assert isinstance(adj, CriterionEdit)
    assert adj.phase == "reset"
    assert adj.note
    assert adj.reset_mode is None


def test_touching_the_inside_is_enough_relaxes(parser: EmbeddedParser) -> None:
    adj = stored(parser, "just check whether it's touching the inside of the basket")
    assert isinstance(adj, CriterionEdit)
    assert adj.containment is Containment.partly
    assert not adj.note
