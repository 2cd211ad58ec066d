"""Chaos at a small size: the whole cell under the launcher's supervisor, a real run, and a
service SIGKILLed in the middle of a collection phase. The run finishes with exactly K counted
episodes, none counted twice, every episode's MCAP readable, and the killed process back within
10 s. A full disk pauses the run with an infrastructure ALERT until there is room, and a memory
file edited into nonsense keeps the last good rules in force, its error naming the line.
``pytest -m chaos`` selects these; ``python -m bench chaos`` kills every process as well."""

from __future__ import annotations

from pathlib import Path

import pytest

from bench.chaos import can_mount_tmpfs, chaos_trial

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


def test_a_full_disk_pauses_the_run_until_there_is_room_and_corrupts_nothing(
    tmp_path: Path,
) -> None:
    why = can_mount_tmpfs()
    if why is not None:
        pytest.skip(why)
    r = chaos_trial("disk_full", tmp_path, 1)
    assert r.finished, r
    assert r.note.startswith("waiting for room on disk: disk full"), r  # the ALERT said why
    assert r.back_s is not None, r  # it went on by itself once the space was freed
    assert (r.counted, r.duplicated, r.lost) == (1, 0, 0), r
    assert r.unreadable == 0, r


def test_a_memory_file_edited_into_nonsense_keeps_the_last_good_rules(tmp_path: Path) -> None:
    r = chaos_trial("memory_nonsense", tmp_path, 1)
    assert r.finished, r  # and every round applied the rule from before the edit
    assert r.note.startswith("error names line"), r
    assert (r.counted, r.duplicated, r.lost) == (1, 0, 0), r
