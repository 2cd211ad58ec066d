"""What other packages may import from the policy service: training, saving and loading the
keyframe policy from recorded episodes (the policy experiments)."""

from services.policy.model import (
    KeyframePolicy,
    extract_samples,
    load_policy,
    save_policy,
    train,
)

__all__ = ["KeyframePolicy", "extract_samples", "load_policy", "save_policy", "train"]
