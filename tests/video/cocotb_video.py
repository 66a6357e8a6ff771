# SPDX-License-Identifier: MIT
"""cocotb tests of the video path: clock-domain crossing and Bayer-to-grey (run by test_video.py)."""
import os
import random

import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, RisingEdge, Timer

from tests.video.bayer_reference import bayer_grey


async def camera(clk, d, frames, rng, dv_prob):
    """Drive frames (lists of rows of beats) on the camera side; returns the words sent."""
    sent = []
    for rows in frames:
        d["fv"].value = 1
        for row in rows:
            d["lv"].value = 1
            for word in row:
                while rng.random() > dv_prob:
                    d["dv"].value = 0
                    await RisingEdge(clk)
                d["dv"].value = 1
                d["data"].value = word
                sent.append(word)
                await RisingEdge(clk)
            d["dv"].value = 0
            d["lv"].value = 0
            await RisingEdge(clk)
        d["fv"].value = 0
        for _ in range(3):
            await RisingEdge(clk)
    return sent


@cocotb.test()
async def cdc_delivers_every_pixel_exactly_once(dut):
    cam_ns, core_ns = float(os.environ["BT_CAM_NS"]), float(os.environ["BT_CORE_NS"])
    cocotb.start_soon(Clock(dut.Cam_Clk, cam_ns, unit="ns").start())
    cocotb.start_soon(Clock(dut.Clk, core_ns, unit="ns").start())
    for s in (dut.Cam_Fv, dut.Cam_Lv, dut.Cam_Dv):
        s.value = 0
    dut.Cam_Keep.value = 7
    dut.Cam_Data.value = 0
    dut.Cam_Rst.value = 1
    dut.Rst.value = 1
    await Timer(100, "ns")
    dut.Cam_Rst.value = 0
    dut.Rst.value = 0
    await Timer(50, "ns")
    rng = random.Random(1)
    frames = [[[rng.randrange(1 << 24) for _ in range(7)] for _ in range(5)] for _ in range(3)]
    got, lines, frames_seen = [], 0, 0
    done = False

    async def collect():
        nonlocal lines, frames_seen
        lv_q = fv_q = 0
        while not done:
            await RisingEdge(dut.Clk)
            fv, lv = int(dut.Out_Fv.value), int(dut.Out_Lv.value)
            if int(dut.Out_Dv.value):
                assert fv and lv, "data valid outside a line"
                got.append(int(dut.Out_Data.value))
            if lv_q and not lv:
                lines += 1
            if fv_q and not fv:
                frames_seen += 1
            lv_q, fv_q = lv, fv

    task = cocotb.start_soon(collect())
    d = {"fv": dut.Cam_Fv, "lv": dut.Cam_Lv, "dv": dut.Cam_Dv, "data": dut.Cam_Data}
    sent = await camera(dut.Cam_Clk, d, frames, rng, float(os.environ["BT_DV_PROB"]))
    await Timer(20 * core_ns + 20 * cam_ns, "ns")
    done = True
    await task
    assert int(dut.Cam_Overflow.value) == 0
    assert got == sent, f"{len(got)} words received, {len(sent)} sent"
    assert lines == 15 and frames_seen == 3


@cocotb.test()
async def bayer_grey_matches_numpy(dut):
    if "BT_BAYER" not in os.environ:
        return
    cocotb.start_soon(Clock(dut.Clk, 10, unit="ns").start())
    dut.Rst.value = 1
    dut.Enable.value = 1
    for s in (dut.In_Fv, dut.In_Lv, dut.In_Dv):
        s.value = 0
    dut.In_Keep.value = 7
    await ClockCycles(dut.Clk, 3)
    dut.Rst.value = 0
    rng = np.random.default_rng(2)
    h, w = 10, 12
    img = rng.integers(0, 256, (h, w), dtype=np.uint8)
    out = []

    async def collect():
        while True:
            await RisingEdge(dut.Clk)
            if int(dut.Out_Dv.value):
                v = int(dut.Out_Data.value)
                out.extend([(v >> (8 * i)) & 0xFF for i in range(3)])

    task = cocotb.start_soon(collect())
    dut.In_Fv.value = 1
    for y in range(h):
        dut.In_Lv.value = 1
        for b in range(w // 3):
            dut.In_Dv.value = 1
            dut.In_Data.value = sum(int(img[y, 3 * b + i]) << (8 * i) for i in range(3))
            await RisingEdge(dut.Clk)
            dut.In_Dv.value = 0
            if (y + b) % 3 == 0:
                await RisingEdge(dut.Clk)  # a stall
        dut.In_Lv.value = 0
        await RisingEdge(dut.Clk)
    dut.In_Fv.value = 0
    await ClockCycles(dut.Clk, 4)
    task.kill()
    want = bayer_grey(img).ravel().tolist()
    assert out == want


@cocotb.test()
async def test_pattern_frames_match_python(dut):
    if "BT_PATTERN" not in os.environ:
        return
    from blobtrack.images.generators import test_pattern

    w, h = int(os.environ["BT_W"]), int(os.environ["BT_H"])
    cocotb.start_soon(Clock(dut.Clk, 10, unit="ns").start())
    dut.Rst.value = 1
    dut.Enable.value = 1
    await ClockCycles(dut.Clk, 3)
    dut.Rst.value = 0
    for f in range(3):
        px = []
        while not int(dut.Out_Fv.value):
            await RisingEdge(dut.Clk)
        while int(dut.Out_Fv.value):
            await RisingEdge(dut.Clk)
            if int(dut.Out_Dv.value):
                v, keep = int(dut.Out_Data.value), int(dut.Out_Keep.value)
                px += [(v >> (8 * i)) & 0xFF for i in range(3) if keep >> i & 1]
        want = test_pattern(f, w, h, spots=3, size=5).image
        assert np.array_equal(np.array(px, np.uint8).reshape(h, w), want), f"frame {f}"


@cocotb.test()
async def parallel_pixels_become_beats(dut):
    """bt_parallel_in (DATA_W_G from BT_PAR_W): lines of every width mod 3, pixels in the top eight bits of
    D with noise below, LINE_VALID low for 2..4 clocks between lines: the beats carry pixels 3g..3g+2 in
    bits 8i+7..8i, keep "111", the last of a line keep "001"/"011" with its own pixels, in order; line and
    frame valid hold over it."""
    width = int(os.environ["BT_PAR_W"])
    cocotb.start_soon(Clock(dut.Clk, 10, unit="ns").start())
    dut.In_Fv.value = dut.In_Lv.value = 0
    dut.In_Data.value = 0
    dut.Rst.value = 1
    await ClockCycles(dut.Clk, 3)
    dut.Rst.value = 0
    rng = random.Random(width)
    lines = [[rng.randrange(256) for _ in range(n)] for n in (7, 8, 9, 1, 2, 3, 30)]
    want = []
    for px in lines:
        for g in range(0, len(px), 3):
            part = px[g:g + 3]
            want.append((sum(v << 8 * i for i, v in enumerate(part)), (1 << len(part)) - 1))
    got, fv_seen_low_in_line = [], False

    async def collect():
        nonlocal fv_seen_low_in_line
        while True:
            await RisingEdge(dut.Clk)
            if int(dut.Out_Dv.value):
                got.append((int(dut.Out_Data.value), int(dut.Out_Keep.value)))
                if not (int(dut.Out_Lv.value) and int(dut.Out_Fv.value)):
                    fv_seen_low_in_line = True
    cocotb.start_soon(collect())
    dut.In_Fv.value = 1
    await RisingEdge(dut.Clk)
    for k, px in enumerate(lines):
        dut.In_Lv.value = 1
        for v in px:
            dut.In_Data.value = v << (width - 8) | rng.randrange(1 << (width - 8))
            await RisingEdge(dut.Clk)
        dut.In_Lv.value = 0
        last = k == len(lines) - 1
        if last:
            dut.In_Fv.value = 0  # FRAME_VALID falls with the last LINE_VALID: the partial beat keeps it
        for _ in range(2 + k % 3):
            await RisingEdge(dut.Clk)
    await ClockCycles(dut.Clk, 4)
    assert got == want, (got[:6], want[:6])
    assert not fv_seen_low_in_line
