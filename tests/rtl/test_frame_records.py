# SPDX-License-Identifier: MIT
"""The per-frame record (docs/semantics.md) from the golden model, GHDL and the Verilator netlist."""
import itertools

import numpy as np
import pytest
from blobtrack.images import adversarial, salt_pepper
from blobtrack.model import FLAG_NAMES, FRAME_FIELDS, Config, run_frame
from blobtrack.rtl import CameraTiming, CoreSize, run_ghdl, run_verilator
from blobtrack.verify.report import frame_record

# one worker runs the module: its module-scoped fixture (the runs) is computed once, not on each worker
pytestmark = pytest.mark.xdist_group("frame_records")

SIZE = CoreSize(140, 128, labels=128, join_depth=64)
CFG = Config(threshold=128, min_count=2)
TIMING = CameraTiming(hblank=3, vblank=5)


def _scene():
    good = np.tile(adversarial("comb").image, (1, 2))[:, :100]  # 100 x 40
    noise = salt_pepper(3, 126, 128).image
    wide = np.full((6, 150), 200, np.uint8)  # wider than the core: too_large
    small = np.zeros((7, 31), np.uint8)
    small[2:4, 5:9] = 255
    imgs = [good, noise, None, good, wide, small]
    cmds = ["frame", "frame", "empty", "trunc 5 4", "frame", "ragged"]
    return imgs, cmds


@pytest.fixture(scope="module")
def runs():
    imgs, cmds = _scene()
    return imgs, cmds, run_ghdl(imgs, CFG, TIMING, size=SIZE, commands=cmds), \
        run_verilator(imgs, CFG, TIMING, size=SIZE, commands=cmds)


def test_every_engine_reports_every_field():
    img = np.tile(adversarial("comb").image, (1, 2))[:, :100]
    want = run_frame(img, CFG)
    assert set(FRAME_FIELDS) <= set(want.status)
    assert (want.status["width"], want.status["height"]) == (100, 40)
    assert want.status["regions"] == len(want.regions) and want.status["cycle_done"] is None
    rec = frame_record("x.pgm", want, 7)
    assert rec["frame"] == 7 and set(FRAME_FIELDS) <= set(rec["status"])


def test_size_flags_and_counts_per_frame(runs):
    imgs, _cmds, ghdl, _ = runs
    st = [r.status for r in ghdl]
    for s in st:
        assert set(FRAME_FIELDS) <= set(s)
    # what the core saw: the first line's pixels and the lines (the truncated frame has 5 full rows + 1 cut)
    assert [(s["width"], s["height"]) for s in st] == [(100, 40), (126, 128), (0, 0), (100, 6), (150, 6), (31, 7)]
    # each frame's own flags, nothing carried over from the frames before it
    raised = [{n for n in FLAG_NAMES if s[n]} for s in st]
    assert raised[0] == set() and raised[1] <= {"pool_exhausted", "join_overflow"}
    # (the cut line of a truncated frame is also shorter than the others)
    assert raised[2] == {"no_lines"} and raised[3] == {"truncated", "line_length"} and raised[4] == {"too_large"}
    assert raised[5] == {"line_length"}
    want = run_frame(imgs[0], CFG)
    assert st[0]["regions"] == len(want.regions) and st[0]["dropped_by_filter"] == want.dropped
    assert all(s["fifo_dropped"] == 0 for s in st)


def test_time_stamps_are_ordered_and_match_the_camera(runs):
    _imgs, cmds, ghdl, _ = runs
    prev_done = -1
    for i, r in enumerate(ghdl):
        s = r.status
        assert s["cycle_start"] <= s["cycle_last_pixel"] < s["cycle_done"], (i, s)
        assert s["cycle_done"] > prev_done
        prev_done = s["cycle_done"]
        # the frame-done latency the testbench measures is the stamp difference, shifted by the
        # pre-processing's two input registers
        assert s["cycle_done"] - s["cycle_last_pixel"] == s["frame_done_latency"] - 2 or cmds[i] == "empty", (i, s)
    # frames follow each other: the next frame starts after the previous frame's last pixel
    for a, b in itertools.pairwise(ghdl):
        assert b.status["cycle_start"] > a.status["cycle_last_pixel"]
    # a full frame of the comb: lines of 34 beats plus hblank, so the last pixel comes that much later
    s0 = ghdl[0].status
    assert s0["cycle_last_pixel"] - s0["cycle_start"] >= 39 * (34 + 3)


def test_netlist_gives_the_same_records_as_ghdl(runs):
    _, _, ghdl, ver = runs
    for a, b in zip(ghdl, ver):
        assert {k: a.status[k] for k in FRAME_FIELDS} == {k: b.status[k] for k in FRAME_FIELDS}
