"""The only code that touches Zenoh: typed pub/sub, RPC, liveliness, codec, asyncio bridge."""

from services.bus.bridge import AsyncBridge, Overflow
from services.bus.bus import AliveWatcher, Bus, BusState, FramePublisher, Publisher, Subscription
from services.bus.codec import Frame, decode_frame, decode_model, encode_frame, encode_model
from services.bus.config import BusSettings
from services.bus.errors import (
    BusClosedError,
    BusConfigError,
    BusError,
    DecodeError,
    Rejected,
    RpcError,
    RpcRemoteError,
    RpcTimeoutError,
    RpcUnavailableError,
)
from services.bus.lifecycle import Service, load_settings, run_service, service_main

__all__ = [
    "AliveWatcher",
    "AsyncBridge",
    "Bus",
    "BusClosedError",
    "BusConfigError",
    "BusError",
    "BusSettings",
    "BusState",
    "DecodeError",
    "Frame",
    "FramePublisher",
    "Overflow",
    "Publisher",
    "Rejected",
    "RpcError",
    "RpcRemoteError",
    "RpcTimeoutError",
    "RpcUnavailableError",
    "Service",
    "Subscription",
    "decode_frame",
    "decode_model",
    "encode_frame",
    "encode_model",
    "load_settings",
    "run_service",
    "service_main",
]
