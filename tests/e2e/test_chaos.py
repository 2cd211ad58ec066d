"""Chaos at a small size: the whole cell under the launcher's supervisor, a real run, and a
service SIGKILLed in the middle of a collection phase. The run finishes with exactly K counted
episodes, none counted twice, every episode's MCAP readable, and the killed process back within
10 s. ``pytest -m chaos`` selects these; ``python -m bench chaos`` kills every process."""

from __future__ import annotations

from pathlib import Path

import pytest

from bench.chaos import chaos_trial

pytestmark = [pytest.mark.e2e, pytest.mark.chaos, pytest.mark.timeout(900)]

K = 2


@pytest.mark.parametrize("victim", ["motion", "recording"])
def test_a_service_killed_mid_phase_loses_no_episode_and_counts_none_twice(
    tmp_path: Path, victim: str
) -> None:
    r = chaos_trial(victim, tmp_path, K)
    assert r.finished, r
    assert r.back_s is not None, r
    assert r.back_s < 10.0, r
    assert (r.counted, r.duplicated, r.lost) == (K, 0, 0), r
    assert r.unreadable == 0, r
    # each episode has its result; only the one a killed recorder was writing may have lost
    # its unflushed start
    runs = list((tmp_path / "runs").glob("*/episodes/*"))
    assert runs, r
    assert all((e / "result.json").exists() for e in runs), runs
