"""Grasp planning: 6-DoF parallel-jaw candidates on the scene cloud, the report's filter chain."""
