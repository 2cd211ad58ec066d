"""``python -m services.recording``: the recording service."""

from services.bus import load_settings, run_service
from services.recording.config import RecordingSettings
from services.recording.service import RecordingService

settings = load_settings(RecordingSettings)
raise SystemExit(run_service("recording", lambda bus: RecordingService(bus, settings)))
