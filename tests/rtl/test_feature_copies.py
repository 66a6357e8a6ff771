# SPDX-License-Identifier: MIT
"""One or two copies of the feature record (bt_core's ONE_COPY_G). The default build has one
(bt_merge_deferred: the merge side's commands wait in a queue for the clocks in which the join side does
not write port B); the two-copy build gives the join side a RAM of its own. Each is held to its own
throughput guarantee (every structured family exact: the default build at 15 % idle clocks and 10 clocks
a row, the two-copy build, whose merge of a finished child takes a STORE_B first, at 55 %); at full load
both are exact or flagged. The one-copy build's own checks run in GHDL here under
back-pressure (a full load that fills its command queue): no label back in the pool while a queued
command names it, no command for a label in the pool, no command with the queue full."""
import numpy as np
from blobtrack.model import Config, region_key, run_frame
from blobtrack.rtl import run_ghdl
from blobtrack.rtl.ghdl import CameraTiming, CoreSize, join_bound, labels_bound
from blobtrack.verify.stress import FAMILIES, guarantee_hblank, run_stress

SERVED_AT_FULL_LOAD = ("comb", "bricks", "zigzag", "ladder", "spiral", "text")


def test_the_default_build_has_one_copy_and_the_thesis_timing_two():
    assert CoreSize(126, 64).is_one_copy and not CoreSize(126, 64, one_copy=False).is_one_copy
    assert not CoreSize(126, 64, ds_rd_reg=False).is_one_copy
    try:
        CoreSize(126, 64, ds_rd_reg=False, one_copy=True)
    except ValueError as e:
        assert "ds_rd_reg" in str(e)
    else:
        raise AssertionError("one copy with the thesis timing must be refused")


def test_one_copy_at_full_load_is_exact_or_flagged_with_every_assertion():
    rows = run_stress(126, 40, list(FAMILIES), "ghdl")
    for r in rows:
        assert r["exact"] or r["flagged"], r
        if r["family"] in SERVED_AT_FULL_LOAD:
            assert r["exact"] and not r["flagged"], r
    # the stacks outrun the unit at full load: their commands fill the queue, which holds operations back
    assert any(r["flagged"] for r in rows if r["family"] == "stacked_combs")


def test_one_copy_camera_frames_with_stalls_match_the_golden_model():
    rng = np.random.default_rng(15)
    imgs = [np.where(rng.random((64, 126)) < d, 220, 20).astype(np.uint8) for d in (0.3, 0.5, 0.7)]
    yy, xx = np.mgrid[0:64, 0:126]
    imgs.append(np.where(((xx - 60) / 40.0) ** 2 + ((yy - 30) / 20.0) ** 2 < 1, 200, 10).astype(np.uint8))
    cfg = Config(threshold=100)
    got = run_ghdl(imgs, cfg, CameraTiming(stall_prob=0.3, seed=7), size=CoreSize(126, 64))
    for img, fr in zip(imgs, got):
        assert not fr.status["overflow"]
        assert sorted(map(region_key, fr.regions)) == sorted(map(region_key, run_frame(img, cfg).regions))


def test_two_copies_meet_the_guarantee_with_every_assertion_at_126_wide():
    rows = run_stress(126, 40, ["stacked_combs", "dots_above_bar", "comb", "ladder"], "ghdl",
                      hblank=guarantee_hblank(126, one_copy=False), one_copy=False)
    for r in rows:
        assert r["exact"] and not r["flagged"], r
        assert r["labels"] <= labels_bound(126) and r["join"] <= join_bound(126), r


def test_two_copies_meet_the_guarantee_on_the_1023_wide_netlist_with_more_headroom_at_full_load():
    rows = run_stress(1023, 96, list(FAMILIES), "verilator", hblank=guarantee_hblank(1023, one_copy=False),
                      one_copy=False)
    for r in rows:
        assert r["labels_size"] == 1007 and r["join_size"] == 511
        assert r["exact"] and not r["flagged"], r
        assert r["labels"] <= labels_bound(1023) and r["join"] <= join_bound(1023), r
    # at full load the join side's own copy leaves the merge side every clock: the pitch-4 dot field and
    # the eight-row stack are exact (the one-copy build too since the fifteenth session)
    full = {r["image"]: r for r in run_stress(1023, 96, ["dots_above_bar", "stacked_combs"], "verilator",
                                              one_copy=False)}
    for name in ("dots p4", "stacked t8 p3"):
        assert full[name]["exact"] and not full[name]["flagged"], full[name]


def test_one_copy_feature_side_serves_the_eight_row_stack_at_full_load():
    """The join side writes a run of one label's groups once (a bar row: one write, not 341), and a finished
    child is added to its master's accumulator held in a register (MC_ADD_S: one port-B read a child, not
    three port clocks). The eight-row stack at pitch 3, where the join side writes in 341 of 342 clocks of
    each teeth row, needed 93 clocks of line blanking (21 % idle) before both, 25 after them (fourteenth
    session); since the fifteenth session's equivalence unit removes its children two clocks each in the
    empty row, none."""
    rows = {r["image"]: r for r in run_stress(1023, 96, ["stacked_combs"], "verilator")}
    r = rows["stacked t8 p3"]
    assert r["exact"] and not r["flagged"], r
    # within the bounds the build is sized by (peaks 522 of 853 labels, 169 of 341 join-queue entries)
    assert r["labels"] <= labels_bound(1023) and r["join"] <= join_bound(1023), r


def test_one_copy_feature_side_with_every_assertion_on_the_eight_row_stack():
    # GHDL, 126 wide: the held record's hits, write-backs and ADD steps under the merge side's own checks;
    # 10 clocks of line blanking (19 % idle at this width), where the build without MC_ADD_S needed 13
    rows = run_stress(126, 60, ["stacked_combs", "dots_above_bar"], "ghdl", hblank=10)
    for r in rows:
        assert r["exact"] or r["flagged"], r
    by = {r["image"]: r for r in rows}
    assert by["stacked t8 p3"]["exact"] and not by["stacked t8 p3"]["flagged"], by["stacked t8 p3"]
