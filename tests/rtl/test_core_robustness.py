# SPDX-License-Identifier: MIT
"""Overflow and malformed frames: a status flag, no hang, and the next frame exact."""
import numpy as np
from blobtrack.images import adversarial, salt_pepper
from blobtrack.model import Config, run_frame
from blobtrack.rtl import CameraTiming, CoreSize, run_ghdl

from tests.conftest import assert_same_regions

CFG = Config(threshold=128)


def after(results, images, first_ok):
    """Frames from first_ok on must be exact and unflagged."""
    for img, res in list(zip(images, results))[first_ok:]:
        assert not res.status["overflow"], res.status
        assert_same_regions(res.regions, run_frame(img, CFG).regions, "frame after the bad one")


def test_tiny_label_pool_overflows_then_next_frame_exact():
    noise = salt_pepper(3, 126, 128).image
    good = np.zeros((30, 40), np.uint8)
    good[2:9, 3:12] = 200
    good[15:20, 20:38] = 250  # two regions: few labels even for a pool of 6
    imgs = [noise, good, noise, good]
    res = run_ghdl(imgs, CFG, size=CoreSize(126, 128, labels=6, join_depth=32))
    assert res[0].status["pool_exhausted"] and res[0].status["overflow"]
    assert res[2].status["overflow"]
    for i in (1, 3):
        assert not res[i].status["overflow"]
        assert_same_regions(res[i].regions, run_frame(imgs[i], CFG).regions, f"frame {i}")


def test_tiny_join_queue_overflows_then_next_frame_exact():
    noise = salt_pepper(4, 126, 128).image
    good = adversarial("ladder").image
    imgs = [noise, good]
    res = run_ghdl(imgs, CFG, size=CoreSize(126, 128, labels=128, join_depth=2))
    assert res[0].status["join_overflow"] and res[0].status["overflow"]
    after(res, imgs, 1)


def test_overflowed_frame_never_reports_a_wrong_region_silently():
    noise = salt_pepper(5, 126, 128).image
    res = run_ghdl([noise], CFG, size=CoreSize(126, 128, labels=8))[0]
    want = run_frame(noise, CFG).regions
    assert res.status["overflow"]  # the result differs from the model, and the frame says so
    assert len(res.regions) != len(want) or res.regions != want


def test_truncated_frame_is_flagged_and_next_exact():
    img = salt_pepper(6, 60, 40).image
    good = adversarial("comb").image
    imgs = [img, good]
    res = run_ghdl(imgs, CFG, size=CoreSize(64, 48), commands=["trunc 10 7", "frame"])
    assert res[0].status["truncated"]
    after(res, imgs, 1)


def test_lines_of_unequal_length_are_flagged_and_next_exact():
    img = salt_pepper(7, 61, 40).image
    good = adversarial("spiral").image
    imgs = [img, good]
    res = run_ghdl(imgs, CFG, size=CoreSize(64, 64), commands=["ragged", "frame"])
    assert res[0].status["line_length"]
    after(res, imgs, 1)


def test_frame_valid_without_lines_gives_empty_done_and_next_exact():
    good = adversarial("blocks").image
    imgs = [None, good, None]
    res = run_ghdl(imgs, CFG, size=CoreSize(64, 64), commands=["empty", "frame", "empty"])
    assert res[0].status["no_lines"] and res[0].status["regions"] == 0 and res[0].regions == []
    assert res[2].status["no_lines"]
    assert_same_regions(res[1].regions, run_frame(good, CFG).regions, "frame between empty ones")


def test_frame_larger_than_maximum_is_flagged_and_next_exact():
    big = salt_pepper(8, 90, 70).image
    small = adversarial("u_shapes").image  # 64 x 48
    imgs = [big, small]
    res = run_ghdl(imgs, CFG, size=CoreSize(66, 50))
    assert res[0].status["too_large"]
    # what fits is still labelled exactly: the cropped image's regions
    crop_regions = run_frame(big[:50, :66], CFG).regions
    assert_same_regions(res[0].regions, crop_regions, "cropped big frame")
    after(res, imgs, 1)


def test_no_flag_on_well_formed_frames():
    img = adversarial("staircase").image
    res = run_ghdl([img, img], CFG, timing=CameraTiming(hblank=1, vblank=1))
    for r in res:
        flags = {k: v for k, v in r.status.items() if isinstance(v, bool)}
        assert not any(flags.values()), flags
