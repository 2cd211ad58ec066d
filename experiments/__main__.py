"""``python -m experiments [--config full|small|PATH] [--out DIR]`` (``make experiments``).

Starts a whole cell (``services.launch``) in a fresh data folder, runs the three experiments
and the flywheel round against it, writes ``results.json`` (every number, with the run folders
it came from) and renders ``report.md`` and ``report.html`` beside it.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import shutil
import time
from pathlib import Path
from typing import Any

from experiments import exp1, exp2, exp3
from experiments.cell import Cell, running_cell
from experiments.config import ExperimentConfig, load_config
from experiments.report import render
from schemas import endpoints as ep
from schemas.policy import PolicyLoad
from schemas.scenario import load_scenario
from services.bus import Bus
from services.bus.config import REPO_ROOT
from services.launch import cell_services

SERVICES = set(cell_services())


def _say(text: str) -> None:
    print(f"[experiments] {text}", flush=True)


async def run_all(cfg: ExperimentConfig, cell: Cell, out: Path) -> dict[str, Any]:
    results: dict[str, Any] = {"config": cfg.model_dump(mode="json"), "started": time.time()}
    scenario = load_scenario(cfg.exp1.scenario)
    async with Bus(cell.bus_settings(), "experiments", declare_alive=False) as bus:
        if absent := await bus.watch_alive().wait_for(SERVICES, 120):
            raise RuntimeError(f"services not alive: {sorted(absent)}")

        # --- Experiment 1 ------------------------------------------------------------------
        runs: dict[str, exp1.SourceRun] = {}
        for source in ("zero2skill", "scripted", "teleop"):
            _say(f"exp1: {source}, {cfg.exp1.episodes} episodes of {scenario.name}")
            runs[source] = await exp1.collect(
                cell, scenario, source, cfg.exp1.episodes, cfg.exp1.retry_limit
            )
        results["exp1"] = {
            "scenario": scenario.name,
            "table1": [exp1.table1_row(r) for r in runs.values()],
            "table4": [exp1.quality_row(r) for r in runs.values()],
            "runs": {k: str(r.folder) for k, r in runs.items()},
            "operator": {k: r.operator_log for k, r in runs.items()},
            "alerts_by_mode": {k: r.alerts_by_mode for k, r in runs.items()},
        }

        # --- Experiment 2 ------------------------------------------------------------------
        e2 = cfg.exp2
        verifier = []
        for setting in e2.settings:
            _say(f"exp2: verifier, {setting.scenario} {setting.phase.value}")
            verifier.append(
                await exp2.verifier_accuracy(
                    bus,
                    load_scenario(setting.scenario),
                    setting.phase,
                    setting.failure_mode,
                    e2.verifier_cases,
                )
            )
        _say("exp2: single-attempt success per object")
        objects = await exp2.object_success(
            bus,
            e2.objects,
            e2.attempts,
            e2.segmentation_gaps,
            e2.depth_bias_mm,
            e2.aliases,
            e2.depth_offsets,
        )
        _say("exp2: arm selection")
        arms = await exp2.arm_selection(bus, e2.objects, e2.arm_attempts)
        results["exp2"] = {"verifier": verifier, "objects": objects, "arm_selection": arms}

        # --- Experiment 3 ------------------------------------------------------------------
        e3: dict[str, Any] = {"datasets": {}, "training": {}, "deploy": {}}
        policies: dict[str, Path] = {}
        for name, run in runs.items():
            ds, n = exp3.export([run], out / "datasets" / name)
            e3["datasets"][name] = {"path": str(ds), "episodes": n}
            if n == 0:
                _say(f"exp3: {name} delivered no episode to train on")
                continue
            _say(f"exp3: training on {n} {name} episodes")
            policies[name] = out / "policies" / f"{name}.pt"
            e3["training"][name] = await asyncio.to_thread(
                exp3.fit, ds, policies[name], cfg.exp3.iterations, cfg.seed
            )
        for name, path in policies.items():
            _say(f"exp3: deploying the {name} policy, {cfg.exp3.trials} trials")
            e3["deploy"][name] = await exp3.deploy(bus, scenario, path, cfg.exp3.trials)
        results["exp3"] = e3

        # --- Flywheel ----------------------------------------------------------------------
        if "zero2skill" in policies:
            _say(f"flywheel: the policy collects {cfg.flywheel.episodes} episodes in the loop")
            await bus.call(ep.POLICY_LOAD, PolicyLoad(path=str(policies["zero2skill"])))
            loop_run = await exp1.collect(
                cell,
                scenario,
                "policy",
                cfg.flywheel.episodes,
                cfg.exp1.retry_limit,
                max_alerts=cfg.flywheel.max_alerts,
            )
            ds, n = exp3.export([runs["zero2skill"], loop_run], out / "datasets" / "flywheel")
            round2 = out / "policies" / "flywheel.pt"
            info = await asyncio.to_thread(
                exp3.fit, ds, round2, cfg.exp3.iterations, cfg.seed, policies["zero2skill"]
            )
            deployed = await exp3.deploy(bus, scenario, round2, cfg.exp3.trials)
            results["flywheel"] = {
                "round1": {
                    "collection": exp1.table1_row(runs["zero2skill"]),
                    "single_attempt": _single_attempt(runs["zero2skill"]),
                    "policy": e3["deploy"]["zero2skill"],
                },
                "round2": {
                    "collection": exp1.table1_row(loop_run),
                    "single_attempt": _single_attempt(loop_run),
                    "policy": deployed,
                    "training": info,
                    "dataset": {"path": str(ds), "episodes": n},
                },
                "run": str(loop_run.folder),
            }
    results["finished"] = time.time()
    return results


def _single_attempt(run: exp1.SourceRun) -> float:
    """Fraction of target episodes whose first collection attempt passed verification."""
    firsts = [lab.result for lab in run.labels if lab.result.attempt == 1]
    return sum(e.counted for e in firsts) / len(firsts) if firsts else 0.0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments")
    p.add_argument("--config", default="full")
    p.add_argument("--out", type=Path, default=None)
    args = p.parse_args(argv)
    cfg = load_config(args.config)
    out = args.out or REPO_ROOT / "var" / "experiments" / cfg.name
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    t0 = time.monotonic()
    with running_cell(out / "cell") as cell:
        _say(f"cell up; data in {cell.data_dir}")
        results = asyncio.run(run_all(cfg, cell, out))
    (out / "results.json").write_text(json.dumps(results, indent=1, default=str))
    md, page = render(results)
    (out / "report.md").write_text(md)
    (out / "report.html").write_text(page)
    _say(f"done in {time.monotonic() - t0:.0f} s: {out / 'report.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
