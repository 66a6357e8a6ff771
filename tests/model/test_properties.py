# SPDX-License-Identifier: MIT
"""Property tests: translation, splitting and merging laws of the raw features."""
import numpy as np
from blobtrack.model import raw_regions
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from tests.conftest import multiset

images = arrays(np.uint8, st.tuples(st.integers(1, 12), st.integers(1, 14)),
                elements=st.sampled_from([0, 0, 0, 40, 90, 200, 255]))


def shifted(r, dx, dy):
    n = r["count"]
    return {
        "count": n, "min_x": r["min_x"] + dx, "max_x": r["max_x"] + dx, "min_y": r["min_y"] + dy,
        "max_y": r["max_y"] + dy, "sum_x": r["sum_x"] + dx * n, "sum_y": r["sum_y"] + dy * n,
        "sum_xx": r["sum_xx"] + 2 * dx * r["sum_x"] + dx * dx * n,
        "sum_yy": r["sum_yy"] + 2 * dy * r["sum_y"] + dy * dy * n,
        "sum_xy": r["sum_xy"] + dy * r["sum_x"] + dx * r["sum_y"] + dx * dy * n,
        "sum_w": r["sum_w"], "sum_wx": r["sum_wx"] + dx * r["sum_w"], "sum_wy": r["sum_wy"] + dy * r["sum_w"],
        "min_xpy": r["min_xpy"] + dx + dy, "max_xpy": r["max_xpy"] + dx + dy,
        "min_xmy": r["min_xmy"] + dx - dy, "max_xmy": r["max_xmy"] + dx - dy,
    }


@settings(max_examples=150, deadline=None)
@given(images, st.integers(0, 5), st.integers(0, 5), st.integers(1, 255))
def test_translation_shifts_sums_exactly(image, dx, dy, t):
    h, w = image.shape
    big = np.zeros((h + dy + 2, w + dx + 3), np.uint8)
    big[dy:dy + h, dx:dx + w] = image
    base = raw_regions(image, t)
    assert multiset(raw_regions(big, t)) == multiset(shifted(r, dx, dy) for r in base)


@settings(max_examples=100, deadline=None)
@given(images, images, st.integers(1, 255))
def test_images_two_columns_apart_merge_as_a_union(a, b, t):
    h = max(a.shape[0], b.shape[0])
    gap = 2
    big = np.zeros((h, a.shape[1] + gap + b.shape[1]), np.uint8)
    big[:a.shape[0], :a.shape[1]] = a
    big[:b.shape[0], a.shape[1] + gap:] = b
    want = raw_regions(a, t) + [shifted(r, a.shape[1] + gap, 0) for r in raw_regions(b, t)]
    assert multiset(raw_regions(big, t)) == multiset(want)


@settings(max_examples=100, deadline=None)
@given(images, st.integers(1, 255))
def test_frame_sums_equal_foreground_sums_and_regions_split_the_foreground(image, t):
    regions = raw_regions(image, t)
    ys, xs = np.nonzero(image >= t)
    assert sum(r["count"] for r in regions) == xs.size
    assert sum(r["sum_x"] for r in regions) == int(xs.sum())
    assert sum(r["sum_xy"] for r in regions) == int((xs * ys).sum())
    assert sum(r["sum_w"] for r in regions) == int(image[ys, xs].astype(int).sum())


@settings(max_examples=100, deadline=None)
@given(images, st.integers(1, 255))
def test_raising_the_threshold_never_adds_foreground(image, t):
    lo = raw_regions(image, t)
    hi = raw_regions(image, min(255, t + 50))
    assert sum(r["count"] for r in hi) <= sum(r["count"] for r in lo)


@settings(max_examples=80, deadline=None)
@given(images, st.integers(1, 255))
def test_mirroring_left_right_keeps_counts(image, t):
    a = sorted(r["count"] for r in raw_regions(image, t))
    b = sorted(r["count"] for r in raw_regions(image[:, ::-1].copy(), t))
    assert a == b
