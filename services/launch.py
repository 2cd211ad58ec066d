"""Start the whole cell with one command: ``make run`` (with a demo run) or ``make up``.

    python -m services.launch --demo        # router + every service + a demo collection run
    python -m services.launch               # the cluster only; start runs with the REST API
    python -m services.launch --only sim,motion --zenoh-dir var/zenoh-tls   # one host's part

On several machines each host runs its part of the cell file (``--only``); ``--zenoh-dir``
gives every process its own Zenoh config from ``z2s secure`` (mutual TLS, the router's access
control), so the same command starts a secure cell. The bindings file (``Z2S_BINDINGS``,
default ``deploy/bindings/sim.yaml``) picks the cell driver: the simulator, or the hardware
driver (``python -m hardware``) when it binds real arms and cameras.

The processes are those of ``deploy/cell.yaml``, run under supervisord
(:mod:`services.supervision`): one that exits is restarted, one that hangs (it left the bus
while its process still runs) is restarted by the watchdog, and one that keeps failing is left
stopped after its restart budget. Each process logs to ``<data dir>/logs/<name>.log`` and the
launcher's record of starts, restarts and exit codes goes to ``<data dir>/logs/cluster.log``, so
the terminal shows only the run's progress. The launcher waits until every service is alive on
the bus and the gateway answers, then (``--demo``) starts a run through the gateway and prints
its phases, verdicts, episodes and alerts, with where to answer an alert. Ctrl-C (SIGINT) or
SIGTERM stops every process, at any moment of a run; the exit code is 0 when all of them
stopped cleanly.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import signal
import sys
import threading
import time
from pathlib import Path
from types import FrameType
from typing import Any, TextIO

import httpx

from schemas.bindings import BINDINGS_FILE, BindingsError, load_bindings
from schemas.run import RunCreate
from schemas.sim import FailureKnobs, SceneReset
from services.bus import Bus, BusSettings, load_settings
from services.bus.config import REPO_ROOT
from services.gateway.config import DEV_TOKEN, GatewaySettings
from services.supervision import Supervisor, Watchdog
from z2s.cell_file import CELL_FILE, load_cell

__all__ = ["cell_services", "main"]


def cell_services(cell_file: Path = CELL_FILE) -> list[str]:
    """The services a cell runs (every process of the cell file but the router), in order."""
    return load_cell(cell_file).services


def _say(line: str) -> None:
    print(f"[z2s] {line}", flush=True)


class Follower:
    """Waits for the cluster, then (optionally) starts the demo run and prints its progress."""

    def __init__(
        self,
        services: list[str],
        demo: RunCreate | None,
        gateway: GatewaySettings,
        watchdog: Watchdog | None = None,
        zenoh_config: Path | None = None,
    ):
        self.services = services
        self.zenoh_config = zenoh_config
        self.demo = demo
        self.gateway = gateway
        self.watchdog = watchdog
        host = "127.0.0.1" if gateway.host in ("0.0.0.0", "::") else gateway.host
        self.base = f"http://{host}:{gateway.port}"
        self.headers = {"Authorization": f"Bearer {gateway.token_values()[0]}"}
        self.ready = threading.Event()

    def run(self) -> None:
        try:
            asyncio.run(self._main())
        except Exception as exc:  # the cluster keeps running; say why following stopped
            _say(f"stopped following: {exc}")

    async def _main(self) -> None:
        own = {"zenoh_config": self.zenoh_config} if self.zenoh_config is not None else {}
        settings = load_settings(BusSettings, **own)
        dog = self.watchdog
        async with Bus(settings, "launcher", declare_alive=False) as bus:
            watcher = bus.watch_alive(
                on_join=dog.joined if dog else None, on_leave=dog.left if dog else None
            )
            absent = await watcher.wait_for(set(self.services), 180)
            if absent:
                _say(f"still not alive after 180 s: {sorted(absent)} (see the cluster log)")
            watching = None
            if dog is not None:
                ours = set(self.services)
                watching = asyncio.create_task(dog.run(lambda: watcher.alive & ours))
            try:
                if not absent:
                    await self._start_and_follow()
                if watching is not None:
                    await watching  # until the launcher stops
            finally:
                if watching is not None:
                    watching.cancel()

    async def _start_and_follow(self) -> None:
        if "gateway" not in self.services:  # another host serves the REST API
            self.ready.set()
            here = ", ".join(self.services) or "the router"
            _say(f"this host's part is up ({here}); Ctrl-C stops them")
            return
        async with httpx.AsyncClient(base_url=self.base, headers=self.headers, timeout=30) as web:
            for _ in range(600):
                try:
                    if (await web.get("/health")).status_code == 200:
                        break
                except httpx.HTTPError:
                    pass
                await asyncio.sleep(0.1)
            self.ready.set()
            _say(f"all {len(self.services)} services are alive")
            _say(f"operator page: {self.base}/   API docs: {self.base}/docs")
            if self.gateway.token_values()[0] == DEV_TOKEN:
                _say(f"sign in with the development token {DEV_TOKEN!r} (Z2S_GATEWAY_TOKENS)")
            if self.demo is None:
                _say("cluster up; start a run with POST /runs (README); Ctrl-C stops everything")
                return
            resp = await web.post("/runs", json=self.demo.model_dump(mode="json"), timeout=180)
            if resp.status_code != 201:
                _say(f"the demo run was refused ({resp.status_code}): {resp.text}")
                return
            run = resp.json()
            _say(f"demo run {run['run_id']}: {self.demo.target_episodes} episodes, {run['folder']}")
            await self._follow(web, run["run_id"])

    async def _follow(self, web: httpx.AsyncClient, run_id: str) -> None:
        async with web.stream("GET", "/events", params={"run_id": run_id}, timeout=None) as resp:
            kind = ""
            async for line in resp.aiter_lines():
                if line.startswith("event:"):
                    kind = line[6:].strip()
                elif line.startswith("data:") and kind == "run":
                    ev = json.loads(line[5:])
                    if self._print(ev, run_id):
                        return

    def _print(self, ev: dict[str, Any], run_id: str) -> bool:
        kind, state, text = ev["kind"], ev["state"], ev["text"]
        if kind == "alert":
            _say(f"ALERT {text}")
            _say(f"  answer it at {self.base}/#run={run_id} (or from the phone channel)")
        elif kind == "episode":
            data = ev["data"]
            mark = "counted" if data.get("counted") else data.get("outcome") or ""
            _say(f"episode {text}: {mark}")
        elif kind == "summary":
            s = ev["data"].get("summary") or {}
            _say(
                f"run DONE: {s.get('successful_episodes')}/{s.get('attempted_episodes')} "
                f"episodes succeeded, {s.get('alerts')} alerts, TpHM {s.get('tphm', 0):.2f}"
            )
            _say("the cluster stays up; Ctrl-C stops everything")
            return True
        elif state == "ABORTED":
            _say(f"run ABORTED: {text}")
            return True
        elif kind in ("attempt", "verdict", "feedback", "plan") or kind == "state":
            _say(f"[{state}] {text}")
        return False


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="z2s up", description=__doc__.split("\n")[0])
    p.add_argument("--demo", action="store_true", help="start a demo collection run in sim")
    p.add_argument("--episodes", type=int, default=3)
    p.add_argument("--objects", default="banana,avocado")
    p.add_argument("--cell", type=Path, default=CELL_FILE, help="the cell file (processes)")
    p.add_argument("--log", type=Path, default=None, help="cluster log (default: <data>/logs)")
    p.add_argument(
        "--only",
        default=os.environ.get("Z2S_PROCESSES", ""),
        help="comma-separated processes of the cell file this host runs (default: all)",
    )
    p.add_argument(
        "--zenoh-dir",
        type=Path,
        default=os.environ.get("Z2S_ZENOH_DIR") or None,
        help="a secure cell's configs (z2s secure): each process uses <dir>/<name>.json5",
    )
    args = p.parse_args(argv)

    gateway = load_settings(GatewaySettings)
    log_path = args.log or gateway.data_dir / "logs" / "cluster.log"
    log_path.parent.mkdir(parents=True, exist_ok=True)
    bindings_file = Path(os.environ.get("Z2S_BINDINGS") or BINDINGS_FILE)
    try:
        bindings = load_bindings(bindings_file)
    except BindingsError as exc:
        p.error(str(exc))
    cell = load_cell(args.cell).for_bindings(bindings)
    names = [n.strip() for n in args.only.split(",") if n.strip()] or list(cell.processes)
    unknown = [n for n in names if n not in cell.processes]
    if unknown:
        p.error(f"--only names {unknown}, not processes of {args.cell}: {list(cell.processes)}")
    services = [n for n in cell.services if n in names]
    program_env: dict[str, dict[str, str]] = {}
    launcher_config = None
    if args.zenoh_dir is not None:
        zdir = args.zenoh_dir.resolve()
        for name in ["launcher", *names]:
            if not (zdir / f"{name}.json5").is_file():
                p.error(f"{zdir / f'{name}.json5'} is missing: make it with `z2s secure`")
        for name in names:
            key = "Z2S_ROUTER_CONFIG" if name == "router" else "Z2S_ZENOH_CONFIG"
            program_env[name] = {key: str(zdir / f"{name}.json5")}
        launcher_config = zdir / "launcher.json5"
    demo = None
    if args.demo and not bindings.simulated:
        p.error(f"--demo runs in the simulator; {bindings_file} binds hardware: start runs by REST")
    if args.demo and "gateway" not in names:
        p.error("--demo starts its run through the gateway: run it on the gateway's host")
    if args.demo:
        demo = RunCreate(
            target_episodes=args.episodes,
            auto_confirm=True,
            scenario=SceneReset(
                scene="basket", objects=args.objects.split(","), seed=0, knobs=FailureKnobs()
            ),
        )

    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO_ROOT), env.get("PYTHONPATH")]))
    env.setdefault("MUJOCO_GL", "egl")
    bin_dir = str(Path(sys.executable).parent)
    env["PATH"] = bin_dir + os.pathsep + env.get("PATH", "")

    out: TextIO = log_path.open("a", buffering=1, encoding="utf-8")

    def note(line: str, loud: bool = False) -> None:
        out.write(f"{time.strftime('%Y-%m-%d %H:%M:%S')} {line}\n")
        if loud:
            _say(line)

    stop = threading.Event()

    def on_signal(signum: int, frame: FrameType | None) -> None:
        stop.set()

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    sup = Supervisor(cell, gateway.data_dir / "run", log_path.parent, env, names, program_env)
    _say(f"starting {len(names)} processes from {args.cell}; logs: {log_path.parent}")
    t0 = time.monotonic()
    sup.start(REPO_ROOT)
    note(f"supervisord started: {', '.join(names)} ({sup.conf})")
    watchdog = Watchdog(sup, lambda line: note(line, loud=True))
    follower = Follower(services, demo, gateway, watchdog, launcher_config)
    threading.Thread(target=follower.run, name="follower", daemon=True).start()
    while not stop.wait(0.5):  # until Ctrl-C / SIGTERM
        if not sup.alive:
            note("supervisord exited by itself", loud=True)
            break
    watchdog.stopping = True
    _say("stopping every process ...")
    codes = sup.stop_all()
    for name in names:
        note(f"{name} stopped (rc={codes.get(name)})")
    sup.shutdown()
    out.close()
    bad = {n: codes.get(n) for n in names if codes.get(n) != 0}
    if bad:
        _say(f"stopped after {time.monotonic() - t0:.0f} s; unclean exits: {bad} (see {log_path})")
        return 1
    _say("every process stopped cleanly")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
