"""Consolidation: a reproducible training set from recorded runs, in the LeRobot v3.0 layout.

    python -m services.recording.consolidate var/runs/<run> [...] --out var/datasets/<name>
        [--include-bad] [--include-failures] [--size 320x240]

Selection (the report's rule): an episode is kept when it ran to completion, its outcome is
success under the run's collection criterion *as the operator left it*, its recording is
complete, and (unless ``--include-bad``) it is not rated bad. An episode whose label was made
under an older criterion is refused until it is re-judged (``services.recording.rejudge``),
so the whole set is labelled under one standard. ``--include-failures`` keeps every episode
whose recording is complete, failed and unknown ones too, with ``next.success`` and
``next.done`` per frame and the labels in the episodes table (reward models, offline RL).

Output: ``manifest.json`` (frozen order: run id, then episode id; each source file's sha256)
and the LeRobot v3.0 layout (:mod:`z2s.dataset`): ``meta/info.json``, ``meta/stats.json`` (mean,
std, min, max, count, q01 ... q99; per-channel image statistics), ``meta/tasks.parquet`` (tasks
indexed by their text, as LeRobot writes it), ``meta/episodes/chunk-000/file-000.parquet`` (with
its ``meta/episodes/*`` and ``stats/*`` columns), ``data/chunk-000/file-000.parquet`` (rows at
the cell's 30 Hz over the episode's capture time, first recorded joint state to last: an idle
stretch is kept, holding still), one H.264 video per camera (head and both wrists) at
``--size``, and ``meta/calibration.json``. Same inputs give the same bytes.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import shutil
import sys
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

import av
import cv2
import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from schemas.run import EpisodeResult, ExecutionLabel, OutcomeLabel, Rating
from services.recording.mcap_log import read_messages, transform_matrix
from services.recording.rejudge import label_criterion
from z2s.dataset import (
    CALIBRATION_PATH,
    DATA_PATH,
    FPS,
    INFO_PATH,
    QUANTILES,
    STATE_NAMES,
    STATS_PATH,
    TASKS_PATH,
    VIDEO_KEYS,
    VIDEO_PATH,
    VIDEO_SIZE,
    data_file,
    episodes_file,
    video_file,
)
from z2s.imaging import decode_image, from_b64
from z2s.journal import Journal, replay

__all__ = ["EpisodeArrays", "Selection", "consolidate", "select", "write_dataset"]

CAMERA_NAMES = tuple(VIDEO_KEYS)
INDEX_COLUMNS = ("frame_index", "episode_index", "index", "task_index")
NUMERIC_COLUMNS = ("observation.state", "action", "timestamp", *INDEX_COLUMNS)
FLAG_COLUMNS = ("next.done", "next.success")


@dataclass
class Selection:
    kept: list[tuple[Path, EpisodeResult]]
    rejected: dict[str, str]  # episode id -> why
    stale: list[str]  # labelled under an older criterion: re-judge first
    instructions: dict[str, str]  # run id -> instruction
    rule: str = ""  # the selection rule, in words (goes into the manifest)


def select(
    runs: list[Path], include_bad: bool = False, include_failures: bool = False
) -> Selection:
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
            if ep.execution_label is not ExecutionLabel.completed and not include_failures:
                why = f"execution {ep.execution_label.value} at {ep.failed_phase}"
            elif ep.outcome_label is not OutcomeLabel.success and not include_failures:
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


@dataclass
class EpisodeArrays:
    """One episode's frames as the export writes them: a row per recorded joint state."""

    states: np.ndarray  # (T, 14) float32
    stamps_ns: np.ndarray  # (T,) the joint states' capture times (the cell's clock)
    images: dict[str, list[np.ndarray]]  # camera -> T RGB frames at the export size
    calibration: dict[str, Any]  # camera -> intrinsics at the export size and T_world_cam


def _episode_arrays(folder: Path, size: tuple[int, int] = VIDEO_SIZE) -> EpisodeArrays:
    """Per joint state, the latest frame of each camera (the first one seen before any), the
    cameras' calibration scaled to ``size`` and the arm base frames, from the episode log."""
    states, stamps = [], []
    latest: dict[str, np.ndarray | None] = dict.fromkeys(CAMERA_NAMES)
    per_row: dict[str, list[np.ndarray | None]] = {c: [] for c in CAMERA_NAMES}
    frames: dict[str, np.ndarray] = {}
    K: dict[str, tuple[np.ndarray, tuple[int, int]]] = {}
    for _schema, channel, msg in read_messages(folder / "episode.mcap"):
        body = json.loads(msg.data)
        topic = channel.topic
        cam = topic.removeprefix("/camera/")
        if cam in latest:
            rgb = decode_image(from_b64(body["data"]))
            latest[cam] = cv2.resize(rgb, size, interpolation=cv2.INTER_AREA)
        elif topic == "/joint_states":
            if "joints" in body:  # foxglove.JointStates
                pos = {j["name"]: j["position"] for j in body["joints"]}
            else:  # a log from before the file used Foxglove's joint states
                pos = dict(zip(body["names"], body["position_rad"], strict=True))
            states.append([pos[n] for n in STATE_NAMES])
            stamps.append(msg.log_time)
            for c in CAMERA_NAMES:
                per_row[c].append(latest[c])
        elif topic == "/tf":
            frames[body["child_frame_id"]] = transform_matrix(body)
        elif topic.endswith("/calibration"):
            c = topic.removeprefix("/camera/").removesuffix("/calibration")
            K[c] = (
                np.asarray(body["K"], dtype=float).reshape(3, 3),
                (int(body["width"]), int(body["height"])),
            )
    images: dict[str, list[np.ndarray]] = {}
    blank = np.zeros((size[1], size[0], 3), np.uint8)
    for c, rows in per_row.items():
        last = next((i for i in rows if i is not None), blank)
        filled = []
        for img in rows:
            last = img if img is not None else last
            filled.append(last)
        images[c] = filled
    calib: dict[str, Any] = {}
    bases = {a: frames[f"{a}_base"] for a in ("left", "right") if f"{a}_base" in frames}
    if len(bases) == 2:
        for c, (k, (w, h)) in K.items():
            if c not in frames:
                continue
            scale = np.diag([size[0] / w, size[1] / h, 1.0])
            calib[c] = {
                "width": size[0],
                "height": size[1],
                "K": (scale @ k).tolist(),
                "T_world_cam": frames[c].tolist(),
            }
        if calib:
            calib["T_world_base"] = {a: T.tolist() for a, T in bases.items()}
    return EpisodeArrays(
        states=np.asarray(states, dtype=np.float32).reshape(-1, len(STATE_NAMES)),
        stamps_ns=np.asarray(stamps, dtype=np.int64),
        images=images,
        calibration=calib,
    )


def _stats(x: np.ndarray) -> dict[str, Any]:
    """LeRobot's per-feature statistics of (N, D) values: mean, std, min, max, count and the
    quantiles q01 ... q99."""
    x = np.asarray(x, dtype=np.float64).reshape(len(x), -1)
    out: dict[str, Any] = {
        "min": x.min(0).tolist(),
        "max": x.max(0).tolist(),
        "mean": x.mean(0).tolist(),
        "std": x.std(0).tolist(),
        "count": [len(x)],
    }
    for q in QUANTILES:
        out[f"q{round(q * 100):02d}"] = np.quantile(x, q, axis=0).tolist()
    return out


def _image_stats(frames: list[np.ndarray]) -> dict[str, Any]:
    """Per-channel statistics of RGB frames scaled to [0, 1], shaped (3, 1, 1) as LeRobot's."""
    sample = np.stack(frames[:: max(1, len(frames) // 100)]).astype(np.float64) / 255.0
    px = sample.reshape(-1, 3)
    out: dict[str, Any] = {
        k: np.asarray(v).reshape(3, 1, 1).tolist() for k, v in _stats(px).items() if k != "count"
    }
    out["count"] = [len(sample)]
    return out


def consolidate(
    runs: list[Path],
    out: Path,
    include_bad: bool = False,
    include_failures: bool = False,
    size: tuple[int, int] = VIDEO_SIZE,
) -> Selection:
    sel = select(runs, include_bad, include_failures)
    if sel.stale:
        raise ValueError(
            f"{len(sel.stale)} episodes were labelled under an older criterion "
            f"({', '.join(sel.stale[:3])}...); re-judge them first: "
            "python -m services.recording.rejudge <run>"
        )
    sel.rule = (
        "recording complete, every outcome (success, failure, unknown) labelled"
        if include_failures
        else "execution completed, outcome success under the final criterion, recording complete"
    ) + ("" if include_bad else ", not rated bad")
    return write_dataset(sel, out, size, include_failures)


def _video(path: Path, size: tuple[int, int]) -> tuple[Any, Any]:
    """An H.264 (yuv420p) MP4 at the cell rate that browsers and LeRobot's decoders play; one
    thread and fixed options, so the bytes reproduce."""
    path.parent.mkdir(parents=True, exist_ok=True)
    container = av.open(str(path), mode="w", format="mp4", options={"movflags": "+faststart"})
    stream = container.add_stream("libx264", rate=FPS)
    stream.width, stream.height = size
    stream.pix_fmt = "yuv420p"
    stream.time_base = Fraction(1, FPS)
    stream.codec_context.time_base = Fraction(1, FPS)
    stream.options = {"crf": "23", "g": "2", "preset": "medium", "threads": "1"}
    return container, stream


def _on_the_grid(arr: EpisodeArrays) -> EpisodeArrays:
    """The episode at the cell's constant rate from its first recorded joint state to its last
    (LeRobot's format and tools take frame i at i / fps): each row the latest state and frames
    at that time, so an idle stretch, when nothing was logged, holds still as the arm did."""
    if not len(arr.stamps_ns):
        return arr
    step_ns = 1e9 / FPS
    span = float(arr.stamps_ns[-1] - arr.stamps_ns[0])
    n = int(np.ceil(span / step_ns - 1e-6)) + 1
    grid = arr.stamps_ns[0] + np.round(np.arange(n) * step_ns).astype(np.int64)
    pick = np.searchsorted(arr.stamps_ns, grid, side="right") - 1
    return EpisodeArrays(
        states=arr.states[pick],
        stamps_ns=grid,
        images={c: [frames[i] for i in pick] for c, frames in arr.images.items()},
        calibration=arr.calibration,
    )


def write_dataset(
    sel: Selection,
    out: Path,
    size: tuple[int, int] = VIDEO_SIZE,
    include_failures: bool = False,
) -> Selection:
    """Write the LeRobot v3.0 layout and the manifest for the episodes ``sel`` keeps (in order):
    every camera as a video at ``size``, rows on the cell-rate grid of capture time, LeRobot's
    statistics (with quantiles and per-channel image statistics) in ``meta/stats.json`` and per
    episode in its table, tasks indexed by their text; ``include_failures`` adds
    ``next.success`` and ``next.done`` for reward models and offline RL."""
    if out.exists():
        shutil.rmtree(out)
    for f in (episodes_file(out), data_file(out)):
        f.parent.mkdir(parents=True)
    tasks = sorted({sel.instructions[ep.run_id] for _, ep in sel.kept})
    task_index = {t: i for i, t in enumerate(tasks)}
    videos = {c: _video(video_file(out, key), size) for c, key in VIDEO_KEYS.items()}
    cols: dict[str, list[Any]] = {k: [] for k in (*NUMERIC_COLUMNS, *FLAG_COLUMNS)}
    episodes: list[dict[str, Any]] = []
    all_images: dict[str, list[np.ndarray]] = {c: [] for c in VIDEO_KEYS}
    index, t_video = 0, 0  # frames so far: the set's row, the videos' frame
    calibration: dict[str, Any] = {}
    for e_idx, (folder, ep) in enumerate(sel.kept):
        arr = _on_the_grid(_episode_arrays(folder, size))
        calibration = calibration or arr.calibration
        n = len(arr.states)
        states = arr.states
        actions = np.concatenate([states[1:], states[-1:]]) if n else states
        ti = task_index[sel.instructions[ep.run_id]]
        success = ep.outcome_label is OutcomeLabel.success
        ep_cols: dict[str, Any] = {
            "observation.state": states,
            "action": actions,
            "timestamp": (np.arange(n) / FPS).astype(np.float32),
            "frame_index": np.arange(n, dtype=np.int64),
            "episode_index": np.full(n, e_idx, dtype=np.int64),
            "index": np.arange(index, index + n, dtype=np.int64),
            "task_index": np.full(n, ti, dtype=np.int64),
            "next.done": np.arange(n) == n - 1,
            "next.success": (np.arange(n) == n - 1) & success,
        }
        for k in cols:
            cols[k] += ep_cols[k].tolist()
        stats = {k: _stats(ep_cols[k]) for k in NUMERIC_COLUMNS if n}
        row: dict[str, Any] = {
            "episode_index": e_idx,
            "tasks": [tasks[ti]],
            "length": n,
            "data/chunk_index": 0,
            "data/file_index": 0,
            "dataset_from_index": index,
            "dataset_to_index": index + n,
        }
        for c, key in VIDEO_KEYS.items():
            container, stream = videos[c]
            for i, img in enumerate(arr.images[c]):
                frame = av.VideoFrame.from_ndarray(np.ascontiguousarray(img), format="rgb24")
                frame.pts = t_video + i
                frame.time_base = Fraction(1, FPS)
                for packet in stream.encode(frame):
                    container.mux(packet)
            all_images[c] += arr.images[c][:: max(1, n // 20)]
            if n:
                stats[key] = _image_stats(arr.images[c])
            row[f"videos/{key}/chunk_index"] = 0
            row[f"videos/{key}/file_index"] = 0
            row[f"videos/{key}/from_timestamp"] = t_video / FPS
            row[f"videos/{key}/to_timestamp"] = (t_video + n) / FPS
        row["meta/episodes/chunk_index"] = 0
        row["meta/episodes/file_index"] = 0
        row |= {f"stats/{k}/{stat}": v for k, st in stats.items() for stat, v in st.items()}
        row |= {
            "source_episode_id": ep.episode_id,
            "outcome": ep.outcome_label.value,
            "execution": ep.execution_label.value,
        }
        episodes.append(row)
        index += n
        t_video += n
    for container, stream in videos.values():
        for packet in stream.encode():
            container.mux(packet)
        container.close()
    vec = pa.list_(pa.float32(), len(STATE_NAMES))
    data = {
        "observation.state": pa.array(cols["observation.state"], type=vec),
        "action": pa.array(cols["action"], type=vec),
        "timestamp": pa.array(cols["timestamp"], type=pa.float32()),
        **{k: pa.array(cols[k], type=pa.int64()) for k in INDEX_COLUMNS},
    }
    if include_failures:
        data |= {k: pa.array(cols[k], type=pa.bool_()) for k in FLAG_COLUMNS}
    pq.write_table(pa.table(data), data_file(out))
    pq.write_table(pa.Table.from_pylist(episodes), episodes_file(out))
    # LeRobot reads the tasks table with pandas, the task text as its index
    tasks_df = pd.DataFrame({"task_index": range(len(tasks))}, index=pd.Index(tasks, name="task"))
    tasks_df.to_parquet(out / TASKS_PATH)
    stats_all: dict[str, Any] = {}
    if index:
        stats_all = {
            k: _stats(np.asarray(cols[k], dtype=np.float64).reshape(index, -1))
            for k in NUMERIC_COLUMNS
        }
        stats_all |= {VIDEO_KEYS[c]: _image_stats(imgs) for c, imgs in all_images.items()}
    (out / STATS_PATH).write_text(json.dumps(stats_all, indent=1))
    feature = {"dtype": "float32", "shape": [len(STATE_NAMES)], "names": STATE_NAMES}
    features: dict[str, Any] = {"observation.state": feature, "action": feature}
    for key in VIDEO_KEYS.values():
        features[key] = {
            "dtype": "video",
            "shape": [size[1], size[0], 3],
            "names": ["height", "width", "channels"],
            "info": {
                "video.height": size[1],
                "video.width": size[0],
                "video.codec": "h264",
                "video.pix_fmt": "yuv420p",
                "video.fps": FPS,
                "video.channels": 3,
                "has_audio": False,
                "is_depth_map": False,
            },
        }
    features["timestamp"] = {"dtype": "float32", "shape": [1], "names": None}
    features |= {k: {"dtype": "int64", "shape": [1], "names": None} for k in INDEX_COLUMNS}
    if include_failures:
        features |= {k: {"dtype": "bool", "shape": [1], "names": None} for k in FLAG_COLUMNS}
    info = {
        "codebase_version": "v3.0",
        "robot_type": "piper_dual_arm",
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
        "features": features,
    }
    (out / INFO_PATH).write_text(json.dumps(info, indent=1))
    if calibration:  # the cameras and the arm bases: pixels to the arms' frames
        (out / CALIBRATION_PATH).write_text(json.dumps(calibration, indent=1))
    manifest = {
        "rule": sel.rule,
        "episodes": [
            {
                "episode_index": i,
                "episode_id": ep.episode_id,
                "run_id": ep.run_id,
                "outcome": ep.outcome_label.value,
                "mcap_sha256": _sha256(f / "episode.mcap"),
                "result_sha256": _sha256(f / "result.json"),
            }
            for i, (f, ep) in enumerate(sel.kept)
        ],
        "rejected": dict(sorted(sel.rejected.items())),
    }
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1))
    return sel


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: give WIDTHxHEIGHT, e.g. 320x240") from None
    if not (16 <= w <= 1920 and 16 <= h <= 1080 and w % 2 == 0 and h % 2 == 0):
        raise argparse.ArgumentTypeError(f"{text!r}: even sizes from 16x16 to 1920x1080")
    return w, h


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="z2s export")
    p.add_argument("runs", nargs="+", type=Path)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--include-bad", action="store_true", help="keep episodes rated bad too")
    p.add_argument(
        "--include-failures",
        action="store_true",
        help="keep failed and unknown episodes too, with next.success / next.done per frame",
    )
    p.add_argument("--size", type=_size, default=VIDEO_SIZE, help="video WIDTHxHEIGHT")
    args = p.parse_args(argv)
    try:
        sel = consolidate(args.runs, args.out, args.include_bad, args.include_failures, args.size)
    except ValueError as exc:
        print(exc, file=sys.stderr)
        return 2
    print(f"kept {len(sel.kept)} episodes, rejected {len(sel.rejected)}; wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
