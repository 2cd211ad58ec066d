"""Consolidation: a reproducible training set from recorded runs, in the LeRobot v3.0 layout.

    python -m services.recording.consolidate var/runs/<run> [...] --out var/datasets/<name>
        [--include-bad]

Selection (the report's rule): an episode is kept when it ran to completion, its outcome is
success under the run's collection criterion *as the operator left it*, its recording is
complete, and (unless ``--include-bad``) it is not rated bad. An episode whose label was made
under an older criterion is refused until it is re-judged (``services.recording.rejudge``),
so the whole set is labelled under one standard.

Output: ``manifest.json`` (frozen order: run id, then episode id; each source file's sha256)
and the LeRobot layout: ``meta/info.json``, ``meta/stats.json``, ``meta/tasks.parquet``,
``meta/episodes/chunk-000/file-000.parquet``, ``data/chunk-000/file-000.parquet``,
``videos/observation.images.head/chunk-000/file-000.mp4``. Same inputs give the same bytes.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from schemas.run import EpisodeResult, ExecutionLabel, OutcomeLabel, Rating
from services.recording.mcap_log import read_messages, transform_matrix
from services.recording.rejudge import label_criterion
from z2s.dataset import (
    DATA_PATH,
    FPS,
    INFO_PATH,
    STATE_NAMES,
    STATS_PATH,
    TASKS_PATH,
    VIDEO_KEY,
    VIDEO_PATH,
    VIDEO_SIZE,
    data_file,
    episodes_file,
    video_file,
)
from z2s.imaging import decode_image, from_b64
from z2s.journal import Journal, replay

__all__ = ["Selection", "consolidate", "select", "write_dataset"]


@dataclass
class Selection:
    kept: list[tuple[Path, EpisodeResult]]
    rejected: dict[str, str]  # episode id -> why
    stale: list[str]  # labelled under an older criterion: re-judge first
    instructions: dict[str, str]  # run id -> instruction
    rule: str = ""  # the selection rule, in words (goes into the manifest)


def select(runs: list[Path], include_bad: bool = False) -> Selection:
    kept, rejected, stale, instr = [], {}, [], {}
    for run in sorted(runs):
        rec = replay(Journal(run / "journal.jsonl").entries(), run)
        instr[rec.run_id] = rec.create.instruction
        final = rec.collection_criterion
        for folder in sorted((run / "episodes").glob("*/result.json")):
            ep = EpisodeResult.model_validate_json(folder.read_text())
            if final is not None and label_criterion(ep) != final:
                stale.append(ep.episode_id)
                continue
            why = None
            if ep.execution_label is not ExecutionLabel.completed:
                why = f"execution {ep.execution_label.value} at {ep.failed_phase}"
            elif ep.outcome_label is not OutcomeLabel.success:
                why = f"outcome {ep.outcome_label.value}"
            elif not ep.recording_complete or not (folder.parent / "episode.mcap").exists():
                why = "recording incomplete"
            elif ep.rating is Rating.bad and not include_bad:
                why = "rated bad: " + "; ".join(ep.rating_reasons)
            if why:
                rejected[ep.episode_id] = why
            else:
                kept.append((folder.parent, ep))
    kept.sort(key=lambda x: (x[1].run_id, x[1].episode_id))
    return Selection(kept, rejected, stale, instr)


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _episode_arrays(
    folder: Path,
) -> tuple[np.ndarray, list[np.ndarray], dict[str, Any]]:
    """(T, 14) joint states at 30 Hz, per joint state the latest head image, and the head
    camera's calibration at the video's size with the arm base frames (empty when the log
    predates them)."""
    states, images = [], []
    latest: np.ndarray | None = None
    frames: dict[str, np.ndarray] = {}
    K: np.ndarray | None = None
    size: tuple[int, int] | None = None
    for _schema, channel, msg in read_messages(folder / "episode.mcap"):
        body = json.loads(msg.data)
        if channel.topic == "/camera/head":
            rgb = decode_image(from_b64(body["data"]))
            latest = cv2.resize(rgb[:, :, ::-1], VIDEO_SIZE, interpolation=cv2.INTER_AREA)
        elif channel.topic == "/joint_states":
            if "joints" in body:  # foxglove.JointStates
                pos = {j["name"]: j["position"] for j in body["joints"]}
            else:  # a log from before the file used Foxglove's joint states
                pos = dict(zip(body["names"], body["position_rad"], strict=True))
            states.append([pos[n] for n in STATE_NAMES])
            images.append(latest)
        elif channel.topic == "/tf":
            frames[body["child_frame_id"]] = transform_matrix(body)
        elif channel.topic == "/camera/head/calibration":
            K = np.asarray(body["K"], dtype=float).reshape(3, 3)
            size = (int(body["width"]), int(body["height"]))
    first = next(
        (i for i in images if i is not None), np.zeros((VIDEO_SIZE[1], VIDEO_SIZE[0], 3), np.uint8)
    )
    filled, last = [], first
    for img in images:
        last = img if img is not None else last
        filled.append(last)
    calib: dict[str, Any] = {}
    bases = {a: frames[f"{a}_base"] for a in ("left", "right") if f"{a}_base" in frames}
    if K is not None and size is not None and "head" in frames and len(bases) == 2:
        scale = np.diag([VIDEO_SIZE[0] / size[0], VIDEO_SIZE[1] / size[1], 1.0])
        calib = {
            "camera": "head",
            "width": VIDEO_SIZE[0],
            "height": VIDEO_SIZE[1],
            "K": (scale @ K).tolist(),
            "T_world_cam": frames["head"].tolist(),
            "T_world_base": {a: T.tolist() for a, T in bases.items()},
        }
    states_arr = np.asarray(states, dtype=np.float32).reshape(-1, len(STATE_NAMES))
    return states_arr, filled, calib


def _stats(x: np.ndarray) -> dict[str, Any]:
    return {
        "mean": x.mean(0).tolist(),
        "std": x.std(0).tolist(),
        "min": x.min(0).tolist(),
        "max": x.max(0).tolist(),
        "count": [len(x)],
    }


def consolidate(runs: list[Path], out: Path, include_bad: bool = False) -> Selection:
    sel = select(runs, include_bad)
    if sel.stale:
        raise ValueError(
            f"{len(sel.stale)} episodes were labelled under an older criterion "
            f"({', '.join(sel.stale[:3])}...); re-judge them first: "
            "python -m services.recording.rejudge <run>"
        )
    sel.rule = (
        "execution completed, outcome success under the final criterion, recording complete"
        + ("" if include_bad else ", not rated bad")
    )
    return write_dataset(sel, out)


def write_dataset(sel: Selection, out: Path) -> Selection:
    """Write the LeRobot layout and the manifest for the episodes ``sel`` keeps (in order)."""
    if out.exists():
        shutil.rmtree(out)
    for f in (episodes_file(out), data_file(out), video_file(out)):
        f.parent.mkdir(parents=True)
    tasks = sorted({sel.instructions[ep.run_id] for _, ep in sel.kept})
    task_index = {t: i for i, t in enumerate(tasks)}
    cols: dict[str, list[Any]] = {
        k: []
        for k in (
            "observation.state",
            "action",
            "timestamp",
            "frame_index",
            "episode_index",
            "index",
            "task_index",
        )
    }
    episodes: list[dict[str, Any]] = []
    video = cv2.VideoWriter(
        str(video_file(out)),
        cv2.VideoWriter.fourcc(*"mp4v"),
        FPS,
        VIDEO_SIZE,
    )
    index, t_video = 0, 0.0
    calibration: dict[str, Any] = {}
    for e_idx, (folder, ep) in enumerate(sel.kept):
        states, images, calib = _episode_arrays(folder)
        calibration = calibration or calib
        n = len(states)
        actions = np.concatenate([states[1:], states[-1:]]) if n else states
        ti = task_index[sel.instructions[ep.run_id]]
        cols["observation.state"] += states.tolist()
        cols["action"] += actions.tolist()
        cols["timestamp"] += (np.arange(n, dtype=np.float32) / FPS).tolist()
        cols["frame_index"] += list(range(n))
        cols["episode_index"] += [e_idx] * n
        cols["index"] += list(range(index, index + n))
        cols["task_index"] += [ti] * n
        for img in images:
            video.write(img)
        episodes.append(
            {
                "episode_index": e_idx,
                "tasks": [tasks[ti]],
                "length": n,
                "data/chunk_index": 0,
                "data/file_index": 0,
                "dataset_from_index": index,
                "dataset_to_index": index + n,
                f"videos/{VIDEO_KEY}/chunk_index": 0,
                f"videos/{VIDEO_KEY}/file_index": 0,
                f"videos/{VIDEO_KEY}/from_timestamp": t_video,
                f"videos/{VIDEO_KEY}/to_timestamp": t_video + n / FPS,
                "source_episode_id": ep.episode_id,
            }
        )
        index += n
        t_video += n / FPS
    video.release()
    vec = pa.list_(pa.float32(), len(STATE_NAMES))
    table = pa.table(
        {
            "observation.state": pa.array(cols["observation.state"], type=vec),
            "action": pa.array(cols["action"], type=vec),
            "timestamp": pa.array(cols["timestamp"], type=pa.float32()),
            "frame_index": pa.array(cols["frame_index"], type=pa.int64()),
            "episode_index": pa.array(cols["episode_index"], type=pa.int64()),
            "index": pa.array(cols["index"], type=pa.int64()),
            "task_index": pa.array(cols["task_index"], type=pa.int64()),
        }
    )
    pq.write_table(table, data_file(out))
    pq.write_table(pa.Table.from_pylist(episodes), episodes_file(out))
    pq.write_table(
        pa.table(
            {
                "task_index": pa.array(range(len(tasks)), type=pa.int64()),
                "task": pa.array(tasks, type=pa.string()),
            }
        ),
        out / TASKS_PATH,
    )
    state = np.asarray(cols["observation.state"], dtype=np.float32).reshape(-1, len(STATE_NAMES))
    stats = {
        "observation.state": _stats(state) if len(state) else {},
        "action": _stats(np.asarray(cols["action"], np.float32).reshape(-1, len(STATE_NAMES)))
        if len(state)
        else {},
    }
    (out / STATS_PATH).write_text(json.dumps(stats, indent=1))
    feature = {"dtype": "float32", "shape": [len(STATE_NAMES)], "names": STATE_NAMES}
    info = {
        "codebase_version": "v3.0",
        "robot_type": "piper_dual_arm_sim",
        "fps": FPS,
        "total_episodes": len(sel.kept),
        "total_frames": index,
        "total_tasks": len(tasks),
        "chunks_size": 1000,
        "data_files_size_in_mb": 100,
        "video_files_size_in_mb": 500,
        "splits": {"train": f"0:{len(sel.kept)}"},
        "data_path": DATA_PATH,
        "video_path": VIDEO_PATH,
        "features": {
            "observation.state": feature,
            "action": feature,
            VIDEO_KEY: {
                "dtype": "video",
                "shape": [VIDEO_SIZE[1], VIDEO_SIZE[0], 3],
                "names": ["height", "width", "channels"],
                "info": {
                    "video.fps": FPS,
                    "video.codec": "mpeg4",
                    "video.pix_fmt": "yuv420p",
                    "has_audio": False,
                },
            },
            "timestamp": {"dtype": "float32", "shape": [1], "names": None},
            "frame_index": {"dtype": "int64", "shape": [1], "names": None},
            "episode_index": {"dtype": "int64", "shape": [1], "names": None},
            "index": {"dtype": "int64", "shape": [1], "names": None},
            "task_index": {"dtype": "int64", "shape": [1], "names": None},
        },
    }
    if calibration:  # the head camera and the arm bases: pixels to the arms' frames
        info["calibration"] = calibration
    (out / INFO_PATH).write_text(json.dumps(info, indent=1))
    manifest = {
        "rule": sel.rule,
        "episodes": [
            {
                "episode_index": i,
                "episode_id": ep.episode_id,
                "run_id": ep.run_id,
                "mcap_sha256": _sha256(f / "episode.mcap"),
                "result_sha256": _sha256(f / "result.json"),
            }
            for i, (f, ep) in enumerate(sel.kept)
        ],
        "rejected": dict(sorted(sel.rejected.items())),
    }
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1))
    return sel


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="z2s export")
    p.add_argument("runs", nargs="+", type=Path)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--include-bad", action="store_true")
    args = p.parse_args(argv)
    try:
        sel = consolidate(args.runs, args.out, args.include_bad)
    except ValueError as exc:
        print(exc, file=sys.stderr)
        return 2
    print(f"kept {len(sel.kept)} episodes, rejected {len(sel.rejected)}; wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
