"""The hardware bindings file: the shipped ones validate, a bad one is refused naming the
field, and the sim driver serves exactly what its bindings say (and refuses hardware ones)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from pydantic import ValidationError

from schemas.bindings import BINDINGS_FILE, BindingsError, load_bindings
from schemas.sim import SceneInfoRequest
from services.bus.memory import MemoryBus, MemoryNetwork
from services.motion.config import MotionSettings
from sim.config import SimSettings
from sim.service import SimService

pytestmark = pytest.mark.unit

REAL = BINDINGS_FILE.with_name("piper-realsense.yaml")


def test_the_shipped_bindings_validate() -> None:
    sim, real = load_bindings(), load_bindings(REAL)
    assert sim.simulated
    assert not real.simulated
    assert {a.driver for a in real.arms.values()} == {"piper"}
    assert real.cameras["head"].depth
    assert not real.cameras["left_wrist"].depth  # the report's wrists are RGB


def _edited(tmp_path: Path, edit: dict[str, object]) -> Path:
    raw = yaml.safe_load(REAL.read_text())
    for dotted, value in edit.items():
        *path, last = dotted.split(".")
        node = raw
        for p in path:
            node = node[p]
        if value is None:
            del node[last]
        else:
            node[last] = value
    out = tmp_path / "bindings.yaml"
    out.write_text(yaml.safe_dump(raw))
    return out


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        ({"cameras.head.width_px": 0}, r"cameras\.head\.realsense\.width_px"),
        ({"cameras.head.serial": "my camera"}, r"cameras\.head\.realsense\.serial"),
        (
            {"cameras.head.extrinsics": [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]},
            "not a rotation",
        ),
        ({"arms.left.can_interface": ""}, r"arms\.left\.piper\.can_interface"),
        ({"arms.left.driver": "ur5"}, r"arms\.left"),
        ({"cameras.right_wrist": None}, "missing \\['right_wrist'\\]"),
        ({"guards": {"tcp_z_max_m": 0.4}}, r"guards\.tcp_z_max_m"),
    ],
    ids=["width", "serial", "extrinsics", "can", "driver", "missing-camera", "guards"],
)
def test_a_bad_bindings_file_names_the_field(
    tmp_path: Path, edit: dict[str, object], message: str
) -> None:
    with pytest.raises(BindingsError, match=message):
        load_bindings(_edited(tmp_path, edit))


def test_the_sim_driver_refuses_hardware_bindings() -> None:
    with pytest.raises(ValidationError, match="this is the sim driver"):
        SimSettings(bindings=REAL)


async def test_the_sim_serves_the_cameras_its_bindings_describe(tmp_path: Path) -> None:
    raw = yaml.safe_load(BINDINGS_FILE.read_text())
    raw["cameras"]["left_wrist"] = {
        "driver": "sim",
        "width_px": 160,
        "height_px": 120,
        "depth": False,
    }
    path = tmp_path / "sim.yaml"
    path.write_text(yaml.safe_dump(raw))
    sim = SimService(
        MemoryBus(MemoryNetwork(), "sim"), SimSettings(bindings=path, objects="banana")
    )
    info = {c.name: c for c in (await sim.scene_info(SceneInfoRequest())).cameras}
    assert (info["left_wrist"].width_px, info["left_wrist"].height_px) == (160, 120)
    assert not info["left_wrist"].has_depth
    assert info["right_wrist"].has_depth
    assert (info["head"].width_px, info["head"].height_px) == (640, 480)


def test_the_bindings_guards_bound_what_motion_accepts(tmp_path: Path) -> None:
    """A cell with a lower ceiling: the motion service's guards are the bindings file's."""
    path = _edited(tmp_path, {"guards": {"tcp_z_range_m": [-0.16, 0.30]}})
    guards = MotionSettings(bindings=path).guards()
    assert guards.tcp_z_range_m == (-0.16, 0.30)
    assert guards.tcp_violations((0.3, 0.0, 0.35))  # the report's guards would allow it
    assert not load_bindings().guards.tcp_violations((0.3, 0.0, 0.35))
