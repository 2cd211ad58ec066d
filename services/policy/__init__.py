"""A learned visuomotor policy as a collection routine: trained on exported episodes, deployed
with no agent, verifier or memory, or run inside the verified loop (the flywheel)."""
