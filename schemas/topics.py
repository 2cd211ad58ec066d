"""The topology of the cell: every Zenoh key expression is built here and nowhere else.

Layout: ``z2s/<cell>/<service>/<topic>``; RPC endpoints are ``z2s/<cell>/<service>/rpc/<method>``;
liveliness tokens are ``z2s/<cell>/alive/<service>``. ``<cell>`` names one robot work cell, so
several cells share one Zenoh network.

The endpoints and topics themselves are declared once, typed, in :mod:`schemas.endpoints`;
who serves and who uses each is written in ``deploy/cell.yaml`` (checked against the services
by a test).
"""

from __future__ import annotations

import re

__all__ = [
    "PREFIX",
    "alive",
    "alive_any",
    "cell_prefix",
    "rpc",
    "service_from_alive",
    "topic",
    "validate_chunk",
]

PREFIX = "z2s"
_CHUNK = re.compile(r"^[A-Za-z0-9_.-]+$")


def validate_chunk(value: str, what: str) -> str:
    """Return ``value`` if it is a single key-expression chunk, else raise ``ValueError``."""
    if not _CHUNK.match(value):
        raise ValueError(
            f"{what} {value!r} must be one key chunk of letters, digits, '_', '-' or '.'"
            " (no '/', '*', '$' or spaces)"
        )
    return value


def cell_prefix(cell: str) -> str:
    return f"{PREFIX}/{validate_chunk(cell, 'cell')}"


def topic(cell: str, service: str, *parts: str) -> str:
    """``z2s/<cell>/<service>/<parts...>``."""
    chunks = [validate_chunk(p, "topic part") for p in parts]
    return "/".join([cell_prefix(cell), validate_chunk(service, "service"), *chunks])


def rpc(cell: str, service: str, method: str) -> str:
    return topic(cell, service, "rpc", method)


def alive(cell: str, service: str) -> str:
    return f"{cell_prefix(cell)}/alive/{validate_chunk(service, 'service')}"


def alive_any(cell: str) -> str:
    return f"{cell_prefix(cell)}/alive/*"


def service_from_alive(key: str) -> str:
    """The service name from a liveliness key built by :func:`alive`."""
    return key.rsplit("/", 1)[-1]
