"""The simulated work cell: MuJoCo scenes under ``sim/assets`` and the sim driver service."""
