"""The structure the design promises, read off the source: who may import whom."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from tests.conftest import REPO

pytestmark = pytest.mark.unit

LIBRARIES = ("schemas", "z2s")  # shared knowledge: import neither services nor the sim
TRANSPORT = "bus"  # services/bus is the transport every process uses, not a service


def _imports(path: Path) -> list[str]:
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.append(node.module)
    return out


def _sources(*tops: str) -> list[Path]:
    return sorted(p for t in tops for p in (REPO / t).rglob("*.py"))


def test_no_service_imports_another_service() -> None:
    bad = []
    for path in _sources("services"):
        rel = path.relative_to(REPO).parts
        if len(rel) < 3:  # services/<module>.py: the launcher, not a service
            continue
        own = rel[1]
        for mod in _imports(path):
            parts = mod.split(".")
            if parts[0] == "services" and len(parts) > 1 and parts[1] not in (own, TRANSPORT):
                bad.append(f"{'/'.join(rel)} imports {mod}")
            if parts[0] in ("sim", "experiments", "bench", "tests"):
                bad.append(f"{'/'.join(rel)} imports {mod}")
    assert not bad, "\n".join(bad)


def test_the_sim_imports_no_service() -> None:
    bad = [
        f"{p.relative_to(REPO)} imports {m}"
        for p in _sources("sim")
        for m in _imports(p)
        if m.split(".")[0] in ("services", "experiments", "bench")
        and not m.startswith(f"services.{TRANSPORT}")
    ]
    assert not bad, "\n".join(bad)


def test_shared_libraries_depend_on_no_process() -> None:
    bad = [
        f"{p.relative_to(REPO)} imports {m}"
        for p in _sources(*LIBRARIES)
        for m in _imports(p)
        if m.split(".")[0] in ("services", "sim", "experiments", "bench", "tests")
    ]
    assert not bad, "\n".join(bad)


def test_key_expressions_are_built_only_from_declared_endpoints() -> None:
    """No process spells a service/method pair: calls name an endpoint from schemas.endpoints."""
    bad = []
    for path in _sources("services", "sim", "hardware", "experiments"):
        text = path.read_text()
        for needle in ("topics.rpc(", "topics.topic("):
            if needle in text and path.parts[-2:] != ("bus", "bus.py"):
                bad.append(f"{path.relative_to(REPO)} builds a key with {needle}")
    assert not bad, "\n".join(bad)


def test_the_hardware_drivers_import_no_service_and_no_simulator() -> None:
    """The hardware cell driver stands beside the sim: it shares the bus, the schemas, the arm
    model and the scene files' layout (``sim.model``), never the simulator or a service."""
    bad = [
        f"{p.relative_to(REPO)} imports {m}"
        for p in _sources("hardware")
        for m in _imports(p)
        if (
            (m.split(".")[0] in ("services", "experiments", "bench", "tests"))
            and not m.startswith(f"services.{TRANSPORT}")
        )
        or (m.split(".")[0] == "sim" and m != "sim.model")
    ]
    assert not bad, "\n".join(bad)


def test_the_correction_reader_is_small_pieces() -> None:
    """One owner per decision: no function of the correction service over 80 lines and a
    parser of at most 400, so a reading can be followed from its call."""
    package = REPO / "services" / "correction"
    long = [
        f"{p.name}:{n.name} ({n.end_lineno - n.lineno + 1} lines)"
        for p in sorted(package.glob("*.py"))
        for n in ast.walk(ast.parse(p.read_text(encoding="utf-8")))
        if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef)
        and n.end_lineno is not None
        and n.end_lineno - n.lineno + 1 > 80
    ]
    assert not long
    assert len((package / "parser.py").read_text(encoding="utf-8").splitlines()) <= 400
