"""``python -m experiments [--config full|small|PATH] [--out DIR]
[--resume [--redeploy] [--rerun STAGE...]]``
(``make experiments``).

Starts a whole cell (``services.launch``) in a fresh data folder, runs the three experiments
and the flywheel round against it, writes ``results.json`` (every number, with the run folders
it came from, the wall time of each stage, the CPU seconds of each service and a ``summary``)
and renders ``report.md`` and ``report.html`` beside it.

``results.json`` is rewritten after every stage (each source's collection, Exp 2, each
policy, the flywheel); ``--resume`` starts the cell again on the same data folder and runs
only the stages it does not list, so a run that was stopped loses at most the stage it was in.
``--redeploy`` with it deploys Exp 3's saved policies again and reruns the flywheel, keeping
the collections and the training: what a change to how policies are executed needs.
``--rerun STAGE...`` with it runs the named stages again and every stage built on them (a
source's collection, its policy; Zero2Skill's, the flywheel too).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Awaitable, Callable
from pathlib import Path
from typing import Any

import httpx

from experiments import exp1, exp2, exp3
from experiments.common import label_episodes
from experiments.config import ExperimentConfig, load_config
from experiments.launched_cell import Cell, running_cell
from experiments.report import render, summary
from schemas import endpoints as ep
from schemas.policy import PolicyLoad
from schemas.run import RunPhase
from schemas.scenario import Scenario, load_scenario
from services.bus import Bus
from services.bus.api import REPO_ROOT
from services.launch import cell_services

SERVICES = set(cell_services())
SOURCES = ("zero2skill", "scripted", "teleop")
EQUAL_MINUTES = "teleop_equal_minutes"  # the teleop data Zero2Skill's human minutes buy


def _say(text: str) -> None:
    print(f"[experiments] {text}", flush=True)


class Stages:
    """The run's stages: each is done once, timed, and saved with everything so far."""

    def __init__(self, results: dict[str, Any], path: Path, cell: Cell) -> None:
        self.results, self.path, self.cell = results, path, cell
        results.setdefault("stages", {})

    def done(self, name: str) -> bool:
        return name in self.results["stages"]

    async def run(self, name: str, work: Callable[[], Awaitable[None]]) -> None:
        if self.done(name):
            _say(f"{name}: done in an earlier run, kept")
            return
        cpu0, t0 = self.cell.cpu_seconds(), time.monotonic()
        await work()
        cpu1 = self.cell.cpu_seconds()
        self.results["stages"][name] = {
            "commit": _commit(),
            "wall_s": time.monotonic() - t0,
            "cpu_s": {k: round(v - cpu0.get(k, 0.0), 2) for k, v in cpu1.items()},
        }
        self.save()

    def save(self) -> None:
        tmp = self.path.with_suffix(".tmp")
        tmp.write_text(json.dumps(self.results, indent=1, default=str))
        os.replace(tmp, self.path)


def _commit() -> str | None:
    """The code a stage ran (a resumed run's stages may come from different commits)."""
    try:
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True, check=True
        )
    except (OSError, subprocess.CalledProcessError):
        return None
    return out.stdout.strip()


def _source_run(saved: dict[str, Any], scenario: Scenario) -> exp1.SourceRun:
    folder = Path(saved["folder"])
    return exp1.SourceRun(
        source=saved["source"],
        run_id=saved["run_id"],
        folder=folder,
        public=saved["public"],
        labels=label_episodes(folder, scenario),
        alerts_by_mode=saved["alerts_by_mode"],
        operator_log=saved["operator_log"],
    )


async def run_all(
    cfg: ExperimentConfig,
    cell: Cell,
    out: Path,
    results: dict[str, Any],
    redeploy: bool = False,
) -> None:
    scenario = load_scenario(cfg.exp1.scenario)
    stages = Stages(results, out / "results.json", cell)
    saved: dict[str, Any] = results.setdefault("sources", {})
    runs: dict[str, exp1.SourceRun] = {
        s: _source_run(saved[s], scenario) for s in SOURCES if s in saved
    }
    async with Bus(cell.bus_settings(), "experiments", declare_alive=False) as bus:
        if absent := await bus.watch_alive().wait_for(SERVICES, 120):
            raise RuntimeError(f"services not alive: {sorted(absent)}")
        await _abort_unfinished(cell)

        # --- Experiment 1 ------------------------------------------------------------------
        for source in SOURCES:

            async def collect(source: str = source) -> None:
                _say(f"exp1: {source}, {cfg.exp1.episodes} episodes of {scenario.name}")
                run = await exp1.collect(
                    cell, scenario, source, cfg.exp1.episodes, cfg.exp1.retry_limit
                )
                runs[source] = run
                saved[source] = {
                    "source": source,
                    "run_id": run.run_id,
                    "folder": str(run.folder),
                    "public": run.public,
                    "alerts_by_mode": run.alerts_by_mode,
                    "operator_log": run.operator_log,
                }

            await stages.run(f"exp1:{source}", collect)
        results["exp1"] = {
            "scenario": scenario.name,
            "table1": [exp1.table1_row(r) for r in runs.values()],
            "table4": [exp1.quality_row(r) for r in runs.values()],
            "runs": {k: str(r.folder) for k, r in runs.items()},
            "operator": {k: r.operator_log for k, r in runs.items()},
            "alerts_by_mode": {k: r.alerts_by_mode for k, r in runs.items()},
            "timeline": {k: r.timeline() for k, r in runs.items()},
            "phase_wall_s": {k: r.phase_wall_s() for k, r in runs.items()},
        }

        # --- Experiment 2 ------------------------------------------------------------------
        async def experiment2() -> None:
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

        await stages.run("exp2", experiment2)

        # --- Experiment 3 ------------------------------------------------------------------
        e3: dict[str, Any] = results.setdefault(
            "exp3", {"datasets": {}, "training": {}, "deploy": {}}
        )
        data = dict(runs)
        if "zero2skill" in runs and "teleop" in runs:
            # the fair question: what the operator's minutes that Zero2Skill used buy by hand
            budget = runs["zero2skill"].public["summary"]["human_time_s"]
            data[EQUAL_MINUTES] = runs["teleop"].within(budget)
            e3["equal_minutes_budget_s"] = budget
        policies: dict[str, Path] = {}
        for name, run in data.items():

            async def train_and_deploy(name: str = name, run: exp1.SourceRun = run) -> None:
                path = out / "policies" / f"{name}.pt"
                if redeploy and name in e3["training"] and path.is_file():
                    _say(f"exp3: deploying the saved {name} policy again, {cfg.exp3.trials} trials")
                    e3["deploy"][name] = await exp3.deploy(bus, scenario, path, cfg.exp3.trials)
                    return
                ds, n = exp3.export([run], out / "datasets" / name)
                e3["datasets"][name] = {"path": str(ds), "episodes": n}
                if n == 0:
                    _say(f"exp3: {name} delivered no episode to train on")
                    return
                _say(f"exp3: training on {n} {name} episodes")
                e3["training"][name] = await asyncio.to_thread(
                    exp3.fit, ds, path, cfg.exp3.iterations, cfg.seed
                )
                _say(f"exp3: deploying the {name} policy, {cfg.exp3.trials} trials")
                e3["deploy"][name] = await exp3.deploy(bus, scenario, path, cfg.exp3.trials)

            await stages.run(f"exp3:{name}", train_and_deploy)
            if name in e3["deploy"]:
                policies[name] = Path(e3["deploy"][name]["policy"])

        # --- Flywheel ----------------------------------------------------------------------
        async def flywheel() -> None:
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

        if "zero2skill" in policies:
            await stages.run("flywheel", flywheel)
    # derived from what the stages saved (so a resumed run fills in what a newer runner adds)
    for name, d in e3["datasets"].items():
        if d["episodes"] and name in data and "stats" not in d:
            d["stats"] = exp3.dataset_stats(Path(d["path"]), data[name])
    results["wall_s"] = sum(s["wall_s"] for s in results["stages"].values())
    results["summary"] = summary(results)
    stages.save()


async def _abort_unfinished(cell: Cell) -> None:
    """A stage stopped mid-run left its run unfinished, and the orchestrator takes an
    unfinished run up again when it starts: abort it, so the stage runs afresh."""
    headers = {"Authorization": f"Bearer {cell.token}"}
    async with httpx.AsyncClient(base_url=cell.gateway_url, headers=headers, timeout=60) as web:
        for run in (await web.get("/runs")).json()["runs"]:
            if run["state"] not in (RunPhase.done.value, RunPhase.aborted.value):
                _say(f"aborting run {run['run_id']} ({run['state']}), left by a stopped stage")
                reason = {"reason": "the experiment was stopped mid-stage; the stage runs again"}
                r = await web.post(f"/runs/{run['run_id']}/abort", json=reason)
                r.raise_for_status()


def _single_attempt(run: exp1.SourceRun) -> float:
    """Fraction of target episodes whose first collection attempt passed verification."""
    firsts = [lab.result for lab in run.labels if lab.result.attempt == 1]
    return sum(e.counted for e in firsts) / len(firsts) if firsts else 0.0


def downstream(stage: str) -> set[str]:
    """``stage`` and every stage built on what it produces: a source's episodes train its
    policy (Zero2Skill's human minutes bound the equal-minutes teleop set, its policy runs the
    flywheel)."""
    kind, _, name = stage.partition(":")
    out = {stage}
    if kind == "exp1":
        out.add(f"exp3:{name}")
        if name in ("zero2skill", "teleop"):
            out.add(f"exp3:{EQUAL_MINUTES}")
    if stage in ("exp1:zero2skill", "exp3:zero2skill"):
        out.add("flywheel")
    return out


def forget_stages(results: dict[str, Any], stages: list[str]) -> None:
    """Drop ``stages`` and what is built on them from a saved run, so a resumed run makes them
    again; an unknown stage name is refused."""
    known = {f"exp1:{s}" for s in SOURCES} | {f"exp3:{s}" for s in (*SOURCES, EQUAL_MINUTES)}
    known |= {"exp2", "flywheel"}
    if bad := sorted(set(stages) - known):
        raise SystemExit(f"--rerun: no stage {', '.join(bad)} (stages: {', '.join(sorted(known))})")
    drop = set().union(*(downstream(s) for s in stages))
    e3 = results.get("exp3", {})
    for stage in sorted(drop):
        results["stages"].pop(stage, None)
        kind, _, name = stage.partition(":")
        if kind == "exp1":
            results.get("sources", {}).pop(name, None)
        elif kind == "exp3":
            for part in ("datasets", "training", "deploy"):
                e3.get(part, {}).pop(name, None)
        elif kind == "flywheel":
            results.pop("flywheel", None)
        elif kind == "exp2":
            results.pop("exp2", None)
    _say(f"running again: {', '.join(sorted(drop))}")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments")
    p.add_argument("--config", default="full")
    p.add_argument("--out", type=Path, default=None)
    p.add_argument(
        "--resume",
        action="store_true",
        help="go on with the run in --out: keep the stages its results.json lists",
    )
    p.add_argument(
        "--rerun",
        nargs="+",
        default=[],
        metavar="STAGE",
        help="with --resume: run these stages again (e.g. exp1:zero2skill), and every stage"
        " built on what they produce",
    )
    p.add_argument(
        "--redeploy",
        action="store_true",
        help="with --resume: deploy Exp 3's saved policies again, keeping their training (after"
        " a change to how a policy is executed), and run the flywheel again on them",
    )
    args = p.parse_args(argv)
    cfg = load_config(args.config)
    out = args.out or REPO_ROOT / "var" / "experiments" / cfg.name
    saved = out / "results.json"
    results: dict[str, Any]
    if args.resume and saved.exists():
        results = json.loads(saved.read_text())
        if results["config"] != cfg.model_dump(mode="json"):
            raise SystemExit(f"{saved} was made with another configuration than {args.config!r}")
        if args.redeploy:
            again = [k for k in results["stages"] if k.startswith("exp3:") or k == "flywheel"]
            for k in again:
                del results["stages"][k]
            results.pop("flywheel", None)
        if args.rerun:
            forget_stages(results, args.rerun)
        _say(f"resuming {out}: {', '.join(results['stages']) or 'no stage'} done")
    elif args.redeploy or args.rerun:
        raise SystemExit("--redeploy and --rerun go with --resume: they change a saved run")
    else:
        if out.exists():
            shutil.rmtree(out)
        out.mkdir(parents=True)
        results = {"config": cfg.model_dump(mode="json"), "started": time.time()}
    t0 = time.monotonic()
    # a stopped run (kill, a process manager) stops its cell too: the stages saved are kept
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(128 + signal.SIGTERM))
    with running_cell(out / "cell") as cell:
        _say(f"cell up; data in {cell.data_dir}")
        asyncio.run(run_all(cfg, cell, out, results, redeploy=args.redeploy))
    results["finished"] = time.time()
    saved.write_text(json.dumps(results, indent=1, default=str))
    md, page = render(results)
    (out / "report.md").write_text(md)
    (out / "report.html").write_text(page)
    _say(f"done in {time.monotonic() - t0:.0f} s: {out / 'report.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
