"""Verification: a prompt (rendered from a criterion) and fresh images in, a verdict out.

Verdicts follow the report: the model must answer YES or NO first; YES passes; NO fails; a reply
without a parseable verdict, a timeout, a dropped connection or an HTTP error is UNKNOWN, which
never passes and labels the episode unknown rather than failed (``infrastructure_error``).
"""

from __future__ import annotations

from enum import StrEnum

from pydantic import Field

from schemas.base import Wire
from schemas.criteria import Criterion
from schemas.sim import GroundTruth

__all__ = ["Verdict", "VerdictValue", "VerifyRequest"]


class VerdictValue(StrEnum):
    yes = "YES"
    no = "NO"
    unknown = "UNKNOWN"


class VerifyRequest(Wire):
    criterion: Criterion
    prompt: str | None = None  # overrides the prompt rendered from the criterion (re-judging)
    cameras: list[str] = Field(default_factory=lambda: ["head", "left_wrist", "right_wrist"])
    seed: int = 0  # makes the embedded judge's camera ambiguity reproducible
    fresh_timeout_s: float = Field(default=5.0, gt=0)
    # offline re-judging: stored final observations instead of fresh captures
    images_png_b64: dict[str, str] | None = None
    ground_truth: GroundTruth | None = None  # the sim's stored scene state (embedded judge)


class Verdict(Wire):
    verdict: VerdictValue
    justification: str
    prompt: str
    raw_reply: str = ""
    infrastructure_error: bool = False
    backend: str = ""
    latency_s: float = 0.0

    @property
    def passed(self) -> bool:
        return self.verdict is VerdictValue.yes
