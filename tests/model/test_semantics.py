# SPDX-License-Identifier: MIT
"""Hand-checked semantics of docs/semantics.md, each with values worked out by hand."""
import numpy as np
import pytest
from blobtrack.model import Config, connectivity_mask, derive, raw_regions, run_frame


def img(rows):
    return np.array([[int(c) for c in r] for r in rows], dtype=np.uint8)


def test_closing_joins_one_pixel_gap_but_gap_pixel_never_counts():
    regions = raw_regions(img(["90900"]), threshold=5)
    assert len(regions) == 1
    r = regions[0]
    assert r["count"] == 2 and r["sum_x"] == 0 + 2 and r["min_x"] == 0 and r["max_x"] == 2


def test_closing_does_not_wrap_across_rows():
    c = connectivity_mask(img(["009", "900"]) >= 5)
    assert not c[0, 0] and not c[1, 2]


def test_two_pixel_gap_separates():
    assert len(raw_regions(img(["9009"]), 5)) == 2


def test_closing_is_horizontal_only():
    assert len(raw_regions(img(["9", "0", "9"]), 5)) == 2


def test_diagonal_pixels_are_eight_connected():
    assert len(raw_regions(img(["90", "09"]), 5)) == 1


def test_closed_pixels_connect_diagonally():
    # row 0: 9 0 9 -> the middle pixel is closed; row 1 touches it only diagonally through that pixel
    regions = raw_regions(img(["90900", "00000"]), 5)
    assert len(regions) == 1
    regions = raw_regions(img(["9090", "0000", "0009"]), 5)
    assert len(regions) == 2


def test_all_raw_features_by_hand():
    # pixels (x,y,I): (1,0,7) (2,0,8) (1,1,9), threshold 5
    r = raw_regions(img(["0780", "0900"]), 5, "offset")[0]
    assert r == {
        "count": 3, "min_x": 1, "max_x": 2, "min_y": 0, "max_y": 1,
        "sum_x": 4, "sum_y": 1, "sum_xx": 6, "sum_yy": 1, "sum_xy": 1,
        "sum_w": 2 + 3 + 4, "sum_wx": 2 * 1 + 3 * 2 + 4 * 1, "sum_wy": 4,
        "min_xpy": 1, "max_xpy": 2, "min_xmy": 0, "max_xmy": 2,
    }
    assert raw_regions(img(["0780", "0900"]), 5, "value")[0]["sum_w"] == 24


def test_filter_count_and_roi():
    image = img(["9900000009", "9900000000", "0000000000", "0000009990"])
    cfg = Config(threshold=5, min_count=2, max_count=3)
    res = run_frame(image, cfg)
    assert [r["count"] for r in res.regions] == [3] and res.dropped == 2
    res = run_frame(image, Config(threshold=5, roi=(8, 0, 9, 0)))
    assert [r["count"] for r in res.regions] == [1] and res.dropped == 2
    # touching the ROI with the bounding box is enough
    res = run_frame(image, Config(threshold=5, roi=(1, 1, 1, 1)))
    assert [r["count"] for r in res.regions] == [4]


@pytest.mark.parametrize("kwargs", [{"threshold": 256}, {"threshold": -1}, {"weight": "x"},
                                    {"min_count": 5, "max_count": 4}, {"roi": (3, 0, 2, 0)}, {"roi": (-1, 0, 2, 2)}])
def test_bad_config_is_rejected(kwargs):
    with pytest.raises(ValueError):
        Config(**kwargs)


def test_derived_features_of_a_rotated_bar():
    image = np.zeros((20, 20), np.uint8)
    for i in range(10):
        image[5 + i, 5 + i] = 200
    r = raw_regions(image, 100)[0]
    d = derive(r)
    assert d.cog == pytest.approx((9.5, 9.5))
    assert d.angle == pytest.approx(np.pi / 4)
    assert d.eigenvalues[1] == pytest.approx(0.0, abs=1e-9)
    assert d.cov[0] == pytest.approx(np.var(np.arange(10), ddof=1))
    # octagon of a diagonal line degenerates to the line itself: zero area
    assert d.octagon_area == pytest.approx(0.0, abs=1e-9)


def test_octagon_of_a_square_is_the_square():
    image = np.zeros((10, 10), np.uint8)
    image[2:6, 3:7] = 50
    d = derive(raw_regions(image, 10)[0])
    assert d.octagon_area == pytest.approx(9.0)
    assert sorted(d.octagon) == sorted([(3.0, 2.0), (6.0, 2.0), (6.0, 5.0), (3.0, 5.0)])


def test_octagon_of_a_diamond_cuts_the_corners():
    image = np.zeros((9, 9), np.uint8)
    for y in range(9):
        for x in range(9):
            if abs(x - 4) + abs(y - 4) <= 4:
                image[y, x] = 50
    d = derive(raw_regions(image, 10)[0])
    assert len(d.octagon) == 4 and d.octagon_area == pytest.approx(32.0)
    assert d.aspect_ratio == pytest.approx(1.0)
