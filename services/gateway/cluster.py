"""The gateway's bus client: one typed call per command, refusals mapped to HTTP statuses.

A service's typed refusal carries a reason (``schemas.rpc.RejectReason``): ``not_found`` ->
404, ``conflict`` -> 409 with the target's state, anything else refused -> 409; a request the
service found invalid -> 422; a service that is not running or does not answer -> 503.
"""

from __future__ import annotations

from typing import Any, TypeVar

from fastapi import HTTPException
from pydantic import BaseModel

from schemas import endpoints as ep
from schemas.endpoints import Endpoint
from schemas.memory import MemoryChange, MemoryChanged, MemoryList, MemoryQuery, MemoryUndo
from schemas.rpc import RejectReason, RpcErrorKind
from schemas.run import (
    EpisodeList,
    Feedback,
    PlanConfirm,
    RuleList,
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

Q = TypeVar("Q", bound=BaseModel)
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

    async def _call(self, endpoint: Endpoint[Q, R], req: Q) -> R:
        """The gateway's RPC timeout is a floor: a slow endpoint keeps its own, longer one."""
        try:
            return await self.bus.call(
                endpoint, req, timeout_s=max(endpoint.timeout_s, self.timeout_s)
            )
        except RpcError as exc:
            raise http_error(exc) from exc

    # --- runs ----------------------------------------------------------------------------
    async def start(self, create: RunCreate) -> RunPublic:
        return await self._call(ep.RUN_START, create)

    async def status(self, run_id: str | None) -> RunPublic:
        return await self._call(ep.RUN_STATUS, RunQuery(run_id=run_id))

    async def runs(self) -> RunList:
        return await self._call(ep.RUN_LIST, RunQuery())

    async def confirm(self, req: PlanConfirm) -> RunPublic:
        return await self._call(ep.RUN_CONFIRM, req)

    async def feedback(self, req: Feedback) -> RunPublic:
        # a sentence goes through the correction service (an LLM parser may take a while)
        return await self._call(ep.RUN_FEEDBACK, req)

    async def pause(self, run_id: str) -> RunPublic:
        return await self._call(ep.RUN_PAUSE, RunControl(run_id=run_id))

    async def resume(self, run_id: str) -> RunPublic:
        return await self._call(ep.RUN_RESUME, RunControl(run_id=run_id))

    async def abort(self, req: RunAbort) -> RunPublic:
        return await self._call(ep.RUN_ABORT, req)

    async def episodes(self, run_id: str) -> EpisodeList:
        return await self._call(ep.RUN_EPISODES, RunQuery(run_id=run_id))

    async def rules(self, run_id: str) -> RuleList:
        return await self._call(ep.RUN_RULES, RunQuery(run_id=run_id))

    async def report(self, run_id: str | None) -> RunReport:
        return await self._call(ep.REPORT, RunQuery(run_id=run_id))

    # --- Corrective Memory ---------------------------------------------------------------
    async def memory(self, include_inactive: bool) -> MemoryList:
        q = MemoryQuery(include_inactive=include_inactive)
        return await self._call(ep.MEMORY_LIST, q)

    async def memory_change(self, change: MemoryChange) -> MemoryChanged:
        return await self._call(ep.MEMORY_CHANGE, change)

    async def memory_undo(self, undo: MemoryUndo) -> MemoryChanged:
        return await self._call(ep.MEMORY_UNDO, undo)
