"""Experiment 1 (the report's Table 1 and Table 4): the same task collected by Zero2Skill, a
scripted collector and a scripted-expert teleoperation stand-in, charged with one time model.

Each source is one real run through the gateway (``collector`` picks the loop); the simulated
operator confirms plans and answers ALERTs through the phone webhook. Every episode is then
labelled by the scenario's human criterion from its recorded final scene state.
"""

from __future__ import annotations

import asyncio
import dataclasses
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx

from experiments.common import EpisodeLabel, label_episodes
from experiments.launched_cell import Cell
from experiments.operator import SimulatedOperator
from schemas.retry import RETRY_LIMIT_DEFAULT
from schemas.run import EpisodeResult, RunCreate
from schemas.scenario import Scenario
from services.recording.api import METRICS, aggregate, load_stats

__all__ = ["SourceRun", "collect", "quality_row", "table1_row"]


@dataclass
class SourceRun:
    source: str
    run_id: str
    folder: Path
    public: dict[str, Any]
    labels: list[EpisodeLabel]
    alerts_by_mode: dict[str, int] = field(default_factory=dict)
    operator_log: list[dict[str, Any]] = field(default_factory=list)

    def journal(self) -> list[dict[str, Any]]:
        path = self.folder / "journal.jsonl"
        return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]

    def human_s_by_episode(self) -> tuple[float, dict[int, float]]:
        """The operator's charged seconds before the first episode (the plan's confirmation)
        and those of each target episode k: its tries' teleoperation and set-up, answers to
        its ALERTs, the restores it needed."""
        start, per, k = 0.0, dict[int, float](), None
        for e in self.journal():
            if e["kind"] == "attempt_started":
                k = int(e["k"])
            elif e["kind"] == "human":
                if k is None:
                    start += float(e["duration_s"])
                else:
                    per[k] = per.get(k, 0.0) + float(e["duration_s"])
        return start, per

    def timeline(self) -> list[dict[str, Any]]:
        """The run on the clock TpHM charges (Table 1's timeline): the robot's commanded
        seconds for each attempt and the operator's modelled seconds for each interaction,
        in the journal's order; teleoperation runs beside the robot, not after it, and a
        watching operator (monitoring) spans the whole run."""
        rows: list[dict[str, Any]] = []
        clock, teleop, watch = 0.0, 0.0, 0.0
        for e in self.journal():
            kind = e["kind"]
            if kind == "run_created":
                model = (e.get("create") or {}).get("human_time") or {}
                watch = float(model.get("monitoring_fraction", 0.0))
            elif kind == "human" and e["what"] == "teleoperation":
                teleop += float(e["duration_s"])
            elif kind == "human":
                d = float(e["duration_s"])
                rows.append({"lane": "human", "what": e["what"], "start_s": clock, "duration_s": d})
                clock += d
            elif kind == "verdict":
                d = float((e.get("timing") or {}).get("robot_s", 0.0))
                what = str(e.get("phase") or "collect")
                rows.append({"lane": "robot", "what": what, "start_s": clock, "duration_s": d})
                if teleop:
                    rows.append(
                        {
                            "lane": "human",
                            "what": "teleoperation",
                            "start_s": clock,
                            "duration_s": teleop,
                        }
                    )
                    teleop = 0.0
                clock += d
        if watch > 0:
            rows.append(
                {"lane": "human", "what": "monitoring", "start_s": 0.0, "duration_s": watch * clock}
            )
        return rows

    def phase_wall_s(self) -> dict[str, float]:
        """The run's wall seconds by what the loop was doing: commanding the cell (collection,
        reset), verifying, waiting on the operator (an ALERT to its answer), and the rest."""
        out = dict.fromkeys(("command_collect", "command_reset", "verify", "operator"), 0.0)
        entries = self.journal()
        alerted: int | None = None
        for e in entries:
            timing = e.get("timing") or {}
            if e["kind"] == "verdict":
                phase = "reset" if e.get("phase") == "reset" else "collect"
                out[f"command_{phase}"] += float(timing.get("command_s", 0.0))
                out["verify"] += float(timing.get("verify_s", 0.0))
            elif e["kind"] == "alert":
                alerted = int(e["t_ns"])
            elif e["kind"] == "feedback" and alerted is not None:
                out["operator"] += (int(e["t_ns"]) - alerted) / 1e9
                alerted = None
        wall = (int(entries[-1]["t_ns"]) - int(entries[0]["t_ns"])) / 1e9 if entries else 0.0
        out["other"] = max(0.0, wall - sum(out.values()))
        return out

    def within(self, budget_s: float) -> SourceRun:
        """The same run cut to the target episodes the operator had finished when their
        charged time reached ``budget_s`` (the plan's confirmation included)."""
        spent, per = self.human_s_by_episode()
        keep: set[int] = set()
        for k in sorted(per):
            spent += per[k]
            if spent > budget_s:
                break
            keep.add(k)
        labels = [lab for lab in self.labels if lab.result.episode_index in keep]
        return dataclasses.replace(self, labels=labels)

    def training_episodes(self) -> list[tuple[Path, EpisodeResult]]:
        """What this source delivers as training data: Zero2Skill (and the policy loop) its
        verified episodes; the teleoperator the demonstrations it kept (a failed try is redone,
        not kept); the scripted collector every episode it recorded, failed ones included,
        since nothing in its loop tells them apart."""
        out = []
        for lab in self.labels:
            ep = lab.result
            if not ep.recording_complete:
                continue
            if self.source in ("zero2skill", "policy"):
                keep = ep.counted and ep.outcome_label.value == "success"
            else:
                keep = ep.counted
            if keep:
                out.append((lab.folder, ep))
        return out


def expert_plan(plan: dict[str, Any], scenario: Scenario) -> dict[str, Any]:
    """The scripted expert's plan: the agent's, with what an expert knows from the start."""
    for task in plan["collection"]:
        obj = task.get("object") or task["text_prompt"]
        if obj in scenario.expert.prompts:
            task["text_prompt"] = scenario.expert.prompts[obj]
        if obj in scenario.expert.depth_offset_m:
            task["depth_offset_m"] = scenario.expert.depth_offset_m[obj]
    return plan


async def collect(
    cell: Cell,
    scenario: Scenario,
    source: str,
    episodes: int,
    retry_limit: int = RETRY_LIMIT_DEFAULT,
    instruction: str | None = None,
    max_alerts: int | None = None,
) -> SourceRun:
    human_time = scenario.human_time
    if source == "scripted":  # someone has to watch an unverified loop all along
        human_time = human_time.model_copy(update={"monitoring_fraction": 1.0})
    create = RunCreate(
        instruction=instruction or scenario.instruction,
        target_episodes=episodes,
        retry_limit=retry_limit,
        scenario=scenario.reset(0),
        collector=source,
        human_time=human_time,
    )
    headers = {"Authorization": f"Bearer {cell.token}"}
    async with httpx.AsyncClient(base_url=cell.gateway_url, headers=headers, timeout=180) as web:
        r = await web.post("/runs", json=create.model_dump(mode="json"))
        if r.status_code != 201:
            raise RuntimeError(f"{source} run refused ({r.status_code}): {r.text}")
        run_id = r.json()["run_id"]
        # the operator confirms the plan with the scenario's reset scatter (every source: one
        # placement distribution); the teleoperating expert adds what it knows
        while (run := (await web.get(f"/runs/{run_id}")).json())["plan"] is None:
            await asyncio.sleep(0.3)
        edit = {**run["plan"], "reset_scatter_m": scenario.reset_scatter_m}
        if scenario.reset_scatter_m > 0 and edit["reset_criterion"]["mode"] == "exact_positions":
            # a fresh layout each episode cannot also be every object back where it started:
            # the operator who asks for the scatter checks resets for "out of the container"
            edit["reset_criterion"] = {**edit["reset_criterion"], "mode": "all_outside"}
        if source == "teleop":
            edit = expert_plan(edit, scenario)
    limit = max_alerts if max_alerts is not None else 4 * episodes + 4
    operator = SimulatedOperator(cell, scenario, max_alerts=limit)
    final = await operator.drive(run_id, plan_edit=edit, label=f"{scenario.name} {source}")
    folder = Path(final["folder"])
    await _recorded(cell, run_id, folder)
    return SourceRun(
        source=source,
        run_id=run_id,
        folder=folder,
        public=final,
        labels=label_episodes(folder, scenario),
        alerts_by_mode=operator.alerts_per_mode(),
        operator_log=[a.__dict__ for a in operator.alerts],
    )


async def _recorded(cell: Cell, run_id: str, folder: Path, timeout_s: float = 120) -> None:
    """Wait until the recorder has closed every episode the journal knows (its result.json)."""
    headers = {"Authorization": f"Bearer {cell.token}"}
    async with httpx.AsyncClient(base_url=cell.gateway_url, headers=headers, timeout=60) as web:
        eps = (await web.get(f"/runs/{run_id}/episodes")).json()["episodes"]
    deadline = asyncio.get_running_loop().time() + timeout_s
    for ep in eps:
        path = folder / "episodes" / ep["episode_id"] / "result.json"
        while not path.exists():
            if asyncio.get_running_loop().time() > deadline:
                raise RuntimeError(f"the recorder never closed {ep['episode_id']}")
            await asyncio.sleep(0.2)


def table1_row(run: SourceRun) -> dict[str, Any]:
    s = run.public["summary"]
    # an episode is one of the K target trajectories; Zero2Skill may take several collection
    # attempts for one, an unverified collector takes exactly one. It succeeded when the
    # trajectory the source delivers for it (counted) is a success for the human labeller.
    targets = {lab.result.episode_index for lab in run.labels}
    good = {
        lab.result.episode_index for lab in run.labels if lab.result.counted and lab.human_success
    }
    attempted, ok = len(targets), len(good)
    human_min = s["human_time_s"] / 60
    modes = [m for m in run.alerts_by_mode if m != "unmatched"]
    return {
        "source": run.source,
        "run": run.run_id,
        "state": run.public["state"],
        "attempted": attempted,
        "collection_attempts": len(run.labels),
        "successful": ok,
        "failed": attempted - ok,
        "verifier_counted": sum(lab.result.counted for lab in run.labels)
        if run.source == "zero2skill"
        else None,
        "wall_time_s": s["wall_time_s"],
        "robot_time_s": s["robot_time_s"],
        "teleoperation_time_s": s["teleoperation_time_s"],
        "human_time_s": s["human_time_s"],
        "collection_success": ok / attempted if attempted else 0.0,
        "tphm": ok / human_min if human_min > 0 else 0.0,
        "alerts": s["alerts"],
        "language_interventions": s["language_interventions"],
        "physical_interventions": s["physical_interventions"],
        "alerts_per_failure_mode": (
            sum(run.alerts_by_mode[m] for m in modes) / len(modes) if modes else 0.0
        ),
    }


def quality_row(run: SourceRun) -> dict[str, Any]:
    """Table 4: recording-quality statistics of the episodes the source delivers."""
    stats = [s for f, _ in run.training_episodes() if (s := load_stats(f)) is not None]
    row: dict[str, Any] = {"source": run.source, "episodes": len(stats)}
    for name, get in METRICS:
        mean, std = aggregate([float(get(s)) for s in stats])
        row[name] = (mean, std)
    return row
