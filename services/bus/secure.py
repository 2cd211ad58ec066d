"""A cell on several machines that no stranger can drive: mutual TLS and access control.

``z2s secure --router tls/10.0.0.5:7447 --out var/zenoh-tls`` makes, from the cell file:

- a certificate authority for the cell (``ca.pem``, ``ca-key.pem``; kept when the command is
  run again, so hosts that trust it keep trusting the new certificates),
- one certificate per identity (its common name is the identity): the router, the launcher
  (it only watches who is alive) and every service of ``deploy/cell.yaml``,
- one self-contained Zenoh config per identity, ``<identity>.json5`` (mode, endpoints, the CA,
  its certificate and private key inline; file mode 0600): copy to each host the files of the
  processes it runs, and start them with ``z2s up --only <names> --zenoh-dir <dir>``.

The router listens on TLS only and requires a client certificate signed by the cell's CA
(mTLS); every service is a client of it (no peer-to-peer links, so every message passes the
router's checks). The router's access control denies by default and allows each identity
exactly what the cell file says its process does: serve its endpoints, call the endpoints it
uses, publish and subscribe to its topics, declare its own liveliness token and watch the
others'. So only the process that lists ``sim/execute`` under ``uses`` (motion; the policy
goes through ``motion/execute``) can move the arm, and only the gateway can start a run. The
cell file is the one source of truth: a service that calls something its entry does not list
is refused on a secure cell (and ``tests/unit/z2s/test_cell_file.py`` holds each entry to the code).

Errors: :class:`SecureCellError` (a ``ValueError``) for a bad endpoint or identity.
"""

from __future__ import annotations

import argparse
import base64
import datetime as dt
import ipaddress
import json
import os
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cryptography import x509
from cryptography.hazmat.primitives import hashes, serialization
from cryptography.hazmat.primitives.asymmetric import ec
from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID

from schemas import endpoints as ep
from schemas import topics
from z2s.cell_file import CELL_FILE, CellFile, load_cell

__all__ = [
    "LAUNCHER",
    "ROUTER",
    "SecureCellError",
    "cell_acl",
    "identities",
    "main",
    "make_secure_cell",
]

ROUTER = "router"
LAUNCHER = "launcher"  # the process manager on each host: watches liveliness, nothing else
CERT_DAYS = 3650
ROUTER_WAIT_MS = 30_000  # how long a client's session waits for the router at start
_PRIVATE = 0o600


class SecureCellError(ValueError):
    """A secure-cell request that cannot be honoured; the message says what to change."""


def identities(cell: CellFile) -> list[str]:
    """Every identity that gets a certificate: the router, the launcher, each service."""
    return [ROUTER, LAUNCHER, *cell.services]


_DECLARED = {d.name: d for d in (*ep.ENDPOINTS, *ep.TOPICS)}


def _key(cell: str, name: str) -> str:
    """The key of a declared endpoint or topic (``<service>/<name>``, as the cell file says)."""
    try:
        return _DECLARED[name].key(cell)
    except KeyError:
        raise SecureCellError(
            f"the cell file names {name!r}, which schemas/endpoints.py does not declare"
        ) from None


def _rule(rid: str, flow: str, messages: list[str], keys: Iterable[str]) -> dict[str, Any]:
    return {
        "id": rid,
        "permission": "allow",
        "flows": [flow],
        "messages": messages,
        "key_exprs": sorted(set(keys)),
    }


def cell_acl(cell: CellFile, cell_name: str) -> dict[str, Any]:
    """The router's ``access_control`` for a cell: deny by default; per identity, what its
    entry in the cell file says it does (ingress: what it sends; egress: what it receives)."""
    alive_any = topics.alive_any(cell_name)
    rules: list[dict[str, Any]] = [
        _rule(
            "watch-alive-in",
            "ingress",
            ["declare_liveliness_subscriber", "liveliness_query"],
            [alive_any],
        ),
        _rule("watch-alive-out", "egress", ["liveliness_token", "reply"], [alive_any]),
    ]
    subjects: list[dict[str, Any]] = []
    policies: list[dict[str, Any]] = []
    for name in [LAUNCHER, *cell.services]:
        granted = ["watch-alive-in", "watch-alive-out"]
        subjects.append({"id": name, "cert_common_names": [name]})
        if name == LAUNCHER:
            policies.append({"rules": granted, "subjects": [name]})
            continue
        spec = cell.processes[name]
        own: list[dict[str, Any]] = [
            _rule(f"{name}-alive", "ingress", ["liveliness_token"], [topics.alive(cell_name, name)])
        ]
        served = [_key(cell_name, e) for e in spec.serves]
        used = [_key(cell_name, e) for e in spec.uses]
        published = [_key(cell_name, t) for t in spec.publishes]
        subscribed = [_key(cell_name, t) for t in spec.subscribes]
        if served:
            own.append(_rule(f"{name}-serve-in", "ingress", ["declare_queryable", "reply"], served))
            own.append(_rule(f"{name}-serve-out", "egress", ["query"], served))
        if used:
            own.append(_rule(f"{name}-call-in", "ingress", ["query"], used))
            own.append(_rule(f"{name}-call-out", "egress", ["reply", "declare_queryable"], used))
        if published:
            own.append(_rule(f"{name}-publish-in", "ingress", ["put", "delete"], published))
            own.append(_rule(f"{name}-publish-out", "egress", ["declare_subscriber"], published))
        if subscribed:
            own.append(_rule(f"{name}-subscribe-in", "ingress", ["declare_subscriber"], subscribed))
            own.append(_rule(f"{name}-subscribe-out", "egress", ["put", "delete"], subscribed))
        rules += own
        policies.append({"rules": granted + [r["id"] for r in own], "subjects": [name]})
    return {
        "enabled": True,
        "default_permission": "deny",
        "rules": rules,
        "subjects": subjects,
        "policies": policies,
    }


# --- certificates ------------------------------------------------------------------------------
def _pem_key(key: ec.EllipticCurvePrivateKey) -> bytes:
    return key.private_bytes(
        serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8, serialization.NoEncryption()
    )


def _write_private(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, _PRIVATE)
    with os.fdopen(fd, "wb") as f:
        f.write(data)
    os.chmod(path, _PRIVATE)  # an existing file keeps its mode through O_CREAT


@dataclass(frozen=True, slots=True)
class _Authority:
    cert: x509.Certificate
    key: ec.EllipticCurvePrivateKey

    @property
    def pem(self) -> bytes:
        return self.cert.public_bytes(serialization.Encoding.PEM)


def _authority(out: Path, cell_name: str) -> _Authority:
    """The cell's CA from ``out`` if it is there, else a new one written there."""
    cert_path, key_path = out / "ca.pem", out / "ca-key.pem"
    if cert_path.is_file() and key_path.is_file():
        key = serialization.load_pem_private_key(key_path.read_bytes(), password=None)
        if not isinstance(key, ec.EllipticCurvePrivateKey):
            raise SecureCellError(f"{key_path} is not this command's CA key (EC P-256)")
        return _Authority(x509.load_pem_x509_certificate(cert_path.read_bytes()), key)
    key = ec.generate_private_key(ec.SECP256R1())
    name = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, f"z2s {cell_name} CA")])
    now = dt.datetime.now(dt.UTC)
    cert = (
        x509.CertificateBuilder()
        .subject_name(name)
        .issuer_name(name)
        .public_key(key.public_key())
        .serial_number(x509.random_serial_number())
        .not_valid_before(now - dt.timedelta(minutes=5))
        .not_valid_after(now + dt.timedelta(days=CERT_DAYS))
        .add_extension(x509.BasicConstraints(ca=True, path_length=0), critical=True)
        .add_extension(
            x509.KeyUsage(
                digital_signature=True,
                key_cert_sign=True,
                crl_sign=True,
                content_commitment=False,
                key_encipherment=False,
                data_encipherment=False,
                key_agreement=False,
                encipher_only=False,
                decipher_only=False,
            ),
            critical=True,
        )
        .sign(key, hashes.SHA256())
    )
    ca = _Authority(cert, key)
    _write_private(key_path, _pem_key(key))
    cert_path.write_bytes(ca.pem)
    return ca


def _san(host: str) -> x509.GeneralName:
    try:
        return x509.IPAddress(ipaddress.ip_address(host))
    except ValueError:
        return x509.DNSName(host)


def _leaf(ca: _Authority, common_name: str, hosts: list[str]) -> tuple[bytes, bytes]:
    """A certificate for ``common_name`` (valid for ``hosts``), signed by the cell's CA."""
    key = ec.generate_private_key(ec.SECP256R1())
    now = dt.datetime.now(dt.UTC)
    cert = (
        x509.CertificateBuilder()
        .subject_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, common_name)]))
        .issuer_name(ca.cert.subject)
        .public_key(key.public_key())
        .serial_number(x509.random_serial_number())
        .not_valid_before(now - dt.timedelta(minutes=5))
        .not_valid_after(now + dt.timedelta(days=CERT_DAYS))
        .add_extension(x509.SubjectAlternativeName([_san(h) for h in hosts]), critical=False)
        .add_extension(x509.BasicConstraints(ca=False, path_length=None), critical=True)
        .add_extension(
            x509.ExtendedKeyUsage(
                [ExtendedKeyUsageOID.SERVER_AUTH, ExtendedKeyUsageOID.CLIENT_AUTH]
            ),
            critical=False,
        )
        .sign(ca.key, hashes.SHA256())
    )
    return cert.public_bytes(serialization.Encoding.PEM), _pem_key(key)


# --- Zenoh configs -----------------------------------------------------------------------------
def _b64(data: bytes) -> str:
    return base64.b64encode(data).decode("ascii")


def _router_host(endpoint: str) -> tuple[str, int]:
    proto, _, address = endpoint.partition("/")
    host, _, port = address.rpartition(":")
    host = host.strip("[]")
    if proto != "tls" or not host or not port.isdigit():
        raise SecureCellError(
            f"router endpoint {endpoint!r} must be tls/<host>:<port>, e.g. tls/10.0.0.5:7447"
        )
    return host, int(port)


def _tls(ca: _Authority, cert: bytes, key: bytes, side: str) -> dict[str, Any]:
    return {
        "root_ca_certificate_base64": _b64(ca.pem),
        "enable_mtls": True,
        "verify_name_on_connect": True,
        f"{side}_certificate_base64": _b64(cert),
        f"{side}_private_key_base64": _b64(key),
    }


def _config(mode: str, endpoints: dict[str, Any], tls: dict[str, Any]) -> dict[str, Any]:
    return {
        "mode": mode,
        **endpoints,
        "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": False}},
        "transport": {"link": {"protocols": ["tls"], "tls": tls}},
    }


def make_secure_cell(
    out: Path,
    routers: list[str],
    cell_name: str = "cell0",
    cell_file: Path = CELL_FILE,
    listen: list[str] | None = None,
) -> dict[str, Path]:
    """Write the CA, certificates and one Zenoh config per identity into ``out``.

    ``routers``: the endpoints the services connect to (``tls/<host>:<port>``; the router's
    certificate is valid for each host). ``listen``: where the router listens (default: every
    interface on the first router endpoint's port). Returns identity -> config file.
    """
    if not routers:
        raise SecureCellError("give the router's endpoint: --router tls/<host>:<port>")
    topics.validate_chunk(cell_name, "cell")
    hosts = [_router_host(e) for e in routers]
    cell = load_cell(cell_file)
    out.mkdir(parents=True, exist_ok=True)
    ca = _authority(out, cell_name)
    written: dict[str, Path] = {}
    for name in identities(cell):
        if name == ROUTER:
            cert, key = _leaf(ca, name, sorted({h for h, _ in hosts}))
            conf = _config(
                "router",
                {"listen": {"endpoints": listen or [f"tls/0.0.0.0:{hosts[0][1]}"]}},
                _tls(ca, cert, key, "listen"),
            )
            conf["access_control"] = cell_acl(cell, cell_name)
        else:
            cert, key = _leaf(ca, name, [name])
            # a host may come up before the router's: wait for it (bounded), then fail loudly
            connect = {"endpoints": list(routers), "timeout_ms": ROUTER_WAIT_MS}
            conf = _config("client", {"connect": connect}, _tls(ca, cert, key, "connect"))
        path = out / f"{name}.json5"
        header = f"// {name} of cell {cell_name}: made by `z2s secure`; holds a private key\n"
        _write_private(path, (header + json.dumps(conf, indent=2) + "\n").encode())
        written[name] = path
    return written


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="z2s secure", description=__doc__.split("\n")[0])
    p.add_argument(
        "--router",
        action="append",
        default=[],
        help="the router's endpoint as the services reach it, tls/<host>:<port> (repeatable)",
    )
    p.add_argument("--listen", action="append", default=None, help="router listen endpoints")
    p.add_argument("--out", type=Path, default=Path("var/zenoh-tls"))
    p.add_argument("--cell", default=os.environ.get("Z2S_CELL", "cell0"), help="the cell's name")
    p.add_argument("--cell-file", type=Path, default=CELL_FILE)
    args = p.parse_args(argv)
    try:
        written = make_secure_cell(args.out, args.router, args.cell, args.cell_file, args.listen)
    except SecureCellError as exc:
        p.error(str(exc))
    for name, path in written.items():
        print(f"{name:<13} {path}")
    print(f"CA: {args.out / 'ca.pem'} (its key ca-key.pem stays with whoever issues certificates)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
