"""Live view of a running cell in Foxglove, over its WebSocket protocol (``foxglove-sdk``).

Bound to 127.0.0.1 by default; open Foxglove, "Open connection", ``ws://127.0.0.1:8765``.
Mirrors joint states, orchestrator events (as a log) and, while an episode records, the
camera streams, on the same topic names as the episode MCAP files.
"""

from __future__ import annotations

import foxglove
import numpy as np
from foxglove.channels import CompressedImageChannel, JointStatesChannel, LogChannel
from foxglove.messages import CompressedImage, JointStates, Log, LogLevel, Timestamp
from foxglove.messages import JointState as FoxgloveJoint

from schemas.run import RunEvent
from schemas.sensors import JointState
from z2s.imaging import encode_jpeg

__all__ = ["LiveView"]


def _ts(ns: int) -> Timestamp:
    return Timestamp(sec=ns // 1_000_000_000, nsec=ns % 1_000_000_000)


class LiveView:
    def __init__(self, host: str, port: int) -> None:
        self.context = foxglove.Context()
        self.server = foxglove.start_server(
            name="zero2skill", host=host, port=port, context=self.context
        )
        self.port = self.server.port
        self._joints = JointStatesChannel("/joint_states", context=self.context)
        self._log = LogChannel("/log", context=self.context)
        self._images: dict[str, CompressedImageChannel] = {}

    def joint_state(self, js: JointState) -> None:
        joints = [
            FoxgloveJoint(name=n, position=p)
            for n, p in zip(js.names, js.position_rad, strict=True)
        ]
        self._joints.log(
            JointStates(timestamp=_ts(js.header.stamp_ns), joints=joints),
            log_time=js.header.stamp_ns,
        )

    def event(self, ev: RunEvent) -> None:
        level = LogLevel.Warning if ev.kind == "alert" else LogLevel.Info
        self._log.log(
            Log(
                timestamp=_ts(ev.header.stamp_ns),
                level=level,
                message=f"[{ev.state.value}] {ev.text}",
                name="orchestrator",
            ),
            log_time=ev.header.stamp_ns,
        )

    def image(self, camera: str, rgb: np.ndarray, stamp_ns: int) -> None:
        if camera not in self._images:
            self._images[camera] = CompressedImageChannel(f"/camera/{camera}", context=self.context)

        data = encode_jpeg(rgb)
        self._images[camera].log(
            CompressedImage(timestamp=_ts(stamp_ns), frame_id=camera, data=data, format="jpeg"),
            log_time=stamp_ns,
        )

    def close(self) -> None:
        self.server.stop()
