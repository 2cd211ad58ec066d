"""The commands a user types: every service answers ``--help`` without starting (no bus, no
router needed), and ``z2s`` dispatches to its subcommands."""

from __future__ import annotations

import subprocess
import sys

import pytest

from services.cli import COMMANDS, main
from tests.conftest import REPO, child_env
from z2s.cell_file import load_cell

pytestmark = pytest.mark.unit


@pytest.mark.parametrize("name", load_cell().services)
def test_service_help_describes_it_and_starts_nothing(name: str) -> None:
    module = load_cell().processes[name].module
    # an unreachable router: a service that tried to start would fail or hang, not print help
    env = child_env(Z2S_ZENOH_CONNECT='["tcp/127.0.0.1:9"]')
    out = subprocess.run(
        [sys.executable, "-m", module, "--help"],
        env=env,
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 0, out.stderr
    assert f"python -m {module}" in out.stdout
    assert "Z2S_CELL" in out.stdout  # the bus settings every service shares
    assert "started in cell" not in out.stderr


def test_a_bad_setting_names_the_variable() -> None:
    env = child_env(Z2S_MEMORY_POLL_S="soon")
    out = subprocess.run(
        [sys.executable, "-m", "services.memory"],
        env=env,
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 2
    assert "Z2S_MEMORY_POLL_S" in out.stderr


def test_z2s_lists_its_commands_and_refuses_unknown_ones(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["--help"]) == 0
    listed = capsys.readouterr().out
    assert all(name in listed for name in COMMANDS)
    assert main(["fly"]) == 2
    assert "unknown command 'fly'" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_:
        main(["export", "--help"])
    assert exit_.value.code == 0
    assert "z2s export" in capsys.readouterr().out
