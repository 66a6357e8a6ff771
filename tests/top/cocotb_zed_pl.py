# SPDX-License-Identifier: MIT
"""cocotb tests of bt_zed_pl (the ZedBoard design without its vendor primitives) on GHDL: camera
frames of widths that are not a multiple of 3 through the clock-domain crossing, at the PS7's
address window, against the golden model (run by test_zed_pl.py)."""
import collections
import os

import cocotb
import numpy as np
from blobtrack import regs
from blobtrack.model import RAW_FEATURES, Config, region_key, run_frame
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, RisingEdge
from cocotbext.axi.constants import AxiBurstType, AxiResp

from tests.top.ps7_bfm import Ps7Bfm

BASE = 0x43C0_0000
A = {name: BASE + r["address"] for name, r in regs.REGISTERS.items()}
CAM_NS = float(os.environ.get("BT_CAM_NS", "11.765"))  # 85 MHz CameraLink pixel clock
PAR_W = int(os.environ.get("BT_PAR_W", "0"))  # bt_zed_pl's PARALLEL_W_G: 0 CameraLink, 10 MT9V034, 12 MT9P031


def spots(w: int, h: int, n: int, seed: int) -> np.ndarray:
    """Gaussian LED spots on a dark, slightly noisy background."""
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:h, 0:w]
    img = rng.normal(12, 3, (h, w))
    for _ in range(n):
        cx, cy = rng.uniform(3, w - 3), rng.uniform(3, h - 3)
        img += 220 * np.exp(-((xx - cx) ** 2 + (yy - cy) ** 2) / (2 * rng.uniform(0.8, 2.5) ** 2))
    img[:, -1] = np.maximum(img[:, -1], 200)  # spots on the last column: padding would touch them
    return np.clip(img, 0, 255).astype(np.uint8)


class Tb:
    def __init__(self, dut):
        self.dut = dut
        self.ps = Ps7Bfm(dut, dut.Clk, dut.Rst_n, "s_axi")  # FCLK0, FCLK_RESET0_N, M_AXI_GP0
        self.axi = self.ps.axi
        cocotb.start_soon(Clock(dut.Cam_Clk, CAM_NS, unit="ns").start())
        for s in (dut.Cam_Fval, dut.Cam_Lval, dut.Cam_Dval):
            s.value = 0
        dut.Cam_Data.value = 0

    async def reset(self):
        """FCLK_RESET0_N low, then released between two clock edges (the CPU writes FPGA_RST_CTRL)."""
        await self.ps.assert_reset()
        await self.ps.release_reset(8)
        await ClockCycles(self.dut.Clk, 12)

    async def rd(self, addr):
        return int.from_bytes((await self.axi.read(A.get(addr, addr) if isinstance(addr, str) else addr, 4)).data,
                              "little")

    async def wr(self, name, value):
        await self.axi.write(A[name], int(value).to_bytes(4, "little"))

    async def camera(self, img: np.ndarray, hblank=8, pad=255, fast_beats=None):
        """CameraLink base: 3 pixels a clock, every pixel of the last beat marked valid (padding = pad)."""
        d, clk = self.dut, self.dut.Cam_Clk
        h, w = img.shape
        beats = (w + 2) // 3
        padded = np.full((h, 3 * beats), pad, np.uint32)
        padded[:, :w] = img
        words = padded[:, 0::3] | padded[:, 1::3] << 8 | padded[:, 2::3] << 16
        d.Cam_Fval.value = 1
        await RisingEdge(clk)
        for y in range(h):
            d.Cam_Lval.value = 1
            d.Cam_Dval.value = 1
            for word in words[y].tolist():
                d.Cam_Data.value = word
                await RisingEdge(clk)
            d.Cam_Dval.value = 0
            d.Cam_Lval.value = 0
            for _ in range(hblank):
                await RisingEdge(clk)
        d.Cam_Fval.value = 0
        for _ in range(4):
            await RisingEdge(clk)

    async def sensor(self, img: np.ndarray, hblank: int, vblank_rows: int, rng):
        """A parallel sensor (MT9V034/MT9P031 timing, docs/camera.md): one pixel a clock on
        Cam_Data(PAR_W - 1 downto 0), the 8-bit pixel in its top bits and noise below (the IP must drop
        it), LINE_VALID for each row's pixels, then hblank clocks low; FRAME_VALID from a clock before
        the first row to a clock after the last; vblank_rows rows of blanking after the frame."""
        d, clk = self.dut, self.dut.Cam_Clk
        h, w = img.shape
        low = rng.integers(0, 1 << (PAR_W - 8), size=img.shape)
        words = (img.astype(np.int64) << (PAR_W - 8)) | low
        d.Cam_Fval.value = 1
        await RisingEdge(clk)
        for y in range(h):
            d.Cam_Lval.value = 1
            for v in words[y].tolist():
                d.Cam_Data.value = v
                await RisingEdge(clk)
            d.Cam_Lval.value = 0
            d.Cam_Data.value = int(rng.integers(0, 1 << PAR_W))  # the bus between lines: anything
            for _ in range(hblank):
                await RisingEdge(clk)
        d.Cam_Fval.value = 0
        for _ in range(vblank_rows * (w + hblank)):
            await RisingEdge(clk)

    async def results(self, frames: int, limit=400000):
        for _ in range(limit // 100):
            if await self.rd("frame_counter") >= frames:
                break
            await ClockCycles(self.dut.Clk, 100)
        else:
            raise AssertionError("no frame-done")
        regions, records = [], []
        while (kind := regs.field(await self.rd("result_kind"), "result_kind", "kind")) != regs.RESULT_KIND_NONE:
            if kind == regs.RESULT_KIND_REGION:
                w = [await self.rd(BASE + regs.RESULT_BASE + 4 * i) for i in range(34)]
                vals = [w[2 * k] | w[2 * k + 1] << 32 for k in range(17)]
                regions.append(dict(zip(RAW_FEATURES, [v - (1 << 64) if v >= 1 << 63 else v for v in vals])))
            else:
                w = [await self.rd(BASE + regs.RESULT_BASE + 4 * i) for i in range(11)]
                records.append({"frame": w[regs.RECORD_FRAME_WORD], "width": w[regs.RECORD_SIZE_WORD] & 0xFFFF,
                                "height": w[regs.RECORD_SIZE_WORD] >> 16, "flags": w[regs.RECORD_FLAGS_WORD],
                                "regions": w[regs.RECORD_REGIONS_WORD]})
            await self.wr("command", 2)
        return regions, records


async def _frame_through_the_crossing(dut, w, h, n_spots, seed):
    tb = Tb(dut)
    await tb.reset()
    img = spots(w, h, n_spots, seed)
    cfg = Config(threshold=100)
    want = run_frame(img, cfg)
    await tb.wr("threshold", 100)
    await tb.wr("camera_format", w)
    await tb.wr("control", 1)
    await tb.camera(img)
    regions, records = await tb.results(1)
    assert collections.Counter(map(region_key, regions)) == collections.Counter(map(region_key, want.regions))
    assert records == [{"frame": 0, "width": w, "height": h, "flags": 0, "regions": len(want.regions)}]
    assert await tb.rd("cam_fifo_lost") == 0
    return tb, img, want


@cocotb.test()
async def camera_752x480_through_the_crossing(dut):
    """The thesis' robot camera: 752 = 3 x 250 + 2, so every line ends with a beat of two pixels."""
    await _frame_through_the_crossing(dut, 752, 480, 14, 1)


@cocotb.test()
async def camera_1000x10_through_the_crossing(dut):
    """1000 = 3 x 333 + 1; and without camera_format the padding pixel joins the last column's spots."""
    tb, img, want = await _frame_through_the_crossing(dut, 1000, 10, 6, 2)
    await tb.wr("camera_format", 0)
    await tb.camera(img)
    regions, records = await tb.results(2)
    assert records[0]["width"] == 1002
    assert collections.Counter(map(region_key, regions)) != collections.Counter(map(region_key, want.regions))


@cocotb.test()
async def the_register_window_is_the_ps7_address_and_nothing_else(dut):
    tb = Tb(dut)
    await tb.reset()
    assert await tb.rd("id") == 0x424C4F42
    for addr in (BASE - 4, 0x4000_0000, BASE + 0x1000, BASE + 0x100):
        assert (await tb.axi.read(addr, 4)).resp == AxiResp.SLVERR
        assert (await tb.axi.write(addr, b"\x01\0\0\0")).resp == AxiResp.SLVERR


@cocotb.test()
async def camera_fifo_overflow_is_counted(dut):
    """A camera that delivers faster than the core reads (the crossing FIFO fills) loses words: counted."""
    if CAM_NS >= 10:
        return
    tb = Tb(dut)
    await tb.reset()
    await tb.wr("control", 1)
    img = spots(600, 12, 2, 3)
    await tb.camera(img, hblank=0)
    await ClockCycles(dut.Clk, 50)
    lost = await tb.rd("cam_fifo_lost")
    st = await tb.rd("status")
    assert lost > 0, lost
    assert st >> regs.REGISTERS["status"]["fields"]["cam_overflow"][0] & 1


RW = ["threshold", "weight_mode", "min_count", "max_count", "roi_start", "roi_end"]  # consecutive words


@cocotb.test()
async def ps7_bursts_of_1_to_16_beats_are_served_beat_by_beat(dut):
    """AXI3 as the PS7 issues it (LDM/STM, memcpy_fromio, a numpy read of a mapped window): every beat of an
    INCR burst is the register at its address, a write burst writes every beat, and nothing hangs."""
    tb = Tb(dut)
    await tb.reset()
    assert [A[n] for n in RW] == [A["threshold"] + 4 * i for i in range(len(RW))]
    # what single accesses give (the path test_axi_blob.py checks)
    vals = [0x37, 1, 9, 0x1234, 0x0003_0002, 0x0010_0011]
    for n, v in zip(RW, vals):
        await tb.wr(n, v)
    single = [await tb.rd(BASE + 4 * i) for i in range(16)]
    volatile = {A["cycle_counter"] - BASE} if "cycle_counter" in A else set()
    for beats in range(1, 17):
        got = await tb.axi.read(BASE, 4 * beats)
        assert got.resp == AxiResp.OKAY and len(got.data) == 4 * beats
        words = [int.from_bytes(got.data[4 * i:4 * i + 4], "little") for i in range(beats)]
        for i, (a, b) in enumerate(zip(words, single)):
            if 4 * i not in volatile:
                assert a == b, (beats, i, hex(a), hex(b))
    # a write burst of the six parameter words, then single reads: each beat landed (cleared to values that
    # accept any min_count: the IP refuses a min_count above max_count)
    for n, v in zip(RW, (0, 0, 0, 0xFFFF_FFFF, 0, 0xFFFF_FFFF)):
        await tb.wr(n, v)
    res = await tb.axi.write(A["threshold"], b"".join(v.to_bytes(4, "little") for v in vals))
    assert res.resp == AxiResp.OKAY
    assert [await tb.rd(n) for n in RW] == [single[(A[n] - BASE) // 4] for n in RW]


@cocotb.test()
async def ps7_narrow_writes_change_only_their_bytes(dut):
    """STRB/STRH: AXI3 narrow beats (AWSIZE 0 and 1) with their byte strobes; the bytes outside them keep
    their value (AMBA AXI3 9.2, write strobes)."""
    tb = Tb(dut)
    await tb.reset()
    await tb.wr("max_count", 0x1122_3344)
    await tb.axi.write(A["max_count"] + 1, b"\xAB", size=0)
    assert await tb.rd("max_count") == 0x1122_AB44
    await tb.axi.write(A["max_count"] + 2, b"\xCD\xEF", size=1)
    assert await tb.rd("max_count") == 0xEFCD_AB44
    # a narrow read returns the word (the CPU takes its byte lane)
    got = await tb.axi.read(A["max_count"] + 3, 1, size=0)
    assert got.data == b"\xEF"


@cocotb.test()
async def ps7_reads_and_writes_in_flight_together_get_their_own_ids(dut):
    """The PS7 has reads and writes outstanding at once, each with its ID: both complete, with their IDs
    (cocotbext-axi matches responses to IDs and fails on a stranger), in any order."""
    tb = Tb(dut)
    await tb.reset()
    await tb.wr("threshold", 0x55)
    jobs = [cocotb.start_soon(tb.axi.read(BASE, 64, arid=i + 1)) for i in range(3)]
    jobs += [cocotb.start_soon(tb.axi.write(A["min_count"], (7 + i).to_bytes(4, "little"), awid=0x10 + i))
             for i in range(3)]
    for j in jobs:
        await j
    for j in jobs[:3]:
        r = j.result()
        assert r.resp == AxiResp.OKAY and int.from_bytes(r.data[0:4], "little") == 0x424C4F42
    assert all(j.result().resp == AxiResp.OKAY for j in jobs[3:])
    assert await tb.rd("min_count") == 9


@cocotb.test()
async def ps7_burst_past_the_map_answers_every_beat_and_wraps(dut):
    """A burst that runs past the register map gets SLVERR on its outside beats, not a hang; a WRAP burst
    reads the words of its wrap boundary in wrap order (AMBA AXI3 4.4.3: the address wraps at beats x 4)."""
    tb = Tb(dut)
    await tb.reset()
    top = BASE + 4 * len(regs.REGISTERS) + 0x400  # well inside the 4 KiB window, outside the map
    got = await tb.axi.read(top - 8, 64)
    assert got.resp == AxiResp.SLVERR and len(got.data) == 64
    res = await tb.axi.write(top - 4, bytes(16))
    assert res.resp == AxiResp.SLVERR
    for n, v in zip(RW, (0x10, 1, 3, 0x77, 0x0001_0001, 0x0002_0002)):
        await tb.wr(n, v)
    start = A["weight_mode"] + 4  # min_count: a 4-beat wrap at 16 bytes -> min, max, roi_start... wraps
    order = [(start & ~15) | ((start + 4 * i) & 15) for i in range(4)]
    want = [await tb.rd(a) for a in order]
    got = await tb.axi.read(start, 16, arid=0x9A, burst=AxiBurstType.WRAP)  # one burst of 4 beats
    assert got.resp == AxiResp.OKAY
    assert [int.from_bytes(got.data[4 * i:4 * i + 4], "little") for i in range(4)] == want
    assert await tb.rd("id") == 0x424C4F42  # the bus still works


@cocotb.test()
async def a_write_burst_to_command_pops_once_per_beat(dut):
    """Read each region's 34 words as bursts of 16 + 16 + 2 beats; pop with single writes except once with
    a FIXED burst of two beats to the command register: exactly one region is then never shown."""
    tb = Tb(dut)
    await tb.reset()
    img = spots(60, 40, 7, 11)
    cfg = Config(threshold=100)
    want = collections.Counter(map(region_key, run_frame(img, cfg).regions))
    assert sum(want.values()) >= 4
    await tb.wr("threshold", 100)
    await tb.wr("camera_format", 60)
    await tb.wr("control", 1)
    await tb.camera(img)
    for _ in range(400):
        if await tb.rd("frame_counter") >= 1:
            break
        await ClockCycles(dut.Clk, 100)
    seen = []
    for k in range(sum(want.values()) + 2):
        kind = regs.field(await tb.rd("result_kind"), "result_kind", "kind")
        if kind != regs.RESULT_KIND_REGION:
            break
        raw = (await tb.axi.read(BASE + regs.RESULT_BASE, 4 * 34)).data
        w = [int.from_bytes(raw[4 * i:4 * i + 4], "little") for i in range(34)]
        vals = [w[2 * j] | w[2 * j + 1] << 32 for j in range(17)]
        seen.append(region_key(dict(zip(RAW_FEATURES, [v - (1 << 64) if v >= 1 << 63 else v for v in vals]))))
        if k == 1:
            res = await tb.axi.write(A["command"], (2).to_bytes(4, "little") * 2, burst=AxiBurstType.FIXED)
            assert res.resp == AxiResp.OKAY
        else:
            await tb.wr("command", 2)
    got = collections.Counter(seen)
    assert not got - want, "a region shown that the frame does not have (or twice)"
    assert sum((want - got).values()) == 1, f"{sum((want - got).values())} regions never shown, expected 1"


@cocotb.test()
async def pl_reset_while_the_camera_runs_clears_the_camera_side(dut):
    """FCLK_RESET0_N asserted in the middle of a frame (after words were lost) and released between clock
    edges: the camera side is reset with the core (FIFO pointers, overflow flag on LD1, lost-word count),
    and the next frame is exact. (Released while the fast camera still streamed, LD1 would rightly light
    again: that camera loses words.)"""
    if CAM_NS >= 10:
        return  # words are lost only with a camera faster than the core: the 4 ns run
    tb = Tb(dut)
    await tb.reset()
    await tb.wr("control", 1)
    job = cocotb.start_soon(tb.camera(spots(600, 12, 2, 3), hblank=0))
    await ClockCycles(dut.Clk, 400)
    assert await tb.rd("cam_fifo_lost") > 0 and int(dut.Led.value) & 2, "the fast camera must lose words"
    await tb.ps.assert_reset()  # in the middle of the frame; held until the camera has stopped
    await job
    await tb.ps.release_reset(2)
    await ClockCycles(dut.Clk, 20)
    assert not int(dut.Led.value) & 2, "LD1 (camera FIFO overflow) still lit after the PL reset"
    assert await tb.rd("cam_fifo_lost") == 0
    # a frame slow enough for the FIFO (24 beats a line, long blanking) after the reset: exact
    img = spots(60, 20, 3, 4)
    cfg = Config(threshold=100)
    await tb.wr("threshold", 100)
    await tb.wr("camera_format", 60)
    await tb.wr("control", 1)
    await tb.camera(img, hblank=80)
    regions, records = await tb.results(1)
    assert collections.Counter(map(region_key, regions)) == collections.Counter(map(region_key,
                                                                                     run_frame(img, cfg).regions))
    assert records == [{"frame": 0, "width": 60, "height": 20, "flags": 0,
                        "regions": len(run_frame(img, cfg).regions)}]
    assert await tb.rd("cam_fifo_lost") == 0


@cocotb.test()
async def parallel_sensor_frames_match_the_golden_model(dut):
    """bt_zed_pl with PARALLEL_W_G = 10 (MT9V034 at 26.66 MHz) or 12 (MT9P031 at 96 MHz): two sensor windows
    of the tracker's widths, 98 x 40 (32 beats + 2 pixels a line) and 100 x 24 (33 beats + 1), with each
    sensor's row blanking (MT9V034: the 690-clock minimum row; MT9P031: 2 (W/2 + 450) clocks), through
    the packer and the clock crossing; camera_format 0: the beats' keep marks the pixels."""
    tb = Tb(dut)
    await tb.reset()
    rng = np.random.default_rng(7)
    await tb.wr("threshold", 100)
    await tb.wr("camera_format", 0)
    await tb.wr("control", 1)
    frames = [spots(98, 40, 4, 11), spots(100, 24, 3, 12)]
    for img in frames:
        w = img.shape[1]
        row = max(w + 61, 690) if PAR_W == 10 else 2 * max(w // 2 + 450, 486)
        await tb.sensor(img, row - w, 4 if PAR_W == 10 else 9, rng)
    regions, records = await tb.results(2)
    cfg = Config(threshold=100)
    want = [run_frame(img, cfg).regions for img in frames]
    assert collections.Counter(map(region_key, regions)) == collections.Counter(map(region_key, want[0] + want[1]))
    assert records == [{"frame": k, "width": img.shape[1], "height": img.shape[0], "flags": 0,
                        "regions": len(want[k])} for k, img in enumerate(frames)]
    assert await tb.rd("cam_fifo_lost") == 0
