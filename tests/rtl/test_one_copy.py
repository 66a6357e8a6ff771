# SPDX-License-Identifier: MIT
"""The one-copy build (bt_core's ONE_COPY_G, bt_merge_deferred): one feature RAM whose two ports the join
side and the merge side share, the merge side's commands waiting in a queue for the clocks the join side
leaves a port free. Held to the same throughput guarantee as the two-copy build: every structured family
exact at 70 % idle clocks (GHDL with every assertion, among them bt_merge_deferred's: no label back in
the pool while a queued command names it, no command for a label in the pool; and the 1023-wide netlist
with its hazard monitor); at full load exact or flagged, never silently wrong, with the queue's
back-pressure at work; and camera frames with stalls exact against the golden model."""
import numpy as np
from blobtrack.model import Config, region_key, run_frame
from blobtrack.rtl import run_ghdl
from blobtrack.rtl.ghdl import CameraTiming, CoreSize, join_bound, labels_bound
from blobtrack.stress import FAMILIES, guarantee_hblank, run_stress

SERVED_AT_FULL_LOAD = ("comb", "bricks", "zigzag", "ladder", "spiral", "text")


def test_one_copy_meets_the_guarantee_with_every_assertion_at_126_wide():
    rows = run_stress(126, 40, ["stacked_combs", "dots_above_bar", "comb", "ladder"], "ghdl",
                      hblank=guarantee_hblank(126), one_copy=True)
    for r in rows:
        assert r["exact"] and not r["flagged"], r
        assert r["labels"] <= labels_bound(126) and r["join"] <= join_bound(126), r


def test_one_copy_at_full_load_is_exact_or_flagged_with_every_assertion():
    rows = run_stress(126, 40, list(FAMILIES), "ghdl", one_copy=True)
    for r in rows:
        assert r["exact"] or r["flagged"], r
        if r["family"] in SERVED_AT_FULL_LOAD:
            assert r["exact"] and not r["flagged"], r
    # the stacks outrun the unit at full load: their commands fill the queue, which holds operations back
    assert any(r["flagged"] for r in rows if r["family"] == "stacked_combs")


def test_one_copy_meets_the_guarantee_on_the_1023_wide_netlist():
    rows = run_stress(1023, 96, list(FAMILIES), "verilator", hblank=guarantee_hblank(1023), one_copy=True)
    for r in rows:
        assert r["labels_size"] == 1007 and r["join_size"] == 511
        assert r["exact"] and not r["flagged"], r
        assert r["labels"] <= labels_bound(1023) and r["join"] <= join_bound(1023), r


def test_one_copy_camera_frames_with_stalls_match_the_golden_model():
    rng = np.random.default_rng(15)
    imgs = []
    for density in (0.3, 0.5, 0.7):
        img = np.where(rng.random((64, 126)) < density, 220, 20).astype(np.uint8)
        imgs.append(img)
    yy, xx = np.mgrid[0:64, 0:126]
    imgs.append(np.where(((xx - 60) / 40.0) ** 2 + ((yy - 30) / 20.0) ** 2 < 1, 200, 10).astype(np.uint8))
    cfg = Config(threshold=100)
    timing = CameraTiming(stall_prob=0.3, seed=7)
    got = run_ghdl(imgs, cfg, timing, size=CoreSize(126, 64, one_copy=True))
    for img, fr in zip(imgs, got):
        want = run_frame(img, cfg)
        assert not fr.status["overflow"]
        assert sorted(map(region_key, fr.regions)) == sorted(map(region_key, want.regions))
