# SPDX-License-Identifier: MIT
"""Structured worst cases (blobtrack.verify.stress, issue 15) on the default build (one copy of the feature
record), sized by the worst-case
bounds: at full load every frame is exact or flagged, never silently wrong, and every family but the
dense ones the equivalence unit cannot serve at full load is exact; the measured join-queue model of
docs/pl/core.md (a comb's bar queues ceil(W/p) joins in one row, the unit serves one every 2 clocks);
and the throughput guarantee: with its line blanking every family is exact, within the bounds, and
65 % idle clocks instead of 70 % are not enough for its worst family."""
import math

import pytest
from blobtrack.rtl.ghdl import join_bound, labels_bound
from blobtrack.verify.stress import FAMILIES, board_hblank, guarantee_hblank, run_stress

C_J = 2.0  # clocks per join of a singleton into a set in a chain: fastJoin + fastLink (docs/pl/core.md; 4.9 before)
# the dot fields since the fifteenth session (streamed one-label finishes; they needed 32 % and 9 % idle)
SERVED_AT_FULL_LOAD = ("comb", "bricks", "zigzag", "ladder", "spiral", "text", "dots_above_bar")


def test_every_family_at_1023_wide_at_full_load_is_exact_or_flagged_on_the_netlist():
    rows = run_stress(1023, 48, list(FAMILIES), "verilator")
    assert len(rows) == sum(len(FAMILIES[f](1023, 48)) for f in FAMILIES)
    for r in rows:
        assert r["exact"] or r["flagged"], r
        assert r["labels_size"] == 1007 and r["join_size"] == 511  # the default build: the bounds
        if r["family"] in SERVED_AT_FULL_LOAD:
            assert r["exact"] and not r["flagged"], r
        if r["family"] == "comb" and "top" not in r["image"]:
            pitch = int(r["image"].split()[1][1:])
            teeth = math.ceil(1023 / pitch)
            # the queue model: a join arrives every p/3 clocks, one leaves every C_J clocks
            assert abs(r["join"] - teeth * (1 - pitch / 3 / C_J)) <= 4, r
            assert r["join"] <= join_bound(1023) and r["labels"] <= labels_bound(1023)
    by = {r["image"]: r for r in rows}
    assert by["stacked t1 p3"]["flagged"]  # needs the guarantee's idle clocks


def test_the_throughput_guarantee_holds_on_every_family_at_1023_wide():
    hb = guarantee_hblank(1023)
    assert hb == 796  # 70 % of the clocks idle: 341 beats and ceil(341 * 7 / 3) idle clocks a row
    rows = run_stress(1023, 96, list(FAMILIES), "verilator", hblank=hb)
    for r in rows:
        assert r["exact"] and not r["flagged"], r
        # and within the bounds the default build is sized by
        assert r["labels"] <= labels_bound(1023) and r["join"] <= join_bound(1023), r


# issue 28: what the default build serves at the ZedBoard's timing (15 % idle, 61 clocks of blanking at 1023
# wide); the rest waits for the new equivalence unit (docs/pl/equivalence.md), with the idle each needs
# (the pitch-3 dot field, 32 % before the fifteenth session's streamed finishes, is exact at full load now)
NOT_YET_AT_BOARD_TIMING = {"stacked t1 p3": 69, "stacked t1 p6": 43, "stacked t2 p3": 59, "stacked t2 p6": 22}


def test_at_the_zedboard_timing_every_family_is_exact_but_those_the_equivalence_unit_limits():
    hb = board_hblank(1023)
    assert hb == 61  # ceil(0.15 * 341 / 0.85)
    rows = run_stress(1023, 96, list(FAMILIES), "verilator", hblank=hb)
    for r in rows:
        assert r["exact"] or r["flagged"], r
        if r["image"] in NOT_YET_AT_BOARD_TIMING:
            assert r["flagged"], r  # when this fails, the guarantee moved: update the docs and this list
        else:
            # among them the eight-row stack at pitch 3, since the feature side's step 1 (it needed 21 %)
            assert r["exact"] and not r["flagged"], r


def test_less_idle_than_the_guarantee_is_not_enough_for_its_worst_family():
    rows = run_stress(1023, 192, ["stacked_combs"], "verilator", hblank=634)  # 65 % idle: ceil(341 * 65 / 35)
    assert any(r["flagged"] for r in rows if r["image"] == "stacked t1 p3")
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
    rows = run_stress(126, 40, ["stacked_combs", "dots_above_bar", "comb"], "ghdl", hblank=guarantee_hblank(126))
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


@pytest.mark.campaign
def test_the_throughput_guarantee_on_the_noise_and_ellipse_campaign(tmp_path):
    from blobtrack.rtl.ghdl import CameraTiming
    from blobtrack.verify.campaign import run_campaign
    from blobtrack.verify.stress import GUARANTEE_IDLE

    rep = run_campaign(10, [(126, 128), (1023, 1024), (2046, 2048)], 5, 0, tmp_path, 1,
                       CameraTiming(stall_prob=GUARANTEE_IDLE, seed=5))
    for c in rep["classes"]:
        assert c["mismatches"] == 0 and c["overflows"] == 0, c
        assert c["max_labels"] <= labels_bound(c["width"]) and c["max_join_queue"] <= join_bound(c["width"]), c
