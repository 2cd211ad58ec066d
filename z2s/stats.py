"""Statistics the benchmarks and experiments report with."""

from __future__ import annotations

from scipy.stats import binomtest

__all__ = ["wilson"]


def wilson(k: int, n: int) -> tuple[float, float]:
    """The 95 % Wilson score interval of a success rate (k of n trials)."""
    if n == 0:
        return (0.0, 1.0)
    ci = binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    return (float(ci.low), float(ci.high))
