"""What other packages may import from the verification service: the success detector's
judgement of a scene under a criterion, in-process."""

from services.verification.judge import judge

__all__ = ["judge"]
