"""The simulated operator: watches a run through the gateway, confirms the plan and answers
each ALERT from the phone's path (the signed webhook), with the scenario's sentence for the
failure it sees. Its time is charged by the orchestrator with the run's human-time model,
exactly as a person's would be."""

from __future__ import annotations

import asyncio
import json
import time
import uuid
from dataclasses import dataclass, field
from typing import Any

import httpx
from tqdm import tqdm

from experiments.launched_cell import Cell
from schemas.run import PhaseKind
from schemas.scenario import Scenario
from services.gateway.api import sign

__all__ = ["AlertLog", "SimulatedOperator"]

PHYSICAL = "I put the objects back myself"
SENDER = "simulated-operator"


@dataclass
class AlertLog:
    phase: str
    reasons: list[str]
    mode: str | None  # the scenario failure mode it matched
    said: list[str] = field(default_factory=list)
    replies: list[str] = field(default_factory=list)


class SimulatedOperator:
    def __init__(self, cell: Cell, scenario: Scenario, max_alerts: int = 60) -> None:
        self.cell = cell
        self.scenario = scenario
        self.max_alerts = max_alerts
        self.alerts: list[AlertLog] = []
        self._answered: set[str] = set()
        self.headers = {"Authorization": f"Bearer {cell.token}"}

    async def _say(self, web: httpx.AsyncClient, text: str) -> str:
        body = json.dumps(
            {"delivery_id": uuid.uuid4().hex, "sender": SENDER, "text": text}
        ).encode()
        ts = str(int(time.time()))
        r = await web.post(
            "/webhooks/generic",
            content=body,
            headers={
                "Content-Type": "application/json",
                "X-Z2S-Timestamp": ts,
                "X-Z2S-Signature": sign(self.cell.webhook_secret, ts, body),
            },
        )
        r.raise_for_status()
        return str(r.json()["reply"])

    async def drive(
        self,
        run_id: str,
        plan_edit: dict[str, Any] | None = None,
        timeout_s: float = 7200,
        label: str = "",
    ) -> dict[str, Any]:
        """Follow ``run_id`` to its end, with a progress bar on stderr (episodes done of the
        target, elapsed, ETA, ALERTs answered); returns the final RunPublic (JSON)."""
        async with httpx.AsyncClient(
            base_url=self.cell.gateway_url, headers=self.headers, timeout=180
        ) as web:
            deadline = time.monotonic() + timeout_s
            answered: set[int] = set()
            bar: tqdm[Any] | None = None
            while True:
                run = (await web.get(f"/runs/{run_id}")).json()
                state = run["state"]
                if bar is None:
                    bar = tqdm(total=run["target_episodes"], desc=label or run_id, unit="episode")
                bar.update(run["episodes_done"] - bar.n)
                bar.set_postfix_str(f"{state}, {len(self.alerts)} alerts", refresh=False)
                if state in ("DONE", "ABORTED"):
                    bar.close()
                    return dict(run)
                if time.monotonic() > deadline:
                    await web.post(f"/runs/{run_id}/abort", json={"reason": "experiment timeout"})
                    continue
                if state == "AWAIT_CONFIRM":
                    if plan_edit is not None:  # the expert's edited plan, through the REST API
                        r = await web.post(f"/runs/{run_id}/confirm", json={"plan": plan_edit})
                        r.raise_for_status()
                    else:
                        await self._say(web, "/confirm")
                elif state == "AWAIT_FEEDBACK" and run["alert"]["raised_ns"] not in answered:
                    answered.add(run["alert"]["raised_ns"])
                    if len(self.alerts) >= self.max_alerts:
                        await web.post(f"/runs/{run_id}/abort", json={"reason": "too many alerts"})
                        continue
                    await self._answer(web, run["alert"])
                await asyncio.sleep(0.3)

    async def _answer(self, web: httpx.AsyncClient, alert: dict[str, Any]) -> None:
        phase = PhaseKind(alert["phase"])
        mode = self.scenario.failure_mode(phase, alert["reasons"])
        entry = AlertLog(
            phase=phase.value, reasons=alert["reasons"], mode=mode.name if mode else None
        )
        self.alerts.append(entry)
        # a failure already answered in words that comes back is not a language problem (the
        # rule is stored; saying it again would not help): the scene itself needs a hand
        repeat = mode is not None and mode.name in self._answered
        for sentence in mode.sentences if mode and not repeat else []:
            entry.said.append(sentence)
            entry.replies.append(await self._say(web, sentence))
            if entry.replies[-1].startswith("Understood"):
                self._answered.add(mode.name)  # type: ignore[union-attr]
                return
        # a physical-only failure, one the scenario does not name, or words that did not land:
        # the operator walks over and puts the scene back
        entry.said.append(PHYSICAL)
        entry.replies.append(await self._say(web, PHYSICAL))

    def alerts_per_mode(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for a in self.alerts:
            key = a.mode or "unmatched"
            out[key] = out.get(key, 0) + 1
        return out
