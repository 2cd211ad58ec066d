"""The HTTP plug-in backends against real local HTTP servers: a SAM-style segmentation endpoint
and an AnyGrasp-style grasp endpoint, through the same filter chain as the embedded ones."""

from __future__ import annotations

import base64
from typing import Any

import cv2
import numpy as np
import pytest
from fastapi import FastAPI

from schemas.sensors import CameraIntrinsics
from schemas.sim import Arm, SceneReset
from services.grasp.grasp_planner import plan_grasp
from services.grasp.http_backend import (
    GraspBackendError,
    HttpGraspBackend,
    candidates_to_wire,
    decode_request,
)
from services.grasp.sampler import sample_grasps
from services.perception.pipeline import perception_frame
from services.perception.segmentation import HttpSegmenter, SegmentationError
from sim.world import HOME_RAD, SimWorld
from tests.chat_server import serve_app
from z2s.foxglove_schemas import decode
from z2s.imaging import decode_image, from_b64
from z2s.robot.ik import ArmIK

pytestmark = pytest.mark.unit


@pytest.fixture(scope="module")
def world() -> SimWorld:
    return SimWorld(SceneReset(objects=["banana", "avocado"], seed=2))


async def test_http_segmenter_and_grasp_endpoint_drive_the_same_chain(world: SimWorld) -> None:
    f = world.render("head", depth=True, segmentation=True)
    banana = f["segmentation"] == world.seg_id["banana"]
    seen: dict[str, Any] = {}
    app = FastAPI()

    @app.post("/segment")
    async def segment(body: dict[str, Any]) -> dict[str, Any]:
        seen["prompt"] = body["text_prompt"]
        seen["shape"] = decode_image(from_b64(body["image_png_b64"])).shape
        if body["text_prompt"] != "banana":
            return {"detections": []}
        _, png = cv2.imencode(".png", banana.astype(np.uint8) * 255)
        return {
            "detections": [
                {
                    "label": "banana",
                    "score": 0.9,
                    "mask_png_b64": base64.b64encode(png.tobytes()).decode(),
                }
            ]
        }

    @app.post("/grasp")
    async def grasp(body: dict[str, Any]) -> dict[str, Any]:
        pts, _, target = decode_request(body)
        seen["n_points"] = len(pts)
        cam = world.T_world_cam("head")[:3, 3]
        return candidates_to_wire(sample_grasps(pts, pts[target], cam))

    @app.post("/broken")
    async def broken(body: dict[str, Any]) -> dict[str, Any]:
        return {"nope": 1}

    with serve_app(app) as port:
        seg = HttpSegmenter(f"http://127.0.0.1:{port}/segment")
        segments = await seg.segment(f["rgb"], "banana")
        assert seen["prompt"] == "banana"
        assert seen["shape"] == (480, 640, 3)
        assert np.array_equal(segments[0].mask, banana)
        assert await seg.segment(f["rgb"], "teapot") == []
        bad = HttpSegmenter(f"http://127.0.0.1:{port}/broken")
        with pytest.raises(SegmentationError):
            await bad.segment(f["rgb"], "banana")
        await seg.aclose()
        await bad.aclose()

        fx, fy, cx, cy = world.camera_intrinsics("head", 640, 480)
        intr = CameraIntrinsics(width_px=640, height_px=480, fx_px=fx, fy_px=fy, cx_px=cx, cy_px=cy)
        frame = perception_frame(
            "banana", f["rgb"], f["depth_m"], intr, world.T_world_cam("head"), segments, 0.5
        )
        backend = HttpGraspBackend(f"http://127.0.0.1:{port}/grasp")
        on = frame.arrays["mask"].reshape(-1)[frame.arrays["pixel"]]
        cands = await backend.sample(frame.arrays["points_m"], frame.arrays["colors"], on)
        assert seen["n_points"] == len(frame.arrays["points_m"])
        assert len(cands) > 0
        arm = Arm.left if world.data.body("banana").xpos[1] > 0 else Arm.right
        plan = plan_grasp(
            frame, arm, world.T_world_base(arm), ArmIK(), np.array(HOME_RAD), candidates=cands
        )
        assert plan.failure is None, plan.reason
        assert plan.T_base_flange is not None
        unreachable = HttpGraspBackend(f"http://127.0.0.1:{port}/broken")
        with pytest.raises(GraspBackendError):
            await unreachable.sample(frame.arrays["points_m"], frame.arrays["colors"], on)
        await unreachable.aclose()
        await backend.aclose()


async def test_live_view_speaks_the_foxglove_websocket_protocol() -> None:
    import asyncio
    import json

    import websockets
    from websockets.typing import Subprotocol

    from schemas.base import Header
    from schemas.sensors import JointState
    from services.recording.live import LiveView

    view = LiveView("127.0.0.1", 0)
    try:
        url = f"ws://127.0.0.1:{view.port}"
        async with websockets.connect(url, subprotocols=[Subprotocol("foxglove.sdk.v1")]) as ws:
            assert json.loads(await ws.recv())["op"] == "serverInfo"
            js = JointState(
                header=Header(cell="c", source="sim", stamp_ns=7),
                names=["j"],
                position_rad=[0.5],
                moving=True,
            )
            view.joint_state(js)
            view.image("head", np.zeros((48, 64, 3), np.uint8), 7)
            channels: dict[str, dict[str, Any]] = {}
            while len(channels) < 3:
                msg = json.loads(await asyncio.wait_for(ws.recv(), 5))
                if msg["op"] == "advertise":
                    channels.update({c["topic"]: c for c in msg["channels"]})
            assert channels["/camera/head"]["schemaName"] == "foxglove.CompressedImage"
            await ws.send(
                json.dumps(
                    {
                        "op": "subscribe",
                        "subscriptions": [{"id": 1, "channelId": channels["/joint_states"]["id"]}],
                    }
                )
            )
            await asyncio.sleep(0.2)
            view.joint_state(js)
            data = await asyncio.wait_for(ws.recv(), 5)
            assert isinstance(data, bytes)
            assert data[0] == 0x01  # messageData
            assert channels["/joint_states"]["schemaName"] == "foxglove.JointStates"
            joints = decode("foxglove.JointStates", data[1 + 4 + 8 :])["joints"]
            assert joints == [{"name": "j", "position": 0.5}]
    finally:
        view.close()
