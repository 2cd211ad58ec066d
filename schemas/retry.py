"""The retry limit N: how many verified attempts a phase gets before its ALERT.

The one home of its bounds and default. A run asks for one (``RunCreate.retry_limit``), a
Corrective Memory rule may set another (``RetryLimit.limit``), a parser refuses a number outside
these bounds, and the run's record starts from the run's own.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field

__all__ = ["RETRY_LIMIT_DEFAULT", "RETRY_LIMIT_MAX", "RETRY_LIMIT_MIN", "RetryCount"]

RETRY_LIMIT_MIN = 1  # one attempt, then the ALERT
RETRY_LIMIT_MAX = 20
RETRY_LIMIT_DEFAULT = 3  # the report's N

RetryCount = Annotated[int, Field(ge=RETRY_LIMIT_MIN, le=RETRY_LIMIT_MAX)]
