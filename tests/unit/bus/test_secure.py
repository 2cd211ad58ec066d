"""What ``z2s secure`` writes: the access control the router enforces, read from the cell file,
and configs that speak TLS only, authenticate both ways and keep their keys private."""

from __future__ import annotations

import json
import stat
from pathlib import Path

import pytest

from schemas import topics
from services.bus.secure import SecureCellError, cell_acl, main, make_secure_cell
from z2s.cell_file import load_cell

pytestmark = pytest.mark.unit

CELL = "cell7"


def _who_may(acl: dict[str, object], message: str, key: str, flow: str = "ingress") -> set[str]:
    rules = {r["id"]: r for r in acl["rules"]}  # type: ignore[attr-defined]
    out: set[str] = set()
    for policy in acl["policies"]:  # type: ignore[attr-defined]
        for rid in policy["rules"]:
            r = rules[rid]
            if flow in r["flows"] and message in r["messages"] and key in r["key_exprs"]:
                out.update(policy["subjects"])
    return out


def test_acl_only_motion_may_move_the_arm_and_the_policy_goes_through_it() -> None:
    acl = cell_acl(load_cell(), CELL)
    assert acl["enabled"] is True
    assert acl["default_permission"] == "deny"
    execute = topics.rpc(CELL, "sim", "execute")
    assert _who_may(acl, "query", execute) == {"motion"}
    assert _who_may(acl, "query", topics.rpc(CELL, "motion", "execute")) == {"policy"}
    assert _who_may(acl, "declare_queryable", execute) == {"sim"}
    assert _who_may(acl, "reply", execute) == {"sim"}


def test_acl_only_the_gateway_may_start_a_run_and_only_the_sim_publishes_cameras() -> None:
    acl = cell_acl(load_cell(), CELL)
    assert _who_may(acl, "query", topics.rpc(CELL, "orchestrator", "start")) == {"gateway"}
    assert _who_may(acl, "query", topics.rpc(CELL, "motion", "run_tasks")) == {"orchestrator"}
    head = topics.topic(CELL, "sim", "camera", "head")
    assert _who_may(acl, "put", head) == {"sim"}
    assert "gateway" in _who_may(acl, "put", head, flow="egress")  # the live view
    assert "motion" not in _who_may(acl, "put", head, flow="egress")


def test_acl_each_identity_declares_only_its_own_liveliness_and_every_key_is_the_cells() -> None:
    acl = cell_acl(load_cell(), CELL)
    for service in load_cell().services:
        assert _who_may(acl, "liveliness_token", topics.alive(CELL, service)) == {service}
    keys = [k for r in acl["rules"] for k in r["key_exprs"]]
    assert keys
    assert all(k.startswith(f"z2s/{CELL}/") for k in keys)
    assert not any("**" in k for k in keys)


def test_tls_configs_are_tls_only_mutual_and_private(tmp_path: Path) -> None:
    written = make_secure_cell(tmp_path, ["tls/10.0.0.5:7447"], cell_name=CELL)
    assert set(written) == {"router", "launcher", *load_cell().services}
    for name, path in written.items():
        assert stat.S_IMODE(path.stat().st_mode) == 0o600, name
        conf = json.loads(path.read_text().split("\n", 1)[1])
        link = conf["transport"]["link"]
        assert link["protocols"] == ["tls"]
        assert link["tls"]["enable_mtls"] is True
        assert conf["scouting"]["gossip"]["enabled"] is False
        if name == "router":
            assert conf["mode"] == "router"
            assert conf["listen"]["endpoints"] == ["tls/0.0.0.0:7447"]
            assert conf["access_control"]["enabled"] is True
        else:
            assert conf["mode"] == "client"  # every message passes the router's checks
            assert conf["connect"]["endpoints"] == ["tls/10.0.0.5:7447"]
    assert stat.S_IMODE((tmp_path / "ca-key.pem").stat().st_mode) == 0o600


def test_tls_running_again_keeps_the_cells_ca(tmp_path: Path) -> None:
    make_secure_cell(tmp_path, ["tls/10.0.0.5:7447"], cell_name=CELL)
    ca = (tmp_path / "ca.pem").read_bytes()
    make_secure_cell(tmp_path, ["tls/router.lab:7447"], cell_name=CELL)
    assert (tmp_path / "ca.pem").read_bytes() == ca


@pytest.mark.parametrize("endpoint", ["tcp/10.0.0.5:7447", "tls/10.0.0.5", "10.0.0.5:7447"])
def test_tls_a_router_endpoint_that_is_not_tls_is_refused(tmp_path: Path, endpoint: str) -> None:
    with pytest.raises(SecureCellError, match="must be tls/<host>:<port>"):
        make_secure_cell(tmp_path, [endpoint])
    with pytest.raises(SystemExit):
        main(["--router", endpoint, "--out", str(tmp_path)])
