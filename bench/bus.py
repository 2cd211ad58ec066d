"""Bus benchmark: typed layer vs raw Zenoh on the same sessions, loopback, separate processes.

- RPC round trip p50/p99: ``Bus.call`` (pydantic encode, queryable, asyncio bridge, decode)
  vs a raw ``session.get`` with a blocking channel, both answered by a server process.
- Small-message pub/sub throughput: typed ``Publisher.put`` → ``Subscription`` (decode) vs
  raw ``session.put`` → raw callback counter, 1 KB-ish messages, one process, two sessions.
- RGB-D frames/s: 640x480 RGB uint8 + float32 depth encoded, sent and decoded; CPU per frame
  is this process's CPU time (both ends: encode + decode) over frames received.
"""

from __future__ import annotations

import asyncio
import subprocess
import sys
import threading
import time

import numpy as np

from bench.bus_server import PING
from bench.harness import REPO, child_env, percentile_us, print_table, router
from schemas import topics
from schemas.endpoints import Topic, camera
from schemas.health import Ping, Text
from schemas.sensors import CameraFrameMeta, CameraIntrinsics
from services.bus import Bus, BusSettings, Frame, Overflow

CELL = "bench"


async def _rpc(bus: Bus, n: int) -> tuple[list[float], list[float]]:
    raw_key = topics.rpc(CELL, "bench", "raw")
    payload = Ping(payload="x" * 64).model_dump_json().encode()
    for _ in range(200):  # warm up both paths
        await bus.call(PING, Ping(payload="x" * 64))
        list(bus.session.get(raw_key, payload=payload))
    typed, raw = [], []
    for _ in range(n):  # interleaved, so both see the same machine state
        t = time.perf_counter()
        await bus.call(PING, Ping(payload="x" * 64))
        typed.append(time.perf_counter() - t)
        t = time.perf_counter()
        replies = list(bus.session.get(raw_key, payload=payload))
        raw.append(time.perf_counter() - t)
        assert replies
        assert replies[0].ok is not None
    return typed, raw


async def _throughput(tx: Bus, rx: Bus, n: int) -> tuple[float, float]:
    text = "y" * 900
    # raw
    raw_key = topics.topic(CELL, "bench", "raw_tp")
    got = 0
    done = threading.Event()

    def count(_sample: object) -> None:
        nonlocal got
        got += 1
        if got >= n:
            done.set()

    sub = rx.session.declare_subscriber(raw_key, count)
    await asyncio.sleep(0.3)
    body = Text(header=tx.header(), text=text).model_dump_json().encode()
    t = time.perf_counter()
    for _ in range(n):
        tx.session.put(raw_key, body)
    await asyncio.to_thread(done.wait, 30)
    if got < n:
        raise RuntimeError(f"raw subscriber got {got}/{n}")
    raw_rate = n / (time.perf_counter() - t)
    sub.undeclare()
    # typed
    topic = Topic("bench", "typed_tp", Text)
    tsub = rx.subscribe(topic, maxsize=1024, overflow=Overflow.BACKPRESSURE)
    pub = tx.publisher(topic)
    await asyncio.sleep(0.3)

    async def consume() -> None:
        for _ in range(n):
            await tsub.next(30)

    def produce() -> None:  # off the loop: a blocked put must not stall the consumer
        for _ in range(n):
            pub.put(Text(header=pub.header(), text=text))

    consumer = asyncio.create_task(consume())
    t = time.perf_counter()
    await asyncio.to_thread(produce)
    await consumer
    typed_rate = n / (time.perf_counter() - t)
    tsub.close()
    return typed_rate, raw_rate


async def _frames(tx: Bus, rx: Bus, seconds: float) -> tuple[float, float, int]:
    sub = rx.subscribe_frames(camera("head"), maxsize=4)
    pub = tx.frame_publisher(camera("head"))
    await asyncio.sleep(0.3)
    rng = np.random.default_rng(0)
    rgb = rng.integers(0, 256, (480, 640, 3), dtype=np.uint8)
    depth = rng.random((480, 640), dtype=np.float32)
    intr = CameraIntrinsics(width_px=640, height_px=480, fx_px=600, fy_px=600, cx_px=320, cy_px=240)
    received = 0
    stop = time.perf_counter() + seconds

    async def consume() -> None:
        nonlocal received
        while time.perf_counter() < stop:
            try:
                f = await sub.next(0.5)
            except TimeoutError:
                continue
            assert f.arrays["rgb"].shape == (480, 640, 3)
            received += 1

    consumer = asyncio.create_task(consume())
    cpu0, t0 = time.process_time(), time.perf_counter()
    while time.perf_counter() < stop:
        meta = CameraFrameMeta(
            header=pub.header(), camera="head", intrinsics=intr, T_world_cam=np.eye(4).tolist()
        )
        pub.put(Frame(meta, {"rgb": rgb, "depth_m": depth}))
        await asyncio.sleep(0)
    await consumer
    wall, cpu = time.perf_counter() - t0, time.process_time() - cpu0
    return received / wall, cpu / max(received, 1) * 1e3, sub.dropped


async def main(n_rpc: int = 2000, n_msgs: int = 20000, frame_s: float = 3.0) -> None:
    with router() as endpoint:
        settings = BusSettings(cell=CELL, zenoh_connect=[endpoint])
        server = subprocess.Popen(
            [sys.executable, "-m", "bench.bus_server"],
            env=child_env(Z2S_CELL=CELL, Z2S_ZENOH_CONNECT=endpoint),
            cwd=REPO,
        )
        try:
            async with Bus(settings, "client") as bus, Bus(settings, "rx") as rx:
                watcher = bus.watch_alive()
                if await watcher.wait_for({"bench"}, 20):
                    raise RuntimeError("bench server did not start")
                typed, raw = await _rpc(bus, n_rpc)
                typed_rate, raw_rate = await _throughput(bus, rx, n_msgs)
                fps, cpu_ms, dropped = await _frames(bus, rx, frame_s)
        finally:
            server.terminate()
            server.wait(timeout=10)
    p50t, p50r = percentile_us(typed, 50), percentile_us(raw, 50)
    p99t, p99r = percentile_us(typed, 99), percentile_us(raw, 99)
    print_table(
        "Bus: typed layer vs raw Zenoh (loopback, separate processes, via the Python router)",
        ["measure", "services/bus", "raw zenoh", "ratio (typed/raw)"],
        [
            ["RPC round trip p50 (µs)", p50t, p50r, p50t / p50r],
            ["RPC round trip p99 (µs)", p99t, p99r, p99t / p99r],
            ["pub/sub ~1 KB msgs/s", typed_rate, raw_rate, raw_rate / typed_rate],
        ],
    )
    print_table(
        "Bus: 640x480 RGB-D frames (RGB uint8 + float32 depth, 2.1 MB/frame)",
        ["frames/s received", "CPU ms/frame (encode+decode+transport)", "dropped (keep-newest)"],
        [[fps, cpu_ms, dropped]],
    )


if __name__ == "__main__":
    asyncio.run(main())
