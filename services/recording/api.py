"""What other packages may import from the recording service: the episode log and its
statistics, offline re-judging, the report's metrics and dataset consolidation."""

from services.recording.consolidate import Selection, consolidate, select, write_dataset
from services.recording.episode import EpisodeRecorder, load_stats
from services.recording.mcap_log import EpisodeLog, read_messages
from services.recording.quality import aggregate, episode_stats
from services.recording.rejudge import final_criterion, rejudge_episode
from services.recording.report import METRICS, render_report

__all__ = [
    "METRICS",
    "EpisodeLog",
    "EpisodeRecorder",
    "Selection",
    "aggregate",
    "consolidate",
    "episode_stats",
    "final_criterion",
    "load_stats",
    "read_messages",
    "rejudge_episode",
    "render_report",
    "select",
    "write_dataset",
]
