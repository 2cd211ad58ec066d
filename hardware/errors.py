"""The hardware drivers' errors (one root, so the cell driver can tell them from its own bugs).

::

    HardwareError
    +-- ArmFault      an arm cannot move now (fault, not connected, not enabled, no feedback)
    +-- CameraError   a camera cannot deliver frames (not found, cold start timed out, stalled)
"""

from __future__ import annotations

__all__ = ["ArmFault", "CameraError", "HardwareError"]


class HardwareError(RuntimeError):
    """A device of the cell is not usable; the message says which and what to check."""


class ArmFault(HardwareError):
    pass


class CameraError(HardwareError):
    pass
