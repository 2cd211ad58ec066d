"""Zero2Skill services: one package per service, each its own process."""
