"""What an operator does in the e2e runs that need one episode done: start it over REST,
review the plan (relaxed, so only the cell's competence counts), put the scene back by hand if
an ALERT asks for it, and wait for the end."""

from __future__ import annotations

import time
from typing import Any

import httpx

from schemas.run import RunCreate
from schemas.sim import FailureKnobs, SceneReset

__all__ = ["one_episode"]


def one_episode(api: httpx.Client, timeout_s: float = 400) -> dict[str, Any]:
    """A 1-episode run (banana, basket, seed 2) to its end; returns the run's last status."""
    create = RunCreate(
        target_episodes=1,
        scenario=SceneReset(scene="basket", objects=["banana"], seed=2, knobs=FailureKnobs()),
    )
    r = api.post("/runs", json=create.model_dump(mode="json"), timeout=180)
    assert r.status_code == 201, r.text
    run_id = r.json()["run_id"]
    while (run := api.get(f"/runs/{run_id}").json())["state"] != "AWAIT_CONFIRM":
        time.sleep(0.25)
    plan = api.get(f"/runs/{run_id}/plan").json()
    plan["collection_criterion"]["containment"] = "partly"  # reviewed and relaxed
    plan["reset_criterion"]["mode"] = "all_outside"
    r = api.post(f"/runs/{run_id}/confirm", json={"plan": plan})
    assert r.status_code == 200, r.text
    assert r.json()["plan"]["reset_criterion"]["mode"] == "all_outside"
    deadline = time.monotonic() + timeout_s
    while (run := api.get(f"/runs/{run_id}").json())["state"] not in ("DONE", "ABORTED"):
        if run["state"] == "AWAIT_FEEDBACK":  # the operator puts the scene back
            api.post(
                f"/runs/{run_id}/feedback",
                json={"utterance": "I reset it by hand", "physical_reset": True},
                timeout=60,
            )
        assert time.monotonic() < deadline, run
        time.sleep(0.5)
    out: dict[str, Any] = run
    return out
