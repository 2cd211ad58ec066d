"""The experiments' baseline collectors, registered with the orchestrator by import path
(``Z2S_ORCHESTRATOR_COLLECTORS='["experiments.baselines:SCRIPTED",
"experiments.baselines:TELEOP"]'``, which :mod:`experiments.launched_cell` sets).

- ``scripted``: the plan's collection and reset routines looped once per episode with no
  verification, no retries and no language; the monitoring operator restores by hand what a
  reset leaves unusable.
- ``teleop``: a stand-in for a person teleoperating: sets each scene up, demonstrates it, and
  redoes a demonstration they saw fail (each try recorded and charged: the demonstration's
  duration plus the set-up overhead), with the person's own hands (:mod:`experiments.teleop`:
  grasps chosen from what they see, a person's pace; measured by ``bench reliability
  --teleop``).

Both are sim-only: the set-up and "what the person sees" read the simulator.
"""

from __future__ import annotations

import asyncio
import logging
import time
from pathlib import Path

from experiments.teleop import teleoperate
from schemas import endpoints as ep
from schemas.criteria import ResetMode
from schemas.journal import AttemptStarted, HumanTime, HumanWork, VerdictRecorded
from schemas.run import PhaseKind, Plan, episode_id
from schemas.sim import GroundTruthRequest, ObjectPlacement, PlaceRequest, SettleRequest
from schemas.verification import Verdict, VerdictValue
from services.bus import Bus, RpcError
from services.orchestrator.api import CollectorContext, CommandOutcome
from z2s.journal import RunRecord
from z2s.reset_layout import layout_seed, scatter_reset, scattered

__all__ = ["SCRIPTED", "TELEOP", "ScriptedCollector", "TeleopCollector"]

log = logging.getLogger("z2s.experiments")

TELEOP_TRIES = 5  # demonstrations a teleoperator makes at most for one episode
FINAL_WAIT_S = 15.0  # how long the person waits for the recorder (to start, to take the end)
RECORDER_START_S = 0.2  # its camera streams join a moment after it opens the log


def _unverified(why: str) -> Verdict:
    return Verdict(verdict=VerdictValue.unknown, prompt="", justification=why)


async def _demonstrate(
    ctx: CollectorContext, name: str, k: int, attempt: int, by_hand: bool = False
) -> tuple[CommandOutcome, int]:
    """Journal the attempt's start and run the plan's collection routine once: on the cell's
    own grasping, or (``by_hand``) teleoperated by the stand-in."""
    rec = ctx.rec
    assert rec.plan is not None
    ctx.at(PhaseKind.collect, attempt)
    ctx.log(
        AttemptStarted(
            phase=PhaseKind.collect,
            k=k,
            attempt=attempt,
            applied=[],
            collection=rec.plan.collection_criterion,
            reset=rec.plan.reset_criterion,
        )
    )
    ctx.emit(
        "attempt",
        f"collect {k + 1}/{rec.create.target_episodes} ({name})",
        phase="collect",
        k=k,
        attempt=attempt,
    )
    if by_hand:  # a person moves at once (the cell plans first): the recorder starts first
        await _recording(ctx, episode_id(rec.run_id, k, attempt))
    started = time.time_ns()
    if by_hand:
        tasks = list(rec.plan.collection)
        return await teleoperate(ctx.bus, tasks, SettleRequest().seconds), started
    return await ctx.command(list(rec.plan.collection)), started


def _record(
    ctx: CollectorContext,
    k: int,
    attempt: int,
    out: CommandOutcome,
    verdict: Verdict,
    started: int,
    counted: bool,
) -> str:
    episode = ctx.episode_result(k, attempt, out, verdict, started)
    episode = episode.model_copy(update={"counted": counted})
    ctx.log(
        VerdictRecorded(
            phase=PhaseKind.collect,
            k=k,
            attempt=attempt,
            collected=counted,
            timing={"robot_s": out.robot_s},
            verdict=verdict,
            episode=episode,
        )
    )
    ctx.emit(
        "episode",
        episode.episode_id,
        outcome=episode.outcome_label.value,
        counted=counted,
        result=episode.model_dump(mode="json"),
    )
    return episode.episode_id


async def _recorder_wrote(path: Path, what: str) -> bool:
    """Wait until the recorder has written ``path``; False after ``FINAL_WAIT_S`` (a recorder
    that is down: the person goes on)."""
    deadline = time.monotonic() + FINAL_WAIT_S
    while not path.exists():
        if time.monotonic() > deadline:
            log.warning("the recorder has not written %s; going on", what)
            return False
        await asyncio.sleep(0.02)
    return True


async def _recording(ctx: CollectorContext, eid: str) -> None:
    """Wait until the recorder has opened the episode's log (it records from then on)."""
    path = ctx.rec.folder / "episodes" / eid / "episode.mcap"
    if await _recorder_wrote(path, f"the log of {eid}"):
        await asyncio.sleep(RECORDER_START_S)


async def _final_taken(ctx: CollectorContext, episode_id: str) -> None:
    """Wait until the recorder has taken the episode's final scene (its ``final/`` state),
    so that the person setting the next scene up by hand does not change it first."""
    path = ctx.rec.folder / "episodes" / episode_id / "final" / "ground_truth.json"
    await _recorder_wrote(path, f"the final state of {episode_id}")


class ScriptedCollector:
    """The report's scripted baseline: collect once, reset once, never check either."""

    name = "scripted"

    async def episode(self, ctx: CollectorContext, k: int) -> None:
        rec = ctx.rec
        assert rec.plan is not None
        attempt = rec.attempts_total.get((PhaseKind.collect.value, k), 0) + 1
        out, started = await _demonstrate(ctx, self.name, k, attempt)
        verdict = _unverified("not verified (scripted collector)")
        await _final_taken(ctx, _record(ctx, k, attempt, out, verdict, started, True))
        # the scripted reset routine, once; its reset is never checked, so the plan's scatter
        # applies whatever the criterion says
        ctx.at(PhaseKind.reset, 1)
        tasks = scatter_reset(
            rec.plan, ResetMode.all_outside, list(rec.plan.reset), layout_seed(rec.run_id, k)
        )
        reset = await ctx.command(tasks)
        fixed = False
        try:  # the watching operator restores what the reset left unusable
            truth = await ctx.bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())
            if any(o.container or not o.on_table for o in truth.objects):
                await ctx.restore_by_hand()
                ctx.log(
                    HumanTime(
                        what=HumanWork.physical,
                        duration_s=rec.create.human_time.physical_intervention_s,
                    )
                )
                fixed = True
        except RpcError as exc:
            log.warning("the monitor could not see the scene: %s", exc)
        ctx.log(
            VerdictRecorded(
                phase=PhaseKind.reset,
                k=k,
                attempt=1,
                collected=True,
                timing={"robot_s": reset.robot_s},
                verdict=_unverified(
                    "not verified; " + ("restored by hand" if fixed else "left as the routine did")
                ),
                episode=None,
            )
        )


class TeleopCollector:
    """A capable person teleoperating: sets the scene up, demonstrates, redoes a failure."""

    name = "teleop"

    async def episode(self, ctx: CollectorContext, k: int) -> None:
        rec = ctx.rec
        assert rec.plan is not None
        model = rec.create.human_time
        first = rec.attempts_total.get((PhaseKind.collect.value, k), 0) + 1
        for attempt in range(first, TELEOP_TRIES + 1):
            if rec.create.scenario is not None and (k > 0 or attempt > 1):
                await self._set_up(ctx.bus, rec.plan, rec, k, attempt)
            out, started = await _demonstrate(ctx, self.name, k, attempt, by_hand=True)
            done = True
            if attempt < TELEOP_TRIES:
                done = await self._looks_done(ctx.bus, rec.plan)
            verdict = _unverified(
                "not verified (teleop collector)"
                + ("" if done else "; the demonstrator saw it fail and does it again")
            )
            ctx.log(HumanTime(what=HumanWork.teleoperation, duration_s=out.robot_s))
            ctx.log(HumanTime(what=HumanWork.physical, duration_s=model.teleop_overhead_s))
            await _final_taken(ctx, _record(ctx, k, attempt, out, verdict, started, done))
            if done:
                return

    @staticmethod
    async def _set_up(bus: Bus, plan: Plan, rec: RunRecord, k: int, attempt: int) -> None:
        """The demonstrator sets the scene up by hand: with a reset scatter, a layout from the
        same distribution the verified loop's resets produce; without, a fresh placement."""
        assert rec.create.scenario is not None
        try:
            if plan.reset_scatter_m > 0 and plan.reset_criterion.original_xy_m:
                truth = await bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())
                yaw = {o.name: o.yaw_rad for o in truth.objects}
                targets = scattered(
                    plan.reset_criterion.original_xy_m,
                    plan.container_xy_m,
                    plan.reset_scatter_m,
                    layout_seed(rec.run_id, k, attempt),
                )
                placements = [
                    ObjectPlacement(name=n, x_m=x, y_m=y, yaw_rad=yaw.get(n, 0.0))
                    for n, (x, y) in targets.items()
                ]
                await bus.call(ep.SIM_PLACE, PlaceRequest(placements=placements))
                return
            seed = rec.create.scenario.seed + k + 1000 * (attempt - 1)
            await bus.call(ep.SIM_RESET, rec.create.scenario.model_copy(update={"seed": seed}))
        except RpcError as exc:
            log.warning("teleop scene set-up failed: %s", exc)

    @staticmethod
    async def _looks_done(bus: Bus, plan: Plan) -> bool:
        """What a person demonstrating sees: every object mostly in its container. A person
        who cannot see the scene assumes the demonstration failed and does it again."""
        try:
            truth = await bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest())
        except RpcError as exc:
            log.warning("the demonstrator cannot see the scene: %s", exc)
            return False
        states = {o.name: o for o in truth.objects}
        c = plan.collection_criterion
        return all(
            (o := states.get(n)) is not None
            and o.container == c.container_of(n)
            and o.fraction_inside > 0.5
            for n in c.objects
        )


SCRIPTED = ScriptedCollector()
TELEOP = TeleopCollector()
