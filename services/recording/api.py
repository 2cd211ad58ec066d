"""What other packages may import from the recording service: the episode log and its
statistics, offline re-judging (with an operator's overrides), the report's metrics, dataset
consolidation and the live Foxglove view."""

from services.recording.consolidate import Selection, consolidate, select, write_dataset
from services.recording.episode import EpisodeRecorder, load_stats
from services.recording.live import LiveView
from services.recording.mcap_log import EpisodeLog, read_messages
from services.recording.quality import aggregate, episode_stats
from services.recording.rejudge import final_criterion, override, rejudge_episode
from services.recording.report import METRICS, render_report

__all__ = [
    "METRICS",
    "EpisodeLog",
    "EpisodeRecorder",
    "LiveView",
    "Selection",
    "aggregate",
    "consolidate",
    "episode_stats",
    "final_criterion",
    "load_stats",
    "override",
    "read_messages",
    "rejudge_episode",
    "render_report",
    "select",
    "write_dataset",
]
