"""MCAP episode logs readable in Foxglove, crash-safe by construction.

Channels are JSON-encoded with a JSON schema: joint states as ``foxglove.JointStates``, images
as ``foxglove.CompressedImage`` (JPEG), calibrations as ``foxglove.CameraCalibration``, point
clouds as ``foxglove.PointCloud``, frame transforms as ``foxglove.FrameTransform``, log lines as
``foxglove.Log``: Foxglove's well-known schemas, their JSON schemas derived from the foxglove
SDK's own definitions (:mod:`z2s.foxglove_schemas`); the cell's own messages (run events) under
their pydantic schema names. Every stamp is the cell's clock (sim time in sim).

Crash safety: messages go into zstd chunks with CRCs; the file is flushed and fsynced at least
every ``flush_s`` (a killed writer keeps every complete chunk). The summary and footer are
written only on :meth:`EpisodeLog.close`; :func:`recover` rewrites a file that lacks them from
its complete chunks, so it opens in any reader again.
"""

from __future__ import annotations

import base64
import json
import os
import time
from pathlib import Path
from typing import IO, Any

import numpy as np
from mcap.exceptions import McapError
from mcap.records import Channel, Message, Schema
from mcap.stream_reader import StreamReader
from mcap.writer import CompressionType, Writer
from pydantic import BaseModel

from schemas.sensors import CameraIntrinsics
from z2s.foxglove_schemas import json_schema
from z2s.imaging import encode_jpeg, to_b64

__all__ = ["EpisodeLog", "read_messages", "recover", "transform_matrix"]


def _stamp(ns: int) -> dict[str, int]:
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


def _quat_xyzw(R: np.ndarray) -> dict[str, float]:
    from scipy.spatial.transform import Rotation

    x, y, z, w = Rotation.from_matrix(np.asarray(R)[:3, :3]).as_quat()
    return {"x": float(x), "y": float(y), "z": float(z), "w": float(w)}


def transform_matrix(body: dict[str, Any]) -> np.ndarray:
    """A ``foxglove.FrameTransform`` message (as written here) back to its 4x4 matrix."""
    from scipy.spatial.transform import Rotation

    t, q = body["translation"], body["rotation"]
    T = np.eye(4)
    T[:3, :3] = Rotation.from_quat([q["x"], q["y"], q["z"], q["w"]]).as_matrix()
    T[:3, 3] = [t["x"], t["y"], t["z"]]
    return T


class EpisodeLog:
    """One MCAP file; open, write, close. Topics get their channel on first use."""

    def __init__(self, path: Path, chunk_size: int = 256 * 1024, flush_s: float = 1.0) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        self.path = path
        self._f: IO[bytes] = path.open("wb")
        self._w = Writer(self._f, chunk_size=chunk_size, compression=CompressionType.ZSTD)
        self._w.start(profile="", library="zero2skill")
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._seq: dict[str, int] = {}
        self._flush_s = flush_s
        self._last_flush = time.monotonic()
        self.messages = 0
        self.closed = False

    def _channel(self, topic: str, schema_name: str, schema: dict[str, Any]) -> int:
        if topic not in self._channels:
            if schema_name not in self._schemas:
                self._schemas[schema_name] = self._w.register_schema(
                    name=schema_name, encoding="jsonschema", data=json.dumps(schema).encode()
                )
            self._channels[topic] = self._w.register_channel(
                topic=topic, message_encoding="json", schema_id=self._schemas[schema_name]
            )
        return self._channels[topic]

    def write_json(
        self,
        topic: str,
        schema_name: str,
        schema: dict[str, Any],
        body: dict[str, Any],
        log_time_ns: int,
        publish_time_ns: int | None = None,
    ) -> None:
        ch = self._channel(topic, schema_name, schema)
        seq = self._seq.get(topic, 0)
        self._seq[topic] = seq + 1
        self._w.add_message(
            channel_id=ch,
            log_time=log_time_ns,
            data=json.dumps(body).encode(),
            publish_time=publish_time_ns or log_time_ns,
            sequence=seq,
        )
        self.messages += 1
        self._maybe_flush()

    def write_model(self, topic: str, msg: BaseModel, log_time_ns: int) -> None:
        cls = type(msg)
        self.write_json(
            topic,
            f"z2s.{cls.__name__}",
            cls.model_json_schema(),
            msg.model_dump(mode="json"),
            log_time_ns,
        )

    def write_joint_states(
        self, topic: str, names: list[str], position: list[float], stamp_ns: int
    ) -> None:
        """Revolute joints in radians, the grippers' openings in metres (prismatic)."""
        body = {
            "timestamp": _stamp(stamp_ns),
            "joints": [
                {"name": n, "position": float(p)} for n, p in zip(names, position, strict=True)
            ],
        }
        self.write_json(
            topic, "foxglove.JointStates", json_schema("foxglove.JointStates"), body, stamp_ns
        )

    def write_image(self, topic: str, rgb: np.ndarray, frame_id: str, stamp_ns: int) -> None:
        body = {
            "timestamp": _stamp(stamp_ns),
            "frame_id": frame_id,
            "data": to_b64(encode_jpeg(rgb)),
            "format": "jpeg",
        }
        self.write_json(
            topic,
            "foxglove.CompressedImage",
            json_schema("foxglove.CompressedImage"),
            body,
            stamp_ns,
        )

    def write_transform(
        self, topic: str, parent: str, child: str, T: np.ndarray, stamp_ns: int
    ) -> None:
        t = np.asarray(T)[:3, 3]
        body = {
            "timestamp": _stamp(stamp_ns),
            "parent_frame_id": parent,
            "child_frame_id": child,
            "translation": {"x": float(t[0]), "y": float(t[1]), "z": float(t[2])},
            "rotation": _quat_xyzw(T),
        }
        self.write_json(
            topic,
            "foxglove.FrameTransform",
            json_schema("foxglove.FrameTransform"),
            body,
            stamp_ns,
        )

    def write_calibration(
        self, topic: str, intrinsics: CameraIntrinsics, frame_id: str, stamp_ns: int
    ) -> None:
        """A pinhole camera's intrinsics (no distortion), the frame Foxglove projects into."""
        i = intrinsics
        body = {
            "timestamp": _stamp(stamp_ns),
            "frame_id": frame_id,
            "width": i.width_px,
            "height": i.height_px,
            "distortion_model": "plumb_bob",
            "D": [0.0] * 5,
            "K": [v for row in i.matrix() for v in row],
            "R": [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            "P": [i.fx_px, 0.0, i.cx_px, 0.0, 0.0, i.fy_px, i.cy_px, 0.0, 0.0, 0.0, 1.0, 0.0],
        }
        self.write_json(
            topic,
            "foxglove.CameraCalibration",
            json_schema("foxglove.CameraCalibration"),
            body,
            stamp_ns,
        )

    def write_cloud(
        self, topic: str, points: np.ndarray, colors: np.ndarray, frame_id: str, stamp_ns: int
    ) -> None:
        """XYZ float32 + RGBA uint8 per point (stride 16), Foxglove's packed layout."""
        n = len(points)
        buf = np.zeros(n, dtype=[("xyz", "<f4", 3), ("rgba", "u1", 4)])
        buf["xyz"] = points
        buf["rgba"][:, :3] = colors
        buf["rgba"][:, 3] = 255
        fields = [{"name": c, "offset": 4 * i, "type": 7} for i, c in enumerate("xyz")]  # FLOAT32
        fields += [
            {"name": c, "offset": 12 + i, "type": 1}
            for i, c in enumerate(("red", "green", "blue", "alpha"))
        ]
        body = {
            "timestamp": _stamp(stamp_ns),
            "frame_id": frame_id,
            "pose": {
                "position": {"x": 0, "y": 0, "z": 0},
                "orientation": {"x": 0, "y": 0, "z": 0, "w": 1},
            },
            "point_stride": 16,
            "fields": fields,
            "data": base64.b64encode(buf.tobytes()).decode(),
        }
        self.write_json(
            topic, "foxglove.PointCloud", json_schema("foxglove.PointCloud"), body, stamp_ns
        )

    def write_log(
        self, text: str, stamp_ns: int, level: int = 2, name: str = "orchestrator"
    ) -> None:
        body = {
            "timestamp": _stamp(stamp_ns),
            "level": level,
            "message": text,
            "name": name,
            "file": "",
            "line": 0,
        }
        self.write_json("/log", "foxglove.Log", json_schema("foxglove.Log"), body, stamp_ns)

    def _maybe_flush(self) -> None:
        if time.monotonic() - self._last_flush >= self._flush_s:
            self.flush()

    def flush(self) -> None:
        self._f.flush()
        os.fsync(self._f.fileno())
        self._last_flush = time.monotonic()

    def close(self) -> None:
        if self.closed:
            return
        self._w.finish()
        self._f.flush()
        os.fsync(self._f.fileno())
        self._f.close()
        self.closed = True


def read_messages(path: Path) -> list[tuple[Schema | None, Channel, Message]]:
    """Every message of a complete MCAP file, in log-time order, via the indexed reader."""
    from mcap.reader import make_reader

    with path.open("rb") as f:
        return list(make_reader(f).iter_messages())


def recover(path: Path, out: Path) -> int:
    """Rewrite the complete chunks of a truncated MCAP into a valid file; returns messages kept."""
    schemas: dict[int, Schema] = {}
    channels: dict[int, Channel] = {}
    kept: list[Message] = []
    with path.open("rb") as f:
        try:
            for record in StreamReader(f, validate_crcs=True).records:
                if isinstance(record, Schema):
                    schemas[record.id] = record
                elif isinstance(record, Channel):
                    channels[record.id] = record
                elif isinstance(record, Message):
                    kept.append(record)
        except (McapError, EOFError, ValueError, OSError):  # the torn tail ends the stream
            pass
    with out.open("wb") as f:
        w = Writer(f, compression=CompressionType.ZSTD)
        w.start(profile="", library="zero2skill recover")
        sid = {s.id: w.register_schema(s.name, s.encoding, s.data) for s in schemas.values()}
        cid = {
            c.id: w.register_channel(c.topic, c.message_encoding, sid.get(c.schema_id, 0))
            for c in channels.values()
        }
        for m in kept:
            if m.channel_id in cid:
                w.add_message(cid[m.channel_id], m.log_time, m.data, m.publish_time, m.sequence)
        w.finish()
    return len(kept)
