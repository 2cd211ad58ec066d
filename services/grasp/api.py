"""What other packages may import from the grasp service: the grasp planner, in-process."""

from services.grasp.grasp_planner import plan_grasp, tcp_to_flange

__all__ = ["plan_grasp", "tcp_to_flange"]
