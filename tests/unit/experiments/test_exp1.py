"""The experiments' accounting of a run from its journal: each target episode's human
seconds (what the equal-minutes teleop set is cut by) and Table 1's timeline."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from experiments.exp1 import SourceRun
from experiments.report import summary

pytestmark = pytest.mark.unit


def _teleop_run(folder: Path) -> SourceRun:
    """Two demonstrations: 30 s and 40 s of teleoperation, 20 s of set-up each."""
    entries: list[dict[str, Any]] = [
        {"kind": "run_created", "create": {"human_time": {"monitoring_fraction": 0.0}}},
        {"kind": "human", "what": "plan_confirmation", "duration_s": 60.0},
    ]
    for k, demo in enumerate((30.0, 40.0)):
        entries += [
            {"kind": "attempt_started", "phase": "collect", "k": k, "attempt": 1},
            {"kind": "human", "what": "teleoperation", "duration_s": demo},
            {"kind": "human", "what": "physical", "duration_s": 20.0},
            {"kind": "verdict", "phase": "collect", "k": k, "timing": {"robot_s": demo}},
        ]
    folder.mkdir()
    lines = [json.dumps({"t_ns": i * 10**9, **e}) for i, e in enumerate(entries)]
    (folder / "journal.jsonl").write_text("\n".join(lines) + "\n")
    return SourceRun("teleop", "r1", folder, {}, [])


def test_each_episode_is_charged_its_own_tries_and_the_plan_comes_first(tmp_path: Path) -> None:
    start, per = _teleop_run(tmp_path / "run").human_s_by_episode()
    assert start == 60.0
    assert per == {0: 50.0, 1: 60.0}


def test_the_timeline_runs_teleoperation_beside_the_robot(tmp_path: Path) -> None:
    line = _teleop_run(tmp_path / "run").timeline()
    robot = [(x["start_s"], x["duration_s"]) for x in line if x["lane"] == "robot"]
    teleop = [(x["start_s"], x["duration_s"]) for x in line if x["what"] == "teleoperation"]
    assert robot == [(80.0, 30.0), (130.0, 40.0)]  # after the plan and each set-up
    assert teleop == robot  # the person's hands are the robot's motion
    human = sum(x["duration_s"] for x in line if x["lane"] == "human")
    assert human == 60 + 2 * 20 + 30 + 40  # every charged second, once


def test_a_source_with_nothing_to_train_on_scores_no_policy_success() -> None:
    results: dict[str, Any] = {
        "exp1": {"table1": []},
        "exp3": {
            "datasets": {"teleop_equal_minutes": {"episodes": 0}, "teleop": {"episodes": 3}},
            "deploy": {"teleop": {"success_rate": 0.5}},
        },
    }
    rates = summary(results)["policy_success_rate"]
    assert rates["teleop_equal_minutes"] == 0.0
    assert rates["teleop"] == 0.5
    assert rates["z2s"] is None  # not run


def test_running_a_source_again_runs_again_what_was_built_on_it() -> None:
    from experiments.__main__ import forget_stages

    stages = [
        "exp1:zero2skill",
        "exp1:scripted",
        "exp1:teleop",
        "exp2",
        "exp3:zero2skill",
        "exp3:scripted",
        "exp3:teleop",
        "exp3:teleop_equal_minutes",
        "flywheel",
    ]
    names = ("zero2skill", "scripted", "teleop", "teleop_equal_minutes")
    results: dict[str, Any] = {
        "stages": {s: {"wall_s": 1.0} for s in stages},
        "sources": {s: {} for s in names[:3]},
        "exp3": {part: {n: {} for n in names} for part in ("datasets", "training", "deploy")},
        "flywheel": {"round1": {}},
    }
    forget_stages(results, ["exp1:scripted", "exp1:zero2skill"])
    assert set(results["stages"]) == {"exp1:teleop", "exp2", "exp3:teleop"}
    assert set(results["sources"]) == {"teleop"}
    assert set(results["exp3"]["training"]) == {"teleop"}
    assert "flywheel" not in results
    with pytest.raises(SystemExit, match="no stage exp1:robot"):
        forget_stages(results, ["exp1:robot"])
