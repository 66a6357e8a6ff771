# SPDX-License-Identifier: MIT
"""Names and order of the raw per-region features, shared by every engine."""
from __future__ import annotations

#: Raw features, exact integers, in the order used by every engine and file format.
RAW_FEATURES: tuple[str, ...] = (
    "count",
    "min_x", "max_x", "min_y", "max_y",
    "sum_x", "sum_y",
    "sum_xx", "sum_yy", "sum_xy",
    "sum_w", "sum_wx", "sum_wy",
    "min_xpy", "max_xpy", "min_xmy", "max_xmy",
)

WEIGHT_MODES: tuple[str, ...] = ("value", "offset")

#: A frame's own status flags, in the bit order of the frame record's flags word (docs/semantics.md).
FLAG_NAMES: tuple[str, ...] = (
    "pool_exhausted", "join_overflow", "too_large", "truncated", "line_length", "no_lines", "merged",
)

#: The per-frame record: every engine's frame status has these keys (docs/semantics.md). The golden
#: model has no queues and no clock, so its occupancy and cycle fields are None.
FRAME_FIELDS: tuple[str, ...] = (
    "width", "height", "regions", "dropped_by_filter", "fifo_dropped", *FLAG_NAMES,
    "max_labels", "max_join_queue", "max_finished_queue", "max_round_robin",
    "cycle_start", "cycle_last_pixel", "cycle_done",
)


def region_key(region: dict) -> tuple[int, ...]:
    """Tuple of all raw features: regions compare as multisets of these keys."""
    return tuple(int(region[name]) for name in RAW_FEATURES)
