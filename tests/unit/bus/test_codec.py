"""Codec and config: pure logic, no bus."""

from __future__ import annotations

import numpy as np
import pytest

from schemas import topics
from schemas.health import Text
from schemas.sensors import CameraFrameMeta, CameraIntrinsics
from services.bus import BusSettings, DecodeError, Frame, decode_frame, decode_model, encode_frame
from services.bus.codec import encode_model

pytestmark = pytest.mark.unit


def _meta() -> CameraFrameMeta:
    return CameraFrameMeta.model_validate(
        {
            "header": {"cell": "c", "source": "sim"},
            "camera": "head",
            "intrinsics": CameraIntrinsics(
                width_px=640, height_px=480, fx_px=600, fy_px=600, cx_px=320, cy_px=240
            ),
            "T_world_cam": np.eye(4).tolist(),
        }
    )


def test_rgbd_frame_round_trips_bit_exact() -> None:
    rng = np.random.default_rng(1)
    rgb = rng.integers(0, 256, (480, 640, 3), dtype=np.uint8)
    depth = (rng.random((480, 640)) * 3).astype(np.float32)
    depth[0, 0] = np.nan
    seg = rng.integers(-1, 40, (480, 640), dtype=np.int32)
    meta = _meta()
    data = encode_frame(Frame(meta, {"rgb": rgb, "depth_m": depth, "segmentation": seg}))
    # binary, not base64-in-JSON: the payload is barely larger than the raw arrays
    assert len(data) < rgb.nbytes + depth.nbytes + seg.nbytes + 2048
    out = decode_frame(CameraFrameMeta, data)
    assert out.meta == meta
    assert out.arrays["rgb"].tobytes() == rgb.tobytes()
    assert out.arrays["depth_m"].tobytes() == depth.tobytes()
    assert out.arrays["segmentation"].dtype == np.int32
    assert np.array_equal(out.arrays["segmentation"], seg)


def test_non_contiguous_and_empty_arrays_encode() -> None:
    a = np.arange(24, dtype=np.float64).reshape(4, 6)[:, ::2]
    out = decode_frame(CameraFrameMeta, encode_frame(Frame(_meta(), {"a": a, "e": np.zeros(0)})))
    assert np.array_equal(out.arrays["a"], a)
    assert out.arrays["e"].shape == (0,)


@pytest.mark.parametrize(
    "payload",
    [b"", b"Z2F1", b"XXXX\x00\x00\x00\x00", b"Z2F1\xff\xff\x00\x00{}", b"Z2F1\x02\x00\x00\x00{}"],
    ids=["empty", "magic-only", "bad-magic", "header-too-long", "no-meta"],
)
def test_malformed_frames_raise_decode_error(payload: bytes) -> None:
    with pytest.raises(DecodeError):
        decode_frame(CameraFrameMeta, payload)


def test_truncated_frame_is_rejected() -> None:
    data = encode_frame(Frame(_meta(), {"rgb": np.zeros((48, 64, 3), np.uint8)}))
    with pytest.raises(DecodeError, match="does not fit"):
        decode_frame(CameraFrameMeta, data[:-100])


def test_model_decode_names_the_bad_field() -> None:
    good = Text.model_validate({"header": {"cell": "c", "source": "s"}, "text": "t"})
    assert decode_model(Text, encode_model(good)) == good
    with pytest.raises(DecodeError, match=r"header\.seq"):
        decode_model(Text, b'{"header": {"cell": "c", "source": "s", "seq": -1}, "text": "t"}')
    with pytest.raises(DecodeError, match="Extra inputs"):
        decode_model(Text, b'{"header": {"cell": "c", "source": "s"}, "text": "t", "x": 1}')


def test_topics_refuse_wildcards_and_slashes() -> None:
    assert topics.rpc("cell0", "grasp", "plan") == "z2s/cell0/grasp/rpc/plan"
    for bad in ["a/b", "*", "a b", "$x", ""]:
        with pytest.raises(ValueError, match="one key chunk"):
            topics.topic(bad, "sim", "joint_states")


def test_settings_fail_early_with_fix_it_messages(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("Z2S_ZENOH_CONNECT", "tcp/127.0.0.1:1, tcp/127.0.0.1:2")
    assert BusSettings().zenoh_connect == ["tcp/127.0.0.1:1", "tcp/127.0.0.1:2"]
    with pytest.raises(ValueError, match="protocol prefix"):
        BusSettings(zenoh_connect=["127.0.0.1:7447"])
    with pytest.raises(ValueError, match="Z2S_CELL"):
        BusSettings(cell="cell/0")
    with pytest.raises(ValueError, match="not found"):
        BusSettings(zenoh_config="deploy/missing.json5")
