"""Data model (frames, sequences), native storage and loaders for real data."""

from ragnnarok.data.errors import DataError
from ragnnarok.data.sequence import (
    DetectionLabel,
    Frame,
    RadarFrame,
    RadarStream,
    Ragged,
    Sequence,
    SequenceMeta,
)

__all__ = [
    "DataError",
    "DetectionLabel",
    "Frame",
    "RadarFrame",
    "RadarStream",
    "Ragged",
    "Sequence",
    "SequenceMeta",
]
