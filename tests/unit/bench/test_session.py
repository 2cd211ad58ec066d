"""The session benchmark's stage shares: each stage is the CPU of the services that do it, the
rest is the orchestration and the rest, and the shares add up to the whole."""

from __future__ import annotations

import pytest

from bench.session import REST, STAGES, stage_shares

pytestmark = pytest.mark.unit


def test_stage_shares_split_the_cells_cpu_by_the_services_that_do_each_stage() -> None:
    by_service = {"sim": 6.0, "grasp": 2.0, "recording": 1.0, "router": 0.5, "gateway": 0.5}
    shares = stage_shares(by_service)
    assert set(shares) == {*STAGES, REST}
    assert shares["sim (render + physics)"] == pytest.approx(0.6)
    assert shares["grasp planning"] == pytest.approx(0.2)
    assert shares["bus (router)"] == pytest.approx(0.05)
    assert shares["perception"] == 0.0
    assert shares[REST] == pytest.approx(0.05)  # the gateway
    assert sum(shares.values()) == pytest.approx(1.0)
