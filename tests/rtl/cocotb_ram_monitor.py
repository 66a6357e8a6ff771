# SPDX-License-Identifier: MIT
"""cocotb: bt_ram_tdp's monitor (MONITOR_G) flags exactly the accesses its assertion forbids."""
import cocotb
from cocotb.clock import Clock
from cocotb.triggers import ReadOnly, RisingEdge


@cocotb.test()
async def hazard_flags_a_collision_and_nothing_else(dut):
    cocotb.start_soon(Clock(dut.Clk, 10, unit="ns").start())
    cases = [  # (a_addr, a_we, b_addr, b_we, hazard)
        (1, 0, 2, 0, 0), (3, 1, 4, 0, 0), (5, 0, 5, 0, 0),  # different addresses, or both only read
        (6, 1, 6, 0, 1), (7, 0, 7, 1, 1), (8, 1, 8, 1, 1),  # a write and another access to its address
        (9, 1, 10, 1, 0),
    ]
    for a, aw, b, bw, want in cases:
        dut.A_Addr.value, dut.A_We.value, dut.B_Addr.value, dut.B_We.value = a, aw, b, bw
        dut.A_Wr.value = dut.B_Wr.value = 0
        await RisingEdge(dut.Clk)
        await ReadOnly()
        assert int(dut.Hazard.value) == want, (a, aw, b, bw)
        await RisingEdge(dut.Clk)  # a quiet clock between cases
        dut.A_We.value = dut.B_We.value = 0
        dut.A_Addr.value, dut.B_Addr.value = 0, 1
