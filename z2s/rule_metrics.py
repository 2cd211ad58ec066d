"""What each Corrective Memory rule did in a run, from the run's journal: how often it fired,
how the phase it applies to went before it and with it, and whether the ALERT it answered came
back. Read by the run report and the gateway's run page.

- ``fired``: attempts whose round applied the rule.
- ``before`` / ``with_rule``: passed / judged attempts of the rule's phase(s) before the rule
  first applied, and of the attempts that applied it.
- ``answered``: the reasons of the ALERT just before the rule first applied (the failure it was
  given for); ``recurred``: later ALERTs of the same phase with the same reasons (target 0);
  ``avoided``: later phase instances (episodes or resets) that applied the rule and ended
  without an ALERT: each would have met that failure again had the rule not been there, the
  report's assumption of a systematic failure.
"""

from __future__ import annotations

from collections.abc import Sequence

from schemas.journal import Alert, AttemptStarted, JournalEntry, VerdictRecorded
from schemas.run import RuleStats

__all__ = ["rule_metrics"]


def rule_metrics(entries: Sequence[JournalEntry]) -> list[RuleStats]:
    """One row per rule that applied at least once, in the order they first applied."""
    # the rules each (phase, k, attempt) applied, and the verdicts and alerts in order
    applied_at: dict[tuple[str, int, int], list[str]] = {}
    first: dict[str, int] = {}  # rule -> index of the first entry that applied it
    for i, e in enumerate(entries):
        if isinstance(e, AttemptStarted) and e.applied:
            applied_at[(e.phase.value, e.k, e.attempt)] = list(e.applied)
            for r in e.applied:
                first.setdefault(r, i)
    out = {r: RuleStats(rule_id=r) for r in sorted(first, key=lambda r: first[r])}
    alerted = {(e.phase.value, e.k) for e in entries if isinstance(e, Alert)}
    for r, m in out.items():
        judged_before = passed_before = judged_with = passed_with = 0
        instances: set[tuple[str, int]] = set()
        last_alert: list[str] = []
        for key, rules in applied_at.items():
            if r in rules:
                m.fired += 1
                if key[0] not in m.phases:
                    m.phases.append(key[0])
        for i, e in enumerate(entries):
            if isinstance(e, Alert) and i < first[r]:
                last_alert = [e.phase.value, *e.alert.reasons]
            if not isinstance(e, VerdictRecorded) or e.cell_fault:
                continue
            key = (e.phase.value, e.k, e.attempt)
            rules = applied_at.get(key, [])
            if r in rules:
                judged_with += 1
                passed_with += e.verdict.passed
                instances.add((e.phase.value, e.k))
        for i, e in enumerate(entries):
            if i >= first[r] or not isinstance(e, VerdictRecorded) or e.cell_fault:
                continue
            if e.phase.value in m.phases:
                judged_before += 1
                passed_before += e.verdict.passed
        m.before = (passed_before, judged_before)
        m.with_rule = (passed_with, judged_with)
        if last_alert:
            m.answered = last_alert[1:]
            m.recurred = sum(
                1
                for i, e in enumerate(entries)
                if i > first[r]
                and isinstance(e, Alert)
                and e.phase.value == last_alert[0]
                and list(e.alert.reasons) == m.answered
            )
        m.avoided = sum(1 for inst in instances if inst not in alerted)
    return list(out.values())
