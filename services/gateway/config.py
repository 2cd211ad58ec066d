"""Settings of the gateway (environment prefix ``Z2S_GATEWAY_``).

Secrets (API tokens, bot token, webhook secrets) are ``SecretStr``: they never appear in a log
line, a repr or an error message. Lists are JSON in the environment, e.g.
``Z2S_GATEWAY_TOKENS='["s3cret"]'``.
"""

from __future__ import annotations

import ipaddress
from pathlib import Path

from pydantic import AliasChoices, Field, SecretStr, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from services.bus.config import REPO_ROOT

__all__ = ["DEV_TOKEN", "GatewaySettings", "is_loopback"]

DEV_TOKEN = "z2s-dev-token"  # published in the README: good for a laptop, for nothing else


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False  # a host name other than localhost: reachable from elsewhere


class GatewaySettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="Z2S_GATEWAY_", extra="ignore")

    host: str = "127.0.0.1"  # loopback by default: put a TLS proxy in front to expose it
    port: int = Field(default=8080, ge=0, le=65535)
    # Bearer tokens accepted on every endpoint but /health and the page itself.
    tokens: list[SecretStr] = Field(default_factory=lambda: [SecretStr(DEV_TOKEN)])
    data_dir: Path = Field(
        default=REPO_ROOT / "var",
        validation_alias=AliasChoices("Z2S_GATEWAY_DATA_DIR", "Z2S_DATA_DIR"),
    )
    # How long one bus call to a service may take before the gateway answers 503 (s).
    rpc_timeout_s: float = Field(default=30.0, gt=0)

    # --- phone, inbound ------------------------------------------------------------------
    # Telegram: the secret_token given to setWebhook, and the chat ids allowed to talk.
    telegram_secret_token: SecretStr | None = None
    telegram_allowed_chats: list[int] = Field(default_factory=list)
    # Generic JSON webhook: HMAC-SHA256 key, allowed senders, replay window (s).
    webhook_secret: SecretStr | None = None
    webhook_allowed_senders: list[str] = Field(default_factory=list)
    webhook_window_s: float = Field(default=300.0, gt=0)

    # --- notifications, outbound (each optional) -----------------------------------------
    telegram_bot_token: SecretStr | None = None
    telegram_api_base: str = "https://api.telegram.org"
    telegram_notify_chats: list[int] = Field(default_factory=list)  # default: allowed chats
    ntfy_url: str | None = None  # e.g. https://ntfy.sh/my-cell-alerts
    ntfy_token: SecretStr | None = None
    notify_webhook_url: str | None = None  # signed with webhook_secret when one is set
    notify_attempts: int = Field(default=5, ge=1, le=20)
    notify_backoff_s: float = Field(default=1.0, gt=0)  # doubles per retry
    notify_timeout_s: float = Field(default=10.0, gt=0)
    notify_queue: int = Field(default=64, ge=1)  # per notifier; the oldest is dropped beyond it
    # Where the operator page is reachable from a phone (links in notifications).
    public_url: str | None = None

    @model_validator(mode="after")
    def _exposed_needs_own_token(self) -> GatewaySettings:
        """Off loopback anyone on the network can reach the API: refuse to start with no token
        or with the published development one."""
        if is_loopback(self.host):
            return self
        values = self.token_values()
        if not values or any(not v.strip() for v in values):
            raise ValueError(
                f"Z2S_GATEWAY_HOST={self.host} is reachable from the network: set "
                "Z2S_GATEWAY_TOKENS to your own secret tokens (none is set)"
            )
        if DEV_TOKEN in values:
            raise ValueError(
                f"Z2S_GATEWAY_HOST={self.host} is reachable from the network: the development "
                f"token {DEV_TOKEN!r} is published; set Z2S_GATEWAY_TOKENS to your own secret"
            )
        return self

    def token_values(self) -> list[str]:
        return [t.get_secret_value() for t in self.tokens]
