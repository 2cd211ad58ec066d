"""The REST API: runs, plans, feedback, episodes, Corrective Memory, reports, live events,
phone webhooks and the operator page.

Every endpoint but ``/health``, the page (``/``) and the webhooks (which carry their own
authentication) needs ``Authorization: Bearer <token>``. Statuses: 401 missing/bad token,
404 unknown run or entry, 409 a command the run's state does not allow (``detail.state``
names it), 422 a body that does not validate (the field named), 503 a service not running.
"""

import asyncio
import hmac
import json
import logging
import time
from collections.abc import AsyncIterator, Awaitable, Callable
from importlib import resources
from typing import Annotated, Any

from fastapi import Depends, FastAPI, Header, HTTPException, Path, Query, Request, Response
from fastapi.responses import HTMLResponse
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
from pydantic import BaseModel, ValidationError, create_model
from sse_starlette.sse import EventSourceResponse
from starlette.routing import Match

from schemas.base import Wire
from schemas.memory import EntryEdit, MemoryChange, MemoryChanged, MemoryList, MemoryUndo
from schemas.run import (
    EpisodeList,
    Feedback,
    Plan,
    PlanConfirm,
    RuleList,
    RunAbort,
    RunCreate,
    RunList,
    RunPublic,
)
from services.gateway.cluster import ClusterClient
from services.gateway.config import GatewaySettings
from services.gateway.hub import EventHub
from services.gateway.notify import Notification
from services.gateway.phone import (
    DeliveryLog,
    Operator,
    OperatorReply,
    TelegramUpdate,
    WebhookMessage,
)
from services.gateway.signing import verify

__all__ = ["create_app"]

log = logging.getLogger("z2s.gateway")

RUN_ID = Annotated[str, Path(pattern=r"^[A-Za-z0-9_.-]{1,100}$", description="a run id")]
ENTRY_ID = Annotated[str, Path(pattern=r"^[A-Za-z0-9_.-]{1,100}$", description="a memory id")]


def _body_of(model: type[BaseModel], name: str) -> type[BaseModel]:
    """The REST body of an RPC request: the same fields, minus ``run_id`` (it is in the path)."""
    fields: dict[str, Any] = {
        n: (f.annotation, f) for n, f in model.model_fields.items() if n != "run_id"
    }
    return create_model(name, __base__=Wire, __doc__=model.__doc__, **fields)


ConfirmBody = _body_of(PlanConfirm, "ConfirmBody")
FeedbackBody = _body_of(Feedback, "FeedbackBody")
AbortBody = _body_of(RunAbort, "AbortBody")


class Health(Wire):
    status: str
    bus: str


PROBLEM_SCHEMA = {"type": "object", "properties": {"detail": {}}, "required": ["detail"]}


def _responses(*codes: int) -> dict[int | str, dict[str, Any]]:
    text = {
        400: "the body is not JSON",
        401: "missing or wrong bearer token",
        403: "the sender is not an allowed operator",
        404: "unknown run or memory entry",
        409: "illegal in the run's state (detail.state), or a delivery already applied",
        422: "the request does not validate (the field is named)",
        503: "a service the command needs is not running or did not answer",
    }
    return {
        c: {"description": text[c], "content": {"application/json": {"schema": PROBLEM_SCHEMA}}}
        for c in codes
    }


COMMON = _responses(400, 401, 422, 503)
ON_RUN = _responses(400, 401, 404, 409, 422, 503)


def _inline(schema: dict[str, Any]) -> dict[str, Any]:
    """A JSON schema with its ``$defs`` references inlined (for a hand-documented body)."""
    defs = schema.pop("$defs", {})

    def walk(node: Any) -> Any:
        if isinstance(node, dict):
            ref = node.get("$ref", "")
            if ref.startswith("#/$defs/"):
                return walk(defs[ref.removeprefix("#/$defs/")])
            return {k: walk(v) for k, v in node.items()}
        if isinstance(node, list):
            return [walk(v) for v in node]
        return node

    return dict(walk(schema))


def _raw_body(model: type[BaseModel]) -> dict[str, Any]:
    """OpenAPI for a JSON body the handler reads raw (to check a signature over its bytes
    before parsing it), documented as ``model``."""
    schema = _inline(model.model_json_schema())
    return {"requestBody": {"required": True, "content": {"application/json": {"schema": schema}}}}


def _allow_header_fix(app: FastAPI) -> None:
    """A 405's ``Allow`` lists every method the path supports (Starlette names only the first
    route that matched the path)."""

    @app.middleware("http")
    async def allow(
        request: Request, call_next: Callable[[Request], Awaitable[Response]]
    ) -> Response:
        response = await call_next(request)
        if response.status_code == 405:
            methods: set[str] = set()
            scope = {**request.scope, "method": "GET"}
            for route in app.router.routes:
                match, _ = route.matches(scope)
                if match is not Match.NONE and getattr(route, "methods", None):
                    methods |= set(route.methods)  # type: ignore[attr-defined]
            response.headers["Allow"] = ", ".join(sorted(methods))
        return response


def create_app(
    settings: GatewaySettings,
    cluster: ClusterClient,
    hub: EventHub,
    deliveries: DeliveryLog,
    head_jpeg: Callable[[], Awaitable[bytes | None]],
) -> FastAPI:
    app = FastAPI(
        title="Zero2Skill gateway",
        version="1.0",
        description=__doc__,
    )
    _allow_header_fix(app)
    bearer = HTTPBearer(auto_error=False)
    tokens = settings.token_values()
    operator = Operator(cluster)

    def authorized(
        cred: Annotated[HTTPAuthorizationCredentials | None, Depends(bearer)],
    ) -> None:
        given = cred.credentials if cred is not None else ""
        if not any(hmac.compare_digest(given.encode(), t.encode()) for t in tokens):
            raise HTTPException(
                401,
                detail="a valid bearer token is required",
                headers={"WWW-Authenticate": "Bearer"},
            )

    auth = [Depends(authorized)]

    # --- health and page -----------------------------------------------------------------
    @app.get("/health", response_model=Health, tags=["health"])
    async def health() -> Health:
        return Health(status="ok", bus=cluster.bus.state.value)

    @app.get("/", response_class=HTMLResponse, include_in_schema=False)
    async def page() -> HTMLResponse:
        text = resources.files("services.gateway").joinpath("page.html").read_text("utf-8")
        return HTMLResponse(text)

    # --- runs ----------------------------------------------------------------------------
    @app.post(
        "/runs", response_model=RunPublic, status_code=201, dependencies=auth, responses=ON_RUN
    )
    async def start_run(create: RunCreate) -> RunPublic:
        """Start a run (one per cell at a time: 409 while another is live)."""
        return await cluster.start(create)

    @app.get("/runs", response_model=RunList, dependencies=auth, responses=COMMON)
    async def list_runs() -> RunList:
        return await cluster.runs()

    @app.get("/runs/{run_id}", response_model=RunPublic, dependencies=auth, responses=ON_RUN)
    async def get_run(run_id: RUN_ID) -> RunPublic:
        return await cluster.status(run_id)

    @app.get("/runs/{run_id}/plan", response_model=Plan, dependencies=auth, responses=ON_RUN)
    async def get_plan(run_id: RUN_ID) -> Plan:
        run = await cluster.status(run_id)
        if run.plan is None:
            raise HTTPException(409, detail={"message": "no plan yet", "state": run.state.value})
        return run.plan

    @app.post(
        "/runs/{run_id}/confirm", response_model=RunPublic, dependencies=auth, responses=ON_RUN
    )
    async def confirm(run_id: RUN_ID, body: ConfirmBody | None = None) -> RunPublic:  # type: ignore[valid-type]
        """Confirm the proposed plan, or send an edited plan that replaces it."""
        fields: dict[str, Any] = body.model_dump(exclude_unset=True) if body is not None else {}
        return await cluster.confirm(PlanConfirm(run_id=run_id, **fields))

    @app.post(
        "/runs/{run_id}/feedback", response_model=RunPublic, dependencies=auth, responses=ON_RUN
    )
    async def feedback(run_id: RUN_ID, body: FeedbackBody) -> RunPublic:  # type: ignore[valid-type]
        """Answer the run's ALERT. ``state`` stays AWAIT_FEEDBACK when the sentence was not
        understood (``message`` says why); otherwise the phase resumes."""
        fields: dict[str, Any] = body.model_dump()  # type: ignore[attr-defined]
        return await cluster.feedback(Feedback(run_id=run_id, **fields))

    @app.post("/runs/{run_id}/pause", response_model=RunPublic, dependencies=auth, responses=ON_RUN)
    async def pause(run_id: RUN_ID) -> RunPublic:
        return await cluster.pause(run_id)

    @app.post(
        "/runs/{run_id}/resume", response_model=RunPublic, dependencies=auth, responses=ON_RUN
    )
    async def resume(run_id: RUN_ID) -> RunPublic:
        return await cluster.resume(run_id)

    @app.post("/runs/{run_id}/abort", response_model=RunPublic, dependencies=auth, responses=ON_RUN)
    async def abort(run_id: RUN_ID, body: AbortBody | None = None) -> RunPublic:  # type: ignore[valid-type]
        fields: dict[str, Any] = body.model_dump(exclude_unset=True) if body is not None else {}
        return await cluster.abort(RunAbort(run_id=run_id, **fields))

    @app.get(
        "/runs/{run_id}/episodes", response_model=EpisodeList, dependencies=auth, responses=ON_RUN
    )
    async def episodes(run_id: RUN_ID) -> EpisodeList:
        """Every collection attempt with its execution and outcome labels and its rating."""
        return await cluster.episodes(run_id)

    @app.get("/runs/{run_id}/rules", response_model=RuleList, dependencies=auth, responses=ON_RUN)
    async def rules(run_id: RUN_ID) -> RuleList:
        """What each Corrective Memory rule did in the run: how often it fired, the phase's
        success before and with it, the ALERT it answered and whether that came back."""
        return await cluster.rules(run_id)

    @app.get(
        "/runs/{run_id}/alert.jpg",
        response_class=Response,
        dependencies=auth,
        responses={200: {"content": {"image/jpeg": {}}}, **ON_RUN},
    )
    async def alert_image(run_id: RUN_ID) -> Response:
        """The head camera at the run's latest ALERT (or now, while an ALERT waits)."""
        image = hub.alert_images.get(run_id)
        if image is None:
            run = await cluster.status(run_id)
            if run.alert is None:
                raise HTTPException(404, detail=f"run {run_id} has no ALERT image")
            image = await head_jpeg()
            if image is None:
                raise HTTPException(503, detail="the head camera published nothing")
        return Response(image, media_type="image/jpeg")

    @app.get(
        "/runs/{run_id}/report",
        response_class=HTMLResponse,
        dependencies=auth,
        responses={200: {"content": {"text/html": {}}}, **ON_RUN},
    )
    async def run_report(run_id: RUN_ID) -> HTMLResponse:
        """The run's HTML report: summary, episode table, recording-quality plots."""
        return HTMLResponse((await cluster.report(run_id)).html)

    @app.get(
        "/report",
        response_class=HTMLResponse,
        dependencies=auth,
        responses={200: {"content": {"text/html": {}}}, **COMMON},
    )
    async def all_report() -> HTMLResponse:
        return HTMLResponse((await cluster.report(None)).html)

    # --- Corrective Memory ---------------------------------------------------------------
    @app.get("/memory", response_model=MemoryList, dependencies=auth, responses=COMMON)
    async def memory(include_inactive: Annotated[bool, Query()] = True) -> MemoryList:
        return await cluster.memory(include_inactive)

    async def _edit(entry_id: str, active: bool) -> MemoryChanged:
        return await cluster.memory_change(
            MemoryChange(edits=[EntryEdit(id=entry_id, active=active)])
        )

    @app.post(
        "/memory/{entry_id}/deactivate",
        response_model=MemoryChanged,
        dependencies=auth,
        responses=ON_RUN,
    )
    async def deactivate(entry_id: ENTRY_ID) -> MemoryChanged:
        """Keep the entry in the file but stop applying it."""
        return await _edit(entry_id, False)

    @app.post(
        "/memory/{entry_id}/activate",
        response_model=MemoryChanged,
        dependencies=auth,
        responses=ON_RUN,
    )
    async def activate(entry_id: ENTRY_ID) -> MemoryChanged:
        return await _edit(entry_id, True)

    @app.delete(
        "/memory/{entry_id}", response_model=MemoryChanged, dependencies=auth, responses=ON_RUN
    )
    async def delete_entry(entry_id: ENTRY_ID) -> MemoryChanged:
        return await cluster.memory_change(MemoryChange(delete=[entry_id]))

    @app.post(
        "/memory/changes/undo", response_model=MemoryChanged, dependencies=auth, responses=ON_RUN
    )
    async def undo(body: MemoryUndo | None = None) -> MemoryChanged:
        """Revert the latest Corrective Memory change not yet undone (or ``change_id``): what
        it added is removed, what it replaced or deactivated applies again. 404 when nothing
        is left to undo, 409 when a later change touched the same entries. ``text`` says what
        was undone. (Replying "undo" to the run on any channel does the same.)"""
        return await cluster.memory_undo(body or MemoryUndo())

    # --- live events ---------------------------------------------------------------------
    @app.get(
        "/events",
        dependencies=auth,
        responses={200: {"content": {"text/event-stream": {}}}, **COMMON},
    )
    async def events(
        request: Request,
        run_id: Annotated[str | None, Query(max_length=100)] = None,
    ) -> EventSourceResponse:
        """Server-sent events: one ``run`` event per RunEvent (phase changes, verdicts,
        episodes, alerts, feedback, the summary), optionally of one run only."""

        async def stream() -> AsyncIterator[dict[str, str]]:
            async with hub.stream() as q:
                while not await request.is_disconnected():
                    try:
                        ev = await asyncio.wait_for(q.get(), 15.0)
                    except TimeoutError:
                        yield {"event": "ping", "data": str(time.time())}
                        continue
                    if run_id is None or ev.run_id == run_id:
                        yield {"event": "run", "data": ev.model_dump_json(exclude_none=True)}

        return EventSourceResponse(stream())

    # --- phone webhooks ------------------------------------------------------------------
    def _reply_to_chat(chat_id: int, text: str, run_id: str) -> None:
        hub.notify(Notification(kind="reply", run_id=run_id, title="", text=text, chat_id=chat_id))

    @app.post(
        "/webhooks/telegram",
        response_model=OperatorReply,
        tags=["phone"],
        responses=_responses(401, 503),
        openapi_extra=_raw_body(TelegramUpdate),
    )
    async def telegram(
        request: Request,
        secret: Annotated[str | None, Header(alias="X-Telegram-Bot-Api-Secret-Token")] = None,
    ) -> OperatorReply:
        """Telegram Bot API updates (setWebhook with ``secret_token``)."""
        want = settings.telegram_secret_token
        if want is None or not hmac.compare_digest(
            (secret or "").encode(), want.get_secret_value().encode()
        ):
            raise HTTPException(401, detail="missing or wrong X-Telegram-Bot-Api-Secret-Token")
        raw = await request.body()
        # past the secret, the sender is Telegram: any answer but 200 makes it deliver the
        # same update again and again, so what is not for the cell is answered "ignored"
        try:
            update = TelegramUpdate.model_validate_json(raw)
        except ValidationError as exc:
            log.warning("telegram update not understood, ignored: %s", _errors(exc))
            return OperatorReply(status="ignored", reply="not an update the cell reads")
        msg = update.message or update.edited_message
        if msg is None or not msg.text:
            return OperatorReply(status="ignored", reply="not a text message")
        if msg.chat.id not in settings.telegram_allowed_chats:
            log.warning(
                "telegram message from chat %d (not an allowed operator) ignored", msg.chat.id
            )
            return OperatorReply(
                status="ignored", reply=f"chat {msg.chat.id} is not an allowed operator"
            )
        out = await operator.deliver(deliveries, f"telegram:{update.update_id}", msg.text)
        if out.status == "applied":
            _reply_to_chat(msg.chat.id, out.reply, out.run.run_id if out.run else "")
        return out

    @app.post(
        "/webhooks/generic",
        response_model=OperatorReply,
        tags=["phone"],
        responses=_responses(400, 401, 403, 409, 422, 503),
        openapi_extra=_raw_body(WebhookMessage),
    )
    async def generic(
        request: Request,
        timestamp: Annotated[str | None, Header(alias="X-Z2S-Timestamp")] = None,
        signature: Annotated[str | None, Header(alias="X-Z2S-Signature")] = None,
    ) -> OperatorReply:
        """A JSON message signed with HMAC-SHA256 over ``timestamp + "." + body``."""
        key = settings.webhook_secret
        raw = await request.body()
        if key is None or timestamp is None or signature is None:
            raise HTTPException(401, detail="X-Z2S-Timestamp and X-Z2S-Signature are required")
        try:
            age = abs(time.time() - float(timestamp))
        except ValueError as exc:
            raise HTTPException(401, detail="X-Z2S-Timestamp is not a unix time") from exc
        if age > settings.webhook_window_s:
            raise HTTPException(
                401, detail=f"timestamp outside the {settings.webhook_window_s:.0f} s window"
            )
        if not verify(key.get_secret_value(), timestamp, raw, signature):
            raise HTTPException(401, detail="bad signature")
        try:
            msg = WebhookMessage.model_validate_json(raw)
        except ValidationError as exc:
            raise HTTPException(422, detail=_errors(exc)) from exc
        if msg.sender not in settings.webhook_allowed_senders:
            raise HTTPException(403, detail=f"sender {msg.sender!r} is not an allowed operator")
        out = await operator.deliver(deliveries, f"generic:{msg.delivery_id}", msg.text, msg.run_id)
        if out.status == "duplicate":
            raise HTTPException(409, detail=f"delivery {msg.delivery_id} was already applied")
        return out

    return app


def _errors(exc: ValidationError) -> list[dict[str, Any]]:
    errors: list[dict[str, Any]] = json.loads(exc.json(include_url=False, include_context=False))
    return errors
