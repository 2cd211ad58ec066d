"""A run's summary, computed from its journal (never from counters kept on the side).

TpHM (trajectories per human minute) = successful episodes / human working minutes, where
human working time is the sum of every operator interaction's duration (plan confirmation,
language interventions, physical interventions) plus monitoring (a fraction of wall time).
"""

from __future__ import annotations

import time

from schemas.run import OutcomeLabel, RunSummary
from services.orchestrator.journal import RunRecord

__all__ = ["summarize"]


def summarize(rec: RunRecord, now_ns: int | None = None) -> RunSummary:
    end = rec.ended_ns or now_ns or time.time_ns()
    wall = max(0.0, (end - rec.created_ns) / 1e9)
    eps = rec.episodes
    successful = sum(e.counted for e in eps)
    failed = sum(e.outcome_label is OutcomeLabel.failure for e in eps)
    unknown = sum(e.outcome_label is OutcomeLabel.unknown for e in eps)
    interactions = sum(d for _, d in rec.human)
    human = interactions + rec.create.human_time.monitoring_fraction * wall
    return RunSummary(
        attempted_episodes=len(eps),
        successful_episodes=successful,
        failed_episodes=failed,
        unknown_episodes=unknown,
        wall_time_s=wall,
        human_time_s=human,
        teleoperation_time_s=0.0,
        alerts=rec.alerts,
        language_interventions=sum(w == "language" for w, _ in rec.human),
        physical_interventions=sum(w == "physical" for w, _ in rec.human),
        collection_success_rate=successful / len(eps) if eps else 0.0,
        tphm=successful / (human / 60.0) if human > 0 else 0.0,
    )
