"""Scenario files: they load, their human labeller judges sim states as a person would, and
every sentence the simulated operator may type is understood by the embedded parser."""

from __future__ import annotations

import pytest

from schemas.memory import CorrectionContext, CorrectionKind, ParseRequest
from schemas.run import PhaseKind
from schemas.scenario import load_scenario, scenario_names
from schemas.sim import GroundTruth, ObjectState
from services.correction.parser import EmbeddedParser

pytestmark = pytest.mark.unit


def state(name: str, container: str | None, fraction: float, on_table: bool = True) -> ObjectState:
    return ObjectState(
        name=name,
        position_m=(0.3, 0.0, 0.05),
        quat_wxyz=(1, 0, 0, 0),
        on_table=on_table,
        container=container,
        fraction_inside=fraction,
    )


def truth(*objects: ObjectState) -> GroundTruth:
    return GroundTruth(sim_time_s=1.0, objects=list(objects), containers=[])


def test_the_three_report_layouts_are_there() -> None:
    assert set(scenario_names()) >= {"basket_clearing", "bluebox_fruit", "category_sorting"}
    for name in scenario_names():
        s = load_scenario(name)
        assert s.failure_modes, name
        assert {m.phase for m in s.failure_modes} == {PhaseKind.collect, PhaseKind.reset}


def test_unknown_scenario_names_the_known_ones() -> None:
    with pytest.raises(FileNotFoundError, match="basket_clearing"):
        load_scenario("nope")


def test_human_labels_follow_the_scenario_criterion() -> None:
    box = load_scenario("bluebox_fruit").human_criterion  # sticking out still counts
    assert box.success(truth(state("pepper", "blue_box", 0.45)), ["pepper"])
    assert not box.success(truth(state("pepper", None, 0.0)), ["pepper"])
    sort = load_scenario("category_sorting").human_criterion
    right = truth(state("banana", "fruit_basket", 1.0), state("chili", "vegetable_basket", 1.0))
    wrong = truth(state("banana", "vegetable_basket", 1.0), state("chili", "vegetable_basket", 1))
    assert sort.success(right, ["banana", "chili"])
    assert not sort.success(wrong, ["banana", "chili"])
    basket = load_scenario("basket_clearing").human_criterion
    assert basket.reset_success(truth(state("banana", None, 0.0)), ["banana"])
    assert not basket.reset_success(truth(state("banana", "basket", 1.0)), ["banana"])


def test_failure_modes_are_told_apart_by_the_verifier_reasons() -> None:
    s = load_scenario("basket_clearing")
    partly = s.failure_mode(PhaseKind.collect, ["The banana is only partly inside the basket"])
    assert partly is not None
    assert partly.name == "strict containment"
    exact = s.failure_mode(PhaseKind.reset, ["The banana is 5 cm from where it started."])
    assert exact is not None
    assert exact.name == "exact reset"
    assert s.failure_mode(PhaseKind.collect, ["The arm is on fire."]) is None


@pytest.fixture(scope="module")
def parser() -> EmbeddedParser:
    return EmbeddedParser()


@pytest.mark.parametrize("name", scenario_names())
def test_every_operator_sentence_is_understood(parser: EmbeddedParser, name: str) -> None:
    s = load_scenario(name)
    for mode in s.failure_modes:
        for text in mode.sentences:
            ctx = CorrectionContext(
                phase=mode.phase.value,
                attempts=3,
                reasons=[],
                objects=list(s.objects),
                containers=[s.human_criterion.container],
            )
            c = parser.parse(ParseRequest(utterance=text, context=ctx, memory=[]))
            assert c.kind is not CorrectionKind.not_understood, (mode.name, text, c.message)
