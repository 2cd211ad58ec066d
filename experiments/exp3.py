"""Experiment 3: is the data good for learning? And the flywheel round.

Each source's delivered episodes are exported as a LeRobot training set
(``services.recording.consolidate.write_dataset``), a keyframe visuomotor policy is trained on
each by behaviour cloning (``services.policy.model``), and each policy is deployed through the
policy service with no agent, verifier or memory: ``trials`` fresh scenes from the placement
distribution the collection covered (episode 0's layout with each object scattered within the
scenario's ``reset_scatter_m``, ``z2s.reset_layout``; seeds never used for
collection), success by the human criterion.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow.parquet as pq

from experiments.common import ground_truth, reset_scene, run_tasks
from experiments.exp1 import SourceRun
from schemas import endpoints as ep
from schemas.manipulation import PickPlaceTask, TaskBatch
from schemas.policy import PolicyLoad
from schemas.scenario import Scenario
from schemas.sim import (
    Arm,
    ObjectPlacement,
    PlaceRequest,
    SceneInfoRequest,
)
from services.bus import Bus
from services.policy.api import KeyframePolicy, extract_samples, load_policy, save_policy, train
from services.recording.api import Selection, write_dataset
from z2s.dataset import data_file
from z2s.reset_layout import scattered
from z2s.robot.ik import ArmIK
from z2s.stats import wilson

__all__ = [
    "DEPLOY_SEED",
    "dataset_stats",
    "deploy",
    "deployment_scene",
    "export",
    "fit",
]

DEPLOY_SEED = 10_000  # deployment layouts: seeded by DEPLOY_SEED + trial, never collected
YAW_SPREAD_RAD = 0.3  # resets set objects down turned a little; so do deployment layouts


async def deployment_scene(bus: Bus, scenario: Scenario, trial: int) -> None:
    """The scenario's episode-0 scene, its objects laid out afresh within the reset scatter."""
    await reset_scene(bus, scenario.reset(0))
    info = await bus.call(ep.SIM_SCENE_INFO, SceneInfoRequest())
    truth = await ground_truth(bus)
    start = {o.name: (o.position_m[0], o.position_m[1]) for o in truth.objects}
    yaw = {o.name: o.yaw_rad for o in truth.objects}
    seed = DEPLOY_SEED + trial
    targets = scattered(start, dict(info.container_centers_m), scenario.reset_scatter_m, seed)
    rng = np.random.default_rng(seed)
    placements = [
        ObjectPlacement(
            name=n, x_m=x, y_m=y, yaw_rad=yaw[n] + rng.uniform(-YAW_SPREAD_RAD, YAW_SPREAD_RAD)
        )
        for n, (x, y) in targets.items()
    ]
    await bus.call(ep.SIM_PLACE, PlaceRequest(placements=placements))


def export(runs: list[SourceRun], out: Path) -> tuple[Path, int]:
    kept = sorted(
        (pair for r in runs for pair in r.training_episodes()),
        key=lambda p: (p[1].run_id, p[1].episode_id),
    )
    manifest = out / "manifest.json"  # written last: the export is complete
    if manifest.is_file():
        done = [e["episode_id"] for e in json.loads(manifest.read_text())["episodes"]]
        if done == [ep.episode_id for _, ep in kept]:
            return out, len(kept)  # a resumed run: these very episodes were exported already
    instructions = {r.run_id: str(r.public.get("instruction", "")) for r in runs}
    sel = Selection(
        kept=kept,
        rejected={},
        stale=[],
        instructions=instructions,
        rule="the episodes each source delivers: verified ones for Zero2Skill and the policy "
        "loop, every completed one for an unverified collector",
    )
    write_dataset(sel, out)
    return out, len(kept)


def dataset_stats(dataset: Path, run: SourceRun) -> dict[str, Any]:
    """What a policy learns from, compared across sources: how many pick-and-places the
    trainer finds per episode, how widely the grasps spread over the table, how smooth the
    arm's motion is, and how many episodes are retries from a scene an earlier try left."""
    samples = extract_samples(dataset)
    ik = ArmIK()
    bases = samples.calibration.T_world_base
    grasps = np.array(
        [
            (bases["left" if a == 0 else "right"] @ ik.fk(kf[1].astype(float)))[:3, 3]
            for a, kf in zip(samples.arm, samples.keyframes, strict=True)
        ]
    ).reshape(-1, 3)
    table = pq.read_table(data_file(dataset))
    states = np.asarray(table.column("observation.state").to_pylist(), np.float64)
    episode = np.asarray(table.column("episode_index").to_pylist())
    jerks = []
    for e in np.unique(episode):
        q = states[episode == e][:, :12]
        if len(q) > 3:
            jerks.append(float(np.abs(np.diff(q, n=3, axis=0)).max(axis=1).mean()))
    kept = run.training_episodes()
    return {
        "episodes": len(np.unique(episode)),
        "pick_and_places": len(samples),
        "per_episode": len(samples) / max(1, len(np.unique(episode))),
        "grasp_spread_m": [float(v) for v in grasps[:, :2].std(axis=0)] if len(grasps) else [],
        "mean_jerk_rad": float(np.mean(jerks)) if jerks else None,
        "retries": sum(r.attempt > 1 for _, r in kept),
    }


def fit(
    dataset: Path, out: Path, iterations: int, seed: int, init: Path | None = None
) -> dict[str, Any]:
    samples = extract_samples(dataset)
    start: KeyframePolicy | None = load_policy(init) if init is not None else None
    model, info = train(samples, iterations=iterations, seed=seed, init=start)
    info["dataset"] = str(dataset)
    info["init"] = str(init) if init else None
    save_policy(model, out, info)
    return info


async def deploy(bus: Bus, scenario: Scenario, policy: Path, trials: int) -> dict[str, Any]:
    await bus.call(ep.POLICY_LOAD, PolicyLoad(path=str(policy)))
    successes, placed, rows = 0, 0, []
    for t in range(trials):
        await deployment_scene(bus, scenario, t)
        tasks = [
            PickPlaceTask(text_prompt=o, object=o, arm=Arm.left, x_place_m=0.0, y_place_m=0.0)
            for o in scenario.objects
        ]
        batch = await run_tasks(bus, TaskBatch(tasks=tasks), service="policy")
        truth = await ground_truth(bus)
        ok = scenario.human_criterion.success(truth, scenario.objects)
        n_in = sum(scenario.human_criterion.success(truth, [o]) for o in scenario.objects)
        successes += ok
        placed += n_in
        rows.append(
            {
                "trial": t,
                "success": ok,
                "objects_placed": n_in,
                "failures": [r.reason for r in batch.results if r.reason],
            }
        )
    return {
        "policy": str(policy),
        "trials": trials,
        "success": successes,
        "success_rate": successes / trials if trials else 0.0,
        "interval_95": wilson(successes, trials),
        "object_rate": placed / (trials * len(scenario.objects)) if trials else 0.0,
        "rows": rows,
    }
