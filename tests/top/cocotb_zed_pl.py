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
from cocotbext.axi import AxiLiteBus, AxiLiteMaster
from cocotbext.axi.constants import AxiResp

BASE = 0x43C0_0000
A = {name: BASE + r["address"] for name, r in regs.REGISTERS.items()}
CAM_NS = float(os.environ.get("BT_CAM_NS", "11.765"))  # 85 MHz CameraLink pixel clock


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
        cocotb.start_soon(Clock(dut.Clk, 10, unit="ns").start())
        cocotb.start_soon(Clock(dut.Cam_Clk, CAM_NS, unit="ns").start())
        for s in (dut.Cam_Fval, dut.Cam_Lval, dut.Cam_Dval):
            s.value = 0
        dut.Cam_Data.value = 0
        dut.Rst_n.value = 0
        self.axi = None

    async def reset(self):
        self.dut.Rst_n.value = 0
        await ClockCycles(self.dut.Clk, 1)
        if self.axi is None:
            self.axi = AxiLiteMaster(AxiLiteBus.from_prefix(self.dut, "s_axi"), self.dut.Clk, self.dut.Rst_n,
                                     reset_active_level=False)
        await ClockCycles(self.dut.Clk, 5)
        self.dut.Rst_n.value = 1
        await ClockCycles(self.dut.Clk, 5)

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
