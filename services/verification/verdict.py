"""The report's verdict rules: the reply must begin with YES or NO; anything else is UNKNOWN.

Leading markdown, quotes and whitespace are ignored ("**Yes.** The ..." is YES); a reply that
hedges ("Maybe", "I cannot tell") or is empty is UNKNOWN and never passes.
"""

from __future__ import annotations

import re

from schemas.verification import VerdictValue

__all__ = ["PREAMBLE", "parse_verdict"]

PREAMBLE = (
    "The images come from cameras on a robot: a head camera looking down at the table and one "
    "camera on each arm's wrist. Answer briefly."
)

_LEAD = re.compile(r"^[\s*_`\"'>#\-\[(]*(yes|no)\b[\s*_`\"'\].):,;!-]*", re.IGNORECASE)


def parse_verdict(reply: str) -> tuple[VerdictValue, str]:
    """(verdict, justification) of a model reply."""
    text = reply.strip()
    m = _LEAD.match(text)
    if not m:
        return VerdictValue.unknown, text[:300] or "empty reply"
    verdict = VerdictValue.yes if m.group(1).lower() == "yes" else VerdictValue.no
    rest = text[m.end() :].strip().strip("*").strip()
    return verdict, rest[:300]
