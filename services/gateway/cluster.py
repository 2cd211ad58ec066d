"""The gateway's bus client: one typed call per command, refusals mapped to HTTP statuses.

A service's typed refusal carries a reason (``schemas.rpc.RejectReason``): ``not_found`` ->
404, ``conflict`` -> 409 with the target's state, anything else refused -> 409; a request the
service found invalid -> 422; a service that is not running or does not answer -> 503.
"""

from __future__ import annotations

from typing import Any, TypeVar

from fastapi import HTTPException
from pydantic import BaseModel

from schemas import topics
from schemas.memory import MemoryChange, MemoryList, MemoryQuery
from schemas.rpc import RejectReason, RpcErrorKind
from schemas.run import (
    EpisodeList,
    Feedback,
    PlanConfirm,
    RunAbort,
    RunControl,
    RunCreate,
    RunList,
    RunPublic,
    RunQuery,
    RunReport,
)
from services.bus import Bus, RpcError, RpcRemoteError

__all__ = ["ClusterClient", "http_error"]

R = TypeVar("R", bound=BaseModel)


def http_error(exc: RpcError) -> HTTPException:
    if isinstance(exc, RpcRemoteError):
        reply = exc.reply
        if reply.kind is RpcErrorKind.rejected:
            if reply.reason is RejectReason.not_found:
                return HTTPException(404, detail=reply.message)
            detail: dict[str, Any] = {"message": reply.message}
            if reply.state:
                detail["state"] = reply.state
            return HTTPException(409, detail=detail)
        if reply.kind is RpcErrorKind.invalid_request:
            return HTTPException(422, detail=reply.message)
        return HTTPException(503, detail=f"{reply.service} failed: {reply.message}")
    return HTTPException(503, detail=f"service unavailable: {exc}")


class ClusterClient:
    def __init__(self, bus: Bus, timeout_s: float) -> None:
        self.bus = bus
        self.timeout_s = timeout_s

    async def _call(
        self,
        service: str,
        method: str,
        req: BaseModel,
        rep: type[R],
        timeout_s: float | None = None,
    ) -> R:
        try:
            return await self.bus.call(
                topics.rpc(self.bus.cell, service, method),
                req,
                rep,
                timeout_s=timeout_s or self.timeout_s,
            )
        except RpcError as exc:
            raise http_error(exc) from exc

    # --- runs ----------------------------------------------------------------------------
    async def start(self, create: RunCreate) -> RunPublic:
        return await self._call("orchestrator", "start", create, RunPublic, timeout_s=120)

    async def status(self, run_id: str | None) -> RunPublic:
        return await self._call("orchestrator", "status", RunQuery(run_id=run_id), RunPublic)

    async def runs(self) -> RunList:
        return await self._call("orchestrator", "list", RunQuery(), RunList)

    async def confirm(self, req: PlanConfirm) -> RunPublic:
        return await self._call("orchestrator", "confirm", req, RunPublic)

    async def feedback(self, req: Feedback) -> RunPublic:
        # a sentence goes through the correction service (an LLM parser may take a while)
        return await self._call("orchestrator", "feedback", req, RunPublic, timeout_s=120)

    async def pause(self, run_id: str) -> RunPublic:
        return await self._call("orchestrator", "pause", RunControl(run_id=run_id), RunPublic)

    async def resume(self, run_id: str) -> RunPublic:
        return await self._call("orchestrator", "resume", RunControl(run_id=run_id), RunPublic)

    async def abort(self, req: RunAbort) -> RunPublic:
        return await self._call("orchestrator", "abort", req, RunPublic)

    async def episodes(self, run_id: str) -> EpisodeList:
        return await self._call("orchestrator", "episodes", RunQuery(run_id=run_id), EpisodeList)

    async def report(self, run_id: str | None) -> RunReport:
        return await self._call(
            "recording", "report", RunQuery(run_id=run_id), RunReport, timeout_s=120
        )

    # --- Corrective Memory ---------------------------------------------------------------
    async def memory(self, include_inactive: bool) -> MemoryList:
        q = MemoryQuery(include_inactive=include_inactive)
        return await self._call("memory", "list", q, MemoryList)

    async def memory_change(self, change: MemoryChange) -> MemoryList:
        return await self._call("memory", "change", change, MemoryList)
