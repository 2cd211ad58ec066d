"""An Intel RealSense camera on ``pyrealsense2``: colour, and depth aligned to it, in metres.

:class:`RealSenseDriver` opens the camera by serial number (or a recorded playback file, the
binding's ``playback``) at the binding's resolution and rate, aligns depth to the colour image
(``rs.align``), converts it to float32 metres with the device's depth scale, and reads the
colour intrinsics from the device (or from a calibration file, the binding's ``intrinsics``).
A reader thread keeps the latest frame; :meth:`latest` hands it out with the host's receive
time (the cell's one clock).

A cold camera is waited for: ``start()`` retries opening it and returns only once a frame with
content has arrived (``WARMUP_FRAMES`` auto-exposure frames skipped), else raises
:class:`CameraError` saying what to check. A camera that stops delivering for ``STALL_S`` is
reported by :meth:`stalled` and reopened by the reader; the cell driver publishes nothing for it
meanwhile rather than old frames.

:func:`record_playback` writes frames into a RealSense playback file through the SDK's own
software device and recorder: what the tests replay in place of a camera, and a way to replay a
recorded session through the real driver.
"""

from __future__ import annotations

import contextlib
import logging
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hardware.errors import CameraError
from schemas.bindings import RealSenseCamera
from schemas.sensors import CameraIntrinsics

__all__ = ["STALL_S", "WARMUP_FRAMES", "CameraReading", "RealSenseDriver", "record_playback"]

log = logging.getLogger("z2s.hardware.realsense")

WARMUP_FRAMES = 3  # auto-exposure settles over the first frames of a cold camera
STALL_S = 2.0
DEPTH_UNITS_M = 0.001


@dataclass(frozen=True, slots=True)
class CameraReading:
    rgb: np.ndarray  # (H, W, 3) uint8
    depth_m: np.ndarray | None  # (H, W) float32 metres aligned to rgb, 0 where invalid
    stamp_s: float  # host receive time
    index: int  # frames read since start


def _load_intrinsics(path: Path) -> CameraIntrinsics:
    try:
        return CameraIntrinsics.model_validate(yaml.safe_load(path.read_text()))
    except (OSError, ValueError) as exc:
        raise CameraError(f"intrinsics file {path}: {exc}") from exc


class RealSenseDriver:
    def __init__(self, name: str, binding: RealSenseCamera) -> None:
        self.name = name
        self.binding = binding
        self._pipeline: object | None = None
        self._align: object | None = None
        self._scale = DEPTH_UNITS_M
        self._intrinsics: CameraIntrinsics | None = None
        self._latest: CameraReading | None = None
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    # --- lifecycle -----------------------------------------------------------------------
    def start(self, timeout_s: float = 15.0) -> None:
        if self._thread is not None:
            raise CameraError(f"camera {self.name}: start() twice")
        deadline = time.monotonic() + timeout_s
        last_error = "no frame"
        while time.monotonic() < deadline:
            try:
                self._open()
                first = self._warm_up(deadline)
            except CameraError as exc:
                last_error = str(exc)
                self._close_pipeline()
                time.sleep(0.5)
                continue
            with self._lock:
                self._latest = first
            self._thread = threading.Thread(target=self._reader, daemon=True)
            self._thread.start()
            return
        where = f"playback {self.binding.playback}" if self.binding.playback else "USB 3"
        raise CameraError(
            f"camera {self.name} (RealSense {self.binding.serial}, {where}): no frame in"
            f" {timeout_s:.0f} s ({last_error}); is it connected, and does it offer"
            f" {self.binding.width_px}x{self.binding.height_px} at {self.binding.fps:g} fps?"
        )

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(3.0)
        self._close_pipeline()

    # --- reading -----------------------------------------------------------------------
    def intrinsics(self) -> CameraIntrinsics:
        if self._intrinsics is None:
            raise CameraError(f"camera {self.name}: not started")
        return self._intrinsics

    def latest(self) -> CameraReading | None:
        with self._lock:
            return self._latest

    def stalled(self) -> bool:
        r = self.latest()
        return r is None or time.time() - r.stamp_s > STALL_S

    # --- the SDK -------------------------------------------------------------------------
    def _open(self) -> None:
        import pyrealsense2 as rs

        b = self.binding
        cfg = rs.config()
        if b.playback is not None:
            if not b.playback.exists():
                raise CameraError(f"playback file {b.playback} does not exist")
            cfg.enable_device_from_file(str(b.playback), repeat_playback=True)
        else:
            cfg.enable_device(b.serial)
        fps = round(b.fps)
        cfg.enable_stream(rs.stream.color, b.width_px, b.height_px, rs.format.rgb8, fps)
        if b.depth:
            cfg.enable_stream(rs.stream.depth, b.width_px, b.height_px, rs.format.z16, fps)
        pipeline = rs.pipeline()
        try:
            profile = pipeline.start(cfg)
        except RuntimeError as exc:
            raise CameraError(str(exc)) from exc
        self._pipeline = pipeline
        if b.depth:
            self._scale = float(profile.get_device().first_depth_sensor().get_depth_scale())
            self._align = rs.align(rs.stream.color)
        if isinstance(b.intrinsics, Path):
            self._intrinsics = _load_intrinsics(b.intrinsics)
        else:
            k = profile.get_stream(rs.stream.color).as_video_stream_profile().get_intrinsics()
            self._intrinsics = CameraIntrinsics(
                width_px=k.width,
                height_px=k.height,
                fx_px=k.fx,
                fy_px=k.fy,
                cx_px=k.ppx,
                cy_px=k.ppy,
            )

    def _read(self, timeout_s: float, index: int) -> CameraReading:
        if self._pipeline is None:
            raise CameraError("not open")
        try:
            frames = self._pipeline.wait_for_frames(round(timeout_s * 1000))  # type: ignore[attr-defined]
        except RuntimeError as exc:
            raise CameraError(str(exc)) from exc
        if self._align is not None:
            frames = self._align.process(frames)  # type: ignore[attr-defined]
        color = frames.get_color_frame()
        if not color:
            raise CameraError("a frame set without colour")
        rgb = np.asanyarray(color.get_data()).copy()
        depth_m = None
        if self.binding.depth:
            depth = frames.get_depth_frame()
            if not depth:
                raise CameraError("a frame set without depth")
            depth_m = np.asanyarray(depth.get_data()).astype(np.float32) * np.float32(self._scale)
        return CameraReading(rgb=rgb, depth_m=depth_m, stamp_s=time.time(), index=index)

    def _warm_up(self, deadline: float) -> CameraReading:
        reading = None
        for i in range(WARMUP_FRAMES + 1):
            reading = self._read(max(0.1, deadline - time.monotonic()), i)
        assert reading is not None
        if not reading.rgb.any():
            raise CameraError("only black frames (the sensor has not started streaming)")
        return reading

    def _reader(self) -> None:
        index = WARMUP_FRAMES + 1
        while not self._stop.is_set():
            try:
                r = self._read(STALL_S, index)
            except CameraError as exc:
                if self._stop.is_set():
                    return
                log.error("camera %s stalled (%s): reopening it", self.name, exc)
                self._close_pipeline()
                try:
                    self._open()
                except CameraError as again:
                    log.error("camera %s: %s", self.name, again)
                    self._stop.wait(1.0)
                continue
            index += 1
            with self._lock:
                self._latest = r

    def _close_pipeline(self) -> None:
        p, self._pipeline = self._pipeline, None
        if p is not None:
            with contextlib.suppress(RuntimeError):  # never started
                p.stop()  # type: ignore[attr-defined]


def record_playback(
    path: Path,
    rgb: list[np.ndarray],
    depth_m: list[np.ndarray] | None,
    intrinsics: CameraIntrinsics,
    fps: float = 30.0,
) -> Path:
    """Write the frames into a RealSense playback file (``.db3``) through the SDK's software
    device and recorder; the driver replays it as if it were the camera."""
    import pyrealsense2 as rs

    w, h = intrinsics.width_px, intrinsics.height_px
    k = rs.intrinsics()
    k.width, k.height, k.fx, k.fy = w, h, intrinsics.fx_px, intrinsics.fy_px
    k.ppx, k.ppy, k.model, k.coeffs = (
        intrinsics.cx_px,
        intrinsics.cy_px,
        rs.distortion.none,
        [0.0] * 5,
    )
    dev = rs.software_device()

    def stream(sensor: Any, kind: Any, fmt: Any, bpp: int, uid: int) -> Any:
        s = rs.video_stream()
        s.type, s.index, s.uid, s.width, s.height = kind, 0, uid, w, h
        s.fps, s.bpp, s.fmt, s.intrinsics = round(fps), bpp, fmt, k
        return sensor.add_video_stream(s)

    sensors = []
    if depth_m is not None:
        ds = dev.add_sensor("Stereo Module")
        dp = stream(ds, rs.stream.depth, rs.format.z16, 2, 0)
        ds.add_read_only_option(rs.option.depth_units, DEPTH_UNITS_M)
        sensors.append((ds, dp, 2))
    cs = dev.add_sensor("RGB Camera")
    cp = stream(cs, rs.stream.color, rs.format.rgb8, 3, 1)
    sensors.append((cs, cp, 3))
    dev.create_matcher(rs.matchers.default)
    path = path.with_suffix(".db3")
    recorder = rs.recorder(str(path), dev)
    queue = rs.frame_queue(len(rgb) * 2 + 4)
    for s, p, _ in sensors:
        s.open(p)
        s.start(queue)
    for i, colour in enumerate(rgb):
        payloads = []
        if depth_m is not None:
            payloads.append(np.round(depth_m[i] / DEPTH_UNITS_M).astype(np.uint16))
        payloads.append(np.ascontiguousarray(colour, dtype=np.uint8))
        for (s, p, bpp), pixels in zip(sensors, payloads, strict=True):
            f = rs.software_video_frame()
            f.pixels, f.bpp, f.stride = pixels.tobytes(), bpp, w * bpp
            f.timestamp, f.frame_number = i * 1000.0 / fps, i
            f.domain, f.profile = rs.timestamp_domain.hardware_clock, p.as_video_stream_profile()
            if bpp == 2:
                f.depth_units = DEPTH_UNITS_M
            s.on_video_frame(f)
        time.sleep(1.0 / fps)
    for s, _, _ in sensors:
        s.stop()
        s.close()
    del recorder  # flushes the file
    return path
