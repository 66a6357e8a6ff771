# SPDX-License-Identifier: MIT
"""Structured worst cases (blobtrack.stress, issue 15) at full load: what the core guarantees today,
every frame exact or flagged, never silently wrong; and the measured queue model of docs/pl/core.md
(a comb's bar queues ceil(W/p) joins in one line while the equivalence unit serves one every
~6.7 clocks)."""
import math

from blobtrack.stress import FAMILIES, run_stress


def test_every_family_at_1023_wide_is_exact_or_flagged_on_the_netlist():
    rows = run_stress(1023, 48, list(FAMILIES), "verilator")
    assert len(rows) == sum(len(FAMILIES[f](1023, 48)) for f in FAMILIES)
    for r in rows:
        assert r["exact"] or r["flagged"], r
    by = {r["image"]: r for r in rows}
    # capacity: the default build's 127-entry join queue holds a pitch-6 comb's burst, not a pitch-3 one
    assert by["comb p6 bottom"]["exact"] and by["comb p3 bottom"]["flagged"] and by["comb p3 top"]["exact"]
    joins = math.ceil(1023 / 6)
    assert abs(by["comb p6 bottom"]["join"] - joins * (1 - 2 / 6.7)) <= 3  # arrival every 2 clocks


def test_a_join_queue_of_ceil_w_over_3_holds_every_comb_burst():
    rows = run_stress(1023, 48, ["comb"], "verilator", join_depth=511)
    for r in rows:
        assert r["exact"] and not r["flagged"], r
        pitch = int(r["image"].split()[1][1:])
        if "top" not in r["image"]:
            teeth = math.ceil(1023 / pitch)
            assert abs(r["join"] - teeth * (1 - pitch / 3 / 6.7)) <= 3, r  # the measured queue model


def test_the_rtl_with_its_assertions_is_exact_or_flagged_on_every_family():
    rows = run_stress(126, 40, list(FAMILIES), "ghdl")
    assert all(r["exact"] or r["flagged"] for r in rows), [r for r in rows if not (r["exact"] or r["flagged"])]


def test_the_structured_search_climbs_and_checks_every_candidate():
    from blobtrack.stress import structured_search

    r = structured_search(12, seed=3, w=126, h=48)
    assert r["occupancy"] >= r["start_occupancy"] >= 0.5  # a 126-wide comb's burst, relative to ceil(W/3)
    assert r["silent_mismatches"] == 0  # every candidate exact or flagged
    assert r["bound_join"] == 42 and r["bound_labels"] == 84
