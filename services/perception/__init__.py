"""Perception: head RGB-D capture, segmentation by text prompt, colored point clouds."""
