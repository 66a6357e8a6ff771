# SPDX-License-Identifier: MIT
"""cocotb tests of bt_axi_blob on GHDL, with cocotbext-axi's AxiLiteMaster (run by test_axi_blob.py)."""
import collections
import itertools
import os
import random

import cocotb
import numpy as np
from blobtrack import regs
from blobtrack.images import adversarial, salt_pepper
from blobtrack.model import RAW_FEATURES, Config, region_key, run_frame
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, RisingEdge
from cocotbext.axi import AxiLiteBus, AxiLiteMaster
from cocotbext.axi.constants import AxiResp

MAX_W = int(os.environ["BT_MAX_W"])
MAX_H = int(os.environ["BT_MAX_H"])
FIFO_DEPTH = int(os.environ["BT_FIFO_DEPTH"])
A = {name: r["address"] for name, r in regs.REGISTERS.items()}


class Tb:
    def __init__(self, dut):
        self.dut = dut
        dut.s_axi_aresetn.value = 0
        cocotb.start_soon(Clock(dut.s_axi_aclk, 10, unit="ns").start())
        self.axi = None
        for s in (dut.cam_fv, dut.cam_lv, dut.cam_dv):
            s.value = 0
        dut.cam_data.value = 0
        dut.cam_keep.value = 7

    async def reset(self):
        self.dut.s_axi_aresetn.value = 0
        await ClockCycles(self.dut.s_axi_aclk, 1)
        if self.axi is None:
            self.axi = AxiLiteMaster(AxiLiteBus.from_prefix(self.dut, "s_axi"), self.dut.s_axi_aclk,
                                     self.dut.s_axi_aresetn, reset_active_level=False)
        await ClockCycles(self.dut.s_axi_aclk, 5)
        self.dut.s_axi_aresetn.value = 1
        await ClockCycles(self.dut.s_axi_aclk, 5)

    async def rd(self, name_or_addr):
        addr = A[name_or_addr] if isinstance(name_or_addr, str) else name_or_addr
        return int.from_bytes((await self.axi.read(addr, 4)).data, "little")

    async def wr(self, name, value, strb=None):
        addr = A[name] if isinstance(name, str) else name
        if strb is None:
            await self.axi.write(addr, int(value).to_bytes(4, "little"))
        else:  # byte lanes: write only the enabled bytes
            for i in range(4):
                if strb >> i & 1:
                    await self.axi.write(addr + i, bytes([(value >> (8 * i)) & 0xFF]))

    async def stream(self, img: np.ndarray, hblank=1):
        d = self.dut
        h, w = img.shape
        d.cam_fv.value = 1
        for y in range(h):
            d.cam_lv.value = 1
            for b in range((w + 2) // 3):
                data, keep = 0, 0
                for i in range(3):
                    if 3 * b + i < w:
                        data |= int(img[y, 3 * b + i]) << (8 * i)
                        keep |= 1 << i
                d.cam_dv.value = 1
                d.cam_data.value = data
                d.cam_keep.value = keep
                await RisingEdge(d.s_axi_aclk)
            d.cam_dv.value = 0
            d.cam_keep.value = 7
            d.cam_lv.value = 0
            for _ in range(hblank):
                await RisingEdge(d.s_axi_aclk)
        d.cam_fv.value = 0
        await ClockCycles(d.s_axi_aclk, 2)

    async def wait_frames(self, n, limit=200000):
        for _ in range(limit // 50):
            if await self.rd("frame_counter") >= n:
                return
            await ClockCycles(self.dut.s_axi_aclk, 50)
        raise AssertionError("no frame-done")

    async def pop_all(self):
        out = []
        while not (await self.rd("status")) & 1:
            words = [await self.rd(regs.RESULT_BASE + 4 * i) for i in range(regs.RESULT_LENGTH)]
            vals = [words[2 * k] | words[2 * k + 1] << 32 for k in range(17)]
            vals = [v - (1 << 64) if v >= 1 << 63 else v for v in vals]
            out.append(dict(zip(RAW_FEATURES, vals)))
            await self.wr("command", 2)
        return out


@cocotb.test()
async def reset_values_of_every_register(dut):
    tb = Tb(dut)
    await tb.reset()
    for name, r in regs.REGISTERS.items():
        got = await tb.rd(name)
        if name == "size":
            want = MAX_W | MAX_H << 16
        elif name == "roi_end":
            want = (MAX_W - 1) | (MAX_H - 1) << 16  # the 0xFFFF reset values are clamped to the maximum size
        elif name == "status":
            want = 1  # fifo_empty
        elif name == "cycle_counter" or r["mode"] == "wpulse":
            continue
        else:
            want = r["reset"]
        assert got == want, f"{name}: 0x{got:08X}, expected 0x{want:08X}"


@cocotb.test()
async def read_write_strobes_clamps_and_errors(dut):
    tb = Tb(dut)
    await tb.reset()
    await tb.wr("threshold", 0x1234)
    assert await tb.rd("threshold") == 0x34  # bits above the field are ignored
    await tb.wr("min_count", 0x11223344)
    await tb.wr("min_count", 0xAA, strb=0b0001)
    assert await tb.rd("min_count") == 0x112233AA
    await tb.wr("max_count", 5)
    assert await tb.rd("max_count") == 0x112233AA  # clamped up to min_count
    await tb.wr("min_count", 3)
    await tb.wr("max_count", 9)
    await tb.wr("min_count", 20)
    assert await tb.rd("min_count") == 9  # clamped down to max_count
    await tb.wr("roi_end", 0xFFFF_FFFF)
    assert await tb.rd("roi_end") == (MAX_W - 1) | (MAX_H - 1) << 16
    await tb.wr("id", 0)
    assert await tb.rd("id") == 0x424C4F42  # read-only: ignored
    unmapped = 4 * (regs.RESULT_BASE // 4 + regs.RESULT_LENGTH)
    for addr in (unmapped, 0xFC):
        assert (await tb.axi.read(addr, 4)).resp == AxiResp.SLVERR
        assert (await tb.axi.write(addr, b"\0\0\0\0")).resp == AxiResp.SLVERR
    assert await tb.rd("threshold") == 0x34  # nothing else changed


@cocotb.test()
async def regions_frame_done_interrupts_and_w1c(dut):
    tb = Tb(dut)
    await tb.reset()
    img = adversarial("u_shapes").image[:MAX_H, :MAX_W]
    await tb.wr("threshold", 100)
    await tb.wr("control", 0b0111)  # enable, both interrupts
    assert dut.irq_region.value == 0 and dut.irq_frame.value == 0
    await tb.stream(img)
    await tb.wait_frames(1)
    assert dut.irq_frame.value == 1 and dut.irq_region.value == 1
    st = await tb.rd("status")
    assert st >> 2 & 1  # frame_done sticky
    want = run_frame(img, Config(threshold=100))
    assert await tb.rd("last_frame_regions") == len(want.regions)
    assert (await tb.rd("cycle_frame_end")) > (await tb.rd("cycle_frame_start"))
    got = await tb.pop_all()
    assert collections.Counter(map(region_key, got)) == collections.Counter(map(region_key, want.regions))
    assert dut.irq_region.value == 0
    await tb.wr("irq_status", 2)
    assert dut.irq_frame.value == 0
    await tb.wr("status", 1 << 2)
    assert not (await tb.rd("status")) >> 2 & 1


@cocotb.test()
async def fifo_order_while_streaming_and_drop_counting(dut):
    tb = Tb(dut)
    await tb.reset()
    img = adversarial("blocks").image[:MAX_H, :MAX_W]  # many regions
    want = run_frame(img, Config(threshold=100))
    await tb.wr("threshold", 100)
    await tb.wr("control", 1)
    await tb.stream(img)
    await tb.wait_frames(1)
    n = len(want.regions)
    assert n > FIFO_DEPTH
    assert await tb.rd("fifo_dropped") == n - FIFO_DEPTH  # never silently lost: counted
    assert (await tb.rd("status")) >> 1 & 1  # fifo_full
    got = await tb.pop_all()
    assert len(got) == FIFO_DEPTH
    keys = collections.Counter(map(region_key, want.regions))
    assert all(keys[region_key(r)] for r in got)
    # in order of emission: rows of the blocks come out top to bottom
    assert [r["min_y"] for r in got] == sorted(r["min_y"] for r in got)


@cocotb.test()
async def random_bus_delays_and_simultaneous_access(dut):
    tb = Tb(dut)
    rnd = random.Random(3)

    await tb.reset()

    def pauses():
        return itertools.cycle([rnd.random() < 0.4 for _ in range(97)])

    for ch in (tb.axi.write_if.aw_channel, tb.axi.write_if.w_channel, tb.axi.read_if.ar_channel):
        ch.set_pause_generator(pauses())
    for ch in (tb.axi.write_if.b_channel, tb.axi.read_if.r_channel):
        ch.set_pause_generator(pauses())
    img = salt_pepper(4, MAX_W, MAX_H).image
    await tb.wr("threshold", 140)
    await tb.wr("control", 1)
    streamer = cocotb.start_soon(tb.stream(img))
    # reads and writes in flight together while the camera streams
    w = cocotb.start_soon(tb.wr("min_count", 1))
    r = cocotb.start_soon(tb.rd("id"))
    await w
    assert await r == 0x424C4F42
    # pop regions while the frame is still streaming in
    got = []
    while not streamer.done():
        got += await tb.pop_all()
    await tb.wait_frames(1)
    got += await tb.pop_all()
    want = run_frame(img, Config(threshold=140))
    got_keys = collections.Counter(map(region_key, got))
    want_keys = collections.Counter(map(region_key, want.regions))
    dropped = await tb.rd("fifo_dropped")
    assert sum(got_keys.values()) + dropped == len(want.regions)
    assert not (got_keys - want_keys)


@cocotb.test()
async def misaligned_addresses_answer_slverr(dut):
    """Driven on the raw channels (cocotbext-axi would align the address itself)."""
    cocotb.start_soon(Clock(dut.s_axi_aclk, 10, unit="ns").start())
    clk = dut.s_axi_aclk
    for s in (dut.cam_fv, dut.cam_lv, dut.cam_dv, dut.s_axi_arvalid, dut.s_axi_awvalid, dut.s_axi_wvalid):
        s.value = 0
    dut.s_axi_rready.value = 1
    dut.s_axi_bready.value = 1
    dut.s_axi_aresetn.value = 0
    await ClockCycles(clk, 5)
    dut.s_axi_aresetn.value = 1
    await ClockCycles(clk, 2)

    async def raw_read(addr):
        dut.s_axi_araddr.value = addr
        dut.s_axi_arvalid.value = 1
        await RisingEdge(clk)
        while not int(dut.s_axi_arready.value):
            await RisingEdge(clk)
        dut.s_axi_arvalid.value = 0
        while not int(dut.s_axi_rvalid.value):
            await RisingEdge(clk)
        resp, data = int(dut.s_axi_rresp.value), int(dut.s_axi_rdata.value)
        await RisingEdge(clk)
        return resp, data

    async def raw_write(addr, data):
        dut.s_axi_awaddr.value = addr
        dut.s_axi_wdata.value = data
        dut.s_axi_wstrb.value = 0xF
        dut.s_axi_awvalid.value = 1
        dut.s_axi_wvalid.value = 1
        await RisingEdge(clk)
        while not int(dut.s_axi_awready.value):
            await RisingEdge(clk)
        dut.s_axi_awvalid.value = 0
        dut.s_axi_wvalid.value = 0
        while not int(dut.s_axi_bvalid.value):
            await RisingEdge(clk)
        resp = int(dut.s_axi_bresp.value)
        await RisingEdge(clk)
        return resp

    for addr in (A["threshold"] + 2, A["id"] + 1):
        assert (await raw_read(addr))[0] == 2
        assert await raw_write(addr, 0x55) == 2
    assert await raw_read(A["threshold"]) == (0, 128)  # the misaligned writes changed nothing
