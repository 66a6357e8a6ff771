# SPDX-License-Identifier: MIT
"""Structured worst cases (blobtrack.verify.stress, issues 15 and 28) on the default build (one copy of the
feature record), sized by the worst-case bounds: at full load every frame is exact or flagged, never silently
wrong, and every family but the stack of one-row combs at pitch 3 is exact (it needs 4 clocks of blanking a
row at 1023 wide, 8 at 126); a comb's bar is served at one join a clock (docs/pl/core.md: its queue holds only
what waits for the chain's start); the throughput guarantee, from 126 wide on the ZedBoard's timing (15 %
idle, 61 clocks at 1023 wide, 8 at 126): every family exact and within the bounds, on the netlist at 1023
wide and with every assertion at 126; and less blanking than the one-row stack's need is not enough."""
import math

import pytest
from blobtrack.rtl.ghdl import join_bound, labels_bound
from blobtrack.verify.stress import FAMILIES, board_hblank, guarantee_hblank, run_stress

# a comb's bar: one join a clock in the chain (fastJoin), so the queue never holds more than what arrives
# while the chain starts (before the fifteenth session: ceil(W/p) (1 - p / 4.9 / 3), 271 at pitch 3)
CHAIN_START = 8
# the dot fields since the fifteenth session (streamed one-label finishes; they needed 32 % and 9 % idle)
SERVED_AT_FULL_LOAD = ("comb", "bricks", "zigzag", "ladder", "spiral", "text", "dots_above_bar")
# every stack but the one-row teeth at pitch 3 (13 % idle at 1023 wide after the fifteenth session, 4 clocks
# of blanking a row, 1.2 %, after the sixteenth)
STACKS_AT_FULL_LOAD = ("stacked t1 p6", "stacked t2 p3", "stacked t2 p6", "stacked t8 p3", "stacked t8 p6")


def test_every_family_at_1023_wide_at_full_load_is_exact_or_flagged_on_the_netlist():
    rows = run_stress(1023, 48, list(FAMILIES), "verilator")
    assert len(rows) == sum(len(FAMILIES[f](1023, 48)) for f in FAMILIES)
    for r in rows:
        assert r["exact"] or r["flagged"], r
        assert r["labels_size"] == 1007 and r["join_size"] == 511  # the default build: the bounds
        if r["family"] in SERVED_AT_FULL_LOAD:
            assert r["exact"] and not r["flagged"], r
        if r["image"] in STACKS_AT_FULL_LOAD:
            assert r["exact"] and not r["flagged"], r
        if r["family"] == "comb" and "top" not in r["image"]:
            pitch = int(r["image"].split()[1][1:])
            # a join arrives every p/3 clocks and one leaves every clock: the ceil(W/p) joins of the bar
            # never queue up
            assert r["join"] <= CHAIN_START < math.ceil(1023 / pitch), r
            assert r["join"] <= join_bound(1023) and r["labels"] <= labels_bound(1023)
    by = {r["image"]: r for r in rows}
    assert by["stacked t1 p3"]["flagged"]  # needs 4 clocks of blanking a row


def test_the_throughput_guarantee_is_the_zedboard_timing_and_holds_on_every_family_at_1023_wide():
    """Issue 28's first step: 15 % idle clocks, 61 clocks of blanking at 1023 wide (an 85 MHz camera into the
    100 MHz core). Before the fifteenth session the one-row and two-row stacks (69, 59, 43, 22 % idle needed)
    and the pitch-3 dot field (32 %) were flagged here; until the sixteenth the guarantee added 10 clocks a
    row (71 at 1023 wide)."""
    hb = guarantee_hblank(1023)
    assert hb == board_hblank(1023) == 61  # ceil(0.15 * 341 / 0.85)
    rows = run_stress(1023, 96, list(FAMILIES), "verilator", hblank=hb)
    for r in rows:
        assert r["exact"] and not r["flagged"], r
        # and within the bounds the default build is sized by
        assert r["labels"] <= labels_bound(1023) and r["join"] <= join_bound(1023), r


@pytest.mark.parametrize("w, hblank", [(126, 6), (1023, 2)])
def test_less_blanking_than_the_one_row_stack_needs_is_not_enough(w, hblank):
    # the stack of one-row combs at pitch 3 needs 8 clocks of blanking a row at 126 wide, 4 at 1023 (the
    # equivalence unit's work a row, whatever the width, beyond the 3 clocks a tooth of the stream)
    rows = run_stress(w, 96, ["stacked_combs"], "verilator", hblank=hblank)
    assert [r["image"] for r in rows if r["flagged"]] == ["stacked t1 p3"]
    assert all(r["exact"] or r["flagged"] for r in rows)


def test_the_rtl_with_its_assertions_is_exact_or_flagged_on_every_family():
    rows = run_stress(126, 40, list(FAMILIES), "ghdl")
    assert all(r["exact"] or r["flagged"] for r in rows), [r for r in rows if not (r["exact"] or r["flagged"])]


def test_streamed_finishes_serve_the_dot_fields_at_full_load_with_every_assertion():
    """A region of one label finishes in one clock when the next finished label's word was read beside the
    last one's (its word is current: a SEND writes none), and a new label's notice is written beside it; a
    finished label that is not such a region issues its store into buffer A first and is checked again.
    The dot fields (a one-label region to finish every two or three pixels while the next row's notices
    arrive) needed 32 % (pitch 3) and 9 % (pitch 4) idle clocks at 1023 wide before; both were flagged
    here. GHDL: the disjoint-set invariants and the merge side's checks on every clock."""
    rows = run_stress(126, 48, ["dots_above_bar"], "ghdl")
    assert [r["image"] for r in rows] == ["dots p3", "dots p4"]
    for r in rows:
        assert r["exact"] and not r["flagged"], r


def test_the_rtl_with_its_assertions_meets_the_guarantee_at_126_wide():
    hb = guarantee_hblank(126)
    assert hb == board_hblank(126) == 8  # ceil(0.15 * 42 / 0.85): the ZedBoard's timing (16 clocks before)
    rows = run_stress(126, 48, list(FAMILIES), "ghdl", hblank=hb)
    for r in rows:
        assert r["exact"] and not r["flagged"], r
        assert r["labels"] <= labels_bound(126) and r["join"] <= join_bound(126), r


def test_the_structured_search_climbs_and_checks_every_candidate():
    from blobtrack.verify.stress import structured_search

    r = structured_search(12, seed=3, w=126, h=48)
    assert r["occupancy"] >= r["start_occupancy"] >= 0.5  # a 126-wide comb's burst, relative to ceil(W/3)
    assert r["silent_mismatches"] == 0  # every candidate exact or flagged
    assert r["bound_join"] == 42 and r["bound_labels"] == 84 + 21
    assert r["hblank"] == guarantee_hblank(126) and r["default_build_exact"]


@pytest.mark.campaign
def test_the_throughput_guarantee_at_2046_wide():
    rows = run_stress(2046, 192, list(FAMILIES), "verilator", hblank=guarantee_hblank(2046))
    for r in rows:
        assert r["labels_size"] == 2031 and r["join_size"] == 1023
        assert r["exact"] and not r["flagged"], r
        assert r["labels"] <= labels_bound(2046) and r["join"] <= join_bound(2046), r


def assert_campaign_exact_within_bounds(rep: dict) -> None:
    """Every class of a campaign report exact, without overflow, its peaks inside the bounds."""
    for c in rep["classes"]:
        assert c["mismatches"] == 0 and c["overflows"] == 0, c
        assert c["max_labels"] <= labels_bound(c["width"]) and c["max_join_queue"] <= join_bound(c["width"]), c


@pytest.mark.campaign
def test_the_throughput_guarantee_on_the_noise_and_ellipse_campaign(tmp_path):
    from blobtrack.rtl.ghdl import CameraTiming
    from blobtrack.verify.campaign import run_campaign
    from blobtrack.verify.stress import GUARANTEE_IDLE

    rep = run_campaign(10, [(126, 128), (1023, 1024), (2046, 2048)], 5, 0, tmp_path, 1,
                       CameraTiming(stall_prob=GUARANTEE_IDLE, seed=5))
    assert_campaign_exact_within_bounds(rep)


@pytest.mark.campaign
def test_the_noise_and_ellipse_campaign_at_the_guarantee_s_blanking(tmp_path):
    # the same 15 % of idle clocks as line blanking after each row (the guarantee's own form) instead of
    # stalls spread over the row
    from blobtrack.rtl.ghdl import CameraTiming
    from blobtrack.verify.campaign import run_campaign

    for i, (w, h) in enumerate([(126, 128), (1023, 1024), (2046, 2048)]):
        rep = run_campaign(10, [(w, h)], 5 if i == 0 else 0, 0, tmp_path / str(w), 1,
                           CameraTiming(hblank=guarantee_hblank(w), seed=5))
        assert_campaign_exact_within_bounds(rep)
