"""The correction parsers and Corrective Memory: intents and slots, the LLM backend against a
real local chat server, the Markdown store's edits, errors and concurrency, and round
application of entries and one-shot fixes."""

from __future__ import annotations

import json
import multiprocessing
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
import yaml
from pydantic import ValidationError

from schemas.criteria import (
    CollectionCriterion,
    Containment,
    ResetCriterion,
    ResetMode,
    render_prompt,
)
from schemas.manipulation import PickPlaceTask
from schemas.memory import (
    ArmChoice,
    ArmChoiceOnce,
    Correction,
    CorrectionContext,
    CorrectionKind,
    CriterionEdit,
    DepthOffset,
    DepthOffsetOnce,
    Grip,
    NewEntry,
    Nudge,
    ParseRequest,
    Priority,
    RetryLimit,
    SegmentationPrompt,
    Skip,
    Trigger,
)
from schemas.run import PhaseKind, Plan
from schemas.sim import Arm
from schemas.workspace import GUARDS
from services.correction.bounds import check_bounds, refusal
from services.correction.llm import LLMFailed, LLMParser
from services.correction.parser import EmbeddedParser, extract_length_m
from services.memory.store import CorrectiveMemory
from tests.chat_server import ChatServer, chat_server
from tests.conftest import REPO
from z2s.plan_memory import Round, apply_memory

pytestmark = pytest.mark.unit

CTX = CorrectionContext(
    objects=["banana", "plate", "chili", "carambola", "grape", "pepper"], containers=["basket"]
)


@pytest.fixture(scope="module")
def parser() -> EmbeddedParser:
    return EmbeddedParser()


def parse(p: EmbeddedParser, text: str):  # type: ignore[no-untyped-def]
    return p.parse(ParseRequest(utterance=text, context=CTX))


@pytest.mark.parametrize("held_out", ["held_out_phrasings.yaml", "held_out_phrasings_v2.yaml"])
def test_intent_accuracy_on_held_out_phrasings(parser: EmbeddedParser, held_out: str) -> None:
    data = yaml.safe_load((REPO / "tests" / "data" / held_out).read_text())
    total = correct = 0
    for intent, phrasings in data.items():
        assert len(phrasings) >= 2
        for x in phrasings:
            c = parse(parser, x)
            got = "not_understood" if c.kind is CorrectionKind.not_understood else c.intent
            total += 1
            correct += got == intent
    assert correct / total >= 0.9, f"{correct}/{total}"


@pytest.mark.parametrize(
    ("text", "check"),
    [
        (
            "an object counts as inside if any part of it is inside",
            lambda c: c.entries[0].correction == CriterionEdit(containment=Containment.partly),
        ),
        (
            "it is fine if the fruit only partly sits in the basket",
            lambda c: c.entries[0].correction.containment is Containment.partly,
        ),
        (
            "partial containment counts as success",
            lambda c: c.entries[0].group == "verification_prompts",
        ),
        (
            "the reset does not need to restore the exact positions",
            lambda c: c.entries[0].correction.reset_mode is ResetMode.all_outside,
        ),
        (
            "reset is fine when at least one object is out of the basket",
            lambda c: c.entries[0].correction.reset_mode is ResetMode.any_outside,
        ),
        (
            "the carambola is the yellow star fruit",
            lambda c: (
                (c.entries[0].trigger.objects, c.entries[0].correction)
                == (["carambola"], SegmentationPrompt(prompt="yellow star fruit"))
            ),
        ),
        (
            "for flat, low objects grasp one centimeter lower",
            lambda c: (
                (c.entries[0].trigger.attributes, c.entries[0].correction.offset_m)
                == (["flat", "low"], pytest.approx(0.01))
            ),
        ),
        (
            "go 8 mm deeper on the chili",
            lambda c: (
                (c.entries[0].trigger.objects, c.entries[0].correction.offset_m)
                == (["chili"], pytest.approx(0.008))
            ),
        ),
        (
            "soft objects need a firmer grasp",
            lambda c: (
                (c.entries[0].trigger.attributes, c.entries[0].correction)
                == (["soft"], Grip(grip="firm"))
            ),
        ),
        (
            "use the left arm for objects near the basket",
            lambda c: (
                (c.entries[0].trigger.near, c.entries[0].correction)
                == ("basket", ArmChoice(arm=Arm.left))
            ),
        ),
        (
            "skip the plate",
            lambda c: (
                (c.entries[0].trigger.objects, c.entries[0].correction) == (["plate"], Skip())
            ),
        ),
        ("pick the grape last", lambda c: c.entries[0].correction == Priority(rank=99)),
        (
            "retry up to five times before asking me",
            lambda c: c.entries[0].correction == RetryLimit(limit=5),
        ),
        (
            "nudge it 2 cm to the left this time",
            lambda c: c.kind is CorrectionKind.one_shot and c.one_shot[0] == Nudge(dy_m=0.02),
        ),
        ("I reset the scene by hand", lambda c: c.one_shot[0].kind == "physical_reset"),
        (
            "this time grasp one centimeter deeper",
            lambda c: (
                c.kind is CorrectionKind.one_shot
                and isinstance(c.one_shot[0], DepthOffsetOnce)
                and c.one_shot[0].offset_m == 0.01
            ),
        ),
    ],
)
def test_slots(parser: EmbeddedParser, text: str, check) -> None:  # type: ignore[no-untyped-def]
    c = parse(parser, text)
    assert c.kind is not CorrectionKind.not_understood, c.message
    assert check(c), c


@pytest.mark.parametrize("text", ["what a lovely day", "bananas are my favourite", "hmm"])
def test_nonsense_is_not_understood(parser: EmbeddedParser, text: str) -> None:
    c = parse(parser, text)
    assert c.kind is CorrectionKind.not_understood
    assert not c.entries
    assert not c.one_shot


def test_out_of_range_numbers_are_refused_not_clipped(parser: EmbeddedParser) -> None:
    c = parse(parser, "grasp the plate 8 centimeters deeper")
    assert c.kind is CorrectionKind.not_understood
    assert "exceeds" in c.message
    assert parse(parser, "retry up to 50 times").kind is CorrectionKind.not_understood
    assert extract_length_m("half an inch") == pytest.approx(0.0127)


def test_a_repeated_correction_edits_the_existing_entry(
    parser: EmbeddedParser, tmp_path: Path
) -> None:
    mem = CorrectiveMemory(tmp_path / "m.md")
    first = parse(parser, "go 8 mm deeper on the chili")
    mem.change(first.entries, "go 8 mm deeper on the chili", [], [])
    again = parser.parse(
        ParseRequest(utterance="go 1 cm deeper on the chili", context=CTX, memory=mem.entries)
    )
    rec = mem.change(again.entries, "go 1 cm deeper on the chili", again.edits, [])
    assert rec.refined == [first_id := mem.entries[0].id]
    assert [e.id for e in mem.entries] == [first_id]
    assert mem.entries[0].correction == DepthOffset(offset_m=0.01)


@pytest.fixture(scope="module")
def server() -> Iterator[ChatServer]:
    with chat_server() as srv:
        yield srv


async def test_llm_valid_reply_is_used(server: ChatServer) -> None:
    reply = {
        "kind": "persistent",
        "entries": [
            {
                "group": "grasp_policies",
                "trigger": {"objects": ["plate"]},
                "correction": {"kind": "depth_offset", "offset_m": 0.01},
                "scope": "grasp phase",
            }
        ],
        "message": "ok",
    }
    server.script[:] = [json.dumps(reply)]
    n = len(server.requests)
    llm = LLMParser(server.url("script"), "test-llm")
    c = await llm.parse(ParseRequest(utterance="grasp the plate 1 cm lower"))
    await llm.aclose()
    assert c.kind is CorrectionKind.persistent
    assert c.entries[0].correction == DepthOffset(offset_m=0.01)
    body = server.requests[n]
    assert body["response_format"]["json_schema"]["name"] == "Correction"


async def test_llm_invalid_reply_is_reasked_once_then_fails(server: ChatServer) -> None:
    server.script[:] = ['{"kind": "maybe"}', "not json at all"]
    n = len(server.requests)
    llm = LLMParser(server.url("script"), "test-llm")
    with pytest.raises(LLMFailed, match="did not match the schema"):
        await llm.parse(ParseRequest(utterance="do something"))
    await llm.aclose()
    assert len(server.requests) - n == 2
    assert "does not match the schema" in server.requests[-1]["messages"][-1]["content"]


async def test_llm_timeout_fails(server: ChatServer) -> None:
    llm = LLMParser(server.url("slow"), "test-llm", timeout_s=0.5)
    with pytest.raises(LLMFailed, match="timed out"):
        await llm.parse(ParseRequest(utterance="grasp lower"))
    await llm.aclose()


async def test_a_failing_llm_falls_back_to_the_embedded_parser_never_a_guess(
    server: ChatServer,
) -> None:
    from schemas import endpoints as ep
    from services.bus.memory import MemoryNetwork
    from services.correction.config import CorrectionSettings
    from services.correction.service import CorrectionService

    server.script[:] = ['{"kind": "maybe"}', "still not a correction"]
    settings = CorrectionSettings(backend="llm", llm_base_url=server.url("script"))
    net = MemoryNetwork("llm-fallback")
    async with net.bus("correction") as bus, net.bus("orchestrator") as client:
        service = CorrectionService(bus, settings)
        await service.setup()
        c = await client.call(
            ep.PARSE, ParseRequest(utterance="go two centimeters deeper on the chili", context=CTX)
        )
        assert c.kind is CorrectionKind.persistent
        assert c.entries[0].correction == DepthOffset(offset_m=0.02)
        assert "read by the embedded parser" in c.message
        nonsense = await client.call(ep.PARSE, ParseRequest(utterance="what a lovely day"))
        assert nonsense.kind is CorrectionKind.not_understood
        assert service.llm is not None
        await service.llm.aclose()


def test_a_number_beyond_its_bound_is_refused_never_clipped() -> None:
    limit = GUARDS.depth_offset_abs_max_m  # the schema's bound is the workspace guard
    assert DepthOffset(offset_m=-limit).offset_m == -limit
    with pytest.raises(ValidationError) as deep:
        DepthOffset(offset_m=0.08)
    refused = refusal(deep.value)
    assert refused is not None
    assert refused.kind is CorrectionKind.not_understood
    assert refused.message == f"Refused: depth offset 0.080 m exceeds |offset| <= {limit} m."
    with pytest.raises(ValidationError) as far:
        Nudge(dy_m=-0.2)
    assert refusal(far.value) == Correction(
        kind=CorrectionKind.not_understood,
        message=f"Refused: a nudge of -0.200 m exceeds |nudge| <= {limit} m.",
    )
    # a reading built without validation (an edited copy) is held to the schema once more
    ok = Correction(
        kind=CorrectionKind.persistent,
        entries=[NewEntry(group="grasp_policies", correction=DepthOffset(offset_m=0.02))],
    )
    assert check_bounds(ok) is ok
    edited = ok.entries[0].model_copy(
        update={"correction": DepthOffset.model_construct(offset_m=0.2)}
    )
    bad = ok.model_copy(update={"entries": [edited]})
    assert check_bounds(bad).kind is CorrectionKind.not_understood
    assert check_bounds(bad).message.startswith("Refused: depth offset 0.200 m exceeds")


async def test_an_llm_reply_beyond_a_bound_is_refused_not_asked_again(server: ChatServer) -> None:
    def reply(offset_m: float) -> str:
        correction = {"kind": "depth_offset", "offset_m": offset_m}
        entry = {
            "group": "grasp_policies",
            "trigger": {"objects": ["plate"]},
            "correction": correction,
        }
        return json.dumps({"kind": "persistent", "entries": [entry], "message": "ok"})

    server.script[:] = [reply(0.08), reply(0.05)]  # asked again, it would clip
    n = len(server.requests)
    llm = LLMParser(server.url("script"), "test-llm")
    c = await llm.parse(ParseRequest(utterance="grasp the plate 8 cm deeper"))
    await llm.aclose()
    assert c.kind is CorrectionKind.not_understood
    assert c.message.startswith("Refused: depth offset 0.080 m exceeds")
    assert len(server.requests) - n == 1
    # the schema the model answers in has no limit to clip a number to
    assert "maximum" not in json.dumps(server.requests[n]["response_format"])


def test_a_hand_edited_depth_offset_beyond_the_guard_is_reported(tmp_path: Path) -> None:
    mem = CorrectiveMemory(tmp_path / "m.md")
    mem.change(
        [NewEntry(group="grasp_policies", correction=DepthOffset(offset_m=0.01))], "deeper", [], []
    )
    text = mem.path.read_text()
    mem.path.write_text(text.replace('"offset_m": 0.01', '"offset_m": 0.3'))
    assert mem.entries[0].correction == DepthOffset(offset_m=0.01)  # the last good one
    assert "less than or equal to 0.05" in (mem.error or "")


def test_hand_edit_is_picked_up_and_a_broken_one_reported_with_its_line(tmp_path: Path) -> None:
    mem = CorrectiveMemory(tmp_path / "m.md")
    mem.change(
        [
            NewEntry(
                group="object_priorities", trigger=Trigger(objects=["plate"]), correction=Skip()
            )
        ],
        "skip the plate",
        [],
        [],
    )
    text = (tmp_path / "m.md").read_text()
    (tmp_path / "m.md").write_text(text.replace("- active: true", "- active: false"))
    assert mem.query(None) == []  # switched off by hand
    assert mem.query(None, include_inactive=True)[0].source_utterance == "skip the plate"
    broken = text.replace('- correction: {"kind": "skip"}', "- correction: {oops")
    (tmp_path / "m.md").write_text(broken)
    line = broken.splitlines().index("- correction: {oops") + 1
    entries = mem.entries
    assert mem.error is not None
    assert f"line {line}" in mem.error
    assert len(entries) == 1  # the last good version stays in force
    assert not entries[0].active
    restarted = CorrectiveMemory(tmp_path / "m.md")  # a memory service started now
    assert f"line {line}" in (restarted.error or "")
    assert restarted.entries == entries  # ... keeps them in force too
    # new groups need no code change
    (tmp_path / "m.md").write_text(text.replace("## object_priorities", "## lighting_rules"))
    assert mem.entries[0].group == "lighting_rules"
    assert mem.error is None


def _writer(path: str, i: int) -> None:
    mem = CorrectiveMemory(Path(path))
    for j in range(10):
        mem.change(
            [
                NewEntry(
                    group="object_priorities",
                    trigger=Trigger(objects=["plate"]),
                    correction=Priority(rank=i * 100 + j),
                )
            ],
            f"writer {i} #{j}",
            [],
            [],
        )


def test_concurrent_writers_lose_nothing(tmp_path: Path) -> None:
    path = tmp_path / "m.md"
    CorrectiveMemory(path)
    ctx = multiprocessing.get_context("spawn")
    procs = [ctx.Process(target=_writer, args=(str(path), i)) for i in range(4)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(60)
        assert p.exitcode == 0
    entries = CorrectiveMemory(path).entries
    assert len(entries) == 40
    assert len(path.with_name("m.md.history.jsonl").read_text().splitlines()) == 41


def _plan() -> Plan:
    T = {a: np.eye(4) for a in ("left", "right")}
    T["left"][1, 3], T["right"][1, 3] = 0.3, -0.3
    tasks = [
        PickPlaceTask(text_prompt=o, object=o, arm=Arm.left, x_place_m=0.3, y_place_m=-0.3)
        for o in ("banana", "plate", "carambola")
    ]
    cc = CollectionCriterion(objects=["banana", "plate", "carambola"], container="basket")
    rc = ResetCriterion(
        objects=["banana", "plate", "carambola"],
        container="basket",
        original_xy_m={"banana": (0.3, 0.25), "plate": (0.35, 0.1), "carambola": (0.2, -0.3)},
    )
    return Plan(
        instruction="tidy",
        scene="basket",
        objects=cc.objects,
        containers=["basket"],
        collection=tasks,
        collection_criterion=cc,
        reset=tasks,
        reset_criterion=rc,
        container_xy_m={"basket": (0.3, 0.0)},
        arm_bases={k: v.tolist() for k, v in T.items()},
    )


def test_round_applies_memory_and_a_one_shot_only_where_given(tmp_path: Path) -> None:
    plan = _plan()
    mem = CorrectiveMemory(tmp_path / "m.md")
    mem.change(
        [
            NewEntry(
                group="verification_prompts",
                trigger=Trigger(phase="collect"),
                correction=CriterionEdit(containment=Containment.partly),
            ),
            NewEntry(
                group="segmentation_prompts",
                trigger=Trigger(objects=["carambola"]),
                correction=SegmentationPrompt(prompt="yellow star fruit"),
            ),
            NewEntry(
                group="grasp_policies",
                trigger=Trigger(attributes=["flat", "low"]),
                correction=DepthOffset(offset_m=0.01),
            ),
            NewEntry(
                group="object_priorities", trigger=Trigger(objects=["banana"]), correction=Skip()
            ),
            NewEntry(
                group="arm_selection",
                trigger=Trigger(objects=["carambola"]),
                correction=ArmChoice(arm=Arm.right),
            ),
            NewEntry(group="retry_limits", correction=RetryLimit(limit=5)),
        ],
        "test",
        [],
        [],
    )
    nudge = Nudge(dy_m=0.02, objects=["plate"])
    r1 = apply_memory(
        plan,
        PhaseKind.collect,
        plan.collection_criterion,
        plan.reset_criterion,
        mem.entries,
        [nudge],
    )
    by = {t.object: t for t in r1.tasks}
    assert "banana" not in by
    assert "banana" not in r1.collection.objects
    assert by["carambola"].text_prompt == "yellow star fruit"
    assert by["carambola"].arm is Arm.right
    # the basket centre, re-expressed in the right arm's base frame
    assert (by["carambola"].x_place_m, by["carambola"].y_place_m) == pytest.approx((0.3, 0.3))
    assert by["plate"].depth_offset_m == pytest.approx(0.01)
    assert by["plate"].nudge_xy_m == (0.0, 0.02)
    assert r1.collection.containment is Containment.partly
    assert r1.retry_limit == 5
    assert len(r1.applied) == 6
    r2 = apply_memory(
        plan, PhaseKind.collect, plan.collection_criterion, plan.reset_criterion, mem.entries, []
    )
    assert {t.object: t for t in r2.tasks}["plate"].nudge_xy_m == (0.0, 0.0)


def _two_object_plan() -> Plan:
    """The banana and the pepper, to go into the basket."""
    plan = _plan()
    objects = ["banana", "pepper"]
    tasks = [
        t.model_copy(update={"object": o, "text_prompt": o})
        for t, o in zip(plan.collection, objects, strict=False)
    ]
    start = {"banana": (0.3, 0.25), "pepper": (0.35, 0.1)}
    return plan.model_copy(
        update={
            "objects": objects,
            "collection": tasks,
            "reset": tasks,
            "collection_criterion": CollectionCriterion(objects=objects, container="basket"),
            "reset_criterion": ResetCriterion(
                objects=objects, container="basket", original_xy_m=start
            ),
        }
    )


def test_a_one_shot_fix_for_one_object_leaves_the_others_alone() -> None:
    """ "Just this once go a centimetre deeper on the pepper, and use the other arm for it":
    the banana's grasp and arm are as planned."""
    plan = _two_object_plan()
    arm_of = {t.object: t.arm for t in plan.collection}
    other = Arm.right if arm_of["pepper"] is Arm.left else Arm.left
    fixes = [
        DepthOffsetOnce(offset_m=0.01, objects=["pepper"]),
        ArmChoiceOnce(arm=other, objects=["pepper"]),
    ]
    r = apply_memory(
        plan, PhaseKind.collect, plan.collection_criterion, plan.reset_criterion, [], fixes
    )
    by = {t.object: t for t in r.tasks}
    assert by["pepper"].depth_offset_m == pytest.approx(0.01)
    assert by["pepper"].arm is other
    assert by["banana"].depth_offset_m == pytest.approx(0.0)
    assert by["banana"].arm is arm_of["banana"]
    everyone = apply_memory(
        plan,
        PhaseKind.collect,
        plan.collection_criterion,
        plan.reset_criterion,
        [],
        [DepthOffsetOnce(offset_m=0.01)],
    )
    assert all(t.depth_offset_m == pytest.approx(0.01) for t in everyone.tasks)


def _criteria_round(plan: Plan, mem: CorrectiveMemory) -> Round:
    return apply_memory(
        plan, PhaseKind.collect, plan.collection_criterion, plan.reset_criterion, mem.entries
    )


def _store(tmp_path: Path, *rules: tuple[Trigger, CriterionEdit]) -> CorrectiveMemory:
    mem = CorrectiveMemory(tmp_path / "corrective_memory.md")
    new = [NewEntry(group="verification_prompts", trigger=t, correction=c) for t, c in rules]
    mem.change(new, "test", [], [])
    return mem


def test_a_containment_rule_for_one_object_relaxes_that_object_only(tmp_path: Path) -> None:
    # "the pepper may hang over the edge"
    mem = _store(
        tmp_path,
        (
            Trigger(objects=["pepper"], phase="collect"),
            CriterionEdit(containment=Containment.partly),
        ),
    )
    rnd = _criteria_round(_two_object_plan(), mem)
    assert rnd.collection.containment_of("pepper") is Containment.partly
    assert rnd.collection.containment_of("banana") is Containment.fully
    assert rnd.applied == [mem.entries[0].id]
    # the operator reading the memory file sees which object the rule is for
    (line,) = [ln for ln in mem.path.read_text().splitlines() if ln.startswith("- trigger:")]
    assert '"objects": ["pepper"]' in line


def test_a_containment_rule_by_attributes_relaxes_the_objects_that_have_them(
    tmp_path: Path,
) -> None:
    # "tall things may stick out": the pepper is tall, the banana is not
    mem = _store(
        tmp_path, (Trigger(attributes=["tall"]), CriterionEdit(containment=Containment.partly))
    )
    rnd = _criteria_round(_two_object_plan(), mem)
    assert rnd.collection.containment_of("pepper") is Containment.partly
    assert rnd.collection.containment_of("banana") is Containment.fully


def test_a_containment_rule_for_an_object_the_run_lacks_changes_nothing(tmp_path: Path) -> None:
    mem = _store(
        tmp_path, (Trigger(objects=["plate"]), CriterionEdit(containment=Containment.partly))
    )
    rnd = _criteria_round(_two_object_plan(), mem)
    assert rnd.collection == _two_object_plan().collection_criterion
    assert rnd.applied == []


def test_the_later_containment_rule_wins_for_the_objects_it_covers(tmp_path: Path) -> None:
    pepper_partly = (Trigger(objects=["pepper"]), CriterionEdit(containment=Containment.partly))
    all_fully = (Trigger(phase="collect"), CriterionEdit(containment=Containment.fully))
    rnd = _criteria_round(_two_object_plan(), _store(tmp_path / "a", pepper_partly, all_fully))
    assert rnd.collection.containment_of("pepper") is Containment.fully
    all_partly = (Trigger(phase="collect"), CriterionEdit(containment=Containment.partly))
    banana_fully = (Trigger(objects=["banana"]), CriterionEdit(containment=Containment.fully))
    rnd = _criteria_round(_two_object_plan(), _store(tmp_path / "b", all_partly, banana_fully))
    assert rnd.collection.containment_of("pepper") is Containment.partly
    assert rnd.collection.containment_of("banana") is Containment.fully


def test_reset_rules_set_the_reset_criterion_only(tmp_path: Path) -> None:
    mem = _store(
        tmp_path,
        (Trigger(phase="reset"), CriterionEdit(phase="reset", reset_mode=ResetMode.any_outside)),
        (Trigger(phase="reset"), CriterionEdit(phase="reset", note="the pepper lies on its side")),
    )
    plan = _two_object_plan()
    rnd = apply_memory(
        plan, PhaseKind.reset, plan.collection_criterion, plan.reset_criterion, mem.entries
    )
    assert rnd.reset.mode is ResetMode.any_outside
    assert rnd.reset.notes == ["the pepper lies on its side"]
    assert rnd.collection == plan.collection_criterion
    assert "at least one of the banana and the pepper out of the basket" in render_prompt(rnd.reset)
