"""Where the scene files live; the arm they attach comes from :mod:`z2s.robot.model`.

Scenes include ``workcell.xml``, which attaches the arm description by the name
``piper_arm.xml``; the loader hands MuJoCo that file from the robot library, so the simulator,
IK and every test read the same arm.
"""

from __future__ import annotations

from pathlib import Path

import mujoco

from z2s.robot.model import ARM_XML

__all__ = ["ASSETS", "scene_model", "scene_path", "scene_spec", "scenes"]

ASSETS = Path(__file__).resolve().parent / "assets"


def scene_path(scene: str) -> Path:
    path = ASSETS / f"scene_{scene}.xml"
    if not path.is_file():
        known = ", ".join(scenes())
        raise ValueError(f"unknown scene {scene!r}; known scenes: {known}")
    return path


def scenes() -> list[str]:
    return sorted(p.stem.removeprefix("scene_") for p in ASSETS.glob("scene_*.xml"))


def scene_spec(scene: str) -> mujoco.MjSpec:
    """The scene as an editable spec, with the robot library's arm attached."""
    return mujoco.MjSpec.from_file(
        str(scene_path(scene)), include={ARM_XML.name: ARM_XML.read_bytes()}
    )


def scene_model(scene: str) -> mujoco.MjModel:
    return scene_spec(scene).compile()
