"""``python -m bench``: the benchmarks are argparse subcommands; ``--help`` at either level
prints usage and runs nothing, a wrong name or option is refused."""

from __future__ import annotations

import subprocess
import sys

import pytest

from bench.__main__ import BENCHES
from tests.conftest import REPO, child_env

pytestmark = pytest.mark.unit


def _bench(*args: str) -> subprocess.CompletedProcess[str]:
    # an unreachable router: a benchmark that started a cell or a bus would fail or hang
    env = child_env(Z2S_ZENOH_CONNECT='["tcp/127.0.0.1:9"]')
    return subprocess.run(
        [sys.executable, "-m", "bench", *args],
        env=env,
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=110,
    )


def test_bench_help_lists_every_benchmark_and_runs_nothing() -> None:
    out = _bench("--help")
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("usage: python -m bench")
    assert all(b.name in out.stdout for b in BENCHES)
    assert out.stderr == ""


@pytest.mark.parametrize("name", [b.name for b in BENCHES])
def test_each_benchmarks_help_prints_its_usage_and_runs_nothing(name: str) -> None:
    out = _bench(name, "--help")
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith(f"usage: python -m bench {name}"), out.stdout[:300]
    assert "options:" in out.stdout
    assert out.stdout.count("usage:") == 1  # the help and nothing after it


def test_bench_refuses_an_unknown_name_and_options_a_benchmark_does_not_take() -> None:
    out = _bench("nope")
    assert out.returncode == 2
    assert "invalid choice: 'nope'" in out.stderr
    out = _bench("bus", "--episodes", "3")
    assert out.returncode == 2
    assert "bus takes no options" in out.stderr
