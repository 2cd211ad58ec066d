"""Workspace guards: the one place the safe command region is defined.

The report's guards (Appendix A, collection recorder): place ``x in [0.05, 0.60] m``,
``|y| <= 0.60 m``, ``|depth offset| <= 0.05 m``, in the acting arm's base frame. The motion
service checks every task before any motion; the correction parser bounds operator numbers by
the same limits.
"""

from __future__ import annotations

from schemas.base import Wire

__all__ = ["GUARDS", "WorkspaceGuards"]


class WorkspaceGuards(Wire):
    x_place_min_m: float = 0.05
    x_place_max_m: float = 0.60
    y_place_abs_max_m: float = 0.60
    depth_offset_abs_max_m: float = 0.05

    def violations(self, x_place_m: float, y_place_m: float, depth_offset_m: float) -> list[str]:
        """Human-readable violations, each naming the field; empty when the command is safe."""
        out: list[str] = []
        if not self.x_place_min_m <= x_place_m <= self.x_place_max_m:
            out.append(
                f"x_place_m={x_place_m:.3f} outside [{self.x_place_min_m}, {self.x_place_max_m}] m"
            )
        if abs(y_place_m) > self.y_place_abs_max_m:
            out.append(f"y_place_m={y_place_m:.3f} exceeds |y| <= {self.y_place_abs_max_m} m")
        if abs(depth_offset_m) > self.depth_offset_abs_max_m:
            out.append(
                f"depth_offset_m={depth_offset_m:.3f} exceeds |offset| <= "
                f"{self.depth_offset_abs_max_m} m"
            )
        return out


GUARDS = WorkspaceGuards()
