"""``python -m services.recording``: the recording service."""

from services.bus import service_main
from services.recording import service
from services.recording.config import RecordingSettings

raise SystemExit(
    service_main("recording", RecordingSettings, service.RecordingService, service.__doc__)
)
