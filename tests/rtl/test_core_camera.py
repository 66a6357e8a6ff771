# SPDX-License-Identifier: MIT
"""The virtual camera's options and the first-pass label map writer."""

from blobtrack.images import adversarial, salt_pepper
from blobtrack.model import Config, connectivity_mask, foreground, run_frame
from blobtrack.rtl import CameraTiming, run_ghdl

from tests.conftest import assert_same_regions
from tests.rtl.conftest import check_exact


def test_repeat_streams_the_list_back_to_back_and_every_copy_is_exact():
    imgs = [adversarial("u_shapes").image, salt_pepper(2, 30, 20).image]
    res = check_exact(imgs, Config(threshold=100), timing=CameraTiming(repeat=3, clock_ns=8))
    assert len(res) == 6


def test_blanking_and_delays_change_timing_not_results():
    img = adversarial("ladder").image
    slow = run_ghdl([img], Config(threshold=10), CameraTiming(hblank=40, vblank=30, dv_delay=5, dv_skip=True))[0]
    fast = run_ghdl([img], Config(threshold=10), CameraTiming())[0]
    assert_same_regions(slow.regions, fast.regions, "ladder")
    assert slow.status["frame_clocks"] > 2 * fast.status["frame_clocks"]


def test_label_map_marks_exactly_the_groups_with_connected_pixels(tmp_path):
    img = salt_pepper(9, 31, 17).image
    cfg = Config(threshold=150)
    run_ghdl([img], cfg, labelmap=tmp_path / "labels.txt")
    rows = [line.split() for line in (tmp_path / "labels.txt").read_text().splitlines()]
    c = connectivity_mask(foreground(img, 150))
    h, w = img.shape
    seen = {}
    for y, g, lab, mask in rows:
        y, g, lab = int(y), int(g), int(lab)
        bits = [mask[2 - i] == "1" for i in range(3)]  # to_string writes bit 2 first
        want = [3 * g + i < w and bool(c[y, 3 * g + i]) for i in range(3)]
        assert bits == want, (y, g)
        assert (lab != 0) == any(want)
        seen[(y, g)] = lab
    assert len(seen) == h * ((w + 2) // 3)
    assert len(run_frame(img, cfg).regions) > 0


def test_disabled_feature_groups_read_zero_and_the_rest_stays_exact():
    from blobtrack.model import RAW_FEATURES
    img = salt_pepper(12, 40, 30).image
    cfg = Config(threshold=120, weight="offset")
    groups = {"cog": ("sum_x", "sum_y"), "weighted": ("sum_w", "sum_wx", "sum_wy"),
              "octagon": ("min_xpy", "max_xpy", "min_xmy", "max_xmy"), "moments": ("sum_xx", "sum_yy", "sum_xy")}
    off = {"weighted": False, "octagon": False}
    res = run_ghdl([img], cfg, features=off)[0]
    disabled = {f for g in off for f in groups[g]}
    want = run_frame(img, cfg).regions
    assert all(r[f] == 0 for r in res.regions for f in disabled)
    keep = [f for f in RAW_FEATURES if f not in disabled]
    assert sorted(tuple(r[f] for f in keep) for r in res.regions) == sorted(tuple(r[f] for f in keep) for r in want)
