"""Payload codec: JSON for control messages, binary frames for sensor data.

Frame layout (little-endian)::

    b"Z2F1" | u32 header_len | header JSON (utf-8) | zero padding to 64 | array bytes ...

The header JSON is ``{"meta": <pydantic model JSON>, "arrays": [{"name", "dtype", "shape",
"offset", "nbytes"}, ...]}``; ``offset`` counts from the start of the array section, and every
array starts on a 64-byte boundary. Decoding returns read-only numpy views into the received
buffer (no copy). Arrays are C-contiguous; any dtype numpy can describe with ``dtype.str`` works.
"""

from __future__ import annotations

import json
import struct
from dataclasses import dataclass, field
from typing import Any, Generic, TypeVar

import numpy as np
from pydantic import BaseModel, ValidationError

from services.bus.errors import DecodeError

__all__ = [
    "Frame",
    "decode_frame",
    "decode_model",
    "encode_frame",
    "encode_model",
    "first_error",
]

M = TypeVar("M", bound=BaseModel)

_MAGIC = b"Z2F1"
_ALIGN = 64
_PAD = bytes(_ALIGN)


def encode_model(model: BaseModel) -> bytes:
    return model.model_dump_json().encode()


def decode_model(model_type: type[M], data: bytes | bytearray) -> M:
    try:
        return model_type.model_validate_json(data)
    except ValidationError as exc:
        raise DecodeError(f"not a valid {model_type.__name__}: {first_error(exc)}") from exc


def first_error(exc: ValidationError) -> str:
    errors = exc.errors()
    if not errors:
        return str(exc)
    e = errors[0]
    loc = ".".join(str(p) for p in e.get("loc", ())) or "<root>"
    more = f" (+{len(errors) - 1} more)" if len(errors) > 1 else ""
    return f"{loc}: {e.get('msg')}{more}"


@dataclass(slots=True)
class Frame(Generic[M]):
    """A typed header plus named arrays, as carried by one binary payload."""

    meta: M
    arrays: dict[str, np.ndarray[Any, Any]] = field(default_factory=dict)


def _pad_len(n: int) -> int:
    return (-n) % _ALIGN


def encode_frame(frame: Frame[Any]) -> bytes:
    descs: list[dict[str, Any]] = []
    chunks: list[bytes | memoryview] = []
    offset = 0
    for name, arr in frame.arrays.items():
        a = np.ascontiguousarray(arr)
        if a.dtype.hasobject:
            raise TypeError(f"array {name!r} has dtype object; only plain numeric arrays travel")
        nbytes = a.nbytes
        descs.append(
            {
                "name": name,
                "dtype": a.dtype.str,
                "shape": list(a.shape),
                "offset": offset,
                "nbytes": nbytes,
            }
        )
        chunks.append(a.data.cast("B") if nbytes else b"")
        pad = _pad_len(nbytes)
        if pad:
            chunks.append(_PAD[:pad])
        offset += nbytes + pad
    header = json.dumps(
        {"meta": frame.meta.model_dump(mode="json"), "arrays": descs}, separators=(",", ":")
    ).encode()
    lead = _MAGIC + struct.pack("<I", len(header)) + header
    lead += _PAD[: _pad_len(len(lead))]
    return b"".join([lead, *chunks])


def decode_frame(meta_type: type[M], data: bytes | bytearray | memoryview) -> Frame[M]:
    buf = memoryview(data)
    if len(buf) < 8 or bytes(buf[:4]) != _MAGIC:
        raise DecodeError("not a Z2F1 frame (bad magic)")
    (hlen,) = struct.unpack_from("<I", buf, 4)
    if 8 + hlen > len(buf):
        raise DecodeError(f"frame header length {hlen} exceeds payload of {len(buf)} bytes")
    try:
        header = json.loads(bytes(buf[8 : 8 + hlen]))
        descs = header["arrays"]
        meta_raw = header["meta"]
    except (ValueError, KeyError, TypeError) as exc:
        raise DecodeError(f"frame header is not valid JSON with meta/arrays: {exc}") from exc
    try:
        meta = meta_type.model_validate(meta_raw)
    except ValidationError as exc:
        name = meta_type.__name__
        raise DecodeError(f"frame meta is not a valid {name}: {first_error(exc)}") from exc
    start = 8 + hlen
    start += _pad_len(start)
    arrays: dict[str, np.ndarray[Any, Any]] = {}
    for d in descs:
        try:
            dtype = np.dtype(d["dtype"])
            shape = tuple(int(s) for s in d["shape"])
            lo = start + int(d["offset"])
            hi = lo + int(d["nbytes"])
            if hi > len(buf) or int(np.prod(shape)) * dtype.itemsize != int(d["nbytes"]):
                raise DecodeError(f"array {d.get('name')!r} does not fit its declared size")
            arr = np.frombuffer(buf[lo:hi], dtype=dtype).reshape(shape)
        except (KeyError, TypeError, ValueError) as exc:
            raise DecodeError(f"bad array descriptor {d!r}: {exc}") from exc
        arrays[str(d["name"])] = arr
    return Frame(meta=meta, arrays=arrays)
