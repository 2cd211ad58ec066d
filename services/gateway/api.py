"""What other packages may import from the gateway: how a phone webhook is signed."""

from services.gateway.signing import sign, verify

__all__ = ["sign", "verify"]
