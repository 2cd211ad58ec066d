"""Motion: Pinocchio IK on the shared arm model, the report's phase chain, guards, execution."""
