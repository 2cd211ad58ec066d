"""The report's experiments, reproduced in simulation by the system itself."""
