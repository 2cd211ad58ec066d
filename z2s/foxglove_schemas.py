"""Foxglove's message schemas, read from the foxglove SDK itself (never re-typed here).

The SDK ships each well-known message (``foxglove.JointStates``, ``foxglove.CompressedImage``,
...) with its protobuf definition; :func:`json_schema` turns that definition into the JSON
schema of the message's JSON encoding as Foxglove reads it (timestamps as ``{sec, nsec}``,
``bytes`` as base64 strings, enums as their numbers), with unknown keys refused, so a file we
write in JSON can be validated against the SDK's own definition field by field.
:func:`decode` reads a protobuf-encoded message (the live view's) back into a dict.
"""

from __future__ import annotations

from functools import cache
from typing import Any

import foxglove.messages
from google.protobuf import descriptor_pb2, json_format, message_factory
from google.protobuf.descriptor import FieldDescriptor
from google.protobuf.descriptor_pool import DescriptorPool

__all__ = ["decode", "json_schema"]

_NUMBER = {FieldDescriptor.TYPE_DOUBLE, FieldDescriptor.TYPE_FLOAT}
_TIME = {"google.protobuf.Timestamp", "google.protobuf.Duration"}


@cache
def _pool(name: str) -> tuple[DescriptorPool, str]:
    short = name.removeprefix("foxglove.")
    schema = getattr(foxglove.messages, short).get_schema()
    fds = descriptor_pb2.FileDescriptorSet.FromString(schema.data)
    pool = DescriptorPool()
    for f in fds.file:
        pool.Add(f)
    return pool, schema.name


def _message(desc: Any) -> dict[str, Any]:
    if desc.full_name in _TIME:
        return {
            "type": "object",
            "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}},
            "additionalProperties": False,
        }
    props: dict[str, Any] = {}
    for field in desc.fields:
        if field.type == FieldDescriptor.TYPE_MESSAGE:
            item = _message(field.message_type)
        elif field.type == FieldDescriptor.TYPE_ENUM:
            item = {"type": "integer", "enum": [v.number for v in field.enum_type.values]}
        elif field.type == FieldDescriptor.TYPE_BYTES:
            item = {"type": "string", "contentEncoding": "base64"}
        elif field.type == FieldDescriptor.TYPE_STRING:
            item = {"type": "string"}
        elif field.type == FieldDescriptor.TYPE_BOOL:
            item = {"type": "boolean"}
        elif field.type in _NUMBER:
            item = {"type": "number"}
        else:
            item = {"type": "integer"}
        repeated = field.is_repeated
        props[field.name] = {"type": "array", "items": item} if repeated else item
    return {"type": "object", "properties": props, "additionalProperties": False}


@cache
def json_schema(name: str) -> dict[str, Any]:
    """The JSON schema of ``name`` (e.g. ``"foxglove.JointStates"``) from the SDK's definition."""
    pool, full = _pool(name)
    out = _message(pool.FindMessageTypeByName(full))
    out["title"] = full
    return out


def decode(name: str, data: bytes) -> dict[str, Any]:
    """A protobuf-encoded Foxglove message as a dict (field names as in the schema)."""
    pool, full = _pool(name)
    cls = message_factory.GetMessageClass(pool.FindMessageTypeByName(full))
    msg = cls.FromString(data)
    out: dict[str, Any] = json_format.MessageToDict(msg, preserving_proto_field_name=True)
    return out
