"""Verdict parsing, the scene judge's reading of criteria, prompts, and the VLM client against a
real local chat-completions server."""

from __future__ import annotations

import base64
from collections.abc import Iterator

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
from schemas.sim import GroundTruth, ObjectState
from schemas.verification import VerdictValue
from services.verification.judge import judge
from services.verification.verdict import PREAMBLE, parse_verdict
from services.verification.vlm import VLMClient
from tests.chat_server import ChatServer, chat_server

pytestmark = pytest.mark.unit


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
