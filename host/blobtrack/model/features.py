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


def region_key(region: dict) -> tuple[int, ...]:
    """Tuple of all raw features: regions compare as multisets of these keys."""
    return tuple(int(region[name]) for name in RAW_FEATURES)
