"""Verdict parsing, the scene judge's reading of criteria, prompts, and the VLM client against a
real local chat-completions server."""

from __future__ import annotations

import base64
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from schemas.criteria import (
    ANSWER_INSTRUCTION,
    CollectionCriterion,
    Containment,
    ResetCriterion,
    ResetMode,
    render_prompt,
)
from schemas.journal import JournalEntry
from schemas.run import RunCreate
from schemas.sim import Arm, GroundTruth, ObjectState
from schemas.verification import VerdictValue
from services.recording.rejudge import final_criterion, override
from services.verification.judge import judge
from services.verification.verdict import PREAMBLE, parse_verdict
from services.verification.vlm import VLMClient
from tests.chat_server import ChatServer, chat_server
from z2s.embedded_planner import Observation, embedded_plan
from z2s.journal import Journal, parse_entry

pytestmark = pytest.mark.unit


def _add(journal: Journal, kind: str, **data: Any) -> JournalEntry:
    """Journal one entry given in its JSON form."""
    return journal.append(parse_entry({"kind": kind, **data}))


@pytest.mark.parametrize(
    ("reply", "verdict"),
    [
        ("YES. All inside.", VerdictValue.yes),
        ("**Yes** - the banana is in.", VerdictValue.yes),
        ("no, the pepper is outside", VerdictValue.no),
        ('"NO." It fell.', VerdictValue.no),
        ("Maybe; the view is blocked.", VerdictValue.unknown),
        ("Yesterday the banana was here.", VerdictValue.unknown),
        ("", VerdictValue.unknown),
        ("The answer is YES.", VerdictValue.unknown),
    ],
    ids=[
        "yes",
        "markdown-yes",
        "lower-no",
        "quoted-no",
        "hedge",
        "yes-prefix-word",
        "empty",
        "late-yes",
    ],
)
def test_verdict_must_come_first(reply: str, verdict: VerdictValue) -> None:
    assert parse_verdict(reply)[0] is verdict


def _truth(**fractions: float) -> GroundTruth:
    objs = [
        ObjectState(
            name=n,
            position_m=(0.3, 0.0, 0.03),
            quat_wxyz=(1, 0, 0, 0),
            on_table=f == 0,
            container="basket" if f > 0 else None,
            fraction_inside=f,
        )
        for n, f in fractions.items()
    ]
    return GroundTruth(sim_time_s=1.0, objects=objs, containers=[])


def test_fully_inside_rejects_half_in_and_partly_accepts_it() -> None:
    truth = _truth(banana=1.0, pepper=0.5)
    strict = CollectionCriterion(objects=["banana", "pepper"], container="basket")
    relaxed = strict.model_copy(update={"containment": Containment.partly})
    assert judge(strict, truth, seed=0).startswith("NO. The pepper is only partly inside")
    assert judge(relaxed, truth, seed=0).startswith("YES")


def test_object_outside_fails_both_criteria() -> None:
    truth = _truth(banana=1.0, pepper=0.0)
    for c in Containment:
        crit = CollectionCriterion(objects=["banana", "pepper"], container="basket", containment=c)
        assert parse_verdict(judge(crit, truth, seed=1))[0] is VerdictValue.no


def test_borderline_containment_is_ambiguous_across_seeds() -> None:
    truth = _truth(banana=0.96)
    strict = CollectionCriterion(objects=["banana"], container="basket")
    verdicts = {parse_verdict(judge(strict, truth, seed=s))[0] for s in range(40)}
    assert verdicts == {VerdictValue.yes, VerdictValue.no}


def test_reset_modes() -> None:
    out = _truth(banana=0.0, pepper=0.0)
    exact = ResetCriterion(
        objects=["banana", "pepper"],
        container="basket",
        original_xy_m={"banana": (0.2, 0.1), "pepper": (0.3, 0.0)},
    )
    assert judge(exact, out, 0).startswith("NO. The banana is")  # 0.1 m away from its start
    loose = exact.model_copy(update={"mode": ResetMode.all_outside})
    assert judge(loose, out, 0).startswith("YES")
    one_in = _truth(banana=1.0, pepper=0.0)
    assert judge(loose, one_in, 0).startswith("NO")
    assert judge(exact.model_copy(update={"mode": ResetMode.any_outside}), one_in, 0).startswith(
        "YES"
    )


def test_prompt_follows_the_criterion() -> None:
    c = CollectionCriterion(objects=["banana", "pepper"], container="basket")
    strict = render_prompt(c)
    assert "entirely within" in strict
    assert strict.endswith(ANSWER_INSTRUCTION)
    relaxed = render_prompt(
        c.model_copy(
            update={"containment": Containment.partly, "notes": ["A small offset still counts"]}
        )
    )
    assert "any part of it is inside" in relaxed
    assert "A small offset still counts." in relaxed


PEPPER_MAY_HANG_OVER = CollectionCriterion(
    objects=["banana", "pepper"],
    container="basket",
    containment_by_object={"pepper": Containment.partly},
)


def test_prompt_says_which_object_may_be_partly_inside() -> None:
    prompt = render_prompt(PEPPER_MAY_HANG_OVER)
    assert "The pepper may be partly inside" in prompt
    assert "The banana must be fully inside, entirely within its container" in prompt
    assert "banana may" not in prompt
    assert "fully placed" not in prompt  # not every object has to be fully in
    assert prompt.endswith(ANSWER_INSTRUCTION)


def test_judge_relaxes_containment_for_the_named_object_only() -> None:
    pepper_half_in = _truth(banana=1.0, pepper=0.5)
    banana_half_in = _truth(banana=0.5, pepper=1.0)
    for seed in range(10):  # half in is never fully in, however the camera sees it
        assert judge(PEPPER_MAY_HANG_OVER, banana_half_in, seed).startswith(
            "NO. The banana is only partly inside the basket"
        )
    assert judge(PEPPER_MAY_HANG_OVER, pepper_half_in, 0) == (
        "YES. All 2 objects are inside their containers, the banana fully."
    )


def test_judge_and_prompt_of_an_any_outside_reset() -> None:
    c = ResetCriterion(objects=["banana", "pepper"], container="basket", mode=ResetMode.any_outside)
    assert render_prompt(c).startswith(
        "Is at least one of the banana and the pepper out of the basket and on the table?"
    )
    assert judge(c, _truth(banana=1.0, pepper=0.0), 0) == (
        "YES. The pepper is out of the basket on the table."
    )
    assert judge(c, _truth(banana=1.0, pepper=1.0), 0) == "NO. Every object is still in the basket."
    noted = c.model_copy(update={"notes": ["the pepper lies on its side"]})
    assert "The pepper lies on its side." not in render_prompt(c)
    assert "the pepper lies on its side." in render_prompt(noted)


def test_rejudge_keeps_one_objects_containment_unless_overridden(tmp_path: Path) -> None:
    T = {}
    for arm, y in ((Arm.left, 0.3), (Arm.right, -0.3)):
        m = np.eye(4)
        m[:3, 3] = (0, y, 0.15)
        T[arm] = m
    start = {"banana": (0.3, 0.2), "pepper": (0.35, -0.2)}
    obs = Observation("basket", ["banana", "pepper"], start, {"basket": (0.3, 0.0)}, T)
    plan = embedded_plan("tidy up", obs)
    journal = Journal(tmp_path / "journal.jsonl")
    _add(journal, "run_created", t_ns=1, run_id="r1", create=RunCreate().model_dump(mode="json"))
    _add(journal, "plan_confirmed", t_ns=2, plan=plan.model_dump(mode="json"))
    # the round's criterion, memory applied: "the pepper may hang over the edge"
    relaxed = plan.collection_criterion.model_copy(
        update={"containment_by_object": {"pepper": Containment.partly}}
    )
    _add(
        journal,
        "attempt_started",
        t_ns=3,
        phase="collect",
        k=0,
        attempt=1,
        collection=relaxed.model_dump(mode="json"),
    )
    criterion = final_criterion(tmp_path)
    pepper_half_in = _truth(banana=1.0, pepper=0.5)
    banana_half_in = _truth(banana=0.5, pepper=1.0)
    assert judge(override(criterion, None, []), pepper_half_in, 0).startswith("YES")
    assert judge(override(criterion, None, []), banana_half_in, 0).startswith("NO")
    assert judge(override(criterion, "fully", []), pepper_half_in, 0).startswith(
        "NO. The pepper is only partly inside"
    )
    assert judge(override(criterion, None, ["banana=partly"]), banana_half_in, 0).startswith("YES")
    with pytest.raises(ValueError, match="--containment-of 'plate=partly'"):
        override(criterion, None, ["plate=partly"])


@pytest.fixture(scope="module")
def server() -> Iterator[ChatServer]:
    with chat_server() as srv:
        yield srv


@pytest.mark.parametrize(
    ("mode", "verdict", "infra"),
    [
        ("yes", VerdictValue.yes, False),
        ("no", VerdictValue.no, False),
        ("garbage", VerdictValue.unknown, False),
        ("slow", VerdictValue.unknown, True),
        ("error", VerdictValue.unknown, True),
    ],
    ids=["yes", "no", "garbage", "timeout", "http-500"],
)
async def test_vlm_replies_map_to_verdicts(
    server: ChatServer, mode: str, verdict: VerdictValue, infra: bool
) -> None:
    client = VLMClient(server.url(mode), "test-vlm", api_key="k", timeout_s=4.0)
    image = np.full((48, 64, 3), 120, np.uint8)
    v = await client.verify("Is the banana in the basket? " + ANSWER_INSTRUCTION, [image])
    await client.aclose()
    assert v.verdict is verdict
    assert v.infrastructure_error is infra
    assert not v.passed or verdict is VerdictValue.yes


async def test_vlm_request_carries_preamble_prompt_and_base64_images(server: ChatServer) -> None:
    client = VLMClient(server.url("yes"), "test-vlm")
    await client.verify("Is it inside?", [np.zeros((48, 64, 3), np.uint8)] * 2)
    await client.aclose()
    body = server.requests[-1]
    assert body["messages"][0] == {"role": "system", "content": PREAMBLE}
    parts = body["messages"][1]["content"]
    assert parts[0] == {"type": "text", "text": "Is it inside?"}
    images = [p["image_url"]["url"] for p in parts[1:]]
    assert len(images) == 2
    assert base64.b64decode(images[0].split(",", 1)[1])[:2] == b"\xff\xd8"  # a JPEG


async def test_unreachable_vlm_is_unknown_not_a_crash() -> None:
    client = VLMClient("http://127.0.0.1:9/v1", "x", timeout_s=1.0)
    v = await client.verify("?", [])
    await client.aclose()
    assert v.verdict is VerdictValue.unknown
    assert v.infrastructure_error
