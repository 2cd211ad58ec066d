"""What other packages may import from the perception service: the perception pipeline and
its segmenters, in-process."""

from services.perception.pipeline import perception_frame
from services.perception.segmentation import (
    HttpSegmenter,
    Segment,
    SegmentationError,
    VocabularySegmenter,
)

__all__ = [
    "HttpSegmenter",
    "Segment",
    "SegmentationError",
    "VocabularySegmenter",
    "perception_frame",
]
