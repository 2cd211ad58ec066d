"""The grasp service: ``grasp/rpc/plan`` (GraspRequest -> GraspPlan).

Asks perception for the scene cloud and the target's mask, then samples, filters and ranks
grasps and keeps the best one the requested arm can reach. A request with no grasp gets a plan
whose ``failure`` says why (no mask, no candidates, all in collision, unreachable). Planning
runs in a worker thread so the service stays responsive while it computes.
"""

from __future__ import annotations

import asyncio

import numpy as np

from schemas import endpoints as ep
from schemas.manipulation import GraspPlan, GraspRequest, PerceiveRequest
from schemas.sim import Arm, SceneInfo, SceneInfoRequest
from services.bus import Bus, Rejected, RpcError
from services.grasp.config import GraspSettings
from services.grasp.grasp_planner import plan_grasp
from services.grasp.http_backend import GraspBackendError, HttpGraspBackend
from services.grasp.sampler import SamplerConfig
from z2s.robot.ik import ArmIK

__all__ = ["GraspService"]


class GraspService:
    def __init__(self, bus: Bus, settings: GraspSettings) -> None:
        self.bus = bus
        self.settings = settings
        self.ik = {arm: ArmIK() for arm in Arm}
        self._robot: SceneInfo | None = None
        self._lock = asyncio.Lock()
        self.http: HttpGraspBackend | None = None
        if settings.backend == "http":
            assert settings.http_url is not None
            self.http = HttpGraspBackend(settings.http_url)

    async def setup(self) -> None:
        self.bus.serve(ep.GRASP_PLAN, self.plan)

    async def run(self) -> None:
        await asyncio.Event().wait()

    async def robot(self) -> SceneInfo:
        """Arm mounts and home posture, from the robot driver (sim or hardware)."""
        if self._robot is None:
            self._robot = await self.bus.call(ep.SIM_SCENE_INFO, SceneInfoRequest())
        return self._robot

    async def plan(self, req: GraspRequest) -> GraspPlan:
        try:
            robot = await self.robot()
            frame = await self.bus.call_frame(
                ep.PERCEIVE,
                PerceiveRequest(
                    text_prompt=req.text_prompt,
                    fresh=req.fresh,
                    camera=req.camera,
                    timeout_s=self.settings.perception_timeout_s * 0.8,
                ),
                timeout_s=self.settings.perception_timeout_s,
            )
        except RpcError as exc:
            raise Rejected(f"perception failed: {exc}") from exc
        arm_info = next(a for a in robot.arms if a.arm is req.arm)
        candidates = None
        if self.http is not None:
            on_target = frame.arrays["mask"].reshape(-1)[frame.arrays["pixel"]]
            try:
                candidates = await self.http.sample(
                    frame.arrays["points_m"], frame.arrays["colors"], on_target
                )
            except GraspBackendError as exc:
                raise Rejected(str(exc)) from exc
        cfg = SamplerConfig(samples=self.settings.samples)
        async with self._lock:  # one plan at a time: the IK buffers are not shared-safe
            return await asyncio.to_thread(
                plan_grasp,
                frame,
                req.arm,
                np.asarray(arm_info.T_world_base),
                self.ik[req.arm],
                np.asarray(arm_info.home_rad),
                req.depth_offset_m,
                cfg,
                candidates,
                req.place_xy_m,
            )
