"""The episode log's Foxglove channels against the foxglove SDK's own message definitions:
every kind the recorder writes validates, field by field, and a misspelt or mistyped field is
caught (the schemas are derived from the SDK, not copied)."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import numpy as np
import pytest

from schemas.sensors import CameraIntrinsics
from services.recording.mcap_log import EpisodeLog, read_messages
from z2s.foxglove_schemas import json_schema

pytestmark = pytest.mark.unit


def test_every_foxglove_message_of_an_episode_log_matches_the_sdks_schema(tmp_path: Path) -> None:
    log = EpisodeLog(tmp_path / "e.mcap")
    t = 5_000_000_123
    log.write_joint_states("/joint_states", ["left_joint1", "left_gripper"], [0.3, 0.02], t)
    log.write_image("/camera/head", np.zeros((24, 32, 3), np.uint8), "head", t)
    log.write_transform("/tf", "world", "head", np.eye(4), t)
    k = CameraIntrinsics(width_px=32, height_px=24, fx_px=30, fy_px=30, cx_px=16, cy_px=12)
    log.write_calibration("/camera/head/calibration", k, "head", t)
    log.write_cloud("/cloud", np.zeros((3, 3), np.float32), np.zeros((3, 3), np.uint8), "head", t)
    log.write_log("hello", t)
    log.close()
    seen = set()
    for schema, _, msg in read_messages(tmp_path / "e.mcap"):
        assert schema is not None
        assert json.loads(schema.data) == json_schema(schema.name)  # the SDK's, as written
        jsonschema.validate(json.loads(msg.data), json_schema(schema.name))
        seen.add(schema.name)
    assert seen == {
        "foxglove.JointStates",
        "foxglove.CompressedImage",
        "foxglove.FrameTransform",
        "foxglove.CameraCalibration",
        "foxglove.PointCloud",
        "foxglove.Log",
    }


@pytest.mark.parametrize(
    "body",
    [
        {"timestamp": {"sec": 1, "nsec": 0}, "joints": [{"name": "j", "position_rad": 0.1}]},
        {"timestamp": {"sec": 1, "nsec": 0}, "joints": [{"name": "j", "position": "0.1"}]},
        {"timestamp": {"secs": 1}, "joints": []},
    ],
    ids=["our-field-name", "a-string", "ros-style-stamp"],
)
def test_a_message_off_the_sdks_schema_is_refused(body: dict[str, object]) -> None:
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(body, json_schema("foxglove.JointStates"))
