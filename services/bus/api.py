"""What other packages may import from the bus: the transport every process uses.

Services import :mod:`services.bus` itself; experiments, benchmarks and tests import these names
(from here or from where they are defined) and nothing else of the package.
"""

from services.bus import (
    AliveWatcher,
    AsyncBridge,
    Bus,
    BusClosedError,
    BusConfigError,
    BusError,
    BusSettings,
    BusState,
    DecodeError,
    Frame,
    FramePublisher,
    Overflow,
    Publisher,
    Rejected,
    RpcError,
    RpcRemoteError,
    RpcTimeoutError,
    RpcUnavailableError,
    Service,
    Subscription,
    decode_frame,
    decode_model,
    encode_frame,
    encode_model,
    load_settings,
    run_service,
    service_main,
)
from services.bus.config import REPO_ROOT
from services.bus.memory import MemoryBus, MemoryNetwork
from services.bus.secure import SecureCellError, make_secure_cell

__all__ = [
    "REPO_ROOT",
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
    "MemoryBus",
    "MemoryNetwork",
    "Overflow",
    "Publisher",
    "Rejected",
    "RpcError",
    "RpcRemoteError",
    "RpcTimeoutError",
    "RpcUnavailableError",
    "SecureCellError",
    "Service",
    "Subscription",
    "decode_frame",
    "decode_model",
    "encode_frame",
    "encode_model",
    "load_settings",
    "make_secure_cell",
    "run_service",
    "service_main",
]
