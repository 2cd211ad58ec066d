"""No sentence is stored as a rule that says its opposite: containment polarity, the sentences
operators were seen typing, contradiction replacement in Corrective Memory, compound sentences."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import yaml

from schemas.criteria import CollectionCriterion, Containment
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
    SettleTime,
    Skip,
)
from schemas.run import PhaseKind
from schemas.sim import Arm, GroundTruth, ObjectState
from services.correction.parser import EmbeddedParser
from services.correction.polarity import containment_polarity, depth_polarity, grip_polarity
from services.memory.store import CorrectiveMemory
from services.verification.judge import judge
from tests.conftest import REPO
from z2s.embedded_planner import Observation, embedded_plan
from z2s.plan_memory import apply_memory

pytestmark = pytest.mark.unit

CTX = CorrectionContext(
    phase="collect",
    objects=["banana", "avocado", "plate", "chili"],
    containers=["basket"],
    reasons=["The banana is only partly inside the basket."],
)
DATA = REPO / "tests" / "data"


@pytest.fixture(scope="module")
def parser() -> EmbeddedParser:
    return EmbeddedParser()


def parse(p: EmbeddedParser, text: str, memory: CorrectiveMemory | None = None) -> Correction:
    entries = memory.entries if memory is not None else []
    return p.parse(ParseRequest(utterance=text, context=CTX, memory=entries))


def containment(c: Correction) -> Containment | None:
    assert c.kind is CorrectionKind.persistent, c.message
    adj = c.entries[0].correction
    assert isinstance(adj, CriterionEdit), adj
    return adj.containment


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("partly inside is fine", Containment.partly),
        (
            "a fruit that sticks out over the rim a little still counts as in the basket",
            Containment.partly,
        ),
        ("it's NOT ok if the banana sticks out", Containment.fully),
        ("don't be so strict about the banana", Containment.partly),
        ("the objects must be completely inside the basket", Containment.fully),
        ("partly inside is not good enough", Containment.fully),
    ],
    ids=["fine", "still-counts", "not-ok", "not-so-strict", "must", "not-good-enough"],
)
def test_the_sentences_operators_typed_store_what_they_meant(
    parser: EmbeddedParser, text: str, want: Containment
) -> None:
    assert containment(parse(parser, text)) is want


@pytest.mark.parametrize(
    "text",
    [
        "also make sure the banana is not resting on top of the avocado",
        "the plate has to end up face down",
    ],
    ids=["not-on-top", "face-down"],
)
def test_a_requirement_outside_the_structured_fields_is_never_a_wrong_rule(
    parser: EmbeddedParser, text: str
) -> None:
    c = parse(parser, text)
    wrong = [e for e in c.entries if isinstance(e.correction, Grip | Skip | DepthOffset)]
    assert not wrong, f"{text!r} stored as {[e.correction for e in c.entries]}"
    # it becomes a note on the collection check, in the operator's words
    assert c.intent == "verification_note"
    (entry,) = c.entries
    assert entry.group == "verification_prompts"
    assert isinstance(entry.correction, CriterionEdit)
    assert entry.correction.note is not None
    assert entry.correction.note.lower() in text.lower()


def test_the_embedded_judge_cannot_pass_a_note_it_cannot_check() -> None:

    inside = ObjectState(
        name="plate",
        position_m=(0.3, 0.0, 0.02),
        quat_wxyz=(1.0, 0.0, 0.0, 0.0),
        on_table=False,
        container="basket",
        fraction_inside=1.0,
    )
    truth = GroundTruth(sim_time_s=1.0, objects=[inside], containers=[])
    plain = CollectionCriterion(objects=["plate"], container="basket")
    assert judge(plain, truth, 0).startswith("YES")
    noted = plain.model_copy(update={"notes": ["The plate has to end up face down"]})
    reply = judge(noted, truth, 0)
    assert reply.startswith("I cannot tell")
    assert "face down" in reply


def test_a_sentence_that_points_both_ways_is_read_back_not_stored(parser: EmbeddedParser) -> None:
    c = parse(parser, "it's fine when it's partly in, but it must be fully inside")
    assert c.kind is CorrectionKind.not_understood
    assert not c.entries
    assert "partly inside" in c.message
    assert "entirely inside" in c.message


@pytest.mark.parametrize(
    "name", ["polarity_phrasings.yaml", "polarity_phrasings_v2.yaml", "polarity_phrasings_v3.yaml"]
)
def test_no_polarity_inversion_on_the_polarity_sets(name: str) -> None:
    data: dict[str, list[str]] = yaml.safe_load((DATA / name).read_text())
    inverted = [
        (want, text)
        for want, texts in data.items()
        for text in texts
        if want != "unsure" and containment_polarity(text) not in (want, None)
    ]
    assert not inverted


def test_a_contradicting_rule_replaces_the_active_one(
    parser: EmbeddedParser, tmp_path: Path
) -> None:
    mem = CorrectiveMemory(tmp_path / "m.md")
    first = parse(parser, "partly inside is fine")
    mem.change(first.entries, "partly inside is fine", first.edits, [])
    second = parse(parser, "it's NOT ok if the banana sticks out", mem)
    rec = mem.change(second.entries, "it's NOT ok if the banana sticks out", second.edits, [])
    assert rec.replaced == [mem.entries[0].id]  # the memory's reply names the rule replaced
    active = [e for e in mem.entries if e.active]
    assert len(active) == 1
    assert isinstance(active[0].correction, CriterionEdit)
    assert active[0].correction.containment is Containment.fully
    inactive = [e for e in mem.entries if not e.active]
    assert [e.source_utterance for e in inactive] == ["partly inside is fine"]  # the audit trail


def test_a_refinement_still_edits_in_place(parser: EmbeddedParser, tmp_path: Path) -> None:
    mem = CorrectiveMemory(tmp_path / "m.md")
    for text in ("go 8 mm deeper on the chili", "go 1 cm deeper on the chili"):
        c = parse(parser, text, mem)
        mem.change(c.entries, text, c.edits, [])
    (only,) = mem.entries
    assert isinstance(only.correction, DepthOffset)
    assert only.correction.offset_m == pytest.approx(0.01)
    higher = parse(parser, "grasp the chili 5 mm higher", mem)  # the opposite direction
    mem.change(higher.entries, "grasp the chili 5 mm higher", higher.edits, [])
    assert [e.active for e in mem.entries] == [False, True]
    assert isinstance(mem.entries[1].correction, DepthOffset)
    assert mem.entries[1].correction.offset_m < 0


def test_a_compound_sentence_gives_one_entry_per_correction(parser: EmbeddedParser) -> None:
    c = parse(parser, "grasp the chili 2 cm deeper, and the plate 1 cm deeper too")
    assert c.kind is CorrectionKind.persistent
    got = {
        tuple(e.trigger.objects): e.correction.offset_m
        for e in c.entries
        if isinstance(e.correction, DepthOffset)
    }
    assert got == {("chili",): pytest.approx(0.02), ("plate",): pytest.approx(0.01)}


ALERT = CorrectionContext(
    phase="collect",
    objects=["banana", "pepper", "plate"],
    containers=["basket"],
    reasons=["The pepper is not inside the basket.", "The pepper is not inside the basket."],
    arms={"banana": Arm.left, "pepper": Arm.right, "plate": Arm.left},
)


def _answer(p: EmbeddedParser, text: str) -> Correction:
    return p.parse(ParseRequest(utterance=text, context=ALERT))


def test_the_other_arm_is_the_one_the_alerts_task_did_not_use(parser: EmbeddedParser) -> None:
    c = _answer(parser, "use the other arm for it")
    assert c.kind is CorrectionKind.persistent, c.message
    (entry,) = c.entries
    assert entry.trigger.objects == ["pepper"]
    assert isinstance(entry.correction, ArmChoice)
    assert entry.correction.arm is Arm.left


@pytest.mark.parametrize(
    ("text", "kind"),
    [("skip it", Skip), ("hold that one more firmly", Grip), ("grasp it 1 cm deeper", DepthOffset)],
    ids=["skip-it", "that-one", "deeper-it"],
)
def test_it_and_that_one_are_the_object_the_alert_is_about(
    parser: EmbeddedParser, text: str, kind: type
) -> None:
    c = _answer(parser, text)
    assert c.kind is CorrectionKind.persistent, c.message
    (entry,) = c.entries
    assert entry.trigger.objects == ["pepper"]
    assert isinstance(entry.correction, kind)


def test_it_with_two_objects_in_the_alert_is_asked_not_guessed(parser: EmbeddedParser) -> None:
    two = ALERT.model_copy(update={"reasons": ["The pepper is outside; the plate is outside."]})
    c = parser.parse(ParseRequest(utterance="skip it", context=two))
    assert c.kind is CorrectionKind.not_understood
    assert not c.entries


def test_an_unsure_reading_is_read_back_not_stored(parser: EmbeddedParser) -> None:
    text = "hold the banana more firmly"
    _, conf = parser.classify(text)
    unsure = EmbeddedParser(encoder=parser.encode, threshold=conf + 0.02)  # just out of reach
    c = unsure.parse(ParseRequest(utterance=text, context=CTX))
    assert c.kind is CorrectionKind.read_back
    assert c.message.startswith("Did you mean: firmer grasp for")
    assert "yes, no, or rephrase" in c.message
    assert isinstance(c.entries[0].correction, Grip)  # the reading, held until a "yes"
    far = EmbeddedParser(encoder=parser.encode, threshold=conf + 0.3)
    assert (
        far.parse(ParseRequest(utterance=text, context=CTX)).kind is CorrectionKind.not_understood
    )


def test_wait_before_the_check_is_a_settle_time_rule_the_round_applies(
    parser: EmbeddedParser,
) -> None:

    c = parse(parser, "wait 2 seconds after releasing before you check")
    assert c.kind is CorrectionKind.persistent, c.message
    (entry,) = c.entries
    assert entry.correction == SettleTime(seconds=2.0)
    assert entry.trigger.phase == "collect"
    too_long = parse(parser, "wait 30 seconds before you check")
    assert too_long.kind is CorrectionKind.not_understood
    assert "outside 0..10 s" in too_long.message

    T = {}
    for arm, y in ((Arm.left, 0.3), (Arm.right, -0.3)):
        m = np.eye(4)
        m[:3, 3] = (0, y, 0.15)
        T[arm] = m
    obs = Observation("basket", ["banana"], {"banana": (0.3, 0.2)}, {"basket": (0.3, 0.0)}, T)
    plan = embedded_plan("tidy", obs)
    stored = MemoryEntry(
        id="m-1",
        group=entry.group,
        trigger=entry.trigger,
        correction=entry.correction,
        scope=entry.scope,
        source_utterance="wait 2 seconds after releasing before you check",
        created="2026-12-15T00:00:00Z",
        active=True,
    )
    args = (plan.collection_criterion, plan.reset_criterion, [stored])
    assert apply_memory(plan, PhaseKind.collect, *args).settle_s == 2.0
    assert apply_memory(plan, PhaseKind.collect, *args[:2], []).settle_s is None
    assert apply_memory(plan, PhaseKind.reset, *args).settle_s is None  # the collect check only


@pytest.mark.parametrize(
    ("read", "text", "want"),
    [
        (grip_polarity, "you're not squeezing the pepper enough", "firm"),  # too little
        (grip_polarity, "the grip is too soft on the pepper", "firm"),
        (grip_polarity, "less gentle with the gourd", "firm"),
        (grip_polarity, "less firm on the grapes", "gentle"),
        (grip_polarity, "the pepper could be held more loosely", "gentle"),  # a directive
        (grip_polarity, "you barely hold the banana", "firm"),
        (depth_polarity, "the grasp is way below where it should be", "higher"),
        (depth_polarity, "you are above the banana when you close", "deeper"),
        (depth_polarity, "go less high on the gourd", "deeper"),
        (depth_polarity, "the grasp should be a little less low on the plate", "higher"),
        (depth_polarity, "you grab the avocado way too high up", "deeper"),
        (containment_polarity, "failing it for sticking out is wrong", "relax"),
        (containment_polarity, "i never said it had to be fully inside", "relax"),
        (containment_polarity, "it can't stick out at all", "tighten"),
        (containment_polarity, "you shouldn't be this strict", "relax"),
        (containment_polarity, "you're not strict enough", "tighten"),
        (containment_polarity, "don't be so lenient", "tighten"),
        (containment_polarity, "strictly inside only", "tighten"),
        # the robot's verdict, disputed: the opposite of the verdict word
        (containment_polarity, "you passed that but half of it was hanging out", "tighten"),
        (containment_polarity, "it approved the banana but the end was outside", "tighten"),
        (containment_polarity, "you failed the banana but only the tip was out", "relax"),
        (
            containment_polarity,
            "you keep failing the banana even though it's basically in",
            "relax",
        ),
        (containment_polarity, "you keep passing objects that are half outside", "tighten"),
        (depth_polarity, "the gripper keeps closing on the very top of the gourd", "deeper"),
        # the object's nature or an analogy says the grip
        (grip_polarity, "the avocado is fragile, treat it like an egg", "gentle"),
        (grip_polarity, "handle the avocado as if it were made of glass", "gentle"),
        (grip_polarity, "you need a proper grip on the gourd", "firm"),
        (grip_polarity, "don't be heavy-handed with the plate", "gentle"),
        # the force turned up or down, and squeezed too much
        (grip_polarity, "increase the clamping force on the chili", "firm"),
        (grip_polarity, "lower the grip strength for the banana", "gentle"),
        (grip_polarity, "less grip on the banana", "gentle"),
        (grip_polarity, "looser for the grapes", "gentle"),  # a directive; "it's loose": firmer
        (grip_polarity, "the banana gets pinched too much", "gentle"),
        (depth_polarity, "lower the grip strength for the banana", None),
        (grip_polarity, "drop the avocado, we don't need it", None),  # a skip, no harm
        # the least asked, and the rule's subject: no obligation, no permission
        (containment_polarity, "it only has to be resting in the basket, not fully in", "relax"),
        (containment_polarity, "be stricter about what counts as in the basket", "tighten"),
        # in a second language: literal words for strength, amount and part
        (grip_polarity, "the star fruit you must take with more strength", "firm"),
        (grip_polarity, "grapes need to take with less strength", "gentle"),
        (depth_polarity, "the banana you take too much down, take more up", "higher"),
        (containment_polarity, "also when one part is outside, for me it is inside", "relax"),
        # "only" restricting what passes, not a small amount
        (containment_polarity, "only objects entirely within the basket are a success", "tighten"),
        (containment_polarity, "a fruit only partially in the basket is still a success", "relax"),
        (containment_polarity, "if only a bit is outside it is fine", "relax"),
    ],
)
def test_a_sense_said_by_degree_place_or_about_the_rule_is_kept(
    read: Callable[[str], str | None], text: str, want: str
) -> None:
    assert read(text) == want
