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
    import lerobot

    out["lerobot"] = lerobot.__version__
    print(json.dumps(out))


if __name__ == "__main__":
    main()
