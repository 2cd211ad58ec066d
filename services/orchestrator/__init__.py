"""The orchestrator: the run state machine, retry budget, ALERT, journal, human-time accounting."""
