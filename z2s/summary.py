"""A run's summary, computed from its journal (never from counters kept on the side).

TpHM (trajectories per human minute) = successful episodes / human working minutes, where
human working time is the sum of every operator interaction's duration (plan confirmation,
language interventions, physical interventions, teleoperation) plus monitoring: a fraction of
the time the operator has to watch, the longer of wall time and the robot's commanded time (in
a simulation faster than real time, the robot's time is what a real cell would take).
Successful episodes are the counted ones whose outcome is success; an unverified collector's
episodes are labelled ``unknown`` here and by a human afterwards (the experiment runner).
"""

from __future__ import annotations

import time

from schemas.journal import HumanWork
from schemas.run import OutcomeLabel, RunSummary
from z2s.journal import RunRecord

__all__ = ["summarize"]


def summarize(rec: RunRecord, now_ns: int | None = None) -> RunSummary:
    end = rec.ended_ns or now_ns or time.time_ns()
    wall = max(0.0, (end - rec.created_ns) / 1e9)
    eps = rec.episodes
    successful = sum(e.counted and e.outcome_label is OutcomeLabel.success for e in eps)
    failed = sum(e.outcome_label is OutcomeLabel.failure for e in eps)
    unknown = sum(e.outcome_label is OutcomeLabel.unknown for e in eps)
    interactions = sum(d for _, d in rec.human)
    watched = max(wall, rec.robot_time_s)
    human = interactions + rec.create.human_time.monitoring_fraction * watched
    return RunSummary(
        attempted_episodes=len(eps),
        successful_episodes=successful,
        failed_episodes=failed,
        unknown_episodes=unknown,
        wall_time_s=wall,
        robot_time_s=rec.robot_time_s,
        human_time_s=human,
        teleoperation_time_s=sum(d for w, d in rec.human if w is HumanWork.teleoperation),
        alerts=rec.alerts,
        language_interventions=sum(w is HumanWork.language for w, _ in rec.human),
        physical_interventions=sum(w is HumanWork.physical for w, _ in rec.human),
        collection_success_rate=successful / len(eps) if eps else 0.0,
        tphm=successful / (human / 60.0) if human > 0 else 0.0,
    )
