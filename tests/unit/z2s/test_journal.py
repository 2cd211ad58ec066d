"""Journal replay, summaries and the embedded planner: pure logic."""

from __future__ import annotations

import contextlib
import json
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from bench.chaos import can_mount_tmpfs
from schemas.criteria import Containment, ResetMode
from schemas.journal import JournalEntry
from schemas.manipulation import PickPlaceTask
from schemas.run import PhaseKind, RunCreate, RunPhase
from schemas.sim import Arm
from z2s.embedded_planner import (
    EASY_REACH_M,
    Observation,
    embedded_plan,
    load_plan,
    save_plan,
)
from z2s.journal import Journal, JournalWriteError, parse_entry, replay
from z2s.reset_layout import (
    CONTAINER_KEEP_OUT_M,
    OBJECT_SPACING_M,
    scatter_reset,
    scattered,
)
from z2s.summary import summarize

pytestmark = pytest.mark.unit


def _add(journal: Journal, kind: str, **data: Any) -> JournalEntry:
    """Journal one entry given in its JSON form."""
    return journal.append(parse_entry({"kind": kind, **data}))


def _verdict(v: str) -> dict[str, object]:
    return {"verdict": v, "justification": "because", "prompt": "p"}


def _journal(tmp_path: Path) -> Journal:
    j = Journal(tmp_path / "r1" / "journal.jsonl")
    _add(j, "run_created", run_id="r1", create=RunCreate(retry_limit=2).model_dump(mode="json"))
    return j


def test_replay_counts_spent_attempts_and_resets_them_on_feedback(tmp_path: Path) -> None:
    j = _journal(tmp_path)
    for a in (1, 2):
        _add(j, "attempt_started", phase="collect", k=0, attempt=a)
        _add(j, "verdict", phase="collect", k=0, attempt=a, verdict=_verdict("NO"))
    _add(
        j,
        "alert",
        phase="collect",
        k=0,
        alert={
            "phase": "collect",
            "episode_index": 0,
            "attempts": 2,
            "reasons": ["x"],
            "raised_ns": 1,
        },
    )
    rec = replay(j.entries(), j.path.parent)
    assert rec.state is RunPhase.await_feedback
    assert rec.spent[("collect", 0)] == 2
    _add(j, "feedback", phase="collect", k=0, utterance="go on")
    _add(j, "attempt_started", phase="collect", k=0, attempt=3)  # killed before its verdict
    rec = replay(j.entries(), j.path.parent)
    assert rec.spent[("collect", 0)] == 0
    assert rec.attempts_total[("collect", 0)] == 2
    assert rec.alert is None
    assert rec.state is RunPhase.collect


def test_torn_last_line_is_ignored(tmp_path: Path) -> None:
    j = _journal(tmp_path)
    _add(j, "attempt_started", phase="collect", k=0, attempt=1)
    with j.path.open("a") as f:
        f.write('{"t_ns": 5, "kind": "verdict", "phase": "coll')  # killed mid-write
    rec = replay(j.entries(), j.path.parent)
    assert rec.attempts_total == {}
    assert len(j.entries()) == 2


def test_a_full_disk_leaves_the_journal_as_it_was(tmp_path: Path) -> None:
    why = can_mount_tmpfs()
    if why is not None:
        pytest.skip(why)
    disk = tmp_path / "disk"
    disk.mkdir()
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", str(disk)], check=True)
    try:
        j = _journal(disk)
        with contextlib.suppress(OSError), (disk / "filler").open("wb") as f:
            while True:
                f.write(b"\0" * 4096)
                f.flush()
        before = j.path.read_bytes()
        reason = "x" * 20000  # more than the few bytes a full tmpfs may still take
        with pytest.raises(JournalWriteError, match=r"^disk full: .*No space left"):
            _add(j, "run_aborted", reason=reason)
        assert j.path.read_bytes() == before  # no torn line, nothing counted
        (disk / "filler").unlink()
        _add(j, "run_aborted", reason="disk freed")
        assert [e.kind for e in j.entries()] == ["run_created", "run_aborted"]
    finally:
        subprocess.run(["umount", "-l", str(disk)], check=False)


def test_summary_tphm_is_successes_per_human_minute(tmp_path: Path) -> None:
    j = _journal(tmp_path)
    _add(j, "human", what="plan_confirmation", duration_s=60)
    _add(j, "human", what="language", duration_s=30)
    _add(j, "human", what="physical", duration_s=90)
    rec = replay(j.entries(), j.path.parent)
    rec.passed.add((PhaseKind.collect.value, 0))
    s = summarize(rec)
    assert s.human_time_s == pytest.approx(180)
    assert s.language_interventions == 1
    assert s.physical_interventions == 1
    assert s.tphm == 0  # no counted episode yet


def _obs() -> Observation:
    T = {}
    for arm, y in ((Arm.left, 0.3), (Arm.right, -0.3)):
        m = np.eye(4)
        m[:3, 3] = (0, y, 0.15)
        T[arm] = m
    return Observation(
        scene="basket",
        objects=["banana", "pepper", "carambola"],
        positions={"banana": (0.3, 0.25), "pepper": (0.35, -0.2)},
        containers={"basket": (0.3, 0.0)},
        T_world_base=T,
    )


def test_embedded_plan_makes_the_reports_default_choices(tmp_path: Path) -> None:
    plan = embedded_plan("learn to tidy the tabletop", _obs())
    arms = {t.text_prompt: t.arm for t in plan.collection}
    assert arms["banana"] is Arm.left
    assert arms["pepper"] is Arm.right
    assert plan.collection_criterion.containment is Containment.fully
    assert plan.reset_criterion.mode is ResetMode.exact_positions
    assert plan.reset_criterion.original_xy_m["banana"] == (0.3, 0.25)
    # the place point is the basket centre in the acting arm's base frame
    left = next(t for t in plan.collection if t.text_prompt == "banana")
    assert (left.x_place_m, left.y_place_m) == pytest.approx((0.3, -0.3))
    # an object perception did not find is still planned for, by name
    assert "carambola" in [t.text_prompt for t in plan.collection]
    save_plan(plan, tmp_path / "plan.yaml")
    assert load_plan(tmp_path / "plan.yaml") == plan
    assert (tmp_path / "plan.yaml").read_text().startswith("# Zero2Skill plan")


def test_sorting_layout_assigns_categories_to_baskets() -> None:
    obs = _obs()
    obs.containers = {"fruit_basket": (0.32, 0.17), "vegetable_basket": (0.32, -0.17)}
    plan = embedded_plan("sort the produce", obs)
    a = plan.collection_criterion.assignments
    assert a == {
        "banana": "fruit_basket",
        "pepper": "vegetable_basket",
        "carambola": "fruit_basket",
    }
    json.dumps(plan.model_dump(mode="json"))


def test_resets_lay_objects_out_afresh_only_where_the_criterion_allows() -> None:
    obs = _obs()
    obs.positions["carambola"] = (0.25, 0.4)
    plan = embedded_plan("learn to tidy the tabletop", obs)
    tasks = list(plan.reset)
    # no scatter asked for, or exact positions required: the reset puts things back
    assert scatter_reset(plan, ResetMode.all_outside, tasks, seed=1) == tasks
    plan = plan.model_copy(update={"reset_scatter_m": 0.05})
    assert scatter_reset(plan, ResetMode.exact_positions, tasks, seed=1) == tasks
    layouts = []
    for seed in range(20):
        moved = scatter_reset(plan, ResetMode.all_outside, tasks, seed)
        world = {}
        for t in moved:
            p = np.asarray(plan.arm_bases[t.arm.value]) @ np.array([t.x_place_m, t.y_place_m, 0, 1])
            world[str(t.object)] = (float(p[0]), float(p[1]))
            assert t.object is not None
            x0, y0 = plan.reset_criterion.original_xy_m[t.object]
            assert np.hypot(p[0] - x0, p[1] - y0) <= 0.05 + 1e-9
            assert np.hypot(p[0] - 0.3, p[1] - 0.0) > CONTAINER_KEEP_OUT_M
        names = sorted(world)
        for i, a in enumerate(names):
            for b in names[i + 1 :]:
                assert np.hypot(*np.subtract(world[a], world[b])) > OBJECT_SPACING_M
        layouts.append(world)
        # the same episode gets the same layout (a retried reset aims where the first did)
        assert scatter_reset(plan, ResetMode.all_outside, tasks, seed) == moved
    spread = np.std([w["banana"][0] for w in layouts])
    assert spread > 0.01  # a fresh layout each episode, not one fixed offset


def test_a_reset_beyond_one_arms_reach_hands_the_object_over() -> None:
    """The banana goes to the fruit basket (left) from the far right of the table: no arm
    reaches both the basket and that spot easily, so the left arm puts it down where both
    reach and the right arm takes it on; a scattered layout moves only the final leg."""
    obs = _obs()
    obs.containers = {"fruit_basket": (0.32, 0.17), "vegetable_basket": (0.32, -0.17)}
    obs.positions = {"banana": (0.30, -0.36), "pepper": (0.40, 0.0)}
    plan = embedded_plan("sort the produce", obs)
    legs = [t for t in plan.reset if t.object == "banana"]
    assert [t.arm for t in legs] == [Arm.left, Arm.right]
    bases = {a: np.asarray(plan.arm_bases[a.value]) for a in Arm}

    def world(t: PickPlaceTask) -> np.ndarray:
        p: np.ndarray = bases[t.arm] @ np.array([t.x_place_m, t.y_place_m, 0, 1])
        return p[:2]

    spot = world(legs[0])
    for base in bases.values():
        assert np.hypot(*(spot - base[:2, 3])) <= EASY_REACH_M
    for c in obs.containers.values():
        assert np.hypot(*(spot - c)) > CONTAINER_KEEP_OUT_M
    assert np.hypot(*(spot - (0.40, 0.0))) > OBJECT_SPACING_M  # not where the pepper goes
    assert world(legs[1]) == pytest.approx((0.30, -0.36))
    # the pepper (vegetable basket, right) goes back to a spot the right arm reaches: one leg
    assert [t.arm for t in plan.reset if t.object == "pepper"] == [Arm.right]
    moved = scatter_reset(
        plan.model_copy(update={"reset_scatter_m": 0.05}), ResetMode.all_outside, plan.reset, 4
    )
    legs_moved = [t for t in moved if t.object == "banana"]
    assert world(legs_moved[0]) == pytest.approx(spot)
    assert np.hypot(*(world(legs_moved[1]) - spot)) > OBJECT_SPACING_M


def test_an_object_with_no_free_spot_keeps_where_it_started() -> None:
    start = {"banana": (0.3, 0.05)}  # on top of the basket: nowhere within 1 cm is clear
    assert scattered(start, {"basket": (0.3, 0.0)}, 0.01, seed=3) == start


async def test_llm_planner_validates_reasks_and_falls_back() -> None:
    from services.orchestrator.llm_planner import LLMPlanner
    from tests.chat_server import chat_server

    obs = _obs()
    good = embedded_plan("tidy", obs)
    good.collection_criterion.containment = Containment.partly  # the LLM's own choice
    bad = good.model_copy(deep=True)
    bad.collection[0].x_place_m = 0.9  # outside the workspace guards
    with chat_server() as srv:
        srv.script[:] = [good.model_dump_json()]
        planner = LLMPlanner(srv.url("script"), "planner")
        plan, note = await planner.plan("tidy", obs)
        assert plan.collection_criterion.containment is Containment.partly
        assert "LLM" in note
        srv.script[:] = [bad.model_dump_json(), "{}"]
        n = len(srv.requests)
        plan, note = await planner.plan("tidy", obs)
        assert len(srv.requests) - n == 2
        assert "x_place_m" in srv.requests[-1]["messages"][-1]["content"]
        assert plan == embedded_plan("tidy", obs)  # never an unvalidated plan
        assert "embedded" in note
        await planner.aclose()
