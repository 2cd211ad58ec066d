"""Session benchmark: one verified session in sim the way a user runs one, and where its time
and CPU go.

``python -m bench session [--episodes N] [--json]``: the whole cell up (``services.launch``,
what ``make up`` starts: the default perception and verifier, recording on), a run of N
episodes of a two-object scene started over REST, its plan confirmed relaxed as an operator
would (any part inside counts, a reset is done once every object is out), an ALERT answered by
putting the scene back by hand. Measured from the confirmation to the run's end: the wall
time, the wall time per episode, and the CPU seconds per episode of each service (the kernel's
counters of its processes, helpers included). Each stage's share of the cell's CPU is taken
from the services that do it: render and physics both run in the sim driver, so they are one
stage here; the bus is the router's CPU (each service's own encode and decode is counted with
the service). With ``--json`` one JSON object comes last::

    {"episodes", "wall_s", "wall_s_per_episode", "cpu_s_per_episode",
     "by_service": {service: CPU s per episode}, "by_stage": {stage: share of the CPU}}
"""

from __future__ import annotations

import argparse
import asyncio
import json
import tempfile
import time
from pathlib import Path
from typing import Any

import httpx

from bench.harness import print_table
from experiments.launched_cell import Cell, running_cell
from schemas.run import RunCreate
from schemas.sim import SceneReset

__all__ = ["STAGES", "main", "session", "stage_shares"]

OBJECTS = ["banana", "avocado"]  # two objects into the basket (the two-object episode)
SEED = 1
# stage -> the services whose CPU it is (what is left over is the orchestration and the rest)
STAGES = {
    "sim (render + physics)": ("sim",),
    "perception": ("perception",),
    "grasp planning": ("grasp",),
    "motion": ("motion",),
    "verification": ("verification",),
    "recording": ("recording",),
    "bus (router)": ("router",),
}
REST = "orchestration and the rest"


def stage_shares(by_service: dict[str, float]) -> dict[str, float]:
    """Each stage's share of the total CPU (the shares sum to 1)."""
    total = sum(by_service.values()) or 1.0
    out = {st: sum(by_service.get(s, 0.0) for s in svcs) / total for st, svcs in STAGES.items()}
    out[REST] = max(0.0, 1.0 - sum(out.values()))
    return out


async def _drive(cell: Cell, episodes: int, timeout_s: float) -> tuple[dict[str, Any], float]:
    """Start the run, confirm it relaxed, answer ALERTs by hand; its last status and wall."""
    headers = {"Authorization": f"Bearer {cell.token}"}
    async with httpx.AsyncClient(base_url=cell.gateway_url, headers=headers, timeout=180) as web:
        create = RunCreate(
            target_episodes=episodes,
            scenario=SceneReset(scene="basket", objects=OBJECTS, seed=SEED),
        )
        r = await web.post("/runs", json=create.model_dump(mode="json"))
        r.raise_for_status()
        run_id = r.json()["run_id"]
        while (run := (await web.get(f"/runs/{run_id}")).json())["state"] != "AWAIT_CONFIRM":
            await asyncio.sleep(0.2)
        plan = run["plan"]
        plan["collection_criterion"]["containment"] = "partly"
        plan["reset_criterion"]["mode"] = "all_outside"
        t0 = time.monotonic()
        (await web.post(f"/runs/{run_id}/confirm", json={"plan": plan})).raise_for_status()
        answered: set[int] = set()
        while (run := (await web.get(f"/runs/{run_id}")).json())["state"] not in (
            "DONE",
            "ABORTED",
        ):
            if time.monotonic() - t0 > timeout_s:
                await web.post(f"/runs/{run_id}/abort", json={"reason": "benchmark timeout"})
            elif run["state"] == "AWAIT_FEEDBACK" and run["alert"]["raised_ns"] not in answered:
                answered.add(run["alert"]["raised_ns"])
                reply = {"utterance": "I put the scene back by hand", "physical_reset": True}
                await web.post(f"/runs/{run_id}/feedback", json=reply)
            await asyncio.sleep(0.2)
        return dict(run), time.monotonic() - t0


def session(episodes: int, timeout_s: float = 3600.0) -> dict[str, Any]:
    """One session on a fresh cell; the measures (the JSON object the benchmark prints)."""
    with tempfile.TemporaryDirectory(prefix="z2s-bench-session-") as tmp:
        t_up = time.monotonic()
        with running_cell(Path(tmp), name="benchsession") as cell:
            up_s = time.monotonic() - t_up
            cpu0 = cell.cpu_seconds()
            run, wall = asyncio.run(_drive(cell, episodes, timeout_s))
            cpu1 = cell.cpu_seconds()
    used = {k: max(0.0, v - cpu0.get(k, 0.0)) for k, v in cpu1.items()}
    by_service = {k: round(v / episodes, 3) for k, v in sorted(used.items(), key=lambda kv: -kv[1])}
    s = run["summary"]
    return {
        "episodes": episodes,
        "state": run["state"],
        "successful": s["successful_episodes"],
        "alerts": s["alerts"],
        "cell_up_s": round(up_s, 1),
        "wall_s": round(wall, 1),
        "wall_s_per_episode": round(wall / episodes, 2),
        "cpu_s_per_episode": round(sum(used.values()) / episodes, 2),
        "by_service": by_service,
        "by_stage": {k: round(v, 3) for k, v in stage_shares(used).items()},
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench session", description=__doc__)
    p.add_argument("--episodes", type=int, default=10, help="target episodes of the run")
    p.add_argument("--json", action="store_true", help="print one JSON object last")
    args = p.parse_args(argv)
    if args.episodes < 1:
        p.error("--episodes must be at least 1")
    out = session(args.episodes)
    print_table(
        f"Session: {out['episodes']} episodes of {' + '.join(OBJECTS)} into the basket, over REST,"
        " recording on (the whole cell, its default perception and verifier)",
        ["measure", "value"],
        [
            ["final state", out["state"]],
            ["episodes counted", f"{out['successful']}/{out['episodes']}"],
            ["alerts", out["alerts"]],
            ["cell start (s)", out["cell_up_s"]],
            ["wall time (s)", out["wall_s"]],
            ["wall per episode (s)", out["wall_s_per_episode"]],
            ["CPU per episode (s)", out["cpu_s_per_episode"]],
        ],
    )
    print_table(
        "CPU per episode by service (s)",
        ["service", "CPU s / episode"],
        list(out["by_service"].items()),
    )
    print_table(
        "Share of the cell's CPU by stage",
        ["stage", "share"],
        [[k, f"{v:.1%}"] for k, v in out["by_stage"].items()],
    )
    if args.json:
        print(json.dumps(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
