"""The experiment runner on its small configuration: every step runs against a real cell and
the tables it writes are internally consistent and traceable to run folders."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from experiments.config import load_config
from tests.conftest import REPO, child_env

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(1500)]

CONFIG = "small"  # every step once, on the fewest episodes and trials that exercise it


def _experiments(out: Path, *extra: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "experiments", "--config", CONFIG, "--out", str(out), *extra],
        cwd=REPO,
        env=child_env(Z2S_LOG_LEVEL="WARNING"),
        capture_output=True,
        text=True,
        timeout=1400,
    )


def test_small_configuration_runs_every_experiment_and_its_tables_add_up(tmp_path: Path) -> None:
    cfg = load_config(CONFIG)
    k = cfg.exp1.episodes
    out = tmp_path / "exp"
    proc = _experiments(out)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]
    r = json.loads((out / "results.json").read_text())

    # Table 1: one row per source, numbers recomputable from the row and from the run folder
    rows = {row["source"]: row for row in r["exp1"]["table1"]}
    assert set(rows) == {"zero2skill", "scripted", "teleop"}
    for source, row in rows.items():
        folder = Path(r["exp1"]["runs"][source])
        assert (folder / "journal.jsonl").exists()
        episodes = list((folder / "episodes").glob("*/result.json"))
        assert row["collection_attempts"] == len(episodes)
        assert row["attempted"] == k  # the K target episodes
        assert row["successful"] + row["failed"] == row["attempted"]
        if row["human_time_s"] > 0:
            assert row["tphm"] == pytest.approx(row["successful"] / (row["human_time_s"] / 60))
        assert row["collection_success"] == pytest.approx(row["successful"] / row["attempted"])
    assert rows["scripted"]["collection_attempts"] == k  # no retries: one attempt per episode
    # each source's run showed a progress bar on stderr that ended at its target
    for source in rows:
        assert re.search(rf"\b{source}: 100%.*\b{k}/{k} \[", proc.stderr), proc.stderr[-2000:]
    assert rows["teleop"]["teleoperation_time_s"] > 0
    assert rows["scripted"]["human_time_s"] >= rows["scripted"]["robot_time_s"]  # watched

    # Table 2: accuracy = agreements / cases, recomputed from the cases
    for v in r["exp2"]["verifier"]:
        assert v["cases"] == len(v["rows"]) == cfg.exp2.verifier_cases
        for key in ("before", "after"):
            agree = sum((c[key] == "YES") == c["human"] for c in v["rows"])
            assert v[f"agree_{key}"] == agree
    objects = r["exp2"]["objects"]
    assert all(
        len(x) == cfg.exp2.attempts for per in objects["success"].values() for x in per.values()
    )

    # Exp 3: a policy trained per source that delivered episodes, deployed for its trials
    assert r["exp3"]["deploy"], r["exp3"]
    for name, d in r["exp3"]["deploy"].items():
        assert d["trials"] == len(d["rows"]) == cfg.exp3.trials
        assert d["success"] == sum(row["success"] for row in d["rows"])
        assert r["exp3"]["training"][name]["iterations"] == cfg.exp3.iterations
        assert Path(d["policy"]).exists()
        # the training set carries the head camera's calibration and the arm bases the
        # policy's grasp pixel is turned into a point with
        ds = Path(r["exp3"]["datasets"][name]["path"])
        calib = json.loads((ds / "meta" / "calibration.json").read_text())
        assert set(calib["T_world_base"]) == {"left", "right"}
        assert (calib["head"]["width"], calib["head"]["height"]) == (320, 240)
    # what each policy learned from, compared (pick-and-places found, spread, smoothness)
    for name, d in r["exp3"]["datasets"].items():
        if d["episodes"]:
            assert d["stats"]["episodes"] == d["episodes"], name
            # the trainer finds a pick-and-place in every delivered successful episode
            if name == "zero2skill":
                assert d["stats"]["pick_and_places"] >= d["episodes"]

    # the teleop data Zero2Skill's human minutes buy: the first teleop episodes within them
    budget = rows["zero2skill"]["human_time_s"]
    assert r["exp3"]["equal_minutes_budget_s"] == pytest.approx(budget)
    equal = r["exp3"]["datasets"]["teleop_equal_minutes"]["episodes"]
    assert equal <= r["exp3"]["datasets"]["teleop"]["episodes"]
    for d in r["exp3"]["deploy"].values():
        lo, hi = d["interval_95"]
        assert lo <= d["success_rate"] <= hi

    # Table 1's timeline: the operator's and the robot's charged seconds, interval by interval
    line = r["exp1"]["timeline"]["zero2skill"]
    human = sum(x["duration_s"] for x in line if x["lane"] == "human")
    robot = sum(x["duration_s"] for x in line if x["lane"] == "robot")
    assert human == pytest.approx(rows["zero2skill"]["human_time_s"])
    assert robot == pytest.approx(rows["zero2skill"]["robot_time_s"])
    watched = [x for x in r["exp1"]["timeline"]["scripted"] if x["what"] == "monitoring"]
    assert len(watched) == 1
    assert watched[0]["duration_s"] > 0

    # every stage timed, with the CPU each service spent in it (the sim steps and renders)
    stages = r["stages"]
    assert {f"exp1:{s}" for s in rows} | {"exp2", "flywheel"} <= set(stages)
    assert all(st["wall_s"] > 0 for st in stages.values())
    assert stages["exp1:zero2skill"]["cpu_s"]["sim"] > 0
    assert r["wall_s"] == pytest.approx(sum(st["wall_s"] for st in stages.values()))

    # the headline numbers, keyed by source
    summary = r["summary"]
    assert summary["z2s_successful"] == rows["zero2skill"]["successful"]
    assert summary["z2s_human_min"] == pytest.approx(budget / 60)
    assert summary["tphm"] == {
        "z2s": rows["zero2skill"]["tphm"],
        "teleop": rows["teleop"]["tphm"],
        "scripts": rows["scripted"]["tphm"],
    }
    assert set(summary["policy_success_rate"]) == {
        "z2s",
        "teleop",
        "scripts",
        "teleop_equal_minutes",
    }

    md = (out / "report.md").read_text()
    assert "Where the wall time goes" in md
    assert "Training sets compared" in md
    assert "Table 1" in md
    assert "Table 2" in md
    assert "(10.42)" in md  # the published figure beside ours
    page = (out / "report.html").read_text()
    assert page.startswith("<!doctype html>")
    assert "Collection timeline" in page

    # a stopped run goes on where it stopped: with every stage saved, --resume runs none again
    again = _experiments(out, "--resume")
    assert again.returncode == 0, again.stdout[-4000:] + again.stderr[-4000:]
    assert again.stdout.count("done in an earlier run, kept") == len(stages)
    assert json.loads((out / "results.json").read_text())["summary"] == summary
