# SPDX-License-Identifier: MIT
"""The C library's region post-processing (ps_baremetal/lib) against numpy on the regions' pixels."""
import math
from fractions import Fraction

import numpy as np
import pytest
from blobtrack.board import clib
from blobtrack.images import ADVERSARIAL, adversarial, random_objects
from blobtrack.model import RAW_FEATURES, connectivity_mask, foreground
from blobtrack.model.derived import bounding_octagon
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import ndimage


def regions_with_pixels(img, threshold):
    """(raw features, xs, ys, weights) of every region, labelled here with scipy (not by the C code)."""
    fg = foreground(img, threshold)
    labels, n = ndimage.label(connectivity_mask(fg), structure=np.ones((3, 3), bool))
    for lab in range(1, n + 1):
        ys, xs = np.nonzero((labels == lab) & fg)
        if xs.size == 0:
            continue
        xs, ys = xs.astype(np.int64), ys.astype(np.int64)
        w = img[ys, xs].astype(np.int64)
        raw = {"count": xs.size, "min_x": xs.min(), "max_x": xs.max(), "min_y": ys.min(), "max_y": ys.max(),
               "sum_x": xs.sum(), "sum_y": ys.sum(), "sum_xx": (xs * xs).sum(), "sum_yy": (ys * ys).sum(),
               "sum_xy": (xs * ys).sum(), "sum_w": w.sum(), "sum_wx": (w * xs).sum(), "sum_wy": (w * ys).sum(),
               "min_xpy": (xs + ys).min(), "max_xpy": (xs + ys).max(), "min_xmy": (xs - ys).min(),
               "max_xmy": (xs - ys).max()}
        yield {k: int(v) for k, v in raw.items()}, xs, ys, w


def check_against_numpy(raw, xs, ys, w):
    d = clib.derive(raw)
    assert d["cog_x"] == pytest.approx(xs.mean(), rel=1e-12, abs=1e-12)
    assert d["cog_y"] == pytest.approx(ys.mean(), rel=1e-12, abs=1e-12)
    if w.sum() > 0:
        assert d["wcog_x"] == pytest.approx(np.average(xs, weights=w), rel=1e-12)
        assert d["wcog_y"] == pytest.approx(np.average(ys, weights=w), rel=1e-12)
    if xs.size > 1:
        cov = np.cov(np.vstack([xs, ys]).astype(float), ddof=1)
        scale = max(1.0, abs(cov).max())
        assert d["cxx"] == pytest.approx(cov[0, 0], abs=1e-9 * scale)
        assert d["cyy"] == pytest.approx(cov[1, 1], abs=1e-9 * scale)
        assert d["cxy"] == pytest.approx(cov[0, 1], abs=1e-9 * scale)
        ev = np.linalg.eigvalsh(cov)
        assert d["l1"] == pytest.approx(ev[1], abs=1e-9 * scale) and d["l2"] == pytest.approx(max(ev[0], 0), abs=1e-9 * scale)
        if ev[1] - ev[0] > 1e-6 * scale:  # the axis is defined: it is the major eigenvector's direction
            _, vecs = np.linalg.eigh(cov)
            vx, vy = vecs[:, 1]
            assert math.cos(2 * (d["angle"] - math.atan2(vy, vx))) == pytest.approx(1.0, abs=1e-9)
    bw, bh = raw["max_x"] - raw["min_x"] + 1, raw["max_y"] - raw["min_y"] + 1
    assert d["density"] == pytest.approx(xs.size / (bw * bh))
    # pixel centres inside the octagon, counted by numpy over the bounding box
    gy, gx = np.mgrid[raw["min_y"]:raw["max_y"] + 1, raw["min_x"]:raw["max_x"] + 1]
    inside = ((gx + gy >= raw["min_xpy"]) & (gx + gy <= raw["max_xpy"]) & (gx - gy >= raw["min_xmy"])
              & (gx - gy <= raw["max_xmy"]))
    assert d["octagon_pixels"] == inside.sum()
    assert 0 < d["solidity"] <= 1 and 0 < d["density"] <= 1
    # the octagon's vertices equal those of the golden model's own (Python) clipping
    want = bounding_octagon(raw)
    assert len(d["octagon"]) == len(want)
    assert np.allclose(d["octagon"], want, atol=1e-9)
    return d


@pytest.mark.parametrize("name", sorted(ADVERSARIAL))
def test_adversarial_regions(name):
    img = adversarial(name).image
    n = 0
    for raw, xs, ys, w in regions_with_pixels(img, 100):
        check_against_numpy(raw, xs, ys, w)
        n += 1
    assert n > 0 or not foreground(img, 100).any()


def test_random_objects_1023x1024():
    img = random_objects(7).image
    n = 0
    for raw, xs, ys, w in regions_with_pixels(img, 40):
        check_against_numpy(raw, xs, ys, w)
        n += 1
    assert n > 10


def _raw_of(points, weights=None):
    xs = np.array([p[0] for p in points], np.int64)
    ys = np.array([p[1] for p in points], np.int64)
    w = np.array(weights if weights is not None else [100] * len(points), np.int64)
    img = np.zeros((ys.max() + 1, xs.max() + 1), np.uint8)
    img[ys, xs] = w
    (raw, rx, ry, rw), = list(regions_with_pixels(img, 1))
    return raw, rx, ry, rw


@pytest.mark.parametrize("points", [
    [(5, 7)],                                   # one pixel
    [(3, 3), (4, 3)],                           # two pixels
    [(3, 3), (4, 4)],                           # two pixels on a diagonal
    [(x, 9) for x in range(2, 30)],             # a horizontal line
    [(6, y) for y in range(40)],             # a vertical line
    [(10 + i, 2 + i) for i in range(15)],       # a diagonal line
], ids=["pixel", "two", "two-diagonal", "hline", "vline", "diagonal"])
def test_degenerate_regions(points):
    raw, xs, ys, w = _raw_of(points)
    d = check_against_numpy(raw, xs, ys, w)
    if len(points) == 1:
        assert d["cxx"] == d["cyy"] == d["cxy"] == 0 and d["aspect"] == 1 and d["roundness"] == 1
    elif len(points) > 2:
        assert d["l2"] == pytest.approx(0, abs=1e-12) and math.isinf(d["aspect"]) and d["elongation"] == 1


def test_a_full_4096_frame_and_a_small_spot_far_from_the_origin_keep_their_digits():
    n_side = 4096
    s1 = n_side * (n_side - 1) // 2
    s2 = (n_side - 1) * n_side * (2 * n_side - 1) // 6
    full = {"count": n_side * n_side, "min_x": 0, "max_x": n_side - 1, "min_y": 0, "max_y": n_side - 1,
            "sum_x": s1 * n_side, "sum_y": s1 * n_side, "sum_xx": s2 * n_side, "sum_yy": s2 * n_side,
            "sum_xy": s1 * s1, "sum_w": 255 * n_side * n_side, "sum_wx": 255 * s1 * n_side,
            "sum_wy": 255 * s1 * n_side, "min_xpy": 0, "max_xpy": 2 * n_side - 2, "min_xmy": -(n_side - 1),
            "max_xmy": n_side - 1}
    d = clib.derive(full)
    n = full["count"]
    exact = Fraction(n * full["sum_xx"] - full["sum_x"] ** 2, n * (n - 1))
    assert d["cxx"] == pytest.approx(float(exact), rel=1e-14)
    assert d["cxy"] == pytest.approx(0, abs=1e-6) and d["solidity"] == 1 and d["density"] == 1
    # a 3x3 spot at (4093, 4093): the textbook sum_xx/n - mean^2 in double has no digit left
    xs, ys = np.meshgrid(np.arange(4092, 4095), np.arange(4092, 4095))
    raw, rx, ry, rw = _raw_of(list(zip(xs.ravel(), ys.ravel())))
    d = check_against_numpy(raw, rx, ry, rw)
    assert d["cxx"] == pytest.approx(0.75, rel=1e-14)


def test_words_of_the_result_window_decode_to_the_raw_features():
    raw, *_ = _raw_of([(5, 7), (6, 7), (6, 8)])
    raw = dict(raw, min_xmy=-3, max_xmy=-1)
    words = []
    for name in RAW_FEATURES:
        v = raw[name] & (2**64 - 1)
        words += [v & 0xFFFF_FFFF, v >> 32]
    assert clib.from_words(words) == raw


@pytest.mark.parametrize("bad", [{"count": 0}, {"min_x": 9, "max_x": 3}, {"sum_x": 10**9}],
                         ids=["empty", "bbox", "sum-outside-bbox"])
def test_impossible_regions_are_errors(bad):
    raw, *_ = _raw_of([(5, 7), (6, 7)])
    with pytest.raises(ValueError):
        clib.derive(dict(raw, **bad))


@settings(max_examples=300, deadline=None)
@given(count=st.integers(1, 2**64 - 1), lo=st.integers(0, 2**64 - 1), hi=st.integers(0, 2**64 - 1),
       s=st.integers(0, 2**64 - 1))
def test_the_bounding_box_check_does_not_wrap(count, lo, hi, s):
    """count * min_x on 64-bit words from the bus can exceed 2^64: the check compares as Python's
    integers do (a wrapped product once let sum_x = 2^63 pass with count 2^40 and min_x 2^30)."""
    lo, hi = min(lo, hi), max(lo, hi)
    raw, *_ = _raw_of([(5, 7), (6, 7)])
    r = dict(raw, count=count, min_x=lo, max_x=hi, sum_x=s)
    consistent = count * lo <= s <= count * hi
    y_ok = r["count"] * r["min_y"] <= r["sum_y"] <= r["count"] * r["max_y"]
    # the other fields are a two-pixel region's: a changed count or sum_x can make the variance negative
    # (n sum_xx < sum_x^2), which derive rightly calls inconsistent too (exactly here, or within rounding)
    central = count * r["sum_xx"] - s * s
    var_doubtful = count > 1 and central <= 1e-9 * max(count * r["sum_xx"], s * s)
    if consistent and y_ok:
        try:
            clib.derive(r)
        except ValueError as exc:
            assert "inconsistent" not in str(exc) or var_doubtful, (count, lo, hi, s)
    else:
        with pytest.raises(ValueError, match="inconsistent"):
            clib.derive(r)


def test_a_product_beyond_64_bits_is_inconsistent():
    raw, *_ = _raw_of([(5, 7), (6, 7)])
    with pytest.raises(ValueError, match="inconsistent"):  # 2^40 * 2^30 wraps to 0 in 64 bits
        clib.derive(dict(raw, count=2**40, min_x=2**30, max_x=2**31, sum_x=2**63, sum_y=7 * 2**40, min_y=7, max_y=7))
