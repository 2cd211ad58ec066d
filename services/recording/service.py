"""The recording service: episodes to MCAP and their folders, a run-level control log.

Follows ``orchestrator/events``: a collection attempt opens an episode (camera topics are
subscribed only then, so cameras render only while something is recorded); joint states and
frames go to the episode's MCAP while the arm moves; the attempt's ``episode`` event (after
its verdict) closes it: final observations, statistics, rating, ``result.json``. Every run
event also goes to ``runs/<run>/control.mcap``. At start-up, episodes the journal knows but
whose ``result.json`` is missing (a crash) are rebuilt from their MCAP's complete chunks.

A write that fails (a full disk) does not stop the recorder: the episode being written is
closed where it broke, reported on ``recording/health`` as failed (so the orchestrator does
not count it and pauses the run), and its folder is salvaged (complete chunks, a
``result.json`` that says it is incomplete) once there is space again.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import os
import shutil
from pathlib import Path

import numpy as np

from schemas import endpoints as ep
from schemas.health import StorageHealth
from schemas.rpc import RejectReason
from schemas.run import EpisodeResult, PhaseKind, RunEvent, RunQuery, RunReport
from schemas.sensors import CameraFrameMeta, JointState
from schemas.sim import GroundTruthRequest, SceneInfoRequest
from services.bus import Bus, BusError, Overflow, Rejected, RpcError, Subscription
from services.bus.codec import Frame
from services.recording.config import RecordingSettings
from services.recording.episode import EpisodeRecorder, load_stats, write_atomic
from services.recording.live import LiveView
from services.recording.mcap_log import EpisodeLog, recover
from services.recording.quality import EpisodeStats
from services.recording.report import render_report
from z2s.journal import Journal, replay

__all__ = ["RecordingService", "reconcile"]

log = logging.getLogger("z2s.recording")

HEALTH_PERIOD_S = 1.0
FAILED_KEPT = 50  # failed episode ids repeated on recording/health


def reconcile(runs_dir: Path) -> list[str]:
    """Write ``result.json`` for journaled episodes that lack one; returns their ids."""
    fixed = []
    for journal in sorted(runs_dir.glob("*/journal.jsonl")):
        try:
            rec = replay(Journal(journal).entries(), journal.parent)
        except (ValueError, KeyError):
            continue
        for episode in rec.episodes:
            folder = journal.parent / "episodes" / episode.episode_id
            if (folder / "result.json").exists():
                continue
            try:
                salvage(folder, episode)
            except OSError as exc:  # a full disk: the next start tries again
                log.error("episode %s not salvaged: %s", episode.episode_id, exc)
                continue
            fixed.append(episode.episode_id)
    return fixed


def salvage(folder: Path, episode: EpisodeResult) -> None:
    """An episode whose recorder died while it was written: its MCAP rewritten from every
    complete chunk (the torn tail is what is lost), so it opens in any reader again, and its
    ``result.json``, marked as an incomplete recording and left unrated."""
    folder.mkdir(parents=True, exist_ok=True)
    mcap = folder / "episode.mcap"
    if mcap.exists():
        tmp = folder / "episode.mcap.recovering"
        kept = recover(mcap, tmp)
        os.replace(tmp, mcap)
        log.warning("recovered %d messages of %s", kept, episode.episode_id)
    result = episode.model_copy(update={"recording_complete": False, "rating": None})
    write_atomic(folder / "result.json", result.model_dump_json(indent=2))


class RecordingService:
    def __init__(self, bus: Bus, settings: RecordingSettings) -> None:
        self.bus = bus
        self.settings = settings
        self.runs_dir = settings.data_dir / "runs"
        self.current: EpisodeRecorder | None = None
        self._cams: list[Subscription[Frame[CameraFrameMeta]]] = []
        self._cam_tasks: list[asyncio.Task[None]] = []
        self._control: dict[str, EpisodeLog] = {}
        self.live: LiveView | None = None
        self._bases: dict[str, np.ndarray] | None = None  # arm -> T_world_base, from scene_info
        self.write_error: str | None = None  # the last write that failed, until space is back
        self.failed: list[str] = []  # episodes whose recording broke off on a write error
        self._unsalvaged: dict[str, tuple[Path, EpisodeResult]] = {}

    async def setup(self) -> None:
        self.events = self.bus.subscribe(ep.RUN_EVENTS, maxsize=256)
        self.joints = self.bus.subscribe(
            ep.JOINT_STATES, maxsize=2048, overflow=Overflow.BACKPRESSURE
        )
        if self.settings.live_port:
            self.live = LiveView(self.settings.live_host, self.settings.live_port)
            log.info("live view on ws://%s:%d", self.settings.live_host, self.live.port)
        self.bus.serve(ep.REPORT, self.report)
        self.health = self.bus.publisher(ep.STORAGE_HEALTH)
        for eid in reconcile(self.runs_dir):
            log.warning("rebuilt result.json of %s after a crash", eid)

    async def run(self) -> None:
        try:
            await asyncio.gather(
                self.events.run(self.on_event), self.joints.run(self.on_joints), self._report()
            )
        finally:
            if self.current is not None:
                with contextlib.suppress(OSError):
                    self.current.log.close()
            for c in self._control.values():
                c.close()
            if self.live is not None:
                self.live.close()

    async def report(self, q: RunQuery) -> RunReport:
        """The HTML report of one run (``run_id``) or, with none, of every run."""
        if q.run_id is None:
            runs = [j.parent for j in self.runs_dir.glob("*/journal.jsonl")]
            name = "all runs"
        else:
            run = self.runs_dir / q.run_id
            if not (run / "journal.jsonl").exists():
                raise Rejected(f"unknown run {q.run_id!r}", reason=RejectReason.not_found)
            runs, name = [run], q.run_id
        page = await asyncio.to_thread(render_report, runs)
        return RunReport(run_id=name, html=page)

    # --- storage ---------------------------------------------------------------------------
    def _free_mb(self) -> float:
        with contextlib.suppress(OSError):
            return (
                shutil.disk_usage(
                    self.runs_dir if self.runs_dir.exists() else self.settings.data_dir
                ).free
                / 1e6
            )
        return 0.0

    def _write_failed(self, exc: OSError, what: str) -> None:
        """A write failed: the episode being written ends here (reported, salvaged later)."""
        self.write_error = f"{exc.strerror or exc} while writing {what}"
        log.error("recording: %s", self.write_error)
        rec, self.current = self.current, None
        if rec is not None:
            self.failed = [*self.failed, rec.episode_id][-FAILED_KEPT:]
            with contextlib.suppress(OSError):
                rec.log.close()
            self._publish_health()

    def _publish_health(self) -> None:
        self.health.put(
            StorageHealth(
                header=self.health.header(),
                data_dir=str(self.settings.data_dir),
                free_mb=self._free_mb(),
                write_error=self.write_error,
                failed_episode_ids=self.failed,
            )
        )

    async def _report(self) -> None:
        """``recording/health`` about once a second; broken episodes salvaged once they can be."""
        while True:
            for eid, (folder, result) in list(self._unsalvaged.items()):
                try:
                    await asyncio.to_thread(salvage, folder, result)
                except OSError:
                    break  # still no space
                del self._unsalvaged[eid]
                log.warning("episode %s salvaged after a write error", eid)
            if self.write_error is not None and not self._unsalvaged and self._writable():
                log.info("recording: the disk takes writes again")
                self.write_error = None
            self._publish_health()
            await asyncio.sleep(HEALTH_PERIOD_S)

    def _writable(self) -> bool:
        probe = self.runs_dir / ".write-probe"
        try:
            self.runs_dir.mkdir(parents=True, exist_ok=True)
            probe.write_bytes(b"\0" * 65536)
            probe.unlink()
            return True
        except OSError:
            with contextlib.suppress(OSError):
                probe.unlink()
            return False

    # --- the bus's streams ------------------------------------------------------------------
    def on_joints(self, js: JointState) -> None:
        if self.live is not None:
            self.live.joint_state(js)
        if self.current is not None:
            try:
                self.current.joint_state(js)
            except OSError as exc:
                self._write_failed(exc, f"episode {self.current.episode_id}")

    async def on_event(self, ev: RunEvent) -> None:
        try:
            self._control_log(ev)
        except OSError as exc:
            self._control.pop(ev.run_id, None)
            self._write_failed(exc, f"the control log of run {ev.run_id}")
        if self.live is not None:
            self.live.event(ev)
        if ev.kind == "attempt" and ev.data.phase is PhaseKind.collect:
            await self._begin(ev)
        elif ev.kind == "episode" and ev.data.result is not None:
            await self._end(ev.data.result)
        elif ev.kind == "summary" or ev.state.value in ("DONE", "ABORTED"):
            c = self._control.pop(ev.run_id, None)
            if c is not None:
                c.close()

    def _control_log(self, ev: RunEvent) -> None:
        folder = self.runs_dir / ev.run_id
        if not folder.exists():
            return
        c = self._control.get(ev.run_id)
        if c is None:
            name = "control.mcap"
            n = 1
            while (folder / name).exists():  # a restarted recorder starts a new part
                n += 1
                name = f"control.{n}.mcap"
            c = self._control[ev.run_id] = EpisodeLog(folder / name)
        stamp = ev.header.stamp_ns
        c.write_model("/orchestrator/events", ev, stamp)
        c.write_log(f"[{ev.state.value}] {ev.text}", stamp, level=3 if ev.kind == "alert" else 2)

    async def _begin(self, ev: RunEvent) -> None:
        if self.current is not None:  # an episode whose verdict we never heard: close it as is
            self.current.log.close()
        from schemas.run import episode_id

        assert ev.data.k is not None
        assert ev.data.attempt is not None
        eid = episode_id(ev.run_id, ev.data.k, ev.data.attempt)
        folder = self.runs_dir / ev.run_id / "episodes" / eid
        if eid in self.failed:  # the attempt again (its verdict was never journaled): anew
            self.failed = [f for f in self.failed if f != eid]
            self._unsalvaged.pop(eid, None)
            self._publish_health()
        try:
            self.current = EpisodeRecorder(folder, eid, self.settings.cameras)
            await self._arm_bases(self.current)
        except OSError as exc:
            self.current = None
            self.failed = [*self.failed, eid][-FAILED_KEPT:]
            self._write_failed(exc, f"episode {eid}")
            return
        await self._stop_cameras()
        for cam in self.settings.cameras:
            sub = self.bus.subscribe_frames(ep.camera(cam), maxsize=8)
            self._cams.append(sub)
            self._cam_tasks.append(asyncio.ensure_future(sub.run(self._on_frame)))

    async def _arm_bases(self, rec: EpisodeRecorder) -> None:
        """The arms' base frames into the episode's ``/tf`` (once: they do not move), so the
        log alone places the joint states in the cameras' world."""
        if self._bases is None:
            try:
                info = await self.bus.call(ep.SIM_SCENE_INFO, SceneInfoRequest(), timeout_s=5)
            except RpcError as exc:
                log.warning("no arm base frames for the episode log: %s", exc)
                return
            self._bases = {a.arm.value: np.asarray(a.T_world_base) for a in info.arms}
        rec.arm_bases(self._bases)

    def _on_frame(self, frame: Frame[CameraFrameMeta]) -> None:
        if self.current is not None:
            try:
                self.current.camera_frame(frame)
            except OSError as exc:
                self._write_failed(exc, f"episode {self.current.episode_id}")
                return
            if self.live is not None and self.current.moving:
                self.live.image(
                    frame.meta.camera, np.asarray(frame.arrays["rgb"]), frame.meta.header.stamp_ns
                )

    async def _stop_cameras(self) -> None:
        for s in self._cams:
            s.close()
        for t in self._cam_tasks:
            t.cancel()
        self._cams, self._cam_tasks = [], []

    async def _end(self, result: EpisodeResult) -> None:
        rec = self.current
        if rec is None or rec.episode_id != result.episode_id:
            # its start was written by a recorder that is gone (this one was restarted)
            folder = self.runs_dir / result.run_id / "episodes" / result.episode_id
            if folder.exists() and not (folder / "result.json").exists():
                try:
                    await asyncio.to_thread(salvage, folder, result)
                except OSError as exc:  # the disk is still full: later
                    log.warning("episode %s not salvaged yet: %s", result.episode_id, exc)
                    self._unsalvaged[result.episode_id] = (folder, result)
            return
        self.current = None
        await self._stop_cameras()
        for cam in self.settings.cameras:
            try:
                f = await self.bus.capture(
                    ep.camera(cam),
                    self.settings.final_timeout_s,
                )
                rec.final_observation(cam, np.asarray(f.arrays["rgb"]))
            except (TimeoutError, BusError) as exc:
                log.warning("no final observation from %s: %s", cam, exc)
        try:
            truth = await self.bus.call(ep.SIM_GROUND_TRUTH, GroundTruthRequest(), timeout_s=5)
            rec.ground_truth(truth.model_dump(mode="json"))
        except RpcError:
            pass  # a real cell has no ground truth
        dataset = self._dataset(rec.folder.parent)
        try:
            final = await asyncio.to_thread(rec.finish, result, dataset)
        except OSError as exc:
            self.current = rec  # so the failure names it
            self._write_failed(exc, f"episode {rec.episode_id}")
            self._unsalvaged[result.episode_id] = (rec.folder, result)
            return
        log.info(
            "episode %s recorded: %s, %s",
            final.episode_id,
            final.outcome_label.value,
            final.rating.value if final.rating else "unrated",
        )

    def _dataset(self, episodes_dir: Path) -> list[EpisodeStats]:
        out = []
        for d in sorted(episodes_dir.iterdir()) if episodes_dir.exists() else []:
            s = load_stats(d)
            if s is not None:
                out.append(s)
        return out
