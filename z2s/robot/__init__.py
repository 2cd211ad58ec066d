"""The robot as every consumer sees it: arm model, IK, phase chain, camera projection."""
