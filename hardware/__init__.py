"""Drivers of a real cell: a dual-arm AgileX Piper on CAN, Intel RealSense cameras, and the
cell driver that serves them on the bus under the keys the simulator serves (``python -m
hardware``, started instead of ``python -m sim`` when the bindings file names hardware)."""
