"""``deploy/cell.yaml`` against the code: every endpoint and topic a process's package serves,
calls, publishes or subscribes to is the one its entry in the cell file lists, and back."""

from __future__ import annotations

import ast
import importlib.util
from pathlib import Path

import pytest

from schemas import endpoints
from schemas.bindings import BINDINGS_FILE, load_bindings
from schemas.endpoints import ENDPOINTS, TOPICS, Endpoint, FrameEndpoint, Topic
from z2s.cell_file import CellFileError, load_cell

pytestmark = pytest.mark.unit

ALIASES = ("ep", "endpoints")
SERVE = {"serve"}
PUBLISH = {"publisher", "frame_publisher"}
CAMERA_TOPICS = {endpoints.camera(c).name for c in endpoints.CAMERAS}
RPC_NAMES = {e.name for e in ENDPOINTS}


def _package(module: str) -> Path:
    spec = importlib.util.find_spec(module)
    assert spec is not None, module
    assert spec.origin is not None, module
    return Path(spec.origin).parent


def _is_tool(tree: ast.Module, path: Path) -> bool:
    """A command-line client kept beside the service (``if __name__ == "__main__"``)."""
    if path.name == "__main__.py":
        return False
    return any(isinstance(n, ast.If) and "__name__" in ast.unparse(n.test) for n in tree.body)


def _names(node: ast.AST) -> set[str]:
    """The declared endpoint or topic an expression names: ``ep.X`` or ``ep.camera(...)``."""
    if (
        isinstance(node, ast.Attribute)
        and isinstance(node.value, ast.Name)
        and node.value.id in ALIASES
    ):
        obj = getattr(endpoints, node.attr, None)
        if isinstance(obj, Endpoint | FrameEndpoint | Topic):
            return {obj.name}
    if isinstance(node, ast.Call) and ast.unparse(node.func) in ("ep.camera", "endpoints.camera"):
        return {"camera"}  # a camera by name: which ones is the cell file's to say
    return set()


def declared(module: str) -> dict[str, set[str]]:
    """What the process's package really does with the declared endpoints and topics."""
    out: dict[str, set[str]] = {k: set() for k in ("serves", "uses", "publishes", "subscribes")}
    for path in sorted(_package(module).rglob("*.py")):
        tree = ast.parse(path.read_text())
        if _is_tool(tree, path):
            continue
        served: set[str] = set()
        published: set[str] = set()
        for node in ast.walk(tree):  # bus.serve(ep.X, ...), bus.publisher(ep.X), serve = bus.serve
            if isinstance(node, ast.Call) and node.args:
                method = ast.unparse(node.func).rsplit(".", 1)[-1]
                if method in SERVE:
                    served |= _names(node.args[0])
                elif method in PUBLISH:
                    published |= _names(node.args[0])
        out["serves"] |= served
        out["publishes"] |= published
        for node in ast.walk(tree):  # every other reference is a call or a subscription
            for name in _names(node) - served - published:
                out["uses" if name in RPC_NAMES else "subscribes"].add(name)
    return out


@pytest.mark.parametrize("name", load_cell().services)
def test_the_cell_file_lists_what_the_process_really_does(name: str) -> None:
    spec = load_cell().processes[name]
    real = declared(spec.module)
    assert set(spec.serves) == real["serves"], "serves"
    assert set(spec.uses) == real["uses"], "uses"
    for kind in ("publishes", "subscribes"):
        listed = set(getattr(spec, kind))
        code = real[kind]
        assert listed - CAMERA_TOPICS == code - {"camera"}, kind
        assert bool(listed & CAMERA_TOPICS) == ("camera" in code), f"{kind}: cameras"


def test_every_endpoint_is_served_once_and_every_use_is_served() -> None:
    cell = load_cell()
    served = [e for p in cell.processes.values() for e in p.serves]
    assert sorted(served) == sorted(RPC_NAMES)
    used = {e for p in cell.processes.values() for e in p.uses}
    assert used <= set(served)
    published = {t for p in cell.processes.values() for t in p.publishes}
    assert published == {t.name for t in TOPICS}
    subscribed = {t for p in cell.processes.values() for t in p.subscribes}
    assert subscribed <= published
    assert set(cell.preflight.services) <= set(cell.processes)
    assert set(cell.preflight.cameras) <= set(endpoints.CAMERAS)


def test_a_bad_cell_file_names_the_field(tmp_path: Path) -> None:
    bad = tmp_path / "cell.yaml"
    bad.write_text(
        "processes:\n  sim: {module: 'not a module'}\npreflight: {services: [], cameras: []}\n"
    )
    with pytest.raises(CellFileError, match=r"processes\.sim\.module"):
        load_cell(bad)


def test_the_hardware_driver_serves_the_contracts_share_of_the_sims_keys() -> None:
    """The hardware driver stands in for the sim: the same topics, the contract's endpoints
    (not the simulation-only reset, place, ground truth, segmentation, settle), no calls."""
    spec = load_cell().processes["sim"]
    assert spec.hardware_module is not None
    real = declared(spec.hardware_module)
    assert real["serves"] == {"sim/execute", "sim/halt", "sim/scene_info"}
    assert real["serves"] <= set(spec.serves)
    assert set(spec.publishes) - CAMERA_TOPICS == real["publishes"] - {"camera"}
    assert "camera" in real["publishes"]
    assert not real["uses"]


def test_a_hardware_bindings_file_switches_the_cell_driver() -> None:
    cell = load_cell()
    assert cell.for_bindings(load_bindings()).command("sim") == "python -m sim"
    piper = load_bindings(BINDINGS_FILE.with_name("piper-realsense.yaml"))
    switched = cell.for_bindings(piper)
    assert switched.command("sim") == "python -m hardware"
    assert switched.command("motion") == cell.command("motion")
    assert cell.command("sim") == "python -m sim"  # the loaded file itself is left alone
