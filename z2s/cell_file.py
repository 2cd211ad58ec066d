"""The cell file (``deploy/cell.yaml``): the processes of one work cell, the endpoints and
topics each serves and uses, and what preflight requires. The process manager, the
orchestrator's preflight defaults and the test cluster all read it here.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field, field_validator

from schemas.base import load_yaml_model
from schemas.bindings import Bindings

__all__ = ["CELL_FILE", "CellFile", "CellFileError", "Preflight", "ProcessSpec", "load_cell"]

CELL_FILE = Path(__file__).resolve().parents[1] / "deploy" / "cell.yaml"


class CellFileError(ValueError):
    """A cell file that does not parse or validate; the message names the file and field."""


class ProcessSpec(BaseModel):
    model_config = ConfigDict(extra="forbid")

    module: str  # started as ``python -m <module>``
    # the module started instead when the bindings file binds hardware (the cell driver)
    hardware_module: str | None = None
    serves: list[str] = Field(default_factory=list)  # endpoints, "<service>/<method>"
    uses: list[str] = Field(default_factory=list)
    publishes: list[str] = Field(default_factory=list)  # topics, "<service>/<topic>"
    subscribes: list[str] = Field(default_factory=list)

    @field_validator("module", "hardware_module")
    @classmethod
    def _module(cls, v: str | None) -> str | None:
        if v is not None and not all(part.isidentifier() for part in v.split(".")):
            raise ValueError(f"{v!r} is not a Python module path")
        return v


class Preflight(BaseModel):
    model_config = ConfigDict(extra="forbid")

    services: list[str]  # alive before the arm may move
    cameras: list[str]  # each must have published a frame


class CellFile(BaseModel):
    model_config = ConfigDict(extra="forbid")

    processes: dict[str, ProcessSpec]
    preflight: Preflight

    @property
    def services(self) -> list[str]:
        """Every process but the router, in file order."""
        return [n for n in self.processes if n != "router"]

    def command(self, name: str) -> str:
        return f"python -m {self.processes[name].module}"

    def for_bindings(self, bindings: Bindings) -> CellFile:
        """The cell as it runs on ``bindings``: a hardware-bound cell starts each process's
        ``hardware_module`` (the hardware cell driver in place of the simulator)."""
        if bindings.simulated:
            return self
        cell = self.model_copy(deep=True)
        for spec in cell.processes.values():
            if spec.hardware_module is not None:
                spec.module = spec.hardware_module
        return cell


@cache
def load_cell(path: Path = CELL_FILE) -> CellFile:
    return load_yaml_model(path, CellFile, CellFileError)
