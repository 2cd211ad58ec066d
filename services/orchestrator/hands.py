"""What "I put it back by hand" means on this cell.

An operator who answers an ALERT with a physical intervention, or the scripted baseline's
monitoring operator, restores the scene with their hands. On hardware a person really does it
and there is nothing to command (``person``); in simulation the sim-only adapter (``sim``) moves
the objects to where the plan found them, which is what the person would have done.
"""

from __future__ import annotations

import logging
from typing import Literal, Protocol

from schemas import endpoints as ep
from schemas.sim import ObjectPlacement, PlaceRequest
from services.bus import Bus, RpcError
from z2s.journal import RunRecord

__all__ = ["Hands", "PersonHands", "SimHands", "hands_for"]

log = logging.getLogger("z2s.orchestrator")


class Hands(Protocol):
    async def restore(self, rec: RunRecord) -> None:
        """Put every object back where the run's reset criterion says it started."""


class PersonHands:
    async def restore(self, rec: RunRecord) -> None:
        return None  # a person did it; the verifier checks the result


class SimHands:
    def __init__(self, bus: Bus) -> None:
        self.bus = bus

    async def restore(self, rec: RunRecord) -> None:
        c = rec.reset_criterion
        if c is None or not c.original_xy_m:
            return
        placements = [
            ObjectPlacement(name=n, x_m=x, y_m=y) for n, (x, y) in c.original_xy_m.items()
        ]
        try:
            await self.bus.call(ep.SIM_PLACE, PlaceRequest(placements=placements))
        except RpcError as exc:
            log.warning("the restore by hand in sim failed: %s", exc)


def hands_for(kind: Literal["sim", "person"], bus: Bus) -> Hands:
    match kind:
        case "sim":
            return SimHands(bus)
        case "person":
            return PersonHands()
