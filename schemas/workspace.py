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
    # where the TCP may go along any commanded trajectory (arm base frame, m): the table top is
    # at z = -0.15 (0.15 m pedestals), so a TCP 1 cm below it means fingers in the table
    tcp_x_range_m: tuple[float, float] = (-0.30, 0.75)
    tcp_y_abs_max_m: float = 0.65
    tcp_z_range_m: tuple[float, float] = (-0.16, 0.65)
    # the arm's own mount: a cylinder of this radius from the table top up to the base (arm
    # base frame); no link may pass through it or under the table top
    mount_radius_m: float = 0.07
    table_z_m: float = -0.15

    def tcp_violations(self, p_base_m: tuple[float, float, float]) -> list[str]:
        """Why a TCP position (arm base frame) is outside the commanded-motion box; empty if in."""
        x, y, z = p_base_m
        out: list[str] = []
        if not self.tcp_x_range_m[0] <= x <= self.tcp_x_range_m[1]:
            out.append(f"TCP x={x:.3f} outside {list(self.tcp_x_range_m)} m")
        if abs(y) > self.tcp_y_abs_max_m:
            out.append(f"TCP y={y:.3f} exceeds |y| <= {self.tcp_y_abs_max_m} m")
        if not self.tcp_z_range_m[0] <= z <= self.tcp_z_range_m[1]:
            out.append(f"TCP z={z:.3f} outside {list(self.tcp_z_range_m)} m")
        return out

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
