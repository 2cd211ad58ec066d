"""The cell on three hosts, each a network namespace the test makes (veth links on one LAN
bridge): the router on the first, sim + motion on the second, every other service on the
third, each host started with the documented commands only (``z2s secure`` once, then
``z2s up --only <its part> --zenoh-dir <configs>``). A run completes across them; a machine
on the LAN without the cell's certificate cannot join, and one holding another service's
certificate cannot move the arm. Needs root (CAP_NET_ADMIN) and iproute2.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import subprocess
import sys
import uuid
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import httpx
import pytest
from mcap.reader import make_reader

from bench.chaos import Launched
from schemas import endpoints as ep
from schemas.sim import Arm, JointTrajectory
from services.bus import Bus, BusConfigError, BusSettings, RpcUnavailableError
from services.bus.secure import make_secure_cell
from sim.world import HOME_RAD
from tests.conftest import REPO, child_env
from tests.e2e.runs import one_episode

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(900)]

HOSTS = {  # host -> (its last address octet, the processes it runs)
    "r": (1, ["router"]),
    "m": (2, ["sim", "motion"]),
    "o": (
        3,
        [
            "perception",
            "grasp",
            "verification",
            "orchestrator",
            "recording",
            "correction",
            "memory",
            "gateway",
            "policy",
        ],
    ),
}
TESTER_OCTET = 254  # the test itself: one more machine on the LAN (the root namespace)
PORT = 7447
GATEWAY_PORT = 8080


def _ip(*args: str) -> None:
    subprocess.run(["ip", *args], check=True, capture_output=True, text=True)


def _can_make_namespaces() -> str | None:
    if shutil.which("ip") is None:
        return "iproute2 (ip) is not installed"
    name = f"z2sprobe{os.getpid()}"
    try:
        _ip("netns", "add", name)
    except subprocess.CalledProcessError as exc:
        return f"cannot make a network namespace here: {exc.stderr.strip()}"
    _ip("netns", "del", name)
    return None


@dataclass(frozen=True)
class Lan:
    tag: str
    subnet: str  # "10.231.<n>"

    def ns(self, host: str) -> str:
        return f"z2s{self.tag}{host}"

    def addr(self, host: str) -> str:
        return f"{self.subnet}.{HOSTS[host][0]}"

    @property
    def router(self) -> str:
        return f"tls/{self.addr('r')}:{PORT}"


def _make_lan() -> Lan:
    tag = uuid.uuid4().hex[:4]
    lan = Lan(tag, f"10.231.{int(tag, 16) % 250 + 1}")
    for host in HOSTS:
        _ip("netns", "add", lan.ns(host))
        _ip("-n", lan.ns(host), "link", "set", "lo", "up")
    r = lan.ns("r")
    _ip("-n", r, "link", "add", "br0", "type", "bridge")
    _ip("-n", r, "addr", "add", f"{lan.addr('r')}/24", "dev", "br0")
    _ip("-n", r, "link", "set", "br0", "up")
    for host in ("m", "o"):
        port = f"p{host}"
        _ip(
            "link",
            "add",
            f"z2s{lan.tag}{port}",
            "type",
            "veth",
            "peer",
            "name",
            "eth0",
            "netns",
            lan.ns(host),
        )
        _ip("link", "set", f"z2s{lan.tag}{port}", "netns", r, "name", port)
        _ip("-n", r, "link", "set", port, "master", "br0", "up")
        _ip("-n", lan.ns(host), "addr", "add", f"{lan.addr(host)}/24", "dev", "eth0")
        _ip("-n", lan.ns(host), "link", "set", "eth0", "up")
    tester = f"z2s{lan.tag}t"
    _ip("link", "add", tester, "type", "veth", "peer", "name", "pt", "netns", r)
    _ip("-n", r, "link", "set", "pt", "master", "br0", "up")
    _ip("addr", "add", f"{lan.subnet}.{TESTER_OCTET}/24", "dev", tester)
    _ip("link", "set", tester, "up")
    return lan


def _drop_lan(lan: Lan) -> None:
    for host in HOSTS:  # a namespace's veth ends go with it, and their peers too
        subprocess.run(["ip", "netns", "del", lan.ns(host)], capture_output=True)


@dataclass(frozen=True)
class Cell:
    lan: Lan
    cell: str
    configs: Path
    token: str
    hosts: dict[str, Launched]

    def settings(self, identity: str, configs: Path | None = None) -> BusSettings:
        return BusSettings(
            cell=self.cell,
            zenoh_config=(configs or self.configs) / f"{identity}.json5",
            rpc_timeout_s=5.0,
        )

    @property
    def api(self) -> str:
        return f"http://{self.lan.addr('o')}:{GATEWAY_PORT}"


@pytest.fixture(scope="module")
def three_hosts(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Cell]:
    why = _can_make_namespaces()
    if why is not None:
        pytest.skip(why)
    lan = _make_lan()
    root = tmp_path_factory.mktemp("netns")
    configs = root / "zenoh-tls"
    cell_name = f"n{lan.tag}"
    token = secrets.token_urlsafe(24)
    hosts: dict[str, Launched] = {}
    try:
        subprocess.run(  # what the README says to run once, on the machine that issues certs
            [
                sys.executable,
                "-m",
                "services.cli",
                "secure",
                "--router",
                lan.router,
                "--out",
                str(configs),
                "--cell",
                cell_name,
            ],
            check=True,
            cwd=REPO,
            env=child_env(),
            capture_output=True,
        )
        for host, (_octet, names) in HOSTS.items():
            env = child_env(
                Z2S_CELL=cell_name,
                Z2S_DATA_DIR=str(root / host),
                Z2S_GATEWAY_HOST=lan.addr("o"),
                Z2S_GATEWAY_PORT=str(GATEWAY_PORT),
                Z2S_GATEWAY_TOKENS=json.dumps([token]),
                Z2S_RECORDING_LIVE_PORT="0",
            )
            args = ["--only", ",".join(names), "--zenoh-dir", str(configs)]
            hosts[host] = Launched(env, args, prefix=["ip", "netns", "exec", lan.ns(host)])
        for launched in hosts.values():
            launched.wait_up(300)
        yield Cell(lan, cell_name, configs, token, hosts)
    finally:
        codes = {host: launched.stop(60) for host, launched in reversed(hosts.items())}
        _drop_lan(lan)
        for host, code in codes.items():
            assert code == 0, f"host {host}: " + "".join(hosts[host].lines[-20:])


def _reach(arm: Arm, delta_rad: float) -> JointTrajectory:
    goal = [HOME_RAD[0] + delta_rad, *HOME_RAD[1:]]
    return JointTrajectory(arm=arm, positions_rad=[list(HOME_RAD), goal], gripper_m=[0.035] * 2)


async def test_netns_tls_a_machine_without_the_cells_certificate_cannot_join(
    three_hosts: Cell, tmp_path: Path
) -> None:
    stranger = tmp_path / "stranger"
    make_secure_cell(stranger, [three_hosts.lan.router], cell_name=three_hosts.cell)
    conf = stranger / "motion.json5"
    head, body = conf.read_text().split("\n", 1)
    stranger_conf = json.loads(body)
    stranger_conf["connect"]["timeout_ms"] = 0  # one try is the question
    conf.write_text(head + "\n" + json.dumps(stranger_conf))
    plain = BusSettings(
        cell=three_hosts.cell,
        zenoh_config=REPO / "deploy" / "zenoh-remote.json5",
        zenoh_connect=[three_hosts.lan.router.replace("tls/", "tcp/")],
    )
    for settings in (plain, three_hosts.settings("motion", stranger)):
        with pytest.raises(BusConfigError, match="cannot open a Zenoh session"):
            async with Bus(settings, "stranger", declare_alive=False):
                pass


async def test_netns_acl_another_services_certificate_cannot_move_the_arm(
    three_hosts: Cell,
) -> None:
    async with Bus(three_hosts.settings("motion"), "motion", declare_alive=False) as watcher:
        before = await _right_arm(watcher)  # read with an identity that may see the joints
        async with Bus(three_hosts.settings("gateway"), "gateway", declare_alive=False) as bus:
            with pytest.raises(RpcUnavailableError):
                await bus.call(ep.SIM_EXECUTE, _reach(Arm.right, 0.5), timeout_s=3.0)
        async with Bus(three_hosts.settings("recording"), "recording", declare_alive=False) as bus:
            truth = await bus.call(ep.SIM_GROUND_TRUTH, ep.SIM_GROUND_TRUTH.request())
            assert truth.objects is not None  # what recording may call, it can
            with pytest.raises(RpcUnavailableError):
                await bus.call(ep.SIM_EXECUTE, _reach(Arm.right, 0.5), timeout_s=3.0)
        after = await _right_arm(watcher)
    assert abs(after[0] - before[0]) < 0.02, (before, after)  # the refused move was 0.5 rad


async def _right_arm(bus: Bus) -> list[float]:
    async with bus.subscribe(ep.JOINT_STATES, maxsize=4) as states:
        js = await states.next(10.0)
    return [p for n, p in zip(js.names, js.position_rad, strict=True) if n.startswith("right_")]


def test_netns_a_run_completes_across_three_hosts(three_hosts: Cell) -> None:
    headers = {"Authorization": f"Bearer {three_hosts.token}"}
    with httpx.Client(base_url=three_hosts.api, headers=headers, timeout=60) as api:
        run = one_episode(api)
    assert run["state"] == "DONE", run
    assert run["episodes_done"] == 1
    episodes = sorted(Path(run["folder"]).rglob("episode.mcap"))
    assert episodes, f"no episode MCAP under {run['folder']}"
    with episodes[0].open("rb") as f:  # recorded on the third host from the second's streams
        topics = {c.topic for c in make_reader(f).get_summary().channels.values()}  # type: ignore[union-attr]
    assert "/joint_states" in topics
