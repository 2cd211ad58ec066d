"""What other packages may import from the correction service (the rest is its own).

The embedded parser and the learned reader, for the benchmarks that measure them; the corpus
split they are measured on; the service and its settings, for tests that serve it in-process.
"""

from services.correction.answers import read_answer
from services.correction.config import CorrectionSettings
from services.correction.corpus import split_of
from services.correction.parser import EmbeddedParser, sentence_encoder
from services.correction.reader import LearnedReader
from services.correction.service import CorrectionService

__all__ = [
    "CorrectionService",
    "CorrectionSettings",
    "EmbeddedParser",
    "LearnedReader",
    "read_answer",
    "sentence_encoder",
    "split_of",
]
