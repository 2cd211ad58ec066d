"""The operator's answer to an ALERT, and "undo" in any state of a run.

A sentence with no structured edits goes through the correction service (which also reads a yes
or no to a reading read back); what it understood is stored in Corrective Memory (a rule) or
kept for the next round (a one-shot fix), and journaled as one ``feedback`` entry; "not
understood" changes nothing and the run keeps waiting. Whether the run's episodes are re-judged
is :func:`services.orchestrator.outcome.rejudges`'s to say.
"""

from __future__ import annotations

from typing import Any

from schemas import endpoints as ep
from schemas.journal import (
    FeedbackApplied,
    HumanTime,
    HumanWork,
    ReadBack,
    ReadBackDeclined,
)
from schemas.memory import (
    AnswerKind,
    ChangeRecord,
    Correction,
    CorrectionKind,
    MemoryChange,
    MemoryUndo,
    PhysicalIntervention,
)
from schemas.rpc import RejectReason
from schemas.run import Feedback, PhaseKind, RunPhase
from services.bus import Bus, Rejected, RpcError, RpcRemoteError
from services.orchestrator.calls import CellCalls
from services.orchestrator.hands import Hands
from services.orchestrator.live import LiveRun, RunEvents
from services.orchestrator.outcome import confirmed_kind, rejudges
from z2s.journal import RunRecord

__all__ = ["FeedbackDesk"]


class FeedbackDesk:
    """Takes the operator's sentences for the live run."""

    def __init__(self, bus: Bus, calls: CellCalls, hands: Hands, events: RunEvents) -> None:
        self.bus = bus
        self.calls = calls
        self.hands = hands
        self.events = events

    async def undo(
        self, req: Feedback, rec: RunRecord, live: LiveRun | None
    ) -> tuple[str, ChangeRecord | None]:
        """ "undo": revert the latest Corrective Memory change (the operator's or anyone's);
        an ALERT waiting stays waiting. Returns what was done and the change it reverted (None:
        nothing could be)."""
        if live is not None:
            model = rec.create.human_time
            duration = req.duration_s if req.duration_s is not None else model.utterance_s
            live.log(HumanTime(what=HumanWork.language, duration_s=duration))
        try:
            changed = await self.bus.call(ep.MEMORY_UNDO, MemoryUndo())
        except RpcRemoteError as exc:
            if exc.reply.reason not in (RejectReason.not_found, RejectReason.conflict):
                raise Rejected(f"could not undo: {exc}") from exc
            message = f"Nothing was undone: {exc.reply.message}."
            self.events.emit(rec, "feedback", f"{req.utterance} -> {message}")
            return message, None
        except RpcError as exc:
            raise Rejected(f"could not undo: {exc}") from exc
        message = changed.text
        if rec.state is RunPhase.await_feedback:
            message += " The ALERT still waits for an answer."
        self.events.emit(rec, "feedback", f"{req.utterance} -> {message}")
        return message, changed.change

    async def answer(
        self, run: LiveRun, phase: PhaseKind, k: int, fb: Feedback
    ) -> tuple[str, ChangeRecord | None]:
        """Journal the operator's answer to the ALERT of ``phase`` of episode ``k``; returns
        what was understood and the memory change it made."""
        rec = run.rec
        model = rec.create.human_time
        duration = fb.duration_s if fb.duration_s is not None else model.utterance_s
        run.log(HumanTime(what=HumanWork.language, duration_s=duration))
        utterance, confirmed_by = fb.utterance, None
        correction: Correction | None = None
        one_shot: list[dict[str, Any]] = []
        rejudge: list[str] = []
        message = "feedback applied; the phase resumes"
        change: ChangeRecord | None = None
        structured = fb.collection_criterion or fb.reset_criterion or fb.physical_reset
        physical = fb.physical_reset
        if not structured:
            pending = rec.read_back
            answer = AnswerKind.other
            if pending is not None:
                answer = await self.calls.answer(pending.message, fb.utterance)
            if pending is not None and answer is AnswerKind.yes:
                # the operator confirmed the reading that was read back: apply it as understood
                correction = pending.model_copy(
                    update={"kind": confirmed_kind(pending), "message": "Confirmed: applied."}
                )
                utterance, confirmed_by = rec.read_back_utterance, fb.utterance
            elif pending is not None and answer is AnswerKind.no:
                run.log(ReadBackDeclined(phase=phase, k=k))
                return "OK, nothing was changed; please say it again in other words.", None
            else:
                correction = await self.calls.parse(rec, phase, fb.utterance)
            message = correction.message
            if correction.kind is CorrectionKind.read_back:
                run.log(ReadBack(phase=phase, k=k, utterance=fb.utterance, correction=correction))
                return message, None
            if correction.kind is CorrectionKind.not_understood:
                return message, None
            if correction.entries or correction.edits:
                try:
                    changed = await self.bus.call(
                        ep.MEMORY_CHANGE,
                        MemoryChange(
                            add=correction.entries,
                            edits=correction.edits,
                            source_utterance=utterance,
                        ),
                    )
                except RpcError as exc:
                    raise Rejected(f"could not store the correction: {exc}") from exc
                # what memory did with it (the rule it replaced, if any), in the memory's words
                change = changed.change
                message = changed.text.removesuffix(".") + " (applies from the next round on)."
                if correction.one_shot:
                    message += f" {correction.message}"
                if rejudges(correction):
                    rejudge = [e.episode_id for e in rec.episodes]
            one_shot = [
                o.model_dump(mode="json")
                for o in correction.one_shot
                if not isinstance(o, PhysicalIntervention)
            ]
            physical = any(isinstance(o, PhysicalIntervention) for o in correction.one_shot)
        if fb.collection_criterion is not None:
            rejudge = [e.episode_id for e in rec.episodes]  # a new criterion: judge them all
        verify_only = False
        if physical:
            await self.hands.restore(rec)
            run.log(HumanTime(what=HumanWork.physical, duration_s=model.physical_intervention_s))
            verify_only = phase is PhaseKind.reset  # the person did the reset: check it
        run.log(
            FeedbackApplied(
                phase=phase,
                k=k,
                utterance=utterance,
                confirmed_by=confirmed_by,
                correction=correction,
                one_shot=one_shot,
                collection_criterion=fb.collection_criterion,
                reset_criterion=fb.reset_criterion,
                rejudge=rejudge,
                verify_only=verify_only,
            )
        )
        self.events.emit(rec, "feedback", f"{fb.utterance} -> {message}", phase=phase.value, k=k)
        return message, change
