"""HMAC-SHA256 signatures of the generic webhook, inbound and outbound.

The signature covers ``f"{timestamp}.".encode() + body`` (the raw bytes, before any parsing),
so a replayed body with a fresh timestamp does not verify. Header: ``sha256=<hex digest>``.
"""

from __future__ import annotations

import hashlib
import hmac

__all__ = ["sign", "verify"]


def sign(secret: str, timestamp: str, body: bytes) -> str:
    mac = hmac.new(secret.encode(), timestamp.encode() + b"." + body, hashlib.sha256)
    return "sha256=" + mac.hexdigest()


def verify(secret: str, timestamp: str, body: bytes, signature: str) -> bool:
    return hmac.compare_digest(sign(secret, timestamp, body), signature.strip())
