# SPDX-License-Identifier: MIT
"""Golden model of the BLOB core (see docs/semantics.md)."""
from .derived import Derived, derive
from .features import FLAG_NAMES, FRAME_FIELDS, RAW_FEATURES, WEIGHT_MODES, region_key
from .golden import Config, FrameResult, connectivity_mask, foreground, raw_regions, run_frame

__all__ = [
           "FLAG_NAMES",
           "FRAME_FIELDS",
           "RAW_FEATURES",
           "WEIGHT_MODES",
           "Config",
           "Derived",
           "FrameResult",
           "connectivity_mask",
           "derive",
           "foreground",
           "raw_regions",
           "region_key",
           "run_frame",
]
