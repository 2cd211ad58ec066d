"""Settings of the hardware cell driver (environment prefix ``Z2S_HW_``)."""

from __future__ import annotations

from pathlib import Path

from pydantic import AliasChoices, Field, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from schemas.bindings import Bindings, load_bindings
from sim.model import scene_path
from z2s.robot.model import RATE_HZ
from z2s.taxonomy import object_list

__all__ = ["HardwareSettings"]


class HardwareSettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_HW_", extra="ignore", populate_by_name=True)

    # The hardware bindings file (which driver serves each arm and camera).
    bindings: Path = Field(validation_alias=AliasChoices("Z2S_HW_BINDINGS", "Z2S_BINDINGS"))
    # The table layout (arm bases, containers) is the scene file of this name: the real table
    # is built to match it.
    scene: str = "basket"
    # The objects put on the table for this run, comma-separated category names.
    objects: str = "banana,pepper,avocado"
    # Joint-state publish rate (Hz).
    joint_hz: float = Field(default=RATE_HZ, gt=0, le=200)
    # How long a trajectory's end may take to be reached before the reply says so (s).
    settle_timeout_s: float = Field(default=3.0, gt=0, le=30)

    @field_validator("bindings")
    @classmethod
    def _hardware_bindings(cls, v: Path) -> Path:
        b = load_bindings(v)  # a BindingsError names the file and field
        sim = [n for n, x in [*b.arms.items(), *b.cameras.items()] if x.driver == "sim"]
        if sim:
            raise ValueError(
                f"{v} binds {sim} to the simulator: the hardware driver serves a cell whose"
                " arms and cameras are all hardware (start the sim driver for a simulated one)"
            )
        return v

    @field_validator("scene")
    @classmethod
    def _known_layout(cls, v: str) -> str:
        scene_path(v)  # a ValueError names the known scenes
        return v

    @field_validator("objects")
    @classmethod
    def _known_objects(cls, v: str) -> str:
        object_list(v)  # a ValueError names the unknown ones
        return v

    def hardware(self) -> Bindings:
        return load_bindings(self.bindings)

    def object_list(self) -> list[str]:
        return object_list(self.objects)
