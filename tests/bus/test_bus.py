"""The typed bus over real Zenoh on loopback: a router process, service processes, peers."""

from __future__ import annotations

import asyncio
import signal
import subprocess
import sys
import time
from collections.abc import AsyncIterator, Iterator

import numpy as np
import pytest

from schemas import endpoints
from schemas.endpoints import Endpoint, Topic
from schemas.health import Ping, Pong, Text
from schemas.rpc import RpcErrorKind
from schemas.sensors import CameraFrameMeta, CameraIntrinsics
from services.bus import (
    Bus,
    BusClosedError,
    BusSettings,
    Frame,
    Overflow,
    RpcRemoteError,
    RpcTimeoutError,
    RpcUnavailableError,
)
from tests.bus.echo_service import ECHO_IN, ECHO_OUT, PING
from tests.conftest import REPO

pytestmark = pytest.mark.bus


@pytest.fixture
def echo_proc(bus_env: dict[str, str]) -> Iterator[subprocess.Popen[bytes]]:
    proc = subprocess.Popen([sys.executable, "-m", "tests.bus.echo_service"], env=bus_env, cwd=REPO)
    yield proc
    if proc.poll() is None:
        proc.kill()
        proc.wait()


@pytest.fixture
async def bus(bus_settings: BusSettings) -> AsyncIterator[Bus]:
    async with Bus(bus_settings, "tester") as b:
        yield b


async def wait_alive(bus: Bus, service: str, timeout_s: float = 15.0) -> None:
    watcher = bus.watch_alive()
    missing = await watcher.wait_for({service}, timeout_s)
    assert not missing, f"{service} never came alive"
    watcher.close()


async def test_typed_pubsub_round_trip_across_processes(bus: Bus, echo_proc: object) -> None:
    await wait_alive(bus, "echo")
    out = bus.subscribe(ECHO_OUT)
    pub = bus.publisher(ECHO_IN)
    await asyncio.sleep(0.3)  # let the echo's subscription reach the router
    pub.put(Text(header=pub.header(run_id="r1"), text="hello"))
    msg = await out.next(timeout_s=5)
    assert msg.text == "HELLO"
    assert msg.header.source == "echo"
    assert msg.header.cell == bus.cell


async def test_rpc_success_and_typed_errors(bus: Bus, echo_proc: object) -> None:
    await wait_alive(bus, "echo")
    reply = await bus.call(PING, Ping(payload="x"))
    assert reply == Pong(payload="x", served_by="echo")

    with pytest.raises(RpcRemoteError) as err:
        await bus.call(PING, Ping(payload="raise"))
    assert err.value.kind is RpcErrorKind.handler_error
    assert err.value.reply.service == "echo"
    assert err.value.reply.method == "ping"
    assert "asked to fail" in str(err.value)

    with pytest.raises(RpcRemoteError) as err:
        await bus.call(PING, Ping(payload="reject"))
    assert err.value.kind is RpcErrorKind.rejected


async def test_request_that_fails_validation_gets_error_reply(bus: Bus, echo_proc: object) -> None:
    await wait_alive(bus, "echo")
    # a client that speaks the wrong request type (what a foreign or stale peer would send)
    wrong: Endpoint[Text, Pong] = Endpoint("echo", "ping", Text, Pong)
    with pytest.raises(RpcRemoteError) as err:
        await bus.call(wrong, Text(header=bus.header(), text="wrong type"))
    assert err.value.kind is RpcErrorKind.invalid_request
    assert "not a valid Ping" in err.value.reply.message
    # the service survives a bad request
    assert (await bus.call(PING, Ping(payload="still here"))).payload == "still here"


async def test_rpc_timeout_is_raised_within_bound(bus: Bus, echo_proc: object) -> None:
    await wait_alive(bus, "echo")
    start = time.monotonic()
    with pytest.raises(RpcTimeoutError):
        await bus.call(PING, Ping(payload="slow", delay_s=5), timeout_s=0.5)
    assert time.monotonic() - start < 1.5


async def test_call_to_missing_service_fails_at_once(bus: Bus) -> None:
    start = time.monotonic()
    with pytest.raises(RpcUnavailableError):
        await bus.call(Endpoint("nobody", "ping", Ping, Pong), Ping(), timeout_s=5)
    assert time.monotonic() - start < 2.0


async def test_killed_service_leaves_the_watcher(bus: Bus, bus_env: dict[str, str]) -> None:
    left = asyncio.Event()
    watcher = bus.watch_alive(on_leave=lambda s: left.set() if s == "echo" else None)
    proc = subprocess.Popen([sys.executable, "-m", "tests.bus.echo_service"], env=bus_env, cwd=REPO)
    try:
        assert not await watcher.wait_for({"echo"}, 15)
        proc.send_signal(signal.SIGKILL)
        start = time.monotonic()
        await asyncio.wait_for(left.wait(), 3.0)
        assert "echo" not in watcher.alive
        assert time.monotonic() - start < 3.0
    finally:
        proc.kill()
        proc.wait()


async def test_garbage_payload_is_dropped_and_next_message_arrives(bus: Bus) -> None:
    topic = Topic("tester", "text", Text)
    key = topic.key(bus.cell)
    sub = bus.subscribe(topic)
    pub = bus.publisher(topic)
    await asyncio.sleep(0.1)
    bus.session.put(key, b"\x00\xffnot json")
    bus.session.put(key, b'{"header": {"cell": "x", "source": "y"}, "txt": "typo"}')
    pub.put(Text(header=pub.header(), text="good"))
    msg = await sub.next(timeout_s=5)
    assert msg.text == "good"
    assert sub.invalid == 2


async def test_frames_travel_binary_and_bit_exact(bus: Bus) -> None:
    sub = bus.subscribe_frames(endpoints.camera("head"))
    pub = bus.frame_publisher(endpoints.camera("head"))
    await asyncio.sleep(0.1)
    rng = np.random.default_rng(0)
    rgb = rng.integers(0, 256, (480, 640, 3), dtype=np.uint8)
    depth = rng.random((480, 640), dtype=np.float32) * 2
    meta = CameraFrameMeta(
        header=pub.header(),
        camera="head",
        intrinsics=CameraIntrinsics(
            width_px=640, height_px=480, fx_px=500, fy_px=500, cx_px=320, cy_px=240
        ),
        T_world_cam=np.eye(4).tolist(),
    )
    pub.put(Frame(meta, {"rgb": rgb, "depth_m": depth}))
    frame = await sub.next(timeout_s=5)
    assert np.array_equal(frame.arrays["rgb"], rgb)
    assert np.array_equal(frame.arrays["depth_m"], depth)
    assert frame.meta == meta


async def test_keep_newest_stream_drops_oldest_for_slow_consumer(bus: Bus) -> None:
    topic = Topic("tester", "burst", Text)
    sub = bus.subscribe(topic, maxsize=2, overflow=Overflow.KEEP_NEWEST)
    pub = bus.publisher(topic)
    await asyncio.sleep(0.1)
    for i in range(50):
        pub.put(Text(header=pub.header(), text=str(i)))
    await asyncio.sleep(0.5)
    got = [(await sub.next(1)).text, (await sub.next(1)).text]
    assert got == ["48", "49"]
    assert sub.dropped == 48


async def test_closed_bus_refuses_use(bus_settings: BusSettings) -> None:
    bus = Bus(bus_settings, "tester")
    with pytest.raises(BusClosedError):
        bus.publisher(Topic("x", "y", Text))
    bus.open()
    bus.close()
    with pytest.raises(BusClosedError):
        bus.publisher(Topic("x", "y", Text))
    with pytest.raises(BusClosedError):
        bus.open()


def test_service_stops_cleanly_on_sigint(bus_env: dict[str, str]) -> None:
    with subprocess.Popen(
        [sys.executable, "-m", "tests.bus.echo_service"],
        env=bus_env,
        cwd=REPO,
        stderr=subprocess.PIPE,
        text=True,
    ) as proc:
        assert proc.stderr is not None
        for line in proc.stderr:
            if "started in cell" in line:
                break
        proc.send_signal(signal.SIGINT)
        _, rest = proc.communicate(timeout=10)
        assert proc.returncode == 0, rest
        assert "stopped on signal" in rest
