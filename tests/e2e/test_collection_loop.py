"""Algorithm 1 end to end: the orchestrator drives the real sim and services over the bus."""

from __future__ import annotations

import asyncio
import json
from collections.abc import AsyncIterator, Iterator
from pathlib import Path

import jsonschema
import numpy as np
import pytest

from schemas import endpoints as ep
from schemas.criteria import Containment, ResetMode
from schemas.journal import Alert
from schemas.run import (
    EpisodeResult,
    Feedback,
    OutcomeLabel,
    PhaseKind,
    PlanConfirm,
    RunCreate,
    RunPhase,
    RunPublic,
    RunQuery,
)
from schemas.sim import FailureKnobs, SceneReset
from services.bus import Bus, BusSettings, RpcRemoteError
from services.recording.mcap_log import read_messages
from tests.cluster import Cluster, cluster
from tests.conftest import child_env
from z2s.foxglove_schemas import json_schema
from z2s.journal import Journal, replay
from z2s.rule_metrics import rule_metrics

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(900)]

SERVICES = [
    "sim",
    "perception",
    "grasp",
    "motion",
    "verification",
    "orchestrator",
    "recording",
    "correction",
    "memory",
]
OBJECTS = ["banana", "avocado"]


@pytest.fixture(scope="module")
def data_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("var")


@pytest.fixture(scope="module")
def cell(router_endpoint: str, data_dir: Path) -> Iterator[tuple[str, dict[str, str], Cluster]]:
    name = "loop"
    env = child_env(
        Z2S_CELL=name,
        Z2S_ZENOH_CONNECT=router_endpoint,
        Z2S_LOG_LEVEL="WARNING",
        Z2S_DATA_DIR=str(data_dir),
        Z2S_ORCHESTRATOR_PREFLIGHT_TIMEOUT_S="5",
    )
    with cluster(env, SERVICES) as c:
        yield name, env, c


@pytest.fixture
async def bus(
    cell: tuple[str, dict[str, str], Cluster], router_endpoint: str
) -> AsyncIterator[Bus]:
    settings = BusSettings(cell=cell[0], zenoh_connect=[router_endpoint], rpc_timeout_s=60)
    async with Bus(settings, "tester", declare_alive=False) as b:
        assert not await b.watch_alive().wait_for(set(SERVICES), 90)
        yield b


async def status(bus: Bus, run_id: str) -> RunPublic:
    return await bus.call(ep.RUN_STATUS, RunQuery(run_id=run_id))


async def wait_state(
    bus: Bus, run_id: str, states: set[RunPhase], timeout_s: float = 300
) -> RunPublic:
    loop = asyncio.get_running_loop()
    deadline = loop.time() + timeout_s
    while True:
        st = await status(bus, run_id)
        if st.state in states:
            return st
        assert loop.time() < deadline, f"run stuck in {st.state}: {st.message}"
        await asyncio.sleep(0.25)


async def until_recorded(run_folder: str | Path, timeout_s: float = 120) -> None:
    """Wait until the recorder has closed every episode the journal knows: ``result.json`` is
    the last file it writes (atomically, after the MCAP, the final observations, the rating)."""
    folder = Path(run_folder)
    rec = replay(Journal(folder / "journal.jsonl").entries(), folder)
    loop = asyncio.get_running_loop()
    deadline = loop.time() + timeout_s
    for e in rec.episodes:
        while not (folder / "episodes" / e.episode_id / "result.json").exists():
            assert loop.time() < deadline, f"the recorder never closed {e.episode_id}"
            await asyncio.sleep(0.05)


def scenario(
    scene: str = "basket", objects: list[str] | None = None, **knobs: object
) -> SceneReset:
    return SceneReset(scene=scene, objects=objects or OBJECTS, seed=1, knobs=FailureKnobs(**knobs))


async def start(bus: Bus, create: RunCreate) -> RunPublic:
    return await bus.call(ep.RUN_START, create, timeout_s=120)


async def confirm_relaxed(bus: Bus, run: RunPublic) -> None:
    """The operator reviews the plan and relaxes both criteria before confirming."""
    st = await wait_state(bus, run.run_id, {RunPhase.await_confirm}, 120)
    assert st.plan is not None
    plan = st.plan.model_copy(deep=True)
    plan.collection_criterion.containment = Containment.partly
    plan.reset_criterion.mode = ResetMode.all_outside
    await bus.call(ep.RUN_CONFIRM, PlanConfirm(run_id=run.run_id, plan=plan))


async def finish(bus: Bus, run_id: str, max_alerts: int = 20) -> RunPublic:
    """Drive a run to its end as an operator would: put the scene back by hand at an ALERT."""
    for _ in range(max_alerts + 1):
        st = await wait_state(
            bus, run_id, {RunPhase.done, RunPhase.aborted, RunPhase.await_feedback}, 600
        )
        if st.state is not RunPhase.await_feedback:
            return st
        await bus.call(
            ep.RUN_FEEDBACK,
            Feedback(run_id=run_id, utterance="I reset the scene by hand", physical_reset=True),
        )
    raise AssertionError(f"more than {max_alerts} alerts")


async def test_run_of_three_episodes_completes_each_with_a_passing_verdict(bus: Bus) -> None:
    run = await start(bus, RunCreate(target_episodes=3, scenario=scenario()))
    assert run.state is RunPhase.planning
    await wait_state(bus, run.run_id, {RunPhase.await_confirm}, 120)
    await asyncio.sleep(1.0)
    # nothing moves before the plan is confirmed
    assert (await status(bus, run.run_id)).state is RunPhase.await_confirm
    assert Path(run.folder, "plan.yaml").exists()
    await confirm_relaxed(bus, run)
    st = await finish(bus, run.run_id)
    assert st.state is RunPhase.done
    assert st.episodes_done == 3
    rec = replay(Journal(Path(run.folder) / "journal.jsonl").entries(), Path(run.folder))
    counted = [e for e in rec.episodes if e.counted]
    assert len(counted) == 3
    assert sorted(e.episode_index for e in counted) == list(range(3))
    assert all(
        e.verdict.verdict == "YES" and e.outcome_label is OutcomeLabel.success for e in counted
    )
    await until_recorded(run.folder)
    for e in rec.episodes:
        folder = Path(run.folder) / "episodes" / e.episode_id
        result = EpisodeResult.model_validate_json((folder / "result.json").read_text())
        assert result.outcome_label is e.outcome_label
        assert result.rating is not None
        assert (folder / "final" / "head.png").exists()
        if not e.counted:
            continue
        messages = read_messages(folder / "episode.mcap")
        topics_seen = {ch.topic: sc.name for sc, ch, _ in messages if sc is not None}
        assert topics_seen["/joint_states"] == "foxglove.JointStates"
        assert topics_seen["/camera/head"] == "foxglove.CompressedImage"
        assert topics_seen["/tf"] == "foxglove.FrameTransform"
        assert topics_seen["/camera/head/calibration"] == "foxglove.CameraCalibration"
        frames = {
            json.loads(m.data)["child_frame_id"] for _, ch, m in messages if ch.topic == "/tf"
        }
        assert {"head", "left_base", "right_base"} <= frames  # the arms in the cameras' world
        for sc, _, m in messages:  # Foxglove's messages as the SDK defines them, field by field
            if sc is not None and sc.name.startswith("foxglove."):
                assert json.loads(sc.data) == json_schema(sc.name)
                jsonschema.validate(json.loads(m.data), json_schema(sc.name))
        # one clock: every message's log time and its own stamp on the cell's time base
        logged = [m.log_time for _, _, m in messages]
        assert max(logged) - min(logged) < 120e9, (min(logged), max(logged))
        for _, ch, m in messages:
            if ch.topic in ("/tf", "/joint_states") or ch.topic.startswith("/camera/"):
                ts = json.loads(m.data)["timestamp"]
                assert ts["sec"] * 10**9 + ts["nsec"] == m.log_time
    assert read_messages(Path(run.folder) / "control.mcap")
    s = st.summary
    assert s.successful_episodes == 3
    assert s.attempted_episodes == len(rec.episodes)
    human_min = sum(d for _, d in rec.human) / 60
    assert s.tphm == pytest.approx(3 / human_min)


async def test_criterion_that_always_fails_raises_alert_and_feedback_resumes(bus: Bus) -> None:
    events = bus.subscribe(ep.RUN_EVENTS, maxsize=512)
    # a tall pepper never sits *fully* inside the shallow blue box
    run = await start(
        bus,
        RunCreate(
            target_episodes=1,
            retry_limit=2,
            auto_confirm=True,
            scenario=scenario("bluebox", ["pepper"]),
        ),
    )
    st = await wait_state(bus, run.run_id, {RunPhase.await_feedback}, 300)
    assert st.alert is not None
    assert st.alert.phase == "collect"
    assert st.alert.attempts == 2
    assert any("partly inside" in r or "not in" in r for r in st.alert.reasons), st.alert.reasons
    alert = None
    while alert is None:
        ev = await events.next(30)
        if ev.run_id == run.run_id and ev.kind == "alert":
            alert = ev
    assert alert.data.alert is not None
    assert alert.data.alert.reasons == st.alert.reasons
    assert len(alert.data.image_jpeg_b64 or "") > 1000  # the latest head image rides along
    # the run waits: no attempt while in ALERT
    await asyncio.sleep(1.5)
    assert (await status(bus, run.run_id)).state is RunPhase.await_feedback
    # illegal in this state: confirming again
    with pytest.raises(RpcRemoteError, match="not AWAIT_CONFIRM"):
        await bus.call(ep.RUN_CONFIRM, PlanConfirm(run_id=run.run_id))
    assert st.plan is not None
    relaxed = st.plan.collection_criterion.model_copy(update={"containment": Containment.partly})
    relaxed_reset = st.plan.reset_criterion.model_copy(update={"mode": ResetMode.all_outside})
    await bus.call(
        ep.RUN_FEEDBACK,
        Feedback(
            run_id=run.run_id,
            utterance="an object counts as inside if any part of it is inside",
            collection_criterion=relaxed,
            reset_criterion=relaxed_reset,
        ),
    )
    st = await finish(bus, run.run_id)
    assert st.state is RunPhase.done
    assert st.summary.alerts >= 1
    assert st.summary.language_interventions >= 1


async def test_feedback_outside_alert_is_refused(bus: Bus) -> None:
    with pytest.raises(RpcRemoteError, match="unknown run"):
        await bus.call(ep.RUN_FEEDBACK, Feedback(run_id="r-nope", utterance="hi"))


async def test_preflight_refuses_when_a_camera_is_silent(bus: Bus) -> None:
    with pytest.raises(RpcRemoteError) as err:
        await start(
            bus,
            RunCreate(
                target_episodes=1,
                auto_confirm=True,
                scenario=scenario(silent_cameras=["left_wrist"]),
            ),
        )
    assert "preflight failed" in str(err.value)
    assert "camera/left_wrist published nothing" in str(err.value)
    assert "camera/head" not in str(err.value)


async def test_killed_orchestrator_resumes_without_losing_or_doubling_episodes(
    bus: Bus, cell: tuple[str, dict[str, str], Cluster]
) -> None:
    _, env, procs = cell
    run = await start(bus, RunCreate(target_episodes=3, scenario=scenario()))
    await confirm_relaxed(bus, run)
    journal = Path(run.folder) / "journal.jsonl"
    # kill -9 in the middle of the second episode's collection
    loop = asyncio.get_running_loop()
    deadline = loop.time() + 300
    while True:
        rec = replay(Journal(journal).entries(), journal.parent)
        if rec.episodes_done >= 1 and rec.state is RunPhase.collect:
            break
        if rec.state is RunPhase.await_feedback:
            await bus.call(
                ep.RUN_FEEDBACK,
                Feedback(
                    run_id=run.run_id, utterance="I reset the scene by hand", physical_reset=True
                ),
            )
        assert loop.time() < deadline
        await asyncio.sleep(0.1)
    spent_before = dict(rec.spent)
    watcher = bus.watch_alive()
    assert not await watcher.wait_for({"orchestrator"}, 10)
    procs.kill("orchestrator")
    assert await watcher.wait_until(lambda alive: "orchestrator" not in alive, 10)
    procs.start("orchestrator", env)
    assert not await watcher.wait_for({"orchestrator"}, 60)
    rec_after_restart = replay(Journal(journal).entries(), journal.parent)
    for key, n in spent_before.items():
        assert rec_after_restart.spent.get(key, 0) >= n  # the spent retry budget is kept
    st = await finish(bus, run.run_id)
    assert st.state is RunPhase.done
    rec = replay(Journal(journal).entries(), journal.parent)
    counted = [e for e in rec.episodes if e.counted]
    assert sorted(e.episode_index for e in counted) == [0, 1, 2]
    assert len({e.episode_id for e in rec.episodes}) == len(rec.episodes)


async def test_rejudge_relabels_and_consolidation_is_reproducible(bus: Bus, tmp_path: Path) -> None:
    from services.recording.consolidate import consolidate, select
    from services.recording.rejudge import final_criterion, rejudge_episode

    run = await start(
        bus,
        RunCreate(
            target_episodes=1,
            retry_limit=2,
            auto_confirm=True,
            scenario=scenario("bluebox", ["pepper"]),
        ),
    )
    st = await wait_state(bus, run.run_id, {RunPhase.await_feedback}, 300)
    assert st.plan is not None
    relaxed = st.plan.collection_criterion.model_copy(update={"containment": Containment.partly})
    await bus.call(
        ep.RUN_FEEDBACK,
        Feedback(
            run_id=run.run_id,
            utterance="any part inside the box counts",
            collection_criterion=relaxed,
            reset_criterion=st.plan.reset_criterion.model_copy(
                update={"mode": ResetMode.all_outside}
            ),
        ),
    )
    assert (await finish(bus, run.run_id)).state is RunPhase.done
    await until_recorded(run.folder)
    run_dir = Path(run.folder)
    # the strict-era episodes carry labels from a criterion the operator since changed
    sel = select([run_dir])
    assert sel.stale
    with pytest.raises(ValueError, match="re-judge them first"):
        consolidate([run_dir], tmp_path / "ds")
    criterion = final_criterion(run_dir)
    assert criterion.containment is Containment.partly
    for eid in sel.stale:
        folder = run_dir / "episodes" / eid
        before = EpisodeResult.model_validate_json((folder / "result.json").read_text())
        after = await rejudge_episode(bus, folder, criterion)
        truth = json.loads((folder / "final" / "ground_truth.json").read_text())
        inside = next(o for o in truth["objects"] if o["name"] == "pepper")["fraction_inside"]
        assert after.outcome_label is (
            OutcomeLabel.success if inside > 0.05 else OutcomeLabel.failure
        )
        assert after.relabels[-1].criterion == criterion
        assert "any part of it is inside" in after.relabels[-1].prompt
        assert before.outcome_label is not OutcomeLabel.success
    a = consolidate([run_dir], tmp_path / "a")
    consolidate([run_dir], tmp_path / "b")
    assert a.kept
    files_a = sorted(
        p.relative_to(tmp_path / "a") for p in (tmp_path / "a").rglob("*") if p.is_file()
    )
    files_b = sorted(
        p.relative_to(tmp_path / "b") for p in (tmp_path / "b").rglob("*") if p.is_file()
    )
    assert files_a == files_b
    for rel in files_a:
        assert (tmp_path / "a" / rel).read_bytes() == (tmp_path / "b" / rel).read_bytes(), rel
    # the exported dataset reads back with the schema and counts it claims (LeRobot v3.0)
    import av
    import pandas as pd
    import pyarrow.parquet as pq

    root = tmp_path / "a"
    info = json.loads((root / "meta" / "info.json").read_text())
    data = pq.read_table(root / "data" / "chunk-000" / "file-000.parquet")
    eps = pq.read_table(root / "meta" / "episodes" / "chunk-000" / "file-000.parquet")
    assert info["codebase_version"] == "v3.0"
    assert info["total_episodes"] == eps.num_rows == len(a.kept)
    assert info["total_frames"] == data.num_rows == sum(eps.column("length").to_pylist())
    assert data.schema.field("observation.state").type.list_size == 14
    assert "next.success" not in data.column_names  # the certified set: successes only
    tasks = pd.read_parquet(root / "meta" / "tasks.parquet")  # as LeRobot reads it
    assert tasks.index.name == "task"  # the task text is the index, its number the column
    assert list(tasks.index) == sorted(set(a.instructions.values()))
    assert tasks["task_index"].tolist() == [0]
    stats = json.loads((root / "meta" / "stats.json").read_text())
    assert {"mean", "std", "min", "max", "count", "q01", "q10", "q50", "q90", "q99"} <= set(
        stats["observation.state"]
    )
    assert {"meta/episodes/chunk_index", "stats/observation.state/q99"} <= set(eps.column_names)
    ts = data.column("timestamp").to_pylist()
    for cam in ("head", "left_wrist", "right_wrist"):
        key = f"observation.images.{cam}"
        assert np.asarray(stats[key]["mean"]).shape == (3, 1, 1)
        assert info["features"][key]["info"]["video.codec"] == "h264"
        with av.open(str(root / "videos" / key / "chunk-000" / "file-000.mp4")) as video:
            stream = video.streams.video[0]
            assert (stream.codec_context.name, stream.pix_fmt) == ("h264", "yuv420p")
            times = [f.time for f in video.decode(stream)]
        assert len(times) == info["total_frames"]
        first = eps.column(f"videos/{key}/from_timestamp").to_pylist()[0]
        assert times[0] == pytest.approx(first + ts[0], abs=1e-3)  # frames at capture time
    calib = json.loads((root / "meta" / "calibration.json").read_text())
    assert {"head", "T_world_base"} <= set(calib)
    # with the failures: every episode of the run, labelled frame by frame
    f = consolidate([run_dir], tmp_path / "f", include_failures=True)
    recorded = [
        EpisodeResult.model_validate_json(r.read_text())
        for r in (run_dir / "episodes").glob("*/result.json")
    ]
    assert len(f.kept) == sum(r.recording_complete for r in recorded) >= len(a.kept)
    fdata = pq.read_table(tmp_path / "f" / "data" / "chunk-000" / "file-000.parquet")
    feps = pq.read_table(tmp_path / "f" / "meta" / "episodes" / "chunk-000" / "file-000.parquet")
    outcomes = feps.column("outcome").to_pylist()
    assert sorted(outcomes) == sorted(e.outcome_label.value for _, e in f.kept)
    assert "success" in outcomes
    assert sum(fdata.column("next.success").to_pylist()) == outcomes.count("success")
    assert sum(fdata.column("next.done").to_pylist()) == len(outcomes)
    from services.recording.report import render_report

    page = render_report([run_dir])
    assert page.count("plotly") > 3
    for title in ("Smoothness", "Aesthetics", "Brightness", "RMS jerk"):
        assert title in page
    assert all(eid in page for eid in sel.stale)


async def test_language_correction_is_stored_and_the_failure_alerts_only_once(
    bus: Bus, data_dir: Path
) -> None:
    """Last in this module: the rule it stores stays in the cell's Corrective Memory."""
    run = await start(
        bus,
        RunCreate(
            target_episodes=3,
            retry_limit=2,
            auto_confirm=True,
            scenario=scenario("bluebox", ["pepper"]),
        ),
    )
    st = await wait_state(bus, run.run_id, {RunPhase.await_feedback}, 300)
    assert st.alert is not None
    assert st.alert.phase == "collect"
    # nonsense changes nothing and the run keeps waiting
    reply = await bus.call(
        ep.RUN_FEEDBACK, Feedback(run_id=run.run_id, utterance="what a lovely day")
    )
    assert "rephrase" in reply.message
    assert reply.state is RunPhase.await_feedback
    sentence = "an object counts as inside if any part of it is inside"
    reply = await bus.call(ep.RUN_FEEDBACK, Feedback(run_id=run.run_id, utterance=sentence))
    assert reply.message.startswith("Stored")
    memory = (data_dir / "corrective_memory.md").read_text()
    assert f'"{sentence}"' in memory
    assert "## verification_prompts" in memory
    reset_sentence_used = False
    for _ in range(8):
        st = await wait_state(
            bus, run.run_id, {RunPhase.done, RunPhase.aborted, RunPhase.await_feedback}, 600
        )
        if st.state is not RunPhase.await_feedback:
            break
        assert st.alert is not None
        if st.alert.phase == "collect":  # another failure (a missed grasp), never the corrected one
            assert not any("partly inside" in r for r in st.alert.reasons), (
                f"the corrected collection failure alerted again: {st.alert.reasons}"
            )
            await bus.call(
                ep.RUN_FEEDBACK, Feedback(run_id=run.run_id, utterance="I reset the scene by hand")
            )
            continue
        if not reset_sentence_used:
            text, reset_sentence_used = "the reset does not need the exact original positions", True
        else:
            text = "I reset the scene by hand"
        await bus.call(ep.RUN_FEEDBACK, Feedback(run_id=run.run_id, utterance=text))
    assert st.state is RunPhase.done
    rec = replay(Journal(Path(run.folder) / "journal.jsonl").entries(), Path(run.folder))
    collect_alerts = sum(
        1
        for e in Journal(Path(run.folder) / "journal.jsonl").entries()
        if isinstance(e, Alert)
        and e.phase is PhaseKind.collect
        and any("partly inside" in r for r in e.alert.reasons)
    )
    assert collect_alerts == 1  # the containment failure, once
    # what the rule did, as the run report shows it
    rule = next(
        m
        for m in rule_metrics(Journal(Path(run.folder) / "journal.jsonl").entries())
        if any("partly inside" in r for r in m.answered)
    )
    assert rule.phases[0] == "collect"
    assert rule.fired >= 3
    assert rule.with_rule[0] >= 3  # the three counted episodes passed with it
    assert rule.before[0] == 0  # nothing passed before it: the failure was systematic
    assert rule.recurred == 0
    assert rule.avoided >= 2
    later = [e for e in rec.episodes if e.counted]
    assert len(later) == 3
    assert all(e.rules_applied for e in later)
    assert all(e.criterion.containment is Containment.partly for e in later)
    assert rec.collection_criterion is not None
    assert rec.collection_criterion.containment is Containment.partly
