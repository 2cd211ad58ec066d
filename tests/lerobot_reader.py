"""Run inside a virtualenv with LeRobot by ``tests/e2e/test_lerobot_export.py``: read an exported
dataset with the real library, merge it with a second export and delete an episode with
LeRobot's own tools, and print what it saw as one JSON line.

    python tests/lerobot_reader.py DATASET_ROOT SECOND_ROOT
"""

import json
import os
import sys
from pathlib import Path

BACKEND = os.environ.get("Z2S_LEROBOT_VIDEO_BACKEND", "pyav")


def main() -> None:
    import torch
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    root, second = Path(sys.argv[1]), Path(sys.argv[2])
    ds = LeRobotDataset("local/zero2skill", root=root, video_backend=BACKEND)
    out: dict[str, object] = {
        "num_episodes": ds.num_episodes,
        "num_frames": ds.num_frames,
        "fps": ds.fps,
        "camera_keys": list(ds.meta.camera_keys),
        "stats_keys": sorted(ds.meta.stats["observation.state"]),
        "image_stats_shape": list(
            torch.as_tensor(ds.meta.stats["observation.images.head"]["mean"]).shape
        ),
    }
    loader = torch.utils.data.DataLoader(ds, batch_size=16, shuffle=False, num_workers=0)
    tasks, frames, successes, batches = set(), [], 0, 0
    for batch in loader:
        batches += 1
        tasks.update(batch["task"])
        successes += int(batch["next.success"].sum())
        frames.append(
            {
                k: list(batch[k].shape)
                for k in ("observation.images.head", "observation.images.left_wrist")
            }
        )
    out["tasks"] = sorted(tasks)
    out["task_types"] = sorted({type(t).__name__ for t in tasks})
    out["batches"] = batches
    out["frame_shapes"] = frames[0]
    out["next_success"] = successes
    # a frame decoded at its timestamp: the head view's first pixel of frame 0 and of the last
    first, last = ds[0], ds[len(ds) - 1]
    out["first_pixel"] = (first["observation.images.head"][:, 0, 0] * 255).round().tolist()
    out["last_pixel"] = (last["observation.images.head"][:, 0, 0] * 255).round().tolist()
    out["timestamps"] = [float(first["timestamp"]), float(last["timestamp"])]
    # LeRobot's own tools read the episodes table and write new sets
    from lerobot.datasets.dataset_tools import delete_episodes, merge_datasets

    other = LeRobotDataset("local/zero2skill-2", root=second, video_backend=BACKEND)
    merged = merge_datasets([ds, other], "local/merged", output_dir=root.parent / "merged")
    out["merged"] = [merged.num_episodes, merged.num_frames]
    out["merged_last_task"] = merged[len(merged) - 1]["task"]
    kept = delete_episodes(ds, episode_indices=[0], output_dir=root.parent / "edited")
    out["after_delete"] = kept.num_episodes
    out["viewer"] = _view(root)
    import lerobot

    out["lerobot"] = lerobot.__version__
    print(json.dumps(out))


def _view(root: Path) -> dict[str, object] | None:
    """LeRobot's dataset viewer (``lerobot-dataset-viz``, as a user runs it) on episode 0,
    saved as a Rerun recording, and what Rerun's own reader finds in it; None where the
    viewer's extra (Rerun) is not installed."""
    import subprocess

    try:
        import rerun as rr
    except ImportError:
        return None
    out_dir = root.parent / "viewer"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "lerobot.scripts.lerobot_dataset_viz",
            *("--repo-id", "local/zero2skill", "--root", str(root), "--episode-index", "0"),
            *("--save", "1", "--output-dir", str(out_dir), "--num-workers", "0"),
        ],
        check=True,
        capture_output=True,
        timeout=600,
    )
    (rrd,) = out_dir.glob("*.rrd")
    rec = rr.dataframe.load_recording(str(rrd))
    entities = sorted({c.entity_path for c in rec.schema().component_columns()})
    head = rec.view(index="frame_index", contents="/observation.images.head").select().read_all()
    success = rec.view(index="frame_index", contents="/next.success").select().read_all()
    return {
        "file": rrd.name,
        "images": [e for e in entities if e.startswith("/observation.images.")],
        "state_dims": sum(e.startswith("/state/") for e in entities),
        "head_frames": head.num_rows,
        "last_success": success.column(success.column_names[-1]).to_pylist()[-1],
    }


if __name__ == "__main__":
    main()
