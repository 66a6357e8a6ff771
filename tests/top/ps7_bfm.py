# SPDX-License-Identifier: MIT
"""A bus-functional model of the Zynq-7000 PS7 as the PL sees it, for cocotb.

Written from the Zynq-7000 TRM (UG585) and Xilinx's processing_system7 IP wrapper, not from our top:
- FCLK0 is a free-running 100 MHz clock (U-Boot's zynq-zed ps7_init: FPGA0_CLK_CTRL 0x00100A00);
- FCLK_RESET0_N is a register bit (SLCR FPGA_RST_CTRL, UG585 ch. 26) the CPU writes: it changes at a
  time set by the CPU's bus, not by FCLK, so the model releases and asserts it between clock edges;
- M_AXI_GP0 is an AXI3 master with 12-bit IDs (UG585 ch. 5.1: "AXI_GP ... ID width 12"), bursts of
  1 to 16 beats (AXI3 AxLEN is 4 bits), narrow transfers with byte strobes, INCR, FIXED and WRAP;
  the model is cocotbext-axi's full AXI master limited to 16 beats (its AxLEN is AXI4's 8 bits: the
  testbench passes the low 4 to the PS7's ports);
- the EMIO tristate outputs (EMIOI2C0SCLTN, ...) are active low: the wrapper computes
  ``I2C0_SCL_T = ~I2C0_SCL_T_n`` before an IOBUF's T, so the controller *drives* a line with TN = 1
  and releases it with TN = 0. The I2C controller only ever drives a line low (open drain).
"""
from __future__ import annotations

import random

import cocotb
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, RisingEdge, Timer
from cocotbext.axi import AxiBus, AxiMaster

FCLK_NS = 10.0
AXI3_MAX_BEATS = 16


class Ps7Bfm:
    """``fclk``: the FCLKCLK[0] pin the model drives; ``aclk``: MAXIGP0ACLK as the PS7 receives it back
    from the fabric (after the BUFG). The PS7's AXI port is clocked by MAXIGP0ACLK (UG585 5.1), so the
    master runs on that clock: driven from FCLK itself, its outputs would race the buffered clock."""

    def __init__(self, dut, fclk, resetn, prefix: str, aclk=None, seed: int = 1):
        self.dut, self.resetn = dut, resetn
        self.clk = aclk if aclk is not None else fclk
        self.prefix = prefix
        self.rng = random.Random(seed)
        cocotb.start_soon(Clock(fclk, FCLK_NS, unit="ns").start())
        resetn.value = 0
        self.axi = AxiMaster(AxiBus.from_prefix(dut, prefix), self.clk, resetn, reset_active_level=False,
                             max_burst_len=AXI3_MAX_BEATS)

    def sig(self, name: str):
        return getattr(self.dut, f"{self.prefix}_{name}")

    async def _between_edges(self) -> None:
        """A point in time that is not a clock edge (the CPU's write to FPGA_RST_CTRL)."""
        await RisingEdge(self.clk)
        await Timer(self.rng.choice((1300, 2900, 4100, 6700, 8800)), unit="ps")

    async def release_reset(self, after_clocks: int = 8) -> None:
        await ClockCycles(self.clk, after_clocks)
        await self._between_edges()
        self.resetn.value = 1

    async def assert_reset(self) -> None:
        await self._between_edges()
        self.resetn.value = 0

    async def read32(self, addr: int) -> int:
        return int.from_bytes((await self.axi.read(addr, 4)).data, "little")

    async def write32(self, addr: int, value: int) -> None:
        await self.axi.write(addr, int(value).to_bytes(4, "little"))


class I2cEmio:
    """The PS's I2C0 controller on its EMIO pins, as the processing_system7 wrapper defines them."""

    def __init__(self, o, tn):
        self.o, self.tn = o, tn
        self.release()

    def drive_low(self) -> None:
        self.o.value = 0
        self.tn.value = 1  # T_n = 1: T = 0, the IOBUF drives O

    def release(self) -> None:
        self.o.value = 0
        self.tn.value = 0  # T_n = 0: T = 1, high impedance
