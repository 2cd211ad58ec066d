"""Refusing a reading whose numbers lie beyond their bounds, never clipping them.

The bounds themselves live on the schema fields (:mod:`schemas.memory`: a depth offset and a
nudge within the workspace guard, a retry limit within 1..20, ...); here a pydantic bound error,
raised while a backend builds its reading, becomes the operator's message ("Refused: depth
offset 0.080 m exceeds |offset| <= 0.05 m."). Any other validation error is not a refusal and is
left to the caller.
"""

from __future__ import annotations

from pydantic import ValidationError

from schemas.memory import Correction, CorrectionKind

__all__ = ["check_bounds", "refusal"]

_BOUND_ERRORS = frozenset({"less_than_equal", "greater_than_equal", "less_than", "greater_than"})


# how a bounded field's refusal reads, by field name (the rest: the pydantic message)
_SAID = {
    "offset_m": "Refused: depth offset {value:.3f} m exceeds |offset| <= {limit} m.",
    "dx_m": "Refused: a nudge of {value:.3f} m exceeds |nudge| <= {limit} m.",
    "dy_m": "Refused: a nudge of {value:.3f} m exceeds |nudge| <= {limit} m.",
}


def refusal(exc: ValidationError) -> Correction | None:
    """The refusal of a reading with a number beyond its field's bound; None when the error is
    of another kind."""
    for err in exc.errors():
        if err["type"] not in _BOUND_ERRORS:
            continue
        field = str(err["loc"][-1])
        (bound,) = err.get("ctx", {}).values()
        value, limit = float(err["input"]), abs(float(bound))
        said = _SAID.get(field, f"Refused: {field} {{value:g}} is out of range ({err['msg']}).")
        return Correction(
            kind=CorrectionKind.not_understood, message=said.format(value=value, limit=limit)
        )
    return None


def check_bounds(c: Correction) -> Correction:
    """``c`` as it is, or its refusal when a number in it is beyond its bound: a reading built
    without validation (``model_copy``, assignment) is checked against the schema once more."""
    try:
        Correction.model_validate(c.model_dump())
    except ValidationError as exc:
        refused = refusal(exc)
        if refused is None:
            raise
        return refused
    return c
