"""The structure the design promises, read off the source: who may import whom."""

from __future__ import annotations

import ast
import importlib
from pathlib import Path
from types import ModuleType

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


# --- public surfaces ----------------------------------------------------------------------
SERVICES = REPO / "services"
# what experiments, benchmarks and tests may import of a service package: its api module
API = "api"


def _service_packages() -> list[str]:
    return sorted(p.parent.name for p in SERVICES.glob("*/__init__.py"))


def _api(package: str) -> ModuleType:
    return importlib.import_module(f"services.{package}.{API}")


def _public(module: str) -> list[str]:
    return list(getattr(importlib.import_module(module), "__all__", []))


def _surface_violations(
    path: Path, own: str | None = None, private_only: bool = False
) -> list[str]:
    """The names ``path`` imports that a service package does not offer: a private
    (underscore) name of another package of the cell, or (unless ``private_only``) a name of a
    service package other than ``own`` that its api module does not declare."""
    bad = []
    rel = path.relative_to(REPO) if path.is_relative_to(REPO) else path
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            for a in node.names:
                parts = a.name.split(".")
                service = parts[0] == "services" and len(parts) > 2 and parts[1] != own
                if service and parts[2] != API and not private_only:
                    bad.append(f"{rel} imports the module {a.name}")
            continue
        if not isinstance(node, ast.ImportFrom) or not node.module or node.level:
            continue
        parts = node.module.split(".")
        if parts[0] not in (
            "services",
            "experiments",
            "bench",
            "sim",
            "hardware",
            "z2s",
            "schemas",
        ):
            continue
        names = [a.name for a in node.names]
        theirs = parts[0] != rel.parts[0] or (parts[0] == "services" and parts[1:2] != [own])
        if theirs:  # a package's own private names are its own business
            bad += [f"{rel} imports the private {node.module}.{n}" for n in names if n[0] == "_"]
        if private_only or parts[0] != "services" or len(parts) < 2 or parts[1] == own:
            continue
        if not (SERVICES / parts[1] / "__init__.py").exists():  # services/<module>.py
            public = _public(f"services.{parts[1]}")
            bad += [
                f"{rel} imports {node.module}.{n}, not in its __all__"
                for n in names
                if n not in public
            ]
            continue
        api = _api(parts[1])
        source = importlib.import_module(node.module)
        for n in names:
            if n.startswith("_"):
                continue
            if n not in api.__all__:
                bad.append(f"{rel} imports {node.module}.{n}: not in services.{parts[1]}.{API}")
            elif getattr(source, n, None) is not getattr(api, n):
                bad.append(f"{rel} imports {node.module}.{n}: not the {API}'s {n}")
    return bad


def test_every_service_package_declares_its_public_surface() -> None:
    bad = []
    for package in _service_packages():
        if not (SERVICES / package / f"{API}.py").exists():
            bad.append(f"services/{package} has no {API}.py")
            continue
        api = _api(package)
        bad += [
            f"services.{package}.{API} lists {n}, which it lacks"
            for n in api.__all__
            if not hasattr(api, n)
        ]
    assert not bad, "\n".join(bad)


def test_experiments_and_benchmarks_use_only_public_surfaces() -> None:
    bad = [v for p in _sources("experiments", "bench") for v in _surface_violations(p)]
    assert not bad, "\n".join(bad)


def _tested_package(path: Path) -> str | None:
    """The service package a test's path says it tests: ``tests/unit/<package>/...``."""
    rel = path.relative_to(REPO / "tests").parts
    if len(rel) > 2 and rel[0] == "unit" and (SERVICES / rel[1] / "__init__.py").exists():
        return rel[1]
    return None


def test_unit_tests_mirror_the_packages() -> None:
    """``tests/unit/<package>/test_<module>.py``: a module's tests are found from its path."""
    bad = [
        str(p.relative_to(REPO))
        for p in sorted((REPO / "tests" / "unit").rglob("test_*.py"))
        if p.parent != REPO / "tests" / "unit" or p.name != "test_architecture.py"
        if not _mirrors(p.relative_to(REPO / "tests" / "unit"))
    ]
    assert not bad, "\n".join(bad)


def _mirrors(rel: Path) -> bool:
    *package, name = rel.parts
    if not package:
        return False
    roots = [REPO / "services" / Path(*package), REPO / Path(*package)]
    if package == ["services"]:
        roots = [REPO / "services"]
    module = name.removeprefix("test_").removesuffix(".py")
    module = "__main__" if module == "main" else module  # a package's entry point
    return any(
        (root / f"{module}.py").exists() or (root / f"{module.split('_')[0]}.py").exists()
        for root in roots
    )


def test_tests_use_only_the_public_surface_of_packages_they_do_not_test() -> None:
    """A test of a service package may use that package's modules; of any other service it
    imports only what the service's api module declares, and no test imports another
    package's private names."""
    bad = [v for p in _sources("tests") for v in _surface_violations(p, own=_tested_package(p))]
    assert not bad, "\n".join(bad)


def test_the_surface_check_catches_private_and_non_api_names(tmp_path: Path) -> None:
    probe = tmp_path / "probe.py"
    probe.write_text(
        "from services.orchestrator.machine import next_command\n"
        "from services.orchestrator.api import CollectorContext\n"
        "from services.correction.parser import EmbeddedParser\n"
        "from bench.reliability import _bases\n"
        "import services.motion.tasks\n"
    )
    found = _surface_violations(probe)
    assert len(found) == 3, found  # the api's name, and the correction api's parser, pass
    assert "next_command: not in services.orchestrator.api" in found[0]
    assert "the private bench.reliability._bases" in found[1]
    assert "the module services.motion.tasks" in found[2]
    assert _surface_violations(probe, private_only=True) == found[1:2]
    assert _surface_violations(probe, own="orchestrator") == found[1:]


def test_no_orchestrator_module_is_over_400_lines() -> None:
    long = [
        f"{p.name}: {n} lines"
        for p in sorted((SERVICES / "orchestrator").glob("*.py"))
        if (n := len(p.read_text(encoding="utf-8").splitlines())) > 400
    ]
    assert not long
