"""Orchestrator benchmark: a K=20 run on the embedded backends (2 objects, relaxed criteria as
an operator would confirm them, physical resets at ALERTs), its wall time and sim/wall ratio,
and the orchestrator's own overhead per phase attempt (journal, events, state machine: the time
not spent in the motion command or the verifier call), from the journal's timings.
"""

from __future__ import annotations

import asyncio
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from bench.harness import REPO, child_env, print_table, router
from schemas import endpoints as ep
from schemas.criteria import Containment, ResetMode
from schemas.journal import Alert, AttemptStarted, VerdictRecorded
from schemas.run import Feedback, PlanConfirm, RunCreate, RunPhase, RunPublic, RunQuery
from schemas.sim import GroundTruthRequest, SceneReset
from services.bus import Bus, BusSettings
from z2s.journal import Journal

CELL = "benchorch"
SERVICES = {
    "sim": "sim",
    "perception": "services.perception",
    "grasp": "services.grasp",
    "motion": "services.motion",
    "verification": "services.verification",
    "orchestrator": "services.orchestrator",
    "recording": "services.recording",
    "memory": "services.memory",
}


async def _run(bus: Bus, k: int) -> tuple[RunPublic, float, float]:
    run = await bus.call(
        ep.RUN_START,
        RunCreate(target_episodes=k, scenario=SceneReset(objects=["banana", "avocado"], seed=1)),
    )
    t0 = time.perf_counter()
    truth0 = await bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())
    while (
        st := await bus.call(ep.RUN_STATUS, RunQuery(run_id=run.run_id))
    ).state is not RunPhase.await_confirm:
        await asyncio.sleep(0.1)
    assert st.plan is not None
    plan = st.plan.model_copy(deep=True)
    plan.collection_criterion.containment = Containment.partly
    plan.reset_criterion.mode = ResetMode.all_outside
    await bus.call(ep.RUN_CONFIRM, PlanConfirm(run_id=run.run_id, plan=plan))
    while True:
        st = await bus.call(ep.RUN_STATUS, RunQuery(run_id=run.run_id))
        if st.state in (RunPhase.done, RunPhase.aborted):
            break
        if st.state is RunPhase.await_feedback:
            await bus.call(
                ep.RUN_FEEDBACK,
                Feedback(run_id=run.run_id, utterance="reset by hand", physical_reset=True),
            )
        await asyncio.sleep(0.2)
    wall = time.perf_counter() - t0
    truth1 = await bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())
    return st, wall, truth1.sim_time_s - truth0.sim_time_s


async def _cell_run(k: int, tmp: str, **settings: str) -> tuple[RunPublic, float, float]:
    """A K-episode run on a fresh cell of these services (``settings``: their environment)."""
    with router() as endpoint:
        env = child_env(Z2S_CELL=CELL, Z2S_ZENOH_CONNECT=endpoint, Z2S_DATA_DIR=tmp, **settings)
        procs = [
            subprocess.Popen([sys.executable, "-m", m], env=env, cwd=REPO)
            for m in SERVICES.values()
        ]
        try:
            async with Bus(
                BusSettings(cell=CELL, zenoh_connect=[endpoint]), "bench", declare_alive=False
            ) as bus:
                if await bus.watch_alive().wait_for(set(SERVICES), 90):
                    raise RuntimeError("services did not start")
                return await _run(bus, k)
        finally:
            for p in procs:
                p.send_signal(signal.SIGINT)
            for p in procs:
                p.wait(timeout=30)


async def speed(k: int = 5) -> None:
    """The loop's wall time with depth in the motion frames and without (the sim's default),
    the same K-episode run on one machine one after the other."""
    rows, per = [], {}
    for label, depth in (("depth in motion frames", "1"), ("RGB-only motion frames", "0")):
        with tempfile.TemporaryDirectory() as tmp:
            st, wall, sim = await _cell_run(k, tmp, Z2S_SIM_MOTION_DEPTH=depth)
        s = st.summary
        per[label] = wall / max(1, s.attempted_episodes)
        rows.append(
            [label, f"{s.successful_episodes}/{s.attempted_episodes}", wall, per[label], sim / wall]
        )
    print_table(
        f"Loop speed: K={k} runs (banana + avocado, basket), recording on",
        ["motion frames", "counted / attempted", "wall (s)", "wall per attempt (s)", "sim / wall"],
        rows,
    )
    a, b = per.values()
    print(f"wall per attempt, depth / RGB-only: {a / b:.2f}x")


async def main(k: int = 20) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        st, wall, sim = await _cell_run(k, tmp)
        entries = Journal(Path(st.folder) / "journal.jsonl").entries()
        from services.recording.api import consolidate

        t_exp = time.perf_counter()
        sel = consolidate([Path(st.folder)], Path(tmp) / "dataset")
        export_s = (time.perf_counter() - t_exp) / max(1, len(sel.kept))
    # overhead: the wall time between consecutive attempts not spent in the phase command
    # (motion chain + settle) or the verifier call: journaling, events, memory lookup, state
    starts = [e for e in entries if isinstance(e, AttemptStarted)]
    verdicts = [e for e in entries if isinstance(e, VerdictRecorded) and e.timing]
    timings = [v.timing for v in verdicts]
    overhead_ms: list[float] = []
    for a, b, v in zip(starts, starts[1:], verdicts, strict=False):
        gap = (b.t_ns - a.t_ns) / 1e9
        if not any(isinstance(e, Alert) and a.t_ns < e.t_ns < b.t_ns for e in entries):
            overhead_ms.append((gap - v.timing["command_s"] - v.timing["verify_s"]) * 1e3)
    overhead = np.array(overhead_ms)
    command = np.array([t["command_s"] for t in timings])
    verify = np.array([t["verify_s"] for t in timings]) * 1e3
    s = st.summary
    print_table(
        f"Orchestrator: K={k} run on the embedded backends (banana + avocado, basket)",
        ["measure", "value"],
        [
            ["final state", st.state.value],
            ["episodes counted / attempted", f"{s.successful_episodes}/{s.attempted_episodes}"],
            ["phase attempts (collect + reset)", len(timings)],
            ["alerts", s.alerts],
            ["run wall time (s)", wall],
            ["sim time (s)", sim],
            ["sim time / wall time", sim / wall],
            ["median phase command (motion chain, s)", float(np.median(command))],
            ["median verifier call (ms)", float(np.median(verify))],
            ["orchestrator overhead per attempt, median (ms)", float(np.median(overhead))],
            ["orchestrator overhead per attempt, p95 (ms)", float(np.percentile(overhead, 95))],
            ["episodes exported to LeRobot layout", len(sel.kept)],
            ["export time per episode (s)", export_s],
        ],
    )


if __name__ == "__main__":
    asyncio.run(main())
