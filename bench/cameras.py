"""Camera benchmark (in-process, the sim's own renderer at the bound sizes): what one camera
tick of an arm's motion costs the sim driver (render every bound camera, encode each frame for
the bus, the recorder's decode), with depth in the frames and without (the driver's default
while an arm moves, ``Z2S_SIM_MOTION_DEPTH``), beside the physics of the same 0.1 s of
sim time (one tick at the recorded 10 Hz).
"""

from __future__ import annotations

import time

from bench.harness import print_table
from schemas.base import Header
from schemas.bindings import load_bindings
from schemas.sensors import CameraFrameMeta, CameraIntrinsics
from services.bus.api import Frame, decode_frame, encode_frame
from sim.world import SimWorld

TICK_S = 0.1


def _tick(world: SimWorld, sizes: dict[str, tuple[int, int, bool]], depth: bool) -> int:
    """One tick of every camera; the bytes it puts on the bus."""
    sent = 0
    for cam, (w, h, rgbd) in sizes.items():
        arrays = world.render(cam, depth=depth and rgbd, width=w, height=h)
        fx, fy, cx, cy = world.camera_intrinsics(cam, w, h)
        meta = CameraFrameMeta(
            header=Header(cell="bench", source="sim", stamp_ns=0),
            camera=cam,
            intrinsics=CameraIntrinsics(
                width_px=w, height_px=h, fx_px=fx, fy_px=fy, cx_px=cx, cy_px=cy
            ),
            T_world_cam=world.T_world_cam(cam).tolist(),
        )
        data = encode_frame(Frame(meta, arrays))
        decode_frame(CameraFrameMeta, data)
        sent += len(data)
    return sent


def main(ticks: int = 30) -> None:
    world = SimWorld()
    cams = load_bindings().cameras
    sizes: dict[str, tuple[int, int, bool]] = {
        name: (
            world.width if name == "head" else b.width_px,
            world.height if name == "head" else b.height_px,
            b.depth,
        )
        for name, b in cams.items()
    }
    rows, ms = [], {}
    for label, depth in (("RGB-D (motion_depth on)", True), ("RGB only (default)", False)):
        _tick(world, sizes, depth)  # warm the renderer
        t0 = time.perf_counter()
        sent = 0
        for _ in range(ticks):
            world.step_for(TICK_S)
            sent = _tick(world, sizes, depth)
        ms[label] = (time.perf_counter() - t0) / ticks * 1000
        rows.append([label, ms[label], sent / 1e6])
    t0 = time.perf_counter()
    for _ in range(ticks):
        world.step_for(TICK_S)
    physics = (time.perf_counter() - t0) / ticks * 1000
    rows.append(["physics alone (0.1 s sim)", physics, 0.0])
    print_table(
        f"Sim driver: one motion camera tick ({', '.join(sizes)}), {ticks} ticks",
        ["frames", "ms per tick (physics included)", "MB on the bus per tick"],
        rows,
    )
    a, b = ms.values()
    print(f"RGB-D / RGB per tick: {a / b:.2f}x")


if __name__ == "__main__":
    main()
