"""Start and follow a run from a terminal, without the gateway.

    python -m services.orchestrator.cli run --episodes 5 --objects banana,pepper --yes
    python -m services.orchestrator.cli status [RUN_ID]
    python -m services.orchestrator.cli feedback RUN_ID "any part inside the basket counts"

``run`` prints the run's progress (phases, verdicts, alerts) until it ends; at an ALERT on a
terminal it asks for the operator's sentence. Exit code: 0 DONE, 1 ABORTED, 2 refused.
"""

from __future__ import annotations

import argparse
import asyncio
import sys

from schemas import endpoints as ep
from schemas.run import Feedback, PlanConfirm, RunCreate, RunPhase, RunPublic, RunQuery
from schemas.sim import FailureKnobs, SceneReset
from services.bus import Bus, BusSettings, RpcError
from services.bus.lifecycle import load_settings

__all__ = ["main", "start_run"]


async def start_run(bus: Bus, create: RunCreate) -> RunPublic:
    """The one entry point that starts a run (the gateway calls the same RPC)."""
    return await bus.call(ep.RUN_START, create)


async def _follow(bus: Bus, run: RunPublic, interactive: bool) -> int:
    async with bus.subscribe(ep.RUN_EVENTS, maxsize=256) as events:
        status = await bus.call(ep.RUN_STATUS, RunQuery(run_id=run.run_id))
        while status.state not in (RunPhase.done, RunPhase.aborted):
            try:
                ev = await events.next(2.0)
            except TimeoutError:
                status = await bus.call(ep.RUN_STATUS, RunQuery(run_id=run.run_id))
                continue
            if ev.run_id != run.run_id:
                continue
            print(f"[{ev.state.value:>14}] {ev.text}", flush=True)
            if ev.kind == "plan" and not run.plan:
                print("  plan written; confirm with: cli confirm", run.run_id)
            if ev.kind == "alert" and interactive:
                line = await asyncio.to_thread(input, "operator> ")
                await bus.call(
                    ep.RUN_FEEDBACK, Feedback(run_id=run.run_id, utterance=line or "retry")
                )
            if ev.kind == "summary":
                print(ev.data.summary)
            status = await bus.call(ep.RUN_STATUS, RunQuery(run_id=run.run_id))
    s = status.summary
    print(
        f"{status.state.value}: {s.successful_episodes}/{s.attempted_episodes} episodes, "
        f"{s.alerts} alerts, TpHM {s.tphm:.2f}; folder {status.folder}"
    )
    return 0 if status.state is RunPhase.done else 1


async def _main(args: argparse.Namespace) -> int:
    settings = load_settings(BusSettings)
    async with Bus(settings, "cli", declare_alive=False) as bus:
        if await bus.watch_alive().wait_for({"orchestrator"}, 15):
            print(
                "refused: the orchestrator is not running (start the cluster: make up)",
                file=sys.stderr,
            )
            return 2
        try:
            if args.cmd == "run":
                scenario = None
                if args.objects:
                    scenario = SceneReset(
                        scene=args.scene,
                        objects=args.objects.split(","),
                        seed=args.seed,
                        knobs=FailureKnobs(),
                    )
                run = await start_run(
                    bus,
                    RunCreate(
                        instruction=args.instruction,
                        target_episodes=args.episodes,
                        retry_limit=args.retries,
                        scenario=scenario,
                        auto_confirm=args.yes,
                    ),
                )
                print(f"run {run.run_id} started; folder {run.folder}")
                return await _follow(bus, run, sys.stdin.isatty())
            if args.cmd == "status":
                st = await bus.call(ep.RUN_STATUS, RunQuery(run_id=args.run_id))
                print(st.model_dump_json(indent=2, exclude={"plan"}))
                return 0
            if args.cmd == "confirm":
                st = await bus.call(ep.RUN_CONFIRM, PlanConfirm(run_id=args.run_id))
                print(st.state.value)
                return 0
            if args.cmd == "feedback":
                st = await bus.call(
                    ep.RUN_FEEDBACK, Feedback(run_id=args.run_id, utterance=args.text)
                )
                print(st.message)
                return 0
        except RpcError as exc:
            print(f"refused: {exc}", file=sys.stderr)
            return 2
    return 2


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="z2s")
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="start a collection run and follow it")
    r.add_argument("--instruction", default="learn to tidy the tabletop")
    r.add_argument("--episodes", "-K", type=int, default=3)
    r.add_argument("--retries", "-N", type=int, default=3)
    r.add_argument("--scene", default="basket")
    r.add_argument("--objects", default="", help="comma-separated; resets the sim scene first")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--yes", action="store_true", help="confirm the plan without review")
    s = sub.add_parser("status")
    s.add_argument("run_id", nargs="?")
    c = sub.add_parser("confirm")
    c.add_argument("run_id")
    f = sub.add_parser("feedback")
    f.add_argument("run_id")
    f.add_argument("text")
    return asyncio.run(_main(p.parse_args(argv)))


if __name__ == "__main__":
    raise SystemExit(main())
