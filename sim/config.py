"""Settings of the sim driver service (environment prefix ``Z2S_SIM_``)."""

from __future__ import annotations

from pathlib import Path

from pydantic import AliasChoices, Field, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from schemas.bindings import BINDINGS_FILE, Bindings, load_bindings
from sim.model import scenes
from z2s.robot.model import RATE_HZ
from z2s.taxonomy import object_list

__all__ = ["SimSettings"]


class SimSettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_SIM_", extra="ignore", populate_by_name=True)

    # Scene at start-up (sim/assets/scene_<scene>.xml); a reset RPC may change it.
    scene: str = "basket"
    # Objects placed at start-up, comma-separated category names.
    objects: str = "banana,pepper,avocado"
    # Seed of the start-up placement.
    seed: int = 0
    # Pace the simulation to wall-clock time (False: as fast as it can).
    real_time: bool = False
    # Camera and joint-state publish rates while the arms are idle (wall-clock Hz).
    idle_camera_hz: float = Field(default=10.0, gt=0, le=60)
    idle_joint_hz: float = Field(default=RATE_HZ, gt=0, le=200)
    # Camera publish rate while an arm moves (sim-time Hz): the recorded video rate.
    motion_camera_hz: float = Field(default=10.0, gt=0, le=60)
    # Depth in the frames published while an arm moves. Off by default: then only the
    # recorder listens, and it logs RGB; perception captures with the arms still. Depth costs
    # a second render pass and 4 bytes a pixel on the bus (`python -m bench cameras`).
    motion_depth: bool = False
    # The hardware bindings: each camera's resolution and depth (this driver serves a cell
    # whose arms and cameras are all bound to "sim").
    bindings: Path = Field(
        default=BINDINGS_FILE, validation_alias=AliasChoices("Z2S_SIM_BINDINGS", "Z2S_BINDINGS")
    )

    @field_validator("bindings")
    @classmethod
    def _sim_bindings(cls, v: Path) -> Path:
        b = load_bindings(v)  # a BindingsError (ValueError) names the file and field
        real = {
            name: binding.driver
            for name, binding in [*b.arms.items(), *b.cameras.items()]
            if binding.driver != "sim"
        }
        if real:
            raise ValueError(
                f"{v} binds {real} to hardware: this is the sim driver; start the cell's"
                " hardware drivers instead (the sim serves only a cell bound to sim)"
            )
        return v

    def hardware(self) -> Bindings:
        """The bindings file, loaded (validated when the settings were)."""
        return load_bindings(self.bindings)

    @field_validator("scene")
    @classmethod
    def _known_scene(cls, v: str) -> str:
        if v not in scenes():
            raise ValueError(f"unknown scene {v!r}; choose one of {', '.join(scenes())}")
        return v

    @field_validator("objects")
    @classmethod
    def _known_objects(cls, v: str) -> str:
        object_list(v)  # a ValueError names the unknown ones
        return v

    def object_list(self) -> list[str]:
        return object_list(self.objects)
