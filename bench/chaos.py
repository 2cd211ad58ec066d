"""Chaos: the whole cell under the launcher's supervisor, a real run, one process SIGKILLed in
the middle of a collection phase; did the run finish with exactly K counted episodes, none
twice, every episode's MCAP readable, and how long until the killed process was back?

``python -m bench chaos [--episodes K]`` kills each process of the cell in turn (the router
included) and prints the table; ``tests/e2e/test_chaos.py`` runs two of them in the suite.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import xmlrpc.client
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import httpx
from supervisor.xmlrpc import SupervisorTransport

from bench.harness import REPO, child_env, print_table
from schemas.memory import NewEntry, SettleTime
from schemas.run import RunCreate
from schemas.sim import FailureKnobs, SceneReset
from services.memory.api import CorrectiveMemory
from services.recording.api import read_messages
from z2s.cell_file import load_cell
from z2s.journal import Journal, replay

__all__ = [
    "OTHER_FAULTS",
    "ChaosResult",
    "Launched",
    "can_mount_tmpfs",
    "chaos_trial",
    "supervised_pid",
]

OTHER_FAULTS = ("disk_full", "memory_nonsense")  # faults that are not a killed process


class Launched:
    """``python -m services.launch`` (what ``make up`` runs) as a child: its printed lines,
    waiting for the cluster, Ctrl-C and the exit code."""

    def __init__(
        self, env: dict[str, str], args: list[str] | None = None, prefix: list[str] | None = None
    ) -> None:
        """``args``: the launcher's (e.g. ``--only sim,motion``); ``prefix``: what runs it (e.g.
        ``ip netns exec <ns>`` for a host of its own)."""
        self.proc = subprocess.Popen(
            [*(prefix or []), sys.executable, "-m", "services.launch", *(args or [])],
            env=env,
            cwd=REPO,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
        )
        self.lines: list[str] = []
        self._reader = threading.Thread(
            target=lambda: self.lines.extend(self.proc.stdout or []), daemon=True
        )
        self._reader.start()

    def wait_up(self, timeout_s: float = 240) -> None:
        deadline = time.monotonic() + timeout_s
        while not any(("cluster up" in line or "Ctrl-C stops them" in line) for line in self.lines):
            if self.proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("the cell did not come up:\n" + "".join(self.lines[-20:]))
            time.sleep(0.2)

    def stop(self, timeout_s: float = 90) -> int:
        """Ctrl-C; the launcher's exit code (killed and -9 past ``timeout_s``)."""
        self.proc.send_signal(signal.SIGINT)
        try:
            code = self.proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            code = -9
        self._reader.join(timeout=5)
        if self.proc.stdout is not None:
            self.proc.stdout.close()
        return code


@dataclass(frozen=True, slots=True)
class ChaosResult:
    victim: str
    finished: bool  # the run reached DONE
    back_s: float | None  # SIGKILL to the new process running; None: never back
    counted: int  # episodes counted
    duplicated: int  # episode indices counted more than once
    lost: int  # of K, never counted
    unreadable: int  # episode MCAPs no reader opens
    alerts: int
    wall_s: float
    note: str = ""


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def supervised_pid(sock: Path, name: str) -> int:
    """The process's pid while supervisord says it runs, else 0."""
    transport = SupervisorTransport(None, None, f"unix://{sock}")
    try:
        proxy = xmlrpc.client.ServerProxy("http://127.0.0.1", transport=transport)
        info = proxy.supervisor.getProcessInfo(name)
    finally:
        transport.close()
    assert isinstance(info, dict)
    return int(info["pid"]) if info["statename"] == "RUNNING" else 0


@dataclass(frozen=True, slots=True)
class _Live:
    """What a fault needs of the running cell."""

    api: httpx.Client
    run_id: str
    data_dir: Path
    sock: Path


# injects a fault into a run that is collecting; returns the seconds until the cell recovered
# (None: it never did) and a note for the table
Fault = Callable[[_Live], tuple[float | None, str]]


def _sigkill(victim: str) -> Fault:
    def inject(live: _Live) -> tuple[float | None, str]:
        old = supervised_pid(live.sock, victim)
        os.kill(old, signal.SIGKILL)
        t0 = time.monotonic()
        while time.monotonic() - t0 < 60:
            try:
                if supervised_pid(live.sock, victim) not in (0, old):
                    return time.monotonic() - t0, ""
            except OSError:
                pass
            time.sleep(0.1)
        return None, "never restarted"

    return inject


def _status(live: _Live) -> dict[str, Any]:
    try:
        out: dict[str, Any] = live.api.get(f"/runs/{live.run_id}", timeout=10).json()
        return out
    except httpx.HTTPError:
        return {"state": "?"}  # the gateway itself may be the one restarting


def _disk_full(live: _Live) -> tuple[float | None, str]:
    """The runs' disk (a small tmpfs) fills up mid-episode; the run must wait with an
    infrastructure ALERT; then the space is freed and the run must go on by itself."""
    filler = live.data_dir / "runs" / "filler.bin"
    chunk = b"\0" * (1 << 20)
    with filler.open("wb") as f:
        try:
            while True:
                f.write(chunk)
                f.flush()
        except OSError:
            pass  # full
    t0 = time.monotonic()
    note = ""
    while time.monotonic() - t0 < 60:
        msg = str(_status(live).get("message", ""))
        if msg.startswith("waiting for room on disk"):
            note = msg[:90]
            break
        time.sleep(0.2)
    else:
        filler.unlink()
        return None, "no infrastructure ALERT while the disk was full"
    filler.unlink()
    t1 = time.monotonic()
    while time.monotonic() - t1 < 60:
        if not str(_status(live).get("message", "")).startswith("waiting for room on disk"):
            return time.monotonic() - t1, note
        time.sleep(0.2)
    return None, "still waiting after the space was freed"


SEEDED_RULE = NewEntry(group="verification", correction=SettleTime(seconds=0.7))


def _memory_nonsense(live: _Live) -> tuple[float | None, str]:
    """The memory file is edited into nonsense mid-run: the error must name the line and the
    last good rules stay in force (the next attempts still apply the seeded rule)."""
    path = live.data_dir / "corrective_memory.md"
    lines = path.read_text().splitlines()
    bad = next(i for i, line in enumerate(lines) if line.startswith("- correction:"))
    lines[bad] = "- correction: {this is not JSON"
    path.write_text("\n".join(lines) + "\n")
    t0 = time.monotonic()
    while time.monotonic() - t0 < 30:
        error = live.api.get("/memory", timeout=10).json().get("error") or ""
        if f"line {bad + 1}" in error:
            return time.monotonic() - t0, f"error names line {bad + 1}"
        time.sleep(0.2)
    return None, "the broken line was never reported"


def _mount_tmpfs(where: Path, size_mb: int) -> None:
    where.mkdir(parents=True, exist_ok=True)
    subprocess.run(
        ["mount", "-t", "tmpfs", "-o", f"size={size_mb}m", "tmpfs", str(where)],
        check=True,
        capture_output=True,
    )


def can_mount_tmpfs() -> str | None:
    """None if this machine lets us mount a small tmpfs (root), else why not."""
    with tempfile.TemporaryDirectory() as d:
        try:
            _mount_tmpfs(Path(d) / "t", 1)
        except (OSError, subprocess.CalledProcessError) as exc:
            return f"cannot mount a tmpfs here: {getattr(exc, 'stderr', '') or exc}"
        subprocess.run(["umount", str(Path(d) / "t")], check=False)
    return None


DISK_MB = 160  # the runs' tmpfs in the disk-full trial: room for a few episodes


def chaos_trial(victim: str, data_dir: Path, k: int = 2, timeout_s: float = 600) -> ChaosResult:
    """One run of ``k`` episodes with a fault 1.5 s into the first collection: ``victim`` a
    process of the cell (SIGKILLed), ``disk_full`` or ``memory_nonsense``."""
    match victim:
        case "disk_full":
            _mount_tmpfs(data_dir / "runs", DISK_MB)
            try:
                return _trial(victim, _disk_full, data_dir, k, timeout_s)
            finally:
                subprocess.run(["umount", "-l", str(data_dir / "runs")], check=False)
        case "memory_nonsense":
            CorrectiveMemory(data_dir / "corrective_memory.md").change(
                [SEEDED_RULE], "wait a little longer before you look", [], []
            )
            return _trial(victim, _memory_nonsense, data_dir, k, timeout_s)
        case _:
            return _trial(victim, _sigkill(victim), data_dir, k, timeout_s)


def _trial(victim: str, fault: Fault, data_dir: Path, k: int, timeout_s: float) -> ChaosResult:
    router, gateway, token = _free_port(), _free_port(), "chaos-token"
    env = child_env(
        Z2S_CELL=f"chaos{victim.replace('_', '')}",
        Z2S_ROUTER_LISTEN=f"tcp/127.0.0.1:{router}",
        Z2S_ZENOH_CONNECT=f"tcp/127.0.0.1:{router}",
        Z2S_DATA_DIR=str(data_dir),
        Z2S_GATEWAY_PORT=str(gateway),
        Z2S_GATEWAY_TOKENS=f'["{token}"]',
        Z2S_RECORDING_LIVE_PORT="0",
        MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"),
    )
    t_start = time.monotonic()
    cell = Launched(env)
    sock = data_dir / "run" / "supervisor.sock"
    back_s: float | None = None
    run: dict[str, Any] = {}
    note = ""
    try:
        cell.wait_up()
        headers = {"Authorization": f"Bearer {token}"}
        with httpx.Client(base_url=f"http://127.0.0.1:{gateway}", headers=headers) as api:
            create = RunCreate(
                target_episodes=k,
                auto_confirm=True,
                scenario=SceneReset(
                    scene="basket", objects=["banana"], seed=2, knobs=FailureKnobs()
                ),
            )
            r = api.post("/runs", json=create.model_dump(mode="json"), timeout=180)
            r.raise_for_status()
            run_id = r.json()["run_id"]
            live = _Live(api, run_id, data_dir, sock)
            deadline = time.monotonic() + 300
            while api.get(f"/runs/{run_id}").json()["state"] != "COLLECT":
                if time.monotonic() > deadline:
                    raise RuntimeError("the run never started collecting")
                time.sleep(0.1)
            time.sleep(1.5)  # mid-phase: the arm is moving
            back_s, note = fault(live)
            deadline = time.monotonic() + timeout_s
            while True:
                run = _status(live)
                if run.get("state") in ("DONE", "ABORTED") or time.monotonic() > deadline:
                    break
                if run.get("state") == "AWAIT_FEEDBACK":  # the operator puts the scene back
                    api.post(
                        f"/runs/{run_id}/feedback",
                        json={"utterance": "I reset it by hand", "physical_reset": True},
                        timeout=60,
                    )
                time.sleep(0.5)
    except (RuntimeError, httpx.HTTPError, OSError) as exc:
        note = str(exc).splitlines()[0][:120]
    finally:
        cell.stop()
    counted = duplicated = unreadable = alerts = 0
    lost = k
    applied_after = True
    folder = Path(str(run["folder"])) if "folder" in run else None
    if folder is not None and (folder / "journal.jsonl").exists():
        entries = Journal(folder / "journal.jsonl").entries()
        rec = replay(entries, folder)
        indices = [e.episode_index for e in rec.episodes if e.counted]
        counted = len(indices)
        duplicated = len(indices) - len(set(indices))
        lost = len(set(range(k)) - set(indices))
        alerts = rec.alerts
        for e in rec.episodes:
            try:
                read_messages(folder / "episodes" / e.episode_id / "episode.mcap")
            except Exception:  # any reader error is what is counted here
                unreadable += 1
        if victim == "memory_nonsense":  # every round kept the last good rule
            applied = [getattr(e, "applied", []) for e in entries if e.kind == "attempt_started"]
            applied_after = bool(applied) and all(a for a in applied)
            if not applied_after:
                note = f"a round ran without the last good rules: {applied}"[:120]
    return ChaosResult(
        victim,
        run.get("state") == "DONE" and applied_after,
        back_s,
        counted,
        duplicated,
        lost,
        unreadable,
        alerts,
        time.monotonic() - t_start,
        note,
    )


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(prog="python -m bench chaos", description=__doc__)
    p.add_argument("--episodes", type=int, default=2)
    p.add_argument("--only", default="", help="comma-separated processes (default: all)")
    p.add_argument("--json", action="store_true")
    p.add_argument(
        "--keep",
        type=Path,
        default=None,
        help="keep each fault's data dir (journal, episodes, logs) under this folder",
    )
    args = p.parse_args(argv)
    victims = args.only.split(",") if args.only else [*load_cell().processes, *OTHER_FAULTS]
    results = []
    for v in victims:
        with tempfile.TemporaryDirectory(prefix=f"z2s-chaos-{v}-") as d:
            results.append(chaos_trial(v, Path(d), args.episodes))
            if args.keep is not None:  # what a surprising row needs looked at
                shutil.copytree(
                    d, args.keep / v, symlinks=True, ignore=shutil.ignore_patterns("*.sock")
                )
        print(f"chaos {v}: {results[-1]}", file=sys.stderr, flush=True)
    print_table(
        f"chaos: one process SIGKILLed mid-collection, runs of K={args.episodes}",
        [
            "fault",
            "run done",
            "recovered after",
            "counted",
            "twice",
            "lost",
            "bad MCAPs",
            "alerts",
            "note",
        ],
        [
            [
                r.victim,
                "yes" if r.finished else f"no {r.note}",
                f"{r.back_s:.1f} s" if r.back_s is not None else "never",
                str(r.counted),
                str(r.duplicated),
                str(r.lost),
                str(r.unreadable),
                str(r.alerts),
                r.note,
            ]
            for r in results
        ],
    )
    if args.json:
        print(json.dumps([asdict(r) for r in results]))
